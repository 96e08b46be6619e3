"""A scene of many small objects, each with its own glPushMatrix / glTranslate / glRotate /
glScale / glPopMatrix and glMaterial, as course programs draw them (speculum batches the
objects into one draw: each primitive takes the modelview current at its glBegin and the
material current at its vertices).

Row by row, bottom up: lit triangle strips under translations and rotations (one
mirrored by a negative scale, one scaled non-uniformly, with GL_NORMALIZE); quads whose
emission is bright on one diagonal, so the split diagonal shows (the first quad of the
row reaches past the viewport's left side and needs clipping: llvmpipe then splits the
quads of its vertex batch along v1-v3, and a matrix change ends that batch); quads in
which only glMaterial calls separate a clipped quad from the next (the batch boundary
then, if any, is Mesa's glMaterial's); lines and points between triangles.  Vertices sit
off pixel centres; the light is directional.
"""
SIZE = (128, 128)
DESCRIPTION = "many objects with matrix and material changes between them (batched draws)"


def _strip(gl, n=6):
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(n):
        gl.glNormal3f(0.25 * (i - 2.5), 0.3, 1.0)
        gl.glVertex3f(-0.31 + 0.123 * i, 0.21 if i % 2 else -0.19, 0.03 * i)
    gl.glEnd()


def _quad(gl, F, dx=0.0):
    gl.glBegin(gl.GL_QUADS)
    for (x, y), c in zip([(-0.33, -0.31), (0.32, -0.29), (0.34, 0.33), (-0.3, 0.32)],
                         [0.9, 0.0, 0.7, 0.1]):
        gl.glMaterialfv(F, gl.GL_EMISSION, [c, c * 0.8, c * 0.5, 1.0])
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(x + dx, y, 0.1 * c)
    gl.glEnd()
    gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 4.0, 0.0, 4.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.4, 1.0, 0.0])
    F = gl.GL_FRONT_AND_BACK
    gl.glMaterialfv(F, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])

    # row 0: strips, each with its own transform and material
    scales = [(1.0, 1.0, 1.0), (-0.9, 0.9, 0.9), (1.4, 0.6, 1.0), (0.8, 0.8, 0.8)]
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(0.52 + 0.98 * k, 0.51, 0.0)
        gl.glRotatef(23.0 * k + 5.0, 0.2, 0.4, 1.0)
        gl.glScalef(*scales[k])
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.2 + 0.2 * k, 0.8 - 0.15 * k, 0.3, 1.0])
        gl.glMaterialf(F, gl.GL_SHININESS, 4.0 + 9.0 * k)
        _strip(gl)
        gl.glPopMatrix()

    # row 1: quads, one object each; the first past the viewport's left side
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(0.51 + 0.97 * k - (0.4 if k == 0 else 0.0), 1.52, 0.0)
        gl.glRotatef(11.0 * k, 0.0, 0.0, 1.0)
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.3, 0.3, 0.6 + 0.1 * k, 1.0])
        _quad(gl, F)
        gl.glPopMatrix()

    # row 2: quads under one modelview, only glMaterial between them; the first clipped
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 2.51, 0.0)
    for k in range(4):
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.7, 0.2 + 0.2 * k, 0.2, 1.0])
        gl.glBegin(gl.GL_QUADS)
        for (x, y), c in zip([(-0.33, -0.31), (0.32, -0.29), (0.34, 0.33), (-0.3, 0.32)],
                             [0.9, 0.0, 0.7, 0.1]):
            gl.glMaterialfv(F, gl.GL_EMISSION, [c * 0.5, c, c * 0.8, 1.0])
            gl.glNormal3f(0.1, 0.1, 1.0)
            gl.glVertex3f(x + 0.51 + 0.97 * k - (0.4 if k == 0 else 0.0), y, 0.1 * c)
        gl.glEnd()
        gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
    gl.glPopMatrix()

    # row 3: triangles with lines and points between them
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(0.49 + 0.99 * k, 3.48, 0.1)
        gl.glRotatef(-31.0 * k, 0.0, 0.3, 1.0)
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.9 - 0.2 * k, 0.5, 0.2 + 0.2 * k, 1.0])
        if k % 2:
            gl.glBegin(gl.GL_LINES)
            gl.glNormal3f(0.0, 0.0, 1.0)
            for x, y in ((-0.31, -0.29), (0.33, 0.27), (-0.29, 0.31), (0.28, -0.33)):
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(0.013, 0.012, 0.2)
            gl.glEnd()
        else:
            gl.glBegin(gl.GL_TRIANGLES)
            for (x, y), c in zip([(-0.32, -0.28), (0.31, -0.3), (0.02, 0.33)], [0.0, 0.5, 1.0]):
                gl.glNormal3f(c - 0.5, 0.2, 1.0)
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
        gl.glPopMatrix()
