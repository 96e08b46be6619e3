# Red Book colormat.c, in PyOpenGL (own code, written from the classic example's
# description): with glColorMaterial(GL_FRONT, GL_DIFFUSE) enabled, glColor sets the
# diffuse reflectance, so the same lit sphere takes the colour given just before it.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

diffuse = [0.5, 0.5, 0.5, 1.0]


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.1, 0.0, 0.0)
    glColor4fv(diffuse)                         # the starting grey
    glutSolidSphere(1.0, 20, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.1, 0.0, 0.0)
    glColor4f(0.9, 0.3, 0.1, 1.0)               # as if the red key had been pressed a few times
    glutSolidSphere(1.0, 20, 16)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if state == GLUT_DOWN:
        if button == GLUT_LEFT_BUTTON:
            diffuse[0] = (diffuse[0] + 0.1) % 1.0
        elif button == GLUT_MIDDLE_BUTTON:
            diffuse[1] = (diffuse[1] + 0.1) % 1.0
        elif button == GLUT_RIGHT_BUTTON:
            diffuse[2] = (diffuse[2] + 0.1) % 1.0
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(360, 200)
glutCreateWindow(b"colormat")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMainLoop()
