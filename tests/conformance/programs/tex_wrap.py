"""GL_TEXTURE_WRAP_S / _T: GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP (which, with GL_LINEAR,
blends in GL_TEXTURE_BORDER_COLOR near and beyond the edge), GL_MIRRORED_REPEAT, and
different modes on s and t.

A 4x4 RGB texture with distinct texels on 40x40 quads with texture coordinates from -0.6
to 1.6 (offset slightly so no sample falls on a texel boundary).  3x2 cells of 48x48:
  row 0: REPEAT/REPEAT LINEAR, CLAMP_TO_EDGE/CLAMP_TO_EDGE LINEAR, CLAMP/CLAMP LINEAR with
         border colour (0.2, 0.4, 1.0)
  row 1: REPEAT s / CLAMP_TO_EDGE t NEAREST, CLAMP/CLAMP NEAREST (no border with NEAREST),
         MIRRORED_REPEAT/MIRRORED_REPEAT NEAREST
"""
import numpy as np

SIZE = (144, 96)
DESCRIPTION = "texture wrap modes REPEAT / CLAMP_TO_EDGE / CLAMP (+border colour) / MIRRORED_REPEAT"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 144.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    tex = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]],
                    [[255, 0, 255], [0, 255, 255], [255, 255, 255], [40, 40, 40]],
                    [[128, 0, 0], [0, 128, 0], [0, 0, 128], [128, 128, 0]],
                    [[255, 128, 0], [128, 0, 255], [0, 128, 255], [200, 100, 150]]], np.uint8)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, tex)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, [0.2, 0.4, 1.0, 1.0])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    R, E, C, M = gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP, gl.GL_MIRRORED_REPEAT
    L, N = gl.GL_LINEAR, gl.GL_NEAREST
    cells = [(R, R, L), (E, E, L), (C, C, L), (R, E, N), (C, C, N), (M, M, N)]
    s0, s1 = -0.6 + 0.0113, 1.6 + 0.0113
    t0, t1 = -0.6 + 0.0071, 1.6 + 0.0071
    for k, (ws, wt, f) in enumerate(cells):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, ws)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wt)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, f)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, f)
        x = 48 * (k % 3) + 4
        y = 52 - 48 * (k // 3)
        gl.glBegin(gl.GL_QUADS)
        gl.glTexCoord2f(s0, t0)
        gl.glVertex2f(x, y)
        gl.glTexCoord2f(s1, t0)
        gl.glVertex2f(x + 40, y)
        gl.glTexCoord2f(s1, t1)
        gl.glVertex2f(x + 40, y + 40)
        gl.glTexCoord2f(s0, t1)
        gl.glVertex2f(x, y + 40)
        gl.glEnd()
