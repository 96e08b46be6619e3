"""Texture sampling: wrap modes, NEAREST / LINEAR filtering, mipmap selection (GL 2.1 3.8.8).

Compiled kernels (``@kernel``) read the packed arrays of :func:`.texture.pack_textures`:

    texels (N, 4) float32, levels (T, 16, 3) int64 (offset, width, height),
    info (T, 8) int64 (n_levels, min, mag, wrap_s, wrap_t, env, components, 0),
    params (T, 8) float32 (border RGBA, env colour RGBA).

All arithmetic is float64 (texels are float32 in memory; coordinates and derivatives of
any float type are promoted on entry).

The rules, for a texture of level-0 size w x h with q + 1 levels:

* Scale factor rho = max(sqrt((ds/dx w)^2 + (dt/dx h)^2), sqrt((ds/dy w)^2 + (dt/dy h)^2)),
  lambda = log2(rho) (-inf for rho = 0 or NaN derivatives; no LOD bias or clamp: GL's
  defaults).  lambda <= c: magnification, else minification, where c = 0.5 if the mag
  filter is LINEAR and the min filter NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR,
  else c = 0.
* Wrap, coordinate stage (:func:`wrap_coord`): REPEAT takes frac(s) (s - floor(s), so
  -0.25 -> 0.75); MIRRORED_REPEAT takes frac(s) when floor(s) is even and 1 - frac(s)
  when odd; legacy CLAMP clamps s to [0, 1]; CLAMP_TO_EDGE leaves s (bounded to [-1, 2]).
  A non-finite coordinate is taken as 0.
* Wrap, texel stage (:func:`wrap_index`): REPEAT takes the index modulo the level size;
  CLAMP_TO_EDGE and MIRRORED_REPEAT clamp it to [0, size - 1] (for mirrored this is the
  spec's "then clamped as CLAMP_TO_EDGE"); CLAMP keeps it and an index outside
  [0, size - 1] reads the border colour.
* NEAREST: u = s' size, i = floor(u) (with CLAMP, s' = 1 gives i = size, clamped to
  size - 1, as Mesa does: nearest filtering never reads the border).
  LINEAR: i0 = floor(u - 1/2), i1 = i0 + 1, alpha = frac(u - 1/2) (same for j, beta),
  each index wrapped, result (1-a)(1-b) T00 + a(1-b) T10 + (1-a) b T01 + a b T11.
* Mipmaps: *_MIPMAP_NEAREST uses level d = 0 for lambda <= 1/2, else
  ceil(lambda + 1/2) - 1, clamped to q; *_MIPMAP_LINEAR uses d1 = floor(lambda),
  d2 = d1 + 1 (both q when lambda >= q) blended (1 - frac(lambda)) T1 + frac(lambda) T2.
  The first word of the min filter name is the filter within a level.  Non-mipmap min
  filters (NEAREST, LINEAR) minify from level 0.

:func:`sample_texture_reference` is the NumPy reference of the same rules, vectorised
over coordinate arrays and reading a :class:`Texture` directly; the tests compare the
kernel with it.
"""
import math

import numpy as np

from ..core.jit import kernel

# Filters (GL_TEXTURE_MIN_FILTER / GL_TEXTURE_MAG_FILTER; mag is NEAREST or LINEAR only).
FILTER_NEAREST = 0
FILTER_LINEAR = 1
FILTER_NEAREST_MIPMAP_NEAREST = 2
FILTER_LINEAR_MIPMAP_NEAREST = 3
FILTER_NEAREST_MIPMAP_LINEAR = 4
FILTER_LINEAR_MIPMAP_LINEAR = 5

# Wrap modes (GL_TEXTURE_WRAP_S / _T).
WRAP_REPEAT = 0
WRAP_CLAMP_TO_EDGE = 1
WRAP_MIRRORED_REPEAT = 2
WRAP_CLAMP = 3            # legacy GL_CLAMP: s clamped to [0, 1], border colour outside

# Columns of the packed ``info`` (int64) and ``params`` (float32) rows.
INFO_NLEVELS = 0
INFO_MIN = 1
INFO_MAG = 2
INFO_WRAP_S = 3
INFO_WRAP_T = 4
INFO_ENV = 5
INFO_COMPONENTS = 6
INFO_LOD_APPROX = 7       # 1: llvmpipe's level-of-detail approximation (the GL API)
PARAM_BORDER = 0          # 4 floats
PARAM_ENV_COLOR = 4       # 4 floats

MAX_LEVELS = 16           # 16384 = 2^14 needs 15 levels


@kernel
def wrap_coord(s, mode):
    """The coordinate stage of the wrap mode (see the module docstring); float64."""
    s = np.float64(s)
    if not math.isfinite(s):
        s = 0.0
    if mode == WRAP_REPEAT:
        return s - np.floor(s)
    elif mode == WRAP_MIRRORED_REPEAT:
        f = np.floor(s)
        r = s - f
        if f - 2.0 * np.floor(0.5 * f) != 0.0:
            r = 1.0 - r
        return r
    elif mode == WRAP_CLAMP:
        return min(max(s, 0.0), 1.0)
    else:
        return min(max(s, -1.0), 2.0)


@kernel
def wrap_index(i, size, mode):
    """The texel stage of the wrap mode: an index in [0, size - 1], or -1 for the border."""
    if mode == WRAP_REPEAT:
        r = i % size
        if r < 0:
            r += size
        return r
    elif mode == WRAP_CLAMP:
        if i < 0 or i >= size:
            return -1
        return i
    else:
        if i < 0:
            return 0
        if i >= size:
            return size - 1
        return i


@kernel
def fetch_texel(texels, params, tex, offset, width, i, j):
    """Texel (i, j) of the level at ``offset`` (row j = t, from 0), or the border colour
    when i or j is -1; an RGBA float64 4-tuple."""
    if i < 0 or j < 0:
        return (np.float64(params[tex, PARAM_BORDER]), np.float64(params[tex, PARAM_BORDER + 1]),
                np.float64(params[tex, PARAM_BORDER + 2]), np.float64(params[tex, PARAM_BORDER + 3]))
    k = offset + j * width + i
    return (np.float64(texels[k, 0]), np.float64(texels[k, 1]),
            np.float64(texels[k, 2]), np.float64(texels[k, 3]))


@kernel
def sample_level(texels, levels, params, tex, level, linear, s, t, wrap_s, wrap_t):
    """Filter one level at wrapped coordinates (s, t) (from :func:`wrap_coord`) with
    NEAREST (``linear`` False) or LINEAR; an RGBA float64 4-tuple."""
    offset = levels[tex, level, 0]
    w = levels[tex, level, 1]
    h = levels[tex, level, 2]
    u = s * w
    v = t * h
    if not linear:
        ms = WRAP_CLAMP_TO_EDGE if wrap_s == WRAP_CLAMP else wrap_s
        mt = WRAP_CLAMP_TO_EDGE if wrap_t == WRAP_CLAMP else wrap_t
        i = wrap_index(np.int64(np.floor(u)), w, ms)
        j = wrap_index(np.int64(np.floor(v)), h, mt)
        return fetch_texel(texels, params, tex, offset, w, i, j)
    uu = u - 0.5
    vv = v - 0.5
    fu = np.floor(uu)
    fv = np.floor(vv)
    a = uu - fu
    b = vv - fv
    i0 = np.int64(fu)
    j0 = np.int64(fv)
    i0w = wrap_index(i0, w, wrap_s)
    i1w = wrap_index(i0 + 1, w, wrap_s)
    j0w = wrap_index(j0, h, wrap_t)
    j1w = wrap_index(j0 + 1, h, wrap_t)
    t00 = fetch_texel(texels, params, tex, offset, w, i0w, j0w)
    t10 = fetch_texel(texels, params, tex, offset, w, i1w, j0w)
    t01 = fetch_texel(texels, params, tex, offset, w, i0w, j1w)
    t11 = fetch_texel(texels, params, tex, offset, w, i1w, j1w)
    w00 = (1.0 - a) * (1.0 - b)
    w10 = a * (1.0 - b)
    w01 = (1.0 - a) * b
    w11 = a * b
    return (w00 * t00[0] + w10 * t10[0] + w01 * t01[0] + w11 * t11[0],
            w00 * t00[1] + w10 * t10[1] + w01 * t01[1] + w11 * t11[1],
            w00 * t00[2] + w10 * t10[2] + w01 * t01[2] + w11 * t11[2],
            w00 * t00[3] + w10 * t10[3] + w01 * t01[3] + w11 * t11[3])


@kernel
def texture_lambda(levels, tex, dsdx, dtdx, dsdy, dtdy, lod_approx=0):
    """lambda = log2(rho) with level-0 size; -inf when rho is 0 or NaN.

    lod_approx = 1: llvmpipe's approximation, lambda = 0.5 * log2(rho^2) with the
    piecewise-linear log2 (exponent + mantissa - 1), exact at integer and half-integer
    levels (the GL spec allows an approximation of rho and lambda; the GL API uses this
    one to match Mesa)."""
    w = np.float64(levels[tex, 0, 1])
    h = np.float64(levels[tex, 0, 2])
    ax = dsdx * w
    ay = dtdx * h
    bx = dsdy * w
    by = dtdy * h
    if lod_approx:
        r2 = max(ax * ax + ay * ay, bx * bx + by * by)
        if not r2 > 0.0:
            return -np.inf
        m, e = math.frexp(r2)            # r2 = m 2^e, m in [0.5, 1)
        return 0.5 * ((e - 1) + (2.0 * m - 1.0))
    rx = math.sqrt(ax * ax + ay * ay)
    ry = math.sqrt(bx * bx + by * by)
    rho = rx if rx > ry else ry
    if not rho > 0.0:
        return -np.inf
    return math.log2(rho)


@kernel
def sample_texture(texels, levels, info, params, tex, s, t, dsdx, dtdx, dsdy, dtdy, out):
    """Sample texture ``tex`` at (s, t) with screen derivatives; RGBA into ``out[0:4]``.

    A texture index out of range (or an empty pack) gives opaque white.
    """
    if tex < 0 or tex >= info.shape[0] or info[tex, INFO_NLEVELS] <= 0:
        out[0] = 1.0
        out[1] = 1.0
        out[2] = 1.0
        out[3] = 1.0
        return
    n = info[tex, INFO_NLEVELS]
    minf = info[tex, INFO_MIN]
    magf = info[tex, INFO_MAG]
    ws = info[tex, INFO_WRAP_S]
    wt = info[tex, INFO_WRAP_T]
    ss = wrap_coord(s, ws)
    tt = wrap_coord(t, wt)
    lam = texture_lambda(levels, tex, np.float64(dsdx), np.float64(dtdx),
                         np.float64(dsdy), np.float64(dtdy), info[tex, INFO_LOD_APPROX])
    c = 0.0
    if magf == FILTER_LINEAR and (minf == FILTER_NEAREST_MIPMAP_NEAREST
                                  or minf == FILTER_NEAREST_MIPMAP_LINEAR):
        c = 0.5
    if not lam > c:
        r = sample_level(texels, levels, params, tex, 0, magf == FILTER_LINEAR, ss, tt, ws, wt)
    elif minf == FILTER_NEAREST or minf == FILTER_LINEAR:
        r = sample_level(texels, levels, params, tex, 0, minf == FILTER_LINEAR, ss, tt, ws, wt)
    else:
        q = n - 1
        linear = minf == FILTER_LINEAR_MIPMAP_NEAREST or minf == FILTER_LINEAR_MIPMAP_LINEAR
        if minf == FILTER_NEAREST_MIPMAP_NEAREST or minf == FILTER_LINEAR_MIPMAP_NEAREST:
            d = 0
            if lam > 0.5:
                x = np.ceil(lam + 0.5) - 1.0
                d = q if x >= q else np.int64(x)
            r = sample_level(texels, levels, params, tex, d, linear, ss, tt, ws, wt)
        elif lam >= q:
            r = sample_level(texels, levels, params, tex, q, linear, ss, tt, ws, wt)
        else:
            fl = np.floor(lam)
            f = lam - fl
            d1 = np.int64(fl)
            r1 = sample_level(texels, levels, params, tex, d1, linear, ss, tt, ws, wt)
            r2 = sample_level(texels, levels, params, tex, d1 + 1, linear, ss, tt, ws, wt)
            g = 1.0 - f
            r = (g * r1[0] + f * r2[0], g * r1[1] + f * r2[1],
                 g * r1[2] + f * r2[2], g * r1[3] + f * r2[3])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]
    out[3] = r[3]


@kernel
def sample_texture_batch(texels, levels, info, params, tex, s, t, dsdx, dtdx, dsdy, dtdy, out):
    """:func:`sample_texture` over 1-D arrays of coordinates / derivatives; out (N, 4)."""
    for k in range(s.shape[0]):
        sample_texture(texels, levels, info, params, tex, s[k], t[k], dsdx[k], dtdx[k],
                       dsdy[k], dtdy[k], out[k])


# ---------------------------------------------------------------------------------------
# NumPy reference
# ---------------------------------------------------------------------------------------

def _ref_wrap_coord(s, mode):
    s = np.where(np.isfinite(s), s, 0.0)
    if mode == WRAP_REPEAT:
        return np.mod(s, 1.0)
    if mode == WRAP_MIRRORED_REPEAT:
        m = np.mod(s, 2.0)
        return np.where(m > 1.0, 2.0 - m, m)
    if mode == WRAP_CLAMP:
        return np.clip(s, 0.0, 1.0)
    return np.clip(s, -1.0, 2.0)


def _ref_index(i, size, mode):
    """Wrapped indices and a mask of border texels."""
    if mode == WRAP_REPEAT:
        return np.mod(i, size), np.zeros(i.shape, bool)
    if mode == WRAP_CLAMP:
        border = (i < 0) | (i >= size)
        return np.clip(i, 0, size - 1), border
    return np.clip(i, 0, size - 1), np.zeros(i.shape, bool)


def _ref_filter(img, linear, s, t, wrap_s, wrap_t, border):
    """Filter one RGBA level img (h, w, 4), row 0 = t 0, at wrapped coordinates."""
    h, w = img.shape[:2]
    u = s * w
    v = t * h
    if not linear:
        i = np.floor(u).astype(np.int64)
        j = np.floor(v).astype(np.int64)
        i = np.mod(i, w) if wrap_s == WRAP_REPEAT else np.clip(i, 0, w - 1)
        j = np.mod(j, h) if wrap_t == WRAP_REPEAT else np.clip(j, 0, h - 1)
        return img[j, i]
    fu = np.floor(u - 0.5)
    fv = np.floor(v - 0.5)
    a = (u - 0.5 - fu)[:, None]
    b = (v - 0.5 - fv)[:, None]
    i0, bi0 = _ref_index(fu.astype(np.int64), w, wrap_s)
    i1, bi1 = _ref_index(fu.astype(np.int64) + 1, w, wrap_s)
    j0, bj0 = _ref_index(fv.astype(np.int64), h, wrap_t)
    j1, bj1 = _ref_index(fv.astype(np.int64) + 1, h, wrap_t)

    def tx(j, i, bj, bi):
        return np.where((bj | bi)[:, None], border[None, :], img[j, i])

    return ((1 - a) * (1 - b) * tx(j0, i0, bj0, bi0) + a * (1 - b) * tx(j0, i1, bj0, bi1)
            + (1 - a) * b * tx(j1, i0, bj1, bi0) + a * b * tx(j1, i1, bj1, bi1))


def sample_texture_reference(texture, s, t, dsdx=0.0, dtdx=0.0, dsdy=0.0, dtdy=0.0):
    """NumPy reference of :func:`sample_texture` for a :class:`Texture`.

    Arguments broadcast together; returns float64 (..., 4) RGBA.
    """
    args = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64)
                                 for x in (s, t, dsdx, dtdx, dsdy, dtdy)))
    shape = args[0].shape
    s, t, dsdx, dtdx, dsdy, dtdy = (a.reshape(-1) for a in args)
    levels = [texture.rgba(l).astype(np.float64) for l in range(len(texture.levels))]
    q = len(levels) - 1
    h0, w0 = levels[0].shape[:2]
    border = np.asarray(texture.border_color, dtype=np.float32).astype(np.float64)
    minf, magf = texture.min_filter, texture.mag_filter
    ws, wt = texture.wrap_s, texture.wrap_t
    ss = _ref_wrap_coord(s, ws)
    tt = _ref_wrap_coord(t, wt)

    rho = np.maximum(np.hypot(dsdx * w0, dtdx * h0), np.hypot(dsdy * w0, dtdy * h0))
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.where(rho > 0, np.log2(np.where(rho > 0, rho, 1.0)), -np.inf)
    c = 0.5 if (magf == FILTER_LINEAR and minf in (FILTER_NEAREST_MIPMAP_NEAREST,
                                                   FILTER_NEAREST_MIPMAP_LINEAR)) else 0.0
    out = np.zeros((s.size, 4))

    def filt(level, linear, sel):
        return _ref_filter(levels[level], linear, ss[sel], tt[sel], ws, wt, border)

    mag = ~(lam > c)
    if mag.any():
        out[mag] = filt(0, magf == FILTER_LINEAR, mag)
    mi = ~mag
    if mi.any():
        if minf in (FILTER_NEAREST, FILTER_LINEAR):
            out[mi] = filt(0, minf == FILTER_LINEAR, mi)
        else:
            linear = minf in (FILTER_LINEAR_MIPMAP_NEAREST, FILTER_LINEAR_MIPMAP_LINEAR)
            lm = np.where(mi, lam, 0.0)
            if minf in (FILTER_NEAREST_MIPMAP_NEAREST, FILTER_LINEAR_MIPMAP_NEAREST):
                d = np.where(lm <= 0.5, 0.0, np.ceil(lm + 0.5) - 1.0)
                d = np.minimum(d, q)
                for level in range(q + 1):
                    sel = mi & (d == level)
                    if sel.any():
                        out[sel] = filt(level, linear, sel)
            else:
                top = lm >= q
                d1 = np.where(top, q, np.floor(np.minimum(lm, q)))
                d2 = np.where(top, q, d1 + 1)
                f = np.where(top, 0.0, lm - np.floor(np.minimum(lm, q)))
                for level in range(q + 1):
                    for d, wgt in ((d1, 1.0 - f), (d2, f)):
                        sel = mi & (d == level)
                        if sel.any():
                            out[sel] += wgt[sel, None] * filt(level, linear, sel)
    return out.reshape(shape + (4,))
