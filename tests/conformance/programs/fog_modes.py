"""The three fog modes with their parameters, on lit and unlit geometry.

Perspective corridor: an unlit floor made of a few large quads (per-fragment fog factor over
long spans of depth), unlit vertical posts at increasing distance, and lit spheres.  Four
bands (160x40 each), top to bottom:
  GL_LINEAR start 1 end 14, fog colour (0.7, 0.75, 0.8)
  GL_LINEAR start 4 end 9 (clamped to 0 / 1 outside), fog colour (0.5, 0.3, 0.2)
  GL_EXP density 0.18, fog colour (0.2, 0.25, 0.35)
  GL_EXP2 density 0.14 via glFogfv / glFogiv(GL_FOG_MODE), fog colour via glFogiv
The clear colour is black, so the fog colour shows only on geometry.
"""
import math

SIZE = (160, 160)
DESCRIPTION = "GL_LINEAR (two parameter sets), GL_EXP, GL_EXP2 fog; lit spheres and unlit quads"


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


def scene(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(35.0, 4.0, 0.5, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 1.0, 0.8, 0.0])
    gl.glRotatef(14.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, -0.9, 0.0)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_QUADS)
    zs = (-0.6, -5.0, -10.0, -16.0, -24.0)
    for i in range(4):
        for j, (x0, x1) in enumerate(((-6.0, -2.0), (-2.0, 2.0), (2.0, 6.0))):
            gl.glColor3f(*((0.9, 0.9, 0.2) if (i + j) % 2 else (0.2, 0.6, 0.3)))
            gl.glVertex3f(x0, -1.0, zs[i])
            gl.glVertex3f(x1, -1.0, zs[i])
            gl.glVertex3f(x1, -1.0, zs[i + 1])
            gl.glVertex3f(x0, -1.0, zs[i + 1])
    gl.glEnd()
    for k in range(6):
        z = -4.5 - 3.3 * k
        x = -2.6 if k % 2 else 2.6
        gl.glColor3f(0.9, 0.2, 0.2)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex3f(x - 0.25, -1.0, z)
        gl.glVertex3f(x + 0.25, -1.0, z)
        gl.glVertex3f(x + 0.25, 1.2, z)
        gl.glVertex3f(x - 0.25, 1.2, z)
        gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-1.2 + 0.8 * k, -0.4, -3.0 - 4.0 * k)
        sphere(gl, 0.6, 16, 10)
        gl.glPopMatrix()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.3, 0.4, 0.9, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
    gl.glEnable(gl.GL_FOG)
    big = 2 ** 31 - 1

    gl.glViewport(0, 120, 160, 40)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 14.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.7, 0.75, 0.8, 1.0])
    scene(gl, glu)

    gl.glViewport(0, 80, 160, 40)
    gl.glFogf(gl.GL_FOG_START, 4.0)
    gl.glFogf(gl.GL_FOG_END, 9.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.5, 0.3, 0.2, 1.0])
    scene(gl, glu)

    gl.glViewport(0, 40, 160, 40)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.18)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.2, 0.25, 0.35, 1.0])
    scene(gl, glu)

    gl.glViewport(0, 0, 160, 40)
    gl.glFogiv(gl.GL_FOG_MODE, [gl.GL_EXP2])
    gl.glFogfv(gl.GL_FOG_DENSITY, [0.14])
    gl.glFogiv(gl.GL_FOG_COLOR, [big // 2, big // 5, big // 4, big])
    scene(gl, glu)
    gl.glDisable(gl.GL_FOG)
