# Red Book list.c, in PyOpenGL (own code, written from the classic example's description):
# one display list draws a red triangle and then moves right; calling it ten times draws a
# row.  The colour and the translation stored in the list persist after each call, so
# the line drawn afterwards is red too and starts where the last call left the matrix.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

list_name = 0


def init():
    global list_name
    list_name = glGenLists(1)
    glNewList(list_name, GL_COMPILE)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex2f(0.0, 0.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glEnd()
    glTranslatef(1.5, 0.0, 0.0)
    glEndList()
    glShadeModel(GL_FLAT)


def draw_line():
    glBegin(GL_LINES)
    glVertex2f(0.0, 0.5)
    glVertex2f(15.0, 0.5)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glColor3f(0.0, 1.0, 0.0)                    # overridden by the list's glColor3f
    glPushMatrix()
    for i in range(10):
        glCallList(list_name)
    draw_line()                                 # red, and past the last triangle
    glPopMatrix()
    glTranslatef(0.0, -0.3, 0.0)
    glColor3f(1.0, 1.0, 0.0)
    draw_line()                                 # yellow, from the left edge
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 2.0, -0.5 * h / w, 1.5 * h / w)
    else:
        gluOrtho2D(0.0, 2.0 * w / h, -0.5, 1.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(400, 70)
glutCreateWindow(b"list")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
