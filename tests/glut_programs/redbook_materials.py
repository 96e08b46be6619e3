"""A grid of spheres with every combination of ambient, diffuse, specular, shininess and
emission (the Red Book's material.c situation), one positional light."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

NO = [0.0, 0.0, 0.0, 1.0]
AMB = [0.7, 0.7, 0.7, 1.0]
AMB_COLOR = [0.8, 0.8, 0.2, 1.0]
DIF = [0.1, 0.5, 0.8, 1.0]
SPEC = [1.0, 1.0, 1.0, 1.0]
EMI = [0.3, 0.2, 0.2, 0.0]


def init():
    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.4, 0.4, 0.4, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, [0.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


def sphere(x, y, amb, dif, spec, shin, emi):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif)
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec)
    glMaterialf(GL_FRONT, GL_SHININESS, shin)
    glMaterialfv(GL_FRONT, GL_EMISSION, emi)
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    rows = [(3.0, NO), (0.0, AMB), (-3.0, AMB_COLOR)]
    for y, amb in rows:
        sphere(-3.75, y, amb, DIF, NO, 0.0, NO)
        sphere(-1.25, y, amb, DIF, SPEC, 5.0, NO)
        sphere(1.25, y, amb, DIF, SPEC, 100.0, NO)
        sphere(3.75, y, amb, DIF, NO, 0.0, EMI)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h * 2:
        glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        glOrtho(-6.0 * w / (h * 2), 6.0 * w / (h * 2), -3.0, 3.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(600, 450)
glutCreateWindow(b"material")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
