"""The lighting equation: one compiled function for every shading model, the GL API and
the ray tracer.

Per RGB channel, with the material's coefficients k and the light's colours I:

    primary   = ke + ka * Ia_scene + sum_l att_l * spot_l * (ka * Ia_l + kd * Id_l * max(N.L, 0))
    secondary = sum_l att_l * spot_l * ks * Is_l * spec_l,   spec_l = 0 where N.L <= 0

spec is Phong's (R.V)^n or Blinn's (N.H)^n (``models.py``).  V is the true direction to
the eye (local viewer) or (0, 0, 1) (viewer at infinity, OpenGL's default, where Blinn's
H is constant for a directional light).  Without separate specular the caller adds
secondary to primary before texturing; with it, after (GL_SEPARATE_SPECULAR_COLOR).
"""
import math

from ..core.jit import kernel
from .attenuation import incident
from .lights import L_AMBIENT, L_DIFFUSE, L_SPECULAR
from .material import M_AMBIENT, M_DIFFUSE, M_EMISSION, M_SHININESS, M_SPECULAR
from .models import SPECULAR_PHONG, blinn, lambert, phong


@kernel
def illuminate(px, py, pz, nx, ny, nz, material, lights, n_lights, scene_ambient,
               local_viewer, specular_model, out):
    """Evaluate the equation at eye-space point p with unit normal n (a zero normal gets
    ambient and emission only).

    material: (MATERIAL_SIZE,) row; lights: (L, LIGHT_SIZE); scene_ambient: (3,)
    out: (6,) <- primary RGB, secondary (specular) RGB, both unclamped.
    """
    if local_viewer:
        vx, vy, vz = -px, -py, -pz
        vn = math.sqrt(vx * vx + vy * vy + vz * vz)
        if vn > 0.0:
            vx /= vn
            vy /= vn
            vz /= vn
    else:
        vx, vy, vz = 0.0, 0.0, 1.0
    shin = material[M_SHININESS]
    for c in range(3):
        out[c] = material[M_EMISSION + c] + material[M_AMBIENT + c] * scene_ambient[c]
        out[3 + c] = 0.0
    for i in range(n_lights):
        light = lights[i]
        lx, ly, lz, f = incident(light, px, py, pz)
        if f == 0.0:
            continue
        ndl = nx * lx + ny * ly + nz * lz
        dif = lambert(ndl)
        if ndl > 0.0:
            if specular_model == SPECULAR_PHONG:
                s = phong(nx, ny, nz, lx, ly, lz, vx, vy, vz, shin)
            else:
                s = blinn(nx, ny, nz, lx, ly, lz, vx, vy, vz, shin)
        else:
            s = 0.0
        for c in range(3):
            out[c] += f * (material[M_AMBIENT + c] * light[L_AMBIENT + c]
                           + material[M_DIFFUSE + c] * light[L_DIFFUSE + c] * dif)
            out[3 + c] += f * material[M_SPECULAR + c] * light[L_SPECULAR + c] * s
