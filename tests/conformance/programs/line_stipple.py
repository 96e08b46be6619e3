"""glLineStipple on GL_LINES (five factor / pattern pairs), a wide GL_LINE_STRIP whose
counter continues across its segments, and a GL_LINE_LOOP with factor 2."""
SIZE = (160, 120)
DESCRIPTION = "line stipple: patterns, factors, strips and loops"
def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(0, 160, 0, 120, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glColor3f(1, 1, 1)
    for k, (fac, pat) in enumerate(((1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0x0F0F), (3, 0xAAAA))):
        gl.glLineStipple(fac, pat)
        gl.glBegin(gl.GL_LINES); gl.glVertex2f(10.3, 10.5 + 12 * k); gl.glVertex2f(150.7, 14.5 + 12 * k); gl.glEnd()
    gl.glLineStipple(1, 0x0F0F)
    gl.glLineWidth(3)
    gl.glColor3f(1, 0.5, 0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for x, y in ((10, 80), (60, 110), (100, 75), (150, 100)):
        gl.glVertex2f(x + 0.3, y + 0.4)
    gl.glEnd()
    gl.glLineWidth(1)
    gl.glColor3f(0, 1, 0.5)
    gl.glLineStipple(2, 0x3333)
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((20, 70), (40, 100), (10, 95)):
        gl.glVertex2f(x + 0.2, y + 0.3)
    gl.glEnd()
