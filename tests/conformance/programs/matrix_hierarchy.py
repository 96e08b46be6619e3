"""glPushMatrix / glPopMatrix hierarchies on the modelview, projection and texture stacks,
glLoadMatrixf / glMultMatrixd with column-major numpy matrices, glTranslated / glScaled /
glRotated, glLoadTransposeMatrixf.

A two-level "robot arm" (shoulder, elbow, two fingers) drawn from nested push/pop pairs; a
projection matrix pushed for an overlay and popped again; a texture matrix translating a
checker texture inside a push/pop on GL_TEXTURE; a shear given as a raw matrix.
"""
import numpy as np

SIZE = (128, 128)
DESCRIPTION = "matrix stacks (modelview / projection / texture), load / mult matrices"


def box(gl, w, h, c):
    gl.glColor3f(*c)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(0.0, -h / 2)
    gl.glVertex2f(w, -h / 2)
    gl.glVertex2f(w, h / 2)
    gl.glVertex2f(0.0, h / 2)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-4.0, 4.0, -4.0, 4.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()

    gl.glPushMatrix()
    gl.glTranslatef(-3.0, -2.5, 0.0)
    gl.glRotatef(35.0, 0.0, 0.0, 1.0)
    box(gl, 2.5, 0.5, (0.9, 0.3, 0.2))                # upper arm
    gl.glTranslated(2.5, 0.0, 0.0)
    gl.glRotated(50.0, 0.0, 0.0, 1.0)
    gl.glPushMatrix()
    gl.glScaled(1.0, 0.8, 1.0)
    box(gl, 2.0, 0.5, (0.2, 0.8, 0.3))                # forearm (scaled only inside)
    gl.glPopMatrix()
    gl.glTranslatef(2.0, 0.0, 0.0)
    for ang, c in ((30.0, (0.3, 0.4, 1.0)), (-30.0, (1.0, 1.0, 0.3))):
        gl.glPushMatrix()
        gl.glRotatef(ang, 0.0, 0.0, 1.0)
        box(gl, 0.9, 0.2, c)                           # fingers
        gl.glPopMatrix()
    gl.glPopMatrix()

    # raw matrices: a shear (column-major for glLoadMatrixf), and a transposed one
    shear = np.array([[1.0, 0.5, 0.0, 1.0], [0.0, 1.0, 0.0, 1.5], [0.0, 0.0, 1.0, 0.0],
                      [0.0, 0.0, 0.0, 1.0]])
    gl.glPushMatrix()
    gl.glLoadMatrixf(np.ascontiguousarray(shear.T, dtype=np.float32))
    box(gl, 1.5, 1.0, (0.8, 0.3, 0.9))
    gl.glLoadTransposeMatrixf(shear.astype(np.float32))
    gl.glMultMatrixd(np.array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.0, -2.5, 0, 1], dtype=np.float64))
    box(gl, 1.5, 1.0, (0.3, 0.9, 0.9))
    gl.glPopMatrix()

    # projection push/pop for an overlay in pixel units
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glTranslatef(100.3, 100.3, 0.0)
    box(gl, 24.0, 40.0, (0.6, 0.6, 0.6))
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)

    # texture matrix inside a push/pop
    tex = np.zeros((4, 4, 3), np.uint8)
    tex[::2, ::2] = 255
    tex[1::2, 1::2] = (255, 80, 0)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for k, dx in enumerate((0.0, 0.125)):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glPushMatrix()
        gl.glTranslatef(dx + 0.011, 0.013, 0.0)
        gl.glRotatef(10.0 * k, 0.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(0.3 + 1.7 * k + 1.5 * s, 2.2 + 1.5 * t)
        gl.glEnd()
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glDisable(gl.GL_TEXTURE_2D)
