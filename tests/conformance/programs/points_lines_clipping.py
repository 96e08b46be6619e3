"""Clipping of wide points and wide lines (GL 2.1 section 2.12): a point is discarded when its
vertex is outside the clip volume -- even if its square would reach into the viewport --
and a line is clipped as a segment before it is widened (a wide line just outside the
window draws nothing; one whose segment is inside is drawn with its full width even where
it hangs over the edge).

Points of size 9 and lines of width 7 placed 1-3 px outside each of the four window edges
and beyond the near / far planes (drawn with glOrtho, so z outside [-1, 1] is outside), and
for comparison the same just inside.
"""
SIZE = (96, 96)
DESCRIPTION = "wide points / lines whose vertices are just outside the clip volume are discarded"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 96.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPointSize(9.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 0.3, 0.3)
    for x, y in ((-1.5, 20.5), (97.5, 30.5), (40.5, -2.5), (50.5, 98.5)):     # outside
        gl.glVertex2f(x, y)
    gl.glColor3f(0.3, 1.0, 0.3)
    for x, y in ((1.5, 60.5), (94.5, 70.5), (70.5, 1.5), (20.5, 94.5)):       # inside
        gl.glVertex2f(x, y)
    gl.glColor3f(0.3, 0.3, 1.0)
    gl.glVertex3f(48.5, 48.5, 1.5)        # beyond the near plane
    gl.glVertex3f(60.5, 48.5, -1.5)       # beyond the far plane
    gl.glVertex3f(36.5, 48.5, 0.9)        # inside
    gl.glEnd()

    gl.glLineWidth(7.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 0.3)
    gl.glVertex2f(10.5, -2.0)             # horizontal, 2 px below the window
    gl.glVertex2f(30.5, -2.0)
    gl.glVertex2f(-2.0, 80.5)             # vertical, 2 px left of the window
    gl.glVertex2f(-2.0, 90.5)
    gl.glColor3f(0.3, 1.0, 1.0)
    gl.glVertex2f(10.5, 94.5)             # horizontal, inside near the top edge
    gl.glVertex2f(30.5, 94.5)
    gl.glVertex2f(94.5, 10.5)             # vertical, inside near the right edge
    gl.glVertex2f(94.5, 30.5)
    gl.glColor3f(1.0, 0.3, 1.0)
    gl.glVertex2f(60.5, 20.5)             # crossing the right edge: clipped at x = 96
    gl.glVertex2f(120.5, 30.5)
    gl.glEnd()
