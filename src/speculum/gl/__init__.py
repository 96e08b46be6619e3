"""speculum.gl: the OpenGL 1.x fixed-function API, headless, on speculum's pipeline.

PyOpenGL's names, signatures, argument forms and constant values::

    import speculum.gl as gl
    gl.create_context(256, 256)
    gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
    gl.glBegin(gl.GL_TRIANGLES); ...; gl.glEnd()
    pixels = gl.glReadPixels(0, 0, 256, 256, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)

Errors are recorded as the spec says and raised as :class:`GLError` (``err`` = the GL
code), as PyOpenGL does with error checking on; ``set_raise_errors(False)`` leaves them to
glGetError.  ``install()`` makes ``import OpenGL.GL`` (and GLU, GLUT) resolve to speculum.
"""
from .constants import *  # noqa: F401,F403
from . import api as _api
from .api import create_context, flush, get_current_context, make_current, set_raise_errors  # noqa: F401
from .errors import GLError, GLNotSupported  # noqa: F401

globals().update(_api._EXPORTS)

GLboolean = bool
GLfloat = float
GLdouble = float
GLint = int
GLuint = int


def read_image():
    """The current context's colour buffer as (H, W, 4) uint8, top row first."""
    flush()
    return _api._ctx().image_rgba()


def install():
    """Redirect ``import OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``, ``OpenGL.GLUT`` (and
    ``OpenGL.error``) to speculum, so that an unmodified PyOpenGL program runs on it.
    Call before the program imports OpenGL."""
    from .._redirect import install_opengl
    install_opengl()
