"""Scan conversion: the fill rule (pixel centres, left/bottom-inclusive tie-break),
watertight coverage of shared edges, the depth test, thread independence, culling.

Window coordinates are GL's: y up, pixel (i, j) covers [i, i+1) x [j, j+1) with its
centre at (i + 0.5, j + 0.5); ``coverage`` returns rows bottom first.  ``Frame`` arrays
are top row first.
"""
import math
import platform

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import speculum as sp
from speculum.core.color import to_u8
from speculum.raster.scan import coverage, first_cover

SUB = 256          # the rasterizer's sub-pixel grid (1/256 pixel)
HYP = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# ---------------------------------------------------------------------- helpers
def snap(a):
    """Window coordinates snapped to the 1/256-pixel grid, as the rasterizer does."""
    return np.floor(np.asarray(a, dtype=np.float64) * SUB + 0.5) / SUB


def centres(width, height):
    """Pixel-centre coordinates (px, py), each (height, width), row 0 = window row 0."""
    px, py = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    return px, py


def segment_distance(px, py, a, b):
    """Distance of the points (px, py) to the segment a-b."""
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    if L2 == 0:
        return np.hypot(px - ax, py - ay)
    t = np.clip(((px - ax) * dx + (py - ay) * dy) / L2, 0.0, 1.0)
    return np.hypot(px - (ax + t * dx), py - (ay + t * dy))


def polygon_inside(px, py, poly):
    """Even-odd point-in-polygon test (float64) and the distance to the boundary."""
    poly = np.asarray(poly, dtype=np.float64)
    n = len(poly)
    inside = np.zeros(px.shape, bool)
    dist = np.full(px.shape, np.inf)
    for k in range(n):
        (ax, ay), (bx, by) = poly[k], poly[(k + 1) % n]
        dist = np.minimum(dist, segment_distance(px, py, (ax, ay), (bx, by)))
        crosses = (ay > py) != (by > py)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = ax + (py - ay) * (bx - ax) / (by - ay)
        inside ^= crosses & (px < xint)
    return inside, dist


def reference_coverage(tri, width, height):
    """Independent fill-rule reference for one triangle, exact in integers: a centre p is
    covered when p + (e, e^2) is strictly inside the triangle for an infinitesimal e > 0
    (equivalent to: centres on a left or bottom edge are in, on a right or top edge out)."""
    s = np.floor(np.asarray(tri, dtype=np.float64) * SUB + 0.5).astype(np.int64)
    x, y = s[:, 0], s[:, 1]
    area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0])
    out = np.zeros((height, width), np.int32)
    if area == 0:
        return out
    order = [0, 1, 2] if area > 0 else [0, 2, 1]
    X, Y = np.meshgrid(np.arange(width, dtype=np.int64) * SUB + SUB // 2,
                       np.arange(height, dtype=np.int64) * SUB + SUB // 2)
    ok = np.ones((height, width), bool)
    for k in range(3):
        a, b = order[k], order[(k + 1) % 3]
        dx, dy = x[b] - x[a], y[b] - y[a]
        E = dx * (Y - y[a]) - dy * (X - x[a])
        # on the line: the sign of dE/de = -dy * 1 + dx * e  (first non-zero term)
        on_ok = (-dy > 0) or (dy == 0 and dx > 0)
        ok &= (E > 0) | ((E == 0) & on_ok)
    out[ok] = 1
    return out


def unlit_scene(background=(0.0, 0.0, 0.0)):
    return sp.Scene(background=background)


def window(a):
    """Frame array (top row first) -> window order (bottom row first)."""
    return np.asarray(a)[::-1]


# ---------------------------------------------------------------------- strategies
def coord(lo, hi):
    """A coordinate that is often a multiple of 0.5 (pixel centres and corners)."""
    return st.one_of(st.integers(int(math.ceil(2 * lo)), int(math.floor(2 * hi))).map(lambda k: k / 2),
                     st.floats(lo, hi, allow_nan=False, allow_infinity=False))


@st.composite
def fans(draw):
    """(centre, ring, snapped?) : a ring of k points sorted by angle around the centre."""
    k = draw(st.integers(3, 12))
    cx, cy = draw(coord(16, 48)), draw(coord(16, 48))
    phase = draw(st.floats(0, 2 * np.pi))
    u = np.array(draw(st.lists(st.floats(0, 1), min_size=k, max_size=k)))
    r = np.array(draw(st.lists(st.floats(0.6, 22), min_size=k, max_size=k)))
    on_grid = np.array(draw(st.lists(st.booleans(), min_size=k, max_size=k)))
    ang = phase + (np.arange(k) + u) * 2 * np.pi / k
    ring = np.stack([cx + r * np.cos(ang), cy + r * np.sin(ang)], -1)
    ring[on_grid] = np.round(ring[on_grid] * 2) / 2
    ring = np.clip(ring, 0, 64)
    return np.array([cx, cy]), ring, draw(st.booleans())


def fan_is_valid(c, ring):
    """Every fan triangle counter-clockwise or degenerate, winding once around c."""
    s = np.floor(np.vstack([c, ring]) * SUB + 0.5).astype(np.int64)
    c, ring = s[0], s[1:]
    d = ring - c
    if np.any(np.all(d == 0, axis=1)):
        return False
    dn = np.roll(d, -1, axis=0)
    cross = d[:, 0] * dn[:, 1] - d[:, 1] * dn[:, 0]
    dot = d[:, 0] * dn[:, 0] + d[:, 1] * dn[:, 1]
    if np.any(cross < 0):
        return False
    total = np.arctan2(cross.astype(float), dot.astype(float)).sum()
    return abs(total - 2 * np.pi) < 1e-6


@st.composite
def quad_grids(draw):
    """A jittered lattice of nx x ny convex cells covering [x0, x1] x [y0, y1]."""
    nx, ny = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    x0, y0 = draw(coord(-6, 24)), draw(coord(-6, 24))
    x1 = x0 + draw(st.one_of(st.integers(8 * nx, 90).map(lambda k: k / 2), st.floats(4 * nx, 46)))
    y1 = y0 + draw(st.one_of(st.integers(8 * ny, 90).map(lambda k: k / 2), st.floats(4 * ny, 46)))
    cw, ch = (x1 - x0) / nx, (y1 - y0) / ny
    X = x0 + np.arange(nx + 1)[None, :] * cw + np.zeros((ny + 1, 1))
    Y = y0 + np.arange(ny + 1)[:, None] * ch + np.zeros((1, nx + 1))
    jx = np.array(draw(st.lists(st.floats(-0.15, 0.15), min_size=X.size, max_size=X.size))).reshape(X.shape)
    jy = np.array(draw(st.lists(st.floats(-0.15, 0.15), min_size=X.size, max_size=X.size))).reshape(X.shape)
    grid = np.array(draw(st.lists(st.booleans(), min_size=X.size, max_size=X.size))).reshape(X.shape)
    inner_x = np.zeros(X.shape, bool)
    inner_x[:, 1:-1] = True          # x free except on the left and right sides
    inner_y = np.zeros(X.shape, bool)
    inner_y[1:-1, :] = True          # y free except on the bottom and top sides
    X = np.where(inner_x, X + jx * cw, X)
    Y = np.where(inner_y, Y + jy * ch, Y)
    X = np.where(inner_x & grid, np.round(X * 2) / 2, X)
    Y = np.where(inner_y & grid, np.round(Y * 2) / 2, Y)
    diag = np.array(draw(st.lists(st.booleans(), min_size=nx * ny, max_size=nx * ny)))
    tris = []
    for j in range(ny):
        for i in range(nx):
            a = (X[j, i], Y[j, i])
            b = (X[j, i + 1], Y[j, i + 1])
            c = (X[j + 1, i + 1], Y[j + 1, i + 1])
            d = (X[j + 1, i], Y[j + 1, i])
            if diag[j * nx + i]:
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    tris = np.array(tris, dtype=np.float64)
    flip = np.array(draw(st.lists(st.booleans(), min_size=len(tris), max_size=len(tris))))
    return (x0, y0, x1, y1), tris, flip


def signed_areas(tris):
    s = np.floor(np.asarray(tris) * SUB + 0.5).astype(np.int64)
    x, y = s[..., 0], s[..., 1]
    return (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (y[:, 1] - y[:, 0]) * (x[:, 2] - x[:, 0])


# ---------------------------------------------------------------------- 1. fans
@settings(max_examples=80, **HYP)
@given(fans())
def test_fan_covers_its_polygon_exactly_once(fan):
    c, ring, snapped = fan
    assume(fan_is_valid(c, ring))
    W = H = 64
    k = len(ring)
    tris = np.array([[c, ring[i], ring[(i + 1) % k]] for i in range(k)])
    cov = coverage(snap(tris) if snapped else tris, W, H)
    assert cov.shape == (H, W)
    assert cov.min() >= 0 and cov.max() <= 1, "a pixel centre was hit twice"
    px, py = centres(W, H)
    inside, dist = polygon_inside(px, py, snap(ring))
    away = dist > 1e-6
    bad = away & (cov != inside)
    assert not bad.any(), (f"{bad.sum()} pixel centres differ from the polygon "
                           f"(first at window {np.argwhere(bad)[0][::-1]})")


# ---------------------------------------------------------------------- 2. quad grids
@settings(max_examples=80, **HYP)
@given(quad_grids())
def test_quad_grid_covers_rectangle_exactly_once_any_orientation(grid):
    (x0, y0, x1, y1), tris, flip = grid
    assume(np.all(signed_areas(tris) > 0))        # jitter kept every cell convex
    W = H = 64
    flipped = tris.copy()
    flipped[flip] = flipped[flip][:, ::-1]
    px, py = centres(W, H)
    sx0, sy0, sx1, sy1 = snap([x0, y0, x1, y1])
    # the union is the rectangle; its left and bottom sides own their centres
    expect = ((px >= sx0) & (px < sx1) & (py >= sy0) & (py < sy1)).astype(np.int32)
    cov = coverage(tris, W, H)
    np.testing.assert_array_equal(cov, expect)
    np.testing.assert_array_equal(coverage(flipped, W, H), expect)


# ---------------------------------------------------------------------- 3. the rule itself
def cover_set(tri, W=10, H=10):
    """Covered pixels as a set of (i, j) window indices, for both windings (which must agree)."""
    tri = np.asarray(tri, dtype=np.float64)
    a = coverage(tri[None], W, H)
    b = coverage(tri[None, ::-1], W, H)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, reference_coverage(tri, W, H))
    return {(int(i), int(j)) for j, i in np.argwhere(a)}


def test_left_edge_through_centres_is_included():
    # vertical edge x = 2.5 on the triangle's left, through the centres of column 2
    s = cover_set([(2.5, 0.2), (7.3, 3.1), (2.5, 6.0)])
    assert {(2, j) for j in range(6)} <= s
    assert not any(i < 2 for i, _ in s)


def test_right_edge_through_centres_is_excluded():
    s = cover_set([(5.5, 0.2), (5.5, 6.0), (0.7, 3.1)])
    assert not any(i >= 5 for i, _ in s)
    assert {(4, j) for j in (2, 3)} <= s           # the column just left of it is in


def test_bottom_edge_through_centres_is_included():
    s = cover_set([(0.2, 2.5), (6.0, 2.5), (3.1, 7.3)])
    assert {(i, 2) for i in range(6)} <= s
    assert not any(j < 2 for _, j in s)


def test_top_edge_through_centres_is_excluded():
    s = cover_set([(0.2, 5.5), (3.1, 0.7), (6.0, 5.5)])
    assert not any(j >= 5 for _, j in s)
    assert {(i, 4) for i in (2, 3)} <= s


@pytest.mark.parametrize("tri, covered", [
    # leftmost vertex on (2.5, 2.5): both edges there are left edges -> in
    ([(2.5, 2.5), (6.2, 0.3), (6.2, 5.1)], True),
    # rightmost vertex: its lower edge goes up (a right edge) -> out
    ([(2.5, 2.5), (0.1, 4.7), (0.1, 0.3)], False),
    # apex at the top: out
    ([(2.5, 2.5), (0.3, 0.1), (4.7, 0.1)], False),
    # apex at the bottom (upward wedge does not contain the direction (1, 0+)) -> out
    ([(2.5, 2.5), (4.7, 4.9), (0.3, 4.9)], False),
    # bottom-left corner of a right triangle (bottom edge and left edge meet) -> in
    ([(2.5, 2.5), (6.1, 2.5), (2.5, 6.1)], True),
    # bottom-right corner (bottom edge and right edge) -> out
    ([(2.5, 2.5), (2.5, 6.1), (-1.1, 2.5)], False),
])
def test_vertex_on_a_pixel_centre(tri, covered):
    s = cover_set(tri)
    assert ((2, 2) in s) == covered


def test_vertex_shared_by_a_closed_fan_is_covered_once():
    c = (2.5, 2.5)
    ring = [(4.5, 2.5), (2.5, 4.5), (0.5, 2.5), (2.5, 0.5)]
    tris = np.array([[c, ring[i], ring[(i + 1) % 4]] for i in range(4)])
    cov = coverage(tris, 6, 6)
    assert cov.max() == 1
    assert cov[2, 2] == 1
    # the diamond |x - 2.5| + |y - 2.5| < 2 plus its lower-left boundary
    assert cov.sum() == reference_union_count(tris, 6, 6)


def reference_union_count(tris, W, H):
    return int(sum(reference_coverage(t, W, H) for t in tris).sum())


def test_unit_square_covers_one_pixel():
    sq = [[(3, 4), (4, 4), (4, 5)], [(3, 4), (4, 5), (3, 5)]]
    cov = coverage(sq, 8, 8)
    assert cov.sum() == 1 and cov[4, 3] == 1
    cov = coverage([[(3, 4), (4, 4), (3, 5)], [(4, 4), (4, 5), (3, 5)]], 8, 8)   # other diagonal
    assert cov.sum() == 1 and cov[4, 3] == 1


@pytest.mark.parametrize("diagonal", [0, 1])
def test_square_with_corners_on_pixel_centres(diagonal):
    # [0.5, 2.5]^2: centres with x, y in {0.5, 1.5, 2.5}; x = 0.5 (left) and y = 0.5
    # (bottom) are in, x = 2.5 (right) and y = 2.5 (top) are out -> the 2 x 2 pixels
    # (0..1, 0..1)
    a, b, c, d = (0.5, 0.5), (2.5, 0.5), (2.5, 2.5), (0.5, 2.5)
    tris = [[a, b, c], [a, c, d]] if diagonal == 0 else [[a, b, d], [b, c, d]]
    cov = coverage(tris, 4, 4)
    expect = np.zeros((4, 4), np.int32)
    expect[0:2, 0:2] = 1
    np.testing.assert_array_equal(cov, expect)


@settings(max_examples=60, **HYP)
@given(st.lists(st.tuples(coord(-3, 100), coord(-3, 70)), min_size=3, max_size=3))
def test_single_triangle_matches_exact_reference_across_tiles(pts):
    # 100 x 70 spans several 64 x 64 tiles: bounding boxes, binning and tile edges
    tri = np.array(pts)
    np.testing.assert_array_equal(coverage(tri[None], 100, 70), reference_coverage(tri, 100, 70))


@st.composite
def lane_boundary_triangles(draw):
    """A triangle from a point of a 700 x 500 raster (or just off it) and two offsets,
    each of a size from one class: up to 16 pixels (rows of one or two fixed-lane steps), around
    SMALL_EXTENT = 64 (either side of the int32 bound), or thousands (a face a tile cuts
    to short rows, with edge functions far over int32 there)."""
    x, y = draw(coord(-5, 705)), draw(coord(-5, 505))
    size = draw(st.sampled_from([16.0, 66.0, 4000.0]))
    d = [draw(coord(-size, size)) for _ in range(4)]
    return np.array([(x, y), (x + d[0], y + d[1]), (x + d[2], y + d[3])])


@settings(max_examples=150, **HYP)
@given(lane_boundary_triangles())
def test_visibility_pass_covers_the_reference_centres_around_its_lane_bounds(tri):
    # the visibility pass takes rows of at most 32 pixels of faces under 64 pixels across
    # in one or two steps of 16 int32 lanes: faces of every size around those bounds, and
    # large ones cut by the tiles to short rows, leave exactly the reference's centres
    ids = first_cover(tri[None], 700, 500)
    np.testing.assert_array_equal(ids >= 0, reference_coverage(tri, 700, 500) > 0)
    assert ids.max() <= 0


def test_visibility_pass_keeps_the_first_of_equal_depths():
    # overlapping triangles at one depth: each centre shows the first that covers it
    rng = np.random.default_rng(11)
    tris = np.concatenate([rng.uniform(-10, 150, (30, 1, 2)) + rng.uniform(-40, 40, (30, 3, 2)),
                           rng.uniform(-10, 150, (30, 3, 2))])
    want = np.full((110, 140), -1, np.int32)
    for t in range(len(tris))[::-1]:
        want[reference_coverage(tris[t], 140, 110) > 0] = t
    np.testing.assert_array_equal(first_cover(tris, 140, 110), want)



@pytest.mark.parametrize("W, H", [(512, 512), (200, 131), (64, 64), (70, 3)])
def test_tiles_covered_by_one_triangle_match_the_tile_loop(W, H):
    """A tile that one triangle covers whole while the tile's other triangles miss it is
    written straight to the frame (``scan._covered_tile``); any other goes through the
    tile buffers.  The same triangles drawn twice (the copies at the same depths, which
    LESS rejects) never take the shortcut: ids, depth bits and the faces marked seen
    must be the same either way."""
    from speculum.raster.clip import GUARD_BAND_PX, prepare_triangles
    from speculum.raster.scan import SEEN_PAD, TILE, bin_triangles, raster_visibility
    rng = np.random.default_rng(5)
    # a tilted quad over the whole window (depth varies over it), a small face over part
    # of it, a large face past the window's corner, and part of the window left empty
    clip = np.array([[-1.2, -1.3, 0.2, 1.0], [1.1, -1.2, 0.9, 1.0], [1.2, 1.1, 0.6, 1.0],
                     [-1.1, 0.7, -0.3, 1.0],
                     [0.1, 0.1, -0.9, 1.0], [0.3, 0.15, -0.9, 1.0], [0.2, 0.4, -0.9, 1.0],
                     [0.5, 0.8, -0.5, 1.0], [3.0, 0.9, -0.5, 1.0], [0.9, 3.0, -0.5, 1.0]])
    clip[:, :3] += rng.uniform(-0.01, 0.01, (len(clip), 3))
    faces = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [7, 8, 9]], np.int32)

    def visibility(faces, keep_depth=True):
        F = len(faces)
        R = prepare_triangles(clip, faces, np.ones(F, np.bool_), np.array([0.0, 0.0, W, H]),
                              np.array([0.0, 1.0]), 1.0 + 2.0 * GUARD_BAND_PX / W,
                              1.0 + 2.0 * GUARD_BAND_PX / H, np.array([0, 0, W, H]),
                              fid=np.arange(F, dtype=np.int32) % 4)
        ntx, nty = (W + TILE - 1) // TILE, (H + TILE - 1) // TILE
        tile_start, rxy, rz = bin_triangles(R, ntx, nty, records=True)
        depth = (np.full((H, W), np.nan, np.float32) if keep_depth
                 else np.zeros((0, 0), np.float32))
        ids = np.full((H, W), -7, np.int32)
        seen = np.zeros(F + 1 + SEEN_PAD, np.bool_)
        raster_visibility(tile_start, rxy, rz, R[10], ntx, nty, depth, ids, seen,
                          R[1].shape[0] == 0)
        return ids, depth, np.concatenate([seen[:4] | seen[4:F].reshape(-1, 4).any(axis=0)
                                           if F > 4 else seen[:4], seen[F:F + 1]])

    ids, depth, seen = visibility(faces)
    ids2, depth2, seen2 = visibility(np.concatenate([faces, faces]))
    np.testing.assert_array_equal(ids, ids2)
    np.testing.assert_array_equal(depth.view(np.int32), depth2.view(np.int32))
    np.testing.assert_array_equal(seen, seen2)
    assert (ids >= -1).all() and np.isfinite(depth).all()
    # without a depth buffer (the scene API's draws), a tile whose plane is below 1 at
    # its corners is filled with the face's id: the same ids and faces seen
    ids3, _, seen3 = visibility(faces, keep_depth=False)
    np.testing.assert_array_equal(ids3, ids)
    np.testing.assert_array_equal(seen3, seen)
    if W * H > 4096:
        assert set(np.unique(ids)) >= {0, 1, 3}


@pytest.mark.parametrize("case", ["quad", "triangle", "fan", "dense", "between"])
def test_faces_marked_seen_are_the_faces_left_in_the_ids(case):
    """The visibility pass marks every face it leaves in the id buffer, and the
    background's entry when a pixel shows none, and nothing else: rows of one value,
    of two (a large triangle's edge, the quad's diagonal, a face and the background)
    and of many each have their own way of marking.  Checked against the ids."""
    from speculum.raster.clip import GUARD_BAND_PX, prepare_triangles
    from speculum.raster.scan import SEEN_PAD, TILE, bin_triangles, raster_visibility
    W, H = 256, 192
    rng = np.random.default_rng(11)
    if case == "quad":            # the screen, two faces split along the diagonal
        xy = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)
        faces = np.array([[0, 1, 2], [0, 2, 3]], np.int32)
    elif case == "triangle":      # one face over the background
        xy = np.array([[-0.8, -0.7], [0.9, -0.2], [-0.1, 0.85]])
        faces = np.array([[0, 1, 2]], np.int32)
    elif case == "fan":           # thin faces around a centre, some left off screen
        a = np.linspace(0, 2 * np.pi, 41)[:-1]
        xy = np.concatenate([[[0.05, -0.02]], np.c_[1.6 * np.cos(a), 1.3 * np.sin(a)]])
        faces = np.array([[0, 1 + k, 1 + (k + 1) % 40] for k in range(0, 40, 1) if k % 7],
                         np.int32)
    elif case == "between":
        # faces 1 (left) and 2 (right) end every row of the tile x 128..191 and a strip
        # (faces 0 and 3, split by its diagonal) lies between them inside that tile: the
        # ids between a row's ends are ones whose bits the ends' cover (0 and 3 between 1
        # and 2), so a bitwise test of 'only the two end values' would pass them over
        xy = np.array([[0.1, -3], [0.1, 3], [-3, 0], [0.2, -3], [3, 0], [0.2, 3],
                       [0.1, -1.5], [0.2, -1.5], [0.2, 1.5], [0.1, 1.5]])
        faces = np.array([[6, 7, 8], [0, 1, 2], [3, 4, 5], [6, 8, 9]], np.int32)
        assert TILE == 64 and W == 256    # (the strip, pixels 141..153, in that tile)
    else:                         # many small faces at random depths
        xy = rng.uniform(-1.1, 1.1, (900, 2))
        faces = np.arange(900, dtype=np.int32).reshape(-1, 3)
        xy[faces[:, 1]] = xy[faces[:, 0]] + rng.uniform(-0.15, 0.15, (300, 2))
        xy[faces[:, 2]] = xy[faces[:, 0]] + rng.uniform(-0.15, 0.15, (300, 2))
    clip = np.c_[xy, rng.uniform(-0.5, 0.5, len(xy)), np.ones(len(xy))]
    F = len(faces)
    R = prepare_triangles(clip, faces, np.ones(F, np.bool_), np.array([0.0, 0.0, W, H]),
                          np.array([0.0, 1.0]), 1.0 + 2.0 * GUARD_BAND_PX / W,
                          1.0 + 2.0 * GUARD_BAND_PX / H, np.array([0, 0, W, H]))
    ntx, nty = (W + TILE - 1) // TILE, (H + TILE - 1) // TILE
    tile_start, rxy, rz = bin_triangles(R, ntx, nty, records=True)
    ids = np.full((H, W), -7, np.int32)
    seen = np.zeros(F + 1 + SEEN_PAD, np.bool_)
    raster_visibility(tile_start, rxy, rz, R[10], ntx, nty, np.zeros((0, 0), np.float32),
                      ids, seen, True)
    assert (ids >= -1).all()
    shown = np.unique(ids[ids >= 0])
    np.testing.assert_array_equal(np.nonzero(seen[:F])[0], shown)
    assert seen[F] == (ids == -1).any()
    if case in ("quad", "triangle", "between"):
        assert len(shown) == F          # (what the case is for)


# ---------------------------------------------------------------------- 4. full pipeline
def screen_triangles(mesh, transform, cam, W, H):
    """Window-space (pixels, y up) triangles of a mesh for an orthographic camera."""
    P = cam.projection(W, H, 1.0, 10.0)
    M = P @ cam.eye_from_world @ transform
    p = np.c_[mesh.positions, np.ones(mesh.n_vertices)] @ M.T
    xy = p[:, :2] / p[:, 3:4]
    win = np.stack([(xy[:, 0] + 1) * W / 2, (xy[:, 1] + 1) * H / 2], -1)
    return win[mesh.faces]


@pytest.mark.parametrize("angle, subdiv", [(0.0, (9, 7)), (17.0, (11, 6)), (45.0, (8, 8))])
def test_subdivided_plane_has_no_holes_and_ids_match_faces(angle, subdiv):
    W, H = 80, 64
    mesh = sp.shapes.plane(2.2, 1.7, subdivisions=subdiv)
    xf = sp.rotate(angle, (0, 0, 1)) @ sp.rotate(90, (1, 0, 0))      # facing +z, turned
    scene = unlit_scene()
    scene.add(mesh, sp.Material(diffuse=(1, 1, 1)), transform=xf)
    cam = sp.Camera.orthographic(3.0, eye=(0, 0, 5), near=1.0, far=10.0)
    fr = sp.render(scene, cam, W, H, shading="flat", lighting=False, samples=1)
    fid = window(fr.face_id)
    px, py = centres(W, H)
    # the silhouette, analytically: the rectangle's corners in window space
    tris = screen_triangles(mesh, xf, cam, W, H)
    corners = np.array([[-1.1, 0, 0.85], [1.1, 0, 0.85], [1.1, 0, -0.85], [-1.1, 0, -0.85]])
    P = cam.projection(W, H, 1.0, 10.0) @ cam.eye_from_world @ xf
    c = np.c_[corners, np.ones(4)] @ P.T
    cw = np.stack([(c[:, 0] + 1) * W / 2, (c[:, 1] + 1) * H / 2], -1)
    inside, dist = polygon_inside(px, py, cw)
    away = dist > 1e-6
    assert np.all(fid[away & inside] >= 0), "background pixel inside the silhouette"
    assert np.all(fid[away & ~inside] == -1)
    assert np.all(window(fr.object_id)[fid >= 0] == 0)
    # each covered pixel's face contains that pixel centre
    cov = fid >= 0
    t = tris[fid[cov]]                                   # (N, 3, 2)
    q = np.stack([px[cov], py[cov]], -1)
    a, b, cc = t[:, 0], t[:, 1], t[:, 2]
    cross = lambda u, v: u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    area = cross(b - a, cc - a)
    l0 = cross(cc - b, q - b) / area
    l1 = cross(a - cc, q - cc) / area
    l2 = cross(b - a, q - a) / area
    assert np.all(np.stack([l0, l1, l2]) >= -1e-3), "a pixel got the id of a face that misses it"
    # and every face's own pixels are exactly those of its sub-triangle coverage
    for f in np.unique(fid[cov])[:: max(1, len(np.unique(fid[cov])) // 10)]:
        own = coverage(tris[f][None], W, H).astype(bool)
        np.testing.assert_array_equal(fid == f, own)


@pytest.mark.parametrize("shading", ["gouraud", "phong", "flat"])
def test_transparent_quad_has_uniform_colour_no_double_hits(shading):
    # pixel-aligned: world unit = pixel, the diagonal y = x runs through pixel centres
    W = H = 32
    cam = sp.Camera.ortho(0, W, 0, H, 1.0, 10.0)
    pos = np.array([[4.5, 4.5, -5], [27.5, 4.5, -5], [27.5, 27.5, -5], [4.5, 27.5, -5]])
    for faces in ([[0, 1, 2], [0, 2, 3]], [[0, 1, 3], [1, 2, 3]]):
        scene = unlit_scene(background=(0, 0, 0, 0))
        scene.add(sp.Mesh(pos, faces), sp.Material(diffuse=(1, 1, 1), alpha=0.5))
        fr = sp.render(scene, cam, W, H, shading=shading, lighting=False, samples=1)
        lin = window(fr.linear)
        cov = lin[:, :, 3] > 0
        # centres 4.5..26.5 in x and y (left/bottom in, right/top out): 23 x 23
        assert cov.sum() == 23 * 23
        assert cov[4:27, 4:27].all()
        np.testing.assert_array_equal(lin[cov], np.full((cov.sum(), 4), 0.5, np.float32))


def test_transparent_tilted_quad_in_perspective_uniform():
    W, H = 96, 72
    pos = np.array([[-1.3, -0.9, 0.2], [1.1, -1.2, -0.4], [1.4, 1.0, 0.3], [-0.8, 1.3, -0.2]])
    scene = unlit_scene(background=(0, 0, 0, 0))
    scene.add(sp.Mesh(pos, [[0, 1, 2], [0, 2, 3]]), sp.Material(diffuse=(1, 1, 1), alpha=0.5),
              transform=sp.rotate(35, (1, 0.3, 0)))
    cam = sp.Camera.look_at(eye=(0.3, 0.2, 4), target=(0, 0, 0), fovy=45)
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False, samples=1)
    lin = fr.linear
    cov = lin[:, :, 3] > 0
    assert cov.sum() > 500
    vals = np.unique(lin[cov].reshape(-1, 4), axis=0)
    np.testing.assert_array_equal(vals, np.full((1, 4), 0.5, np.float32))


# ---------------------------------------------------------------------- 5. depth test
def plane_at(z, size, center=(0.0, 0.0), sub=3):
    """A plane facing +z at eye-space depth z (for an identity-view camera)."""
    return sp.shapes.plane(size[0], size[1], subdivisions=sub), \
        sp.translate(center[0], center[1], z) @ sp.rotate(90, (1, 0, 0))


@pytest.mark.parametrize("near_first", [True, False])
def test_nearer_plane_wins_regardless_of_order(near_first):
    W, H = 64, 48
    cam = sp.Camera.ortho(-2, 2, -1.5, 1.5, 0.5, 20.0)
    near_mesh, near_xf = plane_at(-3.0, (2.0, 1.6), (-0.4, 0.1))
    far_mesh, far_xf = plane_at(-6.0, (2.4, 2.0), (0.5, -0.2))
    scene = unlit_scene()
    order = [("near", near_mesh, near_xf), ("far", far_mesh, far_xf)]
    if not near_first:
        order = order[::-1]
    idx = {}
    for k, (name, m, xf) in enumerate(order):
        scene.add(m, sp.Material(diffuse=(1, 0, 0) if name == "near" else (0, 0, 1)), transform=xf)
        idx[name] = k
    fr = sp.render(scene, cam, W, H, shading="flat", lighting=False)
    # pixel centres in eye coordinates (x right, y up; top row first)
    x = -2 + 4 * (np.arange(W) + 0.5) / W
    y = 1.5 - 3 * (np.arange(H) + 0.5) / H
    X, Y = np.meshgrid(x, y)
    in_near = (np.abs(X + 0.4) < 1.0) & (np.abs(Y - 0.1) < 0.8)
    in_far = (np.abs(X - 0.5) < 1.2) & (np.abs(Y + 0.2) < 1.0)
    assert (in_near & in_far).sum() > 100
    np.testing.assert_array_equal(fr.object_id[in_near], idx["near"])
    np.testing.assert_array_equal(fr.object_id[in_far & ~in_near], idx["far"])
    np.testing.assert_array_equal(fr.object_id[~in_near & ~in_far], -1)
    np.testing.assert_array_equal(fr.depth[in_near], np.float32(3.0))
    np.testing.assert_array_equal(fr.depth[in_far & ~in_near], np.float32(6.0))
    assert np.all(np.isposinf(fr.depth[~in_near & ~in_far]))
    np.testing.assert_array_equal(fr.linear[in_near][:, :3], np.tile([1, 0, 0], (in_near.sum(), 1)))


def test_perspective_depth_equals_ray_plane_intersection():
    W, H = 96, 64
    fovy = 50.0
    cam = sp.Camera.look_at(eye=(0.4, 1.1, 3.5), target=(0, 0, 0), up=(0, 1, 0), fovy=fovy)
    xf = sp.rotate(-55, (1, 0.2, 0)) @ sp.rotate(90, (1, 0, 0))   # tilted, facing the eye
    scene = unlit_scene()
    scene.add(sp.shapes.plane(3.0, 3.0, subdivisions=5), sp.Material(), transform=xf)
    fr = sp.render(scene, cam, W, H, shading="flat", lighting=False)
    # the plane in eye space: n . p = d
    M = cam.eye_from_world @ xf
    n = np.linalg.inv(M[:3, :3]).T @ np.array([0, 1, 0.0])
    n /= np.linalg.norm(n)
    d = n @ M[:3, 3]
    tan = math.tan(math.radians(fovy) / 2)
    xn = 2 * (np.arange(W) + 0.5) / W - 1
    yn = 1 - 2 * (np.arange(H) + 0.5) / H
    XN, YN = np.meshgrid(xn, yn)
    ray = np.stack([XN * tan * W / H, YN * tan, -np.ones_like(XN)], -1)
    t = d / (ray @ n)                 # p = t * ray, depth = -p_z = t
    cov = fr.face_id >= 0
    assert cov.sum() > 0.3 * W * H
    np.testing.assert_allclose(fr.depth[cov], t[cov], rtol=1e-4)


# ---------------------------------------------------------------------- 6. threads
def test_thread_count_does_not_change_the_image():
    import numba
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs 2 Numba threads")
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(0.8, 16, 24), sp.Material(diffuse=(0.8, 0.3, 0.2), specular=0.6,
                                                        shininess=30), transform=sp.translate(0, 0.3, 0))
    scene.add(sp.shapes.plane(4, 4, 6), sp.Material(diffuse=(0.5, 0.6, 0.7)),
              transform=sp.translate(0, -0.6, 0))
    scene.add(sp.shapes.cube(0.6), sp.Material(diffuse=(0.2, 0.9, 0.3), alpha=0.5),
              transform=sp.translate(0.9, 0.0, 0.6))
    scene.add(sp.PointLight(position=(2, 3, 4)))
    cam = sp.Camera.look_at(eye=(0.5, 1.5, 4), target=(0, 0, 0), fovy=45)
    frames = [sp.render(scene, cam, 130, 97, shading="phong", threads=n) for n in (1, 2)]
    a, b = frames
    for name in ("linear", "depth", "normal", "face_id", "object_id"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.dtype == y.dtype
        assert x.tobytes() == y.tobytes(), f"{name} differs between 1 and 2 threads"


def _small_gl_frame():
    """A lit GL frame of small draws (a few dozen vertices each): a triangle strip per
    stack of a sphere, a quad behind it, and a blended triangle -> the RGBA image."""
    import math
    import speculum.gl as gl
    ctx = gl.create_context(70, 50)
    try:
        gl.glViewport(0, 0, 70, 50)
        gl.glClearColor(0.1, 0.1, 0.2, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.7, 0.7, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0, 0, -3)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 2.0, 3.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
        for i in range(6):
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            for j in range(11):
                for t in (math.pi * i / 6, math.pi * (i + 1) / 6):
                    p = 2 * math.pi * j / 10
                    x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(0.8 * x, 0.8 * y, 0.8 * z)
            gl.glEnd()
            gl.glFlush()                 # (each strip its own draw)
        gl.glNormal3f(0, 0, 1)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-2, -2), (2, -2), (2, 2), (-2, 2)):
            gl.glVertex3f(x, y, -1.0)
        gl.glEnd()
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.2, 0.9, 0.3, 0.5])
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1, -0.8), (1, -0.6), (0, 0.9)):
            gl.glVertex3f(x, y, 0.9)
        gl.glEnd()
        return np.frombuffer(gl.glReadPixels(0, 0, 70, 50, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                             np.uint8).copy()
    finally:
        gl.make_current(None)


def test_serial_twins_of_the_parallel_kernels_give_the_same_bits(monkeypatch):
    """Below SMALL_WORK vertices or faces the vertex, setup and binning kernels of a draw
    run serially (``core.jit.sized``: their serial twins, the same source).  Frames of
    small meshes, through the scene API in every shading model and through the GL API,
    are the same bits as with every kernel run on the threads."""
    from speculum.core import jit
    from speculum.raster import pipeline
    assert jit.sized(pipeline.setup_seen, jit.SMALL_WORK - 1) is pipeline.setup_seen.serial
    assert jit.sized(pipeline.setup_seen, jit.SMALL_WORK) is pipeline.setup_seen
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(0.8, 8, 12), sp.Material(diffuse=(0.8, 0.3, 0.2), specular=0.6,
                                                       shininess=30))
    scene.add(sp.shapes.plane(4, 4, 2), sp.Material(diffuse=(0.5, 0.6, 0.7)),
              transform=sp.translate(0, -0.6, 0))
    scene.add(sp.shapes.cube(0.6), sp.Material(diffuse=(0.2, 0.9, 0.3), alpha=0.5),
              transform=sp.translate(0.9, 0.0, 0.6))
    scene.add(sp.PointLight(position=(2, 3, 4)))
    scene.add(sp.SpotLight(position=(-2, 2, 2), direction=(1, -1, -1), cutoff=30, exponent=4))
    cam = sp.Camera.look_at(eye=(0.5, 1.5, 4), target=(0, 0, 0), fovy=45)
    assert sum(o.mesh.n_vertices for o in scene.objects) < jit.SMALL_WORK
    from speculum.shading import vertex
    from speculum.raster import scan
    calls = {}

    def counted(name, twin):
        def run(*a):
            calls[name] = calls.get(name, 0) + 1
            return twin(*a)
        return run
    # (the twins that the scene draws and the GL draws must take)
    for owner, name in ((pipeline.setup_seen, "setup_seen"), (scan._bin_fill, "_bin_fill"),
                        (vertex.transform_vertices, "transform_vertices"),
                        (vertex.transform_homogeneous, "transform_homogeneous")):
        monkeypatch.setattr(owner, "serial", counted(name, owner.serial))
    runs = []
    for small in (jit.SMALL_WORK, 0):            # serial twins, then every kernel parallel
        monkeypatch.setattr(jit, "SMALL_WORK", small)
        calls.clear()
        frames = [sp.render(scene, cam, 90, 70, shading=s, flat=f)
                  for s, f in (("flat", "centroid"), ("flat", "provoking"), ("gouraud", "centroid"),
                               ("phong", "centroid"))]
        frames.append(sp.render(scene, cam, 90, 70, shading="gouraud", perspective_correct=False))
        runs.append((frames, _small_gl_frame()))
        if small:
            assert set(calls) == {"setup_seen", "_bin_fill", "transform_vertices",
                                  "transform_homogeneous"}, calls
        else:
            assert not calls, calls
    (a, gl_a), (b, gl_b) = runs
    for x, y in zip(a, b):
        for name in ("rgba", "linear", "depth", "normal", "face_id"):
            u, v = getattr(x, name), getattr(y, name)
            assert u.tobytes() == v.tobytes(), name
    assert gl_a.tobytes() == gl_b.tobytes()
    assert len(np.unique(gl_a.reshape(-1, 4), axis=0)) > 20        # a lit image


# ---------------------------------------------------------------------- 7. culling
def assert_frames_equal(a, b):
    for name in ("linear", "depth", "normal", "face_id", "object_id"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_culling_a_closed_sphere_changes_nothing():
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(1.0, 12, 16), sp.Material(diffuse=(0.7, 0.7, 0.2)))
    scene.add(sp.DirectionalLight(direction=(-1, -1, -1)))
    cam = sp.Camera.look_at(eye=(0.5, 0.8, 4), fovy=40)
    a = sp.render(scene, cam, 64, 64, shading="phong", backface_culling=False)
    b = sp.render(scene, cam, 64, 64, shading="phong", backface_culling=True)
    assert (a.face_id >= 0).sum() > 500
    assert_frames_equal(a, b)


def test_clockwise_triangle_is_culled():
    pos = np.array([[-1.0, -1.0, -5], [1.0, -1.0, -5], [0.0, 1.0, -5]])
    cam = sp.Camera.ortho(-2, 2, -2, 2, 1.0, 10.0)
    for faces, visible_culled in (([[0, 1, 2]], True), ([[0, 2, 1]], False)):
        scene = unlit_scene()
        scene.add(sp.Mesh(pos, faces), sp.Material(diffuse=(1, 1, 1)))
        on = sp.render(scene, cam, 32, 32, shading="flat", lighting=False, backface_culling=True)
        off = sp.render(scene, cam, 32, 32, shading="flat", lighting=False, backface_culling=False)
        assert (off.face_id == 0).sum() > 100
        if visible_culled:
            assert_frames_equal(on, off)
        else:
            assert np.all(on.face_id == -1)
            assert np.all(np.isposinf(on.depth))


def test_mirrored_mesh_still_shows_its_outside_with_culling():
    mesh = sp.shapes.cone(0.7, 1.4, slices=20)
    base = sp.translate(0.4, 0.1, 0) @ sp.rotate(35, (1, 0, 1))
    scene = sp.Scene()
    scene.add(mesh, sp.Material(diffuse=(0.6, 0.6, 0.9)), transform=sp.scale(-1, 1, 1) @ base)
    scene.add(sp.DirectionalLight(direction=(-0.3, -0.5, -1)))
    cam = sp.Camera.look_at(eye=(0.2, 0.6, 4), fovy=40)
    on = sp.render(scene, cam, 64, 64, shading="phong", backface_culling=True)
    off = sp.render(scene, cam, 64, 64, shading="phong", backface_culling=False)
    cov = on.face_id >= 0
    assert cov.sum() > 300
    assert_frames_equal(on, off)
    # the visible surface faces the eye: world normals point towards the camera
    # (eye-space point from the depth along the pixel-centre ray; view vector -p)
    W = H = 64
    tan = math.tan(math.radians(40) / 2)
    X, Y = np.meshgrid(2 * (np.arange(W) + 0.5) / W - 1, 1 - 2 * (np.arange(H) + 0.5) / H)
    p_eye = np.stack([X * tan, Y * tan, -np.ones_like(X)], -1) * on.depth[..., None]
    n_eye = on.normal @ cam.eye_from_world[:3, :3].T
    facing = np.einsum("ij,ij->i", n_eye[cov], -p_eye[cov]) > 0
    assert facing.mean() > 0.97
    # and the same surface as the explicitly mirrored mesh (x -> -x, winding reversed)
    mirrored = sp.Mesh(mesh.positions * [-1, 1, 1], mesh.faces[:, ::-1], mesh.normals * [-1, 1, 1])
    s2 = sp.Scene()
    s2.add(mirrored, sp.Material(diffuse=(0.6, 0.6, 0.9)),
           transform=sp.scale(-1, 1, 1) @ base @ sp.scale(-1, 1, 1))
    s2.add(sp.DirectionalLight(direction=(-0.3, -0.5, -1)))
    ref = sp.render(s2, cam, 64, 64, shading="phong", backface_culling=True)
    assert np.mean((ref.face_id >= 0) == cov) > 0.99
    both = cov & (ref.face_id >= 0)
    np.testing.assert_allclose(on.depth[both], ref.depth[both], rtol=1e-5)
    np.testing.assert_allclose(on.linear[both], ref.linear[both], atol=2e-3)


def test_sliver_with_singular_matrix_is_left_out(monkeypatch):
    """Three collinear points whose snapped window vertices are not collinear: the
    triangle covers a pixel centre, but its M^-1 does not exist.  Setup finds it among
    the visible faces, leaves it out and draws visibility again (the quad behind shows)."""
    from speculum.raster import pipeline
    results = []
    fn = pipeline.setup_seen

    def counted(*a):
        r = fn(*a)
        results.append(r)
        return r
    monkeypatch.setattr(pipeline, "setup_seen", counted)
    p0 = np.array([0.04959369, -0.47244089, 0.5])
    d = np.array([0.63926568, -0.76898595, 0.0])
    quad = np.array([[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]], float)
    pos = np.vstack([quad, [p0 - d, p0, p0 + d]])
    scene = sp.Scene(ambient=(1, 1, 1))
    scene.add(sp.Mesh(pos, [[0, 1, 2], [0, 2, 3], [4, 5, 6]]),
              sp.Material(diffuse=(0, 0, 0), ambient=(0.2, 0.4, 0.6)))
    cam = sp.Camera.look_at(eye=(0, 0, 3), target=(0, 0, 0), fovy=60)
    fr = sp.render(scene, cam, 400, 300, shading="gouraud")
    assert results == [1, 0]                 # found once, then drawn without it
    assert set(np.unique(fr.face_id)) == {-1, 0, 1}
    covered = fr.face_id >= 0
    assert np.abs(fr.linear[covered][:, :3] - [0.2, 0.4, 0.6]).max() < 1e-6


def test_provoking_flat_colour_and_lazy_face_normals():
    """GL's flat shading: every pixel of a face has the colour lit at its last vertex
    (read there, not copied per face), and the normal buffer, formed only on request,
    holds the face normals as in centroid mode."""
    scene = sp.Scene()
    mesh = sp.shapes.sphere(1.0, 8, 12)
    scene.add(mesh, sp.Material(diffuse=(0.8, 0.5, 0.3), specular=0.4, shininess=16))
    scene.add(sp.PointLight(position=(2, 3, 4)))
    cam = sp.Camera.look_at(eye=(0, 0, 4))
    prov = sp.render(scene, cam, 80, 60, shading="flat", flat="provoking")
    cent = sp.render(scene, cam, 80, 60, shading="flat", flat="centroid")
    np.testing.assert_array_equal(prov.face_id, cent.face_id)
    np.testing.assert_allclose(prov.normal, cent.normal, atol=1e-6)
    # each face has the colour the reference (scalar) equation gives at its last vertex
    from speculum.lighting.equation import illuminate
    from speculum.lighting.lights import pack_lights
    V = cam.eye_from_world
    lights = pack_lights(scene.lights, V)
    mat = scene.objects[0].material.packed(-1)
    ids = prov.face_id
    for f in np.unique(ids[ids >= 0]):
        v = mesh.faces[f, 2]
        p = V[:3, :3] @ mesh.positions[v] + V[:3, 3]
        n = V[:3, :3] @ mesh.normals[v]
        out = np.zeros(6)
        illuminate(*p, *n, mat, lights, len(lights), scene.ambient, True, 1, out)
        want = np.clip(out[:3] + out[3:], 0, 1)
        got = prov.linear[ids == f][:, :3]
        assert np.abs(got - want).max() < 1e-5, f


def test_interpolated_resolve_matches_the_span_shader(monkeypatch):
    """The resolve for interpolated-only draws (Gouraud; long runs in float32) against
    ``shade_span`` on the same visibility buffer: large triangles with different vertex
    colours, perspective, so that runs are long and barycentrics vary."""
    from speculum.raster import pipeline
    calls = []
    fn = pipeline.resolve_visibility

    def grab(*a):
        calls.append(a)
        return fn(*a)
    monkeypatch.setattr(pipeline, "resolve_visibility", grab)
    pos = np.array([[-1, -1, 0], [1, -1, -0.5], [1, 1, 0.3], [-1, 1, -0.2]], float)
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], float)
    scene = sp.Scene()
    scene.add(sp.Mesh(pos, [[0, 1, 2], [0, 2, 3]], colors=colors), sp.Material())
    cam = sp.Camera.look_at(eye=(0.2, -0.3, 1.1), target=(0, 0, 0), fovy=70)
    sp.render(scene, cam, 300, 200, shading="gouraud", lighting=False)
    ids, vp, background, color, color32, S, interpolated_only = calls[0]
    assert interpolated_only
    no_color32 = np.zeros((0, 0), np.uint32)
    fast = np.empty(ids.shape + (4,), np.float32)
    fn(ids, vp, background, fast, no_color32, S, True)
    span = np.empty_like(fast)
    fn(ids, vp, background, span, no_color32, S, False)
    assert (ids >= 0).mean() > 0.6
    assert np.abs(fast - span).max() < 1e-6


# on the half-pixel grid, so that pixel centres often lie on edges and vertices
HALF = st.integers(1, 9).map(lambda k: k / 2)


@settings(max_examples=200, **HYP)
@given(st.lists(st.tuples(st.one_of(HALF, coord(0.6, 4.4)), st.one_of(HALF, coord(0.6, 4.4))),
                min_size=3, max_size=3))
def test_small_triangles_of_either_winding_match_the_reference(pts):
    """Triangles of a few pixels, whose boxes take setup's branch-free test of at most
    2 x 2 centres (either winding: the clockwise edges are the counter-clockwise ones
    reversed, with their ownership flipped), through the scene path and the GL binning."""
    tri = np.array(pts)
    ref = reference_coverage(tri, 6, 6)
    np.testing.assert_array_equal(coverage(tri[None], 6, 6), ref)
    scene = sp.Scene(ambient=(1, 1, 1))
    scene.add(sp.Mesh(np.c_[tri, np.zeros(3)], [[0, 1, 2]]), sp.Material(ambient=(1, 1, 1)))
    cam = sp.Camera.ortho(0, 6, 0, 6, -1, 1, eye_from_world=np.eye(4))
    fr = sp.render(scene, cam, 6, 6, shading="flat", backface_culling=False)
    np.testing.assert_array_equal(window(fr.face_id) >= 0, ref.astype(bool))


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_unlit_draw_without_vertex_colours_is_each_materials_colour(shading):
    """Unlit, every pixel of an object is its material's colour on the side seen (the
    back material's on back faces, two-sided), exactly: in the float colour and in the
    8-bit image (to_u8 of it), whatever the length of the pixel's run."""
    scene = sp.Scene(two_sided=True)
    front = sp.Material(diffuse=(0.8, 0.3, 0.1))
    back = sp.Material(diffuse=(0.2, 0.5, 0.9))
    scene.add(sp.Mesh(np.array([[-1, -1, 0], [1, -1, -0.5], [1, 1, 0.3], [-1, 1, -0.2]], float),
                      [[0, 1, 2], [0, 2, 3]]), front, back_material=back)
    scene.add(sp.shapes.sphere(stacks=40, slices=40), sp.Material(diffuse=(0.33, 0.66, 0.99)),
              transform=sp.translate(0.3, 0.1, 0.6) @ sp.scale(0.3))
    cam = sp.Camera.look_at(eye=(0.2, -0.3, 1.6), target=(0, 0, 0), fovy=70)
    fr = sp.render(scene, cam, 240, 160, shading=shading, lighting=False)
    fr_back = sp.render(scene, sp.Camera.look_at(eye=(-0.2, 0.3, -1.6), target=(0, 0, 0), fovy=70),
                        240, 160, shading=shading, lighting=False)
    # (from behind, the plane hides the sphere)
    for frame, seen in ((fr, ((0, front), (1, scene.objects[1].material))), (fr_back, ((0, back),))):
        lin = frame.linear
        for obj, mat in seen:
            sel = frame.object_id == obj
            assert sel.sum() > 500
            want = np.float32(np.r_[mat.diffuse[:3], mat.alpha])
            assert (lin[sel] == want).all(), obj
            assert (frame.rgba[sel] == to_u8(want)).all(), obj


# ---------------------------------------------------------------------- 8-bit resolve
def _eight_bit_scene(kind):
    """A scene for each way the resolve writes its pixels: interpolated runs long (a big
    plane) and short (a fine sphere), flat from the centroid or the last vertex, unlit
    vertex colours, per-pixel lighting vectorised and through the span shader (fog, a
    texture, a fractional exponent, separate specular), two-sided back faces, and a
    background with an alpha that is not 0 or 1."""
    scene = sp.Scene(background=(0.31, 0.62, 0.93, 0.27), two_sided=kind == "two_sided",
                     separate_specular=kind == "separate",
                     fog=sp.Fog("linear", (0.4, 0.5, 0.6), 2.0, 7.0) if kind == "fog" else None)
    tex = None
    if kind == "texture":
        u, v = np.meshgrid(np.linspace(0, 1, 8), np.linspace(0, 1, 8))
        tex = sp.Texture(np.dstack([u, v, 1 - u]), filter="bilinear")
    shin = 12.5 if kind == "fractional" else 24
    plane = sp.shapes.plane(3, 3, 3)
    if kind == "vertex_colors":
        cols = np.random.default_rng(3).uniform(0, 1, (len(plane.positions), 4))
        cols[:, 3] = 1.0                    # (an alpha below 1 would make it transparent)
        plane = sp.Mesh(plane.positions, plane.faces, plane.normals, colors=cols)
    scene.add(plane, sp.Material(diffuse=(0.3, 0.7, 0.5), specular=0.5, shininess=shin,
                                 texture=tex),
              transform=sp.rotate(80 if kind == "two_sided" else -60, (1, 0, 0)))
    scene.add(sp.shapes.sphere(0.6, 40, 60), sp.Material(diffuse=(0.9, 0.4, 0.2), specular=0.8,
                                                         shininess=shin),
              transform=sp.translate(0.4, 0.5, 0.2))
    scene.add(sp.PointLight(position=(1.5, 2, 3), attenuation=(1, 0.1, 0.02)))
    scene.add(sp.DirectionalLight(direction=(0.3, -1, -0.4), diffuse=0.6))
    return scene



def _float_colour_draws(monkeypatch):
    """Until monkeypatch.undo(), the scene API's draws resolve into the float colour
    buffer, as before the 8-bit resolve (the reference the 8-bit image is checked by)."""
    import sys
    render_module = sys.modules["speculum.render"]       # (speculum.render is the function)
    draw = render_module.draw
    monkeypatch.setattr(render_module, "draw", lambda *a, **k: draw(*a, **dict(k, rgba8=False)))


@pytest.mark.parametrize("eight_bit", [True, False])
def test_a_plane_under_a_directional_light_has_one_colour(eight_bit, monkeypatch):
    """Gouraud shading of a plane lit by a directional light, seen by an infinite viewer:
    every vertex has the same colour, so every pixel has exactly that colour (GL's
    interpolation of equal values), ka Ia + kd Id cos 45 here, in every run of every
    row (the resolve fills a run whose face has one colour; interpolating in float32
    would wander by an ulp along a long run)."""
    if not eight_bit:
        _float_colour_draws(monkeypatch)
    scene = sp.Scene(ambient=(0.2, 0.2, 0.2))
    kd, ka = np.array([0.8, 0.55, 0.3]), np.array([0.5, 0.4, 0.3])
    # the plane (normal +y) turned 60 degrees towards the eye, seen in perspective (its
    # depth varies along the rows), the light 45 degrees from its normal
    tilt = sp.rotate(60, (1, 0, 0))
    scene.add(sp.shapes.plane(12.0, 12.0, subdivisions=3),
              sp.Material(ambient=ka, diffuse=kd, specular=(0, 0, 0)), transform=tilt)
    scene.add(sp.DirectionalLight(direction=-(tilt[:3, :3] @ (0, 1, 1))))
    fr = sp.render(scene, sp.Camera.look_at(eye=(0, 0, 3), target=(0, 0, 0), fovy=60), 300, 200,
                   shading="gouraud")
    assert (fr._rgba8 is not None) == eight_bit
    covered = fr.face_id >= 0
    assert covered.all()
    want = 0.2 * ka + kd / math.sqrt(2)
    assert np.array_equal(np.unique(fr.rgba[covered][:, :3], axis=0), to_u8(want)[None])
    if not eight_bit:
        values = np.unique(fr.linear[covered], axis=0)
        assert len(values) == 1
        np.testing.assert_allclose(values[0], list(want) + [1.0], rtol=1e-6)


def test_an_opaque_gouraud_surface_has_alpha_exactly_one(monkeypatch):
    """The three vertices of an opaque face have alpha 1, so every pixel has alpha 1
    exactly (interpolating equal values), in the float colour and the 8-bit image, also
    where the colours vary (a point light near a tilted plane, in perspective)."""
    scene = sp.Scene(ambient=(0.2, 0.2, 0.2))
    scene.add(sp.shapes.plane(12.0, 12.0, subdivisions=2), sp.Material(),
              transform=sp.rotate(60, (1, 0, 0)))
    scene.add(sp.PointLight(position=(0.3, 0.5, 1.0)))
    cam = sp.Camera.look_at(eye=(0, 0, 3), target=(0, 0, 0), fovy=60)
    eight = sp.render(scene, cam, 300, 200, shading="gouraud")
    assert eight._rgba8 is not None
    _float_colour_draws(monkeypatch)
    flt = sp.render(scene, cam, 300, 200, shading="gouraud")
    monkeypatch.undo()
    covered = flt.face_id >= 0
    assert covered.all() and len(np.unique(flt.linear[..., 0])) > 100   # colours vary
    assert (flt.linear[..., 3] == 1.0).all()
    assert (eight.rgba[..., 3] == 255).all()

EIGHT_BIT_CASES = [("gouraud", "plain"), ("flat", "plain"), ("flat_provoking", "plain"),
                   ("gouraud", "vertex_colors"), ("unlit", "vertex_colors"),
                   ("phong", "plain"), ("phong", "fog"), ("phong", "texture"),
                   ("phong", "fractional"), ("phong", "separate"), ("phong", "two_sided"),
                   ("gouraud", "two_sided")]


def _render_case(shading, kind, monkeypatch=None, float_only=False):
    if float_only:       # the draw as before the 8-bit resolve: the float buffer, converted
        _float_colour_draws(monkeypatch)
    cam = sp.Camera.look_at(eye=(0.3, 1.2, 3.6), target=(0, 0, 0), fovy=50)
    fr = sp.render(_eight_bit_scene(kind), cam, 161, 113,
                   shading="flat" if shading.startswith("flat") else
                   "gouraud" if shading == "unlit" else shading,
                   flat="provoking" if shading == "flat_provoking" else "centroid",
                   lighting=shading != "unlit")
    if float_only:
        monkeypatch.undo()
    return fr


@pytest.mark.parametrize("shading,kind", EIGHT_BIT_CASES)
def test_the_8bit_resolve_writes_to_u8_of_the_float_colour(shading, kind, monkeypatch):
    """A frame resolved straight into 8 bits has the bytes that NumPy's to_u8 makes of the
    float colour of the same frame resolved into floats, which in turn equals (bit for
    bit) the float colour the 8-bit frame shades on access."""
    from speculum.core.color import to_u8
    direct = _render_case(shading, kind)
    assert direct._rgba8 is not None, "the frame did not take the 8-bit resolve"
    ref = _render_case(shading, kind, monkeypatch, float_only=True)
    assert ref._rgba8 is None
    covered = (ref.face_id >= 0).mean()
    assert 0.2 < covered < 0.95                      # surfaces and background both
    want = to_u8(ref.linear)
    got = direct.rgba
    assert got.dtype == np.uint8 and got.shape == (113, 161, 4)
    assert np.array_equal(got, want), np.argwhere(np.any(got != want, axis=2))[:5]
    assert np.array_equal(direct.color, want[:, :, :3]) and direct.color.flags.c_contiguous
    assert direct.linear.tobytes() == ref.linear.tobytes()
    assert direct.alpha.tobytes() == ref.alpha.tobytes()
    assert np.array_equal(direct.face_id, ref.face_id)


@pytest.mark.parametrize("W", [61, 64, 7])
def test_the_8bit_resolve_of_runs_that_end_the_row(W, monkeypatch):
    """A Gouraud plane over the whole window, cut by its diagonal: each row is two runs,
    the second ending at the row's last pixel, of every length from 0 to W.  The 8-bit
    resolve steps its vector loop over a multiple of 8 pixels: past a run's end where the
    row has room (the next run writes those pixels again), else with a last step that
    overlaps the one before, or pixel by pixel for a run under 8 pixels at the row's
    end.  Every pixel must still be to_u8 of the float colour.  (Orthographic: each face
    is at one w, so the long runs take their 1 / s once, ``passes._constant_sum``.)"""
    scene = sp.Scene(background=(0.0, 0.0, 0.0, 1.0))
    scene.add(sp.shapes.plane(4, 4), sp.Material(diffuse=(0.8, 0.6, 0.3), specular=0.6,
                                                 shininess=20),
              transform=sp.rotate(70, (1, 0, 0)) @ sp.rotate(15, (0, 0, 1)))
    scene.add(sp.PointLight(position=(0.5, 0.8, 1.5), attenuation=(1, 0.2, 0.1)))
    cam = sp.Camera.orthographic(1.2, eye=(0, 0, 5), near=1.0, far=10.0)
    H = 23
    direct = sp.render(scene, cam, W, H, shading="gouraud")
    assert direct._rgba8 is not None, "the frame did not take the 8-bit resolve"
    assert (direct.face_id >= 0).all()                # the plane covers the window
    _float_colour_draws(monkeypatch)
    ref = sp.render(scene, cam, W, H, shading="gouraud")
    monkeypatch.undo()
    assert ref._rgba8 is None
    ends = [(row != row[-1]).nonzero()[0] for row in ref.face_id]
    lengths = {W - (e[-1] + 1 if len(e) else 0) for e in ends}
    assert len(lengths) > min(W, H) // 2               # rows end with runs of many lengths
    assert np.array_equal(direct.rgba, to_u8(ref.linear))


def test_a_run_takes_its_reciprocal_once_only_where_every_pixel_has_the_same_sum():
    """``_constant_sum(S0, Sn, n)``: true only where float32 S0 + Sn k is S0 for every
    k < n, the condition under which the long-run loop divides once for the run."""
    from speculum.raster.passes import _constant_sum
    rng = np.random.default_rng(5)
    f4 = np.float32
    k = np.arange(512, dtype=np.float32)
    taken = 0
    for _ in range(400):
        S0 = f4(rng.uniform(0.1, 3.0) * rng.choice([-1, 1]))
        Sn = f4(S0 * rng.choice([1e-12, 1e-10, 5e-10, 1e-9, 1e-7]) * rng.uniform(-1, 1))
        n = int(rng.integers(32, 513))
        if _constant_sum(S0, Sn, n):
            taken += 1
            assert (S0 + Sn * k[:n] == S0).all(), (S0, Sn, n)
    assert 50 < taken < 400                     # both answers occur
    assert not _constant_sum(f4(0.0), f4(0.0), 64)
    assert not _constant_sum(f4(1.0), f4(np.nan), 64)
    assert not _constant_sum(f4(1.0), f4(1e-6), 64)      # a perspective face's change


def test_a_frame_shades_its_float_colour_from_its_own_draw():
    """The float colour of a frame resolved into 8 bits is shaded when first read, after
    other frames have reused the pipeline's memory: it is still this frame's."""
    from speculum.core.color import to_u8
    cam = sp.Camera.look_at(eye=(0.3, 1.2, 3.6), target=(0, 0, 0), fovy=50)
    first = sp.render(_eight_bit_scene("plain"), cam, 161, 113, shading="phong")
    image = first.rgba
    for kind in ("fog", "two_sided", "vertex_colors"):       # same size, other contents
        sp.render(_eight_bit_scene(kind), cam, 161, 113, shading="gouraud").rgba
    assert np.array_equal(to_u8(first.linear), image)
    assert np.array_equal(first.rgba, image)


def test_what_keeps_the_float_resolve():
    """Transparent surfaces (blended into the float colour), sRGB output and
    supersampling make their 8-bit image from the float colour, as before."""
    from speculum.core.color import srgb_encode, to_u8
    cam = sp.Camera.look_at(eye=(0.3, 1.2, 3.6), target=(0, 0, 0), fovy=50)
    glass = _eight_bit_scene("plain")
    glass.add(sp.shapes.cube(0.8), sp.Material(diffuse=(0.2, 0.3, 0.9), alpha=0.4))
    for scene, kw in ((glass, {}), (_eight_bit_scene("plain"), dict(output="srgb")),
                      (_eight_bit_scene("plain"), dict(samples=4))):
        fr = sp.render(scene, cam, 64, 48, shading="phong", **kw)
        assert fr._rgba8 is None
        rgb = fr.linear[:, :, :3]
        want = to_u8(srgb_encode(rgb) if kw.get("output") == "srgb" else rgb)
        assert np.array_equal(fr.color, want)


def test_work_is_dealt_out_over_the_whole_image():
    """``spread`` is a permutation that gives each thread's contiguous block of prange
    iterations items from the whole range; ``band_rows`` gives every row to one band,
    in blocks of neighbouring rows."""
    import numba
    from speculum.core.jit import SPREAD_GROUPS, _spread, band_rows, dealt
    for n in list(range(1, 260)) + [1000, 4097]:
        items = [_spread(k, n) for k in range(n)]
        assert sorted(items) == list(range(n))
        if n >= 4 * SPREAD_GROUPS or n in (8, 16, 32, 64):
            # two threads, each a half of the iterations: each has items from every
            # quarter of the range
            for half in (items[:n // 2], items[n // 2:]):
                assert {4 * i // n for i in half} == {0, 1, 2, 3}
        elif 4 <= n <= SPREAD_GROUPS:
            # (one item a group) and from both halves
            for half in (items[:n // 2], items[n // 2:]):
                assert {2 * i // n for i in half} == {0, 1}
    # the 8 x 8 tiles of a 512 x 512 frame, row-major (prange over tile groups): each of
    # two threads gets half of every row of tiles, each of four a quarter
    tiles = np.array([dealt(g, 64) for g in range(64)])
    for parts in (2, 4):
        for block in np.split(tiles, parts):
            assert np.array_equal(np.bincount(block // 8, minlength=8), np.full(8, 8 // parts))

    @numba.njit
    def rows_of(band, n_bands, H):
        return band_rows(band, n_bands, H)

    for H in (1, 7, 63, 64, 65, 255, 256, 512, 1080, 2161):
        n_bands = min(H, 64)
        bands = [rows_of(b, n_bands, H) for b in range(n_bands)]
        every = np.concatenate(bands)
        assert np.array_equal(np.sort(every), np.arange(H))
        first_half = np.concatenate(bands[:n_bands // 2]) if n_bands > 1 else every
        if H >= 512:
            # the first half of the bands (one of two threads) holds rows from every
            # quarter of the image, and its rows come in blocks of neighbours
            assert set(4 * first_half // H) == {0, 1, 2, 3}
            assert np.all(np.diff(bands[0])[: max(1, H // 256) - 1] == 1)


# packed single-precision compares / selects / int32 max, and packed integer compares
# (SSE, AVX and AVX-512 forms: AVX-512 compares into mask registers, vpcmpgtq for the
# edge tests, and selects by masked moves or vblendmps): a vectorised depth-test loop has
# them, the scalar one only ucomiss and branches or cmov
_PACKED = r"^\s+v?(cmp\w*ps|blendvps|blendmps|pblendmd|pmaxsd|pcmpgt[dq]|pcmpn?(eq|lt|le)[dq])\s"


def _function_asm(asm, name):
    """The machine code of the functions named ``name`` in an assembly listing: not the
    Python wrapper, nor the copies of other kernels linked into the same library."""
    import re
    blocks = re.split(r"^(?=_Z\S+:)", asm, flags=re.M)
    return "\n".join(b for b in blocks
                     if re.match(rf"_Z\S*{len(name)}{name}\S*:", b) and "cpython" not in b[:200])


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="checks x86 vector instructions")
@pytest.mark.parametrize("name", ["_lane_rows", "_draw_records", "_interval_row"])
@pytest.mark.parametrize("ranked", [None, 1])
def test_the_scan_row_loops_vectorise_when_first_compiled(name, ranked):
    """The scan's row loops are vector code in the kernel's own compilation, not only in
    the copies a caller's compilation optimises again: a process runs the first copy it
    loads, which after a cache miss is the kernel's own (the scalar loops had made the
    GL sphere's frame 2x as long there).  A fresh, uncached copy of the kernel is
    compiled here and its own machine code searched for packed compares or selects; in
    submission order (ranked None) and in the reordered pass (ranked 1)."""
    import re

    import numba

    from speculum.raster import scan
    fresh = numba.njit(error_model="numpy", nogil=True)(getattr(scan, name).py_func)
    tz = np.ones(scan.TILE * scan.TILE + 64, np.float32)
    tid = np.full(tz.shape, -1, np.int32)
    one = np.int64(1)
    if name == "_lane_rows":
        fresh(one, 0, one, one, one, 0, 0, one, one, one, one, one, one, one, one, one,
              0.5, 0.5, 0.5, np.int32(3), tz, tid, 0, ranked)
    elif name == "_interval_row":
        fresh(one, one, one, one, one, one, one, 0.5, 0.5, one, np.int32(3), tz, tid, 0, ranked)
    else:
        fresh(0, 0, -1, np.zeros((1, scan.RECORD), np.int32), np.zeros((1, 3)),
              np.zeros(4, np.int64), 0, 0, tz, tid, 0, ranked, np.ones(64, np.float32))
    body = _function_asm(fresh.inspect_asm(fresh.signatures[0]), name)
    assert body, "the kernel's own function is in the listing"
    assert len(re.findall(_PACKED, body, re.M)) >= 4


def test_a_crossed_row_covers_exactly_the_pixels_the_edge_tests_cover():
    """``_edge_interval``, three times: the interval of a row where a face's three edge
    functions e + step k are all >= 0 is the set the per-pixel test (e0 | e1 | e2) >= 0
    accepts, for rising, falling and flat edges, zero crossings on a pixel, and edge
    values of a 16384-pixel window's magnitude."""
    from speculum.raster.scan import _edge_interval
    rng = np.random.default_rng(11)
    k = np.arange(64, dtype=np.int64)
    for trial in range(3000):
        n = int(rng.integers(16, 65))
        big = 1 << int(rng.integers(4, 40))
        e = rng.integers(-big, big, 3)
        step = rng.integers(-big // 8 - 1, big // 8 + 2, 3)
        if trial % 5 == 0:
            step[rng.integers(0, 3)] = 0
        if trial % 7 == 0:              # an edge through a pixel centre: e + step k = 0
            c = int(rng.integers(0, n))
            e[0] = -step[0] * c
        lo, hi = 0, n
        for t in range(3):
            lo, hi = _edge_interval(np.int64(e[t]), np.int64(step[t]), lo, hi)
        vals = e[:, None] + step[:, None] * k[None, :n]
        want = np.nonzero((vals >= 0).all(axis=0))[0]
        got = np.arange(lo, hi)
        assert np.array_equal(got, want), (e, step, n, lo, hi)


def _depth_triangles(tri, z, width, height):
    """Window triangles (T, 3, 2) in pixels at depths z (T, 3) as a triangle source
    (``scan._window_triangles`` with depths) and the tile grid."""
    from speculum.raster import scan
    R, ntx, nty = scan._window_triangles(tri, width, height)
    win = R[5]
    win[:, :2] = np.asarray(tri, np.float64).reshape(-1, 2)
    win[:, 2] = np.asarray(z, np.float64).reshape(-1)
    return R, ntx, nty


@pytest.mark.parametrize("func_name", ["DEPTH_LESS", "DEPTH_LEQUAL"])
def test_drawing_one_winding_last_leaves_every_pixel_as_submission_order_does(func_name):
    """``visibility_records`` with reorder draws a tile's faces of one winding first and
    skips those of the other that the stored depths hide: the ids and depth bits must be
    those of the plain pass in submission order, ties included.  Scenes: a closed
    shape's two layers (front faces of one winding over back faces of the other, in
    random order, so that many are skipped), the same triangle submitted twice with
    opposite windings (a tie at every pixel: LESS keeps the first, LEQUAL the second),
    flat faces at three shared depths in random windings, and what the buffers held
    before the draw at those depths too."""
    from speculum.raster import scan
    func = getattr(scan, func_name)
    rng = np.random.default_rng(17)
    W, H = 200, 140
    tris, zs = [], []
    # two layers: a grid of quads split in two, front counter-clockwise at 0.3-0.4, back
    # clockwise at 0.6-0.7 (the shape seen from outside), and a second copy with the
    # windings swapped (seen from inside)
    for swap in (False, True):
        for gy in range(0, H, 9):
            for gx in range(0, W, 11):
                a, b = (gx, gy), (gx + 11, gy)
                c, d = (gx + 11, gy + 9), (gx, gy + 9)
                for (p, q, r) in ((a, b, c), (a, c, d)):
                    for back in (False, True):
                        cw = back != swap
                        t = [p, r, q] if cw else [p, q, r]
                        base = 0.6 if back else 0.3
                        tris.append(t)
                        zs.append(base + rng.uniform(0, 0.1, 3))
    order = rng.permutation(len(tris))
    tris = [tris[i] for i in order]
    zs = [zs[i] for i in order]
    # exact ties: one triangle twice, opposite windings, flat
    for _ in range(40):
        t = rng.uniform(-10, [W + 10, H + 10], (3, 2))
        zf = float(rng.choice([0.25, 0.5]))
        tris += [t, t[[0, 2, 1]]]
        zs += [[zf] * 3, [zf] * 3]
    # flat faces of random windings at three shared depths, large and small
    for _ in range(300):
        c = rng.uniform(0, [W, H])
        t = c + rng.uniform(-1, 1, (3, 2)) * rng.choice([2.0, 8.0, 40.0])
        tris.append(t)
        zs.append([float(rng.choice([0.25, 0.5, 0.75]))] * 3)
    tri = np.array(tris, np.float64)
    z = np.array(zs, np.float64)
    R, ntx, nty = _depth_triangles(tri, z, W, H)
    tile_start, rxy, rz = scan.bin_triangles(R, ntx, nty, records=True)
    assert 0 < rxy[:, scan.CLOCKWISE].sum() < len(rxy)
    skipped = 0
    for k in range(ntx * nty):
        ty0, tx0 = (k // ntx) * scan.TILE, (k % ntx) * scan.TILE
        # what the buffers held before the draw: the far plane, or a shared depth
        before = rng.choice(np.array([1.0, 0.75, 0.5], np.float32), scan.TILE_BUFFER)
        got = []
        for reorder in (False, True):
            tz = before.copy()
            tid = np.full(scan.TILE_BUFFER, -1, np.int32)
            scan.visibility_records(tile_start, rxy, rz, R[10], k, tx0, ty0, tz, tid, func,
                                    reorder)
            got.append((tz, tid))
        np.testing.assert_array_equal(got[0][1], got[1][1], err_msg=f"tile {k} ids")
        np.testing.assert_array_equal(got[0][0].view(np.int32), got[1][0].view(np.int32),
                                      err_msg=f"tile {k} depths")
        # how many records the second winding's pass skips whole: the layers make many
        tz = before.copy()
        tid = np.full(scan.TILE_BUFFER, -1, np.int32)
        q0, q1 = tile_start[k], tile_start[k + 1]
        scan._draw_records(q0, q1, 0, rxy, rz, R[10], tx0, ty0, tz, tid, func, None, tz[:0])
        zfar = np.empty((scan.TILE // scan.HIZ) ** 2, np.float32)
        scan._farthest(tz, zfar)
        for q in range(q0, q1):
            if rxy[q, scan.CLOCKWISE] == 1:
                x0, y0, x1, y1, x2, y2, i0, i1, j0, j1 = scan._tile_box(rxy, R[10], q, tx0, ty0)
                if i0 <= i1 and j0 <= j1:
                    skipped += bool(scan._hidden(rz[q, 0], rz[q, 1], rz[q, 2], i0, i1, j0, j1,
                                                 tx0, ty0, zfar))
    assert skipped > 100


def test_a_face_is_hidden_only_where_every_fragment_fails():
    """``_hidden``: for random planes and boxes against random block depths, whenever it
    says hidden, every pixel centre's depth as the row loops compute it (``depth_at``) is
    farther than the stored depth of its block; and it does say so for a face clearly
    behind."""
    from speculum.raster import scan
    from speculum.raster.edges import SUBPIXEL
    rng = np.random.default_rng(23)
    nb = scan.TILE // scan.HIZ
    said = 0
    for trial in range(3000):
        zfar = rng.uniform(0.2, 0.8, nb * nb).astype(np.float32)
        tx0, ty0 = 64 * int(rng.integers(0, 4)), 64 * int(rng.integers(0, 4))
        i0 = tx0 + int(rng.integers(0, 64))
        j0 = ty0 + int(rng.integers(0, 64))
        i1 = min(tx0 + 63, i0 + int(rng.integers(0, 20)))
        j1 = min(ty0 + 63, j0 + int(rng.integers(0, 20)))
        zx, zy = rng.normal(0, 1e-4, 2) * rng.choice([1e-3, 1.0, 10.0])
        px0, py0 = i0 * SUBPIXEL + SUBPIXEL // 2, j0 * SUBPIXEL + SUBPIXEL // 2
        # a plane through a depth near the blocks' at the box's corner
        zc = float(zfar.max() + rng.normal(0, 0.02)) - zx * px0 - zy * py0
        hid = scan._hidden(zx, zy, zc, i0, i1, j0, j1, tx0, ty0, zfar)
        if not hid:
            continue
        said += 1
        for j in range(j0, j1 + 1):
            zrow = zx * px0 + zy * (j * SUBPIXEL + SUBPIXEL // 2) + zc
            for i in range(i0, i1 + 1):
                zp = scan.depth_at(zrow, i - i0, zx * SUBPIXEL)
                stored = zfar[((j - ty0) // scan.HIZ) * nb + (i - tx0) // scan.HIZ]
                assert zp > stored, (trial, i, j, zp, stored)
    assert said > 100
    zfar = np.full(nb * nb, 0.5, np.float32)
    assert scan._hidden(0.0, 0.0, 0.6, 10, 20, 10, 20, 0, 0, zfar)
    assert not scan._hidden(0.0, 0.0, 0.5, 10, 20, 10, 20, 0, 0, zfar)    # a tie: drawn
