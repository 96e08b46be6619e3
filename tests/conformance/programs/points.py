"""GL_POINTS: glPointSize 1, 2, 3, 4, 4.5 and 7, flat and smooth colour, points with depth,
under perspective, near the viewport edges (a point whose centre is inside the viewport but
whose square hangs over the edge is drawn partially; points whose centre is outside are in
points_lines_clipping.py), and points inside glBegin blocks with changing colours.

Point centres sit at pixel centres for odd sizes and on pixel corners for even ones, so that
no square edge passes through a pixel centre (size 4.5 -> a 5x5 footprint).
"""
SIZE = (128, 96)
DESCRIPTION = "points of sizes 1..7, colours, perspective, viewport edges"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    sizes = [(1.0, 0.5), (2.0, 0.0), (3.0, 0.5), (4.0, 0.0), (4.5, 0.5), (7.0, 0.5)]
    for row, (size, off) in enumerate(sizes):
        gl.glPointSize(size)
        y = 88 - 12 * row + off
        gl.glBegin(gl.GL_POINTS)
        for k in range(12):
            gl.glColor3f(k / 11.0, 1.0 - k / 11.0, 0.5 * (row % 2))
            gl.glVertex2f(6 + 10 * k + off, y)
        gl.glEnd()

    # viewport-edge points: centre inside, partially drawn
    gl.glPointSize(6.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(1.0, 10.0)        # centre inside, left 2 columns cut
    gl.glVertex2f(127.0, 10.0)
    gl.glVertex2f(60.0, 95.0)
    gl.glEnd()

    # perspective points with depth test: sizes are in pixels, not scaled by distance
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glViewport(20, 0, 88, 24)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -0.3, 0.3, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPointSize(5.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(9):
        gl.glColor3f(0.3 + 0.07 * k, 0.3, 1.0 - 0.1 * k)
        gl.glVertex3f(-2.0 + 0.5 * k + 0.013, 0.011, -2.0 - 0.4 * k)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(0.013, 0.011, -5.0)       # behind the 5th point -> hidden where overlapping
    gl.glEnd()
