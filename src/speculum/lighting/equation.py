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
from .lights import (L_AMBIENT, L_ATTEN, L_COS_CUTOFF, L_DIFFUSE, L_EXPONENT, L_POSITION,
                     L_SPECULAR, L_SPOT_DIR)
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


@kernel
def _power_uniform(base, r, n, exponent):
    """r[:n] <- base[:n] ** exponent for one exponent shared by the span: by repeated
    squaring when it is a small integer (simple loops the compiler vectorises), else pow.
    base is overwritten.  0^0 = 1, like specular_power."""
    k = int(exponent)
    if k == exponent and k <= 1024:
        for i in range(n):
            r[i] = 1.0
        while k > 0:
            if k & 1:
                for i in range(n):
                    r[i] *= base[i]
            for i in range(n):
                base[i] *= base[i]
            k >>= 1
    else:
        for i in range(n):
            r[i] = base[i] ** exponent if base[i] > 0.0 else (1.0 if exponent == 0.0 else 0.0)


@kernel
def illuminate_span(n, P, N, mats, one_material, lights, n_lights, scene_ambient, local_viewer,
                    specular_model, prim, sec, work):
    """The lighting equation for n points at once, structure of arrays, light by light.

    P, N: (3, >= n) eye-space points and unit normals; mats: (>= n, MATERIAL_SIZE) rows,
    or with one_material a single row (mats[0]) for every point: the material x light
    products are then formed once per light, as Mesa precomputes them;
    prim, sec: (3, >= n) out, unclamped, as ``illuminate``'s; work: (12, >= n) scratch.
    The per-light loops are branch-free over the span (selects), so they vectorise; the
    result equals ``illuminate`` at every point (tested).  The span must share one
    shininess (mats[:, M_SHININESS]); callers fall back to ``illuminate`` otherwise.
    """
    V = work[0:3]
    L = work[3:6]
    F = work[6]
    DIF = work[7]
    B = work[8]
    SP = work[9]
    for i in range(n):
        mi = 0 if one_material else i
        for c in range(3):
            prim[c, i] = mats[mi, M_EMISSION + c] + mats[mi, M_AMBIENT + c] * scene_ambient[c]
            sec[c, i] = 0.0
        if local_viewer:
            vx, vy, vz = -P[0, i], -P[1, i], -P[2, i]
            vn = math.sqrt(vx * vx + vy * vy + vz * vz)
            inv = 1.0 / vn if vn > 0.0 else 0.0
            V[0, i], V[1, i], V[2, i] = vx * inv, vy * inv, vz * inv
        else:
            V[0, i], V[1, i], V[2, i] = 0.0, 0.0, 1.0
    shin = mats[0, M_SHININESS]
    for li in range(n_lights):
        light = lights[li]
        w = light[L_POSITION + 3]
        kc, kl, kq = light[L_ATTEN], light[L_ATTEN + 1], light[L_ATTEN + 2]
        cos_cut = light[L_COS_CUTOFF]
        sdx, sdy, sdz = light[L_SPOT_DIR], light[L_SPOT_DIR + 1], light[L_SPOT_DIR + 2]
        # direction to the light and distance attenuation
        if w != 0.0:
            lpx, lpy, lpz = light[L_POSITION] / w, light[L_POSITION + 1] / w, light[L_POSITION + 2] / w
            for i in range(n):
                lx, ly, lz = lpx - P[0, i], lpy - P[1, i], lpz - P[2, i]
                d = math.sqrt(lx * lx + ly * ly + lz * lz)
                inv = 1.0 / d if d > 0.0 else 0.0
                L[0, i], L[1, i], L[2, i] = lx * inv, ly * inv, lz * inv
                F[i] = 1.0 / (kc + kl * d + kq * d * d)
        else:
            for i in range(n):
                L[0, i], L[1, i], L[2, i] = light[L_POSITION], light[L_POSITION + 1], light[L_POSITION + 2]
                F[i] = 1.0
        if cos_cut > -1.5:       # spot: inside the cone cos^e, outside 0 (the ambient too)
            e = light[L_EXPONENT]
            for i in range(n):
                c = -(L[0, i] * sdx + L[1, i] * sdy + L[2, i] * sdz)
                SP[i] = 1.0 if c >= cos_cut else 0.0         # inside the cone
                B[i] = c if (c >= cos_cut and c > 0.0) else 0.0
            if e == 0.0:
                for i in range(n):
                    F[i] *= SP[i]
            else:
                for i in range(n):
                    F[i] *= SP[i]
                _power_uniform(B, SP, n, e)
                for i in range(n):
                    F[i] *= SP[i]
        # Lambert, and the base of the specular power (no specular where N.L <= 0)
        for i in range(n):
            ndl = N[0, i] * L[0, i] + N[1, i] * L[1, i] + N[2, i] * L[2, i]
            DIF[i] = max(ndl, 0.0)
            if specular_model == SPECULAR_PHONG:
                rx = 2.0 * ndl * N[0, i] - L[0, i]
                ry = 2.0 * ndl * N[1, i] - L[1, i]
                rz = 2.0 * ndl * N[2, i] - L[2, i]
                base = rx * V[0, i] + ry * V[1, i] + rz * V[2, i]
            else:
                hx, hy, hz = L[0, i] + V[0, i], L[1, i] + V[1, i], L[2, i] + V[2, i]
                hh = hx * hx + hy * hy + hz * hz
                base = (N[0, i] * hx + N[1, i] * hy + N[2, i] * hz) / math.sqrt(hh) if hh > 0.0 else 0.0
            B[i] = max(base, 0.0)
        if shin == 0.0:          # x^0 = 1, and 0^0 = 1 too (GL)
            for i in range(n):
                SP[i] = 1.0
        else:
            _power_uniform(B, SP, n, shin)
        if one_material:
            for c in range(3):
                amb = mats[0, M_AMBIENT + c] * light[L_AMBIENT + c]
                dif = mats[0, M_DIFFUSE + c] * light[L_DIFFUSE + c]
                spe = mats[0, M_SPECULAR + c] * light[L_SPECULAR + c]
                for i in range(n):
                    lit = N[0, i] * L[0, i] + N[1, i] * L[1, i] + N[2, i] * L[2, i] > 0.0
                    prim[c, i] += F[i] * (amb + dif * DIF[i])
                    sec[c, i] += F[i] * spe * (SP[i] if lit else 0.0)
        else:
            for i in range(n):
                f = F[i]
                lit = N[0, i] * L[0, i] + N[1, i] * L[1, i] + N[2, i] * L[2, i] > 0.0
                s = SP[i] if lit else 0.0
                for c in range(3):
                    prim[c, i] += f * (mats[i, M_AMBIENT + c] * light[L_AMBIENT + c]
                                       + mats[i, M_DIFFUSE + c] * light[L_DIFFUSE + c] * DIF[i])
                    sec[c, i] += f * mats[i, M_SPECULAR + c] * light[L_SPECULAR + c] * s
