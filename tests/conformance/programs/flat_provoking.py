"""glShadeModel(GL_FLAT): the provoking vertex of every primitive type, unlit, every vertex
a distinct colour (GL 2.1 table 2.12: the last vertex of each triangle / strip triangle /
fan triangle / quad / quad-strip quad, the FIRST vertex of a GL_POLYGON), also for lines
(the second vertex of each segment).

3x3 cells of 40x40 px (glOrtho in units of cells):
  row 0: GL_TRIANGLES (2 triangles), GL_TRIANGLE_STRIP (4 triangles), GL_TRIANGLE_FAN (4)
  row 1: GL_QUADS (2 quads), GL_QUAD_STRIP (3 quads), GL_POLYGON (hexagon)
  row 2: GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP (width 3)
Vertex coordinates avoid pixel centres.
"""
SIZE = (120, 120)
DESCRIPTION = "flat shading: provoking vertex for all primitive types"

PALETTE = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0), (1.0, 0.0, 1.0),
           (0.0, 1.0, 1.0), (1.0, 0.5, 0.0), (0.5, 0.0, 1.0), (0.6, 0.6, 0.6), (0.0, 0.5, 0.25),
           (0.5, 0.25, 0.0), (1.0, 0.75, 0.8)]


def prim(gl, mode, pts, ox, oy):
    gl.glBegin(mode)
    for k, (x, y) in enumerate(pts):
        gl.glColor3f(*PALETTE[k % len(PALETTE)])
        gl.glVertex2f(ox + x, oy + y)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 3.0, 0.0, 3.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_FLAT)
    top, mid, bot = 2.0, 1.0, 0.0
    prim(gl, gl.GL_TRIANGLES, [(0.07, 0.08), (0.91, 0.13), (0.12, 0.52),
                               (0.93, 0.31), (0.88, 0.92), (0.21, 0.87)], 0.0, top)
    prim(gl, gl.GL_TRIANGLE_STRIP, [(0.06, 0.11), (0.09, 0.89), (0.31, 0.07), (0.33, 0.93),
                                    (0.62, 0.12), (0.64, 0.86)], 1.0, top)
    prim(gl, gl.GL_TRIANGLE_FAN, [(0.51, 0.49), (0.93, 0.12), (0.91, 0.88), (0.47, 0.93),
                                  (0.08, 0.61), (0.11, 0.09)], 2.0, top)
    prim(gl, gl.GL_QUADS, [(0.06, 0.07), (0.44, 0.11), (0.41, 0.89), (0.09, 0.92),
                           (0.56, 0.31), (0.94, 0.09), (0.91, 0.68), (0.61, 0.93)], 0.0, mid)
    prim(gl, gl.GL_QUAD_STRIP, [(0.07, 0.91), (0.08, 0.07), (0.33, 0.87), (0.36, 0.13),
                                (0.62, 0.93), (0.66, 0.08), (0.93, 0.89), (0.92, 0.11)], 1.0, mid)
    prim(gl, gl.GL_POLYGON, [(0.31, 0.06), (0.71, 0.08), (0.93, 0.49), (0.72, 0.92),
                             (0.28, 0.91), (0.07, 0.52)], 2.0, mid)
    gl.glLineWidth(3.0)
    prim(gl, gl.GL_LINES, [(0.1, 0.2), (0.9, 0.2), (0.2, 0.4), (0.8, 0.9),
                           (0.15, 0.9), (0.15, 0.45)], 0.0, bot)
    prim(gl, gl.GL_LINE_STRIP, [(0.1, 0.1), (0.9, 0.15), (0.5, 0.5), (0.9, 0.9),
                                (0.1, 0.85)], 1.0, bot)
    prim(gl, gl.GL_LINE_LOOP, [(0.2, 0.15), (0.85, 0.25), (0.75, 0.85), (0.15, 0.7)], 2.0, bot)
