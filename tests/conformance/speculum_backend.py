"""The conformance harness's adapter for speculum: render(draw, width, height) -> (h, w, 4)
uint8, top row first, honouring the same contract as the Mesa side (fresh context,
glViewport(0, 0, w, h), colour cleared to (0,0,0,0), depth to 1)."""
import numpy as np

NAME = "speculum"


def render(draw, width, height):
    import speculum.gl as gl
    import speculum.glu as glu
    import speculum.glut as glut

    gl.create_context(width, height)
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    try:
        draw(gl, glu, glut)
    except TypeError:
        draw(gl, glu)
    gl.glFinish()
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(bytes(data), dtype=np.uint8).reshape(height, width, 4)[::-1].copy()
