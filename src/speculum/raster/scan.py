"""Scan conversion: binning into screen tiles and edge-function rasterization.

Coverage is decided by the edge functions of ``edges`` (exact integers on the 1/256-pixel
grid, OpenGL's point sampling with llvmpipe's tie-break), so triangles sharing an edge
cover each pixel along it exactly once: no double hits (which would break blending) and
no gaps.

Work is split over TILE x TILE screen tiles; each tile is owned by one thread, which
walks the tile's triangles in submission order (or one winding first, with ties broken
as submission order breaks them: ``visibility_records``): the result does not depend on
the number of threads.
"""
import numpy as np

from ..core import workspace as ws
from ..core.jit import dealt, inline_kernel, kernel, parallel_kernel, prange, sized
from .clip import N_CHUNKS, SUB_SLOTS, chunk_range, depth_plane
from .edges import (MANY_TILES, NO_TILE, SUBPIXEL, TILE, bbox, column_tile, covers_small_box,
                    edge_functions)

WIDE = 16      # boxes at least this wide are first classified against the tile, and
# their rows that an edge crosses are depth-tested over the covered interval alone
# (``_interval_row``)
# rows of a large face (one that ``_lane_rows`` does not take) of at least this many
# pixels, and narrower than WIDE, are tested with branch-free selects (a loop that
# vectorises), shorter ones (a corner of the face in the tile) with branches, cheaper
# to enter
SELECT_MIN = 8
# rows of LANES_MIN to LANES pixels of a face whose own box is under SMALL_EXTENT pixels
# each way take one fixed LANES-wide step in int32 (``_lane_rows``), rows of up to
# 2 LANES two.  Measured on one
# thread over the captured triangles of a frame, the same depths and ids: the
# 20k-triangle GL sphere's scan 2.8 -> 1.65 ms at 512x512, 7.6 -> 5.7 ms at 1080p; in
# the frame's kernels (two threads, in the same process as the code before), the
# sphere's raster_gl_opaque 0.85-0.89x, the bunny's 1080p raster_visibility 0.69-0.71x
# (its rows of 3-6 pixels), the bunny's 512x512 and the dragon's 512x512 unchanged, the
# dragon's 1080p 1.05-1.06x (faces of 2-3 rows of 3 pixels: the step costs a little more).
# _lane_rows is a call, not inlined: inlined, the scan of the faces around it compiled
# 1.7x slower for the dragon, whose faces almost all take the 2 x 2 path.  Rows of 1-2
# pixels stay on the loop with branches, cheaper for them.  Rows of LANES + 1 to
# 2 LANES pixels take two such steps, the second from the box's column LANES (a call
# each, both with the edge functions and depths from the box's first column): the GL
# sphere's 1080p faces, boxes of about 20 x 12 pixels, took 85 ns a row in the select
# loop below, whose vector body covers 16 of the 20 pixels and leaves the rest to its
# scalar remainder.  (Replaying the frame's records through ``visibility_records`` on
# one thread, those faces took 10.8 -> 5.8 ms and all 13.6 -> 8.8 ms, but that replay
# ran the scan's own compiled copies, which were then scalar code: see
# ``store_nearest``.  In ``raster_gl_opaque``, which ran vectorised copies, each
# version loaded from the cache in its own process: 18.4-19.2 -> 16.2-19.3 ms on one
# thread.)
LANES = 16
LANES_MIN = 3
SMALL_EXTENT = 64
# the tile buffers' length: a LANES step from any pixel of the tile stays inside
TILE_BUFFER = TILE * TILE + LANES
# A record (``bin_triangles``) is a row of RECORD int32: the counter-clockwise snapped
# vertices x0, y0, x1, y1, x2, y2, the face id (column FACE_ID), and (column CLOCKWISE) 1
# when the face was clockwise in the window: a closed mesh's faces seen from outside
# have one winding and its faces behind them the other, and ``visibility_records``
# draws a tile's faces of the farther winding last, skipping those already hidden
FACE_ID, CLOCKWISE, RECORD = 6, 7, 8
# the blocks of a tile whose farthest depth that test reads: HIZ x HIZ pixels; the
# records whose windings and depths choose the order: at most SAMPLE of a tile's,
# spread evenly over them
HIZ = 8
SAMPLE = 64


@inline_kernel
def _direct(R, f):
    """Snapped window coordinates of face position f (read from its vertices) and their
    doubled signed area."""
    faces, wxy = R[0], R[4]
    a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
    x0, y0 = np.int64(wxy[a, 0]), np.int64(wxy[a, 1])
    x1, y1 = np.int64(wxy[b, 0]), np.int64(wxy[b, 1])
    x2, y2 = np.int64(wxy[c, 0]), np.int64(wxy[c, 1])
    return x0, y0, x1, y1, x2, y2, (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)


@inline_kernel
def _clipped_bbox(R, s):
    """The bounding box (i0, j0, i1, j1) of slot s of the clipped table (empty, i0 > i1,
    for an unused slot)."""
    sx, sy, sface, rect = R[6], R[7], R[9], R[10]
    if sface[s] < 0:
        return 0, 0, -1, -1
    return bbox(sx[s, 0], sy[s, 0], sx[s, 1], sy[s, 1], sx[s, 2], sy[s, 2], rect)


@inline_kernel
def _direct_plane(R, f, x1, y1, x2, y2, area):
    """Face position f (area: its snapped doubled signed area, != 0) made counter-clockwise
    and its depth plane: -> (x1, y1, x2, y2, zx, zy, zc), vertices 1 and 2 swapped when it
    was clockwise."""
    faces, wxy, win = R[0], R[4], R[5]
    a, b, c = np.uint64(faces[f, 0]), np.uint64(faces[f, 1]), np.uint64(faces[f, 2])
    # the swap by selects: a dense mesh's windings are as unpredictable as coin flips
    cw = area < 0
    b, c = (c if cw else b), (b if cw else c)
    x1, y1, x2, y2 = (x2 if cw else x1), (y2 if cw else y1), (x1 if cw else x2), (y1 if cw else y2)
    zx, zy, zc = depth_plane(win[a, 2], win[b, 2], win[c, 2], win[a, 0], win[a, 1], win[b, 0],
                             win[b, 1], win[c, 0], win[c, 1], np.int64(wxy[a, 0]),
                             np.int64(wxy[a, 1]), x1, y1, x2, y2, abs(area))
    return x1, y1, x2, y2, zx, zy, zc


@kernel
def _bin_ref(i0, j0, i1, j1, ref, c, ntx, counts, fill, tris):
    """Count (fill empty) or write (counts empty) reference ref in the tiles its
    bounding box touches.  TILE is a compile-time constant: the divisions are shifts."""
    for ty in range(j0 // TILE, j1 // TILE + 1):
        for tx in range(i0 // TILE, i1 // TILE + 1):
            k = ty * ntx + tx
            if fill.shape[0] > 0:
                tris[fill[c, k]] = ref
                fill[c, k] += 1
            else:
                counts[c, k] += 1


@parallel_kernel
def _bin_count(R, ntx, counts, ftile):
    """Walk every chunk's triangles in order and count them per tile; ftile[f] (K,)
    int32 <- the one tile a face lies in, NO_TILE or MANY_TILES (most faces of a dense
    mesh lie in one tile: the fill pass then writes them without reading their vertices
    again)."""
    faces, codes, partial, sface, rect = R[0], R[2], R[3], R[9], R[10]
    K = faces.shape[0]
    none = np.zeros((0, 0), np.int64)
    nothing = np.zeros(0, np.int32)
    for c in prange(N_CHUNKS):
        p = partial[c]
        start, stop = chunk_range(c, K)
        for f in range(start, stop):
            code = codes[f]
            ftile[f] = NO_TILE
            if code == 0:
                x0, y0, x1, y1, x2, y2, area = _direct(R, f)
                if area == 0:
                    continue
                i0, j0, i1, j1 = bbox(x0, y0, x1, y1, x2, y2, rect)
                if i0 <= i1 and j0 <= j1 and i1 - i0 <= 1 and j1 - j0 <= 1:
                    # a small one (most of a dense mesh's): binned only if it covers a
                    # pixel centre, which most do not (the test setup makes, ``clip``)
                    if not covers_small_box(x0, y0, x1, y1, x2, y2, area < 0, i0, j0, i1 > i0,
                                            j1 > j0):
                        continue
                if i0 <= i1 and j0 <= j1:
                    tx, ty = i0 // TILE, j0 // TILE
                    if tx == i1 // TILE and ty == j1 // TILE:
                        k = ty * ntx + tx
                        counts[c, k] += 1
                        ftile[f] = k
                    else:
                        _bin_ref(i0, j0, i1, j1, f, c, ntx, counts, none, nothing)
                        ftile[f] = MANY_TILES
            elif code == 1:
                ftile[f] = MANY_TILES
                for s in range(p * SUB_SLOTS, (p + 1) * SUB_SLOTS):
                    if sface[s] >= 0:
                        i0, j0, i1, j1 = _clipped_bbox(R, s)
                        if i0 <= i1 and j0 <= j1:
                            _bin_ref(i0, j0, i1, j1, K + s, c, ntx, counts, none, nothing)
                p += 1


@inline_kernel
def _setup_record(R, t):
    """The set-up triangle of reference t: its snapped window vertices, counter-clockwise,
    its face id and its depth plane, (x0, y0, x1, y1, x2, y2, face, zx, zy, zc), and
    whether it was clockwise (a clipped face's pieces, stored counter-clockwise, count
    as not)."""
    faces, fid = R[0], R[1]
    K = faces.shape[0]
    cw = np.int32(0)
    if t < K:
        x0, y0, x1, y1, x2, y2, area = _direct(R, t)
        cw = np.int32(area < 0)
        x1, y1, x2, y2, zx, zy, zc = _direct_plane(R, t, x1, y1, x2, y2, area)
        pos = t
    else:
        u = t - K
        sx, sy, zp = R[6], R[7], R[8]
        x0, y0, x1, y1, x2, y2 = sx[u, 0], sy[u, 0], sx[u, 1], sy[u, 1], sx[u, 2], sy[u, 2]
        zx, zy, zc = zp[u, 0], zp[u, 1], zp[u, 2]
        pos = R[9][u]
    face = fid[pos] if fid.shape[0] > 0 else pos
    return x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw


@inline_kernel
def _store_record(slot, rxy, rz, x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw):
    """rxy[slot] = the vertices, the face id and the clockwise flag, rz[slot] = the depth
    plane."""
    rxy[slot, 0], rxy[slot, 1], rxy[slot, 2] = x0, y0, x1
    rxy[slot, 3], rxy[slot, 4], rxy[slot, 5] = y1, x2, y2
    rxy[slot, FACE_ID] = face
    rxy[slot, CLOCKWISE] = cw
    rz[slot, 0], rz[slot, 1], rz[slot, 2] = zx, zy, zc


@inline_kernel
def _record(R, t, slot, rxy, rz):
    """The set-up triangle of reference t into record slot: rxy[slot] = its snapped
    window vertices, counter-clockwise, its face id and clockwise flag; rz[slot] = its
    depth plane."""
    x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw = _setup_record(R, t)
    _store_record(slot, rxy, rz, x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw)


@kernel
def _bin_ref_records(i0, j0, i1, j1, R, ref, c, ntx, fill, rxy, rz):
    """``_bin_ref`` writing records rather than references (set up once, stored in
    every tile)."""
    x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw = _setup_record(R, ref)
    for ty in range(j0 // TILE, j1 // TILE + 1):
        for tx in range(i0 // TILE, i1 // TILE + 1):
            k = ty * ntx + tx
            _store_record(fill[c, k], rxy, rz, x0, y0, x1, y1, x2, y2, face, zx, zy, zc, cw)
            fill[c, k] += 1


@parallel_kernel
def _bin_fill(R, ntx, fill, tris, ftile, rxy, rz):
    """The second walk: every chunk writes its references at fill[chunk, tile], in order
    (into tris, or as set-up records into rxy, rz when tris is empty)."""
    faces, codes, partial, sface, rect = R[0], R[2], R[3], R[9], R[10]
    K = faces.shape[0]
    none = np.zeros((0, 0), np.int64)
    records = tris.shape[0] == 0
    for c in prange(N_CHUNKS):
        p = partial[c]
        start, stop = chunk_range(c, K)
        for f in range(start, stop):
            k = ftile[f]
            if k >= 0:
                if records:
                    _record(R, f, fill[c, k], rxy, rz)
                else:
                    tris[fill[c, k]] = f
                fill[c, k] += 1
            elif k == MANY_TILES:
                if codes[f] == 0:
                    x0, y0, x1, y1, x2, y2, area = _direct(R, f)
                    i0, j0, i1, j1 = bbox(x0, y0, x1, y1, x2, y2, rect)
                    if records:
                        _bin_ref_records(i0, j0, i1, j1, R, f, c, ntx, fill, rxy, rz)
                    else:
                        _bin_ref(i0, j0, i1, j1, f, c, ntx, none, fill, tris)
                else:
                    for s in range(p * SUB_SLOTS, (p + 1) * SUB_SLOTS):
                        if sface[s] >= 0:
                            i0, j0, i1, j1 = _clipped_bbox(R, s)
                            if i0 <= i1 and j0 <= j1:
                                if records:
                                    _bin_ref_records(i0, j0, i1, j1, R, K + s, c, ntx, fill, rxy, rz)
                                else:
                                    _bin_ref(i0, j0, i1, j1, K + s, c, ntx, none, fill, tris)
            if codes[f] == 1:
                p += 1


@parallel_kernel
def _count_clipped(R, ntx, counts):
    """Count the clipped faces' sub-triangles per chunk and tile (setup counted the rest:
    ``clip._classify_facing``)."""
    partial = R[3]
    sface = R[9]
    none = np.zeros((0, 0), np.int64)
    nothing = np.zeros(0, np.int32)
    K = R[0].shape[0]
    for c in prange(N_CHUNKS):
        for p in range(partial[c], partial[c + 1]):
            for s in range(p * SUB_SLOTS, (p + 1) * SUB_SLOTS):
                if sface[s] >= 0:
                    i0, j0, i1, j1 = _clipped_bbox(R, s)
                    if i0 <= i1 and j0 <= j1:
                        _bin_ref(i0, j0, i1, j1, K + s, c, ntx, counts, none, nothing)


@kernel
def _tile_offsets(counts, tile_start, fill):
    """counts (C, T) int64 triangles per chunk and tile -> tile_start (T + 1,), each tile's
    first slot (a prefix sum over the tiles' totals), and fill (C, T), each (chunk, tile)'s
    first slot: the tile's start plus what earlier chunks put there.  (One call: the six
    NumPy operations it replaces cost more than binning a small draw.)"""
    C, T = counts.shape
    # in row order (counts is chunk-major): each tile's running total in tile_start[1:],
    # then their prefix sum, then each tile's start added
    tile_start[:] = 0
    for c in range(C):
        for t in range(T):
            fill[c, t] = tile_start[t + 1]
            tile_start[t + 1] += counts[c, t]
    for t in range(T):
        tile_start[t + 1] += tile_start[t]
    for c in range(C):
        for t in range(T):
            fill[c, t] += tile_start[t]


def bin_triangles(R, ntx, nty, records=False):
    """Lists of triangle references per tile, in submission order.

    R: the triangle source (``clip.prepare_triangles``).  A reference t < K (K faces)
    is the face at position t, read from its vertices; t >= K is slot t - K of the clipped
    table.  Returns (tile_start (ntx*nty + 1,) int64, tile_tris (N,) int32).  Triangles
    that cover no pixel centre are left out.
    With records, each entry is the set-up triangle itself rather than a reference, so
    that the scan reads its tile's triangles in sequence instead of gathering their
    vertices: returns (tile_start, rxy (N, RECORD) int32: the counter-clockwise snapped
    vertices x0, y0, x1, y1, x2, y2, the face id and 1 for a face that was clockwise,
    rz (N, 3) float64: the depth plane).

    Parallel in a fixed number of chunks of consecutive faces: each chunk counts its
    triangles per tile, a prefix sum gives every (chunk, tile) its place, and each chunk
    writes its own triangles there in order, so each tile's list is in submission order
    for any number of threads.
    """
    n_tiles = ntx * nty
    if R[11].shape[0] > 0:
        # setup counted the faces it kept (and gave each its tile): only the clipped
        # ones are left
        counts, ftile = R[11], R[12]
        assert counts.shape == (N_CHUNKS, n_tiles)
        if R[3][-1] > 0:
            sized(_count_clipped, len(R[9]))(R, ntx, counts)
    else:
        counts = np.zeros((N_CHUNKS, n_tiles), np.int64)
        ftile = ws.empty("bin.ftile", len(R[0]), np.int32)
        sized(_bin_count, len(R[0]))(R, ntx, counts, ftile)
    tile_start = np.empty(n_tiles + 1, np.int64)
    fill = np.empty_like(counts)
    _tile_offsets(counts, tile_start, fill)
    N = int(tile_start[-1])
    fill_kernel = sized(_bin_fill, max(N, len(R[0])))     # (its work: the faces and entries)
    if records:
        rxy = ws.empty("bin.rxy", (N, RECORD), np.int32)
        rz = ws.empty("bin.rz", (N, 3))
        fill_kernel(R, ntx, fill, np.zeros(0, np.int32), ftile, rxy, rz)
        return tile_start, rxy, rz
    tris = ws.empty("bin.tris", N, np.int32)
    fill_kernel(R, ntx, fill, tris, ftile, np.zeros((0, RECORD), np.int32), np.zeros((0, 3)))
    return tile_start, tris


@kernel
def fetch_edges(R, t, tx0, ty0, tile):
    """The coverage half of ``fetch_triangle``: (i0, i1, j0, j1, A0, B0, C0, A1, B1, C1,
    A2, B2, C2, x1, y1, x2, y2, area, face), with x1 .. area the snapped vertices 1, 2
    and doubled signed area as submitted (what ``triangle_plane`` takes)."""
    faces, fid, rect = R[0], R[1], R[10]
    K = faces.shape[0]
    if t < K:
        x0, y0, x1, y1, x2, y2, area = _direct(R, t)
        pos = t
    else:
        s = t - K
        sx, sy = R[6], R[7]
        x0, y0, x1, y1, x2, y2 = sx[s, 0], sy[s, 0], sx[s, 1], sy[s, 1], sx[s, 2], sy[s, 2]
        area = np.int64(1)
        pos = R[9][s]
    bi0, bj0, bi1, bj1 = bbox(x0, y0, x1, y1, x2, y2, rect)
    i0, i1 = max(bi0, tx0), min(bi1, tx0 + tile - 1)
    j0, j1 = max(bj0, ty0), min(bj1, ty0 + tile - 1)
    face = np.int32(fid[pos]) if fid.shape[0] > 0 else np.int32(pos)
    if i0 > i1 or j0 > j1:
        z = np.int64(0)
        return i0, i1, j0, j1, z, z, z, z, z, z, z, z, z, x1, y1, x2, y2, area, face
    if area < 0:             # counter-clockwise order for the edge functions
        A0, B0, C0, A1, B1, C1, A2, B2, C2 = edge_functions(x0, y0, x2, y2, x1, y1)
    else:
        A0, B0, C0, A1, B1, C1, A2, B2, C2 = edge_functions(x0, y0, x1, y1, x2, y2)
    return i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, x1, y1, x2, y2, area, face


@kernel
def triangle_plane(R, t, x1, y1, x2, y2, area):
    """The depth plane (zx, zy, zc) of reference t (x1 .. area: from ``fetch_edges``)."""
    K = R[0].shape[0]
    if t < K:
        x1, y1, x2, y2, zx, zy, zc = _direct_plane(R, t, x1, y1, x2, y2, area)
        return zx, zy, zc
    zp = R[8]
    s = t - K
    return zp[s, 0], zp[s, 1], zp[s, 2]


@kernel
def fetch_triangle(R, t, tx0, ty0, tile):
    """Set up the triangle behind reference t for the tile whose lower-left pixel is
    (tx0, ty0).  Returns (i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc,
    face): the pixels of its bounding box inside the tile (empty: i0 > i1 or j0 > j1,
    the rest then unset), the edge coefficients (``_edges``), the depth plane
    z = zx * x + zy * y + zc in 1/256-pixel units (``clip.depth_plane``) and the face id.
    """
    (i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, x1, y1, x2, y2, area,
     face) = fetch_edges(R, t, tx0, ty0, tile)
    if i0 > i1 or j0 > j1:
        return (i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, 0.0, 0.0, 0.0, face)
    zx, zy, zc = triangle_plane(R, t, x1, y1, x2, y2, area)
    return i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc, face


@inline_kernel
def _tile_box(rxy, rect, q, tx0, ty0):
    """Record q's vertices, its pixel box cut to the tile from (tx0, ty0) (i0, i1, j0,
    j1; empty: i0 > i1 or j0 > j1), as ``visibility_records`` reads them."""
    x0, y0, x1, y1 = np.int64(rxy[q, 0]), np.int64(rxy[q, 1]), np.int64(rxy[q, 2]), np.int64(rxy[q, 3])
    x2, y2 = np.int64(rxy[q, 4]), np.int64(rxy[q, 5])
    bi0, bj0, bi1, bj1 = bbox(x0, y0, x1, y1, x2, y2, rect)
    i0, i1 = max(bi0, tx0), min(bi1, tx0 + TILE - 1)
    j0, j1 = max(bj0, ty0), min(bj1, ty0 + TILE - 1)
    return x0, y0, x1, y1, x2, y2, i0, i1, j0, j1


@inline_kernel
def _box_coverage(i0, i1, j0, j1, A, B, C):
    """How an edge E = A x + B y + C (``edge_functions``) meets the pixel centres of the
    box i0..i1, j0..j1: 1 all inside (E >= 0 at its four corner centres: E is linear),
    -1 all outside, 0 some of each."""
    px0 = i0 * SUBPIXEL + SUBPIXEL // 2
    py0 = j0 * SUBPIXEL + SUBPIXEL // 2
    dx = A * ((i1 - i0) * SUBPIXEL)
    dy = B * ((j1 - j0) * SUBPIXEL)
    e = A * px0 + B * py0 + C
    lo = e + min(dx, 0) + min(dy, 0)
    hi = e + max(dx, 0) + max(dy, 0)
    if lo >= 0:
        return 1
    if hi < 0:
        return -1
    return 0


@inline_kernel
def _small_box(i0, j0, wide, tall, tx0, ty0, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc,
               f, tz, tid, func, ranked):
    """Face f over the box of at most 2 x 2 pixels from (i0, j0) (wide: 2 columns, tall:
    2 rows) in the tile buffers tz, tid (from (tx0, ty0)).  A centre outside the box or
    the face gets a test that fails, at the box's first pixel (always in the tile), so
    every index is valid and nothing branches on coverage.  (ranked: ``order_passes``.)"""
    px0 = i0 * SUBPIXEL + SUBPIXEL // 2
    zstep = zx * SUBPIXEL
    o00 = (j0 - ty0) * TILE + (i0 - tx0)
    for dj in range(2):
        py = (j0 + dj) * SUBPIXEL + SUBPIXEL // 2
        e0 = A0 * px0 + B0 * py + C0
        e1 = A1 * px0 + B1 * py + C1
        e2 = A2 * px0 + B2 * py + C2
        zrow = zx * px0 + zy * py + zc
        for di in range(2):
            inside = (((e0 + di * A0 * SUBPIXEL) | (e1 + di * A1 * SUBPIXEL)
                       | (e2 + di * A2 * SUBPIXEL)) >= 0) & (di <= wide) & (dj <= tall)
            o = o00 + dj * TILE + di if inside else o00
            z = depth_at(zrow, di, zstep)
            hit = inside & order_passes(z, tz[o], f, tid[o], func, ranked)
            tz[o] = z if hit else tz[o]
            tid[o] = f if hit else tid[o]


@inline_kernel
def _small_extent(x0, y0, x1, y1, x2, y2):
    """Whether the face spans under SMALL_EXTENT pixels in x and in y (its own extent, not
    its box cut to the raster or the tile): then every edge function at a pixel centre
    within LANES pixels of its box is under 2^30 in magnitude (|E| <= |A| dx + |B| dy,
    each term under 2^14 * 2^15), an int32."""
    lim = SMALL_EXTENT * SUBPIXEL
    return ((max(x0, max(x1, x2)) - min(x0, min(x1, x2)) < lim)
            & (max(y0, max(y1, y2)) - min(y0, min(y1, y2)) < lim))


@kernel
def _lane_rows(i0, c0, j0, j1, n, tx0, ty0, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc,
               f, tz, tid, func, ranked):
    """Rows j0..j1 of the face's box from column i0 + c0 (c0: 0, or LANES for a row's
    second step), n <= LANES pixels each, into the tile buffers (TILE_BUFFER long), each
    row one fixed step of LANES lanes (``_small_extent`` faces only: their edge functions
    fit in int32), the lanes past the row (the next row's pixels, or the padding) masked
    off and stored back unchanged.  A fixed trip count is one vector iteration where a
    loop of n would run its scalar remainder for the short rows of small faces.  (Numba
    widens the int32 products and sums to int64, the lanes the compiled loop has; a copy
    that kept every operation in int32 took as long over the GL sphere's records,
    measured: 1.03x.)  Edge functions and depths are taken from the box's first column
    i0 (column offsets c0 + i), as in every other pass.  (ranked: ``order_passes``.)"""
    px0 = i0 * SUBPIXEL + SUBPIXEL // 2
    zstep = zx * SUBPIXEL
    s0, s1, s2 = np.int32(A0 * SUBPIXEL), np.int32(A1 * SUBPIXEL), np.int32(A2 * SUBPIXEL)
    nn = np.int32(n)
    cc = np.int32(c0)
    for j in range(j0, j1 + 1):
        py = j * SUBPIXEL + SUBPIXEL // 2
        e0 = np.int32(A0 * px0 + B0 * py + C0)
        e1 = np.int32(A1 * px0 + B1 * py + C1)
        e2 = np.int32(A2 * px0 + B2 * py + C2)
        zrow = zx * px0 + zy * py + zc
        o = (j - ty0) * TILE + (i0 + c0 - tx0)
        zr = tz[o:o + LANES]
        ir = tid[o:o + LANES]
        for i in range(LANES):
            ii = np.int32(i)
            k = cc + ii
            # the same depth, zrow + k * zstep in float64, as every other pass
            z = depth_at(zrow, k, zstep)
            hit = (((e0 + k * s0) | (e1 + k * s1) | (e2 + k * s2)) >= 0) & (ii < nn)
            z_old, f_old = zr[i], ir[i]
            store_nearest(zr, ir, i, z, f, hit & order_passes(z, z_old, f, f_old, func, ranked),
                          z_old, f_old)


@inline_kernel
def window_depth(z):
    """A fragment's stored depth: z (float64, from the depth plane) clamped to [0, 1]
    (GL clamps window z; clipped geometry can overshoot by a rounding) in float32.  Every
    pass evaluates the plane as zrow + k * zstep, zrow at the box's first column, so a
    face gets the same depth bits in each (GL_EQUAL and multipass depend on it)."""
    return np.float32(min(max(z, 0.0), 1.0))


@inline_kernel
def depth_at(zrow, k, zstep):
    """``window_depth`` of the plane at column offset k of a row, zrow + k * zstep.  k
    goes to float64 through int32 (exact: k < 2^31), the same value as from int64; AVX2
    has a vector instruction for the int32 conversion and none for int64's, which a
    vectorised row loop then does lane by lane (measured on an AVX2 machine: 1.8x the
    time of the whole row loop, with the int64 edge products below)."""
    return window_depth(zrow + np.float64(np.int32(k)) * zstep)


DEPTH_LESS, DEPTH_LEQUAL, DEPTH_ALWAYS = 0, 1, 2


@inline_kernel
def depth_passes(z, stored, func):
    """The visibility pass's depth test, without branches: func DEPTH_LESS (the scene
    API; GL's default), DEPTH_LEQUAL, or DEPTH_ALWAYS (GL_ALWAYS, or the depth test
    disabled: the last fragment wins)."""
    return (z < stored) | ((func == DEPTH_LEQUAL) & (z == stored)) | (func == DEPTH_ALWAYS)


@inline_kernel
def order_passes(z, stored, f, f_stored, func, ranked):
    """The depth test of face f's fragment at depth z against the tile buffer's (stored,
    f_stored): ``depth_passes`` when the faces come in submission order (ranked None), and
    when they do not (ranked an integer: ``visibility_records`` draws a tile's faces of
    one winding after the others), the result that submission order gives, where face ids
    increase with it: DEPTH_LESS keeps the first face drawn at the nearest depth, so a
    tie goes to the lower id (and to what the buffer held before the draw, f_stored -1);
    DEPTH_LEQUAL the last one, the higher id (and f over what was there before).  Each
    pixel then ends with the same fragment in any order of the faces.  (ranked is a
    type: None and an integer compile apart, and the plain test has no extra work.)"""
    if ranked is None:
        return depth_passes(z, stored, func)
    tie = (((func == DEPTH_LESS) & (f_stored >= 0) & (f < f_stored))
           | ((func == DEPTH_LEQUAL) & ((f_stored < 0) | (f > f_stored))))
    return (z < stored) | ((z == stored) & tie)


@inline_kernel
def store_nearest(zr, ir, i, z, f, hit, z_old, f_old):
    """zr[i], ir[i] <- (z, f) where hit, else (z_old, f_old), the values they hold (a
    row loop's selects).  The min with 1 and the max with -1 change no value a tile
    buffer holds (depths in [0, 1], ids >= -1) but keep the stores plain: the store of
    an unchanged value is otherwise dropped and the rest turned into a masked store,
    which AMD's Zen 2 and 3 run many times slower than a plain one (measured there: the
    selecting row loop 1.7x as long).

    The min and max are written out as the builtins evaluate them (NaN included): with
    the builtins in this helper, the row loops of ``_lane_rows`` and
    ``visibility_records`` did not vectorise when those kernels were compiled, only in
    the copies that a calling kernel's compilation links in and optimises once more.  A
    process runs the first copy of a kernel it loads: one that had just compiled the
    scan ran the scalar loops (the GL sphere's raster_gl_opaque 2x as long on one thread
    as in a process that loaded a caller from the cache), and which copy a process got
    depended on the order in which it loaded kernels.  ``test_raster`` checks that the
    first compilation vectorises."""
    v = z if hit else z_old
    w = f if hit else f_old
    zr[i] = np.float32(1.0) if np.float32(1.0) < v else v
    ir[i] = np.int32(-1) if np.int32(-1) > w else w


@kernel
def _visibility_tile(tile_start, rxy, rz, rect, k, tx0, ty0, tz, tid, reorder):
    """Tile k's triangles (records of ``bin_triangles``) into the tile's own depth tz and
    ids tid (TILE * TILE, row-major from (tx0, ty0)), cleared here, depth test LESS
    (``visibility_records`` draws them; reorder: as there)."""
    tz[:] = np.float32(1.0)
    tid[:] = np.int32(-1)
    visibility_records(tile_start, rxy, rz, rect, k, tx0, ty0, tz, tid, DEPTH_LESS, reorder)


@kernel
def visibility_records(tile_start, rxy, rz, rect, k, tx0, ty0, tz, tid, func, reorder):
    """Tile k's triangles (records of ``bin_triangles``) into the tile's depth tz and ids
    tid (TILE * TILE, row-major from (tx0, ty0)) as they are: depth test ``func``
    (``depth_passes``), tz updated.  Every pixel ends as submission order leaves it.

    reorder (the records' face ids increase with submission order, and func is LESS or
    LEQUAL): the tile's faces of one winding are drawn first, in order, and then those
    of the other, in order, each skipped when the depths already stored over its box
    are all nearer than its plane there (``_hidden``, from the farthest depth of each
    HIZ x HIZ block).  The winding drawn last is the one whose faces lie farther on
    average (their planes at their first vertex): an unculled closed mesh's back faces,
    whichever winding its front faces have, most of which are then skipped whole
    instead of depth-tested pixel by pixel (an unculled sphere's back half is half of
    its scan).  Drawn after later faces, the second winding's ties in depth are broken
    by face id (``order_passes``), which gives each pixel the fragment that submission
    order gives it.

    A triangle is first classified against its box in the tile (llvmpipe's trivial
    accept and reject): one that misses every pixel centre of the box is skipped, one that
    covers them all takes a loop with no edge tests (a large triangle covers most of its
    tiles), and only the tiles along its edges are walked with the edge functions."""
    q0, q1 = tile_start[k], tile_start[k + 1]
    n_cw = 0
    z_cw = 0.0
    z_ccw = 0.0
    # (the windings' depths from at most SAMPLE of the tile's records, spread over them:
    # a dense mesh's tile has thousands, whose walk cost more than the split saved)
    n_all = q1 - q0 if reorder and func != DEPTH_ALWAYS else 0
    stride = max(1, n_all // SAMPLE)
    n = 0
    for q in range(q0, q0 + n_all, stride):
        cw = rxy[q, CLOCKWISE]
        z = rz[q, 0] * rxy[q, 0] + rz[q, 1] * rxy[q, 1] + rz[q, 2]
        n += 1
        n_cw += cw
        z_cw += z if cw != 0 else 0.0
        z_ccw += 0.0 if cw != 0 else z
    if (n_cw == 0 or n_cw == n) and stride == 1:
        # (one winding, or no reordering: one pass in submission order)
        _draw_records(q0, q1, -1, rxy, rz, rect, tx0, ty0, tz, tid, func, None, tz[:0])
        return
    # the clockwise faces last when their mean depth is the larger (or when the sample
    # has none: then they are few)
    if n_cw == 0 or n_cw == n:
        last = np.int32(n_cw == 0)
    else:
        last = np.int32(z_cw * (n - n_cw) > z_ccw * n_cw)
    _draw_records(q0, q1, 1 - last, rxy, rz, rect, tx0, ty0, tz, tid, func, None, tz[:0])
    zfar = np.empty((TILE // HIZ) ** 2, np.float32)
    _farthest(tz, zfar)
    _draw_records(q0, q1, last, rxy, rz, rect, tx0, ty0, tz, tid, func, 1, zfar)


@inline_kernel
def _farthest(tz, zfar):
    """zfar ((TILE // HIZ)^2,) <- the largest depth in each HIZ x HIZ block of the tile
    buffer tz, blocks row-major.  (Columns first: a vector max over each block row's
    HIZ rows, then each block's HIZ columns.)"""
    nb = TILE // HIZ
    col = np.empty(TILE, np.float32)
    for bj in range(nb):
        top = tz[bj * HIZ * TILE:bj * HIZ * TILE + TILE]
        for i in range(TILE):
            col[i] = top[i]
        for r in range(1, HIZ):
            row = tz[(bj * HIZ + r) * TILE:(bj * HIZ + r) * TILE + TILE]
            for i in range(TILE):
                col[i] = row[i] if row[i] > col[i] else col[i]
        for bi in range(nb):
            m = col[bi * HIZ]
            for t in range(1, HIZ):
                v = col[bi * HIZ + t]
                m = v if v > m else m
            zfar[bj * nb + bi] = m


@inline_kernel
def _hidden(zx, zy, zc, i0, i1, j0, j1, tx0, ty0, zfar):
    """Whether a face's depth plane z = zx x + zy y + zc is farther, at every pixel centre
    of its box i0..i1, j0..j1 in the tile from (tx0, ty0), than every depth stored in the
    HIZ blocks the box touches (zfar, ``_farthest``): its fragments there then all fail
    DEPTH_LESS and DEPTH_LEQUAL, ties included.  The plane is linear: its least value
    over the box is at a corner, lowered by far more than the rounding of any pass's
    evaluation of it (zrow + k zstep: a few float64 roundings of terms of at most the
    summed magnitudes), and ``window_depth`` is monotonic, so the float32 depth of every
    fragment is at least the one tested here."""
    px0 = i0 * SUBPIXEL + SUBPIXEL // 2
    py0 = j0 * SUBPIXEL + SUBPIXEL // 2
    a = zx * px0
    b = zy * py0
    dx = zx * ((i1 - i0) * SUBPIXEL)
    dy = zy * ((j1 - j0) * SUBPIXEL)
    least = a + b + zc + min(dx, 0.0) + min(dy, 0.0)
    slack = 1e-12 * (abs(a) + abs(b) + abs(zc) + abs(dx) + abs(dy))
    near = window_depth(least - slack)
    nb = TILE // HIZ
    far = np.float32(0.0)
    for bj in range((j0 - ty0) // HIZ, (j1 - ty0) // HIZ + 1):
        for bi in range((i0 - tx0) // HIZ, (i1 - tx0) // HIZ + 1):
            v = zfar[bj * nb + bi]
            far = v if v > far else far
    return near > far


@kernel
def _draw_records(q0, q1, which, rxy, rz, rect, tx0, ty0, tz, tid, func, ranked, zfar):
    """Records q0..q1 - 1 into the tile buffers in order (``visibility_records``): all of
    them (which -1) or those whose CLOCKWISE flag is which; ranked None: the plain depth
    test, in submission order; an integer: out of it, ties by face id (``order_passes``)
    and faces ``_hidden`` behind zfar skipped."""
    for q in range(q0, q1):
        if which >= 0 and rxy[q, CLOCKWISE] != which:
            continue
        x0, y0, x1, y1, x2, y2, i0, i1, j0, j1 = _tile_box(rxy, rect, q, tx0, ty0)
        if i0 > i1 or j0 > j1:
            continue
        zx, zy, zc = rz[q, 0], rz[q, 1], rz[q, 2]
        if ranked is not None and _hidden(zx, zy, zc, i0, i1, j0, j1, tx0, ty0, zfar):
            continue
        A0, B0, C0, A1, B1, C1, A2, B2, C2 = edge_functions(x0, y0, x1, y1, x2, y2)
        f32 = rxy[q, FACE_ID]
        if i1 - i0 <= 1 and j1 - j0 <= 1:
            # a box of at most 2 x 2 pixels (a dense mesh's usual face): its centres tested
            # and depth-tested without branches (which of them a face covers is not
            # predictable); the same integers and depths as the row loops below
            _small_box(i0, j0, i1 > i0, j1 > j0, tx0, ty0, A0, B0, C0, A1, B1, C1, A2, B2, C2,
                       zx, zy, zc, f32, tz, tid, func, ranked)
            continue
        n = i1 - i0 + 1
        if LANES_MIN <= n <= 2 * LANES and _small_extent(x0, y0, x1, y1, x2, y2):
            _lane_rows(i0, 0, j0, j1, min(n, LANES), tx0, ty0, A0, B0, C0, A1, B1, C1, A2, B2,
                       C2, zx, zy, zc, f32, tz, tid, func, ranked)
            if n > LANES:
                _lane_rows(i0, LANES, j0, j1, n - LANES, tx0, ty0, A0, B0, C0, A1, B1, C1,
                           A2, B2, C2, zx, zy, zc, f32, tz, tid, func, ranked)
            continue
        full = False
        if n >= WIDE:
            c0 = _box_coverage(i0, i1, j0, j1, A0, B0, C0)
            c1 = _box_coverage(i0, i1, j0, j1, A1, B1, C1)
            c2 = _box_coverage(i0, i1, j0, j1, A2, B2, C2)
            if c0 < 0 or c1 < 0 or c2 < 0:
                continue
            full = c0 + c1 + c2 == 3
        px0 = i0 * SUBPIXEL + SUBPIXEL // 2
        step0, step1, step2 = A0 * SUBPIXEL, A1 * SUBPIXEL, A2 * SUBPIXEL
        zstep = zx * SUBPIXEL
        for j in range(j0, j1 + 1):
            py = j * SUBPIXEL + SUBPIXEL // 2
            e0 = A0 * px0 + B0 * py + C0
            e1 = A1 * px0 + B1 * py + C1
            e2 = A2 * px0 + B2 * py + C2
            zrow = zx * px0 + zy * py + zc
            o = (j - ty0) * TILE + (i0 - tx0)
            if full:
                # every centre of the box is covered: the depth test alone
                zr = tz[o:o + n]
                ir = tid[o:o + n]
                for i in range(n):
                    z = depth_at(zrow, i, zstep)
                    z_old, f_old = zr[i], ir[i]
                    store_nearest(zr, ir, i, z, f32, order_passes(z, z_old, f32, f_old, func, ranked),
                                  z_old, f_old)
            elif n >= WIDE:
                # a wide row that an edge crosses (a large triangle's tiles along its
                # edges): the covered pixels are those of one interval, where each edge
                # function, e + step k, is >= 0; found in integers from the edge
                # functions (the per-pixel test's values), and the depth test alone
                # there (a full-screen quad's diagonal tiles tested every pixel twice)
                _interval_row(e0, e1, e2, step0, step1, step2, n, zrow, zstep, o, f32, tz,
                              tid, func, ranked)
            elif n >= SELECT_MIN:
                # a row of SELECT_MIN to WIDE - 1 pixels: branch-free selects over a view
                # indexed from 0 (vectorises).  The edge functions step by addition: as
                # e + i * step, the compiler multiplied int64 lanes, which AVX2 has no
                # instruction for (the row loop 1.8x as long, measured)
                zr = tz[o:o + n]
                ir = tid[o:o + n]
                for i in range(n):
                    z = depth_at(zrow, i, zstep)
                    z_old, f_old = zr[i], ir[i]
                    hit = ((e0 | e1 | e2) >= 0) & order_passes(z, z_old, f32, f_old, func, ranked)
                    store_nearest(zr, ir, i, z, f32, hit, z_old, f_old)
                    e0 += step0
                    e1 += step1
                    e2 += step2
            else:
                # a short one (small triangles): a plain loop costs less to enter
                for i in range(n):
                    if (e0 | e1 | e2) >= 0:
                        z = depth_at(zrow, i, zstep)
                        if order_passes(z, tz[o + i], f32, tid[o + i], func, ranked):
                            tz[o + i] = z
                            tid[o + i] = f32
                    e0 += step0
                    e1 += step1
                    e2 += step2


@inline_kernel
def _edge_interval(e, step, lo, hi):
    """[lo, hi) narrowed to the offsets k where the edge function e + step k (int64, its
    value at offset 0 and its step per pixel) is >= 0: from k = ceil(-e / step) on for a
    rising edge below zero at 0, up to floor(e / -step) for a falling one at or above it,
    none where it stays below zero.  (An empty interval may come back with hi < lo.)"""
    if step > 0:
        if e < 0:
            lo = max(lo, (-e + step - 1) // step)
    elif step < 0:
        hi = min(hi, e // -step + 1) if e >= 0 else lo
    elif e < 0:
        hi = lo
    return lo, hi


@kernel
def _interval_row(e0, e1, e2, step0, step1, step2, n, zrow, zstep, o, f32, tz, tid, func,
                  ranked):
    """One row of n pixels from tile buffer offset o that a face's edges cross
    (``visibility_records``): the depth test over the interval where its three edge
    functions are >= 0 (``_edge_interval``).  Its own kernel: inlined, it changed the
    compiled code of the caller's other loops (the overdraw scene's covered rows took
    1.14x as long, measured)."""
    lo, hi = _edge_interval(e0, step0, 0, n)
    lo, hi = _edge_interval(e1, step1, lo, hi)
    lo, hi = _edge_interval(e2, step2, lo, hi)
    if hi > lo:
        zr = tz[o + lo:o + hi]
        ir = tid[o + lo:o + hi]
        for i in range(hi - lo):
            z = depth_at(zrow, lo + i, zstep)
            z_old, f_old = zr[i], ir[i]
            store_nearest(zr, ir, i, z, f32, order_passes(z, z_old, f32, f_old, func, ranked),
                          z_old, f_old)


@inline_kernel
def _box_classes(x0, y0, x1, y1, x2, y2, i0, i1, j0, j1):
    """``_box_coverage`` of each of the triangle's three edges over the box (non-empty):
    (c0, c1, c2), each 1 all inside, -1 all outside, 0 some of each."""
    A0, B0, C0, A1, B1, C1, A2, B2, C2 = edge_functions(x0, y0, x1, y1, x2, y2)
    return (_box_coverage(i0, i1, j0, j1, A0, B0, C0), _box_coverage(i0, i1, j0, j1, A1, B1, C1),
            _box_coverage(i0, i1, j0, j1, A2, B2, C2))


@kernel
def _one_cover(tile_start, rxy, rect, k, tx0, ty0, ni, nj):
    """How the visibility pass can write tile k (ni x nj pixels from (tx0, ty0)) without
    its tile buffers: -1 when none of its triangles covers a pixel centre of it (the
    background), the record q of the one triangle that touches it when that one covers
    every pixel centre of it (the result is then its depth test against the cleared
    depth, pixel by pixel: ``_covered_tile``), -2 otherwise (the tile loop).  A triangle
    misses the tile when its box there is empty or one of its edges has every centre of
    the box outside, as ``visibility_records`` skips it; since the others miss, the
    covering one need not be the first (a quad's second triangle covers the tiles on its
    side of the diagonal)."""
    cover = -1
    for q in range(tile_start[k], tile_start[k + 1]):
        x0, y0, x1, y1, x2, y2, i0, i1, j0, j1 = _tile_box(rxy, rect, q, tx0, ty0)
        if i0 > i1 or j0 > j1:
            continue
        c0, c1, c2 = _box_classes(x0, y0, x1, y1, x2, y2, i0, i1, j0, j1)
        if min(c0, min(c1, c2)) < 0:
            continue
        # it may touch the tile: the shortcut needs it to be the only one, and to cover
        # the whole tile
        if cover >= 0 or c0 + c1 + c2 != 3:
            return -2
        if i0 != tx0 or i1 != tx0 + ni - 1 or j0 != ty0 or j1 != ty0 + nj - 1:
            return -2
        cover = q
    return cover


# The visibility pass's ``seen`` (F + 1 + SEEN_PAD,) bool: an entry per face, the spare one
# that the background marks (index F), then a slot per tile group, 64 bytes apart (a cache
# line each), that a pixel marks when its face is the one before it in the row: a store
# per pixel and no branch, as before, but only the first pixel of a run stores into the
# faces' entries.  (Every pixel's store into its face's entry made two threads that draw
# the same faces write the same cache line pixel after pixel: on the full-screen quad,
# whose two faces every tile shows, two threads took 186 us for the pass, one 196;
# marking runs, 107: measured on the pass alone; in the frame, and on the bunny, no
# change was measured.)
SEEN_PAD = 64 * 64


@inline_kernel
def seen_spare(seen):
    """The index of seen's spare entry (``SEEN_PAD``)."""
    return seen.shape[0] - 1 - SEEN_PAD


@kernel
def _covered_tile(q0, rxy, rz, tx0, ty0, ni, nj, depth, ids, seen):
    """The tile of ni x nj pixels from (tx0, ty0) where ``_one_cover`` found record q0
    alone (or, q0 = -1, nothing): its depth plane tested (LESS) against the cleared
    depth 1.0 at each pixel, written to the frame's ids (and depth when it has rows)
    directly; its face, or the background (seen's spare entry, ``SEEN_PAD``), marked seen where
    it shows.  The same depths as the tile loop of ``visibility_records`` (the plane from
    the tile's first column)."""
    keep_depth = depth.shape[0] > 0
    spare = seen_spare(seen)
    if q0 < 0:
        for jj in range(nj):
            irow = ids[ty0 + jj, tx0:tx0 + ni]
            irow[:] = np.int32(-1)
            if keep_depth:
                depth[ty0 + jj, tx0:tx0 + ni] = np.float32(1.0)
        seen[spare] = True
        return
    f32 = rxy[q0, 6]
    zx, zy, zc = rz[q0, 0], rz[q0, 1], rz[q0, 2]
    px0 = tx0 * SUBPIXEL + SUBPIXEL // 2
    zstep = zx * SUBPIXEL
    one = np.float32(1.0)
    if not keep_depth:
        # the plane is linear: its largest value over the tile's centres is at a corner;
        # below 1 - 2^-23 there, every centre's float32 depth is below 1 and passes
        # (LESS against the cleared 1.0): the face's id fills the tile
        zlo = zx * px0 + zy * (ty0 * SUBPIXEL + SUBPIXEL // 2) + zc
        zhi = zlo + zy * ((nj - 1) * SUBPIXEL)
        zend = (ni - 1) * zstep
        if max(max(zlo, zlo + zend), max(zhi, zhi + zend)) < 1.0 - 2.0 ** -23:
            for jj in range(nj):
                ids[ty0 + jj, tx0:tx0 + ni] = f32
            seen[f32] = True
            return
    shown = 0
    for jj in range(nj):
        py = (ty0 + jj) * SUBPIXEL + SUBPIXEL // 2
        zrow = zx * px0 + zy * py + zc
        irow = ids[ty0 + jj, tx0:tx0 + ni]
        for i in range(ni):
            z = depth_at(zrow, i, zstep)
            hit = depth_passes(z, one, DEPTH_LESS)
            irow[i] = f32 if hit else np.int32(-1)
            shown += np.int64(hit)
        if keep_depth:
            drow = depth[ty0 + jj, tx0:tx0 + ni]
            for i in range(ni):
                z = depth_at(zrow, i, zstep)
                drow[i] = z if depth_passes(z, one, DEPTH_LESS) else one
    if shown > 0:
        seen[f32] = True
    if shown < ni * nj:
        seen[spare] = True


@parallel_kernel
def raster_visibility(tile_start, rxy, rz, rect, ntx, nty, depth, ids, seen, reorder):
    """The visibility pass: nearest triangle per pixel (depth test LESS, depth written).

    tile_start, rxy, rz: ``bin_triangles(..., records=True)``; rect: R[10].
    depth: (H, W) float32 window depth, out (1.0 where nothing is drawn; (0, 0): not
    written); ids: (H, W)
    int32 face id, out (-1 = nothing), rows bottom first (GL window y); seen: (F + 1 +
    SEEN_PAD,) bool, cleared by the caller: set for every face left in ids (threads may
    store the same True to the same byte: the result does not depend on the order), the
    spare entry F for any background pixel, and the slots after it scratch; reorder: the
    face ids increase with submission
    order (no ``fid`` in the triangle source), so that ``visibility_records`` may draw
    the clockwise faces last.

    Each tile is drawn into a tile-sized depth and id buffer (in cache, cleared there),
    then written out once, which also spares clearing the full-screen buffers.  Tiles are
    dealt into a fixed number of groups (every n_groups-th tile), each with its buffers
    allocated once.
    """
    H, W = ids.shape
    keep_depth = depth.shape[0] > 0
    spare = seen_spare(seen)
    n_tiles = ntx * nty
    n_groups = min(n_tiles, 64)
    for g in prange(n_groups):
        # (allocated when the group first needs them: a tile ``_covered_tile`` writes
        # does not)
        tz = np.empty(0, np.float32)
        tid = np.empty(0, np.int32)
        again = spare + 1 + 64 * g      # the group's slot for the pixels of a run after its first
        # every n_groups-th tile from the group's first (in ``dealt`` order, the tiles
        # numbered down the columns: ``column_tile``): each thread's groups cover the
        # whole image
        for u in range(dealt(g, n_groups), n_tiles, n_groups):
            k = column_tile(u, ntx, nty)
            ty0 = (k // ntx) * TILE
            tx0 = (k % ntx) * TILE
            nj = min(TILE, H - ty0)
            ni = min(TILE, W - tx0)
            cover = _one_cover(tile_start, rxy, rect, k, tx0, ty0, ni, nj)
            if cover >= -1:
                # one triangle covers the tile whole and no other touches it (a large
                # triangle's inner tiles), or none touches it: straight into the frame's
                # rows, without the tile buffers' clear, test and copy
                _covered_tile(cover, rxy, rz, tx0, ty0, ni, nj, depth, ids, seen)
                continue
            if tz.shape[0] == 0:
                tz = np.empty(TILE_BUFFER, np.float32)
                tid = np.empty(TILE_BUFFER, np.int32)
            _visibility_tile(tile_start, rxy, rz, rect, k, tx0, ty0, tz, tid, reorder)
            # write the tile out and mark the faces it shows
            last = -1
            for jj in range(nj):
                irow = ids[ty0 + jj, tx0:tx0 + ni]
                ir = tid[jj * TILE:jj * TILE + ni]
                for i in range(ni):
                    irow[i] = ir[i]
                if keep_depth:
                    drow = depth[ty0 + jj, tx0:tx0 + ni]
                    zr = tz[jj * TILE:jj * TILE + ni]
                    for i in range(ni):
                        drow[i] = zr[i]
                # mark the faces shown: a row of one face (a large triangle's) once, after
                # a vectorised test; any other row pixel by pixel with plain stores, the
                # background's into the spare entry and a run's later pixels into the
                # group's slot (no branch per pixel: the runs of a dense mesh are a pixel
                # or two, their ends unpredictable)
                first = ir[0]
                differ = 0
                for i in range(ni):
                    differ |= ir[i] ^ first
                if differ == 0:
                    if first >= 0 and first != last:
                        seen[first] = True
                        last = first
                    continue
                # a row of two faces, or of a face and the background (a row crossing a
                # large triangle's edge: the quad's diagonal tiles are an eighth of its
                # pixels and took a fifth of the pass pixel by pixel): its first and last
                # values are all it shows, found by a second vectorised test that counts
                # the pixels showing neither (not a bitwise test: ids 1 and 2 at the ends
                # cover the bits of a 0 or a 3 between them)
                end = ir[ni - 1]
                others = 0
                for i in range(ni):
                    v = ir[i]
                    others += (v != first) & (v != end)
                last = -1
                if others == 0:
                    seen[first if first >= 0 else spare] = True
                    seen[end if end >= 0 else spare] = True
                    continue
                prev = np.int32(-2)
                for i in range(ni):
                    f = ir[i]
                    seen[again if f == prev else (f if f >= 0 else spare)] = True
                    prev = f
                last = -1


@parallel_kernel
def _count_coverage(R, tile_start, tile_tris, tile, ntx, nty, counts):
    for k in prange(ntx * nty):
        ty0 = (k // ntx) * tile
        tx0 = (k % ntx) * tile
        for q in range(tile_start[k], tile_start[k + 1]):
            i0, i1, j0, j1, A0, B0, C0, A1, B1, C1, A2, B2, C2, zx, zy, zc, f = fetch_triangle(
                R, tile_tris[q], tx0, ty0, tile)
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
    row 0 = window row 0.  For teaching and for testing the fill rule: the triangles go
    through the same binning and setup as a draw's (as faces read from their vertices).
    """
    R, ntx, nty = _window_triangles(triangles, width, height)
    tile_start, tile_tris = bin_triangles(R, ntx, nty)
    counts = np.zeros((height, width), np.int32)
    _count_coverage(R, tile_start, tile_tris, TILE, ntx, nty, counts)
    return counts


def first_cover(triangles, width, height):
    """The triangle the visibility pass leaves at each pixel centre when all are at the
    same depth (depth test LESS: the first one drawn that covers the centre), -1 where
    none does.  triangles as for ``coverage``; the same binning and setup, and the scan of
    the visibility pass (``visibility_records``, its per-row paths).  Returns (height,
    width) int32 triangle indices, row 0 = window row 0."""
    R, ntx, nty = _window_triangles(triangles, width, height)
    tile_start, rxy, rz = bin_triangles(R, ntx, nty, records=True)
    ids = np.full((height, width), -1, np.int32)
    seen = np.zeros(len(R[0]) + 1 + SEEN_PAD, np.bool_)
    raster_visibility(tile_start, rxy, rz, R[10], ntx, nty, np.zeros((0, 0), np.float32), ids,
                      seen, True)
    return ids


def _window_triangles(triangles, width, height):
    """Window triangles (T, 3, 2) in pixels as a triangle source (``clip.
    prepare_triangles``'s tuple; every depth 0) and the tile grid: -> (R, ntx, nty)."""
    tri = np.asarray(triangles, dtype=np.float64).reshape(-1, 3, 2)
    if not np.all(np.isfinite(tri)):
        raise ValueError("triangle coordinates must be finite")
    if np.abs(tri).max(initial=0.0) > 2.0 ** 22:
        raise ValueError("triangle coordinates must be within 2**22 pixels")
    T = len(tri)
    wxy = np.floor(tri.reshape(-1, 2) * SUBPIXEL + 0.5).astype(np.int32)
    faces = np.arange(3 * T, dtype=np.int32).reshape(T, 3)
    none = np.zeros((0, 3), np.int64)
    R = (faces, np.zeros(0, np.int32), np.zeros(T, np.int8), np.zeros(N_CHUNKS + 1, np.int64),
         wxy, np.zeros((3 * T, 4)), none, none, np.zeros((0, 3)), np.zeros(0, np.int32),
         np.array([0, 0, width, height], np.int64), np.zeros((0, 0), np.int64), np.zeros(0, np.int32))
    return R, (width + TILE - 1) // TILE, (height + TILE - 1) // TILE


@kernel
def _table(R, sx, sy, zp, sface):
    faces, fid, codes = R[0], R[1], R[2]
    csx, csy, czp, csface = R[6], R[7], R[8], R[9]
    n = 0
    p = 0
    for f in range(faces.shape[0]):
        if codes[f] == 0:
            x0, y0, x1, y1, x2, y2, area = _direct(R, f)
            if area == 0:
                continue
            x1, y1, x2, y2, zx, zy, zc = _direct_plane(R, f, x1, y1, x2, y2, area)
            sx[n, 0], sx[n, 1], sx[n, 2] = x0, x1, x2
            sy[n, 0], sy[n, 1], sy[n, 2] = y0, y1, y2
            zp[n, 0], zp[n, 1], zp[n, 2] = zx, zy, zc
            sface[n] = fid[f] if fid.shape[0] > 0 else f
            n += 1
        elif codes[f] == 1:
            for s in range(p * SUB_SLOTS, (p + 1) * SUB_SLOTS):
                if csface[s] >= 0:
                    for k in range(3):
                        sx[n, k], sy[n, k], zp[n, k] = csx[s, k], csy[s, k], czp[s, k]
                    sface[n] = fid[csface[s]] if fid.shape[0] > 0 else csface[s]
                    n += 1
            p += 1
    return n


def triangle_table(R):
    """Every window-space triangle of a triangle source, in submission order, as a table:
    (sx, sy (T, 3) int64 counter-clockwise in 1/256 pixel, zp (T, 3) depth planes,
    sface (T,) int32 face ids).  What setup produced, for inspection and tests (the
    pipeline itself never writes it)."""
    n_max = len(R[0]) + len(R[9])
    sx = np.empty((n_max, 3), np.int64)
    sy = np.empty((n_max, 3), np.int64)
    zp = np.empty((n_max, 3))
    sface = np.empty(n_max, np.int32)
    n = _table(R, sx, sy, zp, sface)
    return sx[:n], sy[:n], zp[:n], sface[:n]
