"""glRect (glRectf, glRecti, glRectd, glRectfv / glRectiv with 2-element sequences) and the
camera helpers: glOrtho, glFrustum, gluPerspective, gluLookAt, gluOrtho2D.

Top strip (gluOrtho2D): glRect in every form, one with x1 > x2 (a CW rectangle: still
filled, cull is off), smooth-coloured through the current colour only (glRect has none of
its own).  Then four 64x48 viewports show the same wire-and-solid cube:
  glOrtho (axonometric after rotations), glFrustum (off-centre), gluPerspective +
  gluLookAt from above-right, gluLookAt with a tilted up vector.
"""
SIZE = (128, 128)
DESCRIPTION = "glRect variants, glOrtho / glFrustum / gluPerspective / gluLookAt / gluOrtho2D"

FACES = [((0, 0, 1), (1, 0.2, 0.2), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
         ((0, 0, -1), (0.2, 1, 0.2), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
         ((1, 0, 0), (0.2, 0.2, 1), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
         ((-1, 0, 0), (1, 1, 0.2), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
         ((0, 1, 0), (1, 0.2, 1), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
         ((0, -1, 0), (0.2, 1, 1), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]


def cube(gl):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for n, c, vs in FACES:
        gl.glColor3f(*c)
        for v in vs:
            gl.glVertex3f(0.8 * v[0], 0.8 * v[1], 0.8 * v[2])
    gl.glEnd()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glVertex3f(1.6, 0.0, 0.0)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glVertex3f(0.0, 1.6, 0.0)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glVertex3f(0.0, 0.0, 1.6)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)


def draw(gl, glu, glut):
    gl.glViewport(0, 96, 128, 32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(0.0, 128.0, 0.0, 32.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(0.9, 0.4, 0.1)
    gl.glRectf(2.3, 2.3, 20.3, 29.3)
    gl.glColor3f(0.1, 0.8, 0.4)
    gl.glRecti(24, 4, 40, 28)
    gl.glColor3f(0.3, 0.3, 0.9)
    gl.glRectd(60.6, 3.6, 44.6, 27.6)         # x1 > x2: clockwise
    gl.glColor3f(0.8, 0.8, 0.2)
    gl.glRectfv([64.4, 5.4], [84.4, 25.4])
    gl.glColor3f(0.8, 0.2, 0.8)
    gl.glRectiv([88, 2], [104, 30])
    gl.glColor3f(0.6, 0.6, 0.6)
    gl.glRectf(108.2, 30.2, 126.2, 8.2)         # y1 > y2

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glViewport(0, 48, 64, 48)
    gl.glOrtho(-2.0, 2.0, -1.5, 1.5, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.0)
    cube(gl)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glViewport(64, 48, 64, 48)
    gl.glFrustum(-0.3, 0.9, -0.4, 0.5, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.0, -4.0)
    gl.glRotatef(25.0, 1.0, 1.0, 0.0)
    cube(gl)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glViewport(0, 0, 64, 48)
    glu.gluPerspective(50.0, 64.0 / 48.0, 0.5, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(3.0, 2.5, 3.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    cube(gl)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glViewport(64, 0, 64, 48)
    glu.gluPerspective(40.0, 64.0 / 48.0, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(-2.0, -3.0, 4.0, 0.2, 0.1, 0.0, 0.4, 1.0, 0.2)
    cube(gl)
