"""Colour-material state tracking: while GL_COLOR_MATERIAL is enabled the tracked material
parameter IS the current colour, so it keeps that value after glDisable(GL_COLOR_MATERIAL)
(GL 2.1 section 2.14.3); glEnable(GL_COLOR_MATERIAL) itself copies the current colour in, and
glMaterial on a tracked parameter while enabled is overridden by the current colour.

Five lit quads (unit normal, white directional light), left to right / top to bottom:
  1  glColor(0.9, 0.2, 0.1), enable CM (AMBIENT_AND_DIFFUSE), draw             -> orange-red
  2  disable CM, glColor(0.1, 0.1, 0.9) (no effect on lighting), draw          -> still red
  3  glColor(0.1, 0.8, 0.2) while disabled, then glEnable(CM) with no glColor, draw -> green
  4  CM enabled, glMaterialfv(GL_DIFFUSE, blue) is overridden by the colour    -> green
  5  glColorMaterial(GL_FRONT, GL_EMISSION) switches the tracked parameter; the old ones keep
     the last colour, the emission follows glColor(0.3, 0.0, 0.3)
"""
SIZE = (128, 128)
DESCRIPTION = "material keeps the tracked colour after glDisable(GL_COLOR_MATERIAL)"


def quad(gl, x, y):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glVertex2f(x + 0.9 * dx, y + 0.9 * dy)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 3.0, 0.0, 2.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)

    gl.glColor3f(0.9, 0.2, 0.1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    quad(gl, 0.05, 1.05)

    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.1, 0.1, 0.9)
    quad(gl, 1.05, 1.05)

    gl.glColor3f(0.1, 0.8, 0.2)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    quad(gl, 2.05, 1.05)

    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.0, 0.0, 1.0, 1.0])
    quad(gl, 0.05, 0.05)

    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glColor3f(0.3, 0.0, 0.3)
    quad(gl, 1.05, 0.05)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
