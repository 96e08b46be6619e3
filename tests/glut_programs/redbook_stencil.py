# The Red Book's stencil.c idea, in PyOpenGL (own code): a diamond is written into the
# stencil buffer (value 1) when the window is shaped; then a blue sphere is drawn only
# inside the diamond and a yellow torus only outside it.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

YELLOWMAT = 1
BLUEMAT = 2


def init():
    glNewList(YELLOWMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    glEndList()

    glNewList(BLUEMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.1, 0.1, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.1, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 45.0)
    glEndList()

    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)

    glClearStencil(0x0)
    glEnable(GL_STENCIL_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glStencilFunc(GL_EQUAL, 0x1, 0x1)          # inside the diamond
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glPushMatrix()
    glCallList(BLUEMAT)
    glutSolidSphere(0.5, 15, 15)
    glPopMatrix()

    glStencilFunc(GL_NOTEQUAL, 0x1, 0x1)       # outside it
    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 0.0, 1.0, 0.0)
    glCallList(YELLOWMAT)
    glutSolidTorus(0.275, 0.85, 15, 15)
    glPushMatrix()
    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.275, 0.85, 15, 15)
    glPopMatrix()
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)

    # the stencil mask is drawn in a flat 2-D projection
    glClear(GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.0, 3.0, -3.0, 3.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    glStencilFunc(GL_ALWAYS, 0x1, 0x1)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    glBegin(GL_QUADS)
    glVertex2f(-1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, -1.0)
    glEnd()

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 7.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(300, 300)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"stencil")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
