"""Smooth-shaded GL_QUADS and GL_QUAD_STRIP in draws that need clipping.

Each quad has colours red / black / green / black at v0..v3, so its split diagonal is
visible.  llvmpipe (the reference) splits quads along v0-v2 when nothing in the draw needs
clipping, but when some vertex of the draw needs the clipper -- behind the near plane, or
outside the viewport's side planes -- Mesa's draw module decomposes the quads into
(v0 v1 v3) (v1 v2 v3), i.e. along v1-v3, and that for every quad of the draw, including
those entirely visible.  A "draw" is Mesa's vertex batch: consecutive glBegin/glEnd pairs
with no state change in between are one draw.  (GL leaves the decomposition to the
implementation; this program pins down the reference's choice.)
Left: one glBegin(GL_QUADS) with an unclipped quad and a quad whose v3 is behind the eye.
Middle: two separate glBegin/glEnd quads (no state change between), the second reaching
past the right edge of the viewport (ortho).
Right: a GL_QUAD_STRIP whose last pair crosses the near plane (quad strips split the same
way on both paths).
The same kind of quads with nothing clipped are in smooth_primitives.py.
"""
SIZE = (192, 64)
DESCRIPTION = "smooth quads / quad strips in draws crossing the near plane (split diagonal)"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    R, K, G, B = (1, 0, 0), (0, 0, 0), (0, 1, 0), (0, 0, 1)

    gl.glViewport(0, 0, 64, 64)
    gl.glBegin(gl.GL_QUADS)
    for c, p in zip((R, K, G, K, R, K, G, K),
                    ((-0.9, -0.9, -1.1), (-0.1, -0.9, -1.5), (-0.1, 0.9, -1.3), (-0.9, 0.9, -1.1),
                     (0.1, -0.9, -1.1), (0.9, -0.9, -1.5), (0.9, 0.9, -1.3), (0.3, 0.3, -0.5))):
        gl.glColor3f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()

    gl.glViewport(64, 0, 64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 2.0, -1.0, 1.0, -1.0, 1.0)
    for x0, x1 in ((0.05, 0.93), (1.06, 2.7)):
        gl.glBegin(gl.GL_QUADS)
        for c, (x, y) in zip((R, K, G, K), ((x0, -0.9), (x1, -0.92), (x1, 0.91), (x0, 0.93))):
            gl.glColor3f(*c)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)

    gl.glViewport(128, 0, 64, 64)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for c, p in zip((R, K, K, G, B, K), ((-0.9, 0.9, -1.2), (-0.9, -0.9, -1.4), (0.1, 0.8, -1.6),
                                         (0.0, -0.9, -1.3), (0.3, 0.2, -0.6), (0.9, -0.7, -1.2))):
        gl.glColor3f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
