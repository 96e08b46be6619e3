"""Spot lights: GL_SPOT_DIRECTION (normalised by GL, transformed by the upper 3x3 of the
modelview at the glLightfv call), GL_SPOT_EXPONENT, GL_SPOT_CUTOFF 31.5 / 90 / 180, a spot on a
directional light, and the spot factor multiplying the light's ambient term.

A 40x40-cell plane z = 0 under glOrtho, lit by four lights:
  L0  pale positional spot at (-1, 1, 1.5); direction (0.2, -0.3, -1) specified under
      glRotatef(20, 0, 0, 1); cutoff 31.5, exponent 4, non-zero light ambient
  L1  orange positional spot at (1.2, 0.9, 1.0) pointing (0, -1, -0.25): cutoff 90
  L2  dim blue DIRECTIONAL light (0, 0, 1, 0), spot direction (0.3, 0, -1) cutoff 25,
      exponent 3: a uniform factor 0.958^3
  L3  green positional light at (1.2, -1.2, 0.8), cutoff 180 (no spot) with exponent 50 and a
      spot direction pointing away: both must be ignored
No grid vertex lies within 4e-4 of a cone boundary (in cosine).
"""
SIZE = (128, 128)
DESCRIPTION = "spot direction/exponent/cutoff 31.5, 90, 180; spot on a directional light; spot x ambient"


def plane(gl, n, half):
    gl.glNormal3f(0.0, 0.0, 1.0)
    for i in range(n):
        y0 = -half + 2.0 * half * i / n
        y1 = -half + 2.0 * half * (i + 1) / n
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(n + 1):
            x = -half + 2.0 * half * j / n
            gl.glVertex3f(x, y1, 0.0)
            gl.glVertex3f(x, y0, 0.0)
        gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.4, 0.4, 0.4, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 16.0)
    L0, L1, L2, L3 = gl.GL_LIGHT0, gl.GL_LIGHT1, gl.GL_LIGHT2, gl.GL_LIGHT3

    gl.glLightfv(L0, gl.GL_AMBIENT, [0.15, 0.15, 0.15, 1.0])
    gl.glLightfv(L0, gl.GL_DIFFUSE, [0.55, 0.55, 0.45, 1.0])
    gl.glLightfv(L0, gl.GL_SPECULAR, [0.3, 0.3, 0.3, 1.0])
    gl.glLightfv(L0, gl.GL_POSITION, [-1.0, 1.0, 1.5, 1.0])
    gl.glPushMatrix()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glLightfv(L0, gl.GL_SPOT_DIRECTION, [0.2, -0.3, -1.0])
    gl.glPopMatrix()
    gl.glLightf(L0, gl.GL_SPOT_CUTOFF, 31.5)
    gl.glLightf(L0, gl.GL_SPOT_EXPONENT, 4.0)

    gl.glLightfv(L1, gl.GL_DIFFUSE, [0.9, 0.5, 0.1, 1.0])
    gl.glLightfv(L1, gl.GL_SPECULAR, [0.9, 0.5, 0.1, 1.0])
    gl.glLightfv(L1, gl.GL_POSITION, [1.2, 0.9, 1.0, 1.0])
    gl.glLightfv(L1, gl.GL_SPOT_DIRECTION, [0.0, -1.0, -0.25])
    gl.glLightf(L1, gl.GL_SPOT_CUTOFF, 90.0)

    gl.glLightfv(L2, gl.GL_DIFFUSE, [0.1, 0.15, 0.5, 1.0])
    gl.glLightfv(L2, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glLightfv(L2, gl.GL_SPOT_DIRECTION, [0.3, 0.0, -1.0])
    gl.glLightf(L2, gl.GL_SPOT_CUTOFF, 25.0)
    gl.glLightf(L2, gl.GL_SPOT_EXPONENT, 3.0)

    gl.glLightfv(L3, gl.GL_DIFFUSE, [0.1, 0.6, 0.2, 1.0])
    gl.glLightfv(L3, gl.GL_POSITION, [1.2, -1.2, 0.8, 1.0])
    gl.glLightfv(L3, gl.GL_SPOT_DIRECTION, [0.0, 0.0, 1.0])
    gl.glLightf(L3, gl.GL_SPOT_EXPONENT, 50.0)
    gl.glLightf(L3, gl.GL_SPOT_CUTOFF, 180.0)
    gl.glLightf(L3, gl.GL_LINEAR_ATTENUATION, 0.5)

    gl.glEnable(gl.GL_LIGHTING)
    for L in (L0, L1, L2, L3):
        gl.glEnable(L)
    plane(gl, 40, 2.0)
