"""What arrives from a light at a point: direction L, distance attenuation, spot factor."""
import math

from ..core.jit import inline_kernel, kernel
from .lights import L_ATTEN, L_COS_CUTOFF, L_EXPONENT, L_POSITION, L_SPOT_DIR


@kernel
def distance_attenuation(kc, kl, kq, d):
    """f_att = 1 / (kc + kl*d + kq*d^2)  (lecture: "atenuação da luz")."""
    return 1.0 / (kc + kl * d + kq * d * d)


@inline_kernel
def incident(light, px, py, pz):
    """Unit vector towards the light and attenuation * spot factor at the eye-space point p.

    light: (LIGHT_SIZE,) packed row.  Returns (lx, ly, lz, att * spot).
    Attenuation only for positional lights; the spot factor for every light whose cutoff is
    not 180, directional ones included (OpenGL; piglit infinite-spot-light).
    """
    w = light[L_POSITION + 3]
    if w != 0.0:
        lx = light[L_POSITION] / w - px
        ly = light[L_POSITION + 1] / w - py
        lz = light[L_POSITION + 2] / w - pz
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        if d > 0.0:
            inv = 1.0 / d
            lx *= inv
            ly *= inv
            lz *= inv
        f = distance_attenuation(light[L_ATTEN], light[L_ATTEN + 1], light[L_ATTEN + 2], d)
    else:
        lx, ly, lz = light[L_POSITION], light[L_POSITION + 1], light[L_POSITION + 2]
        f = 1.0
    cos_cut = light[L_COS_CUTOFF]
    if cos_cut > -1.5:   # a spot: lights only inside the cone, cos(alpha)^n fall-off
        c = -(lx * light[L_SPOT_DIR] + ly * light[L_SPOT_DIR + 1] + lz * light[L_SPOT_DIR + 2])
        if c >= cos_cut:
            e = light[L_EXPONENT]
            f *= 1.0 if e == 0.0 else (c ** e if c > 0.0 else 0.0)
        else:
            f = 0.0
    return lx, ly, lz, f
