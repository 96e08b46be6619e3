"""Flat shading after clipping: the clipped pieces keep the provoking vertex's colour even when
that vertex is clipped away.

Perspective camera (glFrustum, near 1).  Large flat-shaded triangles, a quad strip and a
GL_POLYGON reach from z = -4 to z = +1 (behind the eye), so they cross the near plane, and
their provoking vertices (last for triangles / quads, first for the polygon) are the ones
cut off.  A second group crosses the left / right / bottom viewport edges far outside the
window (x up to +-30 in NDC) with the provoking vertex outside.  Unlit, distinct colours.
"""
SIZE = (128, 128)
DESCRIPTION = "flat-shaded primitives crossing the near plane and the viewport edges"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_DEPTH_TEST)

    # crossing the near plane: the last vertex is behind the eye
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-3.1, 1.3, -4.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(-0.3, 2.9, -4.0)
    gl.glColor3f(0.2, 0.4, 1.0)          # provoking, clipped away
    gl.glVertex3f(-0.4, 0.3, 1.0)
    gl.glEnd()

    gl.glBegin(gl.GL_QUAD_STRIP)
    colours = [(1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 0.5, 0), (0.5, 1, 0.5), (0.9, 0.9, 0.9)]
    pts = [(0.4, 2.6, -3.0), (2.9, 2.7, -3.5), (0.5, 1.2, -1.5), (2.0, 1.1, -1.2),
           (0.6, 0.2, 0.5), (1.3, 0.1, 0.8)]
    for c, p in zip(colours, pts):
        gl.glColor3f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()

    gl.glBegin(gl.GL_POLYGON)
    gl.glColor3f(0.3, 0.8, 0.3)          # provoking (first), behind the eye
    gl.glVertex3f(0.1, -0.6, 0.9)
    gl.glColor3f(0.9, 0.1, 0.1)
    gl.glVertex3f(-2.7, -1.1, -3.2)
    gl.glColor3f(0.1, 0.1, 0.9)
    gl.glVertex3f(-2.2, -2.9, -3.9)
    gl.glColor3f(0.9, 0.9, 0.1)
    gl.glVertex3f(0.7, -3.1, -3.6)
    gl.glEnd()

    # crossing the viewport edges in a second, orthographic pass
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(0.6, 0.3, 0.0)
    gl.glVertex2f(0.55, -0.55)
    gl.glColor3f(0.0, 0.6, 0.6)
    gl.glVertex2f(0.95, -0.62)
    gl.glColor3f(1.0, 0.6, 0.8)          # provoking, far outside on the right
    gl.glVertex2f(30.3, -0.97)
    gl.glColor3f(0.4, 0.0, 0.8)          # provoking of the second triangle, far below
    gl.glVertex2f(0.71, -27.9)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.2, 0.2, 0.2)
    gl.glVertex2f(-0.52, -0.37)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glVertex2f(-0.61, -0.93)
    gl.glColor3f(0.95, 0.75, 0.1)        # provoking, far outside on the left
    gl.glVertex2f(-25.7, -0.71)
    gl.glEnd()
