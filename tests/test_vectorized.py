"""The vectorised lighting passes (``shading.vectorized``) against the reference paths
(per pixel ``shading.fragment.shade_span``, per vertex ``shading.vertex.light_vertices``):
the same images to float32 precision, for every light kind, both specular models, local
and infinite viewers, two-sided lighting, separate specular and several materials; and
the draws they must leave to the reference."""
import numpy as np
import pytest

import speculum as sp
from speculum.raster import pipeline
from speculum.shading import vectorized


def _counting(monkeypatch, name):
    """Replace vectorized.<name> with a wrapper that counts its calls: -> [count]."""
    n = [0]
    fn = getattr(vectorized, name)

    def counted(*a):
        n[0] += 1
        return fn(*a)
    monkeypatch.setattr(vectorized, name, counted)
    return n


@pytest.fixture
def calls(monkeypatch):
    """Counts the draws shaded by the vectorised pass."""
    return _counting(monkeypatch, "resolve_phong")


@pytest.fixture
def vertex_calls(monkeypatch):
    """Counts the draws lit per vertex by the vectorised loop."""
    return _counting(monkeypatch, "light_vertices")


def both(scene, cam, w=96, h=72, shading="phong", **kw):
    """(vectorised frame, reference frame)."""
    fast = sp.render(scene, cam, w, h, shading=shading, **kw)
    pipeline.VECTORIZED = False
    try:
        ref = sp.render(scene, cam, w, h, shading=shading, **kw)
    finally:
        pipeline.VECTORIZED = True
    return fast, ref


def assert_close(fast, ref):
    np.testing.assert_array_equal(fast.face_id, ref.face_id)
    d = np.abs(fast.linear.astype(np.float64) - ref.linear)
    # float32 lighting (and N, V normalised in float32) against the float64 reference: the
    # largest difference, 2.9e-5, is a highlight of shininess 128 (a 1e-7 error in N.H
    # grows 128-fold); 1/100 of an 8-bit step
    assert d.max() <= 4e-5, f"max difference {d.max():.3g}"
    # the 8-bit images agree but for values on a rounding boundary
    assert np.abs(fast.rgba.astype(int) - ref.rgba).max() <= 1


def lit_scene(lights, local_viewer=True, two_sided=False, separate=False, shininess=37):
    scene = sp.Scene(ambient=(0.15, 0.1, 0.2), local_viewer=local_viewer, two_sided=two_sided,
                     separate_specular=separate)
    scene.add(sp.shapes.sphere(0.8, 18, 24),
              sp.Material(diffuse=(0.8, 0.3, 0.2), specular=(0.9, 0.8, 0.7), shininess=shininess,
                          emission=(0.05, 0.0, 0.02)),
              transform=sp.translate(-0.3, 0.2, 0))
    scene.add(sp.shapes.torus(0.6, 0.2, 24, 12),
              sp.Material(diffuse=(0.2, 0.7, 0.9), specular=0.5, shininess=128, ambient=(0.3, 0.3, 0.1)),
              transform=sp.translate(0.7, -0.3, 0.2))
    scene.add(sp.shapes.plane(4, 4, 4), sp.Material(diffuse=(0.6, 0.6, 0.5), specular=0.2, shininess=0),
              transform=sp.translate(0, -0.9, 0))
    for light in lights:
        scene.add(light)
    return scene


CAM = sp.Camera.look_at(eye=(0.6, 1.4, 3.5), target=(0, -0.1, 0), fovy=50)

LIGHTS = {
    "directional": [sp.DirectionalLight(direction=(-1, -2, -1.5), diffuse=(0.9, 0.8, 0.7),
                                        ambient=(0.1, 0.1, 0.1))],
    "point": [sp.PointLight(position=(1.5, 2, 2), attenuation=(1, 0.1, 0.05), diffuse=(1, 1, 0.9),
                            specular=(1, 0.9, 0.8), ambient=(0.05, 0.05, 0.1))],
    "spot": [sp.SpotLight(position=(0, 2.5, 1), direction=(0, -1, -0.3), cutoff=35, exponent=12,
                          attenuation=(1, 0.05, 0.0), ambient=(0.2, 0.1, 0.1))],
    "spot_no_falloff": [sp.SpotLight(position=(0.5, 2.5, 1.5), direction=(-0.2, -1, -0.5), cutoff=25)],
    "eight": [sp.PointLight(position=(2 * np.cos(a), 1.5, 2 * np.sin(a) + 1), attenuation=(1, 0.05, 0.02),
                            diffuse=(0.3, 0.25, 0.2), specular=(0.3, 0.3, 0.3))
              for a in np.linspace(0, 2 * np.pi, 8, endpoint=False)],
    "mixed": [sp.DirectionalLight(direction=(1, -1, -1), diffuse=0.4),
              sp.PointLight(position=(-1, 1, 2), diffuse=0.5, space="camera"),
              sp.SpotLight(position=(1, 3, 0), direction=(-0.3, -1, 0), cutoff=40, exponent=3)],
    "none": [],
}


@pytest.mark.parametrize("kind", sorted(LIGHTS))
@pytest.mark.parametrize("specular", ["blinn", "phong"])
def test_matches_the_reference(kind, specular, calls):
    fast, ref = both(lit_scene(LIGHTS[kind]), CAM, specular=specular)
    assert calls[0] == 1
    assert_close(fast, ref)
    assert (fast.face_id >= 0).mean() > 0.5


@pytest.mark.parametrize("kind", ["directional", "spot", "eight", "mixed"])
@pytest.mark.parametrize("shading", ["gouraud", "flat"])
def test_vertex_lighting_matches_the_reference(kind, shading, vertex_calls):
    # flat="provoking" is GL's flat shading: the colour lit at the last vertex
    fast, ref = both(lit_scene(LIGHTS[kind]), CAM, shading=shading, flat="provoking")
    assert vertex_calls[0] == 1
    assert_close(fast, ref)


def test_two_sided_vertex_lighting(vertex_calls):
    scene = sp.Scene(two_sided=True, local_viewer=False, separate_specular=True)
    scene.add(sp.shapes.cylinder(0.8, 1.5, 32, caps=False), sp.Material(diffuse=(0.9, 0.2, 0.2), shininess=20),
              back_material=sp.Material(diffuse=(0.2, 0.3, 0.9), specular=0.8, shininess=64))
    scene.add(sp.PointLight(position=(0.3, 3, 0.5)))
    cam = sp.Camera.look_at(eye=(0.2, 3.2, 1.2), target=(0, 0, 0), fovy=45)
    fast, ref = both(scene, cam, shading="gouraud")
    assert vertex_calls[0] == 1
    assert_close(fast, ref)


@pytest.mark.parametrize("local_viewer,separate", [(False, False), (True, True), (False, True)])
def test_viewer_and_separate_specular(local_viewer, separate, calls):
    scene = lit_scene(LIGHTS["mixed"], local_viewer=local_viewer, separate=separate)
    fast, ref = both(scene, CAM)
    assert calls[0] == 1
    assert_close(fast, ref)


def test_two_sided_back_faces(calls):
    # an open cylinder seen from above: its inside shows back faces, lit with -N and the
    # back material
    scene = sp.Scene(two_sided=True)
    scene.add(sp.shapes.cylinder(0.8, 1.5, 32, caps=False), sp.Material(diffuse=(0.9, 0.2, 0.2), shininess=20),
              back_material=sp.Material(diffuse=(0.2, 0.3, 0.9), specular=0.8, shininess=64))
    scene.add(sp.PointLight(position=(0.3, 3, 0.5)))
    cam = sp.Camera.look_at(eye=(0.2, 3.2, 1.2), target=(0, 0, 0), fovy=45)
    fast, ref = both(scene, cam)
    assert calls[0] == 1
    assert_close(fast, ref)


def _run_lengths(face_id):
    """(length, face) of every run of one face along the rows of a face-id image."""
    out = []
    for row in face_id:
        cut = np.flatnonzero(np.diff(row)) + 1
        starts = np.concatenate(([0], cut))
        ends = np.concatenate((cut, [len(row)]))
        out += [(e - s, row[s]) for s, e in zip(starts, ends) if row[s] >= 0]
    return np.array(out)


def test_spans_of_long_and_short_runs(calls):
    # one material over a dense sphere (short runs: interpolated in one loop over the
    # span) in front of a coarse plane (long runs: each in its own loop), two-sided with a
    # back material, so that spans mix both kinds and both sides
    scene = sp.Scene(two_sided=True, local_viewer=True)
    mat = sp.Material(diffuse=(0.7, 0.5, 0.3), specular=0.6, shininess=24)
    scene.add(sp.shapes.sphere(0.6, 48, 64), mat, back_material=sp.Material(diffuse=(0.2, 0.4, 0.8)))
    scene.add(sp.shapes.plane(3, 3, 2), mat, transform=sp.translate(0, 0, -0.8) @ sp.rotate(80, (1, 0, 0)))
    scene.add(sp.PointLight(position=(1, 2, 2), attenuation=(1, 0.1, 0.02)))
    scene.add(sp.SpotLight(position=(-1, 1, 2), direction=(0.4, -0.3, -1), cutoff=30, exponent=5))
    cam = sp.Camera.look_at(eye=(0, 0.3, 3), target=(0, 0, 0), fovy=45)
    fast, ref = both(scene, cam, 160, 120)
    assert calls[0] == 1
    runs = _run_lengths(fast.face_id)
    assert (runs[:, 0] < vectorized.LONG_RUN).sum() > 1000
    assert (runs[:, 0] >= vectorized.LONG_RUN).sum() > 100
    assert_close(fast, ref)


@pytest.mark.parametrize("size", [10, 1000])
def test_long_runs_in_strong_perspective(size, calls):
    # a wall of two triangles seen at a grazing angle: depth changes along every row (the
    # perspective divisor runs from the near edge to the vanishing point within a run),
    # the runs are hundreds of pixels long and a highlight of shininess 128 lies on
    # them, which magnifies an interpolated normal's error 128-fold
    scene = sp.Scene(ambient=(0.1, 0.1, 0.1), local_viewer=True)
    scene.add(sp.shapes.plane(size, size, 1),
              sp.Material(diffuse=(0.6, 0.6, 0.5), specular=0.8, shininess=128),
              transform=sp.translate(0.5, 0, 0) @ sp.rotate(90, (0, 0, 1)))
    scene.add(sp.PointLight(position=(0.3, 1.0, -2), attenuation=(1, 0.05, 0.02)))
    scene.add(sp.DirectionalLight(direction=(0.2, -1, -3), diffuse=0.3))
    cam = sp.Camera.look_at(eye=(0, 0.3, 2), target=(0, 0.25, -10), fovy=60, near=0.05,
                            far=2 * size)
    fast, ref = both(scene, cam, 320, 240)
    assert calls[0] == 1
    runs = _run_lengths(fast.face_id)
    assert runs[:, 0].max() > 100
    z = np.where(fast.face_id >= 0, fast.depth, np.nan)
    assert np.nanmax(np.nanmax(z, axis=1) - np.nanmin(z, axis=1)) > 0.1    # depth varies along rows
    assert_close(fast, ref)


def test_threads_give_the_same_bits():
    import numba
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs 2 Numba threads")
    scene = lit_scene(LIGHTS["mixed"])
    a, b = (sp.render(scene, CAM, 97, 61, shading="phong", threads=n) for n in (1, 2))
    assert a.rgba.tobytes() == b.rgba.tobytes()
    assert a.linear.tobytes() == b.linear.tobytes()


@pytest.mark.parametrize("change", ["fractional_shininess", "fog", "fractional_spot_exponent"])
def test_what_it_leaves_to_the_reference(change, calls):
    lights = LIGHTS["point"]
    if change == "fractional_spot_exponent":
        lights = [sp.SpotLight(position=(0, 2.5, 1), direction=(0, -1, -0.3), cutoff=35, exponent=2.5)]
    scene = lit_scene(lights, shininess=37.5 if change == "fractional_shininess" else 37)
    if change == "fog":
        scene.add(sp.Fog("linear", start=2, end=6, color=(0.5, 0.5, 0.5)))
    sp.render(scene, CAM, 48, 36, shading="phong")
    assert calls[0] == 0


def test_power_by_squaring_against_closed_form():
    """b^e for every GL exponent, and the floor that keeps float32 out of denormals."""
    b = np.float32(0.93)
    for e in range(129):
        got = vectorized._power(b, e, np.float32(vectorized._floor(e)))
        want = 0.93 ** e
        assert abs(got - want) <= 2e-6 * max(want, 1e-30) * (e + 1), (e, got, want)
    assert vectorized._power(np.float32(0.0), 0, np.float32(0.0)) == 1.0      # 0^0 = 1 (GL)
    # a base whose power would underflow is cut to exactly 0
    assert vectorized._power(np.float32(0.1), 40, np.float32(vectorized._floor(40))) == 0.0
    assert vectorized._floor(40) ** 40 == pytest.approx(vectorized.POWER_FLOOR, rel=1e-9)
