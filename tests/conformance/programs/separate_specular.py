"""GL_LIGHT_MODEL_COLOR_CONTROL: GL_SINGLE_COLOR vs GL_SEPARATE_SPECULAR_COLOR with a
GL_MODULATE texture, where the difference shows (the specular highlight is modulated by the
dark texture in single-colour mode, added after texturing in separate mode).

A 16x16 RGB checker texture (dark blue / dark red texels, GL_NEAREST) on a lit sphere with
gluQuadricTexture-free hand-made texture coordinates; left: single colour, right: separate.
Texel boundaries are placed off pixel centres by the sphere's curvature (NEAREST on a curved
surface) -- edge slack covers the odd boundary pixel.
"""
import math

import numpy as np

SIZE = (160, 80)
DESCRIPTION = "single vs separate specular colour under a MODULATE texture"


def sphere(gl, radius, slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t0, t1):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glTexCoord2f(j / slices * 2.0 + 0.013, t / math.pi + 0.007)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def draw(gl, glu, glut):
    tex = np.zeros((16, 16, 3), np.uint8)
    for i in range(16):
        for j in range(16):
            tex[i, j] = (20, 30, 140) if (i // 4 + j // 4) % 2 else (150, 25, 20)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)

    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.6, 0.8, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.1, 1.1, -1.1, 1.1, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for k, mode in enumerate((gl.GL_SINGLE_COLOR, gl.GL_SEPARATE_SPECULAR_COLOR)):
        gl.glViewport(80 * k, 0, 80, 80)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, mode)
        sphere(gl, 1.0, 24, 16)
