"""glBlendFunc: GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA over a coloured background, GL_ONE /
GL_ONE additive (saturating), GL_DST_COLOR / GL_ZERO (multiplicative), GL_ZERO /
GL_SRC_COLOR, GL_ONE_MINUS_DST_COLOR / GL_ZERO (inversion) and overlapping translucent quads
drawn back to front with depth test on and depth writes off (the order matters).

Background: four vertical colour bars.  Then, left to right in 32-px columns and rows:
  row 0 (top): three overlapping alpha quads (red 0.5, green 0.4, blue 0.7), in order
  row 1: additive quads (ONE, ONE) saturating to white where they overlap
  row 2: DST_COLOR/ZERO with a smooth gradient, ZERO/SRC_COLOR, ONE_MINUS_DST_COLOR/ZERO
  row 3: SRC_ALPHA/ONE_MINUS_SRC_ALPHA with per-vertex alpha (smooth)
"""
SIZE = (128, 128)
DESCRIPTION = "blend functions: alpha, additive, multiplicative, inversion, ordered translucency"


def quad(gl, x0, y0, x1, y1, c, z=0.0):
    gl.glColor4f(*c)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x0, y0, z)
    gl.glVertex3f(x1, y0, z)
    gl.glVertex3f(x1, y1, z)
    gl.glVertex3f(x0, y1, z)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    bars = [(0.9, 0.9, 0.9, 1.0), (0.2, 0.3, 0.8, 1.0), (0.9, 0.6, 0.1, 1.0), (0.1, 0.1, 0.1, 1.0)]
    for k, c in enumerate(bars):
        quad(gl, 32 * k, 0, 32 * k + 32, 128, c, -5.0)

    gl.glEnable(gl.GL_BLEND)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(gl, 6.3, 98.3, 70.3, 124.3, (1.0, 0.0, 0.0, 0.5), -3.0)
    quad(gl, 30.6, 102.6, 94.6, 120.6, (0.0, 1.0, 0.0, 0.4), -2.0)
    quad(gl, 54.2, 96.2, 122.2, 116.2, (0.0, 0.0, 1.0, 0.7), -1.0)

    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    quad(gl, 4.4, 68.4, 60.4, 92.4, (0.6, 0.1, 0.1, 1.0))
    quad(gl, 36.4, 66.4, 92.4, 90.4, (0.1, 0.6, 0.1, 1.0))
    quad(gl, 68.4, 70.4, 124.4, 94.4, (0.1, 0.1, 0.6, 1.0))

    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBlendFunc(gl.GL_DST_COLOR, gl.GL_ZERO)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glVertex2f(2.3, 36.3)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glVertex2f(62.3, 36.3)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glVertex2f(62.3, 60.3)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glVertex2f(2.3, 60.3)
    gl.glEnd()
    gl.glBlendFunc(gl.GL_ZERO, gl.GL_SRC_COLOR)
    quad(gl, 66.3, 36.3, 94.3, 60.3, (0.5, 0.8, 1.0, 1.0))
    gl.glBlendFunc(gl.GL_ONE_MINUS_DST_COLOR, gl.GL_ZERO)
    quad(gl, 98.3, 36.3, 126.3, 60.3, (1.0, 1.0, 1.0, 1.0))

    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.9, 0.1, 0.6, 0.0)
    gl.glVertex2f(2.3, 4.3)
    gl.glColor4f(0.9, 0.1, 0.6, 1.0)
    gl.glVertex2f(126.3, 4.3)
    gl.glColor4f(0.1, 0.9, 0.6, 1.0)
    gl.glVertex2f(126.3, 30.3)
    gl.glColor4f(0.1, 0.9, 0.6, 0.0)
    gl.glVertex2f(2.3, 30.3)
    gl.glEnd()
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDisable(gl.GL_BLEND)
