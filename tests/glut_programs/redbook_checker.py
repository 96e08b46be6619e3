# Red Book checker.c, in PyOpenGL (own code, written from the classic example's
# description): a procedural black-and-white checkerboard texture, nearest filtering,
# repeat wrapping; one quad faces the viewer, the other is tilted away in perspective
# and repeats the pattern twice.
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 64
tex_name = 0


def make_check_image():
    i = np.arange(SIZE)
    on = ((i[:, None] & 8) == 0) ^ ((i[None, :] & 8) == 0)
    image = np.zeros((SIZE, SIZE, 4), np.uint8)
    image[..., :3] = (on * 255).astype(np.uint8)[..., None]
    image[..., 3] = 255
    return image


def init():
    global tex_name
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    image = make_check_image()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex_name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex_name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glBindTexture(GL_TEXTURE_2D, tex_name)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 2.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(2.0, 2.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(2.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(260, 260)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"checker")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
