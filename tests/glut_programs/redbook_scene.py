# A lit scene in the manner of the Red Book's scene.c (own code): a torus, a cone and a
# sphere from GLUT, each with its own material, under a white directional light, a
# reddish positional light with attenuation and a dim blue fill light.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])

    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.9, 0.3, 0.2, 1.0])
    glLightfv(GL_LIGHT1, GL_SPECULAR, [0.6, 0.2, 0.2, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-2.0, -1.0, 2.0, 1.0])
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0)
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15)

    glLightfv(GL_LIGHT2, GL_DIFFUSE, [0.1, 0.15, 0.4, 1.0])
    glLightfv(GL_LIGHT2, GL_POSITION, [0.0, -1.0, 0.3, 0.0])

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.15, 0.15, 0.15, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHT2)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def material(ambient, diffuse, specular, shininess):
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(20.0, 1.0, 0.0, 0.0)

    glPushMatrix()                              # a golden torus, upper left
    glTranslatef(-0.75, 0.5, 0.0)
    glRotatef(90.0, 1.0, 0.0, 0.0)
    material([0.25, 0.2, 0.07, 1.0], [0.75, 0.6, 0.23, 1.0], [0.63, 0.56, 0.37, 1.0], 51.2)
    glutSolidTorus(0.275, 0.85, 12, 24)
    glPopMatrix()

    glPushMatrix()                              # a matt blue cone, lower left
    glTranslatef(-0.75, -0.5, 0.0)
    glRotatef(270.0, 1.0, 0.0, 0.0)
    material([0.0, 0.0, 0.1, 1.0], [0.2, 0.3, 0.8, 1.0], [0.0, 0.0, 0.0, 1.0], 0.0)
    glutSolidCone(1.0, 2.0, 16, 6)
    glPopMatrix()

    glPushMatrix()                              # a shiny green sphere, right
    glTranslatef(0.75, 0.0, -1.0)
    material([0.0, 0.1, 0.0, 1.0], [0.1, 0.7, 0.2, 1.0], [1.0, 1.0, 1.0, 1.0], 80.0)
    glutSolidSphere(1.0, 20, 14)
    glPopMatrix()

    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 280)
glutCreateWindow(b"scene")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
