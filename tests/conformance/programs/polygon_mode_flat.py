"""glPolygonMode(GL_LINE / GL_POINT) with glShadeModel(GL_FLAT): every edge (and every
vertex) of a polygon takes the colour of the POLYGON's provoking vertex -- the last vertex of
a triangle / quad / strip element, the first of a GL_POLYGON -- not the line rule (second
vertex of each segment).

Top row GL_LINE (width 2), bottom row GL_POINT (size 3); left to right: two triangles,
a quad, a GL_POLYGON, a triangle strip.  Every vertex has a distinct colour.
"""
SIZE = (160, 80)
DESCRIPTION = "flat-shaded polygon outlines / vertices take the polygon's provoking colour"


def shapes(gl, oy):
    pal = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 0.5, 0),
           (0.6, 0.6, 1)]

    def V(k, x, y):
        gl.glColor3f(*pal[k % len(pal)])
        gl.glVertex2f(x, y + oy)
    gl.glBegin(gl.GL_TRIANGLES)
    V(0, 4.25, 4.25); V(1, 26.25, 6.25); V(2, 10.25, 30.25)
    V(3, 30.25, 8.25); V(4, 34.25, 33.25); V(5, 14.25, 34.25)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    V(4, 42.25, 4.25); V(5, 68.25, 5.25); V(6, 70.25, 33.25); V(7, 44.25, 34.25)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for k, (x, y) in enumerate(((86.25, 4.25), (100.25, 6.25), (106.25, 20.25), (96.25, 34.25),
                                (82.25, 30.25))):
        V(k + 2, x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k, (x, y) in enumerate(((114.25, 4.25), (114.25, 34.25), (132.25, 6.25), (134.25, 33.25),
                                (154.25, 4.25), (155.25, 35.25))):
        V(k, x, y)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 160.0, 0.0, 80.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(2.0)
    shapes(gl, 40.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3.0)
    shapes(gl, 0.0)
