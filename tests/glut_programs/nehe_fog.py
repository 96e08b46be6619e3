"""Linear fog in the spirit of NeHe lesson 16 (own code): a grey fog, the clear colour set
to the fog colour, over two textured, lit cubes at different distances, so the far one
fades further into the grey."""
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

FOG_COLOR = [0.5, 0.5, 0.5, 1.0]
texture = 0


def make_texture():
    # a crate-like pattern: a light border and diagonal planks on a brown ground
    n = 32
    i = np.arange(n)
    y, x = np.meshgrid(i, i, indexing="ij")
    img = np.zeros((n, n, 3), np.uint8)
    img[...] = (150, 100, 50)
    plank = ((x + y) // 4) % 2 == 0
    img[plank] = (180, 125, 65)
    border = (x < 3) | (x > n - 4) | (y < 3) | (y > n - 4)
    img[border] = (220, 180, 110)
    return img


def init(w, h):
    global texture
    img = make_texture()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glEnable(GL_TEXTURE_2D)

    glShadeModel(GL_SMOOTH)
    glClearColor(0.5, 0.5, 0.5, 1.0)            # the fog's colour
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)

    glLightfv(GL_LIGHT1, GL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)

    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogfv(GL_FOG_COLOR, FOG_COLOR)
    glFogf(GL_FOG_DENSITY, 0.35)                # only used by the exponential modes
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 12.0)
    glEnable(GL_FOG)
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


def cube():
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)                   # front
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glNormal3f(0.0, 0.0, -1.0)                  # back
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    glNormal3f(0.0, 1.0, 0.0)                   # top
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glNormal3f(0.0, -1.0, 0.0)                  # bottom
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glNormal3f(1.0, 0.0, 0.0)                   # right
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glNormal3f(-1.0, 0.0, 0.0)                  # left
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, texture)
    glLoadIdentity()
    glTranslatef(-1.3, 0.3, -5.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)
    glRotatef(35.0, 0.0, 1.0, 0.0)
    cube()

    glLoadIdentity()
    glTranslatef(2.2, -0.4, -10.0)
    glRotatef(-15.0, 1.0, 0.0, 0.0)
    glRotatef(50.0, 0.0, 1.0, 0.0)
    cube()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow(b"fog")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
init(320, 240)
glutMainLoop()
