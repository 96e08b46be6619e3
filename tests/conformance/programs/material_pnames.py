"""Every glMaterial pname on the front face: GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
GL_SPECULAR, GL_SHININESS (0, 5, 60, 128), GL_EMISSION, diffuse alpha, and the integer forms
glMaterialiv / glMateriali.

A 4x3 grid of 40x40 viewports, each a sphere lit by a white directional light plus a light
ambient of 0.3 and a light-model ambient of 0.2; every cell changes one thing from the GL
default material (restored with glMaterial between cells).
"""
import math

SIZE = (160, 120)
DESCRIPTION = "each glMaterial pname, shininess 0..128, glMaterialiv, on spheres"


def sphere(gl, slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


def defaults(gl):
    F = gl.GL_FRONT
    gl.glMaterialfv(F, gl.GL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialfv(F, gl.GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
    gl.glMaterialf(F, gl.GL_SHININESS, 0.0)


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.7, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.1, 1.1, -1.1, 1.1, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    F = gl.GL_FRONT
    big = 2 ** 31 - 1
    cells = [
        lambda: gl.glMaterialfv(F, gl.GL_AMBIENT, [0.9, 0.1, 0.1, 1.0]),
        lambda: gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.1, 0.8, 0.3, 1.0]),
        lambda: gl.glMaterialfv(F, gl.GL_AMBIENT_AND_DIFFUSE, [0.3, 0.3, 0.9, 1.0]),
        lambda: gl.glMaterialfv(F, gl.GL_EMISSION, [0.3, 0.2, 0.0, 1.0]),
        lambda: (gl.glMaterialfv(F, gl.GL_SPECULAR, [0.7, 0.7, 0.7, 1.0]),
                 gl.glMaterialf(F, gl.GL_SHININESS, 0.0)),
        lambda: (gl.glMaterialfv(F, gl.GL_SPECULAR, [0.7, 0.7, 0.7, 1.0]),
                 gl.glMaterialf(F, gl.GL_SHININESS, 5.0)),
        lambda: (gl.glMaterialfv(F, gl.GL_SPECULAR, [0.7, 0.7, 0.7, 1.0]),
                 gl.glMaterialf(F, gl.GL_SHININESS, 60.0)),
        lambda: (gl.glMaterialfv(F, gl.GL_SPECULAR, [1.0, 0.5, 0.0, 1.0]),
                 gl.glMaterialf(F, gl.GL_SHININESS, 128.0)),
        lambda: gl.glMaterialiv(F, gl.GL_DIFFUSE, [big // 2, big // 4, big, big]),
        lambda: (gl.glMaterialiv(F, gl.GL_SPECULAR, [big, big, big // 2, big]),
                 gl.glMateriali(F, gl.GL_SHININESS, 12)),
        lambda: (gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.1, 0.2, 1.0]),
                 gl.glMaterialfv(F, gl.GL_AMBIENT, [0.0, 0.0, 0.0, 1.0]),
                 gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.5, 0.4, 0.3, 1.0]),
                 gl.glMaterialfv(F, gl.GL_SPECULAR, [0.3, 0.6, 0.3, 1.0]),
                 gl.glMaterialf(F, gl.GL_SHININESS, 20.0)),
        lambda: gl.glMaterialfv(F, gl.GL_DIFFUSE, [1.2, 0.9, 0.6, 0.5]),
    ]
    for k, setup in enumerate(cells):
        gl.glViewport(40 * (k % 4), 80 - 40 * (k // 4), 40, 40)
        defaults(gl)
        setup()
        sphere(gl, 20, 12)
