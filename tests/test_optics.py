"""speculum.optics against the lecture's closed forms: the law of reflection
(theta_r = theta_i, R = 2N(N.L) - L), Snell's law n1 sin(theta_1) = n2 sin(theta_2), total
internal reflection past asin(n2/n1), Fresnel (normal incidence, Brewster's angle,
reciprocity), Schlick, Beer-Lambert.  Every scalar kernel is checked against its NumPy
version (the tests take the implementation as a parameter)."""
import math

import numpy as np
import pytest

from speculum import optics as O

RNG = np.random.default_rng(7)


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _random_incidence(n=200):
    """Unit normals and unit travel directions arriving at them from above (d.n < 0)."""
    nrm = _unit(RNG.normal(size=(n, 3)))
    d = _unit(RNG.normal(size=(n, 3)))
    d = np.where((np.sum(d * nrm, -1) > 0)[:, None], -d, d)
    return d, nrm


def _reflect_kernel(d, n):
    return np.array([O.reflect(*a, *b) for a, b in zip(d, n)])


def _refract_kernel(d, n, eta):
    out = [O.refract(*a, *b, e) for a, b, e in zip(d, n, np.broadcast_to(eta, len(d)))]
    return np.array([o[:3] for o in out]), ~np.array([o[3] for o in out])


@pytest.mark.parametrize("reflect", [O.reflect_np, _reflect_kernel], ids=["numpy", "kernel"])
def test_law_of_reflection(reflect):
    d, n = _random_incidence()
    r = reflect(d, n)
    cos_i = -np.sum(d * n, -1)
    cos_r = np.sum(r * n, -1)
    np.testing.assert_allclose(cos_r, cos_i, atol=1e-12)             # theta_r = theta_i
    np.testing.assert_allclose(np.linalg.norm(r, axis=-1), 1.0, atol=1e-12)
    # r lies in the plane of the incident ray and the normal
    np.testing.assert_allclose(np.einsum("ij,ij->i", np.cross(d, n), r), 0.0, atol=1e-12)
    # the lecture's form, with L = -d pointing back towards the source
    L = -d
    np.testing.assert_allclose(r, 2 * n * np.sum(n * L, -1, keepdims=True) - L, atol=1e-12)


@pytest.mark.parametrize("refract", [O.refract_np, _refract_kernel], ids=["numpy", "kernel"])
@pytest.mark.parametrize("n1,n2", [(1.0, 1.5), (1.5, 1.0), (1.33, 1.0), (1.0, 2.4)])
def test_snell(refract, n1, n2):
    d, n = _random_incidence()
    t, tir = refract(d, n, n1 / n2)
    sin_i = np.linalg.norm(np.cross(d, n), axis=-1)
    expect_tir = sin_i >= n2 / n1
    np.testing.assert_array_equal(tir, expect_tir)
    ok = ~tir
    sin_t = np.linalg.norm(np.cross(t[ok], n[ok]), axis=-1)
    np.testing.assert_allclose(n1 * sin_i[ok], n2 * sin_t, atol=1e-12)   # n1 sin = n2 sin
    np.testing.assert_allclose(np.linalg.norm(t[ok], axis=-1), 1.0, atol=1e-12)
    assert np.all(np.sum(t[ok] * n[ok], -1) < 0)                          # goes through
    np.testing.assert_allclose(np.einsum("ij,ij->i", np.cross(d[ok], n[ok]), t[ok]), 0.0,
                               atol=1e-12)                                 # coplanar
    assert np.all(t[tir] == 0)


def test_refract_either_normal_side_and_normal_incidence():
    d = np.array([0.0, -1.0, 0.0])
    for n in ([0, 1, 0], [0, -1, 0]):
        t, tir = O.refract_np(d, np.array(n, float), 1 / 1.5)
        np.testing.assert_allclose(t, d)
        assert not tir
        assert O.refract(*d, *n, 1 / 1.5) == (0.0, -1.0, 0.0, True)


@pytest.mark.parametrize("crit", [O.critical_angle, O.critical_angle_np], ids=["kernel", "numpy"])
def test_critical_angle_and_tir_boundary(crit):
    n1, n2 = 1.5, 1.0
    tc = crit(n1, n2)
    assert tc == pytest.approx(math.asin(1 / 1.5))
    assert math.isnan(crit(1.0, 1.5)) and math.isnan(crit(1.5, 1.5))
    n = (0.0, 1.0, 0.0)
    for delta, tir in ((-1e-6, False), (1e-6, True)):
        a = tc + delta
        d = (math.sin(a), -math.cos(a), 0.0)
        assert (not O.refract(*d, *n, n1 / n2)[3]) == tir
        assert bool(O.refract_np(np.array(d), np.array(n), n1 / n2)[1]) == tir
    # at the critical angle the transmitted ray grazes the surface
    a = tc - 1e-9
    t = O.refract(math.sin(a), -math.cos(a), 0.0, *n, n1 / n2)
    assert abs(t[1]) < 1e-3 and t[0] > 0.999


def _fresnel_kernel(c, n1, n2):
    out = np.array([O.fresnel_dielectric(ci, n1, n2) for ci in np.atleast_1d(c)])
    return out[:, 0], out[:, 1], out[:, 2]


@pytest.mark.parametrize("fresnel", [O.fresnel_dielectric_np, _fresnel_kernel], ids=["numpy", "kernel"])
def test_fresnel_closed_forms(fresnel):
    for n1, n2 in ((1.0, 1.5), (1.5, 1.0), (1.0, 1.33)):
        R, Rs, Rp = (np.ravel(a)[0] for a in fresnel(1.0, n1, n2))
        r0 = ((n1 - n2) / (n1 + n2)) ** 2
        assert R == pytest.approx(r0) and Rs == pytest.approx(r0) and Rp == pytest.approx(r0)
        # Brewster's angle: tan(theta_B) = n2 / n1, the p-polarised reflectance vanishes
        tb = math.atan(n2 / n1)
        R, Rs, Rp = (np.ravel(a)[0] for a in fresnel(math.cos(tb), n1, n2))
        assert Rp == pytest.approx(0.0, abs=1e-15)
        assert Rs > 0.01 and R == pytest.approx(Rs / 2)
    # grazing incidence reflects everything; total internal reflection too
    assert np.ravel(fresnel(0.0, 1.0, 1.5)[0])[0] == pytest.approx(1.0)
    tc = math.asin(1 / 1.5)
    assert np.ravel(fresnel(math.cos(tc + 0.01), 1.5, 1.0)[0])[0] == 1.0
    assert np.ravel(fresnel(math.cos(tc - 0.01), 1.5, 1.0)[0])[0] < 1.0


def test_fresnel_reciprocity_and_range():
    """R(theta_1; n1 -> n2) = R(theta_2; n2 -> n1) for the two angles Snell relates."""
    th1 = np.linspace(0.0, math.pi / 2 - 1e-3, 50)
    n1, n2 = 1.0, 1.5
    th2 = np.arcsin(n1 / n2 * np.sin(th1))
    a = O.fresnel_dielectric_np(np.cos(th1), n1, n2)
    b = O.fresnel_dielectric_np(np.cos(th2), n2, n1)
    for x, y in zip(a, b):
        np.testing.assert_allclose(x, y, atol=1e-12)
    assert np.all((a[0] >= 0) & (a[0] <= 1))
    assert np.all(np.diff(a[0][th1 > math.atan(1.5)]) > 0)       # rises to 1 past Brewster


@pytest.mark.parametrize("schlick", [O.schlick, O.schlick_np], ids=["kernel", "numpy"])
def test_schlick(schlick):
    assert float(schlick(1.0, 1.0, 1.5)) == pytest.approx(0.04)
    assert float(schlick(0.0, 1.0, 1.5)) == pytest.approx(1.0)
    assert float(schlick(math.cos(math.asin(1 / 1.5) + 0.01), 1.5, 1.0)) == 1.0
    # close to the exact reflectance for glass
    c = np.linspace(0.05, 1.0, 40)
    exact = O.fresnel_dielectric_np(c, 1.0, 1.5)[0]
    approx = np.array([float(schlick(x, 1.0, 1.5)) for x in c])
    assert np.max(np.abs(exact - approx)) < 0.04
    # leaving the denser medium, evaluated at the transmitted angle: the same value as
    # entering it at that angle
    th2 = 0.3
    th1 = math.asin(math.sin(th2) / 1.5)              # 1.5 sin(theta_1) = sin(theta_2)
    assert float(schlick(math.cos(th1), 1.5, 1.0)) == pytest.approx(
        float(schlick(math.cos(th2), 1.0, 1.5)))


def test_schlick_kernel_matches_numpy():
    c = np.linspace(0.0, 1.0, 31)
    for n1, n2 in ((1.0, 1.5), (1.5, 1.0)):
        np.testing.assert_allclose([O.schlick(x, n1, n2) for x in c], O.schlick_np(c, n1, n2))


def test_beer_lambert():
    sigma = np.array([0.1, 0.5, 2.0])
    np.testing.assert_allclose(O.beer_lambert_np(sigma, 3.0), np.exp(-sigma * 3.0))
    np.testing.assert_allclose(O.beer_lambert_np(sigma, 1.0) * O.beer_lambert_np(sigma, 2.0),
                               O.beer_lambert_np(sigma, 3.0))       # multiplicative in d
    assert O.beer_lambert(0.5, 2.0) == pytest.approx(math.exp(-1.0))
    assert O.beer_lambert(0.0, 10.0) == 1.0
    np.testing.assert_allclose(O.beer_lambert_np(sigma, np.array([[1.0], [2.0]])).shape, (2, 3))


def test_bad_shapes():
    with pytest.raises(ValueError):
        O.reflect_np(np.zeros(2), np.zeros(2))
