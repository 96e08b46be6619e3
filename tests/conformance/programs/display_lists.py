"""Display lists: glGenLists, glNewList(GL_COMPILE) (nothing drawn while compiling),
glNewList(GL_COMPILE_AND_EXECUTE), glCallList, glCallLists with glListBase and numpy /
list name arrays, nested lists (a list calling another, resolved at call time: redefining
the inner list changes the outer one), state changes recorded in lists (colour, matrix,
material, enable), glDeleteLists (calling a deleted list does nothing), glIsList-free.

A row of "glyph" lists (0..4), each drawing a small shape and translating right, is called
via glListBase + glCallLists; a nested list draws a lit quad twice with a matrix in
between; the inner list is then redefined and the outer called again.
"""
import numpy as np

SIZE = (128, 128)
DESCRIPTION = "display lists: compile, compile-and-execute, call lists with base, nesting, delete"


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()

    base = gl.glGenLists(5)
    shapes = [
        ((1.0, 0.3, 0.3), [(1.3, 1.3), (17.3, 1.3), (9.3, 17.3)]),
        ((0.3, 1.0, 0.3), [(1.3, 1.3), (17.3, 1.3), (17.3, 17.3), (1.3, 17.3)]),
        ((0.3, 0.3, 1.0), [(9.3, 1.3), (17.3, 9.3), (9.3, 17.3), (1.3, 9.3)]),
        ((1.0, 1.0, 0.3), [(1.3, 1.3), (17.3, 9.3), (1.3, 17.3)]),
        ((1.0, 0.3, 1.0), [(1.3, 5.3), (17.3, 1.3), (17.3, 13.3), (1.3, 17.3)]),
    ]
    for k, (c, pts) in enumerate(shapes):
        gl.glNewList(base + k, gl.GL_COMPILE)
        gl.glColor3f(*c)
        gl.glBegin(gl.GL_POLYGON)
        for x, y in pts:
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glTranslatef(20.0, 0.0, 0.0)
        gl.glEndList()

    # glCallLists with a base: "0 1 2 3 4", then "4 2 0" from a numpy byte array
    gl.glListBase(base)
    gl.glPushMatrix()
    gl.glTranslatef(4.0, 104.0, 0.0)
    gl.glCallLists([0, 1, 2, 3, 4])
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(4.0, 82.0, 0.0)
    gl.glCallLists(3, gl.GL_UNSIGNED_BYTE, np.array([4, 2, 0], np.uint8))
    gl.glPopMatrix()
    gl.glListBase(0)

    # nested: outer calls inner twice; state (lighting, material) set inside the lists
    inner = gl.glGenLists(1)
    outer = gl.glGenLists(1)
    gl.glNewList(inner, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((0.4, 0.4), (20.4, 0.4), (20.4, 20.4), (0.4, 20.4)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(outer, gl.GL_COMPILE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.6, 0.2, 1.0])
    gl.glCallList(inner)
    gl.glTranslatef(24.0, 0.0, 0.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.2, 0.6, 0.9, 1.0])
    gl.glCallList(inner)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEndList()

    gl.glPushMatrix()
    gl.glTranslatef(4.0, 52.0, 0.0)
    gl.glCallList(outer)
    gl.glPopMatrix()

    # redefine the inner list (a triangle): the outer list now draws triangles
    gl.glNewList(inner, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((0.4, 0.4), (20.4, 0.4), (10.4, 20.4)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(60.0, 52.0, 0.0)
    gl.glCallList(outer)
    gl.glPopMatrix()

    # GL_COMPILE_AND_EXECUTE draws now and records; calling again draws again (moved)
    once = gl.glGenLists(1)
    gl.glPushMatrix()
    gl.glTranslatef(4.0, 8.0, 0.0)
    gl.glNewList(once, gl.GL_COMPILE_AND_EXECUTE)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(0.6, 0.6)
    gl.glVertex2f(30.6, 0.6)
    gl.glVertex2f(0.6, 30.6)
    gl.glEnd()
    gl.glEndList()
    gl.glTranslatef(40.0, 0.0, 0.0)
    gl.glCallList(once)
    gl.glPopMatrix()

    # deleted lists draw nothing
    gl.glDeleteLists(base, 5)
    gl.glPushMatrix()
    gl.glTranslatef(90.0, 8.0, 0.0)
    gl.glCallList(base + 1)
    gl.glPopMatrix()
    gl.glColor3f(0.5, 0.5, 0.5)
    gl.glBegin(gl.GL_LINES)                 # the current colour set inside the deleted list
    gl.glVertex2f(90.5, 30.5)               # was never applied again: grey
    gl.glVertex2f(120.5, 30.5)
    gl.glEnd()
