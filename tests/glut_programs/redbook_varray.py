# Vertex arrays in the manner of the Red Book's varray.c (own code): integer positions and
# float colours in client arrays; the left triangles are drawn with glDrawArrays, the
# hexagon on the right with glDrawElements from an index array of GL_TRIANGLES.
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

# six vertices: two triangles side by side
tri_vertices = np.array([[20, 30], [70, 250], [120, 30],
                         [90, 140], [140, 260], [170, 120]], dtype=np.int32)
tri_colors = np.array([[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.2, 1.0],
                       [1.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, 0.0, 1.0]], dtype=np.float32)

# a hexagon around a centre vertex, shared by six indexed triangles
angles = np.radians(np.arange(6) * 60.0 + 15.0)
hex_vertices = np.zeros((7, 2), np.int32)
hex_vertices[0] = (245, 150)
hex_vertices[1:, 0] = np.round(245 + 45 * np.cos(angles))
hex_vertices[1:, 1] = np.round(150 + 45 * np.sin(angles))
hex_colors = np.ones((7, 3), np.float32)
hex_colors[1:] = [[1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [1, 0, 1]]
hex_indices = np.array([[0, k, k % 6 + 1] for k in range(1, 7)], dtype=np.uint32).ravel()


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glVertexPointer(2, GL_INT, 0, tri_vertices)
    glColorPointer(3, GL_FLOAT, 0, tri_colors)
    glDrawArrays(GL_TRIANGLES, 0, 6)

    glVertexPointer(2, GL_INT, 0, hex_vertices)
    glColorPointer(3, GL_FLOAT, 0, hex_colors)
    glDrawElements(GL_TRIANGLES, len(hex_indices), GL_UNSIGNED_INT, hex_indices)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 280)
glutCreateWindow(b"varray")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
