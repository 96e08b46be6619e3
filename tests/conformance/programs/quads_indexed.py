"""GL_QUADS, GL_QUAD_STRIP and GL_POLYGON drawn with glDrawElements versus glDrawArrays, smooth
(the split diagonal shows through red / black / green / black corner colours) and flat (the
provoking vertex).

llvmpipe (the reference) splits a quad along v0-v2 when it is drawn with glBegin/glEnd or
glDrawArrays, but along v1-v3 when it is drawn with glDrawElements (indexed quads are
decomposed when the index buffer is translated).  Columns: GL_QUADS, GL_QUAD_STRIP,
GL_POLYGON; rows: glDrawElements smooth, glDrawArrays smooth, glDrawElements flat.
"""
import numpy as np

SIZE = (96, 96)
DESCRIPTION = "indexed vs non-indexed quads / quad strips / polygons: split diagonal and provoking vertex"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 3.0, 0.0, 3.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    R, K, G, B, Y = (1, 0, 0), (0, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)
    quad_p = [(0.05, 0.06), (0.93, 0.08), (0.94, 0.92), (0.07, 0.94)]
    quad_c = [R, K, G, K]
    strip_p = [(0.06, 0.93), (0.07, 0.07), (0.5, 0.91), (0.52, 0.06), (0.94, 0.94), (0.93, 0.08)]
    strip_c = [R, K, K, G, B, Y]
    poly_p = [(0.5, 0.05), (0.95, 0.4), (0.8, 0.94), (0.2, 0.95), (0.06, 0.45)]
    poly_c = [K, R, K, G, B]
    shapes = [(gl.GL_QUADS, quad_p, quad_c), (gl.GL_QUAD_STRIP, strip_p, strip_c),
              (gl.GL_POLYGON, poly_p, poly_c)]
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    for row, (indexed, shade) in enumerate(((True, gl.GL_SMOOTH), (False, gl.GL_SMOOTH),
                                            (True, gl.GL_FLAT))):
        gl.glShadeModel(shade)
        for col, (mode, pts, cols) in enumerate(shapes):
            if shade == gl.GL_FLAT:
                cols = [R, G, B, Y, (1, 0, 1), (0, 1, 1)][:len(pts)]
            pos = np.array([(x + col, y + 2 - row) for x, y in pts], np.float32)
            c = np.array(cols, np.float32)
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
            gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
            if indexed:
                gl.glDrawElements(mode, len(pts), gl.GL_UNSIGNED_INT, np.arange(len(pts), dtype=np.uint32))
            else:
                gl.glDrawArrays(mode, 0, len(pts))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
