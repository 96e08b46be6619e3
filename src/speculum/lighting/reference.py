"""The lighting equation written plainly in NumPy, term by term.

This is the readable reference that the compiled ``equation.illuminate`` is tested
against, and what :meth:`speculum.Frame.explain` uses to print the terms at a pixel.
"""
import numpy as np

from .lights import (L_AMBIENT, L_ATTEN, L_COS_CUTOFF, L_DIFFUSE, L_EXPONENT, L_POSITION,
                     L_SPECULAR, L_SPOT_DIR)
from .material import M_AMBIENT, M_DIFFUSE, M_EMISSION, M_SHININESS, M_SPECULAR


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def lighting_terms(p_eye, n_eye, material, lights, scene_ambient, local_viewer=False,
                   specular="blinn"):
    """Every term of the equation at N points.

    p_eye, n_eye: (N, 3) (n unit or zero); material: (MATERIAL_SIZE,) row;
    lights: (L, LIGHT_SIZE) rows; scene_ambient: (3,).
    Returns a dict of (N, 3) arrays ``emission``, ``scene_ambient`` and, per light i, a dict
    in ``lights[i]`` with ``L`` (N, 3), ``N.L`` (N,), ``attenuation``, ``spot`` (N,),
    ``ambient``, ``diffuse``, ``specular`` (N, 3); and the sums ``primary``, ``secondary``.
    """
    p = np.atleast_2d(np.asarray(p_eye, dtype=np.float64))
    n = np.atleast_2d(np.asarray(n_eye, dtype=np.float64))
    m = np.asarray(material, dtype=np.float64)
    ka, kd, ks = m[M_AMBIENT:M_AMBIENT + 3], m[M_DIFFUSE:M_DIFFUSE + 3], m[M_SPECULAR:M_SPECULAR + 3]
    shin = m[M_SHININESS]
    v = _unit(-p) if local_viewer else np.broadcast_to([0.0, 0.0, 1.0], p.shape)
    out = {"emission": np.broadcast_to(m[M_EMISSION:M_EMISSION + 3], p.shape).copy(),
           "scene_ambient": np.broadcast_to(ka * np.asarray(scene_ambient)[:3], p.shape).copy(),
           "lights": []}
    primary = out["emission"] + out["scene_ambient"]
    secondary = np.zeros_like(p)
    for light in np.atleast_2d(lights):
        pos = light[L_POSITION:L_POSITION + 4]
        if pos[3] != 0:
            to_light = pos[:3] / pos[3] - p
            d = np.linalg.norm(to_light, axis=1)
            l = _unit(to_light)
            kc, kl, kq = light[L_ATTEN:L_ATTEN + 3]
            att = 1.0 / (kc + kl * d + kq * d * d)
        else:
            l = np.broadcast_to(pos[:3], p.shape)
            att = np.ones(len(p))
        if light[L_COS_CUTOFF] > -1.5:
            c = -(l @ light[L_SPOT_DIR:L_SPOT_DIR + 3])
            e = light[L_EXPONENT]
            spot = np.where(c >= light[L_COS_CUTOFF],
                            1.0 if e == 0 else np.power(np.maximum(c, 0.0), e), 0.0)
        else:
            spot = np.ones(len(p))
        ndl = np.einsum("ij,ij->i", n, l)
        if specular == "phong":
            r = 2.0 * ndl[:, None] * n - l
            base = np.einsum("ij,ij->i", r, v)
        else:
            h = _unit(l + v)
            base = np.einsum("ij,ij->i", n, h)
        with np.errstate(divide="ignore", invalid="ignore"):
            spec = np.where(base > 0, np.power(np.maximum(base, 0.0), shin), 1.0 if shin == 0 else 0.0)
        spec = np.where(ndl > 0, spec, 0.0)
        f = (att * spot)[:, None]
        t = {"L": l, "N.L": ndl, "attenuation": att, "spot": spot,
             "ambient": f * ka * light[L_AMBIENT:L_AMBIENT + 3],
             "diffuse": f * kd * light[L_DIFFUSE:L_DIFFUSE + 3] * np.maximum(ndl, 0.0)[:, None],
             "specular": f * ks * light[L_SPECULAR:L_SPECULAR + 3] * spec[:, None]}
        out["lights"].append(t)
        primary = primary + t["ambient"] + t["diffuse"]
        secondary = secondary + t["specular"]
    out["primary"] = primary
    out["secondary"] = secondary
    return out
