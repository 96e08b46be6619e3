"""GLU quadrics, lit and textured, in the spirit of NeHe lesson 18 (own code): a
cylinder, a cone (a cylinder with a zero top radius), a disk with a hole, a sphere and
a partial disk, each with smooth normals and texture coordinates from gluQuadricTexture,
under a positional light with ambient, texture modulated by the lighting."""
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quadric = None
texture = 0


def make_texture():
    n = 32
    i = np.arange(n)
    stripes = ((i[None, :] // 4) % 2).astype(np.uint8)           # vertical stripes
    img = np.zeros((n, n, 3), np.uint8)
    img[..., 0] = 120 + 135 * stripes
    img[..., 1] = 90 + (i[:, None] * 5).astype(np.uint8)
    img[..., 2] = 200 - 150 * stripes
    return img


def init(w, h):
    global quadric, texture
    img = make_texture()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glEnable(GL_TEXTURE_2D)

    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)

    glLightfv(GL_LIGHT1, GL_AMBIENT, [0.4, 0.4, 0.4, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [0.0, 1.0, 3.0, 1.0])
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)

    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)
    gluQuadricTexture(quadric, GL_TRUE)
    reshape(w, h)


def reshape(w, h):
    if h == 0:
        h = 1
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, texture)

    glLoadIdentity()                            # cylinder, upper left
    glTranslatef(-2.2, 1.1, -7.0)
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glRotatef(25.0, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.0, -0.75)               # centre it on its axis
    gluCylinder(quadric, 0.6, 0.6, 1.5, 20, 4)

    glLoadIdentity()                            # cone, upper middle
    glTranslatef(0.0, 1.1, -7.0)
    glRotatef(-70.0, 1.0, 0.0, 0.0)
    glTranslatef(0.0, 0.0, -0.75)
    gluCylinder(quadric, 0.7, 0.0, 1.5, 20, 4)

    glLoadIdentity()                            # disk with a hole, upper right
    glTranslatef(2.2, 1.1, -7.0)
    glRotatef(-20.0, 1.0, 0.0, 0.0)
    gluDisk(quadric, 0.3, 0.8, 24, 3)

    glLoadIdentity()                            # sphere, lower left
    glTranslatef(-1.2, -1.1, -7.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    gluSphere(quadric, 0.9, 24, 16)

    glLoadIdentity()                            # partial disk, lower right
    glTranslatef(1.3, -1.1, -7.0)
    glRotatef(15.0, 0.0, 1.0, 0.0)
    gluPartialDisk(quadric, 0.3, 0.9, 24, 3, 30.0, 250.0)

    glutSwapBuffers()


def keyboard(key, x, y):
    if key == b'\x1b':
        gluDeleteQuadric(quadric)
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"quadrics")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
init(400, 300)
glutMainLoop()
