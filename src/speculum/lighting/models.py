"""Illumination models (lecture: "Modelos de iluminação empíricos"): pure functions of the
geometry at a point, per light.  Vectors are unit, in eye space:

    n: surface normal   l: towards the light   v: towards the viewer

A new specular model is one function here plus its code in SPECULAR_MODELS; the lighting
equation (``equation.py``) dispatches on that code and nothing else changes.
"""
import math

from ..core.jit import kernel

SPECULAR_PHONG = 0   # (R.V)^n, R = 2N(N.L) - L        (Phong 1975)
SPECULAR_BLINN = 1   # (N.H)^n, H = (L + V)/|L + V|    (Blinn 1977; what OpenGL computes)
SPECULAR_MODELS = {"phong": SPECULAR_PHONG, "blinn": SPECULAR_BLINN}


@kernel
def lambert(n_dot_l):
    """Ideal diffuse reflection: radiant flux proportional to cos(theta) = N.L, 0 behind."""
    return max(n_dot_l, 0.0)


@kernel
def specular_power(c, shininess):
    """max(c, 0)^n with 0^0 = 1 (GL: shininess 0 gives full specular wherever lit).

    Integer exponents (the usual case) go by repeated squaring: a handful of
    multiplications instead of a libm pow call."""
    if c <= 0.0:
        return 1.0 if shininess == 0.0 else 0.0
    k = int(shininess)
    if k == shininess and k <= 1024:
        r = 1.0
        b = c
        while k > 0:
            if k & 1:
                r *= b
            b *= b
            k >>= 1
        return r
    return c ** shininess


@kernel
def phong(nx, ny, nz, lx, ly, lz, vx, vy, vz, shininess):
    """Phong's specular term (R.V)^n with R = 2N(N.L) - L, the mirror direction of L."""
    ndl = nx * lx + ny * ly + nz * lz
    rx = 2.0 * ndl * nx - lx
    ry = 2.0 * ndl * ny - ly
    rz = 2.0 * ndl * nz - lz
    return specular_power(rx * vx + ry * vy + rz * vz, shininess)


@kernel
def blinn(nx, ny, nz, lx, ly, lz, vx, vy, vz, shininess):
    """Blinn's specular term (N.H)^n with the half vector H = (L + V)/|L + V|."""
    hx, hy, hz = lx + vx, ly + vy, lz + vz
    hh = hx * hx + hy * hy + hz * hz
    if hh == 0.0:           # L = -V: no half vector, no highlight
        return 0.0
    return specular_power((nx * hx + ny * hy + nz * hz) / math.sqrt(hh), shininess)
