"""Clipping in homogeneous clip space, before the perspective divide, and triangle setup.

A clip-space point (x, y, z, w) is inside the view volume when -w <= x, y, z <= w.  The
clipper (Sutherland-Hodgman, one plane at a time) cuts every triangle that crosses the
near or far plane, so geometry behind the eye never reaches the divide.  The side
planes use a guard band (|x| <= g_x * w): triangles that merely overhang the viewport
are not cut (their pixels are bounded by the viewport rectangle during scan
conversion), only those that reach GUARD_BAND_PX pixels beyond it, so fixed-point
window coordinates stay far inside int64.

Setup then divides, maps to window coordinates (GL: y up, pixel (i, j) covers
[i, i+1) x [j, j+1), its centre at (i + 0.5, j + 0.5)), snaps x and y to 1/256 pixel
(SUBPIXEL_BITS = 8, as llvmpipe does) for coverage, orders each triangle
counter-clockwise, and gives it its depth plane from the unsnapped coordinates.  The
divide and the snap are done once per vertex (``project_vertices``): a face that needs
no clipping is read from its vertices where it is binned and scanned
(``scan.fetch_triangle``), so nothing per face is stored but its code.
"""
import math

import numpy as np

from ..core import workspace as ws
from ..core.jit import inline_kernel, kernel, parallel_kernel, prange, sized
from .edges import (MANY_TILES, NO_TILE, SUBPIXEL, TILE, TILE_BITS, bbox, covers_small_box_f,
                    pixel_box_f)

GUARD_BAND_PX = 8192.0
MAX_POLY = 12           # a triangle clipped by 6 planes has at most 9 vertices


@kernel
def _plane_distance(k, x, y, z, w, gx, gy):
    """Signed distance-like value of a clip-space point to clip plane k (inside >= 0)."""
    if k == 0:
        return x + gx * w
    if k == 1:
        return gx * w - x
    if k == 2:
        return y + gy * w
    if k == 3:
        return gy * w - y
    if k == 4:
        return z + w          # near
    return w - z              # far


@inline_kernel
def _outcode(x, y, z, w, gx, gy):
    c = 0
    for k in range(6):
        if _plane_distance(k, x, y, z, w, gx, gy) < 0.0:
            c |= 1 << k
    return c


@kernel
def _clip_polygon(poly, n, tmp, gx, gy):
    """Clip the n-vertex polygon in poly (MAX_POLY, 4) against the 6 planes, in place.

    Returns the new vertex count (0 when nothing is left)."""
    for k in range(6):
        if n == 0:
            return 0
        m = 0
        for i in range(n):
            j = (i + 1) % n
            di = _plane_distance(k, poly[i, 0], poly[i, 1], poly[i, 2], poly[i, 3], gx, gy)
            dj = _plane_distance(k, poly[j, 0], poly[j, 1], poly[j, 2], poly[j, 3], gx, gy)
            if di >= 0.0:
                for c in range(4):
                    tmp[m, c] = poly[i, c]
                m += 1
            if (di >= 0.0) != (dj >= 0.0):
                # the edge crosses the plane: the intersection, computed from the inside
                # vertex so that both triangles sharing this edge get the same point
                if di >= 0.0:
                    t = di / (di - dj)
                    for c in range(4):
                        tmp[m, c] = poly[i, c] + t * (poly[j, c] - poly[i, c])
                else:
                    t = dj / (dj - di)
                    for c in range(4):
                        tmp[m, c] = poly[j, c] + t * (poly[i, c] - poly[j, c])
                m += 1
        for i in range(m):
            for c in range(4):
                poly[i, c] = tmp[i, c]
        n = m
    return n


@inline_kernel
def depth_plane(z0, z1, z2, f0x, f0y, f1x, f1y, f2x, f2y, x0, y0, x1, y1, x2, y2, area):
    """The depth plane z = zx x + zy y + zc of a counter-clockwise window triangle, in
    1/256-pixel units, from its unsnapped coordinates f (so that coplanar polygons get the
    same depths: glPolygonOffset decals, multi-pass); from the snapped ones x, y (area:
    their doubled area, > 0) when it was degenerate before snapping.  -> (zx, zy, zc)"""
    fa = (f1x - f0x) * (f2y - f0y) - (f1y - f0y) * (f2x - f0x)
    if fa == 0.0:
        f0x, f0y, f1x, f1y, f2x, f2y = float(x0), float(y0), float(x1), float(y1), float(x2), float(y2)
        fa = float(area)
    zx = ((z1 - z0) * (f2y - f0y) - (z2 - z0) * (f1y - f0y)) / fa
    zy = ((z2 - z0) * (f1x - f0x) - (z1 - z0) * (f2x - f0x)) / fa
    return zx, zy, z0 - zx * f0x - zy * f0y


@kernel
def snap(c):
    """A window coordinate in 1/256 pixel, rounded to the fixed-point grid (int64)."""
    return np.int64(math.floor(c + 0.5))


@kernel
def _window(x, y, z, w, vp, depth_range):
    """Divide and viewport-transform: -> (x, y, z) window coordinates, x and y unsnapped
    in 1/256 pixel."""
    xn, yn, zn = x / w, y / w, z / w
    xw = (vp[0] + (xn + 1.0) * 0.5 * vp[2]) * SUBPIXEL
    yw = (vp[1] + (yn + 1.0) * 0.5 * vp[3]) * SUBPIXEL
    zw = depth_range[0] + (zn + 1.0) * 0.5 * (depth_range[1] - depth_range[0])
    return xw, yw, zw


@kernel
def _to_window(x, y, z, w, vp, depth_range):
    """Divide, viewport-transform, snap: -> (x_fixed, y_fixed, z_window, x, y) with x, y the
    unsnapped window coordinates in the same 1/256-pixel units."""
    xw, yw, zw = _window(x, y, z, w, vp, depth_range)
    return snap(xw), snap(yw), zw, xw, yw


ORIGIN = 1 << 6          # vertex code of the clip-space origin (0, 0, 0, 0): inside every
                         # plane, but it has no window position (no plane excludes it)
N_CHUNKS = 64            # faces are walked in this many fixed chunks of consecutive faces,
                         # so per-chunk results do not depend on the number of threads
SUB_SLOTS = MAX_POLY - 2  # sub-triangles a clipped face may become (a fan of MAX_POLY)


@parallel_kernel
def project_vertices(clip, vp, depth_range, gx, gy, vcode, wxy, win):
    """The per-vertex half of setup: each vertex is divided and mapped once, however many
    faces share it.

    clip: (V, 4) float64.  vcode: (V,) int8 out, bit k set when the vertex is outside clip
    plane k (ORIGIN for the clip-space origin); for vcode == 0: wxy[v] (2,) int32 the
    window x, y in 1/256 pixel snapped (what coverage and binning read: 8 bytes per
    vertex) and win[v] = (x, y, z, 0) float64 the unsnapped window coordinates (what the
    depth plane is made of: one 32-byte row); rows of other vertices are left unwritten.
    """
    for v in prange(clip.shape[0]):
        x, y, z, w = clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3]
        c = _outcode(x, y, z, w, gx, gy)
        if c == 0 and w <= 0.0:
            c = ORIGIN
        vcode[v] = c
        if c == 0:
            xw, yw, zw = _window(x, y, z, w, vp, depth_range)
            wxy[v, 0], wxy[v, 1] = snap(xw), snap(yw)
            win[v, 0], win[v, 1], win[v, 2], win[v, 3] = xw, yw, zw, 0.0


@inline_kernel
def chunk_range(c, K):
    """Faces [start, stop) of chunk c of K faces."""
    size = (K + N_CHUNKS - 1) // N_CHUNKS
    return min(K, c * size), min(K, (c + 1) * size)


@inline_kernel
def _code(vcode, faces, f):
    """0 = inside the guard band, 1 = needs clipping, 2 = outside."""
    a, b, d = vcode[faces[f, 0]], vcode[faces[f, 1]], vcode[faces[f, 2]]
    if (a | b | d) == 0:
        return 0
    if (a & b & d) != 0 and (a | b | d) & ORIGIN == 0:
        return 2
    return 1


@parallel_kernel
def _classify(vcode, faces, keep, codes, partial):
    """codes[f]: 0 = inside the guard band, 1 = needs clipping, 2 = outside or not kept;
    partial (N_CHUNKS + 1,): the number of faces that need clipping before each chunk
    (``_prefix_counts``)."""
    K = faces.shape[0]
    for c in prange(N_CHUNKS):
        n = 0
        start, stop = chunk_range(c, K)
        for f in range(start, stop):
            code = _code(vcode, faces, f) if keep[f] else 2
            codes[f] = code
            n += code == 1
        partial[c + 1] = n
    _prefix_counts(partial)


@inline_kernel
def _prefix_counts(partial):
    """partial (N_CHUNKS + 1,), each chunk's count in partial[c + 1] -> the counts before
    each chunk (partial[0] = 0): the prefix sum in the kernel that counted, not a NumPy
    call after it (two calls' set-up cost more than a small draw's classification)."""
    partial[0] = 0
    for c in range(N_CHUNKS):
        partial[c + 1] += partial[c]


@inline_kernel
def det_validity(a, b, c, d, e, g, h, k, m):
    """det of [[a, b, c], [d, e, g], [h, k, m]], and whether it is not 0 relative to the
    matrix's scale (the inverse, which shading interpolates with, exists)."""
    det = a * (e * m - g * k) - b * (d * m - g * h) + c * (d * k - e * h)
    scale = (abs(a) + abs(b) + abs(c)) * (abs(d) + abs(e) + abs(g)) * (abs(h) + abs(k) + abs(m))
    return det, det != 0.0 and abs(det) > 1e-14 * scale


@inline_kernel
def facing(clip, faces, f, mirrored):
    """(front, valid) of face f: the sign of det M, M = the clip-space X, Y, W rows of
    its vertices (the window-space winding where all w > 0, and defined for every face),
    flipped where mirrored[f]; valid: ``det_validity``."""
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    det, valid = det_validity(clip[i0, 0], clip[i1, 0], clip[i2, 0],
                              clip[i0, 1], clip[i1, 1], clip[i2, 1],
                              clip[i0, 3], clip[i1, 3], clip[i2, 3])
    return (det > 0.0) != mirrored[f], valid


BLOCK = 256             # faces decided together by ``_decide_block`` (its SoA stays in L1)
B_X0, B_Y0, B_X1, B_Y1, B_X2, B_Y2, B_MIRRORED, B_SLOW = range(8)   # rows of its input
B_KEEP, B_FRONT, B_TILE, B_ONE_TILE = range(4)                      # rows of its output


@kernel
def _decide_block(m, inp, out, cull, r0, r1, r2, r3, ntx):
    """What setup decides for m faces inside the guard band from their snapped window
    vertices: inp (8, BLOCK) float64 rows B_X0 .. B_MIRRORED (the snapped integers);
    out (4, BLOCK) int32 rows B_KEEP (drawn: it can cover a pixel centre of rect = (r0,
    r1, r2, r3) and is front-facing if cull), B_FRONT, B_TILE (its first tile) and
    B_ONE_TILE (its box lies in that one tile); B_TILE is meaningful only where B_KEEP.

    One face's decision is a few hundred operations and the faces are independent: over
    structure-of-arrays rows indexed from 0, with selects for every choice, the compiler
    vectorises the loop (measured: 3x faster than one face at a time).  The tests are
    those of ``edges`` (the snapped area, ``pixel_box``, ``covers_small_box``) in their
    float64 form, the same integers (``edges.pixel_box_f``): in int64, whose products
    and shifts AVX2 has no vector instructions for, the block took twice as long (7.1
    against 3.4 us for 256 faces, measured on an AMD EPYC)."""
    X0, Y0, X1, Y1 = inp[B_X0], inp[B_Y0], inp[B_X1], inp[B_Y1]
    X2, Y2, MIR = inp[B_X2], inp[B_Y2], inp[B_MIRRORED]
    KEEP, FRONT, TILE_, ONE = out[B_KEEP], out[B_FRONT], out[B_TILE], out[B_ONE_TILE]
    f0, f1, f2, f3 = np.float64(r0), np.float64(r1), np.float64(r2), np.float64(r3)
    inv_tile = 1.0 / TILE
    for k in range(m):
        x0, y0, x1, y1, x2, y2 = X0[k], Y0[k], X1[k], Y1[k], X2[k], Y2[k]
        area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
        i0, j0, i1, j1 = pixel_box_f(x0, y0, x1, y1, x2, y2, f0, f1, f2, f3)
        fr = (area > 0.0) != (MIR[k] != 0.0)
        small = (i1 - i0 <= 1.0) & (j1 - j0 <= 1.0)
        covered = covers_small_box_f(x0, y0, x1, y1, x2, y2, 1.0 if area < 0.0 else 0.0,
                                     i0, j0, i1 > i0, j1 > j0)
        drop = ((area == 0.0) | (i0 > i1) | (j0 > j1) | (cull & (not fr))
                | (small & (not covered)))
        tx0, ty0 = np.floor(i0 * inv_tile), np.floor(j0 * inv_tile)
        tx1, ty1 = np.floor(i1 * inv_tile), np.floor(j1 * inv_tile)
        KEEP[k] = 0 if drop else 1
        FRONT[k] = 1 if fr else 0
        # (through int32, which AVX2 converts float64 to: a kept face's tile is a small
        # integer; a dropped one's, read by nothing, may be anything)
        TILE_[k] = np.int32(ty0 * ntx + tx0)
        ONE[k] = 1 if (tx0 == tx1) & (ty0 == ty1) else 0


@kernel
def _store_block(m, b0, out, front, ok, codes, ftile):
    """``_decide_block``'s decisions for faces b0 .. b0 + m - 1, into the per-face arrays
    (views from b0: a loop that vectorises; the slow faces' entries are written again
    after): ftile is the face's one tile, NO_TILE (dropped) or MANY_TILES."""
    KEEP, FRONT, TILE_, ONE = out[B_KEEP], out[B_FRONT], out[B_TILE], out[B_ONE_TILE]
    fr, okv, cv, tv = front[b0:b0 + m], ok[b0:b0 + m], codes[b0:b0 + m], ftile[b0:b0 + m]
    for k in range(m):
        keep = KEEP[k]
        counted = ONE[k] * keep
        fr[k] = FRONT[k] != 0
        okv[k] = keep != 0
        cv[k] = 2 - 2 * keep
        tv[k] = TILE_[k] * counted + (1 - counted) * (NO_TILE - keep)


@parallel_kernel
def _classify_facing(vcode, wxy, clip, faces, mirrored, exclude, cull, rect, codes, partial,
                     front, ok, ntx, counts, ftile):
    """``_classify`` deciding what is drawn itself: a face is kept when it can cover a
    pixel of rect, is front-facing if cull, and is not exclude[f] (exclude empty: none).

    A face inside the guard band is decided from its snapped window vertices alone (no
    clip-space read: the faces dropped here are most of a dense mesh's, and reading their
    vertices' clip coordinates out of order costs more than all the rest): it is kept
    when its snapped area is not 0, a pixel centre is inside it where its box is at most
    2 x 2 pixels,
    and it faces the viewer by the sign of that area (as llvmpipe decides, from the
    fixed-point vertices); ok is then True and validity (``facing``) is left to the
    faces that turn out visible (``raster.pipeline.draw`` checks them).  Faces that need
    clipping and the excluded ones get ``facing``.  front, ok (K,) bool out; ok is
    False for the faces dropped.

    The faces kept inside the guard band are also counted for binning here, where their
    box is at hand: counts (N_CHUNKS, ntx * nty) int64 += per chunk and tile; ftile (K,)
    int32 <- the one tile of a face, or NO_TILE, or MANY_TILES (several, or clipped).
    """
    K = faces.shape[0]
    any_excluded = exclude.shape[0] > 0
    r0, r1, r2, r3 = rect[0], rect[1], rect[2], rect[3]
    for c in prange(N_CHUNKS):
        start, stop = chunk_range(c, K)
        if start >= stop:
            # (a draw of fewer faces than chunks: no scratch for the empty ones)
            partial[c + 1] = 0
            continue
        inp = np.empty((8, BLOCK), np.float64)
        out = np.empty((4, BLOCK), np.int32)
        n = 0
        for b0 in range(start, stop, BLOCK):
            m = min(BLOCK, stop - b0)
            # gather the block's vertices (unsigned indices: no negative-index checks);
            # faces that need clipping, lie outside or are excluded are marked slow
            for k in range(m):
                f = b0 + k
                a, b, d = np.uint64(faces[f, 0]), np.uint64(faces[f, 1]), np.uint64(faces[f, 2])
                inp[B_X0, k], inp[B_Y0, k] = wxy[a, 0], wxy[a, 1]
                inp[B_X1, k], inp[B_Y1, k] = wxy[b, 0], wxy[b, 1]
                inp[B_X2, k], inp[B_Y2, k] = wxy[d, 0], wxy[d, 1]
                inp[B_MIRRORED, k] = mirrored[f]
                inp[B_SLOW, k] = 1.0 if ((vcode[a] | vcode[b] | vcode[d]) != 0
                                         or (any_excluded and exclude[f])) else 0.0
            _decide_block(m, inp, out, cull, r0, r1, r2, r3, ntx)
            _store_block(m, b0, out, front, ok, codes, ftile)
            for k in range(m):
                f = b0 + k
                if inp[B_SLOW, k] == 0:
                    # its tile counted for binning (arithmetic: which faces are kept is
                    # not predictable)
                    keep = out[B_KEEP, k]
                    counted = out[B_ONE_TILE, k] * keep
                    counts[c, out[B_TILE, k] * counted] += counted
                    if keep - counted != 0:
                        _count_box_tiles(inp, k, rect, ntx, counts, c)
                    continue
                ftile[f] = NO_TILE
                excluded = any_excluded and exclude[f]
                code = 2 if excluded else _code(vcode, faces, f)
                if code == 2 and not excluded:
                    front[f] = True
                    ok[f] = False
                    codes[f] = 2
                    continue
                fr, valid = facing(clip, faces, f, mirrored)
                front[f] = fr
                ok[f] = valid
                if excluded or not valid or (cull and not fr):
                    code = 2
                codes[f] = code
                if code == 1:
                    n += 1
                    ftile[f] = MANY_TILES
        partial[c + 1] = n
    _prefix_counts(partial)


@kernel
def _count_box_tiles(inp, k, rect, ntx, counts, c):
    """Count face k of the block (``_decide_block``'s input) in every tile its box meets
    (the few kept faces whose box crosses a tile border)."""
    i0, j0, i1, j1 = bbox(np.int64(inp[B_X0, k]), np.int64(inp[B_Y0, k]), np.int64(inp[B_X1, k]),
                          np.int64(inp[B_Y1, k]), np.int64(inp[B_X2, k]), np.int64(inp[B_Y2, k]),
                          rect)
    for ty in range(j0 >> TILE_BITS, (j1 >> TILE_BITS) + 1):
        for tx in range(i0 >> TILE_BITS, (i1 >> TILE_BITS) + 1):
            counts[c, ty * ntx + tx] += 1


@parallel_kernel
def _setup_clipped(clip, faces, todo, vp, depth_range, gx, gy, sx, sy, zp, sface):
    """Clip, divide and snap the faces todo (P,) into slots SUB_SLOTS * p ... of the
    sub-triangle table (unused slots get sface = -1; sface holds the face position)."""
    for p in prange(todo.shape[0]):
        poly = np.empty((MAX_POLY, 4))
        tmp = np.empty((MAX_POLY, 4))
        f = todo[p]
        for k in range(3):
            v = faces[f, k]
            for c in range(4):
                poly[k, c] = clip[v, c]
        n = _clip_polygon(poly, 3, tmp, gx, gy)
        # after clipping every vertex has w > 0, except a vertex exactly at the clip-space
        # origin, which no plane excludes: the face is then degenerate
        for k in range(n):
            if poly[k, 3] <= 0.0:
                n = 0
        t = p * SUB_SLOTS
        if n >= 3:
            x0, y0, z0, f0x, f0y = _to_window(poly[0, 0], poly[0, 1], poly[0, 2], poly[0, 3], vp,
                                              depth_range)
            x1, y1, z1, f1x, f1y = _to_window(poly[1, 0], poly[1, 1], poly[1, 2], poly[1, 3], vp,
                                              depth_range)
            for k in range(2, n):          # the clipped polygon is convex: a fan
                x2, y2, z2, f2x, f2y = _to_window(poly[k, 0], poly[k, 1], poly[k, 2], poly[k, 3],
                                                  vp, depth_range)
                area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
                if area != 0:
                    a1, b1, c1, g1, h1 = x1, y1, z1, f1x, f1y
                    a2, b2, c2, g2, h2 = x2, y2, z2, f2x, f2y
                    if area < 0:           # counter-clockwise
                        a1, b1, c1, g1, h1, a2, b2, c2, g2, h2 = a2, b2, c2, g2, h2, a1, b1, c1, g1, h1
                    sx[t, 0], sx[t, 1], sx[t, 2] = x0, a1, a2
                    sy[t, 0], sy[t, 1], sy[t, 2] = y0, b1, b2
                    zp[t, 0], zp[t, 1], zp[t, 2] = depth_plane(z0, c1, c2, f0x, f0y, g1, h1, g2, h2,
                                                               x0, y0, a1, b1, a2, b2, abs(area))
                    sface[t] = f
                    t += 1
                x1, y1, z1, f1x, f1y = x2, y2, z2, f2x, f2y
        for u in range(t, (p + 1) * SUB_SLOTS):
            sface[u] = -1


def prepare_triangles(clip, faces, keep, vp, depth_range, gx, gy, rect, fid=None, facing_out=None):
    """Clipping and the per-vertex part of setup for one draw.  Returns the triangle
    source R that binning and scan conversion read (``scan.fetch_triangle``):

    R = (faces, fid, codes, partial, wxy, win, sx, sy, zp, sface, rect, counts, ftile)

    A face inside the guard band (codes 0) is read straight from its vertices' window
    coordinates wxy, win (``project_vertices``): no per-face table is written.  A face that
    needs clipping (codes 1; few) is cut into sub-triangles stored in sx, sy (S, 3) int64
    (counter-clockwise, 1/256 pixel), zp (S, 3) depth planes and sface (S,) (its face
    position, -1 for an unused slot), SUB_SLOTS slots per clipped face in face order.
    partial (N_CHUNKS + 1,) int64: clipped faces before each chunk.  fid (K,) int32: the
    id written for the face at each position (None: the position itself).
    clip: (V, 4) float64; faces: (K, 3) int32; keep: (K,) bool; rect: (4,) int64 pixel
    rectangle that may be written (x0, y0, x1, y1), x1/y1 exclusive.
    facing_out: None, or (mirrored (K,) bool, exclude (K,) bool or empty, cull, front,
    ok, ntx, nty) to decide what is kept here rather than from keep (then None): a face
    that can cover a pixel, front-facing if cull, not excluded (``_classify_facing``,
    which writes front and ok, and counts the faces kept per TILE tile for binning:
    counts, ftile; both empty without facing_out).
    """
    V, K = len(clip), len(faces)
    vcode = ws.empty("setup.vcode", V, np.int8)
    wxy = ws.empty("setup.wxy", (V, 2), np.int32)
    win = ws.empty("setup.win", (V, 4))        # rows of 32 bytes from a 64-byte boundary
    sized(project_vertices, V)(clip, vp, depth_range, gx, gy, vcode, wxy, win)
    codes = ws.empty("setup.codes", K, np.int8)
    partial = np.empty(N_CHUNKS + 1, np.int64)
    if facing_out is None:
        sized(_classify, K)(vcode, faces, keep, codes, partial)
        tile_counts, ftile = np.zeros((0, 0), np.int64), np.zeros(0, np.int32)
    else:
        mirrored, exclude, cull, front, ok, ntx, nty = facing_out
        tile_counts = np.zeros((N_CHUNKS, ntx * nty), np.int64)
        ftile = ws.empty("setup.ftile", K, np.int32)
        sized(_classify_facing, K)(vcode, wxy, clip, faces, mirrored, exclude, bool(cull),
                                   np.ascontiguousarray(rect, dtype=np.int64), codes, partial,
                                   front, ok, ntx, tile_counts, ftile)
    P = int(partial[-1])
    sx = np.empty((P * SUB_SLOTS, 3), np.int64)
    sy = np.empty((P * SUB_SLOTS, 3), np.int64)
    zp = np.empty((P * SUB_SLOTS, 3))
    sface = np.empty(P * SUB_SLOTS, np.int32)
    if P:
        todo = np.nonzero(codes == 1)[0].astype(np.int64)
        sized(_setup_clipped, P)(clip, faces, todo, vp, depth_range, gx, gy, sx, sy, zp, sface)
    fid = np.zeros(0, np.int32) if fid is None else np.ascontiguousarray(fid, dtype=np.int32)
    return (faces, fid, codes, partial, wxy, win, sx, sy, zp, sface,
            np.ascontiguousarray(rect, dtype=np.int64), tile_counts, ftile)

