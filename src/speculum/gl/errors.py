"""GL errors, raised as PyOpenGL raises them (with error checking on)."""
from . import constants as C

DESCRIPTIONS = {
    C.GL_INVALID_ENUM: b"invalid enumerant",
    C.GL_INVALID_VALUE: b"invalid value",
    C.GL_INVALID_OPERATION: b"invalid operation",
    C.GL_STACK_OVERFLOW: b"stack overflow",
    C.GL_STACK_UNDERFLOW: b"stack underflow",
    C.GL_OUT_OF_MEMORY: b"out of memory",
}


class GLError(Exception):
    """A GL error: ``err`` is the GL error code, as in ``OpenGL.error.GLError``."""

    def __init__(self, err, baseOperation=None, cArguments=()):
        self.err = err
        self.description = DESCRIPTIONS.get(err, b"unknown error")
        self.baseOperation = baseOperation
        self.cArguments = cArguments
        super().__init__(f"GLError(err={err} (0x{err:04X}), description={self.description!r}, "
                         f"baseOperation={baseOperation}, cArguments={cArguments!r})")


class GLNotSupported(NotImplementedError):
    """A GL feature speculum does not implement: raised instead of drawing a wrong image."""
