# Red Book alpha.c, in PyOpenGL (own code, written from the classic example's
# description): two overlapping translucent triangles, yellow and cyan, blended with
# (SRC_ALPHA, ONE_MINUS_SRC_ALPHA).  The left pair draws yellow first, the right pair
# cyan first, so the overlaps show that the order matters.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

left_first = True


def init():
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def draw_left_triangle():
    glBegin(GL_TRIANGLES)
    glColor4f(1.0, 1.0, 0.0, 0.75)
    glVertex3f(0.1, 0.9, 0.0)
    glVertex3f(0.1, 0.1, 0.0)
    glVertex3f(0.7, 0.5, 0.0)
    glEnd()


def draw_right_triangle():
    glBegin(GL_TRIANGLES)
    glColor4f(0.0, 1.0, 1.0, 0.75)
    glVertex3f(0.9, 0.9, 0.0)
    glVertex3f(0.3, 0.5, 0.0)
    glVertex3f(0.9, 0.1, 0.0)
    glEnd()


def draw_pair(yellow_first):
    if yellow_first:
        draw_left_triangle()
        draw_right_triangle()
    else:
        draw_right_triangle()
        draw_left_triangle()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    draw_pair(left_first)
    glTranslatef(1.0, 0.0, 0.0)
    draw_pair(not left_first)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= 2 * h:
        gluOrtho2D(0.0, 2.0, 0.0, 2.0 * h / w)
    else:
        gluOrtho2D(0.0, 1.0 * w / h, 0.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global left_first
    if key in (b't', b'T'):
        left_first = not left_first
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(400, 200)
glutCreateWindow(b"alpha")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
