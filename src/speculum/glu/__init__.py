"""speculum.glu: the GLU functions GL 1.x programs use, with PyOpenGL's names.

Matrix helpers multiply the current GL matrix exactly as Mesa's GLU does; quadrics are
tessellated as Mesa's GLU tessellates them (``quadrics.py``), so silhouettes match.
"""
import math

import numpy as np

from .. import gl as _gl
from ..gl import api as _api
from . import quadrics as _q
from .constants import *  # noqa: F401,F403


def gluPerspective(fovy, aspect, zNear, zFar):
    """Mesa's GLU: does nothing for a degenerate frustum."""
    r = math.radians(fovy / 2.0)
    dz = zFar - zNear
    s = math.sin(r)
    if dz == 0 or s == 0 or aspect == 0:
        return
    c = math.cos(r) / s
    m = np.zeros(16)
    m[0] = c / aspect
    m[5] = c
    m[10] = -(zFar + zNear) / dz
    m[11] = -1.0
    m[14] = -2.0 * zNear * zFar / dz
    _gl.glMultMatrixd(m)


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    f = np.array([centerX - eyeX, centerY - eyeY, centerZ - eyeZ], dtype=np.float64)
    up = np.array([upX, upY, upZ], dtype=np.float64)
    nf = np.linalg.norm(f)
    if nf > 0:
        f /= nf
    s = np.cross(f, up)
    ns = np.linalg.norm(s)
    if ns > 0:
        s /= ns
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    _gl.glMultMatrixd(m.T.reshape(-1))
    _gl.glTranslated(-eyeX, -eyeY, -eyeZ)


def gluOrtho2D(left, right, bottom, top):
    _gl.glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPickMatrix(x, y, deltax, deltay, viewport):
    if deltax <= 0 or deltay <= 0:
        return
    vp = np.asarray(viewport, dtype=np.float64).reshape(-1)
    _gl.glTranslatef((vp[2] - 2 * (x - vp[0])) / deltax, (vp[3] - 2 * (y - vp[1])) / deltay, 0)
    _gl.glScalef(vp[2] / deltax, vp[3] / deltay, 1.0)


def _mat(m):
    return np.asarray(m, dtype=np.float64).reshape(4, 4).T     # column-major -> row-major


def _current_or(model, proj, view):
    ctx = _api._ctx()
    M = ctx.modelview if model is None else _mat(model)
    P = ctx.projection if proj is None else _mat(proj)
    V = np.asarray(ctx.viewport if view is None else view, dtype=np.float64).reshape(-1)
    return M, P, V


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Window coordinates (x, y, z) of an object-space point (PyOpenGL: the matrices default
    to the current ones)."""
    M, P, V = _current_or(model, proj, view)
    c = P @ (M @ np.array([objX, objY, objZ, 1.0]))
    if c[3] == 0:
        raise ValueError("gluProject: the point projects to infinity (w = 0)")
    n = c[:3] / c[3]
    return (V[0] + V[2] * (n[0] + 1) / 2, V[1] + V[3] * (n[1] + 1) / 2, (n[2] + 1) / 2)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    M, P, V = _current_or(model, proj, view)
    inv = np.linalg.inv(P @ M)
    n = np.array([2 * (winX - V[0]) / V[2] - 1, 2 * (winY - V[1]) / V[3] - 1, 2 * winZ - 1, 1.0])
    o = inv @ n
    if o[3] == 0:
        raise ValueError("gluUnProject: singular result (w = 0)")
    return tuple(o[:3] / o[3])


def gluErrorString(code):
    table = {0: b"no error", _gl.GL_INVALID_ENUM: b"invalid enumerant",
             _gl.GL_INVALID_VALUE: b"invalid value", _gl.GL_INVALID_OPERATION: b"invalid operation",
             _gl.GL_STACK_OVERFLOW: b"stack overflow", _gl.GL_STACK_UNDERFLOW: b"stack underflow",
             _gl.GL_OUT_OF_MEMORY: b"out of memory"}
    return table.get(int(code), b"unknown error")


def _pow2_floor(n):
    p = 1
    while p * 2 <= n:
        p *= 2
    return p


def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout):
    """Box-filter / sample the image to a new size (as GLU's halve-or-sample scaler)."""
    ctx = _api._ctx()
    rgba = _api._unpack_image(ctx, int(widthin), int(heightin), format, typein, datain)
    ys = ((np.arange(heightout) + 0.5) * heightin / heightout).astype(int).clip(0, heightin - 1)
    xs = ((np.arange(widthout) + 0.5) * widthin / widthout).astype(int).clip(0, widthin - 1)
    out = rgba[np.ix_(ys, xs)]
    comps = _api._FORMATS[int(format)]
    pick = {_gl.GL_RGB: [0, 1, 2], _gl.GL_RGBA: [0, 1, 2, 3], _gl.GL_LUMINANCE: [0],
            _gl.GL_LUMINANCE_ALPHA: [0, 3], _gl.GL_ALPHA: [3]}.get(int(format), list(range(comps)))
    out = out[:, :, pick]
    if int(typeout) == _gl.GL_UNSIGNED_BYTE:
        return np.floor(out * 255 + 0.5).astype(np.uint8).tobytes()
    return out.astype(np.float32)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Scale to powers of two (GLU's rule: the largest power of two not above the size),
    then upload the whole chain of 2x2 box-filtered levels with glTexImage2D."""
    from ..texture.texture import downsample
    ctx = _api._ctx()
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE  # noqa: F405
    rgba = _api._unpack_image(ctx, int(width), int(height), format, type, data)
    w2, h2 = _pow2_floor(int(width)), _pow2_floor(int(height))
    if (w2, h2) != (width, height):
        # GLU samples the image down to the power-of-two size with a box filter
        ys = np.minimum((np.arange(h2 + 1) * height) // h2, height)
        xs = np.minimum((np.arange(w2 + 1) * width) // w2, width)
        c = np.cumsum(np.cumsum(np.pad(rgba, ((1, 0), (1, 0), (0, 0))), axis=0), axis=1)
        area = (ys[1:] - ys[:-1])[:, None] * (xs[1:] - xs[:-1])[None, :]
        tot = c[ys[1:]][:, xs[1:]] - c[ys[:-1]][:, xs[1:]] - c[ys[1:]][:, xs[:-1]] + c[ys[:-1]][:, xs[:-1]]
        rgba = tot / area[:, :, None]
    level = rgba.astype(np.float32)
    k = 0
    while True:
        _gl.glTexImage2D(target, k, internalFormat, level.shape[1], level.shape[0], 0,
                         _gl.GL_RGBA, _gl.GL_FLOAT, level)
        if level.shape[0] == 1 and level.shape[1] == 1:
            break
        level = downsample(level)
        k += 1
    return 0


# --------------------------------------------------------------------------- quadrics
def gluNewQuadric():
    return _q.new_quadric()


def gluDeleteQuadric(quad):
    _q.delete_quadric(quad)


def gluQuadricNormals(quad, normal):
    _q.quadric_normals(quad, normal)


def gluQuadricDrawStyle(quad, draw):
    _q.quadric_draw_style(quad, draw)


def gluQuadricOrientation(quad, orientation):
    _q.quadric_orientation(quad, orientation)


def gluQuadricTexture(quad, texture):
    _q.quadric_texture(quad, texture)


def gluQuadricCallback(quad, which, fn):
    _q.quadric_callback(quad, which, fn)


def gluSphere(quad, radius, slices, stacks):
    _q.sphere(quad, radius, slices, stacks, gl=_gl)


def gluCylinder(quad, base, top, height, slices, stacks):
    _q.cylinder(quad, base, top, height, slices, stacks, gl=_gl)


def gluDisk(quad, inner, outer, slices, loops):
    _q.disk(quad, inner, outer, slices, loops, gl=_gl)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    _q.partial_disk(quad, inner, outer, slices, loops, start, sweep, gl=_gl)
