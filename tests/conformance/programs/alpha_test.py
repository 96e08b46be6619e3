"""glAlphaFunc / GL_ALPHA_TEST with every comparison: GL_NEVER, GL_LESS, GL_EQUAL,
GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS.

Eight horizontal bands (128x16), each a quad whose alpha ramps smoothly 0 -> 1 left to right
(colour ramps too), drawn with the alpha test on and reference 0.4321 (no pixel's alpha is
within 1e-3 of it, so GL_EQUAL passes nothing and GL_NOTEQUAL everything).  Constant alpha
compared with GL_EQUAL is in alpha_test_equal.py.
The depth buffer is written where fragments pass: a second, full-width blue quad drawn
behind with GL_LESS shows where depth was written.
"""
SIZE = (128, 128)
DESCRIPTION = "alpha test comparisons on an alpha ramp; rejected fragments write no depth"


def ramp(gl, x0, x1, y0, y1, z):
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(1.0, 0.1, 0.1, 0.0)
    gl.glVertex3f(x0, y0, z)
    gl.glColor4f(0.1, 1.0, 0.1, 1.0)
    gl.glVertex3f(x1, y0, z)
    gl.glColor4f(0.1, 1.0, 0.1, 1.0)
    gl.glVertex3f(x1, y1, z)
    gl.glColor4f(1.0, 0.1, 0.1, 0.0)
    gl.glVertex3f(x0, y1, z)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_ALPHA_TEST)
    funcs = (gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL, gl.GL_GREATER, gl.GL_NOTEQUAL,
             gl.GL_GEQUAL, gl.GL_ALWAYS)
    for k, f in enumerate(funcs):
        y = 112 - 16 * k
        gl.glAlphaFunc(f, 0.4321)
        ramp(gl, 0.3, 127.7, y + 1.5, y + 14.5, 0.5)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glColor3f(0.1, 0.2, 0.8)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.0, 0.0), (128.0, 0.0), (128.0, 128.0), (0.0, 128.0)):
        gl.glVertex3f(x, y, -0.5)
    gl.glEnd()
