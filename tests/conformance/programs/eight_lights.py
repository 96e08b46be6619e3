"""All eight lights at once (GL_MAX_LIGHTS = 8), each with its own colour and kind, on one
sphere, then the same sphere with lights 1, 3, 5, 7 disabled (glDisable(GL_LIGHTi)).

Left half: lights 0..7 enabled.  Right half: only the even ones.  Lights 0-3 are directional
from four diagonal directions, lights 4-7 positional around the sphere with linear
attenuation; light 6 is also a spot.  Lights 1..7 start with the GL default colours (black
diffuse / specular), so every colour is set explicitly.
"""
import math

SIZE = (160, 80)
DESCRIPTION = "GL_LIGHT0..GL_LIGHT7 all enabled, then half of them disabled"


def sphere(gl, radius, slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t0, t1):
                x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


LIGHTS = [
    # position, diffuse, specular, linear attenuation, spot (dir, cutoff, exp) or None
    ([1.0, 1.0, 0.6, 0.0], [0.5, 0.0, 0.0], [0.3, 0.0, 0.0], 0.0, None),
    ([-1.0, 1.0, 0.6, 0.0], [0.0, 0.5, 0.0], [0.0, 0.3, 0.0], 0.0, None),
    ([-1.0, -1.0, 0.6, 0.0], [0.0, 0.0, 0.6], [0.0, 0.0, 0.4], 0.0, None),
    ([1.0, -1.0, 0.6, 0.0], [0.4, 0.4, 0.0], [0.2, 0.2, 0.0], 0.0, None),
    ([0.0, 2.0, 1.5, 1.0], [0.3, 0.0, 0.3], [0.5, 0.5, 0.5], 0.3, None),
    ([2.0, 0.0, 1.0, 1.0], [0.0, 0.3, 0.3], [0.2, 0.2, 0.2], 0.2, None),
    ([0.0, 0.0, 3.0, 1.0], [0.35, 0.3, 0.2], [0.6, 0.6, 0.6], 0.1, ([0.0, 0.1, -1.0], 12.5, 2.0)),
    ([-2.0, -0.5, 1.0, 1.0], [0.2, 0.1, 0.0], [0.1, 0.1, 0.1], 0.4, None),
]


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.1, 1.1, -1.1, 1.1, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1.0])
    for i, (pos, dif, spe, kl, spot) in enumerate(LIGHTS):
        L = gl.GL_LIGHT0 + i
        gl.glLightfv(L, gl.GL_POSITION, pos)
        gl.glLightfv(L, gl.GL_DIFFUSE, dif + [1.0])
        gl.glLightfv(L, gl.GL_SPECULAR, spe + [1.0])
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, kl)
        if spot:
            gl.glLightfv(L, gl.GL_SPOT_DIRECTION, spot[0])
            gl.glLightf(L, gl.GL_SPOT_CUTOFF, spot[1])
            gl.glLightf(L, gl.GL_SPOT_EXPONENT, spot[2])
        gl.glEnable(L)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glViewport(0, 0, 80, 80)
    sphere(gl, 1.0, 28, 18)
    for i in (1, 3, 5, 7):
        gl.glDisable(gl.GL_LIGHT0 + i)
    gl.glViewport(80, 0, 80, 80)
    sphere(gl, 1.0, 28, 18)
