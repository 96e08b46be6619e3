"""The GL 1.x entry points, with PyOpenGL's names, signatures and argument forms.

Every entry point is declared with ``@entry``: it validates its arguments, records the
GL error the spec names (the first one sticks until glGetError) and raises
:class:`GLError` like PyOpenGL with error checking on (``set_raise_errors(False)`` turns
raising off), refuses to run between glBegin and glEnd unless the spec allows it, and is
recorded instead of (or as well as) executed while a display list is being compiled.
"""
import functools
import math
import operator
import re

import numpy as np

from . import constants as C
from ..core.color import to_u8
from ..raster.fragment_ops import fill_rows
from .draw import BLEND_FACTORS, PRIMITIVES, draw, shared_triangles, shared_triangles_apply
from .errors import GLError, GLNotSupported
from . import immediate
from .immediate import (LIVE, Batch, Chunk, CompiledBatch, SharedVertices, fast_color, fast_normal,
                        fast_texcoord, fast_vertex, merge_chunks)
from .state import (CAPABILITIES, CLIENT_ARRAYS, MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES,
                    MAX_LIGHTS, MAX_LIST_NESTING, MAX_MODELVIEW_STACK_DEPTH,
                    MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_SIZE, MAX_TEXTURE_STACK_DEPTH,
                    Context, LightState, MaterialState, TextureObject)

_current = None
_EXPORTS = {}


# --------------------------------------------------------------------------- context
def create_context(width, height):
    """A new offscreen context (RGBA8, 24-bit depth, 8-bit stencil), made current."""
    ctx = Context(width, height)
    make_current(ctx)
    return ctx


def make_current(ctx):
    global _current
    if ctx is not None and not isinstance(ctx, Context):
        raise TypeError("make_current expects a context from create_context()")
    if _current is not None and _current is not ctx:
        _flush(_current)
    _current = ctx
    LIVE.rec = ctx.recording if ctx is not None else None


def get_current_context():
    return _current


def set_raise_errors(flag):
    """True (default): GL errors raise GLError; False: only recorded for glGetError."""
    _ctx().raise_errors = bool(flag)


def _ctx():
    if _current is None:
        raise RuntimeError("no current GL context: call speculum.gl.create_context(width, height) "
                           "(or glutCreateWindow) first")
    return _current


class _Error(Exception):
    """Internal: an entry point found a GL error; the command has no effect."""

    def __init__(self, code):
        self.code = code


def _fail(code):
    raise _Error(code)


# calls that are executed immediately even while a list is being compiled (GL 2.1 5.4)
_NOT_COMPILED = {
    "glGenLists", "glNewList", "glEndList", "glDeleteLists", "glIsList", "glFeedbackBuffer",
    "glSelectBuffer", "glRenderMode", "glReadPixels", "glPixelStorei", "glPixelStoref",
    "glFlush", "glFinish", "glIsEnabled", "glGetError", "glGenTextures", "glDeleteTextures",
    "glIsTexture", "glEnableClientState", "glDisableClientState", "glVertexPointer",
    "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glSecondaryColorPointer",
    "glInterleavedArrays", "glPushClientAttrib", "glPopClientAttrib", "glGetString",
    "glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetLightfv",
    "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv", "glGetTexParameteriv",
    "glGetTexParameterfv", "glGetTexEnviv", "glGetTexEnvfv", "glGetClipPlane",
    "glGetPointerv", "glGetTexLevelParameteriv",
}
# calls allowed between glBegin and glEnd (GL 2.1 2.6.3)
_IN_BEGIN = {
    "glVertex", "glColor", "glSecondaryColor", "glNormal", "glTexCoord", "glMultiTexCoord",
    "glMaterial", "glEdgeFlag", "glArrayElement", "glEvalCoord", "glEvalPoint", "glIndex",
    "glFogCoord", "glCallList", "glCallLists", "glEnd",
}


# calls that leave the queued primitives' state alone: immediate-mode primitives drawn
# between two state changes are batched into one pass of the pipeline
_NO_FLUSH = re.compile(r"gl(Vertex|Color|SecondaryColor|Normal|TexCoord)[1-4](b|s|i|f|d|ub|us|ui)v?"
                       r"|glEdgeFlagv?|glBegin|glEnd|glArrayElement|glGet\w*|glIs\w*"
                       # the batch records these itself (``immediate.Batch``): the matrix
                       # mode changes nothing drawn, a new modelview is taken at the next
                       # glBegin, glMaterial becomes a per-vertex material
                       r"|glMatrixMode|glMaterial[fi]v?"
                       # the client's vertex arrays: a queued draw has copied what it read
                       # of them; a list's calls flush by their own entry points
                       r"|gl(Enable|Disable)ClientState|gl\w*Pointer|glInterleavedArrays"
                       r"|glCallLists?")
# calls that change the current matrix: they leave the batch alone while that matrix is
# the modelview (which glBegin records); the projection and texture matrices apply to the
# whole batch, so a change of them flushes it first
_MATRIX_CALL = re.compile(r"gl(PushMatrix|PopMatrix|LoadIdentity|(Load|Mult)(Transpose)?Matrix[fd]"
                          r"|Translate[fd]|Rotate[fd]|Scale[fd]|Frustum|Ortho)")


def _flush(ctx):
    """Draw what is queued: the array draws (``ctx.queued``) and the batch of
    immediate-mode primitives after them, in order, in one pipeline pass; a primitive
    still open (glBegin without glEnd) stays for its glEnd."""
    if ctx.begin_mode is not None:
        return
    chunks = ctx.queued
    batch = ctx.batch
    if batch is None and not chunks:
        return
    ctx.queued = []
    ctx.batch = None
    if batch is not None and batch.parts:
        chunks.append(batch.chunk())
    if not chunks:
        return
    c = merge_chunks(chunks)
    # (the modelviews recorded with the primitives: the current one may have changed
    # since, by calls that leave them queued)
    many = len(c.material_states) > 1          # glMaterial in the queue: one per vertex
    s = c.shared
    if s is not None and not many and shared_triangles_apply(ctx, c.parts, s):
        # one chunk whose vertices are shared between its primitives (a display list's
        # strips): each vertex transformed and lit once
        if s.triangles is None:
            s.triangles = shared_triangles(c.parts, s.index)
        draw(ctx, c.parts[0][0], s.pos, s.nrm, s.col, s.sec, s.tex, None, c.material_states,
             parts=c.parts, modelviews=c.modelviews, triangles=s.triangles)
        return
    draw(ctx, c.parts[0][0], c.pos, c.nrm, c.col, c.sec, c.tex, c.mat if many else None,
         c.material_states, parts=c.parts, edge_flags=c.edge, modelviews=c.modelviews,
         mesa_starts=c.mesa_starts, mesa_indexed=c.mesa_indexed)


def _queue(ctx, chunk):
    """Queue an array draw (``immediate.Chunk``) behind what is queued: the batch of
    immediate-mode primitives closes into a chunk before it, and a draw of another class
    (points, lines, triangles) flushes the queue first."""
    klass = (ctx.batch.klass if ctx.batch is not None
             else ctx.queued[0].klass if ctx.queued else chunk.klass)
    if klass != chunk.klass:
        _flush(ctx)
    elif ctx.batch is not None:
        if ctx.batch.parts:
            ctx.queued.append(ctx.batch.chunk())
        ctx.batch = None
    ctx.queued.append(chunk)
    ctx.queued_vertices = (ctx.queued_vertices if len(ctx.queued) > 1 else 0) + len(chunk)
    if ctx.queued_vertices > MAX_BATCH_VERTICES or len(ctx.queued) >= MAX_QUEUED:
        _flush(ctx)


_CLASS = {C.GL_POINTS: 0, C.GL_LINES: 1, C.GL_LINE_STRIP: 1, C.GL_LINE_LOOP: 1}
MAX_BATCH_VERTICES = 1 << 20
MAX_QUEUED = 4096                   # array draws queued at most (merging them is linear)


def flush():
    """Draw what immediate mode has queued (glFinish, glFlush and glReadPixels do this)."""
    if _current is not None:
        _flush(_current)


def entry(fn=None, *, name=None):
    """Declare a GL entry point implemented by fn(ctx, *args)."""
    if fn is None:
        return functools.partial(entry, name=name)
    gl_name = name or fn.__name__
    family = next((f for f in _IN_BEGIN if gl_name.startswith(f)), None)
    compiled = gl_name not in _NOT_COMPILED

    flushes = _NO_FLUSH.fullmatch(gl_name) is None
    matrix_call = _MATRIX_CALL.fullmatch(gl_name) is not None

    # (the tests ordered so that a call's constants decide first, and the context read
    # without a call: a course program's frame makes thousands of these calls besides
    # its vertices)
    @functools.wraps(fn)
    def call(*args):
        ctx = _current
        if ctx is None:
            ctx = _ctx()                  # (raises)
        if flushes and (ctx.batch is not None or ctx.queued) and ctx.begin_mode is None and not (
                matrix_call and ctx.matrix_mode == C.GL_MODELVIEW):
            _flush(ctx)
        if compiled and ctx.compiling is not None:
            ctx.compiling[2].append((call, _snapshot(args)))
            if ctx.compiling[1] == C.GL_COMPILE:
                return None
        if family is None and ctx.begin_mode is not None:
            # GL: INVALID_OPERATION; PyOpenGL reports it when glEnd checks the error
            _record(ctx, C.GL_INVALID_OPERATION, gl_name, args, defer=True)
            return None
        try:
            return fn(ctx, *args)
        except _Error as e:
            _record(ctx, e.code, gl_name, args, defer=ctx.begin_mode is not None)
            return None

    call.__name__ = gl_name
    call.__qualname__ = gl_name
    _EXPORTS[gl_name] = call
    return call


def _record(ctx, code, name, args, defer=False):
    if ctx.error == C.GL_NO_ERROR:
        ctx.error = code
    if ctx.raise_errors and not defer:
        err = ctx.error
        ctx.error = C.GL_NO_ERROR      # PyOpenGL's check consumes the error it raises
        raise GLError(err, name, tuple(args))


def _snapshot(args):
    return tuple(np.array(a, copy=True) if isinstance(a, np.ndarray) else
                 (list(a) if isinstance(a, list) else a) for a in args)


def _named(fn, name):
    fn.__name__ = fn.__qualname__ = name
    return fn


def _alias(name, fn):
    _EXPORTS[name] = fn
    return fn


# --------------------------------------------------------------------------- argument forms
def _values(args, n=None, name="value"):
    """Scalars or one sequence -> 1-D float64 array (PyOpenGL accepts lists, tuples, arrays)."""
    one = len(args) == 1 and (isinstance(args[0], (list, tuple, np.ndarray))
                              or not np.isscalar(args[0]))
    a = np.array(args[0] if one else args)      # (a copy: never a view of the caller's)
    if a.dtype.kind not in "biuf":
        # NumPy would turn None into NaN and "1.5" into 1.5; ctypes, under PyOpenGL,
        # refuses both
        raise TypeError(f"{name} expects numbers, got {args!r}")
    if a.dtype != np.float64:
        a = a.astype(np.float64)
    if a.ndim != 1:
        a = a.reshape(-1)
    if n is not None and a.size < n:
        raise TypeError(f"expected {n} values for {name}, got {a.size}")
    return a if n is None else a[:n]


# signed / unsigned integer -> [-1, 1] / [0, 1] (GL 2.1 table 2.9)
_INT_SCALE = {"b": ("s", 8), "s": ("s", 16), "i": ("s", 32), "ub": ("u", 8), "us": ("u", 16),
              "ui": ("u", 32)}


def _normalize_ints(a, t):
    kind, bits = _INT_SCALE[t]
    if kind == "u":
        return a / float(2 ** bits - 1)
    return (2.0 * a + 1.0) / float(2 ** bits - 1)


def _enum(value, allowed):
    try:
        v = int(value)
    except (TypeError, ValueError):
        _fail(C.GL_INVALID_ENUM)
    if v not in allowed:
        _fail(C.GL_INVALID_ENUM)
    return v


# --------------------------------------------------------------------------- errors, enables
@entry
def glGetError(ctx):
    e = ctx.error
    ctx.error = C.GL_NO_ERROR
    return e


def _cap(cap):
    try:
        cap = int(cap)
    except (TypeError, ValueError):
        _fail(C.GL_INVALID_ENUM)
    if cap not in CAPABILITIES:
        _fail(C.GL_INVALID_ENUM)
    return cap


@entry
def glEnable(ctx, cap):
    ctx.enabled[_cap(cap)] = True
    if int(cap) == C.GL_COLOR_MATERIAL:
        _track_color_material(ctx)


@entry
def glDisable(ctx, cap):
    ctx.enabled[_cap(cap)] = False


@entry
def glIsEnabled(ctx, cap):
    if int(cap) in ctx.client_enabled:
        return C.GL_TRUE if ctx.client_enabled[int(cap)] else C.GL_FALSE
    return C.GL_TRUE if ctx.enabled[_cap(cap)] else C.GL_FALSE


@entry
def glEnableClientState(ctx, array):
    ctx.client_enabled[_enum(array, CLIENT_ARRAYS)] = True


@entry
def glDisableClientState(ctx, array):
    ctx.client_enabled[_enum(array, CLIENT_ARRAYS)] = False


@entry
def glHint(ctx, target, mode):
    ctx.hints[int(target)] = _enum(mode, (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE))


@entry
def glFinish(ctx):
    pass      # every command has completed when it returns: rendering is synchronous


@entry
def glFlush(ctx):
    pass


@entry
def glGetString(ctx, name):
    from .. import __version__
    table = {C.GL_VENDOR: b"speculum", C.GL_RENDERER: b"speculum (Numba, CPU)",
             C.GL_VERSION: f"2.1 speculum {__version__}".encode(),
             C.GL_EXTENSIONS: b"GL_WIN_phong_shading GL_EXT_separate_specular_color "
                              b"GL_EXT_rescale_normal GL_EXT_blend_color GL_EXT_secondary_color"}
    if int(name) not in table:
        _fail(C.GL_INVALID_ENUM)
    return table[int(name)]


# --------------------------------------------------------------------------- framebuffer
@entry
def glViewport(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(C.GL_INVALID_VALUE)
    ctx.viewport = [int(x), int(y), int(min(width, 16384)), int(min(height, 16384))]


@entry
def glScissor(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(C.GL_INVALID_VALUE)
    ctx.scissor = [int(x), int(y), int(width), int(height)]


@entry
def glDepthRange(ctx, near, far):
    ctx.depth_range = [min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0)]


_alias("glDepthRangef", glDepthRange)


@entry
def glClearColor(ctx, r, g, b, a):
    ctx.clear_color = np.clip([r, g, b, a], 0.0, 1.0).astype(np.float64)


@entry
def glClearDepth(ctx, depth):
    ctx.clear_depth = min(max(float(depth), 0.0), 1.0)


_alias("glClearDepthf", glClearDepth)


@entry
def glClearStencil(ctx, s):
    ctx.clear_stencil = int(s) & 0xFF


@functools.lru_cache(maxsize=16)
def _clear_bytes(rgba):
    """The clear colour rgba (4 floats) as the 8-bit pixel, (4,) uint8, read-only (in
    float32, as every colour write of the GL path: ``fragment_ops.gl_byte``).  Cached: a
    frame's glClear uses the colour of the last one."""
    c = to_u8(np.asarray(rgba, dtype=np.float32))
    c.flags.writeable = False
    return c


@entry
def glClear(ctx, mask):
    mask = int(mask)
    allowed = C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT | C.GL_STENCIL_BUFFER_BIT | C.GL_ACCUM_BUFFER_BIT
    if mask & ~allowed:
        _fail(C.GL_INVALID_VALUE)
    x0, y0, x1, y1 = 0, 0, ctx.width, ctx.height
    if ctx.enabled[C.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    if x1 <= x0 or y1 <= y0:
        return
    # a clear of a whole buffer waits for the next draw, which writes the cleared values
    # as it draws (``Context.color``)
    whole = (x0, y0, x1, y1) == (0, 0, ctx.width, ctx.height)
    if mask & C.GL_COLOR_BUFFER_BIT:
        c = _clear_bytes(tuple(ctx.clear_color))
        if all(ctx.color_mask) and whole:
            ctx.clear_word = int(c.view(np.uint32)[0])
        elif all(ctx.color_mask):
            # one pass, a pixel's 4 bytes at a time
            fill_rows(ctx.color[y0:y1, x0:x1].view(np.uint32)[:, :, 0], c.view(np.uint32)[0])
        else:
            region = ctx.color[y0:y1, x0:x1]
            for k in range(4):
                if ctx.color_mask[k]:
                    region[:, :, k] = c[k]
    if mask & C.GL_DEPTH_BUFFER_BIT and ctx.depth_mask:
        if whole:
            # (as the buffer stores it: float32)
            ctx.clear_z = float(np.float32(ctx.clear_depth))
        else:
            fill_rows(ctx.depth[y0:y1, x0:x1], np.float32(ctx.clear_depth))
    if mask & C.GL_STENCIL_BUFFER_BIT:
        ctx.stencil[y0:y1, x0:x1] = ctx.clear_stencil


_DEPTH_FUNCS = tuple(range(C.GL_NEVER, C.GL_ALWAYS + 1))


@entry
def glDepthFunc(ctx, func):
    ctx.depth_func = _enum(func, _DEPTH_FUNCS)


@entry
def glDepthMask(ctx, flag):
    ctx.depth_mask = bool(flag)


@entry
def glColorMask(ctx, r, g, b, a):
    ctx.color_mask = [bool(r), bool(g), bool(b), bool(a)]


@entry
def glBlendFunc(ctx, sfactor, dfactor):
    s = _enum(sfactor, BLEND_FACTORS)
    d = _enum(dfactor, BLEND_FACTORS - {C.GL_SRC_ALPHA_SATURATE})
    ctx.blend_src_rgb = ctx.blend_src_alpha = s
    ctx.blend_dst_rgb = ctx.blend_dst_alpha = d


@entry
def glBlendFuncSeparate(ctx, srgb, drgb, salpha, dalpha):
    ctx.blend_src_rgb = _enum(srgb, BLEND_FACTORS)
    ctx.blend_dst_rgb = _enum(drgb, BLEND_FACTORS)
    ctx.blend_src_alpha = _enum(salpha, BLEND_FACTORS)
    ctx.blend_dst_alpha = _enum(dalpha, BLEND_FACTORS)


@entry
def glBlendColor(ctx, r, g, b, a):
    ctx.blend_color = np.clip([r, g, b, a], 0.0, 1.0).astype(np.float64)


@entry
def glBlendEquation(ctx, mode):
    mode = _enum(mode, (C.GL_FUNC_ADD, C.GL_FUNC_SUBTRACT, C.GL_FUNC_REVERSE_SUBTRACT, C.GL_MIN, C.GL_MAX))
    if mode != C.GL_FUNC_ADD:
        raise GLNotSupported("glBlendEquation: only GL_FUNC_ADD is implemented")
    ctx.blend_equation = mode


@entry
def glAlphaFunc(ctx, func, ref):
    ctx.alpha_func = _enum(func, _DEPTH_FUNCS)
    ctx.alpha_ref = min(max(float(ref), 0.0), 1.0)


@entry
def glStencilFunc(ctx, func, ref, mask):
    ctx.stencil_func = (_enum(func, _DEPTH_FUNCS), int(ref), int(mask))


@entry
def glStencilOp(ctx, fail, zfail, zpass):
    ops = (C.GL_KEEP, C.GL_ZERO, C.GL_REPLACE, C.GL_INCR, C.GL_DECR, C.GL_INVERT, C.GL_INCR_WRAP, C.GL_DECR_WRAP)
    ctx.stencil_op = (_enum(fail, ops), _enum(zfail, ops), _enum(zpass, ops))


@entry
def glStencilMask(ctx, mask):
    ctx.stencil_mask = int(mask) & 0xFF


@entry
def glLogicOp(ctx, opcode):
    ctx.logic_op = _enum(opcode, tuple(range(C.GL_CLEAR, C.GL_SET + 1)))


@entry
def glDrawBuffer(ctx, mode):
    _enum(mode, (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK, C.GL_FRONT_LEFT, C.GL_BACK_LEFT, C.GL_LEFT))


@entry
def glReadBuffer(ctx, mode):
    _enum(mode, (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_LEFT, C.GL_BACK_LEFT, C.GL_LEFT))


@entry
def glPixelStorei(ctx, pname, param):
    pname = int(pname)
    if pname in (C.GL_PACK_ALIGNMENT, C.GL_UNPACK_ALIGNMENT):
        if int(param) not in (1, 2, 4, 8):
            _fail(C.GL_INVALID_VALUE)
        if pname == C.GL_PACK_ALIGNMENT:
            ctx.pack_alignment = int(param)
        else:
            ctx.unpack_alignment = int(param)
    elif pname == C.GL_UNPACK_ROW_LENGTH:
        if int(param) < 0:
            _fail(C.GL_INVALID_VALUE)
        ctx.unpack_row_length = int(param)
    elif pname in (C.GL_PACK_ROW_LENGTH, C.GL_PACK_SKIP_ROWS, C.GL_PACK_SKIP_PIXELS,
                   C.GL_UNPACK_SKIP_ROWS, C.GL_UNPACK_SKIP_PIXELS, C.GL_PACK_SWAP_BYTES,
                   C.GL_UNPACK_SWAP_BYTES, C.GL_PACK_LSB_FIRST, C.GL_UNPACK_LSB_FIRST):
        if int(param) != 0:
            raise GLNotSupported(f"glPixelStore: only the default (0) is implemented for 0x{pname:04X}")
    else:
        _fail(C.GL_INVALID_ENUM)


_alias("glPixelStoref", glPixelStorei)

_FORMATS = {C.GL_RGB: 3, C.GL_RGBA: 4, C.GL_BGR: 3, C.GL_BGRA: 4, C.GL_RED: 1, C.GL_GREEN: 1,
            C.GL_BLUE: 1, C.GL_ALPHA: 1, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2,
            C.GL_DEPTH_COMPONENT: 1, C.GL_STENCIL_INDEX: 1}
_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
          C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
          C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64}


@entry
def glReadPixels(ctx, x, y, width, height, format, type):
    """Bottom row first, as GL.  GL_UNSIGNED_BYTE gives ``bytes`` (rows padded to
    GL_PACK_ALIGNMENT), other types a NumPy array shaped (width, height[, components]) as
    PyOpenGL returns it."""
    fmt = _enum(format, _FORMATS)
    typ = _enum(type, _TYPES)
    if width < 0 or height < 0:
        _fail(C.GL_INVALID_VALUE)
    x0, y0, w, h = int(x), int(y), int(width), int(height)
    # pixels outside the window read as 0 (undefined in GL)
    xs = np.clip(np.arange(x0, x0 + w), 0, ctx.width - 1)
    ys = np.clip(np.arange(y0, y0 + h), 0, ctx.height - 1)
    inside = ((np.arange(y0, y0 + h) >= 0) & (np.arange(y0, y0 + h) < ctx.height))[:, None] & \
             ((np.arange(x0, x0 + w) >= 0) & (np.arange(x0, x0 + w) < ctx.width))[None, :]
    if fmt == C.GL_DEPTH_COMPONENT:
        data = ctx.depth[np.ix_(ys, xs)].astype(np.float64)[:, :, None]
    elif fmt == C.GL_STENCIL_INDEX:
        data = ctx.stencil[np.ix_(ys, xs)].astype(np.float64)[:, :, None] / 255.0
    else:
        rgba = ctx.color[np.ix_(ys, xs)].astype(np.float64) / 255.0
        pick = {C.GL_RGB: [0, 1, 2], C.GL_RGBA: [0, 1, 2, 3], C.GL_BGR: [2, 1, 0], C.GL_BGRA: [2, 1, 0, 3],
                C.GL_RED: [0], C.GL_GREEN: [1], C.GL_BLUE: [2], C.GL_ALPHA: [3]}
        if fmt == C.GL_LUMINANCE:
            data = np.clip(rgba[:, :, :3].sum(axis=2, keepdims=True), 0, 1)
        elif fmt == C.GL_LUMINANCE_ALPHA:
            data = np.concatenate([np.clip(rgba[:, :, :3].sum(axis=2, keepdims=True), 0, 1), rgba[:, :, 3:]], axis=2)
        else:
            data = rgba[:, :, pick[fmt]]
    data = np.where(inside[:, :, None], data, 0.0)
    dt = _TYPES[typ]
    if np.issubdtype(dt, np.integer):
        info = np.iinfo(dt)
        if fmt == C.GL_STENCIL_INDEX:
            out = np.round(data * 255.0).astype(dt)
        else:
            out = np.floor(np.clip(data, 0, 1) * info.max + 0.5).astype(dt)
    else:
        out = data.astype(dt)
    comps = out.shape[2]
    if typ == C.GL_UNSIGNED_BYTE:
        row = out.reshape(h, w * comps)
        pad = (-row.shape[1]) % ctx.pack_alignment
        if pad:
            row = np.concatenate([row, np.zeros((h, pad), np.uint8)], axis=1)
        return row.tobytes()
    return out.reshape((w, h) if comps == 1 else (w, h, comps))


# --------------------------------------------------------------------------- matrices
_STACK_LIMITS = {C.GL_MODELVIEW: MAX_MODELVIEW_STACK_DEPTH, C.GL_PROJECTION: MAX_PROJECTION_STACK_DEPTH,
                 C.GL_TEXTURE: MAX_TEXTURE_STACK_DEPTH, C.GL_COLOR: 10}


@entry
def glMatrixMode(ctx, mode):
    ctx.matrix_mode = _enum(mode, _STACK_LIMITS)


@entry
def glLoadIdentity(ctx):
    ctx.matrix = np.eye(4)


def _matrix16(m):
    # (a copy: GL takes the values at the call, and a view of the caller's array would
    # change with it)
    a = np.array(m, dtype=np.float64).reshape(-1)
    if a.size != 16:
        raise TypeError(f"a matrix needs 16 values, got {a.size}")
    return a.reshape(4, 4).T        # GL column-major -> row-major


@entry
def glLoadMatrixf(ctx, m):
    ctx.matrix = _matrix16(m)


@entry
def glMultMatrixf(ctx, m):
    ctx.matrix = ctx.matrix @ _matrix16(m)


@entry
def glLoadTransposeMatrixf(ctx, m):
    ctx.matrix = _matrix16(m).T


@entry
def glMultTransposeMatrixf(ctx, m):
    ctx.matrix = ctx.matrix @ _matrix16(m).T


for _n, _f in (("glLoadMatrixd", glLoadMatrixf), ("glMultMatrixd", glMultMatrixf),
               ("glLoadTransposeMatrixd", glLoadTransposeMatrixf),
               ("glMultTransposeMatrixd", glMultTransposeMatrixf)):
    _alias(_n, _f)


@entry
def glPushMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) >= _STACK_LIMITS[ctx.matrix_mode]:
        _fail(C.GL_STACK_OVERFLOW)
    stack.append(stack[-1].copy())


@entry
def glPopMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) <= 1:
        _fail(C.GL_STACK_UNDERFLOW)
    stack.pop()


# The matrix calls run between the objects of a scene, a few per object: each builds its
# matrix M from Python floats (NumPy scalars, np.eye and a nested list cost more than the
# product) and multiplies as GL does, C = C M (np.dot: 0.7x as long as @ for 4 x 4, the
# same product).
def _matrix_of(*m):
    """A (4, 4) float64 matrix from its 16 entries, row by row (0.55x as long as from a
    nested list)."""
    return np.array(m).reshape(4, 4)


@entry
def glTranslatef(ctx, x, y, z):
    ctx.matrix = np.dot(ctx.matrix, _matrix_of(1.0, 0.0, 0.0, float(x), 0.0, 1.0, 0.0, float(y),
                                               0.0, 0.0, 1.0, float(z), 0.0, 0.0, 0.0, 1.0))


@entry
def glScalef(ctx, x, y, z):
    ctx.matrix = np.dot(ctx.matrix, _matrix_of(float(x), 0.0, 0.0, 0.0, 0.0, float(y), 0.0, 0.0,
                                               0.0, 0.0, float(z), 0.0, 0.0, 0.0, 0.0, 1.0))


@entry
def glRotatef(ctx, angle, x, y, z):
    angle, x, y, z = float(angle), float(x), float(y), float(z)
    if not (math.isfinite(angle) and math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        raise ValueError(f"glRotate: the angle and axis must be finite, got {angle!r}, "
                         f"{[x, y, z]}")
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0:
        return      # GL: a zero axis leaves the matrix unchanged (Mesa)
    ctx.matrix = np.dot(ctx.matrix, _rotation(angle, x / n, y / n, z / n))


def _rotation(angle_deg, x, y, z):
    """The rotation matrix (4, 4) of ``core.transforms.rotate(angle_deg, (x, y, z))`` for
    a unit axis, computed in Python floats (NumPy scalars cost more than the product):
    the axis normalised again as rotate does, then its formula."""
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    t = math.radians(float(angle_deg))
    c, s = math.cos(t), math.sin(t)
    C = 1.0 - c
    return _matrix_of(x * x * C + c, x * y * C - z * s, x * z * C + y * s, 0.0,
                      y * x * C + z * s, y * y * C + c, y * z * C - x * s, 0.0,
                      x * z * C - y * s, y * z * C + x * s, z * z * C + c, 0.0,
                      0.0, 0.0, 0.0, 1.0)


@entry
def glFrustum(ctx, left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        _fail(C.GL_INVALID_VALUE)
    from ..core.transforms import frustum
    ctx.matrix = ctx.matrix @ frustum(left, right, bottom, top, near, far)


@entry
def glOrtho(ctx, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        _fail(C.GL_INVALID_VALUE)
    from ..core.transforms import ortho
    ctx.matrix = ctx.matrix @ ortho(left, right, bottom, top, near, far)


for _n, _f in (("glTranslated", glTranslatef), ("glScaled", glScalef), ("glRotated", glRotatef),
               ("glFrustumf", glFrustum), ("glOrthof", glOrtho)):
    _alias(_n, _f)


# --------------------------------------------------------------------------- vertices
_PRIMITIVE_ENUMS = {m: m for m in PRIMITIVES}     # a valid mode -> itself, an int


@entry
def glBegin(ctx, mode):
    try:
        mode = _PRIMITIVE_ENUMS[mode]     # (a course program's frame has hundreds of glBegin)
    except (KeyError, TypeError):
        mode = _enum(mode, PRIMITIVES)
    klass = _CLASS.get(mode, 2)
    if (ctx.batch is not None and ctx.batch.klass != klass) or (
            ctx.queued and ctx.queued[0].klass != klass):
        _flush(ctx)
    mv = ctx.stacks[C.GL_MODELVIEW][-1]
    if ctx.batch is None:
        ctx.batch = Batch(klass, (ctx.front, ctx.back), mv)
    elif mv is not ctx.batch._mv:
        ctx.batch.modelview(mv)
    ctx.begin_mode = mode
    ctx.batch.begin(mode, ctx.current_normal, ctx.current_color, ctx.current_secondary,
                    ctx.current_texcoord, ctx.current_edge_flag)
    ctx.primitive = ctx.batch
    # while a list is compiled every call must go through its entry point to be recorded
    ctx.recording = LIVE.rec = ctx.batch if ctx.compiling is None else None


def _track_color_material(ctx):
    """With GL_COLOR_MATERIAL enabled the tracked material colours follow the current
    colour (GL 2.1 2.14.3).  Inside glBegin/glEnd the vertices carry their colours to the
    lighting stage and the material state is brought up to date at glEnd."""
    if not ctx.enabled[C.GL_COLOR_MATERIAL] or ctx.begin_mode is not None:
        return
    c = np.array(ctx.current_color, dtype=np.float64)
    face, mode = ctx.color_material_face, ctx.color_material_mode
    for f, m in ((C.GL_FRONT, ctx.front), (C.GL_BACK, ctx.back)):
        if face not in (f, C.GL_FRONT_AND_BACK):
            continue
        if mode in (C.GL_AMBIENT, C.GL_AMBIENT_AND_DIFFUSE):
            m.ambient = c.copy()
        if mode in (C.GL_DIFFUSE, C.GL_AMBIENT_AND_DIFFUSE):
            m.diffuse = c.copy()
        if mode == C.GL_SPECULAR:
            m.specular = c.copy()
        if mode == C.GL_EMISSION:
            m.emission = c.copy()


@entry
def glEnd(ctx):
    if ctx.begin_mode is None:
        _fail(C.GL_INVALID_OPERATION)
    batch = ctx.primitive
    batch.sync(ctx)
    ctx.begin_mode = None
    ctx.primitive = ctx.recording = LIVE.rec = None
    if ctx.error != C.GL_NO_ERROR and ctx.raise_errors:
        # an error recorded between glBegin and glEnd surfaces here, as with PyOpenGL
        batch.discard()
        _fail(ctx.error)
    enabled = ctx.enabled
    # (one lookup of the five flags: glEnd is called once a primitive, and the loop of
    # _check_supported took a fifth of a glBegin/glEnd pair's time)
    if any(_UNSUPPORTED_FLAGS(enabled)) and batch.open_vertices():
        try:
            _check_supported(ctx)
        except GLNotSupported:
            batch.discard()
            raise
    batch.end()
    if len(batch.positions) > 4 * MAX_BATCH_VERTICES:
        _flush(ctx)
    # batched primitives take the tracked colours from their vertices, so bringing the
    # material up to date here does not change them
    if enabled[C.GL_COLOR_MATERIAL]:
        _track_color_material(ctx)


_UNSUPPORTED = ((C.GL_POLYGON_STIPPLE, "GL_POLYGON_STIPPLE"), (C.GL_COLOR_LOGIC_OP, "GL_COLOR_LOGIC_OP"),
                (C.GL_TEXTURE_GEN_S, "GL_TEXTURE_GEN_S"), (C.GL_TEXTURE_GEN_T, "GL_TEXTURE_GEN_T"),
                (C.GL_TEXTURE_1D, "GL_TEXTURE_1D"))
_UNSUPPORTED_FLAGS = operator.itemgetter(*(cap for cap, _ in _UNSUPPORTED))


def _check_supported(ctx):
    """Refuse state whose effect speculum does not render, naming it (no silent wrong image)."""
    enabled = ctx.enabled
    for cap, what in _UNSUPPORTED:
        if enabled[cap]:
            raise GLNotSupported(f"{what} is enabled: speculum does not implement it yet")


def _floats(args, n, name):
    """n floats from scalars or one sequence (the hot path of immediate mode: no NumPy for
    plain scalars).  More scalars than n is a TypeError, as PyOpenGL's ctypes call
    raises for glVertex3f(x, y, z, w)."""
    if len(args) > n:
        raise TypeError(f"{name}{n} takes {n} values, got {len(args)}")
    try:
        if n == 3:
            return (float(args[0]), float(args[1]), float(args[2]))
        if n == 2:
            return (float(args[0]), float(args[1]))
        if n == 4:
            return (float(args[0]), float(args[1]), float(args[2]), float(args[3]))
    except (TypeError, IndexError):
        pass
    return tuple(float(a) for a in _values(args, n, name))


def _vertex(n, t):
    def impl(ctx, *args):
        v = _floats(args, n, "glVertex")
        if ctx.begin_mode is None:
            return     # GL: a vertex outside glBegin/glEnd has undefined effect; ignore
        ctx.primitive.vertex(v[0], v[1], v[2] if n >= 3 else 0.0, v[3] if n >= 4 else 1.0)
    return impl


def _color(n, t):
    def impl(ctx, *args):
        v = _floats(args, n, "glColor")
        if t in _INT_SCALE:
            v = tuple(_normalize_ints(np.array(v), t))
        ctx.current_color = v if n == 4 else (v[0], v[1], v[2], 1.0)
        if ctx.begin_mode is not None:
            ctx.primitive.color(ctx.current_color)
        elif ctx.enabled[C.GL_COLOR_MATERIAL]:
            _track_color_material(ctx)
    return impl


def _secondary(t):
    def impl(ctx, *args):
        v = _floats(args, 3, "glSecondaryColor")
        if t in _INT_SCALE:
            v = tuple(_normalize_ints(np.array(v), t))
        ctx.current_secondary = (v[0], v[1], v[2], 1.0)
        if ctx.begin_mode is not None:
            ctx.primitive.secondary(ctx.current_secondary)
    return impl


def _normal(t):
    def impl(ctx, *args):
        v = _floats(args, 3, "glNormal")
        if t in ("b", "s", "i"):
            v = tuple(_normalize_ints(np.array(v), t))
        ctx.current_normal = v
        if ctx.begin_mode is not None:
            ctx.primitive.normal(v)
    return impl


def _texcoord(n):
    def impl(ctx, *args):
        v = _floats(args, n, "glTexCoord")
        ctx.current_texcoord = v + (0.0, 0.0, 0.0, 1.0)[n:]
        if ctx.begin_mode is not None:
            ctx.primitive.texcoord(ctx.current_texcoord)
    return impl


for _t in ("f", "d", "i", "s"):
    for _n in (2, 3, 4):
        for _v in ("", "v"):
            entry(_vertex(_n, _t), name=f"glVertex{_n}{_t}{_v}")
for _t in ("f", "d", "b", "s", "i", "ub", "us", "ui"):
    for _n in (3, 4):
        for _v in ("", "v"):
            entry(_color(_n, _t), name=f"glColor{_n}{_t}{_v}")
    for _v in ("", "v"):
        entry(_secondary(_t), name=f"glSecondaryColor3{_t}{_v}")
for _t in ("f", "d", "b", "s", "i"):
    for _v in ("", "v"):
        entry(_normal(_t), name=f"glNormal3{_t}{_v}")
for _t in ("f", "d", "i", "s"):
    for _n in (1, 2, 3, 4):
        for _v in ("", "v"):
            entry(_texcoord(_n), name=f"glTexCoord{_n}{_t}{_v}")


# the plain calls between glBegin and glEnd take a fast path (``immediate``); the entry
# points above remain their fallback for everything else
for _v in ("", "v"):
    for _n in (2, 3, 4):
        for _t in ("f", "d", "i", "s"):
            _name = f"glVertex{_n}{_t}{_v}"
            _EXPORTS[_name] = _named(fast_vertex(_n, _EXPORTS[_name]), _name)
    for _t in ("f", "d"):
        _name = f"glNormal3{_t}{_v}"
        _EXPORTS[_name] = _named(fast_normal(_EXPORTS[_name]), _name)
        for _n in (3, 4):
            _name = f"glColor{_n}{_t}{_v}"
            _EXPORTS[_name] = _named(fast_color(_n, _EXPORTS[_name]), _name)
    for _n in (1, 2, 3, 4):
        for _t in ("f", "d", "i", "s"):
            _name = f"glTexCoord{_n}{_t}{_v}"
            _EXPORTS[_name] = _named(fast_texcoord(_n, _EXPORTS[_name]), _name)


@entry
def glEdgeFlag(ctx, flag):
    ctx.current_edge_flag = bool(flag)
    if ctx.begin_mode is not None:
        ctx.primitive.edge_flag(ctx.current_edge_flag)


_alias("glEdgeFlagv", glEdgeFlag)


def _rect(ctx_unused, x1, y1, x2, y2):
    """glRect: the polygon (x1, y1) (x2, y1) (x2, y2) (x1, y2) (GL 2.1 section 2.10)."""
    vertex = _EXPORTS["glVertex2f"]
    glBegin(C.GL_POLYGON)
    vertex(x1, y1)
    vertex(x2, y1)
    vertex(x2, y2)
    vertex(x1, y2)
    glEnd()


for _t in ("f", "d", "i", "s"):
    def _mk():
        def glRect(*args):
            if len(args) == 2:            # glRect*v(v1, v2)
                (x1, y1), (x2, y2) = args
            else:
                x1, y1, x2, y2 = args
            ctx = _ctx()
            if ctx.begin_mode is not None:
                _record(ctx, C.GL_INVALID_OPERATION, "glRect", args, defer=True)
                return
            _rect(ctx, x1, y1, x2, y2)
        return glRect
    _alias(f"glRect{_t}", _mk())
    _alias(f"glRect{_t}v", _EXPORTS[f"glRect{_t}"])


# --------------------------------------------------------------------------- vertex arrays
_ARRAY_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
                C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
                C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64}


def _set_pointer(ctx, array, size, type, stride, pointer, sizes, types):
    if size not in sizes or stride < 0:
        _fail(C.GL_INVALID_VALUE)
    if int(type) not in types:
        _fail(C.GL_INVALID_ENUM)
    if pointer is None:
        ctx.pointers.pop(array, None)
        return
    dt = np.dtype(_ARRAY_TYPES[int(type)])
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(pointer), np.uint8)
    else:
        a = np.asarray(pointer)
        if a.dtype != dt:
            # PyOpenGL converts Python sequences (and arrays of another type) to the GL type
            a = a.astype(dt)
        raw = np.frombuffer(np.ascontiguousarray(a).tobytes(), np.uint8)
    ctx.pointers[array] = (int(size), dt, int(stride) or int(size) * dt.itemsize, raw)


@entry
def glVertexPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, C.GL_VERTEX_ARRAY, size, type, stride, pointer, (2, 3, 4),
                 (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE))


@entry
def glNormalPointer(ctx, type, stride, pointer):
    _set_pointer(ctx, C.GL_NORMAL_ARRAY, 3, type, stride, pointer, (3,),
                 (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE))


@entry
def glColorPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, C.GL_COLOR_ARRAY, size, type, stride, pointer, (3, 4), tuple(_ARRAY_TYPES))


@entry
def glSecondaryColorPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, C.GL_SECONDARY_COLOR_ARRAY, size, type, stride, pointer, (3,), tuple(_ARRAY_TYPES))


@entry
def glTexCoordPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, C.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer, (1, 2, 3, 4),
                 (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE))


# PyOpenGL's typed conveniences: glVertexPointerf(array) etc. take the size from the array
for _name, _setter, _t in (("glVertexPointer", glVertexPointer, C.GL_FLOAT),
                           ("glColorPointer", glColorPointer, C.GL_FLOAT),
                           ("glTexCoordPointer", glTexCoordPointer, C.GL_FLOAT)):
    def _mk(setter, t, dtype):
        def typed(array):
            a = np.asarray(array, dtype=dtype)
            return setter(a.shape[-1] if a.ndim > 1 else 1, t, 0, a)
        return typed
    _alias(_name + "f", _mk(_setter, _t, np.float32))
    _alias(_name + "d", _mk(_setter, C.GL_DOUBLE if _t == C.GL_FLOAT else _t, np.float64))
_alias("glNormalPointerf", lambda array: glNormalPointer(C.GL_FLOAT, 0, np.asarray(array, np.float32)))
_alias("glNormalPointerd", lambda array: glNormalPointer(C.GL_DOUBLE, 0, np.asarray(array, np.float64)))


def _past_end(ctx, array, top):
    """Whether element top of an enabled client array lies past the array's end."""
    size, dt, stride, raw = ctx.pointers[array]
    return top * stride + size * dt.itemsize > raw.size


def _fetch(ctx, array, idx):
    """Elements idx (N,) of an enabled client array: (N, size) float64."""
    size, dt, stride, raw = ctx.pointers[array]
    if len(idx) and _past_end(ctx, array, int(idx.max())):
        raise IndexError(f"vertex array read past its end: element {int(idx.max())} needs "
                         f"{int(idx.max()) * stride + size * dt.itemsize} bytes, the array "
                         f"has {raw.size}")
    if len(idx) == 0:
        return np.zeros((0, size))
    # the elements as a strided view of the bytes (numpy reads unaligned elements too),
    # gathered: the same values as reading each element's bytes, in a few NumPy calls
    count = (raw.size - size * dt.itemsize) // stride + 1
    elements = np.ndarray((count, size), dtype=dt, buffer=raw, strides=(stride, dt.itemsize))
    return elements[idx].astype(np.float64)


def _array_attributes(ctx, idx):
    """Positions, normals, colours, secondary, texcoords for array elements idx."""
    n = len(idx)
    v = _fetch(ctx, C.GL_VERTEX_ARRAY, idx)
    pos = np.zeros((n, 4))
    pos[:, 3] = 1.0
    pos[:, :v.shape[1]] = v
    def attr(array, current, width, norm_ints):
        if ctx.client_enabled[array] and array in ctx.pointers:
            a = _fetch(ctx, array, idx)
            size, dt, _, _ = ctx.pointers[array]
            if norm_ints and np.issubdtype(dt, np.integer):
                code = {np.int8: "b", np.uint8: "ub", np.int16: "s", np.uint16: "us",
                        np.int32: "i", np.uint32: "ui"}[dt.type]
                a = _normalize_ints(a, code)
            out = np.empty((n, len(current)))
            out[:] = current
            out[:, :a.shape[1]] = a
            if width == 4 and a.shape[1] == 3:
                out[:, 3] = 1.0
            return out
        out = np.empty((n, len(current)))
        out[:] = current
        return out
    nrm = attr(C.GL_NORMAL_ARRAY, ctx.current_normal, 3, True)
    col = attr(C.GL_COLOR_ARRAY, ctx.current_color, 4, True)
    sec = attr(C.GL_SECONDARY_COLOR_ARRAY, ctx.current_secondary, 4, True)
    tex = attr(C.GL_TEXTURE_COORD_ARRAY, ctx.current_texcoord, 4, False)
    if ctx.client_enabled[C.GL_TEXTURE_COORD_ARRAY] and C.GL_TEXTURE_COORD_ARRAY in ctx.pointers:
        size = ctx.pointers[C.GL_TEXTURE_COORD_ARRAY][0]
        if size < 4:
            tex[:, 3] = 1.0
            if size < 3:
                tex[:, 2] = 0.0
            if size < 2:
                tex[:, 1] = 0.0
    return pos, nrm, col, sec, tex


def _queue_arrays(ctx, mode, pos, nrm, col, sec, tex, shared, indexed):
    """A vertex-array draw of the whole arrays, queued (``_queue``); with shared
    (``immediate.SharedVertices``) the arrays may be None: they are made from it if the
    draw needs them."""
    n = len(pos) if pos is not None else len(shared.index)
    if n == 0:
        return
    _queue(ctx, Chunk.of_arrays(_CLASS.get(mode, 2), [(mode, n)], pos, nrm, col, sec,
                                tex, None, ctx.front, ctx.back, ctx.modelview, indexed, shared))


def _indexed_attributes(ctx, mode, idx, indexed):
    """The attributes of array elements idx (N,) for a draw of mode: (pos, nrm, col,
    sec, tex, shared).  A glDrawElements of triangles whose elements repeat (a mesh's
    vertex is in about six triangles) fetches each element once, as shared vertices
    (``immediate.SharedVertices``), and the per-vertex arrays are None; otherwise they
    are the elements' attributes and shared is None."""
    if indexed and _CLASS.get(mode, 2) == 2 and mode != C.GL_QUADS and len(idx):
        top = int(idx.max())
        # (an index past the vertex array's end: the error of the plain fetch below)
        if not _past_end(ctx, C.GL_VERTEX_ARRAY, top):
            if top < 8 * len(idx) + 4096:
                # the elements used, marked in a table as long as the array's used part
                seen = np.zeros(top + 1, np.bool_)
                seen[idx] = True
                elements = np.flatnonzero(seen)
                rank = np.cumsum(seen, dtype=np.int32) - np.int32(1)
                index = rank[idx]
            else:
                # a few indices into a long array: sorted instead
                elements, index = np.unique(idx, return_inverse=True)
                index = index.reshape(-1).astype(np.int32)
            if len(elements) <= immediate.SHARED_AT_MOST * len(idx):
                shared = SharedVertices(index, *_array_attributes(ctx, elements))
                return None, None, None, None, None, shared
    return (*_array_attributes(ctx, idx), None)


def _draw_indices(ctx, mode, idx, indexed=False):
    if not ctx.client_enabled[C.GL_VERTEX_ARRAY] or C.GL_VERTEX_ARRAY not in ctx.pointers:
        return      # GL: nothing is drawn without a vertex array
    _check_supported(ctx)
    pos, nrm, col, sec, tex, shared = _indexed_attributes(ctx, mode, idx, indexed)
    if ctx.client_enabled[C.GL_COLOR_ARRAY] and len(idx):
        # GL: the current colour becomes the last one
        last = col[-1] if shared is None else shared.col[shared.index[-1]]
        ctx.current_color = tuple(last)
    _queue_arrays(ctx, mode, pos, nrm, col, sec, tex, shared, indexed)


def _compiled_draw(mode, pos, nrm, col, sec, tex, shared, indexed=False):
    """Replay of a vertex-array draw recorded into a display list (data dereferenced at
    compile time, as the spec says)."""
    def replay(*_):
        ctx = _ctx()
        if ctx.compiling is not None:
            ctx.compiling[2].append((replay, ()))
            if ctx.compiling[1] == C.GL_COMPILE:
                return
        _check_supported(ctx)
        _queue_arrays(ctx, mode, pos, nrm, col, sec, tex, shared, indexed)
    return replay


def _array_draw(name, mode, idx, indexed=False):
    ctx = _ctx()
    if ctx.begin_mode is not None:
        _record(ctx, C.GL_INVALID_OPERATION, name, (mode,))
        return
    try:
        mode = _enum(mode, PRIMITIVES)
    except _Error as e:
        _record(ctx, e.code, name, (mode,))
        return
    if ctx.compiling is not None:
        if not ctx.client_enabled[C.GL_VERTEX_ARRAY] or C.GL_VERTEX_ARRAY not in ctx.pointers:
            return
        data = _indexed_attributes(ctx, mode, idx, indexed)
        replay = _compiled_draw(mode, *data, indexed=indexed)
        ctx.compiling[2].append((replay, ()))
        if ctx.compiling[1] == C.GL_COMPILE:
            return
        _check_supported(ctx)
        _queue_arrays(ctx, mode, *data, indexed)
        return
    _draw_indices(ctx, mode, idx, indexed)


def glDrawArrays(mode, first, count):
    if count < 0 or first < 0:
        _record(_ctx(), C.GL_INVALID_VALUE, "glDrawArrays", (mode, first, count))
        return
    _array_draw("glDrawArrays", mode, np.arange(int(first), int(first) + int(count)))


_EXPORTS["glDrawArrays"] = glDrawArrays

_INDEX_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_UNSIGNED_SHORT: np.uint16, C.GL_UNSIGNED_INT: np.uint32}


def glDrawElements(mode, count, type, indices):
    ctx = _ctx()
    if count < 0:
        _record(ctx, C.GL_INVALID_VALUE, "glDrawElements", (mode, count, type))
        return
    if int(type) not in _INDEX_TYPES:
        _record(ctx, C.GL_INVALID_ENUM, "glDrawElements", (mode, count, type))
        return
    if isinstance(indices, (bytes, bytearray)):
        idx = np.frombuffer(bytes(indices), _INDEX_TYPES[int(type)])
    else:
        idx = np.asarray(indices).reshape(-1).astype(_INDEX_TYPES[int(type)])
    idx = idx[:int(count)].astype(np.int64)
    _array_draw("glDrawElements", mode, idx, indexed=True)


_EXPORTS["glDrawElements"] = glDrawElements


def glDrawRangeElements(mode, start, end, count, type, indices):
    if end < start:
        _record(_ctx(), C.GL_INVALID_VALUE, "glDrawRangeElements", (mode, start, end, count))
        return
    glDrawElements(mode, count, type, indices)


_EXPORTS["glDrawRangeElements"] = glDrawRangeElements


@entry
def glArrayElement(ctx, i):
    if not ctx.client_enabled[C.GL_VERTEX_ARRAY] or C.GL_VERTEX_ARRAY not in ctx.pointers:
        return
    if ctx.begin_mode is not None:
        ctx.primitive.sync(ctx)        # the current values the element does not replace
    pos, nrm, col, sec, tex = _array_attributes(ctx, np.array([int(i)]))
    ctx.current_normal, ctx.current_secondary, ctx.current_texcoord = tuple(nrm[0]), tuple(sec[0]), tuple(tex[0])
    if ctx.client_enabled[C.GL_COLOR_ARRAY]:
        ctx.current_color = tuple(col[0])
    if ctx.begin_mode is not None:
        prim = ctx.primitive
        prim.normal(ctx.current_normal)
        prim.secondary(ctx.current_secondary)
        prim.texcoord(ctx.current_texcoord)
        prim.color(ctx.current_color)
        prim.vertex(*(float(c) for c in pos[0]))


# --------------------------------------------------------------------------- display lists
@entry
def glGenLists(ctx, n):
    if n < 0:
        _fail(C.GL_INVALID_VALUE)
    if n == 0:
        return 0
    base = 1
    while any(base + k in ctx.lists for k in range(n)):
        base += 1
    for k in range(n):
        ctx.lists[base + k] = []
    return base


@entry
def glNewList(ctx, name, mode):
    if name == 0:
        _fail(C.GL_INVALID_VALUE)
    mode = _enum(mode, (C.GL_COMPILE, C.GL_COMPILE_AND_EXECUTE))
    if ctx.compiling is not None:
        _fail(C.GL_INVALID_OPERATION)
    ctx.compiling = (int(name), mode, [])


@entry
def glEndList(ctx):
    if ctx.compiling is None:
        _fail(C.GL_INVALID_OPERATION)
    name, _, calls = ctx.compiling
    ctx.compiling = None
    ctx.lists[name] = _compile_list(calls)


# the calls of a display list that a compiled run may contain, besides glBegin and glEnd
_RUN_CALL = re.compile(r"gl(Vertex[234]|Normal3|Color[34]|SecondaryColor3|TexCoord[1-4])"
                       r"(b|s|i|f|d|ub|us|ui)v?|glEdgeFlagv?")
_CURRENT = ("current_normal", "current_color", "current_secondary", "current_texcoord",
            "current_edge_flag")


class _Recorder:
    """The stand-in context a display list's immediate-mode calls run against at
    glEndList, through their own entry points' bodies: they record into a CompiledBatch.
    begin_mode is never None, so that every attribute call is recorded (in or out of a
    primitive); current values start unknown (None) and end as the run leaves them."""

    def __init__(self):
        self.begin_mode = 0
        self.primitive = CompiledBatch(None, None)
        for attr in _CURRENT:
            setattr(self, attr, None)


def _compile_list(calls):
    """A display list's calls with each run of immediate-mode calls (whole glBegin/glEnd
    primitives and the attribute calls between them) replaced by compiled replays
    (``immediate.CompiledBatch``).  Anything else, and any primitive that has another
    call inside (glMaterial, glCallList, ...) or does not end in the list, stays a call."""
    out, run = [], []
    closed = 0          # run[:closed] ends outside a primitive
    inside = False      # in a primitive of the run
    raw = False         # in a primitive that stays calls (up to its glEnd)

    def finish():
        nonlocal run, closed
        out.extend(_compiled_runs(run[:closed]))
        out.extend(run[closed:])
        run, closed = [], 0

    for fn, args in calls:
        name = getattr(fn, "__name__", "")
        if raw:
            out.append((fn, args))
            raw = name != "glEnd"
        elif name == "glBegin" and not inside:
            run.append((fn, args))
            inside = True
        elif name == "glEnd" and inside:
            run.append((fn, args))
            inside = False
            closed = len(run)
        elif _RUN_CALL.fullmatch(name) and hasattr(fn, "__wrapped__"):
            run.append((fn, args))
            if not inside:
                closed = len(run)
        else:
            raw = inside and name != "glEnd"
            inside = False
            finish()
            out.append((fn, args))
    finish()
    return out


def _compiled_runs(calls):
    """[(replay, ())] for a run of immediate-mode calls, one replay per class of
    primitive (points, lines, triangles) in order; the calls as they are where one of them
    fails (the error then comes, as before, when the list is called)."""
    if not any(fn.__name__ == "glBegin" for fn, _ in calls):
        return calls
    out, rec, start, inside = [], None, 0, False
    try:
        for i, (fn, args) in enumerate(calls):
            name = fn.__name__
            if name == "glBegin":
                mode = _enum(args[0], PRIMITIVES)
                klass = _CLASS.get(mode, 2)
                if rec is not None and rec.primitive.klass not in (None, klass):
                    out.append(_freeze(rec, calls[start:i]))
                    rec, start = None, i
                rec = rec or _Recorder()
                rec.primitive.klass = klass
                rec.primitive.open(mode)
                inside = True
            elif name == "glEnd":
                rec.primitive.end()
                inside = False
            else:
                rec = rec or _Recorder()
                if name.startswith("glVertex") and not inside:
                    continue            # a vertex outside glBegin/glEnd does nothing
                fn.__wrapped__(rec, *args)
        out.append(_freeze(rec, calls[start:]))
    except (_Error, TypeError, ValueError, IndexError, OverflowError):
        return calls
    return out


def _freeze(rec, calls):
    cb = rec.primitive
    cb.freeze(calls, {attr: getattr(rec, attr) for attr in _CURRENT
                      if getattr(rec, attr) is not None})

    def replay():
        _run_compiled(_ctx(), cb)
    replay.__name__ = "compiled immediate mode"
    return (replay, ())


def _run_compiled(ctx, cb):
    """Call a compiled run: its primitives in one draw, with the attributes it does not
    set taken from the current values; then the current values it leaves."""
    if ctx.begin_mode is not None:
        # called between glBegin and glEnd (glCallList is allowed there): as calls
        for fn, args in cb.calls:
            fn(*args)
        return
    if cb.parts:
        _check_supported(ctx)
        initial = (ctx.current_normal, ctx.current_color, ctx.current_secondary,
                   ctx.current_texcoord, (float(ctx.current_edge_flag),))
        pos, nrm, col, sec, tex, edge = cb.arrays(initial)
        # queued: a list called per object, between matrix and material changes, joins
        # the objects' one draw
        _queue(ctx, Chunk.of_arrays(cb.klass, cb.parts, pos, nrm, col, sec, tex, edge,
                                    ctx.front, ctx.back, ctx.modelview, False, cb.shared()))
    for attr, value in cb.finals.items():
        setattr(ctx, attr, value)
    _track_color_material(ctx)


def _call_list(ctx, name):
    calls = ctx.lists.get(int(name))
    if not calls:
        return
    if ctx.list_depth >= MAX_LIST_NESTING:
        return
    ctx.list_depth += 1
    try:
        for fn, args in calls:
            fn(*args)
    finally:
        ctx.list_depth -= 1


def glCallList(name):
    ctx = _ctx()
    if ctx.compiling is not None:
        ctx.compiling[2].append((glCallList, (int(name),)))
        if ctx.compiling[1] == C.GL_COMPILE:
            return
    _call_list(ctx, name)


_EXPORTS["glCallList"] = glCallList


def glCallLists(n, type=None, lists=None):
    """glCallLists(n, type, lists) or PyOpenGL's glCallLists(lists)."""
    if type is None and lists is None:
        lists = n
    if isinstance(lists, (bytes, bytearray, str)):
        names = list(lists.encode() if isinstance(lists, str) else lists)
    else:
        names = [int(v) for v in np.asarray(lists).reshape(-1)]
    if type is not None and lists is not None:
        names = names[:int(n)]
    ctx = _ctx()
    for nm in names:
        glCallList(ctx.list_base + nm)


_EXPORTS["glCallLists"] = glCallLists


@entry
def glListBase(ctx, base):
    ctx.list_base = int(base)


@entry
def glDeleteLists(ctx, list, range):
    if range < 0:
        _fail(C.GL_INVALID_VALUE)
    for k in np.arange(int(list), int(list) + int(range)):
        ctx.lists.pop(int(k), None)


@entry
def glIsList(ctx, list):
    return C.GL_TRUE if int(list) in ctx.lists else C.GL_FALSE


# --------------------------------------------------------------------------- lighting
def _light_index(light):
    try:
        i = int(light) - C.GL_LIGHT0
    except (TypeError, ValueError):
        _fail(C.GL_INVALID_ENUM)
    if not 0 <= i < MAX_LIGHTS:
        _fail(C.GL_INVALID_ENUM)
    return i


_LIGHT_VECTOR = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_POSITION, C.GL_SPOT_DIRECTION)
_LIGHT_SCALAR = (C.GL_SPOT_EXPONENT, C.GL_SPOT_CUTOFF, C.GL_CONSTANT_ATTENUATION,
                 C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION)


def _set_light(ctx, light, pname, v, ints):
    L = ctx.lights[_light_index(light)]
    pname = _enum(pname, _LIGHT_VECTOR + _LIGHT_SCALAR)
    if pname in (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR):
        c = v[:4] / (2 ** 31 - 1) if ints else v[:4]     # integer colours: [-2^31, 2^31) -> [-1, 1]
        setattr(L, {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse", C.GL_SPECULAR: "specular"}[pname], c.copy())
    elif pname == C.GL_POSITION:
        # transformed by the modelview current now, as the spec says
        L.position = ctx.modelview @ v[:4]
    elif pname == C.GL_SPOT_DIRECTION:
        L.spot_direction = ctx.modelview[:3, :3] @ v[:3]
    elif pname == C.GL_SPOT_EXPONENT:
        if not 0.0 <= v[0] <= 128.0:
            _fail(C.GL_INVALID_VALUE)
        L.spot_exponent = float(v[0])
    elif pname == C.GL_SPOT_CUTOFF:
        if not (0.0 <= v[0] <= 90.0 or v[0] == 180.0):
            _fail(C.GL_INVALID_VALUE)
        L.spot_cutoff = float(v[0])
    else:
        if v[0] < 0.0:
            _fail(C.GL_INVALID_VALUE)
        k = {C.GL_CONSTANT_ATTENUATION: 0, C.GL_LINEAR_ATTENUATION: 1, C.GL_QUADRATIC_ATTENUATION: 2}[pname]
        L.attenuation[k] = float(v[0])


@entry
def glLightf(ctx, light, pname, param):
    if int(pname) not in _LIGHT_SCALAR:
        _light_index(light)
        _fail(C.GL_INVALID_ENUM)
    _set_light(ctx, light, pname, np.array([float(param)]), False)


@entry
def glLightfv(ctx, light, pname, params):
    n = 4 if int(pname) in (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_POSITION) else \
        (3 if int(pname) == C.GL_SPOT_DIRECTION else 1)
    _set_light(ctx, light, pname, _values((params,), n, "glLightfv"), False)


@entry
def glLighti(ctx, light, pname, param):
    if int(pname) not in _LIGHT_SCALAR:
        _light_index(light)
        _fail(C.GL_INVALID_ENUM)
    _set_light(ctx, light, pname, np.array([float(param)]), True)


@entry
def glLightiv(ctx, light, pname, params):
    n = 4 if int(pname) in (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_POSITION) else \
        (3 if int(pname) == C.GL_SPOT_DIRECTION else 1)
    _set_light(ctx, light, pname, _values((params,), n, "glLightiv"), True)


def _get_light(ctx, light, pname):
    L = ctx.lights[_light_index(light)]
    pname = _enum(pname, _LIGHT_VECTOR + _LIGHT_SCALAR)
    return {C.GL_AMBIENT: L.ambient, C.GL_DIFFUSE: L.diffuse, C.GL_SPECULAR: L.specular,
            C.GL_POSITION: L.position, C.GL_SPOT_DIRECTION: L.spot_direction,
            C.GL_SPOT_EXPONENT: L.spot_exponent, C.GL_SPOT_CUTOFF: L.spot_cutoff,
            C.GL_CONSTANT_ATTENUATION: L.attenuation[0], C.GL_LINEAR_ATTENUATION: L.attenuation[1],
            C.GL_QUADRATIC_ATTENUATION: L.attenuation[2]}[pname]


@entry
def glGetLightfv(ctx, light, pname):
    v = _get_light(ctx, light, pname)
    return np.float32(v) if np.isscalar(v) else np.asarray(v, np.float32).copy()


@entry
def glGetLightiv(ctx, light, pname):
    v = _get_light(ctx, light, pname)
    if int(pname) in (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR):
        return np.round(np.asarray(v) * (2 ** 31 - 1)).astype(np.int32)
    return np.int32(round(v)) if np.isscalar(v) else np.round(np.asarray(v)).astype(np.int32)


_FACES = (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK)
_MATERIAL_PNAMES = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_AMBIENT_AND_DIFFUSE, C.GL_SPECULAR,
                    C.GL_SHININESS, C.GL_EMISSION, C.GL_COLOR_INDEXES)


_NOTHING_TRACKED = frozenset()


def _set_material(ctx, face, pname, v, ints):
    face = _enum(face, _FACES)
    pname = _enum(pname, _MATERIAL_PNAMES)
    if pname == C.GL_SHININESS and not 0.0 <= v[0] <= 128.0:
        _fail(C.GL_INVALID_VALUE)
    rec = ctx.primitive if ctx.begin_mode is not None else ctx.batch
    if rec is not None and not rec.fresh_material(ctx.front, ctx.back):
        # with primitives queued (or inside glBegin/glEnd) the following vertices get the
        # new material and those before keep theirs: copy on write
        ctx.front, ctx.back = ctx.front.shallow_copy(), ctx.back.shallow_copy()
        rec.material(ctx.front, ctx.back)
    elif rec is None and ctx.queued:
        # (the queued array draws hold the states current at their calls)
        ctx.front, ctx.back = ctx.front.shallow_copy(), ctx.back.shallow_copy()
    if rec is not None and ctx.begin_mode is None:
        rec.new_mesa_batch = True       # (Mesa flushes its vertices here)
    targets = ((ctx.front, ctx.back) if face == C.GL_FRONT_AND_BACK
               else (ctx.front,) if face == C.GL_FRONT else (ctx.back,))
    tracked, tracked_faces = _NOTHING_TRACKED, ()
    if ctx.enabled[C.GL_COLOR_MATERIAL]:
        # the colours GL_COLOR_MATERIAL tracks ignore glMaterial (as Mesa does)
        mode = ctx.color_material_mode
        tracked = {C.GL_AMBIENT: {"ambient"}, C.GL_DIFFUSE: {"diffuse"},
                   C.GL_AMBIENT_AND_DIFFUSE: {"ambient", "diffuse"}, C.GL_SPECULAR: {"specular"},
                   C.GL_EMISSION: {"emission"}}[mode]
        tracked_faces = {C.GL_FRONT: [ctx.front], C.GL_BACK: [ctx.back],
                         C.GL_FRONT_AND_BACK: [ctx.front, ctx.back]}[ctx.color_material_face]
    for m in targets:
        if pname == C.GL_SHININESS:
            m.shininess = float(v[0])
        elif pname == C.GL_COLOR_INDEXES:
            m.color_indexes = v[:3].copy()
        else:
            # (each field its own array, made here)
            c = v[:4] / (2 ** 31 - 1) if ints else v[:4].copy()
            skip = tracked if m in tracked_faces else _NOTHING_TRACKED
            if pname in (C.GL_AMBIENT, C.GL_AMBIENT_AND_DIFFUSE) and "ambient" not in skip:
                m.ambient = c.copy() if pname == C.GL_AMBIENT_AND_DIFFUSE else c
            if pname in (C.GL_DIFFUSE, C.GL_AMBIENT_AND_DIFFUSE) and "diffuse" not in skip:
                m.diffuse = c
            if pname == C.GL_SPECULAR and "specular" not in skip:
                m.specular = c
            if pname == C.GL_EMISSION and "emission" not in skip:
                m.emission = c


@entry
def glMaterialf(ctx, face, pname, param):
    if int(pname) != C.GL_SHININESS:
        _enum(face, _FACES)
        _fail(C.GL_INVALID_ENUM)
    _set_material(ctx, face, pname, np.array([float(param)]), False)


@entry
def glMaterialfv(ctx, face, pname, params):
    n = 1 if int(pname) == C.GL_SHININESS else (3 if int(pname) == C.GL_COLOR_INDEXES else 4)
    _set_material(ctx, face, pname, _values((params,), n, "glMaterialfv"), False)


@entry
def glMateriali(ctx, face, pname, param):
    if int(pname) != C.GL_SHININESS:
        _enum(face, _FACES)
        _fail(C.GL_INVALID_ENUM)
    _set_material(ctx, face, pname, np.array([float(param)]), True)


@entry
def glMaterialiv(ctx, face, pname, params):
    n = 1 if int(pname) == C.GL_SHININESS else (3 if int(pname) == C.GL_COLOR_INDEXES else 4)
    _set_material(ctx, face, pname, _values((params,), n, "glMaterialiv"), True)


def _get_material(ctx, face, pname):
    face = _enum(face, (C.GL_FRONT, C.GL_BACK))
    pname = _enum(pname, _MATERIAL_PNAMES)
    m = ctx.front if face == C.GL_FRONT else ctx.back
    return {C.GL_AMBIENT: m.ambient, C.GL_DIFFUSE: m.diffuse, C.GL_SPECULAR: m.specular,
            C.GL_EMISSION: m.emission, C.GL_SHININESS: m.shininess,
            C.GL_COLOR_INDEXES: m.color_indexes}.get(pname, m.diffuse)


@entry
def glGetMaterialfv(ctx, face, pname):
    v = _get_material(ctx, face, pname)
    return np.float32(v) if np.isscalar(v) else np.asarray(v, np.float32).copy()


@entry
def glGetMaterialiv(ctx, face, pname):
    v = _get_material(ctx, face, pname)
    if np.isscalar(v):
        return np.int32(round(v))
    return np.round(np.asarray(v) * (2 ** 31 - 1)).astype(np.int32)


def _light_model(ctx, pname, v):
    pname = _enum(pname, (C.GL_LIGHT_MODEL_AMBIENT, C.GL_LIGHT_MODEL_LOCAL_VIEWER,
                          C.GL_LIGHT_MODEL_TWO_SIDE, C.GL_LIGHT_MODEL_COLOR_CONTROL))
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        ctx.light_model_ambient = v[:4].copy()
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        ctx.light_model_local_viewer = bool(v[0])
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        ctx.light_model_two_side = bool(v[0])
    else:
        ctx.light_model_color_control = _enum(int(v[0]), (C.GL_SINGLE_COLOR, C.GL_SEPARATE_SPECULAR_COLOR))


@entry
def glLightModelf(ctx, pname, param):
    if int(pname) == C.GL_LIGHT_MODEL_AMBIENT:
        _fail(C.GL_INVALID_ENUM)
    _light_model(ctx, pname, np.array([float(param)]))


@entry
def glLightModelfv(ctx, pname, params):
    n = 4 if int(pname) == C.GL_LIGHT_MODEL_AMBIENT else 1
    _light_model(ctx, pname, _values((params,), n, "glLightModelfv"))


@entry
def glLightModeli(ctx, pname, param):
    if int(pname) == C.GL_LIGHT_MODEL_AMBIENT:
        _fail(C.GL_INVALID_ENUM)
    _light_model(ctx, pname, np.array([float(param)]))


@entry
def glLightModeliv(ctx, pname, params):
    v = _values((params,), 4 if int(pname) == C.GL_LIGHT_MODEL_AMBIENT else 1, "glLightModeliv")
    if int(pname) == C.GL_LIGHT_MODEL_AMBIENT:
        v = v / (2 ** 31 - 1)
    _light_model(ctx, pname, v)


@entry
def glColorMaterial(ctx, face, mode):
    ctx.color_material_face = _enum(face, _FACES)
    ctx.color_material_mode = _enum(mode, (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_AMBIENT_AND_DIFFUSE,
                                           C.GL_SPECULAR, C.GL_EMISSION))
    _track_color_material(ctx)


@entry
def glShadeModel(ctx, mode):
    ctx.shade_model = _enum(mode, (C.GL_FLAT, C.GL_SMOOTH, C.GL_PHONG_WIN))


# --------------------------------------------------------------------------- fog
def _fog(ctx, pname, v):
    pname = _enum(pname, (C.GL_FOG_MODE, C.GL_FOG_DENSITY, C.GL_FOG_START, C.GL_FOG_END,
                          C.GL_FOG_COLOR, C.GL_FOG_INDEX, C.GL_FOG_COORD_SRC))
    if pname == C.GL_FOG_MODE:
        ctx.fog_mode = _enum(int(v[0]), (C.GL_LINEAR, C.GL_EXP, C.GL_EXP2))
    elif pname == C.GL_FOG_DENSITY:
        if v[0] < 0:
            _fail(C.GL_INVALID_VALUE)
        ctx.fog_density = float(v[0])
    elif pname == C.GL_FOG_START:
        ctx.fog_start = float(v[0])
    elif pname == C.GL_FOG_END:
        ctx.fog_end = float(v[0])
    elif pname == C.GL_FOG_COLOR:
        ctx.fog_color = np.clip(v[:4], 0.0, 1.0)
    elif pname == C.GL_FOG_INDEX:
        ctx.fog_index = float(v[0])
    else:
        src = _enum(int(v[0]), (C.GL_FRAGMENT_DEPTH, C.GL_FOG_COORD))
        if src != C.GL_FRAGMENT_DEPTH:
            raise GLNotSupported("GL_FOG_COORD_SRC = GL_FOG_COORD is not implemented")
        ctx.fog_coord_src = src


@entry
def glFogf(ctx, pname, param):
    if int(pname) == C.GL_FOG_COLOR:
        _fail(C.GL_INVALID_ENUM)
    _fog(ctx, pname, np.array([float(param)]))


@entry
def glFogfv(ctx, pname, params):
    _fog(ctx, pname, _values((params,), 4 if int(pname) == C.GL_FOG_COLOR else 1, "glFogfv"))


@entry
def glFogi(ctx, pname, param):
    if int(pname) == C.GL_FOG_COLOR:
        _fail(C.GL_INVALID_ENUM)
    _fog(ctx, pname, np.array([float(param)]))


@entry
def glFogiv(ctx, pname, params):
    v = _values((params,), 4 if int(pname) == C.GL_FOG_COLOR else 1, "glFogiv")
    if int(pname) == C.GL_FOG_COLOR:
        v = v / (2 ** 31 - 1)
    _fog(ctx, pname, v)


# --------------------------------------------------------------------------- rasterization state
@entry
def glPointSize(ctx, size):
    if size <= 0:
        _fail(C.GL_INVALID_VALUE)
    ctx.point_size = float(size)


@entry
def glLineWidth(ctx, width):
    if width <= 0:
        _fail(C.GL_INVALID_VALUE)
    ctx.line_width = float(width)


@entry
def glLineStipple(ctx, factor, pattern):
    ctx.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)


@entry
def glCullFace(ctx, mode):
    ctx.cull_face = _enum(mode, _FACES)


@entry
def glFrontFace(ctx, mode):
    ctx.front_face = _enum(mode, (C.GL_CW, C.GL_CCW))


@entry
def glPolygonMode(ctx, face, mode):
    face = _enum(face, _FACES)
    mode = _enum(mode, (C.GL_POINT, C.GL_LINE, C.GL_FILL))
    if face in (C.GL_FRONT, C.GL_FRONT_AND_BACK):
        ctx.polygon_mode[0] = mode
    if face in (C.GL_BACK, C.GL_FRONT_AND_BACK):
        ctx.polygon_mode[1] = mode


@entry
def glPolygonOffset(ctx, factor, units):
    ctx.polygon_offset = (float(factor), float(units))


@entry
def glClipPlane(ctx, plane, equation):
    i = int(plane) - C.GL_CLIP_PLANE0
    if not 0 <= i < MAX_CLIP_PLANES:
        _fail(C.GL_INVALID_ENUM)
    eq = _values((equation,), 4, "glClipPlane")
    # stored in eye space: the plane transforms by the inverse of the modelview
    ctx.clip_planes[i] = eq @ np.linalg.inv(ctx.modelview)


@entry
def glGetClipPlane(ctx, plane):
    i = int(plane) - C.GL_CLIP_PLANE0
    if not 0 <= i < MAX_CLIP_PLANES:
        _fail(C.GL_INVALID_ENUM)
    return ctx.clip_planes[i].astype(np.float64).copy()


# --------------------------------------------------------------------------- textures
@entry
def glGenTextures(ctx, n):
    if n < 0:
        _fail(C.GL_INVALID_VALUE)
    names = []
    k = 1
    while len(names) < n:
        if k not in ctx.textures:
            ctx.textures[k] = TextureObject(k)
            names.append(k)
        k += 1
    out = np.array(names, np.uint32)
    return out[0] if n == 1 else out


@entry
def glDeleteTextures(ctx, textures):
    for name in np.asarray(textures).reshape(-1):
        name = int(name)
        if name == 0:
            continue
        ctx.textures.pop(name, None)
        for target, bound in ctx.texture_binding.items():
            if bound == name:
                ctx.texture_binding[target] = 0


@entry
def glIsTexture(ctx, texture):
    return C.GL_TRUE if int(texture) in ctx.textures and int(texture) != 0 else C.GL_FALSE


@entry
def glBindTexture(ctx, target, texture):
    target = _enum(target, (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D))
    name = int(texture)
    obj = ctx.textures.get(name)
    if obj is None:
        obj = ctx.textures[name] = TextureObject(name)
    if obj.target is not None and obj.target != target and name != 0:
        _fail(C.GL_INVALID_OPERATION)
    obj.target = target
    ctx.texture_binding[target] = name


_INTERNAL = {1: 1, 2: 2, 3: 3, 4: 4, C.GL_ALPHA: 4, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2,
             C.GL_INTENSITY: 1, C.GL_RGB: 3, C.GL_RGBA: 4, C.GL_RGB8: 3, C.GL_RGBA8: 4,
             C.GL_LUMINANCE8: 1, C.GL_LUMINANCE8_ALPHA8: 2, C.GL_ALPHA8: 4, C.GL_RGB5: 3,
             C.GL_RGBA4: 4, C.GL_RGB5_A1: 4, C.GL_RGB4: 3, C.GL_R3_G3_B2: 3, C.GL_RED: 3, C.GL_RG: 3,
             C.GL_SRGB: 3, C.GL_SRGB_ALPHA: 4, C.GL_SRGB8: 3, C.GL_SRGB8_ALPHA8: 4,
             C.GL_COMPRESSED_RGB: 3, C.GL_COMPRESSED_RGBA: 4}


def _unpack_image(ctx, width, height, format, type, pixels):
    """Client pixels -> (height, width, 4) float64 RGBA in GL row order (row 0 = t 0)."""
    fmt = _enum(format, _FORMATS)
    typ = _enum(type, _TYPES)
    if fmt in (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX):
        _fail(C.GL_INVALID_ENUM)
    comps = _FORMATS[fmt]
    dt = np.dtype(_TYPES[typ])
    if pixels is None:
        return np.zeros((height, width, 4))
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(pixels), np.uint8)
    else:
        a = np.asarray(pixels)
        raw = np.frombuffer(np.ascontiguousarray(a.astype(dt, copy=False)).tobytes(), np.uint8)
    row_len = ctx.unpack_row_length or width
    row_bytes = row_len * comps * dt.itemsize
    align = ctx.unpack_alignment
    stride = -(-row_bytes // align) * align if dt.itemsize < align else row_bytes
    need = stride * (height - 1) + width * comps * dt.itemsize if height else 0
    if raw.size < need:
        raise ValueError(f"glTexImage2D: {width}x{height} pixels of this format need {need} bytes, "
                         f"got {raw.size}")
    rows = [raw[r * stride:r * stride + width * comps * dt.itemsize].view(dt) for r in range(height)]
    data = np.stack(rows).reshape(height, width, comps).astype(np.float64) if height else \
        np.zeros((0, width, comps))
    if np.issubdtype(dt, np.integer):
        info = np.iinfo(dt)
        data = data / info.max if info.min == 0 else np.maximum(data / info.max, -1.0)
    rgba = np.zeros((height, width, 4))
    rgba[:, :, 3] = 1.0
    order = {C.GL_RGB: [0, 1, 2], C.GL_RGBA: [0, 1, 2, 3], C.GL_BGR: [2, 1, 0], C.GL_BGRA: [2, 1, 0, 3],
             C.GL_RED: [0], C.GL_GREEN: [1], C.GL_BLUE: [2], C.GL_ALPHA: [3]}
    if fmt == C.GL_LUMINANCE:
        rgba[:, :, :3] = data[:, :, :1]
    elif fmt == C.GL_LUMINANCE_ALPHA:
        rgba[:, :, :3] = data[:, :, :1]
        rgba[:, :, 3] = data[:, :, 1]
    else:
        for k, ch in enumerate(order[fmt]):
            rgba[:, :, ch] = data[:, :, k]
    return np.clip(rgba, 0.0, 1.0)


def _to_internal(rgba, internal):
    """RGBA -> the stored components of the internal format (GL's base formats)."""
    comps = _INTERNAL[internal]
    if internal in (C.GL_ALPHA, C.GL_ALPHA8):
        out = np.zeros(rgba.shape[:2] + (4,))
        out[:, :, :3] = 0.0
        out[:, :, 3] = rgba[:, :, 3]
        return out.astype(np.float32), 4, True
    if comps == 1:
        return rgba[:, :, :1].astype(np.float32), 1, False
    if comps == 2:
        return rgba[:, :, [0, 3]].astype(np.float32), 2, False
    if comps == 3:
        return rgba[:, :, :3].astype(np.float32), 3, False
    return rgba.astype(np.float32), 4, False


def _bound(ctx, target):
    target = _enum(target, (C.GL_TEXTURE_2D, C.GL_TEXTURE_1D))
    return ctx.textures[ctx.texture_binding[target]]


@entry
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type, pixels):
    if int(target) == C.GL_PROXY_TEXTURE_2D:
        return
    obj = _bound(ctx, target)
    if int(internalformat) not in _INTERNAL:
        _fail(C.GL_INVALID_VALUE)
    if level < 0 or width < 0 or height < 0 or border not in (0, 1) or \
            width > MAX_TEXTURE_SIZE or height > MAX_TEXTURE_SIZE:
        _fail(C.GL_INVALID_VALUE)
    if border:
        raise GLNotSupported("glTexImage2D: texture borders (border = 1) are not implemented")
    rgba = _unpack_image(ctx, int(width), int(height), format, type, pixels)
    img, comps, _ = _to_internal(rgba, int(internalformat))
    obj.levels[int(level)] = np.ascontiguousarray(img)
    obj.internal_format[int(level)] = int(internalformat)
    obj.version += 1
    if obj.generate_mipmap and level == 0:
        _generate_mipmaps(obj)


def _generate_mipmaps(obj):
    from ..texture.texture import downsample
    lv = obj.levels[0]
    k = 0
    while lv.shape[0] > 1 or lv.shape[1] > 1:
        lv = downsample(lv)
        k += 1
        obj.levels[k] = lv
    obj.version += 1


@entry
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    obj = _bound(ctx, target)
    lv = obj.levels.get(int(level))
    if lv is None:
        _fail(C.GL_INVALID_OPERATION)
    if xoffset < 0 or yoffset < 0 or xoffset + width > lv.shape[1] or yoffset + height > lv.shape[0]:
        _fail(C.GL_INVALID_VALUE)
    rgba = _unpack_image(ctx, int(width), int(height), format, type, pixels)
    img, _, _ = _to_internal(rgba, obj.internal_format[int(level)])
    lv[int(yoffset):int(yoffset) + int(height), int(xoffset):int(xoffset) + int(width)] = img
    obj.version += 1
    if obj.generate_mipmap and level == 0:
        _generate_mipmaps(obj)


@entry
def glTexImage1D(ctx, target, level, internalformat, width, border, format, type, pixels):
    raise GLNotSupported("glTexImage1D: 1-D textures are not implemented")


_TEX_FILTERS_MIN = (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
                    C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
_TEX_WRAPS = (C.GL_REPEAT, C.GL_CLAMP, C.GL_CLAMP_TO_EDGE, C.GL_MIRRORED_REPEAT, C.GL_CLAMP_TO_BORDER)


def _tex_parameter(ctx, target, pname, v):
    obj = _bound(ctx, target)
    pname = int(pname)
    if pname == C.GL_TEXTURE_MIN_FILTER:
        obj.min_filter = _enum(int(v[0]), _TEX_FILTERS_MIN)
    elif pname == C.GL_TEXTURE_MAG_FILTER:
        obj.mag_filter = _enum(int(v[0]), (C.GL_NEAREST, C.GL_LINEAR))
    elif pname == C.GL_TEXTURE_WRAP_S:
        obj.wrap_s = _enum(int(v[0]), _TEX_WRAPS)
    elif pname == C.GL_TEXTURE_WRAP_T:
        obj.wrap_t = _enum(int(v[0]), _TEX_WRAPS)
    elif pname == C.GL_TEXTURE_BORDER_COLOR:
        obj.border_color = np.clip(v[:4], 0.0, 1.0)
    elif pname == C.GL_GENERATE_MIPMAP:
        obj.generate_mipmap = bool(v[0])
    elif pname in (C.GL_TEXTURE_WRAP_R, C.GL_TEXTURE_PRIORITY, C.GL_TEXTURE_MIN_LOD,
                   C.GL_TEXTURE_MAX_LOD, C.GL_TEXTURE_BASE_LEVEL, C.GL_TEXTURE_MAX_LEVEL,
                   C.GL_TEXTURE_LOD_BIAS, C.GL_DEPTH_TEXTURE_MODE):
        defaults = {C.GL_TEXTURE_MIN_LOD: -1000.0, C.GL_TEXTURE_MAX_LOD: 1000.0,
                    C.GL_TEXTURE_BASE_LEVEL: 0.0, C.GL_TEXTURE_MAX_LEVEL: 1000.0,
                    C.GL_TEXTURE_LOD_BIAS: 0.0}
        if pname in defaults and float(v[0]) != defaults[pname]:
            raise GLNotSupported(f"glTexParameter 0x{pname:04X} other than its default is not implemented")
    else:
        _fail(C.GL_INVALID_ENUM)
    obj.version += 1


@entry
def glTexParameteri(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, np.array([float(param)]))


@entry
def glTexParameterf(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, np.array([float(param)]))


@entry
def glTexParameterfv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, _values((params,)))


@entry
def glTexParameteriv(ctx, target, pname, params):
    v = _values((params,))
    if int(pname) == C.GL_TEXTURE_BORDER_COLOR:
        v = v / (2 ** 31 - 1)
    _tex_parameter(ctx, target, pname, v)


def _tex_env(ctx, target, pname, v):
    target = _enum(target, (C.GL_TEXTURE_ENV, C.GL_TEXTURE_FILTER_CONTROL, C.GL_POINT_SPRITE))
    if target != C.GL_TEXTURE_ENV:
        raise GLNotSupported("glTexEnv: only GL_TEXTURE_ENV is implemented")
    pname = _enum(pname, (C.GL_TEXTURE_ENV_MODE, C.GL_TEXTURE_ENV_COLOR))
    if pname == C.GL_TEXTURE_ENV_MODE:
        mode = _enum(int(v[0]), (C.GL_MODULATE, C.GL_REPLACE, C.GL_DECAL, C.GL_BLEND, C.GL_ADD, C.GL_COMBINE))
        if mode == C.GL_COMBINE:
            raise GLNotSupported("GL_COMBINE texture environments are not implemented")
        ctx.tex_env_mode = mode
    else:
        ctx.tex_env_color = np.clip(v[:4], 0.0, 1.0)


@entry
def glTexEnvi(ctx, target, pname, param):
    _tex_env(ctx, target, pname, np.array([float(param)]))


@entry
def glTexEnvf(ctx, target, pname, param):
    _tex_env(ctx, target, pname, np.array([float(param)]))


@entry
def glTexEnvfv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, _values((params,)))


@entry
def glTexEnviv(ctx, target, pname, params):
    v = _values((params,))
    if int(pname) == C.GL_TEXTURE_ENV_COLOR:
        v = v / (2 ** 31 - 1)
    _tex_env(ctx, target, pname, v)


# --------------------------------------------------------------------------- queries
def _state_value(ctx, pname):
    """The value of a glGet pname (scalar or sequence), or raise _Error(INVALID_ENUM)."""
    p = int(pname)
    mat = lambda mode: ctx.stacks[mode][-1].T.copy()      # column-major, as GL returns it
    table = {
        C.GL_MODELVIEW_MATRIX: lambda: mat(C.GL_MODELVIEW),
        C.GL_PROJECTION_MATRIX: lambda: mat(C.GL_PROJECTION),
        C.GL_TEXTURE_MATRIX: lambda: mat(C.GL_TEXTURE),
        C.GL_MODELVIEW_STACK_DEPTH: lambda: len(ctx.stacks[C.GL_MODELVIEW]),
        C.GL_PROJECTION_STACK_DEPTH: lambda: len(ctx.stacks[C.GL_PROJECTION]),
        C.GL_TEXTURE_STACK_DEPTH: lambda: len(ctx.stacks[C.GL_TEXTURE]),
        C.GL_MAX_MODELVIEW_STACK_DEPTH: lambda: MAX_MODELVIEW_STACK_DEPTH,
        C.GL_MAX_PROJECTION_STACK_DEPTH: lambda: MAX_PROJECTION_STACK_DEPTH,
        C.GL_MAX_TEXTURE_STACK_DEPTH: lambda: MAX_TEXTURE_STACK_DEPTH,
        C.GL_MAX_ATTRIB_STACK_DEPTH: lambda: MAX_ATTRIB_STACK_DEPTH,
        C.GL_ATTRIB_STACK_DEPTH: lambda: len(ctx.attrib_stack),
        C.GL_MAX_LIGHTS: lambda: MAX_LIGHTS,
        C.GL_MAX_CLIP_PLANES: lambda: MAX_CLIP_PLANES,
        C.GL_MAX_TEXTURE_SIZE: lambda: MAX_TEXTURE_SIZE,
        C.GL_MAX_LIST_NESTING: lambda: MAX_LIST_NESTING,
        C.GL_MAX_VIEWPORT_DIMS: lambda: [16384, 16384],
        C.GL_MATRIX_MODE: lambda: ctx.matrix_mode,
        C.GL_VIEWPORT: lambda: list(ctx.viewport),
        C.GL_DEPTH_RANGE: lambda: list(ctx.depth_range),
        C.GL_SCISSOR_BOX: lambda: list(ctx.scissor),
        C.GL_COLOR_CLEAR_VALUE: lambda: ctx.clear_color,
        C.GL_DEPTH_CLEAR_VALUE: lambda: ctx.clear_depth,
        C.GL_STENCIL_CLEAR_VALUE: lambda: ctx.clear_stencil,
        C.GL_CURRENT_COLOR: lambda: ctx.current_color,
        C.GL_CURRENT_SECONDARY_COLOR: lambda: ctx.current_secondary,
        C.GL_CURRENT_NORMAL: lambda: ctx.current_normal,
        C.GL_CURRENT_TEXTURE_COORDS: lambda: ctx.current_texcoord,
        C.GL_SHADE_MODEL: lambda: ctx.shade_model,
        C.GL_LIGHT_MODEL_AMBIENT: lambda: ctx.light_model_ambient,
        C.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda: int(ctx.light_model_local_viewer),
        C.GL_LIGHT_MODEL_TWO_SIDE: lambda: int(ctx.light_model_two_side),
        C.GL_LIGHT_MODEL_COLOR_CONTROL: lambda: ctx.light_model_color_control,
        C.GL_COLOR_MATERIAL_FACE: lambda: ctx.color_material_face,
        C.GL_COLOR_MATERIAL_PARAMETER: lambda: ctx.color_material_mode,
        C.GL_FOG_MODE: lambda: ctx.fog_mode, C.GL_FOG_DENSITY: lambda: ctx.fog_density,
        C.GL_FOG_START: lambda: ctx.fog_start, C.GL_FOG_END: lambda: ctx.fog_end,
        C.GL_FOG_COLOR: lambda: ctx.fog_color, C.GL_FOG_INDEX: lambda: ctx.fog_index,
        C.GL_FOG_COORD_SRC: lambda: ctx.fog_coord_src,
        C.GL_DEPTH_FUNC: lambda: ctx.depth_func, C.GL_DEPTH_WRITEMASK: lambda: int(ctx.depth_mask),
        C.GL_COLOR_WRITEMASK: lambda: [int(c) for c in ctx.color_mask],
        C.GL_BLEND_SRC: lambda: ctx.blend_src_rgb, C.GL_BLEND_DST: lambda: ctx.blend_dst_rgb,
        C.GL_BLEND_SRC_RGB: lambda: ctx.blend_src_rgb, C.GL_BLEND_DST_RGB: lambda: ctx.blend_dst_rgb,
        C.GL_BLEND_SRC_ALPHA: lambda: ctx.blend_src_alpha, C.GL_BLEND_DST_ALPHA: lambda: ctx.blend_dst_alpha,
        C.GL_BLEND_COLOR: lambda: ctx.blend_color, C.GL_BLEND_EQUATION: lambda: ctx.blend_equation,
        C.GL_ALPHA_TEST_FUNC: lambda: ctx.alpha_func, C.GL_ALPHA_TEST_REF: lambda: ctx.alpha_ref,
        C.GL_CULL_FACE_MODE: lambda: ctx.cull_face, C.GL_FRONT_FACE: lambda: ctx.front_face,
        C.GL_POLYGON_MODE: lambda: list(ctx.polygon_mode),
        C.GL_POLYGON_OFFSET_FACTOR: lambda: ctx.polygon_offset[0],
        C.GL_POLYGON_OFFSET_UNITS: lambda: ctx.polygon_offset[1],
        C.GL_POINT_SIZE: lambda: ctx.point_size, C.GL_LINE_WIDTH: lambda: ctx.line_width,
        C.GL_LINE_STIPPLE_REPEAT: lambda: ctx.line_stipple[0],
        C.GL_LINE_STIPPLE_PATTERN: lambda: ctx.line_stipple[1],
        C.GL_TEXTURE_BINDING_2D: lambda: ctx.texture_binding[C.GL_TEXTURE_2D],
        C.GL_TEXTURE_BINDING_1D: lambda: ctx.texture_binding[C.GL_TEXTURE_1D],
        C.GL_LIST_BASE: lambda: ctx.list_base,
        C.GL_LIST_INDEX: lambda: ctx.compiling[0] if ctx.compiling else 0,
        C.GL_LIST_MODE: lambda: ctx.compiling[1] if ctx.compiling else 0,
        C.GL_UNPACK_ALIGNMENT: lambda: ctx.unpack_alignment, C.GL_PACK_ALIGNMENT: lambda: ctx.pack_alignment,
        C.GL_UNPACK_ROW_LENGTH: lambda: ctx.unpack_row_length,
        C.GL_RED_BITS: lambda: 8, C.GL_GREEN_BITS: lambda: 8, C.GL_BLUE_BITS: lambda: 8,
        C.GL_ALPHA_BITS: lambda: 8, C.GL_DEPTH_BITS: lambda: 24, C.GL_STENCIL_BITS: lambda: 8,
        C.GL_SUBPIXEL_BITS: lambda: 8, C.GL_DOUBLEBUFFER: lambda: 0, C.GL_STEREO: lambda: 0,
        C.GL_RGBA_MODE: lambda: 1, C.GL_RENDER_MODE: lambda: ctx.render_mode,
        C.GL_STENCIL_FUNC: lambda: ctx.stencil_func[0], C.GL_STENCIL_REF: lambda: ctx.stencil_func[1],
        C.GL_STENCIL_VALUE_MASK: lambda: ctx.stencil_func[2],
        C.GL_STENCIL_WRITEMASK: lambda: ctx.stencil_mask,
        C.GL_POINT_SIZE_RANGE: lambda: [1.0, 255.0], C.GL_LINE_WIDTH_RANGE: lambda: [1.0, 255.0],
        C.GL_POINT_SIZE_GRANULARITY: lambda: 0.125, C.GL_LINE_WIDTH_GRANULARITY: lambda: 0.125,
        C.GL_PERSPECTIVE_CORRECTION_HINT: lambda: ctx.hints.get(C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_DONT_CARE),
        C.GL_FOG_HINT: lambda: ctx.hints.get(C.GL_FOG_HINT, C.GL_DONT_CARE),
        C.GL_MAX_TEXTURE_UNITS: lambda: 1,
    }
    if p in table:
        return table[p]()
    if p in ctx.enabled:
        return int(ctx.enabled[p])
    if p in ctx.client_enabled:
        return int(ctx.client_enabled[p])
    _fail(C.GL_INVALID_ENUM)


def _get(ctx, pname, dtype):
    v = _state_value(ctx, pname)
    if np.isscalar(v) or np.ndim(v) == 0:
        if dtype == np.int32 and isinstance(v, float):
            v = round(v)
        return dtype(v)
    a = np.asarray(v, dtype=np.float64)
    if dtype == np.int32:
        colour = int(pname) in (C.GL_CURRENT_COLOR, C.GL_COLOR_CLEAR_VALUE, C.GL_LIGHT_MODEL_AMBIENT,
                                C.GL_FOG_COLOR, C.GL_BLEND_COLOR, C.GL_CURRENT_SECONDARY_COLOR)
        a = a * (2 ** 31 - 1) if colour else np.round(a)
    return a.astype(dtype)


@entry
def glGetBooleanv(ctx, pname):
    v = _state_value(ctx, pname)
    if np.isscalar(v) or np.ndim(v) == 0:
        return np.uint8(v != 0)
    return (np.asarray(v) != 0).astype(np.uint8)


@entry
def glGetIntegerv(ctx, pname):
    return _get(ctx, pname, np.int32)


@entry
def glGetFloatv(ctx, pname):
    return _get(ctx, pname, np.float32)


@entry
def glGetDoublev(ctx, pname):
    return _get(ctx, pname, np.float64)


for _n, _f in (("glGetBoolean", glGetBooleanv), ("glGetInteger", glGetIntegerv),
               ("glGetFloat", glGetFloatv), ("glGetDouble", glGetDoublev)):
    _alias(_n, _f)


@entry
def glGetTexParameteriv(ctx, target, pname):
    obj = _bound(ctx, target)
    table = {C.GL_TEXTURE_MIN_FILTER: obj.min_filter, C.GL_TEXTURE_MAG_FILTER: obj.mag_filter,
             C.GL_TEXTURE_WRAP_S: obj.wrap_s, C.GL_TEXTURE_WRAP_T: obj.wrap_t,
             C.GL_GENERATE_MIPMAP: int(obj.generate_mipmap)}
    if int(pname) not in table:
        _fail(C.GL_INVALID_ENUM)
    return np.int32(table[int(pname)])


@entry
def glGetTexEnviv(ctx, target, pname):
    if int(pname) == C.GL_TEXTURE_ENV_MODE:
        return np.int32(ctx.tex_env_mode)
    _fail(C.GL_INVALID_ENUM)


# --------------------------------------------------------------------------- attribute stack
_GROUPS = {
    C.GL_CURRENT_BIT: ("current_color", "current_secondary", "current_normal", "current_texcoord",
                       "current_edge_flag"),
    C.GL_POINT_BIT: ("point_size",),
    C.GL_LINE_BIT: ("line_width", "line_stipple"),
    C.GL_POLYGON_BIT: ("cull_face", "front_face", "polygon_mode", "polygon_offset"),
    C.GL_LIGHTING_BIT: ("lights", "front", "back", "light_model_ambient", "light_model_local_viewer",
                        "light_model_two_side", "light_model_color_control", "color_material_face",
                        "color_material_mode", "shade_model"),
    C.GL_FOG_BIT: ("fog_mode", "fog_density", "fog_start", "fog_end", "fog_color", "fog_index",
                   "fog_coord_src"),
    C.GL_DEPTH_BUFFER_BIT: ("depth_func", "depth_mask", "clear_depth"),
    C.GL_VIEWPORT_BIT: ("viewport", "depth_range"),
    C.GL_TRANSFORM_BIT: ("matrix_mode", "clip_planes"),
    C.GL_COLOR_BUFFER_BIT: ("blend_src_rgb", "blend_dst_rgb", "blend_src_alpha", "blend_dst_alpha",
                            "blend_equation", "blend_color", "alpha_func", "alpha_ref", "color_mask",
                            "clear_color", "logic_op"),
    C.GL_SCISSOR_BIT: ("scissor",),
    C.GL_STENCIL_BUFFER_BIT: ("stencil_func", "stencil_op", "stencil_mask", "clear_stencil"),
    C.GL_TEXTURE_BIT: ("texture_binding", "tex_env_mode", "tex_env_color"),
    C.GL_HINT_BIT: ("hints",),
    C.GL_LIST_BIT: ("list_base",),
}
# the enables each group saves besides GL_ENABLE_BIT's "all of them"
_GROUP_CAPS = {
    C.GL_LIGHTING_BIT: [C.GL_LIGHTING, C.GL_COLOR_MATERIAL] + [C.GL_LIGHT0 + i for i in range(MAX_LIGHTS)],
    C.GL_FOG_BIT: [C.GL_FOG],
    C.GL_DEPTH_BUFFER_BIT: [C.GL_DEPTH_TEST],
    C.GL_POLYGON_BIT: [C.GL_CULL_FACE, C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE,
                       C.GL_POLYGON_OFFSET_POINT, C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE],
    C.GL_TRANSFORM_BIT: [C.GL_NORMALIZE, C.GL_RESCALE_NORMAL] + [C.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES)],
    C.GL_COLOR_BUFFER_BIT: [C.GL_ALPHA_TEST, C.GL_BLEND, C.GL_DITHER, C.GL_COLOR_LOGIC_OP],
    C.GL_SCISSOR_BIT: [C.GL_SCISSOR_TEST],
    C.GL_LINE_BIT: [C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE],
    C.GL_POINT_BIT: [C.GL_POINT_SMOOTH],
    C.GL_TEXTURE_BIT: [C.GL_TEXTURE_1D, C.GL_TEXTURE_2D],
    C.GL_STENCIL_BUFFER_BIT: [C.GL_STENCIL_TEST],
}


def _deep(v):
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, (LightState, MaterialState)):
        return v.copy()
    if isinstance(v, list):
        return [_deep(x) for x in v]
    if isinstance(v, dict):
        return dict(v)
    return v


@entry
def glPushAttrib(ctx, mask):
    if len(ctx.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        _fail(C.GL_STACK_OVERFLOW)
    mask = int(mask)
    saved = {}
    enables = {}
    for bit, names in _GROUPS.items():
        if mask & bit:
            for nm in names:
                saved[nm] = _deep(getattr(ctx, nm))
            for cap in _GROUP_CAPS.get(bit, ()):
                enables[cap] = ctx.enabled[cap]
    if mask & C.GL_ENABLE_BIT:
        enables.update(ctx.enabled)
    ctx.attrib_stack.append((saved, enables))


@entry
def glPopAttrib(ctx):
    if not ctx.attrib_stack:
        _fail(C.GL_STACK_UNDERFLOW)
    saved, enables = ctx.attrib_stack.pop()
    for nm, v in saved.items():
        setattr(ctx, nm, v)
    ctx.enabled.update(enables)


@entry
def glPushClientAttrib(ctx, mask):
    ctx.client_attrib_stack.append((dict(ctx.client_enabled), dict(ctx.pointers),
                                    ctx.pack_alignment, ctx.unpack_alignment, ctx.unpack_row_length))


@entry
def glPopClientAttrib(ctx):
    if not ctx.client_attrib_stack:
        _fail(C.GL_STACK_UNDERFLOW)
    (ctx.client_enabled, ctx.pointers, ctx.pack_alignment, ctx.unpack_alignment,
     ctx.unpack_row_length) = ctx.client_attrib_stack.pop()


@entry
def glRenderMode(ctx, mode):
    mode = _enum(mode, (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK))
    if mode != C.GL_RENDER:
        raise GLNotSupported("glRenderMode: selection and feedback are not implemented")
    return 0


@entry
def glInitNames(ctx):
    pass


@entry
def glPushName(ctx, name):
    pass


@entry
def glPopName(ctx):
    pass


@entry
def glLoadName(ctx, name):
    pass
