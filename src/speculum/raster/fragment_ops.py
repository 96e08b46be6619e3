"""OpenGL's per-fragment operations on a persistent RGBA8 framebuffer (the GL path).

Scan conversion as in ``scan`` (same fill rule, same tiles); every covered sample is
shaded with ``shading.fragment.shade_fragment`` and then goes through, in GL's order:
scissor (the caller's rectangle), alpha test, depth test, blending, colour mask, and
the 8-bit write floor(255 c + 0.5).  Tiles are owned by one thread each and walk their
triangles in submission order, so blending order is GL's and the result does not depend
on the thread count.
"""
import numpy as np
from numba.cpython.unsafe.numbers import trailing_zeros

from ..core.color import rgba8_word, u8_of_f32
from ..core.jit import dealt, inline_kernel, kernel, parallel_kernel, prange, spread
from ..shading.fragment import (FACE_FRONT, P_SHADE, P_TWO_SIDED, SHADE_FLAT, barycentric,
                                shade_span, span_scratch)
from .edges import SUBPIXEL, column_tile
from .passes import face_run_data, interpolated_row_state
from .scan import TILE, TILE_BUFFER, fetch_triangle, visibility_records, window_depth

# ops: (OPS_SIZE,) int64
O_DEPTH_TEST = 0
O_DEPTH_FUNC = 1      # 0..7 = GL_NEVER .. GL_ALWAYS (GL value - 0x200)
O_DEPTH_MASK = 2
O_BLEND = 3
O_SRC_RGB = 4         # BLEND_* codes below
O_DST_RGB = 5
O_SRC_A = 6
O_DST_A = 7
O_MASK_R = 8          # 4 colour-mask flags
O_ALPHA_TEST = 12
O_ALPHA_FUNC = 13     # 0..7 like depth
O_STENCIL_TEST = 14
O_STENCIL_FUNC = 15   # 0..7 like depth
O_STENCIL_REF = 16
O_STENCIL_VALUE_MASK = 17
O_STENCIL_WRITE_MASK = 18
O_STENCIL_FAIL = 19   # STENCIL_* op codes below, for stencil fail, depth fail, depth pass
O_STENCIL_ZFAIL = 20
O_STENCIL_ZPASS = 21
O_STIPPLE_FACTOR = 22  # line stipple repeat factor and 16-bit pattern
O_STIPPLE_PATTERN = 23
OPS_SIZE = 24
STENCIL_KEEP, STENCIL_ZERO, STENCIL_REPLACE, STENCIL_INCR, STENCIL_DECR, STENCIL_INVERT, \
    STENCIL_INCR_WRAP, STENCIL_DECR_WRAP = range(8)
# opsf: (OPSF_SIZE,) float64
F_ALPHA_REF = 0
F_BLEND_COLOR = 1     # 4
OPSF_SIZE = 5

BLEND_ZERO, BLEND_ONE, BLEND_SRC_COLOR, BLEND_ONE_MINUS_SRC_COLOR, BLEND_DST_COLOR, \
    BLEND_ONE_MINUS_DST_COLOR, BLEND_SRC_ALPHA, BLEND_ONE_MINUS_SRC_ALPHA, BLEND_DST_ALPHA, \
    BLEND_ONE_MINUS_DST_ALPHA, BLEND_SRC_ALPHA_SATURATE, BLEND_CONSTANT_COLOR, \
    BLEND_ONE_MINUS_CONSTANT_COLOR, BLEND_CONSTANT_ALPHA, BLEND_ONE_MINUS_CONSTANT_ALPHA = range(15)


@kernel
def compare(func, a, b):
    """GL comparison functions NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS."""
    if func == 0:
        return False
    if func == 1:
        return a < b
    if func == 2:
        return a == b
    if func == 3:
        return a <= b
    if func == 4:
        return a > b
    if func == 5:
        return a != b
    if func == 6:
        return a >= b
    return True


@kernel
def _factor(code, c, src, dst, const):
    """Blend factor for channel c (3 = alpha) of the source/destination RGBA."""
    if code == BLEND_ZERO:
        return 0.0
    if code == BLEND_ONE:
        return 1.0
    if code == BLEND_SRC_COLOR:
        return src[c]
    if code == BLEND_ONE_MINUS_SRC_COLOR:
        return 1.0 - src[c]
    if code == BLEND_DST_COLOR:
        return dst[c]
    if code == BLEND_ONE_MINUS_DST_COLOR:
        return 1.0 - dst[c]
    if code == BLEND_SRC_ALPHA:
        return src[3]
    if code == BLEND_ONE_MINUS_SRC_ALPHA:
        return 1.0 - src[3]
    if code == BLEND_DST_ALPHA:
        return dst[3]
    if code == BLEND_ONE_MINUS_DST_ALPHA:
        return 1.0 - dst[3]
    if code == BLEND_SRC_ALPHA_SATURATE:
        return 1.0 if c == 3 else min(src[3], 1.0 - dst[3])
    if code == BLEND_CONSTANT_COLOR:
        return const[c]
    if code == BLEND_ONE_MINUS_CONSTANT_COLOR:
        return 1.0 - const[c]
    if code == BLEND_CONSTANT_ALPHA:
        return const[3]
    return 1.0 - const[3]


@kernel
def _stencil_op(op, value, ref, write_mask):
    """The new stencil value after op (GL 2.1 table 4.1), through the write mask."""
    if op == STENCIL_KEEP:
        return value
    if op == STENCIL_ZERO:
        v = 0
    elif op == STENCIL_REPLACE:
        v = ref
    elif op == STENCIL_INCR:
        v = min(value + 1, 255)
    elif op == STENCIL_DECR:
        v = max(value - 1, 0)
    elif op == STENCIL_INVERT:
        v = ~value & 255
    elif op == STENCIL_INCR_WRAP:
        v = (value + 1) & 255
    else:
        v = (value - 1) & 255
    return (value & ~write_mask & 255) | (v & write_mask)


@inline_kernel
def gl_byte(v):
    """A colour channel (float64) as the 8-bit framebuffer stores it: floor(255 c + 0.5) of
    c clamped to [0, 1], taken in float32 (``core.color.u8_of_f32``, the conversion of the
    scene API's 8-bit image) -> uint32.  Every colour write of the GL path goes through it
    (``write_fragment``, the opaque path's rows, glClear's colour) and so does the alpha
    test's quantisation: one colour value is one byte whichever path drew it.  (In
    float32 the opaque path's rows convert eight pixels a vector step.  Measured on the
    GL sphere's frame, one thread: that path took 0.82x the time of its float64
    interpolation with the float32 interpolation and this conversion, and 0.95-0.97x
    with the float32 interpolation and the conversion in float64.)"""
    return u8_of_f32(np.float32(v))


@kernel
def write_fragment(j, i, z, src, dst, ops, opsf, depth, color, stencil):
    """Alpha test, stencil test, depth test, blend, mask and store one shaded fragment."""
    # the alpha test compares at the framebuffer's 8-bit precision, as llvmpipe does (a
    # constant alpha interpolated with round-off must still pass GL_EQUAL)
    if ops[O_ALPHA_TEST] != 0 and not compare(ops[O_ALPHA_FUNC], gl_byte(src[3]),
                                              gl_byte(opsf[F_ALPHA_REF])):
        return
    use_stencil = ops[O_STENCIL_TEST] != 0
    if use_stencil:
        s_val = np.int64(stencil[j, i])
        ref = ops[O_STENCIL_REF] & 255
        vmask = ops[O_STENCIL_VALUE_MASK]
        wmask = ops[O_STENCIL_WRITE_MASK]
        if not compare(ops[O_STENCIL_FUNC], ref & vmask, s_val & vmask):
            stencil[j, i] = np.uint8(_stencil_op(ops[O_STENCIL_FAIL], s_val, ref, wmask))
            return
    if ops[O_DEPTH_TEST] != 0:
        if not compare(ops[O_DEPTH_FUNC], z, depth[j, i]):
            if use_stencil:
                stencil[j, i] = np.uint8(_stencil_op(ops[O_STENCIL_ZFAIL], s_val, ref, wmask))
            return
        if ops[O_DEPTH_MASK] != 0:
            depth[j, i] = z
    if use_stencil:
        stencil[j, i] = np.uint8(_stencil_op(ops[O_STENCIL_ZPASS], s_val, ref, wmask))
    for c in range(4):
        dst[c] = color[j, i, c] / 255.0
    if ops[O_BLEND] != 0:
        const = opsf[F_BLEND_COLOR:F_BLEND_COLOR + 4]
        for c in range(4):
            fs = _factor(ops[O_SRC_RGB] if c < 3 else ops[O_SRC_A], c, src, dst, const)
            fd = _factor(ops[O_DST_RGB] if c < 3 else ops[O_DST_A], c, src, dst, const)
            src[c] = src[c] * fs + dst[c] * fd
    for c in range(4):
        if ops[O_MASK_R + c] != 0:
            color[j, i, c] = np.uint8(gl_byte(src[c]))


@kernel
def _inside_planes(planes, f, xn, yn, faces, binv, p_eye):
    b0, b1, b2 = barycentric(binv, f, xn, yn)
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    px = b0 * p_eye[i0, 0] + b1 * p_eye[i1, 0] + b2 * p_eye[i2, 0]
    py = b0 * p_eye[i0, 1] + b1 * p_eye[i1, 1] + b2 * p_eye[i2, 1]
    pz = b0 * p_eye[i0, 2] + b1 * p_eye[i1, 2] + b2 * p_eye[i2, 2]
    for k in range(planes.shape[0]):
        if planes[k, 0] * px + planes[k, 1] * py + planes[k, 2] * pz + planes[k, 3] < 0.0:
            return False
    return True


@parallel_kernel
def raster_gl(R, tile_start, tile_tris, tile, ntx, nty, vp, ops, opsf, offset, planes,
              stipple, depth, color, stencil, S, interpolated_only):
    """Scan-convert, shade and apply the per-fragment operations to every fragment.

    vp: (4,) viewport; offset: (2,) glPolygonOffset (factor, units) added to window z
    as factor * the triangle's maximum depth slope (per pixel) + units * r, with r the
    smallest resolvable step of a 24-bit depth buffer (GL 2.1 3.5.5);
    planes: (K, 4) enabled user clip planes in eye space (K may be 0);
    stipple: (F, 4) per face of a stippled line (axis, start, direction, counter) or (0, 4):
    a fragment s steps along the major axis from the start survives when bit
    (s / factor) mod 16 of the pattern is set;
    depth: (H, W) float32; color: (H, W, 4) uint8; stencil: (H, W) uint8; rows bottom first.
    User clip planes are applied per fragment to the interpolated eye-space position, which
    keeps exactly the part of the (planar) primitive where plane . p_eye >= 0, as
    clipping the geometry would.  A triangle's fragments in one row are shaded as a span,
    then tested and written one by one.
    interpolated_only: no per-pixel lighting, texture, fog or secondary colour in the draw;
    its Gouraud colours are then ``anchored_colour``'s (from the tile's first column, tile
    = TILE), as ``raster_gl_opaque`` computes them.
    """
    dxn = 2.0 / vp[2]
    dyn = 2.0 / vp[3]
    # early depth rejection is exact only when nothing between shading and the depth test
    # can discard or count the fragment (alpha test, stencil)
    early_z = ops[O_ALPHA_TEST] == 0 and ops[O_DEPTH_TEST] != 0 and ops[O_STENCIL_TEST] == 0
    faces, binv, fflags, p_eye, vcol, params = S[0], S[1], S[2], S[5], S[9], S[15]
    anchored = interpolated_only and int(params[P_SHADE]) != SHADE_FLAT
    two_sided = params[P_TWO_SIDED] != 0.0
    for kk in prange(ntx * nty):
        k = spread(kk, ntx * nty)   # each thread's tiles from the whole image
        if tile_start[k] == tile_start[k + 1]:
            # (no triangle here: no scratch, 21 arrays a tile, allocated for nothing)
            continue
        fids = np.empty(tile, np.int32)
        xs = np.empty(tile, np.int64)
        zs = np.empty(tile, np.float32)
        scr = span_scratch(tile)
        out = scr[0]
        src = np.empty(4)
        dst = np.empty(4)
        ty0 = (k // ntx) * tile
        tx0 = (k % ntx) * tile
        for q in range(tile_start[k], tile_start[k + 1]):
            i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc, f = fetch_triangle(
                R, tile_tris[q], tx0, ty0, tile)
            if i0 > i1 or j0 > j1:
                continue
            zoff = offset[0] * (max(abs(zx), abs(zy)) * SUBPIXEL) + offset[1] / float(1 << 24)
            px0 = i0 * SUBPIXEL + SUBPIXEL // 2
            zstep = zx * SUBPIXEL
            for j in range(j0, j1 + 1):
                py = j * SUBPIXEL + SUBPIXEL // 2
                e0 = A0 * px0 + B0 * py + C0
                e1 = A1 * px0 + B1 * py + C1
                e2 = A2 * px0 + B2 * py + C2
                zrow = zx * px0 + zy * py + zc
                yn = (j + 0.5 - vp[1]) * dyn - 1.0
                n = 0
                for i in range(i0, i1 + 1):
                    if (e0 | e1 | e2) >= 0:
                        # the depth the visibility pass gives the same fragment (without
                        # an offset), so a draw on either path depth-tests against the other
                        z = window_depth(zrow + (i - i0) * zstep + zoff)
                        # early depth rejection: a fragment that cannot survive is not shaded
                        keep = not early_z or compare(ops[O_DEPTH_FUNC], z, depth[j, i])
                        if keep and stipple.shape[0] > 0:
                            m = (i + 0.5) if stipple[f, 0] == 0.0 else (j + 0.5)
                            steps = np.floor(stipple[f, 2] * (m - stipple[f, 1]))
                            s_count = np.int64(stipple[f, 3] + max(steps, 0.0))
                            bit = (s_count // ops[O_STIPPLE_FACTOR]) % 16
                            keep = ((ops[O_STIPPLE_PATTERN] >> bit) & 1) != 0
                        if keep and planes.shape[0] > 0:
                            keep = _inside_planes(planes, f, (i + 0.5 - vp[0]) * dxn - 1.0, yn,
                                                  faces, binv, p_eye)
                        if keep:
                            fids[n] = f
                            xs[n] = i
                            zs[n] = z
                            n += 1
                    e0 += A0 * SUBPIXEL
                    e1 += A1 * SUBPIXEL
                    e2 += A2 * SUBPIXEL
                if n and anchored:
                    side = 0 if ((fflags[f] & FACE_FRONT) != 0 or not two_sided) else 1
                    (S0, Sn, r0, RP, RQ, g0, GP, GQ, u0, UP, UQ, a0, AP, AQ) = anchored_run_data(
                        binv, faces, vcol, f, side, tx0, yn, vp[0], dxn)
                    for q2 in range(n):
                        src[0], src[1], src[2], src[3] = anchored_colour(
                            np.float32(np.int32(xs[q2] - tx0)), S0, Sn, r0, RP, RQ, g0, GP, GQ,
                            u0, UP, UQ, a0, AP, AQ)
                        write_fragment(j, xs[q2], zs[q2], src, dst, ops, opsf, depth, color, stencil)
                elif n:
                    shade_span(n, fids, xs, j, vp, scr, S)
                    for q2 in range(n):
                        for c in range(4):
                            src[c] = out[q2, c]
                        write_fragment(j, xs[q2], zs[q2], src, dst, ops, opsf, depth, color, stencil)


@inline_kernel
def _rgba8(v):
    """A colour channel as the framebuffer stores it (``gl_byte``), as a uint8."""
    return np.uint8(gl_byte(v))


@inline_kernel
def _pixel32(r, g, b, a):
    """The four channels (float64 or float32) as the pixel's uint32, each converted as
    ``gl_byte`` does: one store a pixel instead of four byte stores, which lets the row
    loops vectorise."""
    return rgba8_word(np.float32(r), np.float32(g), np.float32(b), np.float32(a))


_U0, _U1, _U8 = np.uint64(0), np.uint64(1), np.uint64(8)
# a tile row's runs are found as the bits of one uint64 (``_opaque_row_interpolated``)
assert TILE <= 64


@inline_kernel
def anchored_run_data(binv, faces, vcol, f, side, x_anchor, yn, vp0, dxn):
    """What the Gouraud colours of face f's fragments along one row read, in the form
    ``anchored_colour`` evaluates: from column x_anchor, the first column of the tile the
    fragments lie in (``TILE``), the barycentric numerators are linear in the column
    offset t, b_i = c_i + n_i t (M^-1 times the pixel centre's NDC x and y; yn: the row's
    NDC y, vp0: the viewport's x0, dxn: 2 / its width), so are their sum s = S0 + Sn t,
    and each channel is v0 + ((v1 - v0) b1 + (v2 - v0) b2) / s = v0 + (P + Q t) / s.
    -> (S0, Sn, r0, RP, RQ, g0, GP, GQ, u0, UP, UQ, a0, AP, AQ) float32, set up in
    float64.  The form from v0 keeps a constant colour exact (P = Q = 0: every pixel is
    v0, as GL_EQUAL alpha tests need); the anchor is a column both GL rasterizers know
    for any fragment, so raster_gl and raster_gl_opaque give each fragment the same bits
    however its row is split into runs, and t < TILE keeps the terms' cancellation small
    (a pixel lies at most TILE - 1 columns from the anchor)."""
    (m0, m1, m2, m3, m4, m5, m6, m7, m8, r0, g0, u0, a0, r1, g1, u1, a1,
     r2, g2, u2, a2) = face_run_data(binv, faces, vcol, f, side)
    xa = (np.float64(np.int32(x_anchor)) + 0.5 - vp0) * dxn - 1.0
    c0 = m0 * xa + m1 * yn + m2
    c1 = m3 * xa + m4 * yn + m5
    c2 = m6 * xa + m7 * yn + m8
    n0, n1, n2 = m0 * dxn, m3 * dxn, m6 * dxn
    f4 = np.float32
    out = (f4(c0 + c1 + c2), f4(n0 + n1 + n2))
    dr1, dg1, du1, da1 = r1 - r0, g1 - g0, u1 - u0, a1 - a0
    dr2, dg2, du2, da2 = r2 - r0, g2 - g0, u2 - u0, a2 - a0
    return out + (f4(r0), f4(dr1 * c1 + dr2 * c2), f4(dr1 * n1 + dr2 * n2),
                  f4(g0), f4(dg1 * c1 + dg2 * c2), f4(dg1 * n1 + dg2 * n2),
                  f4(u0), f4(du1 * c1 + du2 * c2), f4(du1 * n1 + du2 * n2),
                  f4(a0), f4(da1 * c1 + da2 * c2), f4(da1 * n1 + da2 * n2))


@inline_kernel
def anchored_colour(t, S0, Sn, r0, RP, RQ, g0, GP, GQ, u0, UP, UQ, a0, AP, AQ):
    """The Gouraud colour at column offset t (float32) from the anchor of
    ``anchored_run_data`` -> (r, g, b, a) float32, r, g, b at most 1 (the colour sum
    with no secondary colour, as ``shade_span`` clamps it); 1 / s is 1 where s is 0."""
    one = np.float32(1.0)
    s = S0 + Sn * t
    inv = one / s if s != np.float32(0.0) else one
    return (min(r0 + (RP + RQ * t) * inv, one), min(g0 + (GP + GQ * t) * inv, one),
            min(u0 + (UP + UQ * t) * inv, one), a0 + (AP + AQ * t) * inv)


@inline_kernel
def _opaque_row_interpolated(tid, i_first, j, vp, crow, faces, binv, fflags, vcol, fcol,
                             params, words):
    """The visible fragments of one tile row whose colours are only interpolated
    (Gouraud) or copied (flat): no per-pixel lighting, texture, fog or colour sum in the
    draw.  tid: (n,) the row's face ids (-1: not drawn; n <= TILE), from column i_first
    (the tile's first column); crow: the colour buffer's row j as (W,) uint32, a pixel's four bytes
    per element; words: (>= n + 8,) uint32 scratch.

    The arithmetic is raster_gl's for the same draw (``anchored_colour``, or the flat
    colour copied), so are the bits; it only runs over a run of one face's pixels with
    the face's data in locals, eight float32 pixels a step, a loop the compiler
    vectorises.  The steps write whole into ``words`` (a step past a run's end is
    overwritten by the next run), which goes into the row in one loop at the end, a
    select per pixel: the pixels not drawn keep their colour, and the row's stores are
    plain ones (AMD's Zen 2 and 3 run masked stores many times slower).  Indices are
    unsigned where they can be: Numba then adds no test for a negative index.  faces,
    binv, fflags, vcol, fcol, params: those of the shading-input tuple, taken out of it
    once by the caller (taken here, each row counted six references up and down)."""
    dxn, vp0, yn, two_sided, flat, flat_vertex = interpolated_row_state(vp, j, params)
    n = tid.shape[0]
    base = np.uint64(i_first)
    # the runs' first pixels as the bits of one word (bit q: q = 0, or a face other than
    # at q - 1), found in a loop of compares without branches and then visited by
    # their trailing zeros: a scan for each run's end, pixel by pixel, mispredicted a
    # branch at every end (a dense mesh's runs are a few pixels; measured on the GL
    # sphere's tiles, the resolve took 0.84x as long at 512x512 and at 1920x1080)
    starts = _U1
    for q in range(1, n):
        starts |= np.uint64(tid[q] != tid[q - 1]) << np.uint64(q)
    drawn = False
    while starts != _U0:
        i = np.uint64(trailing_zeros(starts))
        starts &= starts - _U1
        i_end = np.uint64(trailing_zeros(starts)) if starts != _U0 else np.uint64(n)
        f = tid[i]
        if f < 0:
            continue
        fu = np.uint64(f)
        side = np.uint64(0 if ((fflags[fu] & FACE_FRONT) != 0 or not two_sided) else 1)
        if flat:
            src = np.uint64(faces[fu, 2]) if flat_vertex else fu
            crow[np.int64(base + i):np.int64(base + i_end)] = _pixel32(
                min(fcol[src, side, 0] + 0.0, 1.0), min(fcol[src, side, 1] + 0.0, 1.0),
                min(fcol[src, side, 2] + 0.0, 1.0), fcol[src, side, 3])
            continue
        drawn = True
        (S0, Sn, r0, RP, RQ, g0, GP, GQ, u0, UP, UQ, a0, AP, AQ) = anchored_run_data(
            binv, faces, vcol, fu, side, i_first, yn, vp0, dxn)
        c = i
        while c < i_end:
            for k in range(8):
                # (the offset through int32: AVX2 converts int32 lanes to float32 in one
                # instruction and has none for int64)
                t = np.float32(np.int32(c + np.uint64(k)))
                r, g, b, a = anchored_colour(t, S0, Sn, r0, RP, RQ, g0, GP, GQ, u0, UP, UQ,
                                             a0, AP, AQ)
                words[c + np.uint64(k)] = rgba8_word(r, g, b, a)
            c += _U8
    if drawn:
        # the select in bit masks: written ``words[q] if tid[q] >= 0 else out[q]``, it
        # compiled to a load from the selected address, a scalar loop (profiled: a tenth
        # of the many-objects scene's kernel)
        out = crow[i_first:i_first + tid.shape[0]]
        for q in range(tid.shape[0]):
            keep = np.uint32(np.int32(tid[q] >> 31))      # all ones where nothing was drawn
            out[q] = (words[q] & ~keep) | (out[q] & keep)


@parallel_kernel
def raster_gl_opaque(tile_start, rxy, rz, rect, ntx, nty, vp, depth, color, S,
                     interpolated_only, func, write_depth, reorder, clear_word, clear_z):
    """``raster_gl`` for the plain state of an opaque draw: depth test GL_LESS, GL_LEQUAL
    or GL_ALWAYS with the depth written, or no depth test (``func``: ``scan.DEPTH_*``;
    write_depth False for no test), all colour channels written, no alpha or stencil
    test, blending, stipple, user clip planes or polygon offset.  The same pixels, depths and colours,
    faster: each tile's triangles (records of ``bin_triangles``) are drawn into a
    tile-sized depth and id buffer loaded from the depth buffer (the visibility pass of the
    scene path, ``visibility_records``), and then only the fragments left visible are
    shaded, a row of the tile per ``shade_span``, and stored.  Tiles no triangle touches
    are not visited, so a small draw costs what it covers.

    depth: (H, W) float32; color: (H, W, 4) uint8; rows bottom first.
    interpolated_only: no per-pixel lighting, texture, fog or secondary colour in the draw
    (``_opaque_row_interpolated``); reorder: the records' face ids increase with
    submission order (``visibility_records``).
    clear_word (>= 0: a glClear of the whole colour buffer to this pixel word that has
    not been written yet) and clear_z (>= 0: the same for the depth buffer): the draw
    writes the cleared values itself, each tile just before it is drawn (and every tile
    it does not touch), so the buffers are not first filled in a pass of their own and
    then read back tile by tile (llvmpipe bins its clears the same way).
    """
    H, W = depth.shape
    pixels = color.reshape(-1).view(np.uint32)      # (H * W,): a pixel's 4 bytes per element
    n_tiles = ntx * nty
    n_groups = min(n_tiles, 64)
    faces, binv, fflags, vcol, fcol, params = S[0], S[1], S[2], S[9], S[11], S[15]
    for g in prange(n_groups):
        tz = np.empty(TILE_BUFFER, np.float32)
        tid = np.empty(TILE_BUFFER, np.int32)
        if interpolated_only:
            # (no span scratch: 18 arrays a group, for nothing)
            words = np.empty(TILE + 8, np.uint32)
            # every n_groups-th tile from the group's first (in ``dealt`` order, the tiles
            # numbered down the columns: ``column_tile``): each thread's groups cover the
            # whole image
            for u in range(dealt(g, n_groups), n_tiles, n_groups):
                k = column_tile(u, ntx, nty)
                drawn, tx0, ty0, ni, nj = _draw_tile(tile_start, rxy, rz, rect, k, ntx, depth,
                                                     tz, tid, func, reorder, clear_z)
                if not drawn:
                    _clear_tile(tx0, ty0, ni, nj, depth, pixels, clear_word, clear_z)
                    continue
                for jj in range(nj):
                    j = ty0 + jj
                    # tz is the depth buffer (or its clear value) wherever nothing was
                    # drawn: all of it goes back
                    _depth_row(depth[j, tx0:tx0 + ni], tz[jj * TILE:jj * TILE + ni],
                               write_depth, clear_z)
                    if clear_word >= 0:
                        pixels[j * W + tx0:j * W + tx0 + ni] = np.uint32(clear_word)
                    _opaque_row_interpolated(tid[jj * TILE:jj * TILE + ni], tx0, j, vp,
                                             pixels[j * W:(j + 1) * W], faces, binv, fflags,
                                             vcol, fcol, params, words)
            continue
        fids = np.empty(TILE, np.int32)
        xs = np.empty(TILE, np.int64)
        scr = span_scratch(TILE)
        out = scr[0]
        for u in range(dealt(g, n_groups), n_tiles, n_groups):
            k = column_tile(u, ntx, nty)
            drawn, tx0, ty0, ni, nj = _draw_tile(tile_start, rxy, rz, rect, k, ntx, depth, tz,
                                                 tid, func, reorder, clear_z)
            if not drawn:
                _clear_tile(tx0, ty0, ni, nj, depth, pixels, clear_word, clear_z)
                continue
            for jj in range(nj):
                j = ty0 + jj
                n = 0
                if clear_z >= 0.0:
                    # the whole row goes back: the fragments' depths and the clear value
                    _depth_row(depth[j, tx0:tx0 + ni], tz[jj * TILE:jj * TILE + ni],
                               write_depth, clear_z)
                if clear_word >= 0:
                    pixels[j * W + tx0:j * W + tx0 + ni] = np.uint32(clear_word)
                for i in range(ni):
                    f = tid[jj * TILE + i]
                    if f >= 0:
                        if write_depth and clear_z < 0.0:
                            depth[j, tx0 + i] = tz[jj * TILE + i]
                        fids[n] = f
                        xs[n] = tx0 + i
                        n += 1
                if n:
                    shade_span(n, fids, xs, j, vp, scr, S)
                    for q in range(n):
                        for c in range(4):
                            color[j, xs[q], c] = _rgba8(out[q, c])


@inline_kernel
def _draw_tile(tile_start, rxy, rz, rect, k, ntx, depth, tz, tid, func, reorder, clear_z):
    """Tile k's triangles into the tile buffers tz, tid, tz loaded from the depth buffer
    first, or set to clear_z where that is >= 0 (a pending clear: ``raster_gl_opaque``)
    (``visibility_records``; tid cleared).  Pixels of the tile outside the
    framebuffer are never covered (the triangles' boxes are cut to the raster
    rectangle).  -> (drawn, tx0, ty0, ni, nj): the tile's first pixel and size, drawn
    False (and the buffers untouched) for a tile no triangle touches."""
    H, W = depth.shape
    ty0 = (k // ntx) * TILE
    tx0 = (k % ntx) * TILE
    nj = min(TILE, H - ty0)
    ni = min(TILE, W - tx0)
    if tile_start[k] == tile_start[k + 1]:
        return False, tx0, ty0, ni, nj
    tid[:] = np.int32(-1)
    if clear_z >= 0.0:
        tz[:] = np.float32(clear_z)
    else:
        tz[:] = np.float32(1.0)
        for jj in range(nj):
            drow = depth[ty0 + jj, tx0:tx0 + ni]
            zr = tz[jj * TILE:jj * TILE + ni]
            for i in range(ni):
                zr[i] = drow[i]
    visibility_records(tile_start, rxy, rz, rect, k, tx0, ty0, tz, tid, func, reorder)
    return True, tx0, ty0, ni, nj


@inline_kernel
def _depth_row(drow, zr, write_depth, clear_z):
    """A tile row's depths back into the depth buffer's row drow: the tile buffer's zr
    when the draw writes depth, else the pending clear value clear_z (if >= 0), else
    nothing."""
    if write_depth:
        for i in range(drow.shape[0]):
            drow[i] = zr[i]
    elif clear_z >= 0.0:
        drow[:] = np.float32(clear_z)


@inline_kernel
def _clear_tile(tx0, ty0, ni, nj, depth, pixels, clear_word, clear_z):
    """A tile the draw does not touch, when a clear is pending (``raster_gl_opaque``): its
    pixels set to clear_word (if >= 0) and its depths to clear_z (if >= 0)."""
    W = depth.shape[1]
    for j in range(ty0, ty0 + nj):
        if clear_z >= 0.0:
            depth[j, tx0:tx0 + ni] = np.float32(clear_z)
        if clear_word >= 0:
            pixels[j * W + tx0:j * W + tx0 + ni] = np.uint32(clear_word)


@parallel_kernel
def fill_rows(buf, value):
    """buf (H, W) <- value, rows split over the threads: glClear.  A full-screen clear is
    a pass over memory the last frame left out of cache; two threads write it in about
    half the time of one (NumPy's fill)."""
    for j in prange(buf.shape[0]):
        row = buf[j]
        for i in range(row.shape[0]):
            row[i] = value
