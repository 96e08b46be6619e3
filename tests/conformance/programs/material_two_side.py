"""glMaterial on GL_FRONT, GL_BACK and GL_FRONT_AND_BACK with GL_LIGHT_MODEL_TWO_SIDE.

An open cylinder (own quad strips, outward normals, CCW from outside) tilted towards the
viewer under gluPerspective, so that the inside of the far wall -- back faces -- is visible
through the open top.  Front and back materials differ in every pname (ambient, diffuse,
specular, emission, shininess); GL_FRONT_AND_BACK is used first and then overridden per
face, and GL_AMBIENT_AND_DIFFUSE sets the back diffuse.
  left   GL_LIGHT_MODEL_TWO_SIDE = 1: back faces use the back material and the reversed normal
  right  two-side off: back faces use the front material and the unreversed normal
"""
import math

SIZE = (192, 96)
DESCRIPTION = "front / back / front-and-back materials, two-sided lighting on an open cylinder"


def cylinder(gl, r, h, slices, stacks):
    for i in range(stacks):
        z0 = -h / 2 + h * i / stacks
        z1 = -h / 2 + h * (i + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            a = 2.0 * math.pi * j / slices
            c, s = math.cos(a), math.sin(a)
            gl.glNormal3f(c, s, 0.0)
            gl.glVertex3f(r * c, r * s, z1)
            gl.glVertex3f(r * c, r * s, z0)
        gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.5, 2.0, 2.5, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.2, 0.2, 0.2, 1.0])

    F, B, FB = gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK
    gl.glMaterialfv(FB, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    gl.glMaterialfv(FB, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
    gl.glMaterialf(FB, gl.GL_SHININESS, 40.0)
    gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.8, 0.25, 0.1, 1.0])
    gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.12, 1.0])
    gl.glMaterialfv(B, gl.GL_AMBIENT_AND_DIFFUSE, [0.15, 0.45, 0.9, 1.0])
    gl.glMaterialfv(B, gl.GL_SPECULAR, [0.6, 0.6, 0.0, 1.0])
    gl.glMaterialf(B, gl.GL_SHININESS, 6.0)
    gl.glMaterialfv(B, gl.GL_EMISSION, [0.05, 0.12, 0.0, 1.0])

    for k, two in enumerate((1, 0)):
        gl.glViewport(96 * k, 0, 96, 96)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(40.0, 1.0, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, two)
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
        gl.glRotatef(20.0, 0.0, 0.0, 1.0)
        cylinder(gl, 1.0, 1.6, 32, 4)
