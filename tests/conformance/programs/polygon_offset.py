"""glPolygonOffset with GL_POLYGON_OFFSET_FILL: "decal" wireframe lines over filled polygons
(the classic hidden-line technique: fill pushed back with offset (1, 1), then the outlines
drawn with GL_LINE and no offset).  The offset is computed per polygon: factor x that
polygon's maximum depth slope + units x r.  (Coplanar fill decals: polygon_offset_coplanar.py.)

  left:   lit faceted sphere (quad strips) in perspective: fill with offset (1, 1), then
          black GL_LINE outlines of all faces on top -- the outlines of the far (back-facing)
          side must stay hidden behind the offset front fill
  right:  a tilted quad's outline drawn first, then the quad with offset factor 2, units 0
          (pushed back by its slope): the outline stays visible
"""
import math

SIZE = (96, 64)
DESCRIPTION = "glPolygonOffset: hidden-line outlines over offset fills, coplanar decals"


def shape(gl):
    for i in range(6):
        t0 = math.pi * i / 6
        t1 = math.pi * (i + 1) / 6
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(11):
            p = 2 * math.pi * j / 10
            for t in (t0, t1):
                x, y, z = math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


def view(gl, glu, k):
    gl.glViewport(48 * k, 0, 48, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, 0.75, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -4.5)


def quad(gl, s, c):
    gl.glColor3f(*c)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-s, -s), (s, -s), (s, s), (-s, s)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    view(gl, glu, 0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(15.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(1.0, 1.0)
    shape(gl)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(0.0, 0.0, 0.0)
    shape(gl)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)

    view(gl, glu, 1)
    gl.glRotatef(-65.0, 1.0, 0.0, 0.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(2.0)
    quad(gl, 1.0, (1.0, 1.0, 1.0))
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-1.0, 0.013, 0.0)
    gl.glVertex3f(1.0, 0.013, 0.0)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(2.0, 0.0)
    quad(gl, 1.0, (0.8, 0.2, 0.2))
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
