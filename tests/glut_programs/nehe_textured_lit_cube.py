"""A textured, lit cube (the NeHe lessons 6-7 situation, own code): a procedural RGB
texture uploaded with glTexImage2D (and mipmaps with gluBuild2DMipmaps), GL_MODULATE,
a positional light with ambient, smooth shading, linear and mipmapped filtering."""
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

textures = []


def make_texture():
    n = 64
    i = np.arange(n)
    checker = ((i[:, None] // 8 + i[None, :] // 8) % 2).astype(np.uint8)
    img = np.zeros((n, n, 3), np.uint8)
    img[..., 0] = 60 + 180 * checker
    img[..., 1] = (i[None, :] * 4).astype(np.uint8)
    img[..., 2] = (255 - i[:, None] * 3).astype(np.uint8)
    return img


def init(w, h):
    global textures
    img = make_texture()
    textures = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, int(textures[0]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glBindTexture(GL_TEXTURE_2D, int(textures[1]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, img)
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    reshape(w, h)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / max(h, 1), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


FACES = [((0, 0, 1), [((0, 0), (-1, -1, 1)), ((1, 0), (1, -1, 1)), ((1, 1), (1, 1, 1)), ((0, 1), (-1, 1, 1))]),
         ((0, 0, -1), [((1, 0), (-1, -1, -1)), ((1, 1), (-1, 1, -1)), ((0, 1), (1, 1, -1)), ((0, 0), (1, -1, -1))]),
         ((0, 1, 0), [((0, 1), (-1, 1, -1)), ((0, 0), (-1, 1, 1)), ((1, 0), (1, 1, 1)), ((1, 1), (1, 1, -1))]),
         ((0, -1, 0), [((1, 1), (-1, -1, -1)), ((0, 1), (1, -1, -1)), ((0, 0), (1, -1, 1)), ((1, 0), (-1, -1, 1))]),
         ((1, 0, 0), [((1, 0), (1, -1, -1)), ((1, 1), (1, 1, -1)), ((0, 1), (1, 1, 1)), ((0, 0), (1, -1, 1))]),
         ((-1, 0, 0), [((0, 0), (-1, -1, -1)), ((1, 0), (-1, -1, 1)), ((1, 1), (-1, 1, 1)), ((0, 1), (-1, 1, -1))])]


def cube():
    glBegin(GL_QUADS)
    for n, verts in FACES:
        glNormal3f(*n)
        for t, v in verts:
            glTexCoord2f(*t)
            glVertex3f(*v)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-1.4, 0.0, -6.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glRotatef(40.0, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, int(textures[0]))
    cube()
    glLoadIdentity()
    glTranslatef(1.6, 0.0, -9.0)
    glRotatef(-20.0, 1.0, 0.0, 0.0)
    glRotatef(35.0, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, int(textures[1]))
    cube()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutCreateWindow(b"textured cube")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
init(400, 300)
glutMainLoop()
