# Red Book clip.c, in PyOpenGL (own code, written from the classic example's description):
# a wireframe sphere with two user clip planes, y >= 0 and x >= 0 in the coordinates in
# force when glClipPlane is called, so only a quarter of the sphere is left.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    eqn_y = [0.0, 1.0, 0.0, 0.0]
    eqn_x = [1.0, 0.0, 0.0, 0.0]
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)

    glClipPlane(GL_CLIP_PLANE0, eqn_y)          # keep the upper half
    glEnable(GL_CLIP_PLANE0)
    glClipPlane(GL_CLIP_PLANE1, eqn_x)          # and of that the right half
    glEnable(GL_CLIP_PLANE1)

    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutWireSphere(1.0, 20, 16)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"clip")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
