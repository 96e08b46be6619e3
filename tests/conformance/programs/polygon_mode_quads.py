"""glPolygonMode(GL_LINE / GL_POINT) on GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, a
GL_TRIANGLE_STRIP and glRect-free quads: only the edges of the primitive are drawn, never
the diagonals that split quads and polygons into triangles (GL's edge flags), and each
vertex is drawn once in GL_POINT mode.  (glEdgeFlag is in edge_flags.py.)

Top half: GL_LINE; bottom half: GL_POINT (size 2); left to right: a quad, a quad strip of
3 quads, a hexagonal GL_POLYGON, a triangle strip (its inner edges ARE edges).
"""
SIZE = (128, 96)
DESCRIPTION = "polygon mode LINE / POINT on quads, quad strips, polygons (no split diagonals)"


def shapes(gl, oy):
    def V(c, x, y):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y + oy)
    gl.glBegin(gl.GL_QUADS)
    V((1, 0, 0), 3.25, 4.25); V((0, 1, 0), 26.25, 6.25); V((0, 0, 1), 28.25, 40.25); V((1, 1, 0), 5.25, 38.25)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k, (x, y) in enumerate(((34.25, 40.25), (34.25, 4.25), (44.25, 36.25), (46.25, 6.25),
                                (54.25, 40.25), (58.25, 4.25), (63.25, 38.25), (62.25, 8.25))):
        V((k / 7.0, 1 - k / 7.0, 0.5), x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for k, (x, y) in enumerate(((76.25, 4.25), (88.25, 6.25), (94.25, 22.25), (88.25, 39.25),
                                (74.25, 40.25), (68.25, 22.25))):
        V((1, k / 5.0, 1 - k / 5.0), x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k, (x, y) in enumerate(((99.25, 4.25), (99.25, 40.25), (110.25, 6.25), (112.25, 38.25),
                                (122.25, 4.25), (124.25, 40.25))):
        V((0.3, k / 5.0, 1), x, y)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    shapes(gl, 50.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(2.0)
    shapes(gl, 2.0)
