# Red Book movelight.c, in PyOpenGL (own code, written from the classic example's
# description): the light's position is given while the modelview holds a rotation, so
# the light orbits the torus; a small unlit wire cube marks where the light is.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spin = 60


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def display():
    position = [0.0, 0.0, 1.5, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    glPushMatrix()
    glRotated(spin, 1.0, 0.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, position)  # transformed by the rotation above
    glTranslated(0.0, 0.0, 1.5)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glutWireCube(0.1)
    glEnable(GL_LIGHTING)
    glPopMatrix()

    glutSolidTorus(0.275, 0.85, 8, 15)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    global spin
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        spin = (spin + 30) % 360
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"movelight")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMainLoop()
