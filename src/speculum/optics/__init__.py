"""Optics at a boundary between media: reflection, refraction (Snell), the critical angle,
Fresnel (exact and Schlick) and Beer-Lambert absorption.

Each function is a scalar Numba kernel (for the ray tracer's kernels) and, with the
suffix ``_np``, a vectorised NumPy version; see :mod:`speculum.optics.optics`.
"""
from .optics import (beer_lambert, beer_lambert_np, critical_angle, critical_angle_np,  # noqa: F401
                     fresnel_dielectric, fresnel_dielectric_np, reflect, reflect_np, refract,
                     refract_np, schlick, schlick_np)
from .optics import __all__  # noqa: F401
