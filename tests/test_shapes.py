"""Tests for speculum.geometry.shapes: counts, winding, normals, uvs, volumes, the teapot."""
import numpy as np
import pytest

from speculum.geometry import shapes
from speculum.geometry.mesh import Mesh, triangle_normals

# (id, factory) for every shape at a tessellation where the winding property must hold
SHAPES = [
    ("sphere", lambda: shapes.sphere()),
    ("sphere-coarse", lambda: shapes.sphere(0.5, stacks=2, slices=3, center=(1, 2, 3))),
    ("torus", lambda: shapes.torus()),
    ("torus-coarse", lambda: shapes.torus(2.0, 1.5, rings=3, sides=3)),
    ("cube", lambda: shapes.cube()),
    ("cylinder", lambda: shapes.cylinder()),
    ("cylinder-open", lambda: shapes.cylinder(0.5, 3.0, slices=5, stacks=4, caps=False)),
    ("cone", lambda: shapes.cone()),
    ("cone-stacked", lambda: shapes.cone(0.7, 0.4, slices=7, stacks=3)),
    ("cone-open", lambda: shapes.cone(cap=False)),
    ("plane", lambda: shapes.plane()),
    ("plane-rect", lambda: shapes.plane(3.0, 1.0, (4, 2))),
    ("teapot", lambda: shapes.teapot()),
    ("teapot-3", lambda: shapes.teapot(2.0, subdivisions=3)),
]


def signed_volume(m):
    """Divergence theorem: the volume enclosed by a closed, outward-wound surface."""
    p = m.positions
    p0, p1, p2 = p[m.faces[:, 0]], p[m.faces[:, 1]], p[m.faces[:, 2]]
    return np.einsum("ij,ij->", p0, np.cross(p1 - p0, p2 - p0)) / 6.0


def area(m):
    return 0.5 * np.linalg.norm(triangle_normals(m.positions, m.faces), axis=1).sum()


# ---------------------------------------------------------------------- common invariants
@pytest.mark.parametrize("make", [s[1] for s in SHAPES], ids=[s[0] for s in SHAPES])
def test_arrays_well_formed(make):
    m = make()
    assert isinstance(m, Mesh)
    V = m.n_vertices
    assert m.positions.shape == (V, 3) and m.normals.shape == (V, 3) and m.uvs.shape == (V, 2)
    assert m.has_normals           # given analytically, not averaged by Mesh
    assert m.faces.shape[1] == 3 and m.faces.min() >= 0 and m.faces.max() < V
    for a in (m.positions, m.normals, m.uvs):
        assert np.isfinite(a).all()
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-12)
    assert m.uvs.min() >= 0.0 and m.uvs.max() <= 1.0
    # every vertex is used by some face
    assert np.unique(m.faces).size == V


@pytest.mark.parametrize("make", [s[1] for s in SHAPES], ids=[s[0] for s in SHAPES])
def test_winding_agrees_with_normals(make):
    m = make()
    deg = m.degenerate_faces()
    fn = m.face_normals[~deg]
    corner_normals = m.normals[m.faces[~deg]]                   # (F, 3, 3)
    agree = np.einsum("fkc,fc->fk", corner_normals, fn).mean(axis=1)
    assert (agree > 0).all(), f"{(agree <= 0).sum()} faces wound against their normals"


@pytest.mark.parametrize("make", [s[1] for s in SHAPES], ids=[s[0] for s in SHAPES])
def test_uvs_not_mirrored(make):
    """Counter-clockwise in 3D seen from outside is counter-clockwise in (u, v) too."""
    m = make()
    deg = m.degenerate_faces()
    t = m.uvs[m.faces[~deg]]
    e1, e2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
    assert (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] > 0).all()


@pytest.mark.parametrize("make", [s[1] for s in SHAPES if not s[0].startswith("teapot")],
                         ids=[s[0] for s in SHAPES if not s[0].startswith("teapot")])
def test_no_degenerate_faces(make):
    """Only the teapot has zero-area triangles (see test_teapot_counts_and_normals)."""
    assert not make().degenerate_faces().any()


# ---------------------------------------------------------------------- sphere
@pytest.mark.parametrize("stacks,slices", [(2, 3), (3, 4), (32, 32), (7, 19)])
def test_sphere_counts(stacks, slices):
    m = shapes.sphere(stacks=stacks, slices=slices)
    assert m.n_vertices == (stacks - 1) * (slices + 1) + 2 * slices
    assert m.n_faces == 2 * slices * (stacks - 1)


def test_sphere_on_radius_with_analytic_normals():
    c = np.array([0.5, -1.0, 2.0])
    m = shapes.sphere(2.5, 12, 20, center=c)
    d = m.positions - c
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 2.5, rtol=1e-12)
    np.testing.assert_allclose(m.normals, d / 2.5, atol=1e-12)
    np.testing.assert_allclose(m.bounds, [c - 2.5, c + 2.5], atol=1e-12)


def test_sphere_uv_layout():
    m = shapes.sphere(stacks=8, slices=16)
    y = m.normals[:, 1]
    # v = polar angle from the south pole / pi
    np.testing.assert_allclose(m.uvs[:, 1], np.arccos(-np.clip(y, -1, 1)) / np.pi, atol=1e-12)
    south = m.uvs[:, 1] == 0.0
    north = m.uvs[:, 1] == 1.0
    assert south.sum() == 16 and north.sum() == 16
    np.testing.assert_allclose(m.positions[south], [[0, -1, 0]] * 16, atol=1e-15)
    # pole copies sit at the middle of their slice
    np.testing.assert_allclose(np.sort(m.uvs[north, 0]), (np.arange(16) + 0.5) / 16)
    # u = 0 at -z, 1/4 at -x, 1/2 at +z, 3/4 at +x on the equator
    eq = np.isclose(m.uvs[:, 1], 0.5)
    for u, d in ((0.0, [0, 0, -1]), (0.25, [-1, 0, 0]), (0.5, [0, 0, 1]), (0.75, [1, 0, 0]),
                 (1.0, [0, 0, -1])):
        k = np.nonzero(eq & np.isclose(m.uvs[:, 0], u))[0]
        assert k.size == 1
        np.testing.assert_allclose(m.positions[k[0]], d, atol=1e-12)


def test_sphere_seam_duplicated():
    m = shapes.sphere(stacks=6, slices=10)
    u0 = np.nonzero(m.uvs[:, 0] == 0.0)[0]
    u1 = np.nonzero(m.uvs[:, 0] == 1.0)[0]
    assert u0.size == u1.size == 5          # one per interior ring
    np.testing.assert_allclose(m.positions[u0], m.positions[u1], atol=1e-12)
    np.testing.assert_array_equal(m.uvs[u0, 1], m.uvs[u1, 1])


def test_sphere_volume_converges():
    exact = 4.0 / 3.0 * np.pi * 1.5 ** 3
    errs = [abs(signed_volume(shapes.sphere(1.5, n, n)) / exact - 1.0) for n in (8, 16, 32, 128)]
    assert all(a > b for a, b in zip(errs, errs[1:]))    # monotone convergence
    assert errs[2] < 0.01 and errs[3] < 1e-3
    # inscribed polyhedron: always a little less than the sphere, never more
    assert signed_volume(shapes.sphere(1.5, 32, 32)) < exact


# ---------------------------------------------------------------------- torus
@pytest.mark.parametrize("rings,sides", [(3, 3), (48, 24), (10, 7)])
def test_torus_counts(rings, sides):
    m = shapes.torus(rings=rings, sides=sides)
    assert m.n_vertices == (rings + 1) * (sides + 1)
    assert m.n_faces == 2 * rings * sides


def test_torus_geometry():
    R, r = 2.0, 0.5
    m = shapes.torus(R, r, rings=16, sides=12)
    p = m.positions
    rho = np.hypot(p[:, 0], p[:, 2])
    # every vertex lies on the tube, the tube's centre circle is in the xz plane
    np.testing.assert_allclose(np.hypot(rho - R, p[:, 1]), r, rtol=1e-12)
    centre = np.stack([p[:, 0] * R / rho, np.zeros(len(p)), p[:, 2] * R / rho], -1)
    np.testing.assert_allclose(m.normals, (p - centre) / r, atol=1e-12)
    np.testing.assert_allclose(m.bounds, [[-R - r, -r, -R - r], [R + r, r, R + r]], atol=1e-12)


def test_torus_volume():
    R, r = 1.0, 0.25
    exact = 2.0 * np.pi ** 2 * R * r ** 2
    assert signed_volume(shapes.torus(R, r)) == pytest.approx(exact, rel=0.02)
    assert signed_volume(shapes.torus(R, r, 192, 96)) == pytest.approx(exact, rel=1e-3)


# ---------------------------------------------------------------------- cube
def test_cube():
    c = np.array([1.0, -2.0, 0.5])
    m = shapes.cube(3.0, center=c)
    assert m.n_vertices == 24 and m.n_faces == 12
    np.testing.assert_allclose(m.bounds, [c - 1.5, c + 1.5])
    assert signed_volume(m) == pytest.approx(27.0, rel=1e-12)
    # hard edges: each face's vertex normals equal its face normal
    np.testing.assert_allclose(m.normals[m.faces], np.repeat(m.face_normals[:, None], 3, 1),
                               atol=1e-12)
    # 6 distinct normals, 4 vertices each, on the face's plane
    for axis in range(3):
        for sign in (-1.0, 1.0):
            k = m.normals[:, axis] == sign
            assert k.sum() == 4
            np.testing.assert_allclose(m.positions[k, axis], c[axis] + 1.5 * sign)
            assert sorted(map(tuple, m.uvs[k])) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert not m.degenerate_faces().any()
    np.testing.assert_allclose(area(m), 6 * 9.0)


def test_cube_uv_upright():
    m = shapes.cube()
    # on the side faces v grows with y; on the top v grows towards -z
    side = m.normals[:, 1] == 0.0
    np.testing.assert_array_equal(m.uvs[side, 1], m.positions[side, 1] + 0.5)
    top = m.normals[:, 1] == 1.0
    np.testing.assert_array_equal(m.uvs[top, 0], m.positions[top, 0] + 0.5)
    np.testing.assert_array_equal(m.uvs[top, 1], 0.5 - m.positions[top, 2])


# ---------------------------------------------------------------------- cylinder and cone
@pytest.mark.parametrize("slices,stacks,caps", [(3, 1, True), (32, 1, True), (8, 5, False),
                                                (9, 2, True)])
def test_cylinder_counts(slices, stacks, caps):
    m = shapes.cylinder(slices=slices, stacks=stacks, caps=caps)
    assert m.n_vertices == (stacks + 1) * (slices + 1) + (2 * (slices + 1) if caps else 0)
    assert m.n_faces == 2 * slices * stacks + (2 * slices if caps else 0)


@pytest.mark.parametrize("slices,stacks", [(3, 1), (32, 1), (17, 4)])
def test_cylinder_volume_is_the_prism(slices, stacks):
    r, h = 0.75, 3.0
    m = shapes.cylinder(r, h, slices, stacks)
    polygon = 0.5 * slices * r * r * np.sin(2 * np.pi / slices)
    assert signed_volume(m) == pytest.approx(polygon * h, rel=1e-12)
    np.testing.assert_allclose(m.bounds[:, 1], [-1.5, 1.5])


def test_cylinder_normals():
    m = shapes.cylinder(2.0, 1.0, slices=12, stacks=2)
    side = m.normals[:, 1] == 0.0
    p = m.positions
    np.testing.assert_allclose(m.normals[side], p[side] * [0.5, 0, 0.5], atol=1e-12)
    # caps: separate vertices with +-y, and the rim is a hard edge (same point, two normals)
    top = m.normals[:, 1] == 1.0
    bottom = m.normals[:, 1] == -1.0
    assert top.sum() == bottom.sum() == 13 and side.sum() == 3 * 13
    np.testing.assert_allclose(p[top, 1], 0.5)
    np.testing.assert_allclose(p[bottom, 1], -0.5)
    rim = top & (np.hypot(p[:, 0], p[:, 2]) > 1.0)
    for q in p[rim]:
        assert np.isclose(p[side], q, atol=1e-12).all(axis=1).any()


@pytest.mark.parametrize("slices,stacks,cap", [(3, 1, True), (32, 1, True), (8, 4, False),
                                               (5, 2, True)])
def test_cone_counts(slices, stacks, cap):
    m = shapes.cone(slices=slices, stacks=stacks, cap=cap)
    assert m.n_vertices == stacks * (slices + 1) + slices + ((slices + 1) if cap else 0)
    assert m.n_faces == slices * (2 * stacks - 1) + (slices if cap else 0)


@pytest.mark.parametrize("slices,stacks", [(3, 1), (32, 1), (11, 3)])
def test_cone_volume_is_the_pyramid(slices, stacks):
    r, h = 1.25, 0.8
    m = shapes.cone(r, h, slices, stacks)
    polygon = 0.5 * slices * r * r * np.sin(2 * np.pi / slices)
    assert signed_volume(m) == pytest.approx(polygon * h / 3.0, rel=1e-12)
    np.testing.assert_allclose(m.bounds[:, 1], [-0.4, 0.4])


def test_cone_normals_and_apex():
    r, h, slices = 1.0, 2.0, 8
    m = shapes.cone(r, h, slices=slices, stacks=2)
    p, n = m.positions, m.normals
    side = n[:, 1] > -1.0
    # true cone normals: perpendicular to the slant line, tilted up by atan(r / h)
    rho = np.hypot(n[side, 0], n[side, 2])
    np.testing.assert_allclose(n[side, 1] / rho, r / h, rtol=1e-12)
    apex = np.nonzero(np.isclose(p[:, 1], h / 2))[0]
    assert apex.size == slices                      # one copy of the apex per slice
    np.testing.assert_allclose(p[apex], [[0, h / 2, 0]] * slices, atol=1e-15)
    # each apex copy carries the normal of its slice's middle direction
    mid = 2 * np.pi * (np.arange(slices) + 0.5) / slices
    d = np.stack([-np.sin(mid), np.zeros(slices), -np.cos(mid)], -1)
    expect = (h * d + r * np.array([0, 1, 0])) / np.hypot(h, r)
    got = n[apex][np.argsort(m.uvs[apex, 0])]
    np.testing.assert_allclose(got, expect, atol=1e-12)
    # each apex triangle uses its own apex copy
    apex_faces = np.isin(m.faces, apex).any(axis=1)
    assert apex_faces.sum() == slices
    assert np.unique(m.faces[apex_faces][np.isin(m.faces[apex_faces], apex)]).size == slices
    # base cap: normal -y, at the base
    base = n[:, 1] == -1.0
    assert base.sum() == slices + 1
    np.testing.assert_allclose(p[base, 1], -h / 2)


# ---------------------------------------------------------------------- plane
def test_plane():
    m = shapes.plane(4.0, 2.0, (4, 3))
    assert m.n_vertices == 5 * 4 and m.n_faces == 2 * 4 * 3
    np.testing.assert_allclose(m.bounds, [[-2, 0, -1], [2, 0, 1]])
    np.testing.assert_array_equal(m.normals, np.tile([0.0, 1.0, 0.0], (20, 1)))
    # u along +x, v along -z
    np.testing.assert_allclose(m.uvs[:, 0], (m.positions[:, 0] + 2.0) / 4.0)
    np.testing.assert_allclose(m.uvs[:, 1], (1.0 - m.positions[:, 2]) / 2.0)
    np.testing.assert_allclose(area(m), 8.0)
    assert (m.face_normals[:, 1] == 1.0).all()
    m1 = shapes.plane(subdivisions=5)
    assert m1.n_vertices == 36 and m1.n_faces == 50


# ---------------------------------------------------------------------- teapot
@pytest.mark.parametrize("n", [1, 2, 3, 8])
def test_teapot_counts_and_normals(n):
    m = shapes.teapot(subdivisions=n)
    assert m.n_faces == 32 * n * n * 2
    assert m.n_vertices == 32 * (n + 1) ** 2
    assert np.isfinite(m.normals).all()
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-12)
    if n >= 2:
        # exactly the triangles against the 8 collapsed patch edges have zero area
        assert m.degenerate_faces().sum() == 8 * n


@pytest.mark.parametrize("size", [1.0, 0.3, 7.0])
def test_teapot_bounds(size):
    m = shapes.teapot(size)
    lo, hi = m.bounds
    np.testing.assert_allclose(lo + hi, 0.0, atol=1e-12 * size)      # centred
    assert (hi - lo).max() / 2 == pytest.approx(size, rel=1e-12)
    # the largest extent is x (spout to handle); it stands on y, taller than deep
    ext = hi - lo
    assert ext[0] > ext[1] and ext[0] > ext[2]
    # spout towards +x: the highest vertices on the +x side are the spout's tip, well
    # above the body's widest circle; the handle on -x
    assert m.positions[m.positions[:, 0] > 0.9 * size, 1].mean() > 0.0


def test_teapot_normals_outward():
    m = shapes.teapot(1.0, 8)
    p, n = m.positions, m.normals
    lo, hi = m.bounds
    h = (p[:, 1] - lo[1]) / (hi[1] - lo[1])              # 0 at the bottom, 1 at the knob top
    # The bounding box is centred, and the spout reaches further than the handle, so the
    # body's axis (through the knob top) is parallel to y but a little off x = 0.
    axis = p[np.argmax(p[:, 1])] * [1, 0, 1]
    assert 0.0 < -axis[0] < 0.1 and abs(axis[2]) < 1e-12
    q = p - axis
    rho = np.hypot(q[:, 0], q[:, 2])
    # the body, well away from the spout (+x) and handle (-x): normals point away from y
    body = (h > 0.1) & (h < 0.7) & (np.abs(q[:, 0]) < 0.4 * rho)
    assert body.sum() > 100
    radial = (n[body, 0] * q[body, 0] + n[body, 2] * q[body, 2]) / rho[body]
    assert (radial > 0.2).all()
    # the bottom centre faces down, the knob top up (the fallback normals included)
    bottom = (h < 1e-9) & (rho < 1e-9)
    knob = (h > 1 - 1e-9) & (rho < 1e-9)
    assert bottom.sum() == knob.sum() == 4 * 9         # 4 patches x 9 vertices on the edge
    np.testing.assert_allclose(n[bottom], [[0, -1, 0]] * bottom.sum(), atol=1e-4)
    np.testing.assert_allclose(n[knob], [[0, 1, 0]] * knob.sum(), atol=1e-4)


def test_teapot_area_stable():
    a8, a16 = area(shapes.teapot(1.0, 8)), area(shapes.teapot(1.0, 16))
    assert a8 == pytest.approx(a16, rel=0.01)
    assert area(shapes.teapot(2.0, 8)) == pytest.approx(4.0 * a8, rel=1e-9)


def test_teapot_uvs_are_patch_parameters():
    n = 4
    m = shapes.teapot(subdivisions=n)
    t = np.arange(n + 1) / n
    uu, vv = np.meshgrid(t, t)
    per_patch = np.stack([uu.ravel(), vv.ravel()], -1)
    np.testing.assert_array_equal(m.uvs, np.tile(per_patch, (32, 1)))


def test_teapot_patch_orientation_check():
    raw = shapes._read_teapot_data() @ shapes._Z_UP_TO_Y_UP.T
    assert raw.shape == (32, 4, 4, 3)
    # Newell's data is consistent, and the stored list the teapot uses says so
    np.testing.assert_array_equal(np.nonzero(shapes._inward_patches(raw))[0],
                                  np.array(shapes._TEAPOT_INWARD, dtype=int))
    assert not shapes._inward_patches(raw).any()
    # reverse a rim, a body, a handle, a spout, a lid and a bottom patch: all are caught
    flipped = raw.copy()
    bad = [2, 6, 13, 18, 24, 30]
    flipped[bad] = flipped[bad][:, :, ::-1]
    np.testing.assert_array_equal(np.nonzero(shapes._inward_patches(flipped))[0], bad)


# ---------------------------------------------------------------------- validation
@pytest.mark.parametrize("call,name", [
    (lambda: shapes.sphere(radius=0), "radius"),
    (lambda: shapes.sphere(radius=-1), "radius"),
    (lambda: shapes.sphere(radius=float("nan")), "radius"),
    (lambda: shapes.sphere(radius="big"), "radius"),
    (lambda: shapes.sphere(stacks=1), "stacks"),
    (lambda: shapes.sphere(stacks=4.5), "stacks"),
    (lambda: shapes.sphere(slices=2), "slices"),
    (lambda: shapes.sphere(slices=True), "slices"),
    (lambda: shapes.sphere(center=(0, 0)), "center"),
    (lambda: shapes.sphere(center=(0, np.inf, 0)), "center"),
    (lambda: shapes.torus(major_radius=0), "major_radius"),
    (lambda: shapes.torus(minor_radius=-0.1), "minor_radius"),
    (lambda: shapes.torus(1.0, 1.0), "minor_radius"),
    (lambda: shapes.torus(rings=2), "rings"),
    (lambda: shapes.torus(sides=2), "sides"),
    (lambda: shapes.cube(size=0), "size"),
    (lambda: shapes.cube(size=float("inf")), "size"),
    (lambda: shapes.cube(center="origin"), "center"),
    (lambda: shapes.cylinder(radius=0), "radius"),
    (lambda: shapes.cylinder(height=-2), "height"),
    (lambda: shapes.cylinder(slices=2), "slices"),
    (lambda: shapes.cylinder(stacks=0), "stacks"),
    (lambda: shapes.cone(radius=-1), "radius"),
    (lambda: shapes.cone(height=0), "height"),
    (lambda: shapes.cone(slices=2), "slices"),
    (lambda: shapes.cone(stacks=0), "stacks"),
    (lambda: shapes.plane(width=0), "width"),
    (lambda: shapes.plane(depth=float("nan")), "depth"),
    (lambda: shapes.plane(subdivisions=0), "subdivisions"),
    (lambda: shapes.plane(subdivisions=(2, 0)), "subdivisions"),
    (lambda: shapes.plane(subdivisions=(2, 2, 2)), "subdivisions"),
    (lambda: shapes.teapot(size=0), "size"),
    (lambda: shapes.teapot(subdivisions=0), "subdivisions"),
    (lambda: shapes.teapot(subdivisions=2.0), "subdivisions"),
])
def test_bad_arguments(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_numpy_scalars_accepted():
    m = shapes.sphere(np.float32(2.0), np.int64(4), np.int32(5))
    assert m.n_faces == 2 * 5 * 3
