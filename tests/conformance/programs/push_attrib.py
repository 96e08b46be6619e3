"""glPushAttrib / glPopAttrib restore state group by group: GL_LIGHTING_BIT (lights,
materials, light model, shade model, GL_LIGHTING / GL_LIGHTi enables), GL_ENABLE_BIT,
GL_CURRENT_BIT (colour, normal, texcoord), GL_TRANSFORM_BIT (matrix mode, GL_NORMALIZE),
GL_VIEWPORT_BIT, GL_DEPTH_BUFFER_BIT (func, mask), GL_FOG_BIT, GL_POLYGON_BIT (polygon
mode, cull face) and GL_COLOR_BUFFER_BIT (blend func, colour mask), nested pushes, and
GL_ALL_ATTRIB_BITS.  Matrices are NOT part of the attribute stack.

Each "probe" draws the same lit sphere / unlit quad after a push, a change and a pop:
the result must equal the state before the push.  Eight 32x32 viewports; in each, the left
half is drawn inside the push (changed state), the right half after the pop.
"""
import math

SIZE = (128, 64)
DESCRIPTION = "glPushAttrib / glPopAttrib for lighting, enable, current, transform, viewport, depth, fog, polygon state"


def sphere(gl, r=0.9, slices=14, stacks=9):
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(slices + 1):
            p = 2.0 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


def cell(gl, k, half):
    gl.glViewport(32 * (k % 4) + 16 * half, 32 - 32 * (k // 4), 16, 32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-0.5, 0.5, -1.0, 1.0, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.5, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.7, 0.5, 0.3, 1.0])

    # 0: GL_LIGHTING_BIT
    cell(gl, 0, 0)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.2, 0.2, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.4, 0.0, 0.0, 1.0])
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.0, 0.5, 0.0, 1.0])
    sphere(gl)
    gl.glPopAttrib()
    cell(gl, 0, 1)
    sphere(gl)

    # 1: GL_ENABLE_BIT (lighting off, depth off, cull on inside)
    cell(gl, 1, 0)
    gl.glColor3f(0.9, 0.2, 0.9)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    sphere(gl)                            # back halves only, unlit
    gl.glPopAttrib()
    gl.glCullFace(gl.GL_BACK)             # (cull face mode is polygon state, not enable)
    cell(gl, 1, 1)
    sphere(gl)

    # 2: GL_CURRENT_BIT: colour and normal restored
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.2, 0.8, 0.3)
    cell(gl, 2, 0)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.4, -0.9)
    gl.glVertex2f(0.4, -0.9)
    gl.glVertex2f(0.0, 0.9)
    gl.glEnd()
    gl.glPopAttrib()
    cell(gl, 2, 1)
    gl.glBegin(gl.GL_TRIANGLES)           # no glColor: the restored current colour
    gl.glVertex2f(-0.4, -0.9)
    gl.glVertex2f(0.4, -0.9)
    gl.glVertex2f(0.0, 0.9)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)

    # 3: GL_TRANSFORM_BIT (normalize, matrix mode) -- the matrix itself is not restored
    cell(gl, 3, 0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glPushAttrib(gl.GL_TRANSFORM_BIT)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopAttrib()                      # back in GL_MODELVIEW, normalize off
    gl.glScalef(1.6, 1.6, 1.6)
    sphere(gl)
    cell(gl, 3, 1)
    gl.glPushAttrib(gl.GL_TRANSFORM_BIT)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glScalef(0.7, 0.7, 0.7)
    sphere(gl)
    gl.glPopAttrib()

    # 4: GL_VIEWPORT_BIT
    cell(gl, 4, 0)
    gl.glPushAttrib(gl.GL_VIEWPORT_BIT)
    gl.glViewport(4, 4, 8, 8)
    sphere(gl)
    gl.glPopAttrib()
    sphere(gl, 0.5)                       # back in the 16x32 cell

    # 5: GL_DEPTH_BUFFER_BIT
    cell(gl, 5, 0)
    gl.glPushAttrib(gl.GL_DEPTH_BUFFER_BIT)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glDepthMask(gl.GL_FALSE)
    sphere(gl)                            # fails everywhere (depth 1 cleared)
    gl.glPopAttrib()
    sphere(gl)
    cell(gl, 5, 1)
    sphere(gl, 0.6)

    # 6: GL_FOG_BIT + GL_ENABLE_BIT nested
    cell(gl, 6, 0)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 4.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.1, 0.3, 0.1, 1.0])
    gl.glPushAttrib(gl.GL_FOG_BIT)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glEnable(gl.GL_FOG)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.9, 0.1, 0.1, 1.0])
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.9)
    gl.glTranslatef(0.0, 0.0, -1.5)
    sphere(gl)
    gl.glPopAttrib()                      # fog disabled again
    gl.glEnable(gl.GL_FOG)
    gl.glPopAttrib()                      # fog enable is part of GL_FOG_BIT: off again
    cell(gl, 6, 1)
    gl.glTranslatef(0.0, 0.0, -1.5)
    sphere(gl)
    gl.glEnable(gl.GL_FOG)
    gl.glTranslatef(0.0, -0.2, 0.5)
    sphere(gl, 0.4)                       # linear fog with the first colour
    gl.glDisable(gl.GL_FOG)

    # 7: GL_POLYGON_BIT + GL_COLOR_BUFFER_BIT via GL_ALL_ATTRIB_BITS
    cell(gl, 7, 0)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 1.0, 1.0)
    sphere(gl, 0.8, 8, 5)
    gl.glPopAttrib()
    cell(gl, 7, 1)
    sphere(gl)
