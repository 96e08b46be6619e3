"""glMaterial between glBegin and glEnd (allowed by GL 1.x): per-vertex material changes.

A lit quad strip whose diffuse material changes at every vertex pair, a triangle fan whose
emission changes per vertex, and a triangle strip whose specular/shininess change mid-strip.
The material set by the last call stays current after glEnd (drawn last: a quad with no
glMaterial call of its own).
"""
SIZE = (128, 128)
DESCRIPTION = "glMaterialfv inside glBegin/glEnd changes the material per vertex"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 4.0, 0.0, 4.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.4, 1.0, 0.0])
    F = gl.GL_FRONT
    gl.glNormal3f(0.0, 0.0, 1.0)

    gl.glBegin(gl.GL_QUAD_STRIP)
    cols = [(0.9, 0.1, 0.1), (0.9, 0.8, 0.1), (0.1, 0.9, 0.2), (0.1, 0.3, 0.9), (0.7, 0.1, 0.8)]
    for j, c in enumerate(cols):
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [c[0], c[1], c[2], 1.0])
        x = 0.2 + 0.9 * j
        gl.glVertex2f(x, 3.8)
        gl.glVertex2f(x, 2.8)
    gl.glEnd()

    gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.3, 0.3, 0.3, 1.0])
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glMaterialfv(F, gl.GL_EMISSION, [0.5, 0.5, 0.5, 1.0])
    gl.glVertex2f(1.0, 1.6)
    for k, e in enumerate(((0.6, 0.0, 0.0), (0.0, 0.6, 0.0), (0.0, 0.0, 0.6), (0.6, 0.0, 0.6))):
        gl.glMaterialfv(F, gl.GL_EMISSION, [e[0], e[1], e[2], 1.0])
        gl.glVertex2f((0.1, 1.9, 1.9, 0.1)[k], (0.7, 0.7, 2.5, 2.5)[k])
    gl.glEnd()

    gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for j in range(6):
        if j == 2:
            gl.glMaterialfv(F, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
            gl.glMaterialf(F, gl.GL_SHININESS, 2.0)
        gl.glNormal3f(0.3 * (j - 2.5), 0.2, 1.0)
        gl.glVertex2f(2.2 + 0.33 * j, 2.5 if j % 2 else 0.7)
    gl.glEnd()

    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.2, 0.1), (3.8, 0.1), (3.8, 0.5), (0.2, 0.5)):
        gl.glVertex2f(x, y)
    gl.glEnd()
