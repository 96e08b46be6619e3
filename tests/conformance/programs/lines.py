"""GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP, glLineWidth 1 and 3, horizontal, vertical,
diagonal (45 degrees and shallow / steep), very short lines, with flat and smooth colour.

Endpoints sit at pixel centres (+ a quarter pixel along the minor axis) so that the
fragments GL's diamond-exit rule produces are unambiguous.
  rows 0-1: width 1 / width 3 GL_LINES: horizontal, vertical, 45-degree, shallow, steep,
            short (2 px and 1 px long)
  row 2: GL_LINE_STRIP zig-zag, smooth colours, width 1 and 3
  row 3: GL_LINE_LOOP pentagon, flat (each segment the colour of its second vertex; the
         closing segment that of the first vertex) and smooth
"""

import math

SIZE = (128, 128)
DESCRIPTION = "lines: strips, loops, widths 1 and 3, all directions, flat and smooth"


def segs(gl, y0):
    pal = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1),
           (1, 0.5, 0), (0.5, 0.5, 1), (0.3, 1, 0.3), (1, 0.3, 0.6), (0.6, 0.6, 0.6)]
    S = [((3.5, 3.75), (27.5, 3.75)), ((32.25, 2.5), (32.25, 26.5)),
         ((38.5, 2.5), (60.5, 24.5)), ((66.5, 4.75), (94.5, 14.75)),
         ((100.75, 2.5), (108.75, 26.5)), ((114.5, 6.75), (116.5, 6.75)),
         ((120.5, 10.75), (121.5, 10.75)), ((114.25, 18.5), (114.25, 19.5))]
    gl.glBegin(gl.GL_LINES)
    for k, (a, b) in enumerate(S):
        gl.glColor3f(*pal[(2 * k) % 12])
        gl.glVertex2f(a[0], a[1] + y0)
        gl.glColor3f(*pal[(2 * k + 1) % 12])
        gl.glVertex2f(b[0], b[1] + y0)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_SMOOTH)
    segs(gl, 96.0)
    gl.glLineWidth(3.0)
    gl.glShadeModel(gl.GL_FLAT)
    segs(gl, 64.0)

    gl.glShadeModel(gl.GL_SMOOTH)
    for k, w in enumerate((1.0, 3.0)):
        gl.glLineWidth(w)
        gl.glBegin(gl.GL_LINE_STRIP)
        for j in range(7):
            gl.glColor3f(j / 6.0, 1.0 - j / 6.0, 0.5)
            gl.glVertex2f(4.5 + 64 * k + 9 * j, 36.75 + (20 if j % 2 else 0))
        gl.glEnd()
    gl.glLineWidth(1.0)
    for k, shade in enumerate((gl.GL_FLAT, gl.GL_SMOOTH)):
        gl.glShadeModel(shade)
        gl.glBegin(gl.GL_LINE_LOOP)
        for j in range(5):
            a = 2 * math.pi * j / 5 + 0.3
            gl.glColor3f(*((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1))[j])
            gl.glVertex2f(math.floor(32 + 64 * k + 26 * math.cos(a)) + 0.5,
                          math.floor(16 + 13 * math.sin(a)) + 0.5)
        gl.glEnd()
