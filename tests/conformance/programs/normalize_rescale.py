"""GL_NORMALIZE and GL_RESCALE_NORMAL under scaled modelviews, and neither.

Unit spheres (normals of length 1 in object space) drawn under glScalef; a 4x2 grid of
48x48 viewports:
  row 0 (uniform scale 0.5): no normalisation (normals too long -> over-bright),
        GL_NORMALIZE, GL_RESCALE_NORMAL, both enabled
  row 1: uniform scale 2 with no normalisation (too dark) and with GL_RESCALE_NORMAL;
        non-uniform scale (1.6, 0.6, 1) with GL_NORMALIZE; and unit-length-violating input
        normals (length 0.5) with GL_NORMALIZE under identity
Specular (shininess 20) makes the normal length visible in the highlight too.
"""
import math

SIZE = (192, 96)
DESCRIPTION = "GL_NORMALIZE / GL_RESCALE_NORMAL with glScalef modelviews"


def sphere(gl, slices, stacks, nscale=1.0):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(nscale * x, nscale * y, nscale * z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


def cell(gl, k, scale, caps, nscale=1.0):
    gl.glViewport(48 * (k % 4), 48 - 48 * (k // 4), 48, 48)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    s = 1.1 * max(scale[0], scale[1])
    gl.glOrtho(-s, s, -s, s, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glScalef(*scale)
    for cap in (gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL):
        if cap in caps:
            gl.glEnable(cap)
        else:
            gl.glDisable(cap)
    sphere(gl, 20, 12, nscale)


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.4, 0.6, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, 0.45, 0.4, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    N, R = gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL
    cell(gl, 0, (0.5, 0.5, 0.5), ())
    cell(gl, 1, (0.5, 0.5, 0.5), (N,))
    cell(gl, 2, (0.5, 0.5, 0.5), (R,))
    cell(gl, 3, (0.5, 0.5, 0.5), (N, R))
    cell(gl, 4, (2.0, 2.0, 2.0), ())
    cell(gl, 5, (2.0, 2.0, 2.0), (R,))
    cell(gl, 6, (1.6, 0.6, 1.0), (N,))
    cell(gl, 7, (1.0, 1.0, 1.0), (N,), nscale=0.5)
