"""Closed forms of every term of the lighting equation, on the compiled kernel and on the
NumPy reference (the same test bodies run on both implementations)."""
import math

import numpy as np
import pytest

import speculum as sp
from speculum.lighting.equation import illuminate
from speculum.lighting.lights import (L_ATTEN, L_COS_CUTOFF, L_DIFFUSE, L_EXPONENT, L_POSITION,
                                      L_SPOT_DIR, LIGHT_SIZE, pack_lights)
from speculum.lighting.material import Material
from speculum.lighting.models import SPECULAR_BLINN, SPECULAR_PHONG
from speculum.lighting.reference import lighting_terms

EYE = np.eye(4)


def _compiled(p, n, mat_row, lights, ambient, local, specular):
    out = np.zeros(6)
    illuminate(float(p[0]), float(p[1]), float(p[2]), float(n[0]), float(n[1]), float(n[2]),
               mat_row, lights, len(lights), np.asarray(ambient, float), bool(local),
               SPECULAR_PHONG if specular == "phong" else SPECULAR_BLINN, out)
    return out[:3], out[3:]


def _reference(p, n, mat_row, lights, ambient, local, specular):
    t = lighting_terms(np.array([p], float), np.array([n], float), mat_row, lights, ambient,
                       local, specular)
    return t["primary"][0], t["secondary"][0]


@pytest.fixture(params=["compiled", "reference"])
def light_eq(request):
    """(primary, secondary) = f(p_eye, n_eye, material row, light rows, ambient, local, specular)."""
    return _compiled if request.param == "compiled" else _reference


def row(mat=None, **kw):
    return (mat or Material(**kw)).packed()


def lights(*ls):
    return pack_lights(list(ls), EYE)


DIFFUSE_ONLY = dict(ambient=0.0, diffuse=1.0, specular=0.0)


def test_lambert_at_45_degrees_is_one_over_root_two(light_eq):
    m = row(**DIFFUSE_ONLY)
    head_on, _ = light_eq((0, 0, 0), (0, 0, 1), m, lights(sp.DirectionalLight((0, 0, -1))), (0, 0, 0), False, "blinn")
    at45, _ = light_eq((0, 0, 0), (0, 0, 1), m, lights(sp.DirectionalLight((-1, 0, -1))), (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(head_on, 1.0, atol=1e-12)
    np.testing.assert_allclose(at45, 1 / math.sqrt(2), atol=1e-12)
    behind, _ = light_eq((0, 0, 0), (0, 0, 1), m, lights(sp.DirectionalLight((0, 0, 1))), (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(behind, 0.0, atol=1e-15)


@pytest.mark.parametrize("theta_deg", [10.0, 30.0, 60.0])
@pytest.mark.parametrize("n", [1.0, 8.0, 50.0])
def test_phong_vs_blinn_at_known_angles(light_eq, theta_deg, n):
    """Infinite viewer V = (0,0,1), N = (0,0,1), L at theta from N: Phong's R.V = cos(theta)
    (R is L mirrored about N), Blinn's N.H = cos(theta/2)."""
    t = math.radians(theta_deg)
    lt = lights(sp.DirectionalLight((-math.sin(t), 0, -math.cos(t)), diffuse=0.0, specular=1.0))
    m = row(ambient=0.0, diffuse=0.0, specular=1.0, shininess=n)
    _, s_phong = light_eq((0, 0, 0), (0, 0, 1), m, lt, (0, 0, 0), False, "phong")
    _, s_blinn = light_eq((0, 0, 0), (0, 0, 1), m, lt, (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(s_phong, math.cos(t) ** n, rtol=1e-12)
    np.testing.assert_allclose(s_blinn, math.cos(t / 2) ** n, rtol=1e-12)


def test_specular_zero_where_n_dot_l_nonpositive_and_shininess_zero_is_full(light_eq):
    m = row(ambient=0.0, diffuse=0.0, specular=1.0, shininess=0.0)
    _, lit = light_eq((0, 0, 0), (0, 0, 1), m, lights(sp.DirectionalLight((-1, 0, -0.2))), (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(lit, 1.0)          # (N.H)^0 = 1 wherever N.L > 0 (GL)
    _, dark = light_eq((0, 0, 0), (0, 0, 1), m, lights(sp.DirectionalLight((0, 0, 1))), (0, 0, 0), False, "phong")
    np.testing.assert_allclose(dark, 0.0)


@pytest.mark.parametrize("k", [(1.0, 0.0, 0.0), (0.5, 0.3, 0.1), (0.0, 0.0, 1.0), (2.0, 1.0, 0.25)])
@pytest.mark.parametrize("d", [0.5, 1.0, 3.0])
def test_attenuation_at_distance(light_eq, k, d):
    lt = lights(sp.PointLight((0, 0, d), attenuation=k, ambient=0.5))
    m = row(ambient=1.0, diffuse=1.0, specular=0.0)
    prim, _ = light_eq((0, 0, 0), (0, 0, 1), m, lt, (0, 0, 0), False, "blinn")
    att = 1.0 / (k[0] + k[1] * d + k[2] * d * d)
    np.testing.assert_allclose(prim, att * (0.5 + 1.0), rtol=1e-12)   # ambient is attenuated too


def test_directional_light_is_never_attenuated(light_eq):
    # a packed directional row with attenuation set (as GL allows) must ignore it
    lt = lights(sp.DirectionalLight((0, 0, -1)))
    lt[0, 18:21] = (4.0, 2.0, 1.0)
    prim, _ = light_eq((0, 0, 0), (0, 0, 1), row(**DIFFUSE_ONLY), lt, (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(prim, 1.0)


@pytest.mark.parametrize("exponent", [0.0, 1.0, 6.0, 30.0])
def test_spot_inside_outside_and_exponent(light_eq, exponent):
    """Spot at (0,0,2) pointing -z, cutoff 40 deg; the point (x,0,0) is at angle atan(x/2)."""
    spot = sp.SpotLight((0, 0, 2), (0, 0, -1), cutoff=40.0, exponent=exponent, ambient=0.3,
                        diffuse=1.0, specular=0.0)
    m = row(ambient=1.0, diffuse=1.0, specular=0.0)
    for x in (0.0, 0.5, 1.5):
        alpha = math.atan2(x, 2.0)
        p = (x, 0.0, 0.0)
        l = np.array([-x, 0.0, 2.0]) / math.hypot(x, 2.0)
        prim, _ = light_eq(p, (0, 0, 1), m, lights(spot), (0, 0, 0), False, "blinn")
        expected = math.cos(alpha) ** exponent * (0.3 + l[2])
        np.testing.assert_allclose(prim, expected, rtol=1e-12, err_msg=f"x={x}")
    # outside the cone (alpha = atan(2.5/2) = 51 deg > 40): nothing, not even the light's ambient
    prim, _ = light_eq((2.5, 0, 0), (0, 0, 1), m, lights(spot), (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(prim, 0.0)


def test_spot_cutoff_180_is_a_point_light(light_eq):
    spot = sp.SpotLight((0, 0, 2), (1, 0, 0), cutoff=180.0, exponent=50.0)
    point = sp.PointLight((0, 0, 2))
    m = row(**DIFFUSE_ONLY)
    a, _ = light_eq((0.3, 0.2, 0), (0, 0, 1), m, lights(spot), (0, 0, 0), False, "blinn")
    b, _ = light_eq((0.3, 0.2, 0), (0, 0, 1), m, lights(point), (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(a, b)


def test_spot_factor_on_a_directional_light(light_eq):
    """GL applies the spot factor to directional lights too (piglit infinite-spot-light)."""
    lt = lights(sp.DirectionalLight((0, 0, -1)))
    lt[0, 13:16] = (0.0, -0.5, -math.sqrt(3) / 2)   # spot direction 30 deg from -L
    lt[0, 16] = math.cos(math.radians(60.0))
    lt[0, 17] = 2.0
    prim, _ = light_eq((0, 0, 0), (0, 0, 1), row(**DIFFUSE_ONLY), lt, (0, 0, 0), False, "blinn")
    np.testing.assert_allclose(prim, (math.sqrt(3) / 2) ** 2, rtol=1e-12)


def test_emission_and_scene_ambient(light_eq):
    m = row(ambient=(0.2, 0.4, 0.6), diffuse=0.0, emission=(0.1, 0.0, 0.05))
    prim, sec = light_eq((0, 0, 0), (0, 0, 1), m, np.zeros((1, LIGHT_SIZE))[:0], (0.5, 0.5, 0.5), False, "blinn")
    np.testing.assert_allclose(prim, [0.2, 0.2, 0.35])
    np.testing.assert_allclose(sec, 0.0)


def test_zero_normal_gets_ambient_and_emission_only(light_eq):
    m = row(ambient=0.5, diffuse=1.0, specular=1.0, emission=0.1)
    prim, sec = light_eq((0, 0, 0), (0, 0, 0), m, lights(sp.DirectionalLight((0, 0, -1), ambient=0.2)),
                         (0.2, 0.2, 0.2), False, "blinn")
    np.testing.assert_allclose(prim, 0.1 + 0.5 * 0.2 + 0.5 * 0.2)
    np.testing.assert_allclose(sec, 0.0)


def test_local_vs_infinite_viewer(light_eq):
    """p = (0.6, -0.4, -2): the local viewer's V = -p/|p| differs from (0, 0, 1)."""
    p = np.array([0.6, -0.4, -2.0])
    n = np.array([0.0, 0.3, 0.954])
    n = n / np.linalg.norm(n)
    lt = lights(sp.DirectionalLight(-np.array([0.2, 0.5, 1.0]), diffuse=0.0))
    m = row(ambient=0.0, diffuse=0.0, specular=1.0, shininess=30.0)
    l = np.array([0.2, 0.5, 1.0]) / np.linalg.norm([0.2, 0.5, 1.0])
    for local, v in ((True, -p / np.linalg.norm(p)), (False, np.array([0.0, 0.0, 1.0]))):
        h = (l + v) / np.linalg.norm(l + v)
        _, s = light_eq(p, n, m, lt, (0, 0, 0), local, "blinn")
        np.testing.assert_allclose(s, max(n @ h, 0) ** 30, rtol=1e-12)
        r = 2 * n * (n @ l) - l
        _, s = light_eq(p, n, m, lt, (0, 0, 0), local, "phong")
        np.testing.assert_allclose(s, max(r @ v, 0) ** 30, rtol=1e-12)
    _, s_local = light_eq(p, n, m, lt, (0, 0, 0), True, "blinn")
    _, s_inf = light_eq(p, n, m, lt, (0, 0, 0), False, "blinn")
    assert abs(s_local[0] - s_inf[0]) > 0.01


def test_blinn_half_vector_constant_for_directional_light_and_infinite_viewer():
    """The lecture's cheaper case: with V = (0,0,1) and a directional L, H is the same at
    every point, so (N.H)^n depends on N only."""
    lt = lights(sp.DirectionalLight((-0.3, -0.2, -1.0), diffuse=0.0))
    m = row(ambient=0.0, diffuse=0.0, specular=1.0, shininess=20.0)
    n = (0.1, 0.2, 0.97)
    vals = {tuple(_compiled(p, n, m, lt, (0, 0, 0), False, "blinn")[1]) for p in
            [(0, 0, -1), (5, -3, -20), (-2, 7, -0.5)]}
    assert len(vals) == 1


def test_compiled_equals_reference_on_random_inputs():
    rng = np.random.default_rng(7)
    all_lights = [sp.DirectionalLight(rng.normal(size=3), ambient=rng.random(3), diffuse=rng.random(3)),
                  sp.PointLight(rng.normal(size=3) * 3, attenuation=(1, 0.2, 0.05), ambient=rng.random(3)),
                  sp.SpotLight(rng.normal(size=3) * 3, rng.normal(size=3), cutoff=50, exponent=3.5)]
    lt = lights(*all_lights)
    for _ in range(200):
        p = rng.normal(size=3) * 2
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        m = row(ambient=rng.random(3), diffuse=rng.random(3), specular=rng.random(3),
                emission=rng.random(3) * 0.1, shininess=float(rng.integers(0, 128)))
        for local in (False, True):
            for spec in ("phong", "blinn"):
                a = _compiled(p, n, m, lt, (0.2, 0.1, 0.3), local, spec)
                b = _reference(p, n, m, lt, (0.2, 0.1, 0.3), local, spec)
                np.testing.assert_allclose(a[0], b[0], rtol=1e-10, atol=1e-12)
                np.testing.assert_allclose(a[1], b[1], rtol=1e-10, atol=1e-12)


def test_lights_in_camera_space_follow_the_camera():
    view = sp.look_at((3, 1, 4), (0, 0, 0), (0, 1, 0))
    head = pack_lights([sp.PointLight((0, 0, 0), space="camera")], view)
    world = pack_lights([sp.PointLight((3, 1, 4))], view)
    np.testing.assert_allclose(head[0, :4], [0, 0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(world[0, :4], [0, 0, 0, 1], atol=1e-12)
    d = pack_lights([sp.DirectionalLight((0, 0, -1), space="camera")], view)
    np.testing.assert_allclose(d[0, :4], [0, 0, 1, 0], atol=1e-12)   # towards the light


def test_pack_lights_gives_each_lights_own_packed_row():
    """pack_lights transforms all the lights at once; each row must be what the light
    packs on its own: every kind, in world and camera space, mixed in one list."""
    rng = np.random.default_rng(7)
    view = np.array(sp.look_at((3, 1, 4), (0.2, -0.1, 0), (0, 1, 0)), dtype=np.float64)
    view[:3, 3] += (0.5, -2.0, 0.25)
    lights = []
    for space in ("world", "camera"):
        c = dict(ambient=rng.random(3), diffuse=rng.random(3), specular=rng.random(3),
                 space=space)
        lights += [sp.DirectionalLight(rng.normal(size=3), **c),
                   sp.PointLight(rng.normal(size=3), attenuation=(1, 0.1, 0.01), **c),
                   sp.SpotLight(rng.normal(size=3), rng.normal(size=3), cutoff=25,
                                exponent=3, attenuation=(0.5, 0.2, 0), **c),
                   sp.SpotLight(rng.normal(size=3), rng.normal(size=3), cutoff=180, **c),
                   sp.RectLight(rng.normal(size=3), **c)]
    rng.shuffle(lights)
    rows = pack_lights(lights, view)
    assert rows.shape == (len(lights), LIGHT_SIZE)
    for row, lt in zip(rows, lights):
        np.testing.assert_allclose(row, lt.packed(view), rtol=1e-13, atol=1e-14)
    assert pack_lights([], view).shape == (1, LIGHT_SIZE)

def test_changing_a_light_after_construction_changes_what_is_drawn():
    """A light's attributes can be assigned (checked as the constructor checks them) or
    changed in place; the next pack (what a render lights with) has the new values, and
    a copy of a light is a light of its own."""
    import copy
    lt = sp.SpotLight((0, 0, 0), (0, 0, -1), cutoff=30, space="camera")
    lt.position = (1, 2, 3)
    lt.diffuse[1] = 0.25
    lt.cutoff = 60
    lt.exponent = 2
    lt.direction = (0, 0, -2)
    lt.attenuation = (1, 0.5, 0)
    row = pack_lights([lt], np.eye(4))[0]
    np.testing.assert_allclose(row[L_POSITION:L_POSITION + 4], (1, 2, 3, 1))
    np.testing.assert_allclose(row[L_DIFFUSE:L_DIFFUSE + 3], (1, 0.25, 1))
    np.testing.assert_allclose(row[L_SPOT_DIR:L_SPOT_DIR + 3], (0, 0, -1))
    assert row[L_COS_CUTOFF] == pytest.approx(0.5) and row[L_EXPONENT] == 2
    np.testing.assert_allclose(row[L_ATTEN:L_ATTEN + 3], (1, 0.5, 0))
    for name, bad in (("cutoff", 95), ("exponent", -1), ("attenuation", (0, 0, 0)),
                      ("direction", (0, 0, 0)), ("position", (np.nan, 0, 0)),
                      ("specular", (1, 2))):
        with pytest.raises(ValueError):
            setattr(lt, name, bad)
    np.testing.assert_array_equal(pack_lights([lt], np.eye(4))[0], row)   # nothing changed
    twin = copy.copy(lt)
    twin.diffuse = (0, 0, 0)
    twin.position[0] = 9
    np.testing.assert_array_equal(pack_lights([lt], np.eye(4))[0], row)
    d = sp.DirectionalLight((0, -3, 0), space="camera")
    d.direction = (0, 0, -5)
    np.testing.assert_allclose(pack_lights([d], np.eye(4))[0][:4], (0, 0, 1, 0))


def test_light_and_material_validation():
    with pytest.raises(ValueError, match="cutoff"):
        sp.SpotLight(cutoff=95)
    with pytest.raises(ValueError, match="attenuation"):
        sp.PointLight(attenuation=(0, 0, 0))
    with pytest.raises(ValueError, match="direction"):
        sp.DirectionalLight((0, 0, 0))
    with pytest.raises(ValueError, match="shininess"):
        sp.Material(shininess=-1)
    with pytest.raises(ValueError, match="alpha"):
        sp.Material(alpha=1.5)
    with pytest.raises(ValueError, match="diffuse"):
        sp.Material(diffuse=(1, float("nan"), 0))
    m = sp.Material()
    np.testing.assert_allclose(m.ambient, 0.2)
    np.testing.assert_allclose(m.diffuse, 0.8)
    assert m.shininess == 0 and m.alpha == 1 and not m.specular.any() and not m.emission.any()


@pytest.mark.parametrize("specular", ["phong", "blinn"])
@pytest.mark.parametrize("local", [False, True])
@pytest.mark.parametrize("shininess", [0.0, 1.0, 37.0, 12.5])
def test_span_lighting_equals_pointwise(specular, local, shininess):
    """illuminate_span (structure of arrays, light by light) == illuminate at every point."""
    from speculum.lighting.equation import illuminate_span
    rng = np.random.default_rng(11)
    lt = lights(sp.DirectionalLight(rng.normal(size=3), ambient=rng.random(3)),
                sp.PointLight(rng.normal(size=3) * 3, attenuation=(1, 0.2, 0.05), ambient=rng.random(3)),
                sp.SpotLight(rng.normal(size=3) * 3, rng.normal(size=3), cutoff=60, exponent=0),
                sp.SpotLight(rng.normal(size=3) * 3, rng.normal(size=3), cutoff=70, exponent=3.5),
                sp.SpotLight(rng.normal(size=3) * 3, rng.normal(size=3), cutoff=80, exponent=4))
    n = 257
    P = rng.normal(size=(3, n)) * 2
    N = rng.normal(size=(3, n))
    N /= np.linalg.norm(N, axis=0)
    N[:, :5] = 0.0                                  # zero normals too
    mats = np.stack([row(ambient=rng.random(3), diffuse=rng.random(3), specular=rng.random(3),
                         emission=rng.random(3) * 0.1, shininess=shininess) for _ in range(n)])
    prim, sec, work = np.zeros((3, n)), np.zeros((3, n)), np.zeros((12, n))
    model = SPECULAR_PHONG if specular == "phong" else SPECULAR_BLINN
    amb = np.array([0.2, 0.1, 0.3])
    illuminate_span(n, P, N, mats, False, lt, len(lt), amb, local, model, prim, sec, work)
    for k in range(n):
        a, b = _compiled(P[:, k], N[:, k], mats[k], lt, amb, local, specular)
        np.testing.assert_allclose(prim[:, k], a, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(sec[:, k], b, rtol=1e-9, atol=1e-12)
    # one material for the whole span: its products with each light formed once
    one = mats[:1].copy()
    illuminate_span(n, P, N, one, True, lt, len(lt), amb, local, model, prim, sec, work)
    for k in range(n):
        a, b = _compiled(P[:, k], N[:, k], one[0], lt, amb, local, specular)
        np.testing.assert_allclose(prim[:, k], a, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(sec[:, k], b, rtol=1e-9, atol=1e-12)
