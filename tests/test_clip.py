"""Homogeneous clipping: the near and far planes, geometry behind the eye and at w = 0,
huge triangles and the guard band, and the clipper itself (``classify`` +
``setup_triangles``) against an independent float64 Sutherland-Hodgman reference."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import speculum as sp
from speculum.raster.clip import GUARD_BAND_PX, SUBPIXEL, prepare_triangles
from speculum.raster.scan import coverage, triangle_table

HYP = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# ---------------------------------------------------------------------- helpers
def eye_camera(fovy, near, far):
    """A perspective camera at the origin looking down -z: world = eye space."""
    cam = sp.Camera.look_at(eye=(0, 0, 0), target=(0, 0, -1), up=(0, 1, 0), fovy=fovy,
                            near=near, far=far)
    np.testing.assert_allclose(cam.eye_from_world, np.eye(4), atol=1e-15)
    return cam


def pixel_rays(W, H, fovy):
    """Eye-space ray directions through the pixel centres (top row first), with d_z = -1
    so that the ray parameter is the depth -z_eye."""
    tan = math.tan(math.radians(fovy) / 2)
    xn = 2 * (np.arange(W) + 0.5) / W - 1
    yn = 1 - 2 * (np.arange(H) + 0.5) / H
    XN, YN = np.meshgrid(xn, yn)
    return np.stack([XN * tan * W / H, YN * tan, -np.ones_like(XN)], -1)


def raycast(tri, W, H, fovy, near, far):
    """Reference: pixels whose centre ray hits the triangle at a depth in [near, far]
    (Moller-Trumbore, float64).  Returns (hit mask, depth)."""
    v0, v1, v2 = (np.asarray(v, dtype=np.float64) for v in tri)
    d = pixel_rays(W, H, fovy)
    e1, e2 = v1 - v0, v2 - v0
    pvec = np.cross(d, e2)
    det = pvec @ e1
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / det
        tvec = -v0
        u = (pvec @ tvec) * inv
        qvec = np.cross(tvec, e1)
        v = (d @ qvec) * inv
        t = (qvec @ e2) * inv
    hit = (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= near) & (t <= far) & np.isfinite(t)
    return hit, t


def boundary(mask):
    """Pixels whose 3x3 neighbourhood is not uniform in ``mask`` (the 1-px edge slack)."""
    p = np.pad(mask, 1, mode="edge")
    H, W = mask.shape
    out = np.zeros_like(mask)
    for dj in range(3):
        for di in range(3):
            out |= p[dj:dj + H, di:di + W] != mask
    return out


def assert_region(frame, expect, min_pixels=1):
    """Covered pixels equal the expected mask except within one pixel of its edges."""
    got = frame.face_id >= 0
    bad = (got != expect) & ~boundary(expect)
    assert not bad.any(), f"{bad.sum()} pixels differ away from the edges: {np.argwhere(bad)[:5].tolist()}"
    assert expect.sum() >= min_pixels


def assert_clean(frame):
    """No NaN or inf anywhere, except depth = +inf exactly on the background."""
    assert np.all(np.isfinite(frame.linear))
    assert np.all(np.isfinite(frame.normal))
    cov = frame.face_id >= 0
    assert not np.isnan(frame.depth).any()
    assert np.all(np.isfinite(frame.depth[cov]))
    assert np.all(np.isposinf(frame.depth[~cov]))
    np.testing.assert_array_equal(frame.object_id >= 0, cov)


def render_tri(tri, cam, W, H, **kw):
    scene = sp.Scene()
    scene.add(sp.Mesh(np.asarray(tri, dtype=np.float64), [[0, 1, 2]]), sp.Material(diffuse=(1, 1, 1)))
    kw.setdefault("shading", "flat")
    kw.setdefault("lighting", False)
    return sp.render(scene, cam, W, H, **kw)


# ---------------------------------------------------------------------- 1. near plane
@pytest.mark.parametrize("tri", [
    [(-1.5, -1.0, -3.0), (1.5, -0.8, -2.5), (0.2, 0.6, 1.0)],       # apex behind the eye
    [(-1.2, 0.9, -4.0), (0.3, -1.1, 2.0), (1.4, 0.2, 0.5)],         # two behind
    [(-0.6, -0.5, -0.2), (0.9, -0.4, -6.0), (0.1, 0.8, -0.1)],      # two between eye and near
])
def test_triangle_crossing_the_near_plane(tri):
    W, H, fovy, near, far = 64, 48, 60.0, 0.5, 50.0
    cam = eye_camera(fovy, near, far)
    for pc in (True, False):
        fr = render_tri(tri, cam, W, H, perspective_correct=pc)
        assert_clean(fr)
        hit, t = raycast(tri, W, H, fovy, near, far)
        assert_region(fr, hit, min_pixels=50)
    # depth: the ray-plane depth, never nearer than the near plane (but for the 1/256-px
    # snapping of the clipped vertices: a centre just outside the cut edge extrapolates)
    fr = render_tri(tri, cam, W, H)
    cov = (fr.face_id >= 0) & hit
    np.testing.assert_allclose(fr.depth[cov], t[cov], rtol=1e-4)
    assert fr.depth[fr.face_id >= 0].min() >= near * (1 - 1e-3)


# ---------------------------------------------------------------------- 2. behind / at the eye
def test_triangle_behind_the_eye_renders_nothing():
    cam = eye_camera(60.0, 0.5, 50.0)
    for tri in ([(-1, -1, 2), (1, -1, 2), (0, 1, 3)],          # in front of the eye's back
                [(-1, -1, 0.3), (1, -1, 0.2), (0, 1, 0.4)],     # just behind
                [(-1, -1, -0.2), (1, -1, -0.3), (0, 1, -0.1)]):  # between eye and near plane
        fr = render_tri(tri, cam, 40, 30)
        assert_clean(fr)
        assert np.all(fr.face_id == -1)
        assert np.all(fr.linear[..., :3] == 0)


@pytest.mark.parametrize("tri", [
    [(0.0, 0.0, 0.0), (1.0, -1.0, -3.0), (-1.0, -0.5, -3.0)],     # a vertex at the eye
    [(1.0, 0.5, 0.0), (1.0, -1.0, -3.0), (-1.0, -0.5, -3.0)],     # a vertex at w = 0
    [(1.0, 0.5, 0.0), (-1.0, 0.7, 0.0), (0.0, -1.0, -3.0)],       # two at w = 0
    [(0.0, 0.0, 0.0), (1.0, 0.5, 0.0), (0.0, -1.0, -3.0)],        # eye and w = 0
])
def test_vertex_at_the_eye_or_at_w_zero(tri):
    W, H, fovy, near, far = 48, 40, 70.0, 0.25, 20.0
    cam = eye_camera(fovy, near, far)
    at_eye = not np.any(tri[0])      # the triangle's plane contains the eye: seen edge-on
    for shading in ("flat", "gouraud"):
        fr = render_tri(tri, cam, W, H, shading=shading)
        assert_clean(fr)
        hit, _ = raycast(tri, W, H, fovy, near, far)
        assert_region(fr, hit, min_pixels=0 if at_eye else 100)
        if at_eye:
            assert (fr.face_id >= 0).sum() <= W + H      # at most a line of pixels
    # lit and textured paths divide too: still no NaN
    scene = sp.Scene()
    img = np.random.default_rng(0).random((8, 8, 3))
    scene.add(sp.Mesh(np.array(tri, float), [[0, 1, 2]], uvs=[[0, 0], [1, 0], [0, 1]]),
              sp.Material(texture=sp.Texture(img)))
    scene.add(sp.PointLight(position=(0, 1, 1)))
    for shading in ("flat", "gouraud", "phong"):
        assert_clean(sp.render(scene, cam, W, H, shading=shading))


# ---------------------------------------------------------------------- 3. huge triangles, guard band
def test_huge_triangle_covers_the_whole_view():
    W, H, fovy = 64, 48, 50.0
    cam = eye_camera(fovy, 0.5, 100.0)
    tri = [(-1e6, -1e6, -10.0), (1e6, -1e6, -10.0), (0.0, 1e6, -10.0)]
    fr = render_tri(tri, cam, W, H)
    assert_clean(fr)
    assert np.all(fr.face_id == 0)
    np.testing.assert_allclose(fr.depth, 10.0, rtol=1e-5)


@pytest.mark.parametrize("tri", [
    # one edge of a 1e6 triangle crosses the view: y = 0.2 x + 0.1 at z = -5
    [(-1e6, -2e5 + 0.1, -5.0), (1e6, 2e5 + 0.1, -5.0), (0.0, 1e6, -5.0)],
    # a ground plane y = -1 reaching behind the eye and far beyond the far plane
    [(-1e6, -1.0, -1e6), (1e6, -1.0, -1e6), (0.0, -1.0, 1e6)],
    # a tilted one (normal (0.3, 0.5, 0.8), through (0.5, -0.3, -20)) around the eye
    [(177344.6, -863075.0, 472897.7), (722213.3, 431537.1, -540560.6),
     (-899556.4, 431537.1, 67603.0)],
])
def test_huge_triangles_in_perspective(tri):
    W, H, fovy, near, far = 64, 48, 60.0, 0.5, 100.0
    cam = eye_camera(fovy, near, far)
    fr = render_tri(tri, cam, W, H)
    assert_clean(fr)
    hit, t = raycast(tri, W, H, fovy, near, far)
    assert_region(fr, hit, min_pixels=200)
    cov = (fr.face_id >= 0) & hit
    np.testing.assert_allclose(fr.depth[cov], t[cov], rtol=1e-4)


def point_in_triangle_2d(tri, X, Y):
    (ax, ay), (bx, by), (cx, cy) = tri
    s = np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))
    e = lambda px, py, qx, qy: s * ((qx - px) * (Y - py) - (qy - py) * (X - px))
    return (e(ax, ay, bx, by) >= 0) & (e(bx, by, cx, cy) >= 0) & (e(cx, cy, ax, ay) >= 0)


@pytest.mark.parametrize("far_x", [0.8, 50.0, 200.0, 256.0, 257.5, 400.0, 1e4, 1e6])
def test_triangles_straddling_the_guard_band(far_x):
    # orthographic [-1, 1]^2: eye x, y are NDC; W = 64 puts the guard band at NDC x = 257
    W, H = 64, 48
    cam = sp.Camera.ortho(-1, 1, -1, 1, 0.5, 10.0)
    X, Y = np.meshgrid(2 * (np.arange(W) + 0.5) / W - 1, 1 - 2 * (np.arange(H) + 0.5) / H)
    for tri2 in ([(-0.5, -0.6), (far_x, 0.3), (-0.2, 0.7)],
                 [(-far_x, -0.9), (0.7, -far_x / 3), (0.6, 0.5)],
                 [(0.1, far_x), (-far_x, -far_x), (far_x, -0.2)]):
        tri = [(x, y, -5.0) for x, y in tri2]
        fr = render_tri(tri, cam, W, H)
        assert_clean(fr)
        expect = point_in_triangle_2d(tri2, X, Y)
        assert_region(fr, expect, min_pixels=30)
        np.testing.assert_allclose(fr.depth[fr.face_id >= 0], 5.0, rtol=1e-6)


# ---------------------------------------------------------------------- 4. far plane
def test_object_beyond_far_is_not_drawn():
    cam = eye_camera(60.0, 1.0, 10.0)
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(1.0, 8, 12), sp.Material(), transform=sp.translate(0, 0, -20))
    scene.add(sp.shapes.cube(1.0), sp.Material(), transform=sp.translate(0.2, 0, -10.6))
    fr = sp.render(scene, cam, 48, 48, shading="gouraud", lighting=False)
    assert_clean(fr)
    assert np.all(fr.face_id == -1)


def test_object_straddling_far_is_cut_at_far():
    W, H, fovy, near, far = 64, 64, 50.0, 1.0, 10.0
    cam = eye_camera(fovy, near, far)
    # a floor plane from depth 3 to depth 17, and a sphere around the far plane
    floor = [(-6.0, -1.5, -3.0), (6.0, -1.5, -3.0), (0.0, -1.5, -17.0)]
    fr = render_tri(floor, cam, W, H)
    assert_clean(fr)
    hit, t = raycast(floor, W, H, fovy, near, far)
    hit_all, _ = raycast(floor, W, H, fovy, near, 1e9)
    assert (hit_all & ~hit).sum() > 20           # some of the floor lies beyond far
    assert_region(fr, hit, min_pixels=200)
    assert fr.depth[fr.face_id >= 0].max() <= far * (1 + 1e-5)

    scene = sp.Scene()
    # centre at depth 11: the front surface spans depths 9..11 and is cut where it passes 10
    scene.add(sp.shapes.sphere(2.0, 24, 32), sp.Material(), transform=sp.translate(0.3, 0.2, -11.0))
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False)
    assert_clean(fr)
    cov = fr.face_id >= 0
    assert fr.depth[cov].max() <= far * (1 + 1e-5)
    # drawn: the rays whose first hit is nearer than far (behind the cut the back half
    # is farther still)
    d = pixel_rays(W, H, fovy)
    c = np.array([0.3, 0.2, -11.0])
    dd = np.einsum("ijk,ijk->ij", d, d)
    b = d @ c
    disc = b * b - dd * (c @ c - 4.0)
    front = np.where(disc >= 0, (b - np.sqrt(np.maximum(disc, 0))) / dd, np.inf)
    expect = front <= far
    assert_region(fr, expect, min_pixels=300)
    ok = cov & expect & ~boundary(expect)
    assert (expect & ~boundary(expect)).sum() < 0.8 * (disc >= 0).sum()    # a real cut
    # facets (24 x 32) lie inside the sphere by < 0.03, along rays at most 60 degrees off
    # the normal where depth <= 10
    np.testing.assert_allclose(fr.depth[ok], front[ok], atol=0.08)


# ---------------------------------------------------------------------- 5. the clipper
PLANES = [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0), (2, 1.0), (2, -1.0)]   # w + s * coord >= 0


def sutherland_hodgman(verts, labels):
    """Clip a homogeneous polygon against -w <= x, y, z <= w (float64).  labels[i] names
    the edge from vertex i to vertex i + 1 (an original edge or a clip plane)."""
    verts = [np.asarray(v, dtype=np.float64) for v in verts]
    labels = list(labels)
    for k, (c, s) in enumerate(PLANES):
        if not verts:
            break
        ov, ol = [], []
        n = len(verts)
        for i in range(n):
            p, q = verts[i], verts[(i + 1) % n]
            dp, dq = p[3] + s * p[c], q[3] + s * q[c]
            if dp >= 0:
                ov.append(p)
                ol.append(labels[i])
                if dq < 0:
                    ov.append(p + dp / (dp - dq) * (q - p))
                    ol.append(("plane", k))
            elif dq >= 0:
                ov.append(p + dp / (dp - dq) * (q - p))
                ol.append(labels[i])
        verts, labels = ov, ol
    return verts, labels


def to_window(v, W, H):
    v = np.asarray(v)
    return np.stack([(v[:, 0] / v[:, 3] + 1) * 0.5 * W, (v[:, 1] / v[:, 3] + 1) * 0.5 * H], -1)


def seg_dist(px, py, a, b):
    d = b - a
    L2 = d @ d
    if L2 == 0:
        return np.hypot(px - a[0], py - a[1])
    t = np.clip(((px - a[0]) * d[0] + (py - a[1]) * d[1]) / L2, 0, 1)
    return np.hypot(px - a[0] - t * d[0], py - a[1] - t * d[1])


def reference(clip_tri, W, H):
    """(window polygon (n, 2), edge labels, coverage) of the analytically clipped triangle."""
    verts, labels = sutherland_hodgman(clip_tri, [("edge", 0), ("edge", 1), ("edge", 2)])
    if len(verts) < 3:
        return None, None, np.zeros((H, W), np.int32)
    # a polygon through (or within 1e-6 of) the clip-space origin: no point, no direction
    # (random clip coordinates can do it, P (p, 1) never does: P is invertible)
    scale = max(np.abs(np.asarray(clip_tri)).max(), 1e-300)
    assume(all(v[3] > 1e-6 * scale for v in verts))
    win = to_window(verts, W, H)
    fan = np.array([[win[0], win[k], win[k + 1]] for k in range(1, len(win) - 1)])
    # the polygon is convex: its fan covers each centre once (coverage drops zero areas)
    return win, labels, coverage(fan, W, H)


def run_clipper(clip, faces, W, H):
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int32)
    F = len(faces)
    gx = 1.0 + 2.0 * GUARD_BAND_PX / W
    gy = 1.0 + 2.0 * GUARD_BAND_PX / H
    vp = np.array([0.0, 0.0, float(W), float(H)])
    R = prepare_triangles(clip, faces, np.ones(F, np.bool_), vp, np.array([0.0, 1.0]), gx, gy,
                          np.array([0, 0, W, H]))
    # setup gives each sub-triangle its depth plane z = zx x + zy y + zc (from the unsnapped
    # vertices): evaluate it at the snapped ones, which moves z by at most half a 1/256-px
    # step times the slope
    sx, sy, zp, sface = triangle_table(R)
    sz = zp[:, :1] * sx + zp[:, 1:2] * sy + zp[:, 2:3]
    run_clipper.tolerance = 1e-9 + 0.5 * (np.abs(zp[:, :1]) + np.abs(zp[:, 1:2]))
    return sx, sy, sz, sface


def check_subtriangles(sx, sy, sz, W, H):
    g = GUARD_BAND_PX * SUBPIXEL + 2       # (+ rounding of the intersection, 1/128 px)
    assert np.all(sx >= -g) and np.all(sx <= W * SUBPIXEL + g), "x outside the guard band"
    assert np.all(sy >= -g) and np.all(sy <= H * SUBPIXEL + g), "y outside the guard band"
    assert np.all(np.isfinite(sz))
    tol = run_clipper.tolerance
    assert np.all(sz >= -tol) and np.all(sz <= 1 + tol), "window z outside [0, 1]"
    area = (sx[:, 1] - sx[:, 0]) * (sy[:, 2] - sy[:, 0]) - (sy[:, 1] - sy[:, 0]) * (sx[:, 2] - sx[:, 0])
    assert np.all(area > 0), "a sub-triangle is not counter-clockwise"


def subtri_coverage(sx, sy, W, H):
    if len(sx) == 0:
        return np.zeros((H, W), np.int32)
    return coverage(np.stack([sx, sy], -1) / SUBPIXEL, W, H)


# NDC-like values: mostly near the view, some far beyond the guard band (513 for x at
# W = 64), some on the half-pixel grid (window multiples of 0.5 px when w = 1)
ndc_xy = st.one_of(st.floats(-1.6, 1.6), st.floats(-1.3, 1.3), st.floats(-1.1, 1.1), st.floats(-600, 600),
                   st.integers(-8, 136).map(lambda k: k / 64 - 1), st.sampled_from([-1.0, 1.0, 0.0]))
ndc_z = st.one_of(st.floats(-1.2, 1.2), st.floats(-5, 5), st.sampled_from([-1.0, 1.0, 0.0]))


@st.composite
def clip_vertex(draw):
    w = draw(st.one_of(st.floats(0.1, 4.0), st.floats(-1.5, 4.0), st.sampled_from([0.0, 1.0, -1.0])))
    x, y, z = draw(ndc_xy), draw(ndc_xy), draw(ndc_z)
    s = max(abs(w), 0.05)
    v = np.array([x * s, y * s, z * s, w])
    # (the clip-space origin is no point at all; P (p, 1) never reaches it)
    assume(np.linalg.norm(v) > 1e-2)
    return v


SLACK = 0.01    # px: a re-snapped vertex moves by up to 1/256 px


@settings(max_examples=150, **HYP)
@given(st.lists(clip_vertex(), min_size=3, max_size=3))
def test_clipper_against_sutherland_hodgman(verts):
    W, H = 64, 48
    clip = np.array(verts)
    win, _, ref = reference(clip, W, H)
    sx, sy, sz, sface = run_clipper(clip, [[0, 1, 2]], W, H)
    check_subtriangles(sx, sy, sz, W, H)
    assert np.all(sface == 0)
    got = subtri_coverage(sx, sy, W, H)
    px, py = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    away = np.ones((H, W), bool)
    if win is not None:
        for k in range(len(win)):
            away &= seg_dist(px, py, win[k], win[(k + 1) % len(win)]) > SLACK
    bad = away & (got != ref)
    assert not bad.any(), f"{bad.sum()} centres differ, e.g. window {np.argwhere(bad)[0][::-1]}"


@settings(max_examples=120, **HYP)
@given(st.lists(clip_vertex(), min_size=4, max_size=4))
def test_clipped_shared_edge_is_watertight(verts):
    """Two triangles sharing the edge 0-2 in clip space: after clipping, centres along
    the shared edge are covered exactly once when the triangles do not overlap."""
    W, H = 64, 48
    clip = np.array(verts)
    faces = [[0, 1, 2], [0, 2, 3]]
    for f in faces:
        reference(clip[f], W, H)             # (rejects a polygon through the clip origin)
    sx, sy, sz, sface = run_clipper(clip, faces, W, H)
    check_subtriangles(sx, sy, sz, W, H)
    got = subtri_coverage(sx, sy, W, H)
    px, py = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    away = np.ones((H, W), bool)           # away from the union's outer edges
    near_shared = np.zeros((H, W), bool)
    refs, areas = [], []
    for f, shared in ((0, ("edge", 2)), (1, ("edge", 0))):      # edge 2-0 of face 0, 0-2 of face 1
        win, labels, ref = reference(clip[faces[f]], W, H)
        refs.append(ref)
        if win is None:
            areas.append(0.0)
            continue
        x, y = win[:, 0], win[:, 1]
        areas.append(0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
        for k in range(len(win)):
            d = seg_dist(px, py, win[k], win[(k + 1) % len(win)])
            if labels[k] == shared:
                near_shared |= d <= SLACK
            else:
                away &= d > SLACK
    expect = refs[0] + refs[1]
    if areas[0] * areas[1] > 0:
        # same orientation: disjoint pieces whose union's interior contains the shared edge
        expect = np.where(near_shared, 1, np.minimum(expect, 1))
        check = away
    else:
        check = away & ~near_shared
    bad = check & (got != expect)
    assert not bad.any(), f"{bad.sum()} centres differ, e.g. window {np.argwhere(bad)[0][::-1]}"


def test_clipper_keeps_inside_triangles_unchanged_and_drops_outside():
    W, H = 32, 32            # guard band: |x|, |y| <= 513 w; (5, 5, 0, 1) would be kept
    clip = np.array([[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.2, 1.0], [0.0, 0.5, -0.2, 1.0],
                     [900., 900., 0.0, 1.0], [901., 900., 0.0, 1.0], [900., 901., 0.0, 1.0],  # beyond
                     [0.0, 0.0, 0.5, -1.0], [0.5, 0.0, 0.5, -1.0], [0.0, 0.5, 0.5, -1.0]])  # w < 0
    sx, sy, sz, sface = run_clipper(clip, [[0, 1, 2], [3, 4, 5], [6, 7, 8]], W, H)
    assert len(sx) == 1 and sface[0] == 0
    np.testing.assert_array_equal(np.sort(sx[0]), [8 * SUBPIXEL, 16 * SUBPIXEL, 24 * SUBPIXEL])
    np.testing.assert_allclose(np.sort(sz[0]), [0.4, 0.5, 0.6], atol=float(run_clipper.tolerance.max()))


@pytest.mark.parametrize("size, sub", [(40.0, 9), (4e4, 7)])
def test_clipped_transparent_floor_has_no_double_hits(size, sub):
    """A subdivided floor through the near plane, beyond far and out through the guard
    band, drawn with alpha 0.5 over a transparent background: a centre hit twice along a
    clipped shared edge would composite to 0.75, a gap to 0."""
    W, H, fovy, near, far = 64, 48, 70.0, 0.5, 15.0
    cam = sp.Camera.look_at(eye=(0.3, 1.0, 0.0), target=(0.5, 0.2, -3.0), fovy=fovy, near=near, far=far)
    scene = sp.Scene(background=(0, 0, 0, 0))
    scene.add(sp.shapes.plane(size, size, subdivisions=sub), sp.Material(diffuse=(1, 1, 1), alpha=0.5),
              transform=sp.rotate(23, (0, 1, 0)))
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False)
    assert np.all(np.isfinite(fr.linear))
    a = fr.linear[..., 3]
    cov = a > 0
    assert cov.sum() > 0.2 * W * H
    np.testing.assert_array_equal(np.unique(fr.linear[cov].reshape(-1, 4), axis=0),
                                  np.full((1, 4), 0.5, np.float32))
    # and the covered region is the floor between the near and far planes
    d = pixel_rays(W, H, fovy) @ cam.eye_from_world[:3, :3]      # world-space ray directions
    eye = cam.position
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -eye[1] / d[..., 1]
    p = eye + t[..., None] * d
    q = p @ sp.rotate(23, (0, 1, 0))[:3, :3]                     # into the plane's frame
    expect = (t >= near) & (t <= far) & (np.abs(q[..., 0]) < size / 2) & (np.abs(q[..., 2]) < size / 2)
    bad = (cov != expect) & ~boundary(expect)
    assert not bad.any()


@pytest.mark.parametrize("tri", [
    [(-1.5, -1.0, -3.0), (1.5, -0.8, -2.5), (0.2, 0.6, 1.0)],
    [(-1.2, 0.9, -4.0), (0.3, -1.1, 2.0), (1.4, 0.2, 0.5)],
    [(1.0, 0.5, 0.0), (1.0, -1.0, -3.0), (-1.0, -0.5, -3.0)],
    [(-1e6, -1.0, -1e6), (1e6, -1.0, -1e6), (0.0, -1.0, 1e6)],
])
def test_culling_triangles_that_cross_the_near_plane(tri):
    """Facing is the N.V test (valid behind the eye too): a face is front-facing when its
    right-hand normal points towards the eye, whatever part of it is clipped away."""
    W, H, fovy, near, far = 48, 40, 70.0, 0.25, 100.0
    cam = eye_camera(fovy, near, far)
    v = np.asarray(tri, dtype=np.float64)
    for t in (v, v[::-1]):
        front = np.cross(t[1] - t[0], t[2] - t[0]) @ -t[0] > 0
        off = render_tri(t, cam, W, H, backface_culling=False)
        on = render_tri(t, cam, W, H, backface_culling=True)
        assert_clean(on)
        assert (off.face_id >= 0).sum() > 50
        if front:
            np.testing.assert_array_equal(on.face_id, off.face_id)
        else:
            assert np.all(on.face_id == -1)


def test_setup_decisions_in_float64_are_the_integer_ones():
    """Setup decides a block of faces in float64 (``clip._decide_block``, with
    ``edges.pixel_box_f`` and ``covers_small_box_f``) for the vector instructions AVX2
    has; every value is an integer below 2^53, so each decision must be the one the
    integer tests (``edges.pixel_box``, ``covers_small_box``, the snapped area) give:
    random triangles from sub-pixel to guard-band size, on the pixel grid's centres and
    edges, degenerate and axis-aligned ones, either winding."""
    from speculum.raster.clip import (BLOCK, B_FRONT, B_KEEP, B_MIRRORED, B_ONE_TILE, B_TILE,
                                      _decide_block)
    from speculum.raster.edges import SUBPIXEL, TILE_BITS, covers_small_box, pixel_box
    rng = np.random.default_rng(11)
    W, H, ntx = 1920, 1080, 30
    lim = 8192 * SUBPIXEL
    checked = 0
    for trial in range(400):
        scale = [2, 60, 300, 3000, 200000][trial % 5]
        cx = rng.integers(-lim, W * SUBPIXEL + lim, BLOCK)
        cy = rng.integers(-lim, H * SUBPIXEL + lim, BLOCK)
        if trial % 3 == 0:                       # around the window
            cx = rng.integers(-600, W * SUBPIXEL + 600, BLOCK)
            cy = rng.integers(-600, H * SUBPIXEL + 600, BLOCK)
        xy = np.stack([cx + rng.integers(-scale, scale + 1, (3, BLOCK)),
                       cy + rng.integers(-scale, scale + 1, (3, BLOCK))], axis=1)
        if trial % 4 == 1:                       # on centres, edges and corners of pixels
            xy = (xy // 64) * 64
        if trial % 7 == 2:                       # degenerate: repeated or collinear vertices
            xy[2] = xy[0] if trial % 2 else 2 * xy[1] - xy[0]
        mirrored = rng.integers(0, 2, BLOCK)
        cull = bool(trial % 2)
        inp = np.zeros((8, BLOCK))
        inp[0:6:2], inp[1:6:2] = xy[:, 0], xy[:, 1]
        inp[B_MIRRORED] = mirrored
        out = np.zeros((4, BLOCK), np.int32)
        _decide_block(BLOCK, inp, out, cull, 0, 0, W, H, ntx)
        for k in range(BLOCK):
            x0, y0, x1, y1, x2, y2 = (int(v) for v in inp[:6, k])
            area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
            i0, j0, i1, j1 = pixel_box(x0, y0, x1, y1, x2, y2, 0, 0, W, H)
            front = (area > 0) != bool(mirrored[k])
            small = i1 - i0 <= 1 and j1 - j0 <= 1
            covered = bool(covers_small_box(x0, y0, x1, y1, x2, y2, area < 0, i0, j0, i1 > i0,
                                            j1 > j0))
            keep = not (area == 0 or i0 > i1 or j0 > j1 or (cull and not front)
                        or (small and not covered))
            assert out[B_KEEP, k] == keep and out[B_FRONT, k] == front, (trial, k)
            if keep:
                t0 = (j0 >> TILE_BITS) * ntx + (i0 >> TILE_BITS)
                one = (i0 >> TILE_BITS) == (i1 >> TILE_BITS) and (j0 >> TILE_BITS) == (j1 >> TILE_BITS)
                assert out[B_TILE, k] == t0 and out[B_ONE_TILE, k] == one, (trial, k)
                checked += 1
    assert checked > 10000
