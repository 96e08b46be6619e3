"""glColorMaterial faces with two-sided lighting: GL_FRONT, GL_BACK, GL_FRONT_AND_BACK.

A half-cylinder shell (own quad strips, CCW from outside) seen so that both its outside
(front faces) and its inside (back faces) are visible, per-vertex colours along the shell,
GL_LIGHT_MODEL_TWO_SIDE on.  Three 64x64 viewports:
  GL_FRONT + GL_AMBIENT_AND_DIFFUSE: only the outside follows the colours
  GL_BACK + GL_EMISSION: only the inside follows the colours (as emission)
  GL_FRONT_AND_BACK + GL_AMBIENT_AND_DIFFUSE: both
The fixed front material is grey-green, the fixed back material is purple.
(GL_BACK with GL_AMBIENT / GL_DIFFUSE / GL_SPECULAR is not used: Mesa 22's llvmpipe and
softpipe disagree with each other there -- neither follows the vertex colours -- so Mesa is
no reference for it.)
"""
import math

SIZE = (192, 64)
DESCRIPTION = "colour material on front / back / both faces under two-sided lighting"


def shell(gl):
    n = 16
    for i in range(4):
        y0 = -1.0 + 0.5 * i
        y1 = y0 + 0.5
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(n + 1):
            a = math.pi * (0.1 + 0.8 * j / n)
            c, s = math.cos(a), math.sin(a)
            gl.glColor3f(0.5 + 0.5 * c, 0.3 + 0.15 * i, 1.0 - j / n)
            gl.glNormal3f(c, 0.0, s)
            gl.glVertex3f(c, y0, s)
            gl.glVertex3f(c, y1, s)
        gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.5, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.25, 0.25, 0.25, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.4, 0.6, 0.4, 1.0])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.6, 0.2, 0.7, 1.0])
    cells = [(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE), (gl.GL_BACK, gl.GL_EMISSION),
             (gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)]
    for k, (face, mode) in enumerate(cells):
        gl.glViewport(64 * k, 0, 64, 64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1.3, 1.3, -1.3, 1.3, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotatef(35.0, 1.0, 0.0, 0.0)
        gl.glRotatef(125.0, 0.0, 1.0, 0.0)
        gl.glColorMaterial(face, mode)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        shell(gl)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        # restore the fixed materials the colour material may have changed
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.4, 0.6, 0.4, 1.0])
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.6, 0.2, 0.7, 1.0])
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
