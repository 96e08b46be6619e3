"""Coplanar decals with glPolygonOffset(0, -units): a smaller quad lying in the plane of a
larger one (same modelview, different vertices) pulled forward by units only (factor 0)
must win the GL_LESS depth test everywhere.  This needs the depth of both quads to be the
same plane up to float rounding -- depth interpolated from the exact (unsnapped) vertex
positions -- since under perspective a steep plane's depth changes by many depth-buffer
steps per 1/256 pixel.

Three tilted quads in perspective with decals at units -4, -2 and a GL_TRIANGLE_FAN decal
at -3.
"""

import math

SIZE = (144, 64)
DESCRIPTION = "coplanar decal quads with glPolygonOffset(0, -n) under perspective"


def quad(gl, s, c, dx=0.0, dy=0.0):
    gl.glColor3f(*c)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-s, -s), (s, -s), (s, s), (-s, s)):
        gl.glVertex3f(x + dx, y + dy, 0.0)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    for k, (units, tilt) in enumerate(((-4.0, -55.0), (-2.0, -40.0), (-3.0, -65.0))):
        gl.glViewport(48 * k, 0, 48, 64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(40.0, 0.75, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -4.5)
        gl.glRotatef(tilt, 1.0, 0.0, 0.0)
        gl.glRotatef(20.0 * (k - 1), 0.0, 0.0, 1.0)
        quad(gl, 1.2, (0.3, 0.5, 0.9))
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(0.0, units)
        if k < 2:
            quad(gl, 0.6, (0.9, 0.8, 0.2), 0.1, -0.2)
        else:
            gl.glColor3f(0.2, 0.9, 0.4)
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            gl.glVertex3f(0.05, 0.03, 0.0)
            for j in range(9):
                a = 2 * math.pi * j / 8
                gl.glVertex3f(0.05 + 0.8 * math.cos(a), 0.03 + 0.8 * math.sin(a), 0.0)
            gl.glEnd()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
