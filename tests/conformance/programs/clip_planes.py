"""User clip planes: glClipPlane + glEnable(GL_CLIP_PLANEi).  The plane equation is given in
object coordinates and transformed by the inverse of the modelview current at the
glClipPlane call (later modelview changes do not move it); points with
(a, b, c, d) . (x_eye, y_eye, z_eye, w_eye) >= 0 are kept.

  left:   a lit sphere cut by plane 0 (y <= 0.3, given under identity) and plane 1 (a tilted
          plane given under glRotatef(30, 0, 0, 1)); the sphere is then rotated, so the cut
          stays put while the sphere turns.  The inside shows (back faces, two-sided
          lighting with a distinct back material).
  middle: a smooth-coloured quad clipped by 3 planes into a triangle-ish shape
          (GL_CLIP_PLANE2..4), plane 4 given under a translation; its colours are affine
          in x and y, so the diagonal a clipped quad is split along does not matter (see
          smooth_quads_clipped.py)
  right:  lines and points clipped by plane 5 (points are dropped when outside, lines cut)
"""
import math

SIZE = (144, 64)
DESCRIPTION = "glClipPlane / GL_CLIP_PLANEi on triangles, lines and points"


def sphere(gl, r, slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t0, t1):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


def view(gl, k):
    gl.glViewport(48 * k, 0, 48, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.333, 1.333, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    view(gl, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.6, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.8, 0.5, 0.3, 1.0])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.2, 0.4, 0.9, 1.0])
    gl.glClipPlane(gl.GL_CLIP_PLANE0, [0.0, -1.0, 0.0, 0.3])            # y <= 0.3
    gl.glPushMatrix()
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, [1.0, 0.0, -0.5, 0.45])
    gl.glPopMatrix()
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    sphere(gl, 0.9, 24, 16)
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glDisable(gl.GL_CLIP_PLANE1)
    gl.glDisable(gl.GL_LIGHTING)

    view(gl, 1)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, [1.0, 0.2, 0.0, 0.6])
    gl.glClipPlane(gl.GL_CLIP_PLANE3, [-1.0, 0.5, 0.0, 0.7])
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.4, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE4, [0.0, -1.0, 0.0, 0.5])           # y <= 0.9 in eye space
    gl.glPopMatrix()
    for p in (gl.GL_CLIP_PLANE2, gl.GL_CLIP_PLANE3, gl.GL_CLIP_PLANE4):
        gl.glEnable(p)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-0.93, -1.27), (0.91, -1.25), (0.94, 1.29), (-0.92, 1.26)):
        gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.375 * y, 0.8 - 0.3 * x)     # affine in x, y
        gl.glVertex2f(x, y)
    gl.glEnd()
    for p in (gl.GL_CLIP_PLANE2, gl.GL_CLIP_PLANE3, gl.GL_CLIP_PLANE4):
        gl.glDisable(p)

    view(gl, 2)
    gl.glClipPlane(gl.GL_CLIP_PLANE5, [1.0, 1.0, 0.0, -0.1])            # x + y >= 0.1
    gl.glEnable(gl.GL_CLIP_PLANE5)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for k in range(7):
        y = -1.2 + 0.4 * k + 0.013
        gl.glColor3f(1.0, k / 6.0, 0.2)
        gl.glVertex2f(-0.95, y)
        gl.glColor3f(0.2, k / 6.0, 1.0)
        gl.glVertex2f(0.95, y)
    gl.glEnd()
    gl.glPointSize(4.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(7):
        gl.glVertex2f(-0.8 + 0.25 * k, 0.613 - 0.15 * k)        # x + y = 0.1 k - 0.187
    gl.glEnd()
    gl.glDisable(gl.GL_CLIP_PLANE5)
