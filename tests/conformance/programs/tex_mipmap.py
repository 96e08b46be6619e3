"""Mipmaps at exact minification ratios: gluBuild2DMipmaps (64x64 RGB checker) and a chain
given level by level with glTexImage2D (each level its own colour), under
GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR and
GL_NEAREST_MIPMAP_NEAREST.

The quads are axis-aligned (glOrtho) with 64 texels across 32, 16 or 22.63 (= 64 / 2^1.5)
pixels, so the level of detail is exactly 1, 2 or 1.5 -- where every sane log2 (llvmpipe's
piecewise-linear approximation included) gives the same blend.  The continuous case is in
tex_mipmap_lod.py.
  row 0: checker chain (gluBuild2DMipmaps) LINEAR_MIPMAP_LINEAR at lod 1, 1.5, 2
  row 1: level-coloured chain: LINEAR_MIPMAP_LINEAR at lod 1.5, LINEAR_MIPMAP_NEAREST at
         lod 1 and 2 (lod 1.5 would be a tie in the nearest-level choice)
  row 2: level-coloured chain: NEAREST_MIPMAP_LINEAR at lod 1.5, NEAREST_MIPMAP_NEAREST at
         lod 1 and 2
"""
import numpy as np

SIZE = (128, 128)
DESCRIPTION = "gluBuild2DMipmaps and explicit mip chains at exact lod 1 / 1.5 / 2, all mip filters"


def quad(gl, x, y, size):
    gl.glBegin(gl.GL_QUADS)
    for dx, dy, s, t in ((0, 0, 0, 0), (size, 0, 1, 0), (size, size, 1, 1), (0, size, 0, 1)):
        gl.glTexCoord2f(s + 0.0037, t + 0.0041)
        gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    names = gl.glGenTextures(2)

    yy, xx = np.mgrid[0:64, 0:64]
    chk = np.zeros((64, 64, 3), np.uint8)
    on = ((xx // 8 + yy // 8) % 2) == 0
    chk[..., 0] = np.where(on, 230, 30)
    chk[..., 1] = np.where(on, 200, 60) + (xx // 4) * 3
    chk[..., 2] = np.where(on, 40, 160) + (yy // 4) * 4
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 64, 64, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, chk)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)

    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    level_colours = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255),
                     (255, 0, 255), (255, 255, 255)]
    for lv, c in enumerate(level_colours):
        n = 64 >> lv
        data = np.zeros((n, n, 3), np.uint8)
        data[...] = c
        if n >= 4:
            data[(np.arange(n) // 2 % 2 == 0)] //= 2
        gl.glTexImage2D(gl.GL_TEXTURE_2D, lv, gl.GL_RGB, n, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)

    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    s15 = 64.0 / 2 ** 1.5
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    quad(gl, 4, 90, 32)
    quad(gl, 44, 92, s15)
    quad(gl, 84, 96, 16)

    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    cells = [(gl.GL_LINEAR_MIPMAP_LINEAR, s15, 4, 50), (gl.GL_LINEAR_MIPMAP_NEAREST, 32, 44, 50),
             (gl.GL_LINEAR_MIPMAP_NEAREST, 16, 84, 50), (gl.GL_NEAREST_MIPMAP_LINEAR, s15, 4, 10),
             (gl.GL_NEAREST_MIPMAP_NEAREST, 32, 44, 10), (gl.GL_NEAREST_MIPMAP_NEAREST, 16, 84, 10)]
    for f, size, x, y in cells:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, f)
        quad(gl, x, y, size)
    gl.glDisable(gl.GL_TEXTURE_2D)
