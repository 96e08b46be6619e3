"""glLightModel: GL_LIGHT_MODEL_AMBIENT (float and integer forms), GL_LIGHT_MODEL_LOCAL_VIEWER
on and off.

Four 64x64 viewports, all under gluPerspective with a finely tessellated plane tilted away
from the viewer plus a sphere, strong white specular (shininess 30):
  top-left      default light model (ambient 0.2, infinite viewer)
  top-right     GL_LIGHT_MODEL_AMBIENT (0.35, 0.1, 0.05) via glLightModelfv, infinite viewer
  bottom-left   GL_LIGHT_MODEL_LOCAL_VIEWER = 1 (glLightModeli): highlights move
  bottom-right  local viewer (glLightModelf) and ambient via glLightModeliv
The light is directional, so with an infinite viewer the half vector is constant.
"""
import math

SIZE = (128, 128)
DESCRIPTION = "light model ambient, local viewer on/off (specular highlight positions)"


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


def plane(gl, n):
    gl.glNormal3f(0.0, 1.0, 0.0)
    for i in range(n):
        z0 = -3.0 + 6.0 * i / n
        z1 = -3.0 + 6.0 * (i + 1) / n
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(n + 1):
            x = -3.0 + 6.0 * j / n
            gl.glVertex3f(x, 0.0, z1)
            gl.glVertex3f(x, 0.0, z0)
        gl.glEnd()


def scene(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(50.0, 1.0, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.6, 1.0, 0.0])
    gl.glTranslatef(0.0, -1.0, -5.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.2, 0.3, 0.6, 1.0])
    plane(gl, 24)
    gl.glTranslatef(1.0, 0.8, 0.5)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.6, 0.2, 0.2, 1.0])
    sphere(gl, 0.8, 20, 14)


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)

    gl.glViewport(0, 64, 64, 64)
    scene(gl, glu)

    gl.glViewport(64, 64, 64, 64)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.35, 0.1, 0.05, 1.0])
    scene(gl, glu)

    gl.glViewport(0, 0, 64, 64)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    scene(gl, glu)

    gl.glViewport(64, 0, 64, 64)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0)
    big = 2 ** 31 - 1
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, [big // 10, big // 4, big // 3, big])
    scene(gl, glu)
