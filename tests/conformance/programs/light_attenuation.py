"""Constant, linear and quadratic attenuation of a positional light, and attenuation set on a
directional light (ignored: GL attenuates positional lights only).

Four horizontal bands (128x32 each), each a 32x8-cell lit plane z = 0 seen head-on through
glOrtho, with the light 0.6 above the plane at the band's left third:
  band 0 (top)  k = (2.0, 0, 0)         constant only (uniform dimming)
  band 1        k = (0.4, 1.5, 0)       linear
  band 2        k = (0.3, 0, 2.5)       quadratic
  band 3        directional (-0.4, 0.2, 1, 0) with k = (3, 2, 1): must look unattenuated
The light's ambient is non-zero, so the attenuation of the ambient term is visible too.
"""
SIZE = (128, 128)
DESCRIPTION = "GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION on a positional light; ignored on a directional one"


def plane(gl, nx, ny, x0, x1, y0, y1):
    gl.glNormal3f(0.0, 0.0, 1.0)
    for i in range(ny):
        ya = y0 + (y1 - y0) * i / ny
        yb = y0 + (y1 - y0) * (i + 1) / ny
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(nx + 1):
            x = x0 + (x1 - x0) * j / nx
            gl.glVertex3f(x, yb, 0.0)
            gl.glVertex3f(x, ya, 0.0)
        gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.02, 0.02, 0.02, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.8, 0.7, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
    L = gl.GL_LIGHT0
    gl.glLightfv(L, gl.GL_AMBIENT, [0.10, 0.05, 0.15, 1.0])
    gl.glLightfv(L, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    gl.glLightfv(L, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    bands = [((2.0, 0.0, 0.0), [-2.3, 0.07, 0.6, 1.0]),
             ((0.4, 1.5, 0.0), [-2.3, 0.07, 0.6, 1.0]),
             ((0.3, 0.0, 2.5), [-2.3, 0.07, 0.6, 1.0]),
             ((3.0, 2.0, 1.0), [-0.4, 0.2, 1.0, 0.0])]
    for b, (k, pos) in enumerate(bands):
        gl.glViewport(0, 96 - 32 * b, 128, 32)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-4.0, 4.0, -1.0, 1.0, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glLightfv(L, gl.GL_POSITION, pos)
        gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, k[0])
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, k[1])
        gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, k[2])
        plane(gl, 32, 8, -4.0, 4.0, -1.0, 1.0)
