# Red Book planet.c, in PyOpenGL (own code, written from the classic example's description):
# a wireframe sun with a small planet that orbits it.  The orbit angle (year) and the
# planet's spin about its own axis (day) are applied as a rotate-translate-rotate chain.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

year = 50
day = 120


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glutWireSphere(1.0, 20, 16)                 # the sun
    glRotatef(year, 0.0, 1.0, 0.0)              # where the planet is on its orbit
    glTranslatef(2.0, 0.0, 0.0)
    glRotatef(day, 0.0, 1.0, 0.0)               # the planet turning about its axis
    glColor3f(0.4, 0.8, 1.0)
    glutWireSphere(0.2, 10, 8)                  # the planet
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global year, day
    if key == b'd':
        day = (day + 10) % 360
    elif key == b'y':
        year = (year + 5) % 360
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(300, 240)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"planet")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
