"""GLU quadrics: gluSphere, gluCylinder (a cone: top radius 0), gluDisk (with a hole),
gluPartialDisk, with gluQuadricNormals GLU_SMOOTH and GLU_FLAT, gluQuadricOrientation
GLU_INSIDE, under one lit perspective camera.

2x3 cells of 48x48:
  row 0: sphere GLU_SMOOTH, sphere GLU_FLAT (with glShadeModel GL_FLAT), cylinder (open,
         smooth) seen from above-front
  row 1: cone (GLU_FLAT normals, smooth shading), disk with a hole + partial disk
         (start 30, sweep 225), a GLU_INSIDE sphere with back-face culling: its near half
         (now back-facing) is culled and the inside of the far half shows
"""
SIZE = (144, 96)
DESCRIPTION = "gluSphere / gluCylinder / gluDisk / gluPartialDisk, GLU_SMOOTH / GLU_FLAT, GLU_INSIDE"


def cell(gl, glu, k):
    gl.glViewport(48 * (k % 3), 48 - 48 * (k // 3), 48, 48)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(35.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.4, 0.8, 1.0, 0.0])
    gl.glTranslatef(0.0, 0.0, -5.0)


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.8, 0.6, 0.3, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    q = glu.gluNewQuadric()

    cell(gl, glu, 0)
    glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
    glu.gluSphere(q, 1.3, 20, 14)

    cell(gl, glu, 1)
    gl.glShadeModel(gl.GL_FLAT)
    glu.gluQuadricNormals(q, glu.GLU_FLAT)
    gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
    glu.gluSphere(q, 1.3, 12, 8)
    gl.glShadeModel(gl.GL_SMOOTH)

    cell(gl, glu, 2)
    glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.0, -0.8)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.3, 0.5, 0.9, 1.0])
    glu.gluCylinder(q, 1.0, 0.8, 1.6, 18, 3)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)

    cell(gl, glu, 3)
    glu.gluQuadricNormals(q, glu.GLU_FLAT)
    gl.glRotatef(-80.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.0, -1.0)
    glu.gluCylinder(q, 1.1, 0.0, 2.0, 16, 4)

    cell(gl, glu, 4)
    glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
    gl.glRotatef(-30.0, 1.0, 0.0, 0.0)
    gl.glPushMatrix()
    gl.glTranslatef(-0.7, 0.4, 0.0)
    glu.gluDisk(q, 0.3, 0.9, 20, 3)
    gl.glPopMatrix()
    gl.glTranslatef(0.6, -0.5, 0.0)
    glu.gluPartialDisk(q, 0.2, 1.0, 16, 2, 30.0, 225.0)

    cell(gl, glu, 5)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_BACK)
    glu.gluQuadricOrientation(q, glu.GLU_INSIDE)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    glu.gluSphere(q, 1.3, 18, 12)                 # with inward faces the near half is culled
    gl.glDisable(gl.GL_CULL_FACE)
    glu.gluDeleteQuadric(q)
