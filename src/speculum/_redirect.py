"""Make ``import OpenGL.GL`` & co. resolve to speculum's modules (``speculum run``)."""
import sys
import types


class _Missing(types.ModuleType):
    """A module whose missing names fail loudly, naming the function."""

    def __init__(self, name, real):
        super().__init__(name)
        self.__dict__.update({k: v for k, v in vars(real).items() if not k.startswith("__")})
        self.__real = real

    def __getattr__(self, attr):
        raise AttributeError(f"{self.__name__}.{attr} is not implemented by speculum "
                             f"(the program calls it: no image rather than a wrong one)")


def install_opengl():
    from . import gl, glu, glut
    from .gl import errors

    pkg = types.ModuleType("OpenGL")
    pkg.__path__ = []            # a package, so that "import OpenGL.GL" works
    pkg.ERROR_CHECKING = True
    pkg.ERROR_LOGGING = False
    pkg.ERROR_ON_COPY = False
    pkg.FULL_LOGGING = False
    pkg.__version__ = "3.1.7"
    mod_gl = _Missing("OpenGL.GL", gl)
    mod_glu = _Missing("OpenGL.GLU", glu)
    mod_glut = _Missing("OpenGL.GLUT", glut)
    mod_err = types.ModuleType("OpenGL.error")
    mod_err.GLError = errors.GLError
    mod_err.Error = errors.GLError
    mod_err.NullFunctionError = errors.GLNotSupported
    pkg.GL, pkg.GLU, pkg.GLUT, pkg.error = mod_gl, mod_glu, mod_glut, mod_err
    sys.modules.update({"OpenGL": pkg, "OpenGL.GL": mod_gl, "OpenGL.GLU": mod_glu,
                        "OpenGL.GLUT": mod_glut, "OpenGL.error": mod_err})
    # PyOpenGL also exposes GL 1.x through these paths
    for alias in ("OpenGL.GL.GL", "OpenGL.raw.GL"):
        sys.modules[alias] = mod_gl
