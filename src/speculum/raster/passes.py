"""The two fragment passes over rasterized geometry.

* ``resolve_visibility``: the opaque fast path.  The visibility pass (``scan``) left the
  nearest face per pixel; every covered pixel is shaded exactly once.
* ``raster_forward``: the blended path (transparent surfaces, GL blending).  Fragments
  are shaded as they are scan-converted, depth-tested against the depth buffer and
  blended into the colour buffer in submission order, tile by tile.

Both call the same ``shade_fragment``, so they give the same colour for the same pixel.
"""
import numpy as np

from ..core.color import rgba8_word
from ..core.jit import inline_kernel, kernel, parallel_kernel, prange, spread, band_rows
from ..core.runs import fill_run, run_end
from ..shading.fragment import (FACE_FRONT, P_FLAT_VERTEX, P_SHADE, P_TWO_SIDED, SHADE_FLAT,
                                shade_span, span_scratch, surface_aux)
from .edges import SUBPIXEL
from .scan import fetch_triangle, window_depth


# runs shorter than this are shaded straight into the buffer, in float64 (the bits of
# shade_span); longer ones by the float32 rational form (``_resolve_row_interpolated``),
# which costs less from two pixels on: 8 here took 1.04-1.16x as long on the bunny at
# 1920x1080 (measured in one process, alternating)
SHORT_RUN = 2


@inline_kernel
def face_run_data(binv, faces, vcol, f, side):
    """What an interpolated run of face f reads once: M^-1 (m0..m8) and the colours of its
    three vertices on ``side`` (r0, g0, u0, a0, r1, .., a2).  (The vertex indices are
    read as unsigned: Numba then adds no test for a negative index.)"""
    i0, i1, i2 = np.uint64(faces[f, 0]), np.uint64(faces[f, 1]), np.uint64(faces[f, 2])
    return (binv[f, 0], binv[f, 1], binv[f, 2], binv[f, 3], binv[f, 4], binv[f, 5],
            binv[f, 6], binv[f, 7], binv[f, 8],
            vcol[i0, side, 0], vcol[i0, side, 1], vcol[i0, side, 2], vcol[i0, side, 3],
            vcol[i1, side, 0], vcol[i1, side, 1], vcol[i1, side, 2], vcol[i1, side, 3],
            vcol[i2, side, 0], vcol[i2, side, 1], vcol[i2, side, 2], vcol[i2, side, 3])


@inline_kernel
def _uniform_colours(r0, g0, u0, a0, r1, g1, u1, a1, r2, g2, u2, a2):
    """Whether three vertex colours (RGBA) are the same."""
    return ((r0 == r1) & (r0 == r2) & (g0 == g1) & (g0 == g2) & (u0 == u1) & (u0 == u2)
            & (a0 == a1) & (a0 == a2))


@inline_kernel
def interpolated_row_state(vp, j, params):
    """What a row of colour-interpolating resolve reads of the draw: (dxn, the viewport's
    x0, the row's NDC y, two-sided lighting, flat shading, flat from the last vertex)."""
    dxn = 2.0 / vp[2]
    yn = (j + 0.5 - vp[1]) * (2.0 / vp[3]) - 1.0
    return (dxn, vp[0], yn, params[P_TWO_SIDED] != 0.0, int(params[P_SHADE]) == SHADE_FLAT,
            params[P_FLAT_VERTEX] != 0.0)


@inline_kernel
def _resolve_row_interpolated(j, ids, vp, background, rgba, px, S):
    """A row whose colours are only interpolated (Gouraud) or copied (flat): no per-pixel
    lighting, texture, fog or secondary colour in the draw.  The arithmetic of
    ``shade_span`` (the same bits for short runs; long runs in float32), without its
    scratch passes.
    rgba: the colour buffer (H, W, 4) float32 as one flat array, or, when px is not
    empty, (0,): px is then the 8-bit image (H * W,) uint32 (``rgba8_word`` of the
    float32 colours the float buffer would hold).  A long run is written through a view
    of the buffer from the run's first pixel, indexed from 0: that loop vectorises (2-d
    indexing does not), and it costs half of computing the run into channel planes and
    interleaving them in a second loop (measured).  Inlined into the pass: as a call per
    row (its arguments a tuple of 20 arrays) it cost 0.87x as much on a full-screen quad
    at 512x512 (measured on an AVX2 machine; the bunny 0.97-0.98x)."""
    faces, binv, fflags, vcol, fcol, params = S[0], S[1], S[2], S[9], S[11], S[15]
    W = ids.shape[1]
    packed = px.shape[0] > 0
    f4 = np.float32
    dxn, vp0, yn, two_sided, flat, flat_vertex = interpolated_row_state(vp, j, params)
    row = ids[j]
    base = j * W * 4
    base_px = j * W
    i = 0
    while i < W:
        f = row[i]
        # a run of pixels of one face (or of background): its data is read once, the
        # loop has no gathers
        i_end = run_end(row, i, f)
        if f < 0:
            if packed:
                px[base_px + i:base_px + i_end] = rgba8_word(
                    f4(background[0]), f4(background[1]), f4(background[2]), f4(background[3]))
            else:
                fill_run(rgba[base + 4 * i:base + 4 * i_end], i_end - i,
                         background[0], background[1], background[2], background[3])
            i = i_end
            continue
        side = 0 if ((fflags[f] & FACE_FRONT) != 0 or not two_sided) else 1
        if flat:
            src = faces[f, 2] if flat_vertex else f
            cr, cg, cb, ca = (min(fcol[src, side, 0], 1.0), min(fcol[src, side, 1], 1.0),
                              min(fcol[src, side, 2], 1.0), min(fcol[src, side, 3], 1.0))
            if packed:
                px[base_px + i:base_px + i_end] = rgba8_word(f4(cr), f4(cg), f4(cb), f4(ca))
            else:
                fill_run(rgba[base + 4 * i:base + 4 * i_end], i_end - i, cr, cg, cb, ca)
            i = i_end
            continue
        (m0, m1, m2, m3, m4, m5, m6, m7, m8, r0, g0, u0, a0, r1, g1, u1, a1,
         r2, g2, u2, a2) = face_run_data(binv, faces, vcol, f, side)
        n = i_end - i
        if n >= SHORT_RUN and _uniform_colours(r0, g0, u0, a0, r1, g1, u1, a1, r2, g2, u2, a2):
            # the face's three vertex colours are one (a plane under a directional
            # light, seen from an infinite viewer): every pixel has that colour, the
            # value a single pixel gets below (v0 + b1 0 + b2 0), filled
            cr, cg, cb = min(r0, 1.0), min(g0, 1.0), min(u0, 1.0)
            if packed:
                px[base_px + i:base_px + i_end] = rgba8_word(f4(cr), f4(cg), f4(cb), f4(a0))
            else:
                fill_run(rgba[base + 4 * i:base + 4 * i_end], n, cr, cg, cb, a0)
            i = i_end
            continue
        if n < SHORT_RUN:
            # a single pixel: straight into the buffer
            for x in range(i, i_end):
                xn = (x + 0.5 - vp0) * dxn - 1.0
                b0 = m0 * xn + m1 * yn + m2
                b1 = m3 * xn + m4 * yn + m5
                b2 = m6 * xn + m7 * yn + m8
                s = b0 + b1 + b2
                inv = 1.0 / s if s != 0.0 else 1.0
                b1, b2 = b1 * inv, b2 * inv
                cr = min(r0 + b1 * (r1 - r0) + b2 * (r2 - r0), 1.0)
                cg = min(g0 + b1 * (g1 - g0) + b2 * (g2 - g0), 1.0)
                cb = min(u0 + b1 * (u1 - u0) + b2 * (u2 - u0), 1.0)
                ca = a0 + b1 * (a1 - a0) + b2 * (a2 - a0)
                if packed:
                    px[base_px + x] = rgba8_word(f4(cr), f4(cg), f4(cb), f4(ca))
                else:
                    q = base + 4 * x
                    rgba[q], rgba[q + 1], rgba[q + 2], rgba[q + 3] = cr, cg, cb, ca
            i = i_end
            continue
        # a view from the run's first pixel, indexed from 0: provably in bounds, so the
        # loop vectorises (a run-time start index would need a wraparound check).  A long
        # run is interpolated in float32 (twice the lanes of float64, and a cheaper
        # division): the colour buffer is float32 anyway, and the rounding, ~1e-7, is far
        # below the 8-bit output's.  Along the row each barycentric numerator is linear
        # in the pixel's offset k, b_j = c_j + n_j k, and so are their sum s and each
        # channel times s: v s = v0 b0 + v1 b1 + v2 b2 = P + Q k.  A pixel is then one
        # division and, per channel, one multiply-add and one multiply: half the time of
        # normalising the b_j first and interpolating from them (measured, 1.7-1.8x on
        # 1080p rows).  The terms of P and Q add vertex colours weighted by the positive
        # b_j of a covered pixel: nothing cancels.
        x00 = (i + 0.5 - vp0) * dxn - 1.0
        c0 = m0 * x00 + m1 * yn + m2
        c1 = m3 * x00 + m4 * yn + m5
        c2 = m6 * x00 + m7 * yn + m8
        n0, n1, n2 = m0 * dxn, m3 * dxn, m6 * dxn
        S0, Sn = f4(c0 + c1 + c2), f4(n0 + n1 + n2)
        RP, RQ = f4(r0 * c0 + r1 * c1 + r2 * c2), f4(r0 * n0 + r1 * n1 + r2 * n2)
        GP, GQ = f4(g0 * c0 + g1 * c1 + g2 * c2), f4(g0 * n0 + g1 * n1 + g2 * n2)
        UP, UQ = f4(u0 * c0 + u1 * c1 + u2 * c2), f4(u0 * n0 + u1 * n1 + u2 * n2)
        AP, AQ = f4(a0 * c0 + a1 * c1 + a2 * c2), f4(a0 * n0 + a1 * n1 + a2 * n2)
        # one alpha at the three vertices (an opaque surface's 1): every pixel has it,
        # as a single pixel would (v0 + b1 0 + b2 0), and the loop has a channel less
        same_alpha = (a0 == a1) & (a0 == a2)
        # s is S0 at every pixel of a long run (a face at one depth, as an orthographic
        # view draws every face): the run is then affine in k, each channel P / S0 + (Q /
        # S0) k, one multiply-add a pixel and no division (the loop took 0.7x as long,
        # measured on a full-screen quad at 512x512).  The 8-bit and the float resolve
        # decide it alike, from the run's own pixels, so both give a pixel the same value
        affine = n >= 32 and _constant_sum(S0, Sn, n)
        if affine:
            inv0 = f4(1.0) / S0
            RP, RQ, GP, GQ = RP * inv0, RQ * inv0, GP * inv0, GQ * inv0
            UP, UQ, AP, AQ = UP * inv0, UQ * inv0, AP * inv0, AQ * inv0
        if packed:
            # (the alpha byte alone; rgba8_word of a zero alpha has none)
            alpha = rgba8_word(f4(0.0), f4(0.0), f4(0.0), f4(a0))
            # the vector loop runs over a multiple of 8 pixels, without the scalar
            # remainder that cost as much as the vector part on a full-screen quad's runs
            # (measured): rounded up where the row has the room (the pixels past the run
            # are written again by the row's later runs, left to right), else rounded
            # down and the last 8 pixels done in one more vector step (pixels computed
            # twice get the same word)
            n_vec = (n + 7) & ~7
            if i + n_vec > W:
                n_vec = n & ~7
            out32 = px[base_px + i:base_px + i + max(n, n_vec)]
            if affine:
                # (1 / s is 1: the compiler drops the multiplies by it; a loop per alpha
                # case, the test hoisted out of the loop)
                one = f4(1.0)
                if same_alpha:
                    for k in range(n_vec):
                        out32[k] = _run_word_at(f4(np.int32(k)), one, RP, RQ, GP, GQ, UP, UQ, AP,
                                                AQ, alpha, True)
                else:
                    for k in range(n_vec):
                        out32[k] = _run_word_at(f4(np.int32(k)), one, RP, RQ, GP, GQ, UP, UQ, AP,
                                                AQ, alpha, False)
                if n_vec < n:               # (n >= 32: the last 8 in one more step)
                    tail = out32[n - 8:]
                    for k in range(8):
                        tail[k] = _run_word_at(f4(np.int32(n - 8 + k)), one, RP, RQ, GP, GQ, UP,
                                               UQ, AP, AQ, alpha, same_alpha)
            else:
                for k in range(n_vec):
                    out32[k] = _run_word(k, S0, Sn, RP, RQ, GP, GQ, UP, UQ, AP, AQ, alpha,
                                         same_alpha)
                if n_vec < n:
                    if n >= 8:
                        tail = out32[n - 8:]
                        for k in range(8):
                            tail[k] = _run_word(n - 8 + k, S0, Sn, RP, RQ, GP, GQ, UP, UQ, AP,
                                                AQ, alpha, same_alpha)
                    else:
                        for k in range(n):
                            out32[k] = _run_word(k, S0, Sn, RP, RQ, GP, GQ, UP, UQ, AP, AQ,
                                                 alpha, same_alpha)
        else:
            out = rgba[base + 4 * i:base + 4 * i_end]
            one = f4(1.0)
            if affine:
                S0, Sn = one, f4(0.0)       # (the coefficients divided already: s is 1)
            for k in range(n):
                t, inv = _long_run_step(k, S0, Sn)
                out[4 * k] = min((RP + RQ * t) * inv, one)
                out[4 * k + 1] = min((GP + GQ * t) * inv, one)
                out[4 * k + 2] = min((UP + UQ * t) * inv, one)
                out[4 * k + 3] = f4(a0) if same_alpha else (AP + AQ * t) * inv
        i = i_end


@inline_kernel
def _run_word(k, S0, Sn, RP, RQ, GP, GQ, UP, UQ, AP, AQ, alpha, same_alpha):
    """Pixel k of a long interpolated run as its 8-bit word (``rgba8_word``: it clamps
    each channel to [0, 1]); alpha: the alpha byte alone, used when same_alpha (one
    alpha at the three vertices, an opaque surface's: a channel less to compute)."""
    t, inv = _long_run_step(k, S0, Sn)
    return _run_word_at(t, inv, RP, RQ, GP, GQ, UP, UQ, AP, AQ, alpha, same_alpha)


@inline_kernel
def _constant_sum(S0, Sn, n):
    """Whether s = S0 + Sn k rounds to S0 for every k < n (float32): |Sn k| stays below a
    quarter of S0's last place (2^-26 |S0|), so the sum is S0 exactly.  Then 1 / s is
    one division for the whole run instead of one a pixel, with the same bits."""
    return abs(np.float64(Sn)) * n < 2.0 ** -26 * abs(np.float64(S0))


@inline_kernel
def _run_word_at(t, inv, RP, RQ, GP, GQ, UP, UQ, AP, AQ, alpha, same_alpha):
    """``_run_word`` of the pixel at offset t (float32) whose 1 / s is inv."""
    if same_alpha:
        return rgba8_word((RP + RQ * t) * inv, (GP + GQ * t) * inv, (UP + UQ * t) * inv,
                          np.float32(0.0)) | alpha
    return rgba8_word((RP + RQ * t) * inv, (GP + GQ * t) * inv, (UP + UQ * t) * inv,
                      (AP + AQ * t) * inv)


@inline_kernel
def _long_run_step(k, S0, Sn):
    """Pixel k of a long interpolated run (``_resolve_row_interpolated``), float32:
    (k, 1 / s) with s = S0 + Sn k the sum of its barycentric numerators (1 where s is 0)."""
    one = np.float32(1.0)
    # k through int32 (exact: a run is shorter than 2**24): the compiler converts a
    # vector of int64 to float32 with an instruction that made the whole loop 2.5x
    # slower than int32's conversion (measured)
    t = np.float32(np.int32(k))
    s = S0 + Sn * t
    return t, (one / s if s != np.float32(0.0) else one)


SPAN = 128     # fragments shaded per shade_span call: its SoA scratch planes stay in L1


@kernel
def _resolve_row(j, ids, vp, background, color, px, S, fids, xs, scr):
    """One row of ``resolve_visibility``: the covered pixels are shaded in spans of at
    most SPAN fragments (fids, xs: (SPAN,) scratch; scr: ``span_scratch(SPAN)``), into
    color (H, W, 4) float32, or, when px (H * W,) uint32 is not empty, as 8-bit pixels
    into px (``_resolve_row_interpolated``)."""
    W = ids.shape[1]
    packed = px.shape[0] > 0
    f4 = np.float32
    out = scr[0]
    n = 0
    for i in range(W + 1):
        if i < W:
            f = ids[j, i]
            if f < 0:
                if packed:
                    px[j * W + i] = rgba8_word(f4(background[0]), f4(background[1]),
                                               f4(background[2]), f4(background[3]))
                else:
                    for c in range(4):
                        color[j, i, c] = background[c]
            else:
                fids[n] = f
                xs[n] = i
                n += 1
        if n == SPAN or (i == W and n > 0):
            shade_span(n, fids, xs, j, vp, scr, S)
            for k in range(n):
                if packed:
                    px[j * W + xs[k]] = rgba8_word(f4(out[k, 0]), f4(out[k, 1]),
                                                   f4(out[k, 2]), f4(out[k, 3]))
                else:
                    for c in range(4):
                        color[j, xs[k], c] = out[k, c]
            n = 0


@parallel_kernel
def resolve_visibility(ids, vp, background, color, color32, S, interpolated_only):
    """Shade every pixel whose ids >= 0; background elsewhere.

    ids: (H, W) int32; vp: (4,) float64 viewport (x0, y0, w, h); background: (4,) RGBA;
    color: (H, W, 4) float32 out, or, for the 8-bit image only, (0, 0, 4) and color32
    (H, W) uint32 out: each pixel ``rgba8_word`` of the float32 colour it would get in
    color, a quarter of the memory traffic (color32 is (0, 0) otherwise).  S: the
    shading-input tuple.  interpolated_only: the draw has no per-pixel lighting, texture,
    fog or secondary colour (a faster loop).
    Rows are processed in a fixed number of bands (``band_rows``), each with its scratch
    allocated once.
    """
    H = ids.shape[0]
    n_bands = min(H, 64)
    rgba = color.reshape(-1)
    px = color32.reshape(-1)
    for band in prange(n_bands):
        if interpolated_only:
            # (no scratch: a band's 18 arrays, 64 bands, were a tenth of a small frame's
            # resolve)
            for j in band_rows(band, n_bands, H):
                _resolve_row_interpolated(j, ids, vp, background, rgba, px, S)
            continue
        fids = np.empty(SPAN, np.int32)
        xs = np.empty(SPAN, np.int64)
        scr = span_scratch(SPAN)
        for j in band_rows(band, n_bands, H):
            _resolve_row(j, ids, vp, background, color, px, S, fids, xs, scr)


@parallel_kernel
def resolve_aux(ids, vp, normal, z_eye, S):
    """The auxiliary buffers of the visible surface, computed only when asked for:
    normal (H, W, 3) float32 eye-space shading normal (0 on background), z_eye (H, W)
    float32 (-inf on background)."""
    H, W = ids.shape
    dxn = 2.0 / vp[2]
    dyn = 2.0 / vp[3]
    for jj in prange(H):
        j = spread(jj, H)
        aux = np.empty(4)
        yn = (j + 0.5 - vp[1]) * dyn - 1.0
        for i in range(W):
            f = ids[j, i]
            if f < 0:
                normal[j, i, 0] = normal[j, i, 1] = normal[j, i, 2] = 0.0
                z_eye[j, i] = -np.inf
                continue
            surface_aux(f, (i + 0.5 - vp[0]) * dxn - 1.0, yn, S, aux)
            normal[j, i, 0], normal[j, i, 1], normal[j, i, 2] = aux[0], aux[1], aux[2]
            z_eye[j, i] = aux[3]


@parallel_kernel
def raster_forward(R, tile_start, tile_tris, tile, ntx, nty, vp, depth, depth_write, color, S):
    """Scan-convert, shade, depth-test (LESS) and blend (source alpha, one minus source
    alpha) every fragment, in submission order within each tile.

    depth: (H, W) float32 (updated only if depth_write); color: (H, W, 4) float32.
    Destination alpha becomes a_s + a_d (1 - a_s) (the "over" operator), so frame.alpha
    is the coverage of the composited image.
    """
    for kk in prange(ntx * nty):
        k = spread(kk, ntx * nty)
        fids = np.empty(tile, np.int32)
        xs = np.empty(tile, np.int64)
        scr = span_scratch(tile)
        out = scr[0]
        ty0 = (k // ntx) * tile
        tx0 = (k % ntx) * tile
        for q in range(tile_start[k], tile_start[k + 1]):
            i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc, f = fetch_triangle(
                R, tile_tris[q], tx0, ty0, tile)
            if i0 > i1 or j0 > j1:
                continue
            px0 = i0 * SUBPIXEL + SUBPIXEL // 2
            zstep = zx * SUBPIXEL
            for j in range(j0, j1 + 1):
                py = j * SUBPIXEL + SUBPIXEL // 2
                e0 = A0 * px0 + B0 * py + C0
                e1 = A1 * px0 + B1 * py + C1
                e2 = A2 * px0 + B2 * py + C2
                zrow = zx * px0 + zy * py + zc
                n = 0
                for i in range(i0, i1 + 1):
                    if (e0 | e1 | e2) >= 0:
                        z = window_depth(zrow + (i - i0) * zstep)   # as the visibility pass
                        if z < depth[j, i]:
                            if depth_write:
                                depth[j, i] = z
                            fids[n] = f
                            xs[n] = i
                            n += 1
                    e0 += A0 * SUBPIXEL
                    e1 += A1 * SUBPIXEL
                    e2 += A2 * SUBPIXEL
                if n:
                    shade_span(n, fids, xs, j, vp, scr, S)
                    for q2 in range(n):
                        i = xs[q2]
                        a = out[q2, 3]
                        for c in range(3):
                            color[j, i, c] = a * out[q2, c] + (1.0 - a) * color[j, i, c]
                        color[j, i, 3] = a + (1.0 - a) * color[j, i, 3]
