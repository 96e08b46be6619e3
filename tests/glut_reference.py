"""Run an unmodified PyOpenGL GLUT program on real freeglut + Mesa (under an X server) and
save its first frame: the reference for ``speculum run``.

    DISPLAY=:99 python glut_reference.py PROGRAM.py OUT.png

glutMainLoop is replaced: it calls the reshape callback (or glViewport) with the window
size, then the display callback once, reads the window's colour buffer and exits.
"""
import os
import runpy
import sys

import numpy as np
from OpenGL import GL, GLUT

program, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
registered = {}
window = {"size": (300, 300)}          # freeglut's default
real = {n: getattr(GLUT, n) for n in ("glutDisplayFunc", "glutReshapeFunc", "glutInitWindowSize")}


def display_func(f):
    registered["display"] = f
    return real["glutDisplayFunc"](f)


def reshape_func(f):
    registered["reshape"] = f
    return real["glutReshapeFunc"](f)


def init_window_size(w, h):
    window["size"] = (int(w), int(h))
    return real["glutInitWindowSize"](w, h)


def main_loop():
    w, h = window["size"]
    if "reshape" in registered:
        registered["reshape"](w, h)
    else:
        GL.glViewport(0, 0, w, h)
    registered["display"]()
    GL.glFinish()
    double = GLUT.glutGet(GLUT.GLUT_WINDOW_DOUBLEBUFFER)
    GL.glReadBuffer(GL.GL_BACK if double else GL.GL_FRONT)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    img = np.frombuffer(bytes(data), np.uint8).reshape(h, w, 4)[::-1]
    np.save(out, img)
    os._exit(0)


GLUT.glutDisplayFunc = display_func
GLUT.glutReshapeFunc = reshape_func
GLUT.glutInitWindowSize = init_window_size
GLUT.glutIdleFunc = lambda f: None          # animation is not run for the reference frame
GLUT.glutTimerFunc = lambda ms, f, v: None
GLUT.glutMainLoop = main_loop
sys.argv = [program]
os.chdir(os.path.dirname(program))
runpy.run_path(program, run_name="__main__")
