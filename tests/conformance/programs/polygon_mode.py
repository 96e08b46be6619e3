"""glPolygonMode on triangles: GL_LINE and GL_POINT for the front, the back or both faces,
with culling interplay (culling happens before the polygon mode applies), smooth colour, line width 2 and point size 3.

Four 64x64 viewports, each with a front-facing (CCW) and a back-facing (CW) triangle pair
and a triangle fan:
  top-left:     FRONT_AND_BACK GL_LINE (smooth colours on the edges)
  top-right:    FRONT GL_LINE, BACK GL_POINT (size 3)
  bottom-left:  FRONT GL_FILL, BACK GL_LINE width 2 (smooth; flat shading of polygon
                outlines is in polygon_mode_flat.py)
  bottom-right: FRONT_AND_BACK GL_LINE with GL_CULL_FACE(GL_BACK): back outlines vanish
Vertices sit at pixel centres + 0.25 so that edges and points do not straddle pixel centres.
"""
SIZE = (128, 128)
DESCRIPTION = "glPolygonMode LINE / POINT per face on triangles, with culling"


def scene(gl):
    def V(c, x, y):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glBegin(gl.GL_TRIANGLES)
    V((1, 0, 0), 4.75, 34.75)
    V((0, 1, 0), 28.75, 36.75)
    V((0, 0, 1), 12.75, 59.75)            # CCW
    V((1, 1, 0), 34.75, 38.75)
    V((0, 1, 1), 44.75, 60.75)
    V((1, 0, 1), 59.75, 40.75)            # CW
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    V((1, 1, 1), 30.75, 16.75)
    V((1, 0.5, 0), 8.75, 4.75)
    V((0, 0.5, 1), 54.75, 3.75)
    V((0.5, 1, 0), 58.75, 26.75)
    V((1, 0, 0.5), 36.75, 30.75)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    FB, F, B = gl.GL_FRONT_AND_BACK, gl.GL_FRONT, gl.GL_BACK

    gl.glViewport(0, 64, 64, 64)
    gl.glPolygonMode(FB, gl.GL_LINE)
    scene(gl)

    gl.glViewport(64, 64, 64, 64)
    gl.glPolygonMode(F, gl.GL_LINE)
    gl.glPolygonMode(B, gl.GL_POINT)
    gl.glPointSize(3.0)
    scene(gl)

    gl.glViewport(0, 0, 64, 64)
    gl.glPolygonMode(F, gl.GL_FILL)
    gl.glPolygonMode(B, gl.GL_LINE)
    gl.glLineWidth(2.0)
    scene(gl)

    gl.glViewport(64, 0, 64, 64)
    gl.glLineWidth(1.0)
    gl.glPolygonMode(FB, gl.GL_LINE)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_BACK)
    scene(gl)
