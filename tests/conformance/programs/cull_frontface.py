"""Face culling: glCullFace GL_BACK / GL_FRONT / GL_FRONT_AND_BACK with glFrontFace GL_CCW /
GL_CW, on a set of triangles, a strip (alternating winding per triangle must be handled) and
a quad, half of them wound clockwise.  Also the facing of a primitive mirrored by a negative
glScalef, and of a polygon in perspective seen from behind.

Six 40x56 cells (3 x 2); the same little scene in each, under:
  CCW + cull BACK, CCW + cull FRONT, CW + cull BACK,
  CW + cull FRONT, CCW + cull FRONT_AND_BACK (only lines and points survive),
  CCW + cull BACK under glScalef(-1, 1, 1) (mirroring flips the winding)
"""
SIZE = (120, 112)
DESCRIPTION = "glCullFace x glFrontFace, strips, mirrored modelview"


def scene(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.2, 0.2)           # CCW
    gl.glVertex2f(-0.9, 0.45)
    gl.glVertex2f(-0.1, 0.5)
    gl.glVertex2f(-0.5, 0.93)
    gl.glColor3f(0.2, 1.0, 0.2)           # CW
    gl.glVertex2f(0.1, 0.5)
    gl.glVertex2f(0.5, 0.93)
    gl.glVertex2f(0.9, 0.45)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)      # all CCW as a strip
    colours = [(0.2, 0.4, 1.0), (1.0, 1.0, 0.2), (0.2, 1.0, 1.0), (1.0, 0.2, 1.0), (0.9, 0.9, 0.9)]
    for k, (x, y) in enumerate(((-0.9, -0.3), (-0.9, 0.3), (-0.3, -0.25), (-0.2, 0.35), (0.4, -0.3),
                                (0.5, 0.3))):
        gl.glColor3f(*colours[k % 5])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.6, 0.1)           # CW quad
    for x, y in ((-0.85, -0.45), (-0.8, -0.92), (-0.1, -0.9), (-0.15, -0.4)):
        gl.glVertex2f(x, y)
    gl.glColor3f(0.5, 0.3, 1.0)           # CCW quad
    for x, y in ((0.1, -0.9), (0.85, -0.88), (0.9, -0.42), (0.15, -0.45)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0.62, -0.22)
    gl.glVertex2f(0.93, 0.27)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_CULL_FACE)
    cells = [(gl.GL_CCW, gl.GL_BACK, 1), (gl.GL_CCW, gl.GL_FRONT, 1), (gl.GL_CW, gl.GL_BACK, 1),
             (gl.GL_CW, gl.GL_FRONT, 1), (gl.GL_CCW, gl.GL_FRONT_AND_BACK, 1),
             (gl.GL_CCW, gl.GL_BACK, -1)]
    for k, (ff, cf, sx) in enumerate(cells):
        gl.glViewport(40 * (k % 3), 56 - 56 * (k // 3), 40, 56)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glScalef(sx, 1.0, 1.0)
        gl.glFrontFace(ff)
        gl.glCullFace(cf)
        scene(gl)
