"""GLU quadrics drawn with gluQuadricDrawStyle GLU_LINE, GLU_POINT and GLU_SILHOUETTE
(unlit), and gluQuadricTexture(GL_TRUE) texture coordinates on a lit sphere, cylinder and
disk with a checker texture (GL_MODULATE, GL_NEAREST).

  top:    sphere GLU_LINE, cylinder GLU_LINE, disk GLU_SILHOUETTE, partial disk GLU_POINT
  bottom: textured sphere, textured cylinder, textured disk (texture seams where GLU puts
          them; texel boundaries are not aligned to pixel centres on curved surfaces, the
          odd boundary pixel is covered by the edge slack)
"""
import numpy as np

SIZE = (192, 96)
DESCRIPTION = "GLU_LINE / GLU_POINT / GLU_SILHOUETTE quadrics, gluQuadricTexture"


def cell(gl, glu, k):
    gl.glViewport(48 * (k % 4), 48 - 48 * (k // 4), 48, 48)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.5, 1.5, -1.5, 1.5, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)


def draw(gl, glu, glut):
    q = glu.gluNewQuadric()
    gl.glEnable(gl.GL_DEPTH_TEST)
    glu.gluQuadricDrawStyle(q, glu.GLU_LINE)
    gl.glColor3f(0.9, 0.9, 0.3)
    cell(gl, glu, 0)
    glu.gluSphere(q, 1.2, 12, 8)
    cell(gl, glu, 1)
    gl.glColor3f(0.3, 0.9, 0.9)
    gl.glTranslatef(0.0, 0.0, -0.8)
    glu.gluCylinder(q, 0.9, 0.6, 1.6, 10, 3)
    cell(gl, glu, 2)
    gl.glColor3f(0.9, 0.4, 0.9)
    glu.gluQuadricDrawStyle(q, glu.GLU_SILHOUETTE)
    glu.gluDisk(q, 0.4, 1.2, 14, 3)
    cell(gl, glu, 3)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPointSize(2.0)
    glu.gluQuadricDrawStyle(q, glu.GLU_POINT)
    glu.gluPartialDisk(q, 0.3, 1.2, 10, 3, 0.0, 270.0)

    tex = np.zeros((8, 8, 3), np.uint8)
    yy, xx = np.mgrid[0:8, 0:8]
    tex[...] = np.where(((xx + yy) % 2 == 0)[..., None], [240, 240, 240], [200, 60, 40])
    tex[0] = (40, 80, 220)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glu.gluQuadricDrawStyle(q, glu.GLU_FILL)
    glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    cell(gl, glu, 4)
    glu.gluSphere(q, 1.2, 16, 12)
    cell(gl, glu, 5)
    gl.glTranslatef(0.0, 0.0, -0.8)
    glu.gluCylinder(q, 0.9, 0.9, 1.6, 16, 2)
    cell(gl, glu, 6)
    glu.gluDisk(q, 0.2, 1.3, 16, 2)
    cell(gl, glu, 7)
    glu.gluPartialDisk(q, 0.0, 1.3, 12, 2, 45.0, 180.0)
    gl.glDisable(gl.GL_TEXTURE_2D)
    glu.gluDeleteQuadric(q)
