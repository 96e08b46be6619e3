"""glColorMask, GL_SCISSOR_TEST (drawing and glClear), and glViewport sub-rectangles
(including viewports partly outside the window and non-square ones).

  - the window is cleared grey, then a scissored glClear paints a red box
  - glColorMask(1, 0, 0, 1), (0, 1, 1, 1) and (0, 0, 0, 0) over a white quad / a cleared box
  - a scissor rectangle clipping a smooth triangle
  - the same unit-square scene (a coloured triangle fan with a frame of lines) in
    viewports: 40x24 at (4, 4), 24x40 at (50, 2), one hanging off the right edge
    (x = 108, width 40) and one off the bottom (y = -12)
"""
SIZE = (128, 128)
DESCRIPTION = "colour mask, scissor (draw and clear), viewport sub-rectangles"


def unit_scene(gl):
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(0.03, 0.05)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(0.9, -0.8)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(0.85, 0.9)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(-0.8, 0.8)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex2f(-0.9, -0.85)
    gl.glEnd()
    gl.glColor3f(0.9, 0.6, 0.1)
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((-0.93, -0.93), (0.93, -0.93), (0.93, 0.93), (-0.93, 0.93)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glClearColor(0.3, 0.3, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 70, 30, 54)
    gl.glClearColor(0.8, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()

    def quad(x0, y0, x1, y1):
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_TRUE)
    quad(8.3, 74.3, 60.3, 96.3)            # over red and grey: only R changes
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    quad(8.3, 100.3, 60.3, 120.3)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glColor3f(0.0, 0.0, 1.0)
    quad(20.3, 80.3, 30.3, 110.3)          # nothing written
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)

    # scissored clear under a colour mask: only blue is cleared
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(36, 110, 20, 14)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glClearColor(0.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)

    # scissored smooth triangle
    gl.glScissor(70, 80, 40, 30)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(64.2, 70.3)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(125.1, 76.8)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(90.4, 124.6)
    gl.glEnd()
    gl.glDisable(gl.GL_SCISSOR_TEST)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    for vp in ((4, 4, 40, 24), (50, 2, 24, 40), (108, 20, 40, 40), (80, -12, 24, 30)):
        gl.glViewport(*vp)
        unit_scene(gl)
