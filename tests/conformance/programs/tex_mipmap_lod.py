"""Continuous level of detail with GL_LINEAR_MIPMAP_LINEAR: a gluBuild2DMipmaps checker on a
floor in perspective (minification from about 1:1 to about 1:6), and a strip of quads whose
lod runs from 0 to 2 in steps of 1/8 over a chain of alternately red and blue levels (the
blend weight between two levels reads directly off the colour).

llvmpipe (the reference) computes lod = 0.5 * log2(rho^2) with a piecewise-linear log2
(exponent + mantissa - 1), exact only at lod = n and n + 0.5; see tex_mipmap.py for the
exact-ratio cases.
"""
import numpy as np

SIZE = (128, 96)
DESCRIPTION = "gluBuild2DMipmaps on a perspective floor; mip blend weight vs lod"


def draw(gl, glu, glut):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    names = gl.glGenTextures(2)
    yy, xx = np.mgrid[0:64, 0:64]
    chk = np.zeros((64, 64, 3), np.uint8)
    on = ((xx // 8 + yy // 8) % 2) == 0
    chk[..., 0] = np.where(on, 230, 30)
    chk[..., 1] = np.where(on, 200, 60)
    chk[..., 2] = np.where(on, 40, 160)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 64, 64, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, chk)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)

    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    for lv in range(7):
        n = 64 >> lv
        data = np.zeros((n, n, 3), np.uint8)
        data[...] = (255, 0, 0) if lv % 2 == 0 else (0, 0, 255)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, lv, gl.GL_RGB, n, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)

    gl.glViewport(0, 32, 128, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, 2.0, 0.5, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    gl.glBegin(gl.GL_QUADS)
    for x, z, s, t in ((-3.0, -1.5, 0.013, 0.021), (3.0, -1.5, 2.013, 0.021),
                       (3.0, -12.0, 2.013, 4.021), (-3.0, -12.0, 0.013, 4.021)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()

    gl.glViewport(0, 0, 128, 32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 32.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    for c in range(16):
        span = 8 * 2 ** (c / 8.0) / 64.0        # texcoord span over 8 pixels: rho = 2^(c/8)
        gl.glBegin(gl.GL_QUADS)
        for dx, dy in ((0, 0), (8, 0), (8, 32), (0, 32)):
            gl.glTexCoord2f(dx / 8 * span + 0.01, dy / 8 * span + 0.01)
            gl.glVertex2f(c * 8 + dx, dy)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)
