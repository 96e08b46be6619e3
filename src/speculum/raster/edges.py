"""Edge functions on the fixed-point grid: the coverage test of scan conversion.

Window x and y are snapped to 1/256 pixel (SUBPIXEL_BITS = 8, as llvmpipe does).  For a
counter-clockwise triangle the edge a -> b has E(p) = (xb - xa)(py - ya) - (yb - ya)(px - xa)
>= 0 inside, evaluated exactly in integers.  Coverage rule (OpenGL's point sampling,
llvmpipe's tie-break): a pixel is covered when its centre (i + 0.5, j + 0.5) is inside; a
centre exactly on an edge is covered when that edge is a *left* edge (going down) or a
*bottom* edge (horizontal, going right; GL window y is up), so triangles sharing an edge
cover each pixel along it exactly once.  Used by setup (to drop triangles that cover no
pixel) and by the scan (``scan``).
"""

import numpy as np

from ..core.jit import inline_kernel

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS

TILE_BITS = 6
TILE = 1 << TILE_BITS    # screen tiles of TILE x TILE pixels (binning and the scan)
NO_TILE = -1             # a face's tile (``ftile``): in none (dropped)
MANY_TILES = -2          # in several tiles, or clipped (binning walks it again)


@inline_kernel
def column_tile(u, ntx, nty):
    """The row-major index (ty * ntx + tx) of the u-th tile in column order (down each
    column of tiles, the columns left to right), for a grid of ntx x nty tiles.

    The passes deal tiles out to their threads as items u, every thread's from the whole
    range (``core.jit.dealt``), so that at any moment the threads work on items u, u + 1,
    ...  Numbered along the rows, those are horizontally neighbouring tiles: every row of
    one tile ends where the same row of the other begins, and the threads' stores then
    meet in the cache (likely the hardware prefetching past the end of a tile row into
    the other's): two threads writing a 512 x 512 buffer tile by tile took twice as long as
    with the tiles numbered in columns, and as long as one thread (measured on a 2-core
    AMD EPYC).  Numbered down the columns, neighbouring items are tiles one above the
    other, whose rows lie a tile's height apart."""
    return (u % nty) * ntx + u // nty


@inline_kernel
def edge_bias(xa, ya, xb, yb):
    """0 if the edge a -> b owns the pixel centres on it (left or bottom edge), else 1."""
    dy = yb - ya
    # without branches: an edge's direction is as likely one way as the other
    owns = (dy < 0) | ((dy == 0) & (xb - xa > 0))
    return 0 if owns else 1


# The float64 twins of the tests above, for setup's per-face decisions (``clip.
# _decide_block``).  AVX2 has no vector instruction for int64 products, nor for int64
# arithmetic shifts: with the coordinates as float64 the loop over a block of faces
# vectorises, and every value is the same integer.  Snapped coordinates are below 2^23 in
# magnitude (16384 pixels of viewport and the guard band on each side, at 1/256 pixel),
# so differences are below 2^24, each product below 2^48 and the sums below 2^51: exact
# in float64's 53 bits; x >> 8 is floor(x / 256), exact for a power of two.  (A test
# compares them with the integer ones on random and degenerate triangles.)

@inline_kernel
def edge_bias_f(xa, ya, xb, yb):
    """``edge_bias`` of float64 coordinates, as 0.0 or 1.0 (``edge_bias`` itself gives an
    int64, whose conversion to float64 AVX2 has no vector instruction for)."""
    dy = yb - ya
    owns = (dy < 0.0) | ((dy == 0.0) & (xb - xa > 0.0))
    return 0.0 if owns else 1.0


@inline_kernel
def pixel_box_f(x0, y0, x1, y1, x2, y2, r0, r1, r2, r3):
    """``pixel_box`` of float64 coordinates and rectangle: the same integers, as float64."""
    half = SUBPIXEL // 2
    inv = 1.0 / SUBPIXEL
    xmin, xmax = select_min(select_min(x0, x1), x2), select_max(select_max(x0, x1), x2)
    ymin, ymax = select_min(select_min(y0, y1), y2), select_max(select_max(y0, y1), y2)
    return (select_max(np.floor((xmin + (SUBPIXEL - 1 - half)) * inv), r0),
            select_max(np.floor((ymin + (SUBPIXEL - 1 - half)) * inv), r1),
            select_min(np.floor((xmax - half) * inv), r2 - 1.0),
            select_min(np.floor((ymax - half) * inv), r3 - 1.0))


@inline_kernel
def covers_small_box_f(x0, y0, x1, y1, x2, y2, cw, i0, j0, wide, tall):
    """``covers_small_box`` of float64 coordinates and box (cw: 1.0 for clockwise, else
    0.0): the coefficients negated by a factor of -1, each bias flipped as |bias - cw|,
    and "all three edge values >= 0" as their minimum >= 0 (the integer test ORs their
    sign bits)."""
    px = i0 * SUBPIXEL + SUBPIXEL // 2
    py = j0 * SUBPIXEL + SUBPIXEL // 2
    s = 1.0 - 2.0 * cw
    A0, B0 = (y1 - y2) * s, (x2 - x1) * s
    A1, B1 = (y2 - y0) * s, (x0 - x2) * s
    A2, B2 = (y0 - y1) * s, (x1 - x0) * s
    e0 = A0 * (px - x1) + B0 * (py - y1) - abs(edge_bias_f(x1, y1, x2, y2) - cw)
    e1 = A1 * (px - x2) + B1 * (py - y2) - abs(edge_bias_f(x2, y2, x0, y0) - cw)
    e2 = A2 * (px - x0) + B2 * (py - y0) - abs(edge_bias_f(x0, y0, x1, y1) - cw)
    dx0, dx1, dx2 = A0 * SUBPIXEL, A1 * SUBPIXEL, A2 * SUBPIXEL
    dy0, dy1, dy2 = B0 * SUBPIXEL, B1 * SUBPIXEL, B2 * SUBPIXEL
    c00 = select_min(select_min(e0, e1), e2) >= 0.0
    c10 = select_min(select_min(e0 + dx0, e1 + dx1), e2 + dx2) >= 0.0
    c01 = select_min(select_min(e0 + dy0, e1 + dy1), e2 + dy2) >= 0.0
    c11 = select_min(select_min(e0 + dx0 + dy0, e1 + dx1 + dy1), e2 + dx2 + dy2) >= 0.0
    return c00 | (wide & c10) | (tall & c01) | (wide & tall & c11)


@inline_kernel
def select_min(a, b):
    return a if a < b else b


@inline_kernel
def select_max(a, b):
    return a if a > b else b


@inline_kernel
def pixel_box(x0, y0, x1, y1, x2, y2, r0, r1, r2, r3):
    """Pixels (i0, j0, i1, j1) whose centre i*256 + 128 can be inside, within the pixel
    rectangle (r0, r1, r2, r3) (r2, r3 exclusive).  Two-operand selects: a loop over
    faces that calls it vectorises (Python's n-ary min and max do not)."""
    half = SUBPIXEL // 2
    xmin, xmax = select_min(select_min(x0, x1), x2), select_max(select_max(x0, x1), x2)
    ymin, ymax = select_min(select_min(y0, y1), y2), select_max(select_max(y0, y1), y2)
    return (select_max((xmin - half + SUBPIXEL - 1) >> SUBPIXEL_BITS, r0),
            select_max((ymin - half + SUBPIXEL - 1) >> SUBPIXEL_BITS, r1),
            select_min((xmax - half) >> SUBPIXEL_BITS, r2 - 1),
            select_min((ymax - half) >> SUBPIXEL_BITS, r3 - 1))


@inline_kernel
def bbox(x0, y0, x1, y1, x2, y2, rect):
    """``pixel_box`` within rect (4,) int64."""
    return pixel_box(x0, y0, x1, y1, x2, y2, rect[0], rect[1], rect[2], rect[3])


@inline_kernel
def edge_functions(x0, y0, x1, y1, x2, y2):
    """Edge coefficients E_k = A_k * x + B_k * y + C_k (k: edge opposite vertex k) of a
    counter-clockwise triangle, with the fill-rule bias folded into C_k: a sample is
    covered when all three are >= 0."""
    A0, B0 = -(y2 - y1), x2 - x1
    A1, B1 = -(y0 - y2), x0 - x2
    A2, B2 = -(y1 - y0), x1 - x0
    C0 = -(A0 * x1 + B0 * y1) - edge_bias(x1, y1, x2, y2)
    C1 = -(A1 * x2 + B1 * y2) - edge_bias(x2, y2, x0, y0)
    C2 = -(A2 * x0 + B2 * y0) - edge_bias(x0, y0, x1, y1)
    return A0, B0, C0, A1, B1, C1, A2, B2, C2


@inline_kernel
def covers_small_box(x0, y0, x1, y1, x2, y2, cw, i0, j0, wide, tall):
    """Whether a pixel centre of the box of at most 2 x 2 pixels from (i0, j0) (wide: 2
    columns, tall: 2 rows) is inside the triangle, of either winding (cw: clockwise, its
    doubled area < 0), by the fill rule of ``edge_functions``.

    Without branches: a dense mesh has millions of such boxes, and neither their winding
    nor their coverage is predictable.  A clockwise triangle's edges are those of its
    counter-clockwise order reversed: each coefficient negated, and each edge's bias
    flipped (an edge owns the centres on it iff its reverse does not).  The edges are
    evaluated at the first centre relative to their start vertex, and the four centres
    tested at once with the ones outside the box masked."""
    px = i0 * SUBPIXEL + SUBPIXEL // 2
    py = j0 * SUBPIXEL + SUBPIXEL // 2
    flip = np.int64(cw)
    m = -flip                       # 0 or all ones: (v ^ m) - m negates where cw
    A0, B0 = ((y1 - y2) ^ m) - m, ((x2 - x1) ^ m) - m
    A1, B1 = ((y2 - y0) ^ m) - m, ((x0 - x2) ^ m) - m
    A2, B2 = ((y0 - y1) ^ m) - m, ((x1 - x0) ^ m) - m
    e0 = A0 * (px - x1) + B0 * (py - y1) - (edge_bias(x1, y1, x2, y2) ^ flip)
    e1 = A1 * (px - x2) + B1 * (py - y2) - (edge_bias(x2, y2, x0, y0) ^ flip)
    e2 = A2 * (px - x0) + B2 * (py - y0) - (edge_bias(x0, y0, x1, y1) ^ flip)
    dx0, dx1, dx2 = A0 * SUBPIXEL, A1 * SUBPIXEL, A2 * SUBPIXEL
    dy0, dy1, dy2 = B0 * SUBPIXEL, B1 * SUBPIXEL, B2 * SUBPIXEL
    c00 = (e0 | e1 | e2) >= 0
    c10 = ((e0 + dx0) | (e1 + dx1) | (e2 + dx2)) >= 0
    c01 = ((e0 + dy0) | (e1 + dy1) | (e2 + dy2)) >= 0
    c11 = ((e0 + dx0 + dy0) | (e1 + dx1 + dy1) | (e2 + dx2 + dy2)) >= 0
    return c00 | (wide & c10) | (tall & c01) | (wide & tall & c11)
