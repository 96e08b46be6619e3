"""GL_EQUAL / GL_NOTEQUAL alpha tests against fragments of CONSTANT alpha (every vertex the
same alpha): 0.25, 0.5 (glColor4f), 1.0 (glColor3f), 0.0, and 128/255 (glColor4ub) against
reference 128/255.  A constant attribute interpolates to exactly that constant (its plane
equation has zero slopes), so GL_EQUAL must pass every fragment of the quad and GL_NOTEQUAL
none; smooth RGB varies meanwhile.  Large, thin and sliver triangles (a GL_TRIANGLE_FAN
and a strip) make barycentric round-off likely in an implementation that interpolates
constants as a weighted sum.
Rows: EQUAL (top half), NOTEQUAL (bottom half); columns: the five alpha values.
A grey quad behind (drawn last, GL_LESS) shows the fragments that were rejected.
"""
SIZE = (160, 96)
DESCRIPTION = "alpha test EQUAL / NOTEQUAL on constant-alpha primitives"


def cell(gl, x, y, alpha_cmd):
    # a fan of thin triangles over a 28x40 rectangle
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    pts = [(x + 0.7, y + 0.6), (x + 27.3, y + 0.9), (x + 27.6, y + 13.1), (x + 26.9, y + 27.4),
           (x + 27.2, y + 39.3), (x + 14.1, y + 39.6), (x + 0.8, y + 39.2)]
    for k, (px, py) in enumerate(pts):
        alpha_cmd(k / 6.0)
        gl.glVertex3f(px, py, 0.5)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 160.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_ALPHA_TEST)
    values = [
        (0.25, lambda u: gl.glColor4f(u, 1.0 - u, 0.3, 0.25)),
        (0.5, lambda u: gl.glColor4f(0.2, u, 1.0 - u, 0.5)),
        (1.0, lambda u: gl.glColor3f(1.0 - u, 0.4, u)),
        (0.0, lambda u: gl.glColor4f(u, u, 0.8, 0.0)),
        (128 / 255.0, lambda u: gl.glColor4ub(int(200 * u), 90, int(255 - 200 * u), 128)),
    ]
    for row, func in enumerate((gl.GL_EQUAL, gl.GL_NOTEQUAL)):
        for col, (ref, cmd) in enumerate(values):
            gl.glAlphaFunc(func, ref)
            cell(gl, 32 * col + 2, 52 - 48 * row, cmd)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.0, 0.0), (160.0, 0.0), (160.0, 96.0), (0.0, 96.0)):
        gl.glVertex3f(x, y, -0.5)
    gl.glEnd()
