"""Teapots of different materials in exponential fog, a light moved by the modelview
before glLight(GL_POSITION) (the teapots.c / fog.c / movelight.c situations)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

MATERIALS = [
    ((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),
    ((0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6),
    ((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4),
    ((0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25),
]


def init():
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0)
    glFrontFace(GL_CW)            # GLUT's teapot is wound clockwise
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogfv(GL_FOG_COLOR, [0.5, 0.5, 0.5, 1.0])
    glFogf(GL_FOG_DENSITY, 0.12)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glClearColor(0.5, 0.5, 0.5, 1.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotated(30.0, 1.0, 0.0, 0.0)
    glRotated(-40.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.5, 1.0])
    glPopMatrix()
    for i, (a, d, s, shin) in enumerate(MATERIALS):
        glPushMatrix()
        glTranslatef(-3.0 + 2.0 * i, 0.0, -2.0 - 2.5 * i)
        glRotatef(20.0 * i, 0.0, 1.0, 0.0)
        glMaterialfv(GL_FRONT, GL_AMBIENT, [*a, 1.0])
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [*d, 1.0])
        glMaterialfv(GL_FRONT, GL_SPECULAR, [*s, 1.0])
        glMaterialf(GL_FRONT, GL_SHININESS, shin * 128.0)
        glutSolidTeapot(0.9)
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, -0.3, -4.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 300)
glutCreateWindow(b"teapots")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
