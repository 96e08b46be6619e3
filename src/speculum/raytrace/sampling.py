"""Random numbers and sample placement for the ray tracer, all deterministic.

Every random number is a hash of a 64-bit *key* and a *dimension* (a counter-based
generator: splitmix64's finaliser), so that it depends only on what it is for, never on
the order rays are processed in or on the number of threads:

* the key of a primary ray is hash(hash(hash(seed), pixel index), sample index);
* the key of a child ray is hash(parent key, branch) (reflection, transmission, ...);
* the numbers a ray uses at its hit are uniform(key, dimension) for fixed dimensions.

Stratification.  With ``samples`` = k^2 per pixel, sample s sits in cell (s mod k,
s div k) of a k x k grid over the pixel, jittered inside it.  The 2-D samples of glossy
and translucent lobes use the same k x k strata, assigned to the pixel's samples in a
random order per pixel and per use (Kensler's hash permutation, "Correlated
Multi-Jittered Sampling", 2013), so that they are stratified and not correlated with the
image position.  An area light's m x m shadow samples are jittered in an m x m grid.
"""
import math

import numpy as np

from ..core.jit import kernel

_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S11 = np.uint64(11)
_INV53 = 1.0 / 9007199254740992.0        # 2^-53
_MASK32 = np.uint64(0xFFFFFFFF)


@kernel
def mix64(x):
    """splitmix64's finaliser: a bijective 64-bit hash."""
    x = np.uint64(x)
    x = (x ^ (x >> _S30)) * _M1
    x = (x ^ (x >> _S27)) * _M2
    return x ^ (x >> _S31)


@kernel
def hash2(key, n):
    """Hash of a key and a counter (uint64)."""
    return mix64(np.uint64(key) ^ mix64(np.uint64(n) + _GOLDEN))


@kernel
def uniform(key, dim):
    """A uniform number in [0, 1) for (key, dimension)."""
    return np.float64(hash2(key, dim) >> _S11) * _INV53


def pixel_key(seed, pixel):
    """The per-pixel key (Python side, for tests): hash(hash(seed), pixel)."""
    return int(hash2(mix64(np.uint64(seed)), np.uint64(pixel)))


@kernel
def _mul32(a, b):
    return (a * b) & _MASK32


@kernel
def permute(i, n, p):
    """Element i of a pseudo-random permutation of 0..n-1 selected by p (Kensler 2013)."""
    i = np.uint64(i)
    n = np.uint64(n)
    p = np.uint64(p) & _MASK32
    w = n - np.uint64(1)
    w |= w >> np.uint64(1)
    w |= w >> np.uint64(2)
    w |= w >> np.uint64(4)
    w |= w >> np.uint64(8)
    w |= w >> np.uint64(16)
    while True:
        i ^= p
        i = _mul32(i, np.uint64(0xE170893D))
        i ^= p >> np.uint64(16)
        i ^= (i & w) >> np.uint64(4)
        i ^= p >> np.uint64(8)
        i = _mul32(i, np.uint64(0x0929EB3F))
        i ^= p >> np.uint64(23)
        i ^= (i & w) >> np.uint64(1)
        i = _mul32(i, np.uint64(1) | (p >> np.uint64(27)))
        i = _mul32(i, np.uint64(0x6935FA69))
        i ^= (i & w) >> np.uint64(11)
        i = _mul32(i, np.uint64(0x74DCB303))
        i ^= (i & w) >> np.uint64(2)
        i = _mul32(i, np.uint64(0x9E501CC3))
        i ^= (i & w) >> np.uint64(2)
        i = _mul32(i, np.uint64(0xC860A3DF))
        i &= w
        i ^= i >> np.uint64(5)
        if i < n:
            break
    return np.int64((i + p) % n)


@kernel
def sample2d(key, pkey, sidx, spp, k, dim):
    """A 2-D sample in [0, 1)^2 for use ``dim`` of a ray: stratified over the pixel's
    spp = k^2 samples (in a per-pixel random order of the strata), jittered with the
    ray's own key.  With spp = 1, two plain uniform numbers."""
    u = uniform(key, dim)
    v = uniform(key, dim + 1)
    if spp <= 1:
        return u, v
    cell = permute(sidx, spp, hash2(pkey, dim))
    return ((cell % k) + u) / k, ((cell // k) + v) / k


@kernel
def concentric_disc(a, b):
    """Shirley and Chiu's concentric map of [0, 1)^2 onto the unit disc (keeps strata
    compact): (x, y)."""
    sx = 2.0 * a - 1.0
    sy = 2.0 * b - 1.0
    if sx == 0.0 and sy == 0.0:
        return 0.0, 0.0
    if abs(sx) > abs(sy):
        r = sx
        phi = (math.pi / 4.0) * (sy / sx)
    else:
        r = sy
        phi = math.pi / 2.0 - (math.pi / 4.0) * (sx / sy)
    return r * math.cos(phi), r * math.sin(phi)


@kernel
def onb(nx, ny, nz):
    """Two unit vectors completing the unit n to an orthonormal basis (Duff et al. 2017)."""
    s = 1.0 if nz >= 0.0 else -1.0
    a = -1.0 / (s + nz)
    b = nx * ny * a
    return (1.0 + s * nx * nx * a, s * b, -s * nx), (b, s + ny * ny * a, -ny)


@kernel
def lobe_exponent(spread):
    """The Phong-lobe exponent e = 2 / spread^2 - 2 of a glossiness / translucency in
    (0, 1] (Walter et al.'s match of a roughness to a Phong exponent)."""
    return 2.0 / (spread * spread) - 2.0


@kernel
def sample_lobe(wx, wy, wz, exponent, a, b):
    """A direction around the unit axis w with density proportional to cos(alpha)^e
    (alpha: the angle to w), from the 2-D sample (a, b): cos(alpha) = a^(1 / (e + 1))."""
    c = a ** (1.0 / (exponent + 1.0))
    s = math.sqrt(max(0.0, 1.0 - c * c))
    phi = 2.0 * math.pi * b
    t1, t2 = onb(wx, wy, wz)
    x = s * math.cos(phi)
    y = s * math.sin(phi)
    return (x * t1[0] + y * t2[0] + c * wx, x * t1[1] + y * t2[1] + c * wy,
            x * t1[2] + y * t2[2] + c * wz)
