"""A smooth-shaded triangle (the Red Book's smooth.c situation): colour interpolation."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(5.0, 5.0)
    glColor3f(0.0, 1.0, 0.0)
    glVertex2f(25.0, 5.0)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(5.0, 25.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 30.0, 0.0, 30.0 * h / w)
    else:
        gluOrtho2D(0.0, 30.0 * w / h, 0.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutCreateWindow(b"smooth")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_SMOOTH)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
