"""glColorMaterial(GL_FRONT_AND_BACK / GL_FRONT, mode) for every mode, with per-vertex glColor.

Six 64x48 viewports, each a lit 12x8-cell plane whose vertices get a colour gradient
(red along x, green along y, constant blue) through glColor3f / glColor4f / glColor3ub:
  GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE (default mode), GL_SPECULAR, GL_EMISSION,
  and GL_DIFFUSE on GL_FRONT (colour alpha feeds the diffuse alpha = lit alpha, shown by
  blending over a white background).
The light has a non-zero ambient and is positional, with a specular highlight.
"""
SIZE = (192, 96)
DESCRIPTION = "glColorMaterial each mode with per-vertex colours"


def plane(gl, variant):
    nx, ny = 12, 8
    for i in range(ny):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(nx + 1):
            for ii in (i + 1, i):
                u, v = j / nx, ii / ny
                if variant == 0:
                    gl.glColor3f(u, v, 0.4)
                elif variant == 1:
                    gl.glColor4f(u, v, 0.4, 0.3 + 0.7 * u)
                else:
                    gl.glColor3ub(int(255 * u), int(255 * v), 102)
                gl.glVertex3f(-1.0 + 2.0 * u, -1.0 + 2.0 * v, 0.0)
        gl.glEnd()


def draw(gl, glu, glut):
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.4, 1.2, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    gl.glNormal3f(0.0, 0.0, 1.0)
    FB = gl.GL_FRONT_AND_BACK
    cells = [(FB, gl.GL_AMBIENT, 0), (FB, gl.GL_DIFFUSE, 2), (FB, gl.GL_AMBIENT_AND_DIFFUSE, 0),
             (FB, gl.GL_SPECULAR, 2), (FB, gl.GL_EMISSION, 0), (gl.GL_FRONT, gl.GL_DIFFUSE, 1)]
    for k, (face, mode, variant) in enumerate(cells):
        gl.glViewport(64 * (k % 3), 48 - 48 * (k // 3), 64, 48)
        # reset the material (colour material is off here)
        gl.glMaterialfv(FB, gl.GL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
        gl.glMaterialfv(FB, gl.GL_DIFFUSE, [0.5, 0.5, 0.5, 1.0])
        gl.glMaterialfv(FB, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
        gl.glMaterialfv(FB, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
        gl.glMaterialf(FB, gl.GL_SHININESS, 8.0)
        gl.glColorMaterial(face, mode)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        if variant == 1:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        plane(gl, variant)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
