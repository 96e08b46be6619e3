"""Scan conversion: binning into screen tiles and edge-function rasterization.

Coverage rule (OpenGL's point sampling, llvmpipe's tie-break): a pixel is covered when
its centre (i + 0.5, j + 0.5) is inside the triangle; a centre exactly on an edge is
covered when that edge is a *left* edge or a *bottom* edge (GL window y up) and not when
it is a right or top edge.  Edge functions are evaluated exactly in integers on the
1/256-pixel grid, so two triangles sharing an edge cover each pixel along it exactly
once: no double hits (which would break blending) and no gaps.

For a counter-clockwise triangle the edge a -> b has E(p) = (xb - xa)(py - ya) -
(yb - ya)(px - xa) >= 0 inside.  The edge is left when it goes down (dy < 0) and bottom
when it is horizontal going right (dy == 0, dx > 0): those include E == 0, the others
need E >= 1.

Work is split over TILE x TILE screen tiles; each tile is owned by one thread, which
walks the tile's triangles in submission order: the result does not depend on the
number of threads.
"""
import numpy as np

from ..core.jit import kernel, parallel_kernel, prange
from .clip import SUBPIXEL, SUBPIXEL_BITS

TILE = 64


@kernel
def edge_bias(xa, ya, xb, yb):
    """0 if the edge a -> b owns the pixel centres on it (left or bottom edge), else 1."""
    dy = yb - ya
    if dy < 0 or (dy == 0 and xb - xa > 0):
        return 0
    return 1


BIN_CHUNKS = 64      # fixed, so the lists do not depend on the number of threads


@parallel_kernel
def _bin_count(sx, sy, sface, T, rect, tile, ntx, bb, counts):
    """Bounding boxes, and per chunk of triangles the number of triangles per tile."""
    half = SUBPIXEL // 2
    size = (T + BIN_CHUNKS - 1) // BIN_CHUNKS
    for c in prange(BIN_CHUNKS):
        for t in range(c * size, min(T, (c + 1) * size)):
            if sface[t] < 0:             # an unused setup slot
                bb[t, 0], bb[t, 1], bb[t, 2], bb[t, 3] = 0, 0, -1, -1
                continue
            # pixels whose centre can be inside: centre = i*256 + 128 within [min, max]
            xmin = min(sx[t, 0], sx[t, 1], sx[t, 2])
            xmax = max(sx[t, 0], sx[t, 1], sx[t, 2])
            ymin = min(sy[t, 0], sy[t, 1], sy[t, 2])
            ymax = max(sy[t, 0], sy[t, 1], sy[t, 2])
            i0 = max((xmin - half + SUBPIXEL - 1) >> SUBPIXEL_BITS, rect[0])
            i1 = min((xmax - half) >> SUBPIXEL_BITS, rect[2] - 1)
            j0 = max((ymin - half + SUBPIXEL - 1) >> SUBPIXEL_BITS, rect[1])
            j1 = min((ymax - half) >> SUBPIXEL_BITS, rect[3] - 1)
            bb[t, 0], bb[t, 1], bb[t, 2], bb[t, 3] = i0, j0, i1, j1
            if i0 > i1 or j0 > j1:
                continue
            for ty in range(j0 // tile, j1 // tile + 1):
                for tx in range(i0 // tile, i1 // tile + 1):
                    counts[c, ty * ntx + tx] += 1


@parallel_kernel
def _bin_fill(T, tile, ntx, bb, fill, tris):
    size = (T + BIN_CHUNKS - 1) // BIN_CHUNKS
    for c in prange(BIN_CHUNKS):
        for t in range(c * size, min(T, (c + 1) * size)):
            i0, j0, i1, j1 = bb[t, 0], bb[t, 1], bb[t, 2], bb[t, 3]
            if i0 > i1 or j0 > j1:
                continue
            for ty in range(j0 // tile, j1 // tile + 1):
                for tx in range(i0 // tile, i1 // tile + 1):
                    k = ty * ntx + tx
                    tris[fill[c, k]] = t
                    fill[c, k] += 1


def bin_triangles(sx, sy, sface, T, rect, tile, ntx, nty):
    """Lists of sub-triangles per tile, in submission order.

    rect: (4,) int64 (x0, y0, x1, y1) pixel rectangle that may be written (viewport and
    scissor), x1/y1 exclusive.  Slots with sface < 0 are skipped.  Returns (tile_start
    (ntx*nty + 1,) int64, tile_tris (N,) int32, bb (T, 4) int64 pixel bounding boxes).

    Parallel in a fixed number of chunks of consecutive triangles: each chunk counts its
    triangles per tile, a prefix sum gives every (chunk, tile) its place, and each chunk
    writes its own triangles there in order, so each tile's list is in submission order.
    """
    n_tiles = ntx * nty
    bb = np.empty((T, 4), np.int64)
    counts = np.zeros((BIN_CHUNKS, n_tiles), np.int64)
    _bin_count(sx, sy, sface, T, rect, tile, ntx, bb, counts)
    per_tile = counts.sum(axis=0)
    tile_start = np.zeros(n_tiles + 1, np.int64)
    np.cumsum(per_tile, out=tile_start[1:])
    # (chunk, tile) -> first slot: the tile's start plus what earlier chunks put there
    fill = np.cumsum(counts, axis=0) - counts + tile_start[:-1][None, :]
    tris = np.empty(tile_start[-1], np.int32)
    _bin_fill(T, tile, ntx, bb, np.ascontiguousarray(fill), tris)
    return tile_start, tris, bb


@kernel
def _edges(sx, sy, t):
    """Edge coefficients E_k = A_k * x + B_k * y + C_k (k: edge opposite vertex k), with
    the fill-rule bias folded into C_k: a sample is covered when all three are >= 0."""
    x0, x1, x2 = sx[t, 0], sx[t, 1], sx[t, 2]
    y0, y1, y2 = sy[t, 0], sy[t, 1], sy[t, 2]
    A0, B0 = -(y2 - y1), x2 - x1
    A1, B1 = -(y0 - y2), x0 - x2
    A2, B2 = -(y1 - y0), x1 - x0
    C0 = -(A0 * x1 + B0 * y1) - edge_bias(x1, y1, x2, y2)
    C1 = -(A1 * x2 + B1 * y2) - edge_bias(x2, y2, x0, y0)
    C2 = -(A2 * x0 + B2 * y0) - edge_bias(x0, y0, x1, y1)
    return A0, B0, C0, A1, B1, C1, A2, B2, C2


@kernel
def tile_span(bb, t, tx0, ty0, tile):
    """The pixels (i0..i1, j0..j1) of triangle t's bounding box inside the tile whose
    lower-left pixel is (tx0, ty0); empty when i0 > i1 or j0 > j1."""
    return (max(bb[t, 0], tx0), min(bb[t, 2], tx0 + tile - 1),
            max(bb[t, 1], ty0), min(bb[t, 3], ty0 + tile - 1))


@kernel
def _tri_setup(sx, sy, zp, t):
    """Edge coefficients (``_edges``) and the depth plane z = zx * x + zy * y + zc in the
    same fixed-point units (computed at setup, ``clip._emit``)."""
    A0, B0, C0, A1, B1, C1, A2, B2, C2 = _edges(sx, sy, t)
    return A0, B0, C0, A1, B1, C1, A2, B2, C2, zp[t, 0], zp[t, 1], zp[t, 2]


@parallel_kernel
def raster_visibility(sx, sy, zp, sface, tile_start, tile_tris, bb, tile, ntx, nty,
                      depth, ids):
    """The visibility pass: nearest sub-triangle per pixel (depth test LESS, depth written).

    depth: (H, W) float32 window depth, cleared by the caller; ids: (H, W) int32 face
    index (-1 = nothing), rows bottom first (GL window y).
    """
    for k in prange(ntx * nty):
        ty0 = (k // ntx) * tile
        tx0 = (k % ntx) * tile
        for q in range(tile_start[k], tile_start[k + 1]):
            t = tile_tris[q]
            i0, i1, j0, j1 = tile_span(bb, t, tx0, ty0, tile)
            if i0 > i1 or j0 > j1:
                continue
            A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc = _tri_setup(sx, sy, zp, t)
            f = sface[t]
            px0 = i0 * SUBPIXEL + SUBPIXEL // 2
            step0, step1, step2 = A0 * SUBPIXEL, A1 * SUBPIXEL, A2 * SUBPIXEL
            for j in range(j0, j1 + 1):
                py = j * SUBPIXEL + SUBPIXEL // 2
                e0 = A0 * px0 + B0 * py + C0
                e1 = A1 * px0 + B1 * py + C1
                e2 = A2 * px0 + B2 * py + C2
                zrow = zx * px0 + zy * py + zc
                zstep = zx * SUBPIXEL
                for i in range(i0, i1 + 1):
                    if (e0 | e1 | e2) >= 0:
                        z = np.float32(zrow + (i - i0) * zstep)
                        if z < depth[j, i]:
                            depth[j, i] = z
                            ids[j, i] = f
                    e0 += step0
                    e1 += step1
                    e2 += step2


@parallel_kernel
def _count_coverage(sx, sy, tile_start, tile_tris, bb, tile, ntx, nty, counts):
    for k in prange(ntx * nty):
        ty0 = (k // ntx) * tile
        tx0 = (k % ntx) * tile
        for q in range(tile_start[k], tile_start[k + 1]):
            t = tile_tris[q]
            i0, i1, j0, j1 = tile_span(bb, t, tx0, ty0, tile)
            if i0 > i1 or j0 > j1:
                continue
            A0, B0, C0, A1, B1, C1, A2, B2, C2 = _edges(sx, sy, t)
            for j in range(j0, j1 + 1):
                py = j * SUBPIXEL + SUBPIXEL // 2
                for i in range(i0, i1 + 1):
                    px = i * SUBPIXEL + SUBPIXEL // 2
                    if (A0 * px + B0 * py + C0) >= 0 and (A1 * px + B1 * py + C1) >= 0 \
                            and (A2 * px + B2 * py + C2) >= 0:
                        counts[j, i] += 1


def coverage(triangles, width, height):
    """How many triangles cover each pixel centre (no depth test, no clipping).

    triangles: (T, 3, 2) window coordinates in pixels (GL: y up, row 0 at the bottom);
    snapped to 1/256 pixel like every rasterized vertex.  Returns (height, width) int32,
    row 0 = window row 0.  For teaching and for testing the fill rule.
    """
    tri = np.asarray(triangles, dtype=np.float64).reshape(-1, 3, 2)
    if not np.all(np.isfinite(tri)):
        raise ValueError("triangle coordinates must be finite")
    sx = np.floor(tri[:, :, 0] * SUBPIXEL + 0.5).astype(np.int64)
    sy = np.floor(tri[:, :, 1] * SUBPIXEL + 0.5).astype(np.int64)
    area = (sx[:, 1] - sx[:, 0]) * (sy[:, 2] - sy[:, 0]) - (sy[:, 1] - sy[:, 0]) * (sx[:, 2] - sx[:, 0])
    cw = area < 0
    sx[cw, 1], sx[cw, 2] = sx[cw, 2].copy(), sx[cw, 1].copy()
    sy[cw, 1], sy[cw, 2] = sy[cw, 2].copy(), sy[cw, 1].copy()
    keep = area != 0
    sx, sy = np.ascontiguousarray(sx[keep]), np.ascontiguousarray(sy[keep])
    ntx = (width + TILE - 1) // TILE
    nty = (height + TILE - 1) // TILE
    rect = np.array([0, 0, width, height], np.int64)
    tile_start, tile_tris, bb = bin_triangles(sx, sy, np.zeros(len(sx), np.int32), len(sx), rect, TILE, ntx, nty)
    counts = np.zeros((height, width), np.int32)
    _count_coverage(sx, sy, tile_start, tile_tris, bb, TILE, ntx, nty, counts)
    return counts
