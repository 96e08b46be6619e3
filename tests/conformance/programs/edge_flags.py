"""glEdgeFlag with glPolygonMode: in GL_LINE mode an edge is drawn only if the edge flag of
its starting vertex is GL_TRUE; in GL_POINT mode a vertex is drawn only if its own edge
flag is GL_TRUE (GL 2.1 section 3.5.4).  The edge flag is current state (it stays set
after glEnd), and GL_FILL ignores it.

Top: GL_LINE, bottom: GL_POINT (size 3), right: GL_FILL of the same polygons.
Shapes: a GL_POLYGON with flags T F T F, a GL_TRIANGLES pair with one hidden edge each
(the "inner" edges of a quad made of two triangles), a GL_QUADS quad after glEdgeFlagv
re-enables the flag.
"""
SIZE = (160, 96)
DESCRIPTION = "glEdgeFlag hides polygon edges in LINE mode and vertices in POINT mode"


def shapes(gl, oy):
    def V(c, x, y):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y + oy)
    gl.glBegin(gl.GL_POLYGON)
    gl.glEdgeFlag(gl.GL_TRUE)
    V((1, 1, 1), 4.25, 4.25)
    gl.glEdgeFlag(gl.GL_FALSE)
    V((1, 0.5, 0), 29.25, 6.25)           # edge v1 -> v2 hidden
    gl.glEdgeFlag(gl.GL_TRUE)
    V((0, 1, 0.5), 30.25, 38.25)
    gl.glEdgeFlag(gl.GL_FALSE)
    V((0.5, 0, 1), 6.25, 40.25)           # edge v3 -> v0 hidden
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)           # the flag is still GL_FALSE here
    gl.glEdgeFlag(gl.GL_TRUE)
    V((1, 0, 0), 38.25, 4.25)
    V((0, 1, 0), 64.25, 4.25)
    gl.glEdgeFlag(gl.GL_FALSE)
    V((0, 0, 1), 64.25, 40.25)            # diagonal 64,40 -> 38,4 hidden
    V((1, 1, 0), 38.25, 4.25)             # diagonal 38,4 -> 64,40 hidden
    gl.glEdgeFlag(gl.GL_TRUE)
    V((0, 1, 1), 64.25, 40.25)
    V((1, 0, 1), 38.25, 40.25)
    gl.glEnd()
    gl.glEdgeFlagv([gl.GL_TRUE])
    gl.glBegin(gl.GL_QUADS)
    V((0.9, 0.9, 0.3), 72.25, 6.25)
    V((0.3, 0.9, 0.9), 94.25, 4.25)
    V((0.9, 0.3, 0.9), 96.25, 38.25)
    V((0.5, 0.5, 0.5), 74.25, 40.25)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 160.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    shapes(gl, 50.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3.0)
    shapes(gl, 2.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glTranslatef(100.0, 0.0, 0.0)
    gl.glScalef(0.6, 0.6, 1.0)
    shapes(gl, 30.0)
    gl.glEdgeFlag(gl.GL_TRUE)
