"""A colour-per-vertex pyramid (GL_TRIANGLES) and a colour-per-face cube (GL_QUADS),
rotated, in perspective, double-buffered (the NeHe lesson 5 situation, own code)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 25.0


def init(w, h):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def reshape(w, h):
    h = max(h, 1)
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    for (c1, v1), (c2, v2), (c3, v3) in (
            (((1, 0, 0), (0, 1, 0)), ((0, 1, 0), (-1, -1, 1)), ((0, 0, 1), (1, -1, 1))),
            (((1, 0, 0), (0, 1, 0)), ((0, 0, 1), (1, -1, 1)), ((0, 1, 0), (1, -1, -1))),
            (((1, 0, 0), (0, 1, 0)), ((0, 1, 0), (1, -1, -1)), ((0, 0, 1), (-1, -1, -1))),
            (((1, 0, 0), (0, 1, 0)), ((0, 0, 1), (-1, -1, -1)), ((0, 1, 0), (-1, -1, 1)))):
        glColor3f(*c1); glVertex3f(*v1)
        glColor3f(*c2); glVertex3f(*v2)
        glColor3f(*c3); glVertex3f(*v3)
    glEnd()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -7.0)
    glRotatef(angle, 1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    faces = [((0, 1, 0), [(1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 1, 1)]),
             ((1, 0.5, 0), [(1, -1, 1), (-1, -1, 1), (-1, -1, -1), (1, -1, -1)]),
             ((1, 0, 0), [(1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, -1, 1)]),
             ((1, 1, 0), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((0, 0, 1), [(-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (-1, -1, 1)]),
             ((1, 0, 1), [(1, 1, -1), (1, 1, 1), (1, -1, 1), (1, -1, -1)])]
    for color, quad in faces:
        glColor3f(*color)
        for v in quad:
            glVertex3f(*v)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle
    angle += 3.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"shapes")
glutDisplayFunc(display)
glutIdleFunc(idle)
glutReshapeFunc(reshape)
init(320, 240)
glutMainLoop()
