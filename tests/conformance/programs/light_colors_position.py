"""glLight colour pnames and GL_POSITION: directional (w = 0), positional (w = 1 and w = 2),
and positions specified under non-identity modelviews (the position is transformed by the
modelview current at the glLightfv call, not at draw time).

Four 64x64 viewports, each a tessellated sphere (own triangle strips, smooth normals):
  top-left     directional light (1, 1, 1, 0), coloured ambient / diffuse / specular
  top-right    positional light (1.0, 1.6, 3.0, 2.0) -> eye (0.5, 0.8, 1.5), homogeneous w = 2
  bottom-left  positional light (0, 0, 2, 1) given under glTranslate + glRotate; the sphere
               is drawn after glLoadIdentity (the light must not move with it)
  bottom-right directional light (0, 0, 1, 0) given under glRotatef(50, 0, 1, 0) and
               glRotatef(-30, 1, 0, 0); the sphere is drawn under a translation only
"""
import math

SIZE = (128, 128)
DESCRIPTION = "light ambient/diffuse/specular, directional and positional GL_POSITION, modelview at glLight time"


def sphere(gl, radius, slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def view(gl, x, y):
    gl.glViewport(x, y, 64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.2, 1.2, -1.2, 1.2, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.6, 0.6, 0.6, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.9, 0.9, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 24.0)
    L = gl.GL_LIGHT0

    # top-left: directional, coloured terms
    view(gl, 0, 64)
    gl.glLightfv(L, gl.GL_AMBIENT, [0.30, 0.10, 0.05, 1.0])
    gl.glLightfv(L, gl.GL_DIFFUSE, [0.20, 0.70, 0.35, 1.0])
    gl.glLightfv(L, gl.GL_SPECULAR, [0.90, 0.85, 0.10, 1.0])
    gl.glLightfv(L, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    sphere(gl, 1.0, 24, 16)

    # top-right: positional with w = 2
    view(gl, 64, 64)
    gl.glLightfv(L, gl.GL_AMBIENT, [0.05, 0.05, 0.20, 1.0])
    gl.glLightfv(L, gl.GL_DIFFUSE, [0.90, 0.50, 0.20, 1.0])
    gl.glLightfv(L, gl.GL_SPECULAR, [0.20, 0.40, 1.00, 1.0])
    gl.glLightfv(L, gl.GL_POSITION, [1.0, 1.6, 3.0, 2.0])
    sphere(gl, 1.0, 24, 16)

    # bottom-left: positional light given under a non-identity modelview
    view(gl, 0, 0)
    gl.glLightfv(L, gl.GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    gl.glLightfv(L, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    gl.glLightfv(L, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glPushMatrix()
    gl.glTranslatef(-0.4, 0.3, 0.0)
    gl.glRotatef(-35.0, 0.0, 1.0, 0.0)     # (0, 0, 2) -> (-1.15, 0, 1.64), then translated
    gl.glLightfv(L, gl.GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    gl.glPopMatrix()
    sphere(gl, 1.0, 24, 16)

    # bottom-right: directional light given under rotations, sphere under a translation
    view(gl, 64, 0)
    gl.glPushMatrix()
    gl.glRotatef(50.0, 0.0, 1.0, 0.0)
    gl.glRotatef(-30.0, 1.0, 0.0, 0.0)
    gl.glLightfv(L, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glPopMatrix()
    gl.glTranslatef(0.1, -0.1, -2.0)
    sphere(gl, 0.95, 24, 16)
