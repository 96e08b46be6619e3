# Red Book polyoff.c, in PyOpenGL (own code, written from the classic example's
# description): a lit solid sphere pushed back with glPolygonOffset(1, 1) so that the
# unlit wireframe of the same sphere drawn over it shows without stitching.
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

sphere_list = 0
spinx, spiny = 20, 30
polyfactor, polyunits = 1.0, 1.0


def init():
    global sphere_list
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])

    sphere_list = glGenLists(1)
    glNewList(sphere_list, GL_COMPILE)
    glutSolidSphere(1.0, 20, 12)
    glEndList()

    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(spinx, 1.0, 0.0, 0.0)
    glRotatef(spiny, 0.0, 1.0, 0.0)

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.8, 0.5, 0.2, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(polyfactor, polyunits)
    glCallList(sphere_list)
    glDisable(GL_POLYGON_OFFSET_FILL)

    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 1.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCallList(sphere_list)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)

    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(260, 260)
glutCreateWindow(b"polyoff")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
