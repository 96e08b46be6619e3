"""Vertex arrays with numpy data: glVertexPointer / glNormalPointer / glColorPointer /
glTexCoordPointer (float32, float64, interleaved with a byte stride, unsigned-byte colours),
glEnableClientState / glDisableClientState, glDrawArrays, glDrawElements with
GL_UNSIGNED_INT / GL_UNSIGNED_SHORT / GL_UNSIGNED_BYTE indices, and glArrayElement inside
glBegin/glEnd (mixed with immediate-mode glColor).

  top-left:     lit sphere: interleaved float32 position+normal array (stride 24 bytes),
                glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT)
  top-right:    colour grid: float64 positions, GL_UNSIGNED_BYTE RGBA colours (affine in
                x and y, so the quads' split diagonal does not matter: that is the subject of
                quads_indexed.py), glDrawElements(GL_QUADS, GL_UNSIGNED_SHORT)
  bottom-left:  textured fan: glDrawArrays(GL_TRIANGLE_FAN) with texcoords; then the colour
                array disabled -> the current colour is used (glDrawArrays(GL_LINE_LOOP))
  bottom-right: glArrayElement in a GL_TRIANGLE_STRIP, GL_UNSIGNED_BYTE indices with
                glDrawElements(GL_POINTS)
"""
import math

import numpy as np

SIZE = (128, 128)
DESCRIPTION = "vertex / normal / colour / texcoord arrays, DrawArrays / DrawElements / ArrayElement"


def view(gl, x, y):
    gl.glViewport(x, y, 64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.1, 1.1, -1.1, 1.1, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def draw(gl, glu, glut):
    gl.glEnable(gl.GL_DEPTH_TEST)
    # -- lit sphere from an interleaved array
    slices, stacks = 20, 12
    verts = []
    for i in range(stacks + 1):
        t = math.pi * i / stacks
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            n = (math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p))
            verts.append(n + n)
    inter = np.array(verts, np.float32)                  # x y z nx ny nz
    idx = []
    for i in range(stacks):
        for j in range(slices):
            a = i * (slices + 1) + j
            b = a + slices + 1
            idx += [a, b, a + 1, a + 1, b, b + 1]
    idx = np.array(idx, np.uint32)
    view(gl, 0, 64)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.7, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 25.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 24, inter)
    # normals: a second interleaved buffer laid out (nx ny nz x y z), stride 24 again
    gl.glNormalPointer(gl.GL_FLOAT, 24, np.ascontiguousarray(inter[:, [3, 4, 5, 0, 1, 2]]))
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisable(gl.GL_LIGHTING)

    # -- colour grid, float64 positions, ubyte colours, ushort quads
    view(gl, 64, 64)
    n = 6
    pos = np.array([(-1 + 2 * x / n, -1 + 2 * y / n, 0.0) for y in range(n + 1) for x in range(n + 1)],
                   np.float64)
    cols = np.array([(int(255 * x / n), int(255 * y / n), 255 - int(255 * (x + y) / n / 2), 255)
                     for y in range(n + 1) for x in range(n + 1)], np.uint8)
    quads = np.array([[y * (n + 1) + x, y * (n + 1) + x + 1, (y + 1) * (n + 1) + x + 1,
                       (y + 1) * (n + 1) + x] for y in range(n) for x in range(n) if (x + y) % 3],
                     np.uint16).reshape(-1)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, pos * 0.97)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, cols)
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, quads)

    # -- textured fan, then the colour array off
    view(gl, 0, 0)
    tex = np.zeros((4, 4, 3), np.uint8)
    tex[...] = (60, 60, 200)
    tex[::2, ::2] = (250, 250, 250)
    tex[1::2, 1::2] = (250, 120, 0)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    m = 9
    fan = [(0.0, 0.0)] + [(0.95 * math.cos(2 * math.pi * k / m + 0.1), 0.95 * math.sin(2 * math.pi * k / m + 0.1))
                          for k in range(m + 1)]
    fpos = np.array([(x, y) for x, y in fan], np.float32)
    ftex = np.array([(0.5 + 0.5 * x + 0.013, 0.5 + 0.5 * y + 0.007) for x, y in fan], np.float32)
    fcol = np.array([(1.0, 1.0, 1.0)] + [(0.5 + 0.5 * math.cos(k), 0.6, 0.5 + 0.5 * math.sin(k)) for k in range(m + 1)],
                    np.float32)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, fpos)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, ftex)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, fcol)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, len(fan))
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glDrawArrays(gl.GL_LINE_LOOP, 1, m)

    # -- glArrayElement and byte indices
    view(gl, 64, 0)
    spos = np.array([(-0.9 + 0.3 * k, 0.2 if k % 2 else 0.9) for k in range(7)], np.float32)
    scol = np.array([(k / 6.0, 1.0 - k / 6.0, 0.4) for k in range(7)], np.float32)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, spos)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, scol)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(7):
        gl.glArrayElement(k)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glBegin(gl.GL_TRIANGLES)               # mixing immediate colour with array vertices
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glArrayElement(0)
    gl.glArrayElement(2)
    gl.glColor3f(0.2, 0.2, 0.9)
    gl.glVertex2f(-0.6, -0.9)
    gl.glEnd()
    ppos = np.array([(-0.8 + 0.2 * k + 0.004, -0.5 - 0.05 * k) for k in range(9)], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, ppos)
    gl.glPointSize(3.0)
    gl.glColor3f(0.0, 1.0, 0.5)
    gl.glDrawElements(gl.GL_POINTS, 5, gl.GL_UNSIGNED_BYTE, np.array([0, 2, 4, 6, 8], np.uint8))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
