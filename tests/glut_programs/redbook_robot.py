# Red Book robot.c, in PyOpenGL (own code, written from the classic example's description):
# a two-segment arm.  Each segment is a unit wire cube scaled into a bar; the shoulder and
# the elbow are pivots made by translating to the joint, rotating, and translating back.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

shoulder = 20
elbow = 45


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    glRotatef(shoulder, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)                     # upper arm
    glColor3f(1.0, 1.0, 1.0)
    glutWireCube(1.0)
    glPopMatrix()

    glTranslatef(1.0, 0.0, 0.0)                 # to the elbow
    glRotatef(elbow, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)                     # forearm
    glColor3f(1.0, 0.7, 0.2)
    glutWireCube(1.0)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(65.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global shoulder, elbow
    if key == b's':
        shoulder = (shoulder + 5) % 360
    elif key == b'e':
        elbow = (elbow + 5) % 360
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(300, 300)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"robot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
