"""Atmospheric attenuation (lecture: "atenuação atmosférica"; fog, depth cueing).

The colour reaching the eye is I = s * I_o + (1 - s) * I_fog, with 0 <= s <= 1 a function
of the distance c = |z_eye| (OpenGL's eye-plane approximation, as Mesa computes it):

    linear: s = (end - c) / (end - start)     the lecture's blend between z_min and z_max
    exp:    s = exp(-density * c)
    exp2:   s = exp(-(density * c)^2)

c is interpolated per vertex and s evaluated per fragment.
"""
import math

import numpy as np

from ..core.color import rgb
from ..core.jit import kernel

FOG_NONE = 0
FOG_LINEAR = 1
FOG_EXP = 2
FOG_EXP2 = 3
FOG_MODES = {"linear": FOG_LINEAR, "exp": FOG_EXP, "exp2": FOG_EXP2}


@kernel
def fog_factor(mode, c, start, end, density):
    """s in [0, 1]: the fraction of the surface colour that survives at distance c."""
    if mode == FOG_LINEAR:
        s = (end - c) / (end - start) if end != start else (1.0 if c < end else 0.0)
    elif mode == FOG_EXP:
        s = math.exp(-density * c)
    else:
        d = density * c
        s = math.exp(-d * d)
    return min(max(s, 0.0), 1.0)


class Fog:
    """Fog(mode="linear", color=(0.5, 0.5, 0.5), start=0, end=1, density=1).

    Distances are eye-space depths |z_eye| (scene units), as glFog's.
    """

    def __init__(self, mode="linear", color=(0.5, 0.5, 0.5), start=0.0, end=1.0, density=1.0):
        if mode not in FOG_MODES:
            raise ValueError(f"fog mode must be one of {tuple(FOG_MODES)}, got {mode!r}")
        self.mode = mode
        self.color = rgb(color, "fog color")
        self.start, self.end, self.density = float(start), float(end), float(density)
        if not all(np.isfinite([self.start, self.end, self.density])):
            raise ValueError("fog start, end and density must be finite")
        if self.density < 0:
            raise ValueError(f"fog density must be >= 0, got {self.density}")

    def factor(self, distance):
        """NumPy reference of ``fog_factor`` (vectorised over distances)."""
        c = np.abs(np.asarray(distance, dtype=np.float64))
        if self.mode == "linear":
            if self.end == self.start:
                s = np.where(c < self.end, 1.0, 0.0)
            else:
                s = (self.end - c) / (self.end - self.start)
        elif self.mode == "exp":
            s = np.exp(-self.density * c)
        else:
            s = np.exp(-(self.density * c) ** 2)
        return np.clip(s, 0.0, 1.0)

    def __repr__(self):
        return (f"Fog(mode={self.mode!r}, color={self.color.tolist()}, start={self.start:g}, "
                f"end={self.end:g}, density={self.density:g})")
