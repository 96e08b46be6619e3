"""glShadeModel(GL_SMOOTH) colour interpolation on every primitive type, unlit.

3x3 cells of 40x40 px:
  row 0: GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN
  row 1: GL_QUADS (colours alternate bright / black around each quad, so the diagonal the
         quad is split along is visible), GL_QUAD_STRIP (same idea), GL_POLYGON (pentagon,
         a fan around v0, colours chosen so that the split shows)
  row 2: smooth GL_LINES, GL_LINE_STRIP (width 1 and 3), GL_POINTS of size 4
Also perspective-correct interpolation: the middle-row quads are drawn under a frustum with
their vertices at different depths.
"""
SIZE = (120, 120)
DESCRIPTION = "smooth colour interpolation on all primitive types (quad diagonal, polygon fan)"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 3.0, 0.0, 3.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_SMOOTH)

    def V(c, x, y, z=0.0):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, z)

    R, G, B, Y, K, W = (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 0, 0), (1, 1, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    V(R, 0.05, 2.06); V(G, 0.93, 2.11); V(B, 0.48, 2.94)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    V(R, 1.06, 2.07); V(G, 1.08, 2.93); V(B, 1.52, 2.09); V(Y, 1.49, 2.91); V(W, 1.94, 2.12); V(K, 1.91, 2.88)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    V(W, 2.5, 2.5); V(R, 2.93, 2.07); V(G, 2.94, 2.93); V(B, 2.06, 2.92); V(Y, 2.07, 2.08); V(R, 2.93, 2.07)
    gl.glEnd()

    # quads under a perspective frustum (cells of the middle row)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 2.5, -1.5, 1.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, -1.25)
    gl.glScalef(1.25, 1.25, 1.0)
    gl.glBegin(gl.GL_QUADS)
    V(R, -0.44, -0.46, 0.0); V(K, 0.43, -0.44, -0.9); V(G, 0.44, 0.44, -0.5); V(K, -0.45, 0.43, 0.0)
    gl.glEnd()
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)

    gl.glBegin(gl.GL_QUAD_STRIP)
    V(R, 1.07, 1.93); V(K, 1.06, 1.07); V(K, 1.49, 1.92); V(G, 1.51, 1.08); V(B, 1.93, 1.91); V(K, 1.92, 1.06)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    V(K, 2.5, 1.06); V(R, 2.94, 1.4); V(K, 2.8, 1.93); V(G, 2.2, 1.94); V(K, 2.06, 1.4)
    gl.glEnd()

    gl.glBegin(gl.GL_LINES)
    V(R, 0.06, 0.1); V(B, 0.94, 0.1)
    V(G, 0.1, 0.3); V(W, 0.9, 0.95)
    gl.glEnd()
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    V(R, 1.1, 0.2); V(G, 1.9, 0.3); V(B, 1.2, 0.8)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(4.0)
    gl.glBegin(gl.GL_POINTS)
    V(R, 2.2, 0.2); V(G, 2.5, 0.5); V(B, 2.8, 0.8); V(Y, 2.2, 0.8)
    gl.glEnd()
