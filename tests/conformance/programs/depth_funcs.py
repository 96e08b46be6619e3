"""Depth test: glDepthFunc GL_LESS (default), GL_LEQUAL, GL_EQUAL (multi-pass: the same
geometry drawn again with another colour), GL_GREATER with glClearDepth(0), GL_ALWAYS,
GL_NEVER, GL_NOTEQUAL, GL_GEQUAL, glDepthMask(GL_FALSE), and glDepthRange.

2x4 cells of 32x64 px, each cleared (scissored glClear) and then drawn with a sloped quad
(depth varies across it) crossed by a second, differently sloped quad:
  top:    LESS, LEQUAL (second quad redrawn at equal depth wins), EQUAL two-pass on a lit
          sphere-like fan, GREATER after glClearDepth(0)
  bottom: ALWAYS, NEVER, NOTEQUAL / GEQUAL, depth mask off for the first quad (so the
          second is not occluded) and glDepthRange(0.5, 1) for one quad
"""

import math

SIZE = (128, 128)
DESCRIPTION = "depth functions, EQUAL multi-pass, GREATER with clear depth 0, depth mask, depth range"


def sloped(gl, x0, y0, c, z0, z1):
    gl.glColor3f(*c)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x0 + 2.3, y0 + 4.3, z0)
    gl.glVertex3f(x0 + 29.7, y0 + 4.3, z1)
    gl.glVertex3f(x0 + 29.7, y0 + 40.3, z1)
    gl.glVertex3f(x0 + 2.3, y0 + 40.3, z0)
    gl.glEnd()


def crossing(gl, x0, y0, c, z0, z1):
    gl.glColor3f(*c)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(x0 + 1.1, y0 + 20.6, z0)
    gl.glVertex3f(x0 + 30.9, y0 + 24.6, z1)
    gl.glVertex3f(x0 + 15.8, y0 + 61.4, 0.5 * (z0 + z1))
    gl.glEnd()


def fan(gl, x0, y0):
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex3f(x0 + 16.2, y0 + 32.3, 0.8)
    for k in range(9):
        a = 2 * math.pi * k / 8
        gl.glVertex3f(x0 + 16.2 + 13.1 * math.cos(a), y0 + 32.3 + 27.2 * math.sin(a), -0.6)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    A, B = (0.9, 0.3, 0.2), (0.2, 0.5, 0.9)

    def cell(k, clear_depth=1.0):
        x, y = 32 * (k % 4), 64 - 64 * (k // 4)
        gl.glScissor(x, y, 32, 64)
        gl.glClearDepth(clear_depth)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        return x, y

    x, y = cell(0)
    gl.glDepthFunc(gl.GL_LESS)
    sloped(gl, x, y, A, 0.7, -0.7)
    crossing(gl, x, y, B, -0.6, 0.6)

    x, y = cell(1)
    gl.glDepthFunc(gl.GL_LEQUAL)
    sloped(gl, x, y, A, 0.7, -0.7)
    crossing(gl, x, y, B, -0.6, 0.6)
    sloped(gl, x, y, (0.9, 0.9, 0.2), 0.7, -0.7)

    x, y = cell(2)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.3, 0.3, 0.3)
    fan(gl, x, y)
    gl.glDepthFunc(gl.GL_EQUAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.5, 0.1, 0.4)
    fan(gl, x, y)
    gl.glDisable(gl.GL_BLEND)

    x, y = cell(3, 0.0)
    gl.glDepthFunc(gl.GL_GREATER)
    sloped(gl, x, y, A, 0.7, -0.7)
    crossing(gl, x, y, B, -0.6, 0.6)

    x, y = cell(4)
    gl.glDepthFunc(gl.GL_ALWAYS)
    sloped(gl, x, y, A, 0.7, -0.7)
    crossing(gl, x, y, B, 0.9, 0.9)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.1, 0.8, 0.1)
    gl.glBegin(gl.GL_TRIANGLES)       # passes only where the ALWAYS-written depth is larger
    gl.glVertex3f(x + 2.6, y + 2.6, 0.0)
    gl.glVertex3f(x + 29.4, y + 2.6, 0.0)
    gl.glVertex3f(x + 16.0, y + 60.6, 0.0)
    gl.glEnd()

    x, y = cell(5)
    gl.glDepthFunc(gl.GL_LESS)
    sloped(gl, x, y, A, 0.7, -0.7)
    gl.glDepthFunc(gl.GL_NEVER)
    crossing(gl, x, y, B, -0.9, -0.9)

    x, y = cell(6)
    gl.glDepthFunc(gl.GL_LESS)
    sloped(gl, x, y, A, 0.2, 0.2)
    gl.glDepthFunc(gl.GL_NOTEQUAL)
    crossing(gl, x, y, B, -0.6, 0.6)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(x + 3.3, y + 45.1, 0.95)
    gl.glVertex3f(x + 28.7, y + 45.1, -0.95)
    gl.glVertex3f(x + 16.1, y + 62.2, 0.0)
    gl.glEnd()

    x, y = cell(7)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glDepthMask(gl.GL_FALSE)
    sloped(gl, x, y, A, -0.9, -0.9)
    gl.glDepthMask(gl.GL_TRUE)
    crossing(gl, x, y, B, -0.6, 0.6)
    gl.glDepthRange(0.5, 1.0)
    gl.glColor3f(0.1, 0.9, 0.5)
    gl.glBegin(gl.GL_TRIANGLES)       # z = -0.9 maps to 0.525: behind most of the crossing
    gl.glVertex3f(x + 3.7, y + 3.3, -0.9)
    gl.glVertex3f(x + 28.2, y + 3.3, -0.9)
    gl.glVertex3f(x + 16.2, y + 50.7, -0.9)
    gl.glEnd()
    gl.glDepthRange(0.0, 1.0)
    gl.glDisable(gl.GL_SCISSOR_TEST)
