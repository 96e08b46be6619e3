"""Mesh validation, vertex normals, file I/O through trimesh, and bad input everywhere."""
import math

import numpy as np
import pytest

import speculum as sp
from speculum.geometry.mesh import vertex_normals

TRI = dict(positions=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces=[[0, 1, 2]])


@pytest.mark.parametrize("bad, match", [
    (dict(positions=[[0, 0, float("nan")], [1, 0, 0], [0, 1, 0]]), "NaN or inf"),
    (dict(positions=[[0, 0, float("inf")], [1, 0, 0], [0, 1, 0]]), "NaN or inf"),
    (dict(positions=[[0, 0], [1, 0], [0, 1]]), r"shape \(N, 3\)"),
    (dict(positions=[["a", "b", "c"]] * 3), "numeric"),
    (dict(faces=[[0, 1, 3]]), "out of range"),
    (dict(faces=[[0, -1, 2]]), "out of range"),
    (dict(faces=[[0.0, 1.0, 2.0]]), "integer"),
    (dict(faces=[[0, 1]]), r"\(F, 3\)"),
    (dict(normals=[[0, 0, 1]]), "one row per vertex"),
    (dict(normals=[[0, 0, float("nan")]] * 3), "NaN or inf"),
    (dict(uvs=[[0, 0]] * 2), "one row per vertex"),
    (dict(colors=[[1, 0]] * 3), r"\(N, 3\) or \(N, 4\)"),
])
def test_bad_mesh_input_names_the_problem(bad, match):
    kw = dict(TRI)
    kw.update(bad)
    with pytest.raises(ValueError, match=match):
        sp.Mesh(**kw)


def test_quads_are_split_and_uint8_colours_are_bytes():
    m = sp.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2, 3]],
                colors=np.array([[255, 0, 0]] * 4, np.uint8))
    assert m.n_faces == 2
    np.testing.assert_allclose(m.colors[0], [1, 0, 0, 1])
    f = sp.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2]], colors=[[1, 0.5, 0]] * 4)
    np.testing.assert_allclose(f.colors[0], [1, 0.5, 0, 1])    # floats are not divided by 255


def test_zero_length_normals_are_replaced_and_degenerate_faces_flagged():
    m = sp.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 2, 2]], [[0, 1, 2], [3, 3, 3]],
                normals=[[0, 0, 0], [0, 0, 2], [0, 0, 1], [0, 0, 1]])
    np.testing.assert_allclose(m.normals[:3], [[0, 0, 1]] * 3)
    assert m.degenerate_faces().tolist() == [False, True]


def test_vertex_normal_weightings():
    # a vertex shared by a big face (normal +z) and a small face (normal +x)
    pos = np.array([[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, -1], [0, 1, 0]], float)
    faces = np.array([[0, 1, 2], [0, 3, 4]])
    area = vertex_normals(pos, faces, "area")[0]
    uniform = vertex_normals(pos, faces, "uniform")[0]
    angle = vertex_normals(pos, faces, "angle")[0]
    np.testing.assert_allclose(uniform, np.array([1, 0, 1]) / math.sqrt(2), atol=1e-12)
    # area: 8 (big) vs 0.5 (small)
    np.testing.assert_allclose(area, np.array([0.5, 0, 8]) / math.hypot(0.5, 8), atol=1e-12)
    np.testing.assert_allclose(angle, np.array([1, 0, 1]) / math.sqrt(2), atol=1e-12)  # both 90 deg
    with pytest.raises(ValueError, match="weighting"):
        vertex_normals(pos, faces, "bogus")


def test_faceted_gives_hard_edges():
    cube = sp.shapes.cube()
    smooth = sp.Mesh(cube.positions, cube.faces)     # normals averaged over... unshared vertices
    np.testing.assert_allclose(np.abs(smooth.normals).max(axis=1), 1.0)   # 24 split vertices stay split
    f = sp.shapes.sphere(1, 6, 8).faceted()
    assert f.n_vertices == 3 * f.n_faces
    np.testing.assert_allclose(f.normals[0::3], f.face_normals, atol=1e-12)


OBJ = """\
mtllib box.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
vn 0 0 1
vn 1 0 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl shiny
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
f 2/1/2 3/2/2 5/3/2
"""
MTL = """\
newmtl shiny
Ka 0.1 0.2 0.3
Kd 0.4 0.5 0.6
Ks 0.7 0.8 0.9
Ns 33
d 0.75
"""


def test_load_obj_with_mtl_and_split_normals(tmp_path):
    (tmp_path / "box.obj").write_text(OBJ)
    (tmp_path / "box.mtl").write_text(MTL)
    m = sp.Mesh.load(tmp_path / "box.obj")
    assert m.n_faces == 3
    # vertex 2 and 3 are used with two different normals: they must stay two vertices each
    assert m.has_normals
    assert {tuple(n) for n in np.round(m.normals, 6)} == {(0, 0, 1), (1, 0, 0)}
    assert m.uvs is not None
    mat = m.material
    np.testing.assert_allclose(mat.ambient, [0.1, 0.2, 0.3], atol=1e-6)
    np.testing.assert_allclose(mat.diffuse, [0.4, 0.5, 0.6], atol=1e-6)
    np.testing.assert_allclose(mat.specular, [0.7, 0.8, 0.9], atol=1e-6)
    assert mat.shininess == pytest.approx(33)
    assert mat.alpha == pytest.approx(0.75)


def test_load_errors_name_the_path(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.obj"):
        sp.Mesh.load(tmp_path / "nope.obj")
    bad = tmp_path / "garbage.ply"
    bad.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nend_header\n\x00\x01")
    with pytest.raises(ValueError, match="garbage.ply"):
        sp.Mesh.load(bad)
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing\n")
    with pytest.raises(ValueError, match="empty.obj"):
        sp.Mesh.load(empty)


def test_from_trimesh_keeps_geometry():
    import trimesh
    t = trimesh.creation.icosphere(subdivisions=2)
    m = sp.Mesh.from_trimesh(t)
    assert m.n_faces == len(t.faces) and m.n_vertices == len(t.vertices)
    scene = sp.Scene()
    scene.add(t)            # trimesh objects go straight in
    assert scene.objects[0].mesh.n_faces == len(t.faces)


@pytest.mark.parametrize("w, h, match", [(0, 10, "width"), (10, -1, "height"), (10**6, 10, "width"),
                                         (16384, 16384, "Mpixel"), (10.5, 10, "integer")])
def test_absurd_sizes_are_refused_before_allocating(w, h, match):
    scene = sp.Scene()
    scene.add(sp.shapes.cube())
    with pytest.raises(ValueError, match=match):
        sp.render(scene, sp.Camera.look_at(), w, h)


def test_bad_render_arguments():
    scene = sp.Scene()
    scene.add(sp.shapes.cube())
    cam = sp.Camera.look_at()
    for kw, match in ((dict(shading="toon"), "shading"), (dict(specular="ward"), "specular"),
                      (dict(samples=3), "square"), (dict(output="hdr"), "output"),
                      (dict(flat="middle"), "flat")):
        with pytest.raises(ValueError, match=match):
            sp.render(scene, cam, 16, 16, **kw)
    with pytest.raises(TypeError, match="cannot add"):
        scene.add(42)
    with pytest.raises(ValueError, match="singular"):
        scene.add(sp.shapes.cube(), transform=sp.scale(0))
    with pytest.raises(ValueError, match="coincide"):
        sp.Camera.look_at(eye=(0, 0, 0), target=(0, 0, 0))


def test_degenerate_and_nan_free_render_of_awkward_geometry():
    """Degenerate triangles, a vertex at the eye, geometry behind the eye: no crash, no NaN."""
    pos = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0],        # collinear
                    [0, 0, 5], [1, 0, -1], [0, 1, -1],       # first vertex at the eye
                    [-1, -1, 8], [1, -1, 8], [0, 1, 8],      # behind the eye
                    [-1, -1, 0], [1, -1, 0], [0, 1, 0]], float)
    faces = np.arange(12).reshape(4, 3)
    scene = sp.Scene()
    scene.add(sp.Mesh(pos, faces), sp.Material(specular=1, shininess=10))
    scene.add(sp.PointLight((0, 0, 5)))
    for shading in ("flat", "gouraud", "phong"):
        fr = sp.render(scene, sp.Camera.look_at((0, 0, 5), near=0.1, far=20), 64, 48, shading=shading)
        assert np.isfinite(fr.linear).all() and np.isfinite(fr.normal).all()
        assert (fr.face_id >= 0).any()
        assert set(np.unique(fr.face_id)) <= {-1, 1, 3}   # the collinear and behind-eye faces draw nothing


def test_empty_scene_renders_background():
    fr = sp.render(sp.Scene(background=(0.2, 0.4, 0.6)), sp.Camera.look_at(), 8, 6)
    assert (fr.color == [51, 102, 153]).all()
    assert np.isinf(fr.depth).all() and (fr.face_id == -1).all()


def test_mesh_arrays_are_read_only_copies():
    pos = np.array(TRI["positions"], float)
    faces = np.array(TRI["faces"], np.int32)
    mesh = sp.Mesh(pos, faces, colors=np.ones((3, 4)))
    pos[0] = 5.0
    faces[0] = [2, 1, 0]
    assert mesh.positions[0].tolist() == [0, 0, 0] and mesh.faces[0].tolist() == [0, 1, 2]
    for arr in (mesh.positions, mesh.faces, mesh.normals, mesh.colors):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 0
    # a new array is checked, copied and drawn (the draw's copy is made again)
    drawn = mesh.draw_arrays()
    mesh.colors = np.zeros((3, 3))
    assert mesh.colors[:, 3].tolist() == [1, 1, 1] and mesh.draw_arrays() is not drawn
    with pytest.raises(ValueError, match="out of range"):
        mesh.faces = [[0, 1, 3]]
    with pytest.raises(ValueError, match="3 vertices"):
        mesh.positions = np.zeros((4, 3))
    with pytest.raises(ValueError, match="NaN or inf"):
        mesh.positions = np.full((3, 3), np.nan)


def test_first_use_order_renumbers_vertices_as_faces_use_them():
    from speculum.geometry.fetch_order import first_use_order
    rng = np.random.default_rng(3)
    faces = rng.integers(0, 50, size=(40, 3)).astype(np.int32)
    faces[:, 1] = (faces[:, 0] + 1) % 60      # some vertices (50..59) used, some never
    order, renumbered = first_use_order(faces, 60)
    assert sorted(order.tolist()) == list(range(60))        # a permutation
    np.testing.assert_array_equal(order[renumbered], faces)  # the same faces
    flat = renumbered.reshape(-1)
    _, first = np.unique(flat, return_index=True)
    used = len(first)
    # new numbers are handed out in the order of first use, unused vertices last
    assert np.all(np.diff(flat[np.sort(first)]) == 1) and flat[np.sort(first)][0] == 0
    assert set(order[used:].tolist()) == set(range(60)) - set(faces.reshape(-1).tolist())


def test_a_large_mesh_renders_the_same_in_fetch_order(monkeypatch):
    """A mesh large enough to be drawn in first-use vertex order and in a spatial face
    order, its vertices and faces shuffled: every buffer (face ids included, which are the
    mesh's) equals the draw in the stored order."""
    from speculum.geometry import fetch_order
    n = 260                                   # 67,600 vertices > MIN_VERTICES
    u, v = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    pos = np.c_[u.ravel(), v.ravel(), 0.3 * np.sin(3 * u.ravel()) * np.cos(2 * v.ravel())]
    q = (np.arange(n - 1)[None, :] + n * np.arange(n - 1)[:, None]).ravel()
    faces = np.concatenate([np.c_[q, q + 1, q + n + 1], np.c_[q, q + n + 1, q + n]])
    rng = np.random.default_rng(0)
    perm = rng.permutation(len(pos))
    inv = np.argsort(perm)
    pos, faces = pos[perm], inv[faces][rng.permutation(len(faces))]
    colors = np.c_[0.5 + 0.5 * pos[:, :2], np.full(len(pos), 0.7), np.ones(len(pos))]
    assert len(pos) >= fetch_order.MIN_VERTICES and len(faces) >= fetch_order.MIN_FACES

    def frame(shading):
        scene = sp.Scene(ambient=(0.2, 0.2, 0.2))
        mesh = sp.Mesh(pos, faces, colors=colors)
        scene.add(mesh, sp.Material(specular=(0.5, 0.5, 0.5)))
        scene.add(sp.PointLight(position=(1, 2, 3)))
        cam = sp.Camera.look_at(eye=(0.3, -0.4, 3), target=(0, 0, 0), fovy=50)
        return sp.render(scene, cam, 96, 80, shading=shading), mesh.draw_arrays()

    for shading in ("phong", "gouraud", "flat"):
        reordered, (drawn_faces, *_, face_order) = frame(shading)
        assert face_order is not None and not np.array_equal(face_order, np.arange(len(faces)))
        assert sorted(face_order.tolist()) == list(range(len(faces)))     # a permutation
        with monkeypatch.context() as m:
            m.setattr(fetch_order, "MIN_VERTICES", 10 ** 9)
            m.setattr(fetch_order, "MIN_FACES", 10 ** 9)
            stored, (drawn_faces, *_, face_order) = frame(shading)
        np.testing.assert_array_equal(drawn_faces, faces)        # drawn as stored
        assert face_order is None
        assert (stored.face_id >= 0).mean() > 0.3
        for name in ("rgba", "linear", "depth", "normal", "face_id", "object_id"):
            np.testing.assert_array_equal(getattr(reordered, name), getattr(stored, name))


def test_spatial_order_keeps_duplicate_faces_in_their_order(monkeypatch):
    """Coincident faces (the same vertices, either winding: a sheet's two sides) tie in
    depth everywhere, and the one first in the mesh wins, as in the stored order: the
    spatial order is stable.  Objects drawn in it map their face ids back; a transparent
    object keeps its order."""
    from speculum.geometry import fetch_order
    sheet = sp.shapes.plane(2, 2, 12)
    f = sheet.faces
    rng = np.random.default_rng(5)
    first = rng.random(len(f)) < 0.5               # which side of each pair comes first
    back = f[:, ::-1]
    pairs = np.where(first[:, None, None], np.stack([f, back], 1), np.stack([back, f], 1))
    # the two faces of each pair anywhere in the mesh, the pair's first one first
    pair = rng.permutation(np.repeat(np.arange(len(f)), 2))
    member = np.zeros(len(pair), np.int64)
    seen = np.zeros(len(f), bool)
    for k, p in enumerate(pair):
        member[k], seen[p] = int(seen[p]), True
    mesh_faces = pairs[pair, member]

    def frame():
        scene = sp.Scene(two_sided=True)
        scene.add(sp.Mesh(sheet.positions, mesh_faces), sp.Material(diffuse=(0.9, 0.2, 0.1)),
                  back_material=sp.Material(diffuse=(0.1, 0.3, 0.9)),
                  transform=sp.rotate(-70, (1, 0, 0)))
        scene.add(sp.shapes.sphere(0.3), sp.Material(diffuse=(0.9, 0.9, 0.2), alpha=0.5))
        scene.add(sp.DirectionalLight(direction=(0, -0.3, -1)))
        return sp.render(scene, sp.Camera.look_at(eye=(0, 0.5, 3)), 90, 70, shading="gouraud")

    monkeypatch.setattr(fetch_order, "MIN_FACES", 16)      # this small mesh in spatial order
    spatial = frame()
    monkeypatch.setattr(fetch_order, "MIN_FACES", 10 ** 9)
    stored = frame()
    red = spatial.color[..., 0] > spatial.color[..., 2]
    assert red.any() and (~red & (spatial.face_id >= 0)).any()    # both sides show
    for name in ("rgba", "linear", "face_id", "object_id"):
        np.testing.assert_array_equal(getattr(spatial, name), getattr(stored, name))
