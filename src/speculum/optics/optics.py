"""Optics at a boundary between two media (lecture: "reflexão e refração").

The reflected and the transmitted ray lie in the plane of the incident ray and the
normal.  With unit vectors, ``d`` the direction the incident ray *travels* and ``n`` the
surface normal:

* reflection, theta_r = theta_i:   r = d - 2 (d.n) n, which is the lecture's
  R = 2N(N.L) - L written for L = -d (L points from the surface towards where the
  light came from);
* refraction, Snell's law n1 sin(theta_1) = n2 sin(theta_2), with the index ratio
  eta = n1 / n2 (n1: the medium the ray leaves, n2: the one it enters; the relative index
  n21 = n2 / n1 = v1 / v2 is 1 / eta):  t = eta d + (eta cos_i - cos_t) n_i, where n_i
  is n turned towards the incident side, cos_i = -d.n_i and
  cos_t = sqrt(1 - eta^2 (1 - cos_i^2));
* total internal reflection (only from the denser medium, n1 > n2) when
  sin(theta_i) >= n2 / n1, i.e. past the critical angle asin(n2 / n1): no transmitted ray;
* Fresnel's equations for a dielectric (unpolarised light is the mean of the s and p
  polarisations):

      Rs = ((n1 cos_i - n2 cos_t) / (n1 cos_i + n2 cos_t))^2
      Rp = ((n1 cos_t - n2 cos_i) / (n1 cos_t + n2 cos_i))^2
      R  = (Rs + Rp) / 2,   T = 1 - R,   R = 1 under total internal reflection

  At normal incidence R = ((n1 - n2) / (n1 + n2))^2; at Brewster's angle
  tan(theta_B) = n2 / n1, Rp = 0;
* Schlick's approximation R = R0 + (1 - R0)(1 - cos)^5 with R0 = ((n1 - n2)/(n1 + n2))^2
  (cos is cos_i entering the denser medium and cos_t leaving it);
* Beer-Lambert absorption in a medium: the transmitted fraction after a distance d is
  exp(-sigma_a d), per RGB channel.

Every function comes twice:

* a scalar Numba kernel (``reflect``, ``refract``, ``critical_angle``,
  ``fresnel_dielectric``, ``schlick``, ``beer_lambert``) usable inside other kernels
  (the ray tracer's) and callable from Python with scalars; vectors are passed as
  components, results are tuples;
* a vectorised NumPy version with the suffix ``_np`` (``reflect_np(d, n)`` on (..., 3)
  arrays, ...), which broadcasts and is the reference the tests compare the kernels with.
"""
import math

import numpy as np

from ..core.jit import kernel

__all__ = ["reflect", "refract", "critical_angle", "fresnel_dielectric", "schlick",
           "beer_lambert", "reflect_np", "refract_np", "critical_angle_np",
           "fresnel_dielectric_np", "schlick_np", "beer_lambert_np"]


# ------------------------------------------------------------------- scalar kernels
@kernel
def reflect(dx, dy, dz, nx, ny, nz):
    """Mirror direction of the travel direction d about the unit normal n (either side):
    r = d - 2 (d.n) n  (theta_r = theta_i).  Returns (rx, ry, rz)."""
    k = 2.0 * (dx * nx + dy * ny + dz * nz)
    return dx - k * nx, dy - k * ny, dz - k * nz


@kernel
def refract(dx, dy, dz, nx, ny, nz, eta):
    """Transmitted direction of the unit travel direction d through a surface with unit
    normal n (either side; it is turned towards the incident side), eta = n1 / n2.

    Returns (tx, ty, tz, ok): the unit transmitted direction and True, or (0, 0, 0, False)
    under total internal reflection (eta sin(theta_i) >= 1, the lecture's
    sin(theta_i) >= n2 / n1)."""
    c = -(dx * nx + dy * ny + dz * nz)
    if c < 0.0:                       # n points along d: use -n, the incident side
        nx, ny, nz, c = -nx, -ny, -nz, -c
    sin2_t = eta * eta * (1.0 - c * c)
    if sin2_t >= 1.0:
        return 0.0, 0.0, 0.0, False
    cos_t = math.sqrt(1.0 - sin2_t)
    k = eta * c - cos_t
    return eta * dx + k * nx, eta * dy + k * ny, eta * dz + k * nz, True


@kernel
def critical_angle(n1, n2):
    """The critical angle asin(n2 / n1) in radians, going from index n1 into n2; NaN when
    n1 <= n2 (no total internal reflection from the less dense medium)."""
    if n1 <= n2:
        return math.nan
    return math.asin(n2 / n1)


@kernel
def fresnel_dielectric(cos_i, n1, n2):
    """Exact Fresnel reflectance of a dielectric boundary for light arriving in medium n1
    at an angle with cosine ``cos_i`` (its absolute value is used) onto medium n2.

    Returns (R, Rs, Rp): unpolarised (Rs + Rp) / 2, and the s (perpendicular) and p
    (parallel) components.  (1, 1, 1) under total internal reflection."""
    ci = min(abs(cos_i), 1.0)
    sin2_t = (n1 / n2) ** 2 * (1.0 - ci * ci)
    if sin2_t >= 1.0:
        return 1.0, 1.0, 1.0
    ct = math.sqrt(1.0 - sin2_t)
    rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct)
    rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci)
    rs *= rs
    rp *= rp
    return 0.5 * (rs + rp), rs, rp


@kernel
def schlick(cos_i, n1, n2):
    """Schlick's approximation of the unpolarised Fresnel reflectance, R0 + (1 - R0)
    (1 - cos)^5 with R0 = ((n1 - n2) / (n1 + n2))^2; cos is |cos_i| entering a denser
    medium and cos_t leaving it (1 under total internal reflection)."""
    r0 = (n1 - n2) / (n1 + n2)
    r0 *= r0
    c = min(abs(cos_i), 1.0)
    if n1 > n2:
        sin2_t = (n1 / n2) ** 2 * (1.0 - c * c)
        if sin2_t >= 1.0:
            return 1.0
        c = math.sqrt(1.0 - sin2_t)
    m = 1.0 - c
    return r0 + (1.0 - r0) * m * m * m * m * m


@kernel
def beer_lambert(sigma_a, distance):
    """Fraction of light left after ``distance`` in a medium with absorption coefficient
    ``sigma_a`` (per unit length): exp(-sigma_a * distance)."""
    return math.exp(-sigma_a * distance)


# ------------------------------------------------------------------- NumPy versions
def _vec(a, name):
    a = np.asarray(a, dtype=np.float64)
    if a.shape[-1:] != (3,):
        raise ValueError(f"{name} must have shape (..., 3), got {a.shape}")
    return a


def reflect_np(d, n):
    """r = d - 2 (d.n) n for travel directions d and unit normals n: (..., 3) arrays
    (broadcast) -> (..., 3)."""
    d, n = _vec(d, "d"), _vec(n, "n")
    return d - 2.0 * np.sum(d * n, axis=-1, keepdims=True) * n


def refract_np(d, n, eta):
    """Snell's law for unit travel directions d (..., 3), unit normals n (..., 3) (either
    side) and index ratios eta = n1 / n2 (scalar or (...)).

    Returns (t, tir): t (..., 3) the unit transmitted directions (0 where tir), tir (...)
    bool, True where the ray is totally internally reflected."""
    d, n = _vec(d, "d"), _vec(n, "n")
    eta = np.asarray(eta, dtype=np.float64)
    c = -np.sum(d * n, axis=-1)
    flip = c < 0
    n = np.where(flip[..., None], -n, n)
    c = np.abs(c)
    sin2_t = eta * eta * (1.0 - c * c)
    tir = sin2_t >= 1.0
    cos_t = np.sqrt(np.maximum(1.0 - sin2_t, 0.0))
    t = eta[..., None] * d + (eta * c - cos_t)[..., None] * n
    return np.where(tir[..., None], 0.0, t), tir


def critical_angle_np(n1, n2):
    """asin(n2 / n1) in radians (NaN where n1 <= n2), broadcast over arrays."""
    n1 = np.asarray(n1, dtype=np.float64)
    n2 = np.asarray(n2, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n1 > n2, np.arcsin(np.minimum(n2 / n1, 1.0)), np.nan)


def fresnel_dielectric_np(cos_i, n1, n2):
    """Exact dielectric Fresnel reflectance, broadcast: returns (R, Rs, Rp) arrays, 1 under
    total internal reflection.  See :func:`fresnel_dielectric`."""
    ci = np.minimum(np.abs(np.asarray(cos_i, dtype=np.float64)), 1.0)
    n1 = np.asarray(n1, dtype=np.float64)
    n2 = np.asarray(n2, dtype=np.float64)
    sin2_t = (n1 / n2) ** 2 * (1.0 - ci * ci)
    tir = sin2_t >= 1.0
    ct = np.sqrt(np.maximum(1.0 - sin2_t, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        rs = ((n1 * ci - n2 * ct) / (n1 * ci + n2 * ct)) ** 2
        rp = ((n1 * ct - n2 * ci) / (n1 * ct + n2 * ci)) ** 2
    rs = np.where(tir, 1.0, rs)
    rp = np.where(tir, 1.0, rp)
    return 0.5 * (rs + rp), rs, rp


def schlick_np(cos_i, n1, n2):
    """Schlick's approximation, broadcast.  See :func:`schlick`."""
    c = np.minimum(np.abs(np.asarray(cos_i, dtype=np.float64)), 1.0)
    n1 = np.asarray(n1, dtype=np.float64)
    n2 = np.asarray(n2, dtype=np.float64)
    r0 = ((n1 - n2) / (n1 + n2)) ** 2
    sin2_t = (n1 / n2) ** 2 * (1.0 - c * c)
    c = np.where(n1 > n2, np.sqrt(np.maximum(1.0 - sin2_t, 0.0)), c)
    r = r0 + (1.0 - r0) * (1.0 - c) ** 5
    return np.where((n1 > n2) & (sin2_t >= 1.0), 1.0, r)


def beer_lambert_np(sigma_a, distance):
    """exp(-sigma_a * distance), broadcast (e.g. sigma_a (3,) RGB and distance (N, 1))."""
    return np.exp(-np.asarray(sigma_a, dtype=np.float64) * np.asarray(distance, dtype=np.float64))
