"""Colour encoding: linear values <-> 8-bit, sRGB transfer function."""
import sys

import numpy as np

from .jit import inline_kernel

# byte k of a pixel's uint32 is channel k (r, g, b, a) in memory: the shift of each
# channel in the word, for this machine's byte order
RGBA_SHIFTS = (0, 8, 16, 24) if sys.byteorder == "little" else (24, 16, 8, 0)
_SR, _SG, _SB, _SA = RGBA_SHIFTS


def srgb_encode(linear):
    """IEC 61966-2-1 transfer function; linear in [0, 1] -> encoded in [0, 1]."""
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)


def srgb_decode(encoded):
    x = np.clip(encoded, 0.0, 1.0)
    return np.where(x <= 0.04045, x / 12.92, np.power((x + 0.055) / 1.055, 2.4))


def to_u8(x):
    """[0, 1] float -> uint8 as OpenGL converts to an 8-bit buffer: floor(c * 255 + 0.5)."""
    return np.floor(np.clip(x, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


@inline_kernel
def u8_of_f32(c):
    """``to_u8`` of one float32 channel, in float32 arithmetic as NumPy does it for a
    float32 array (no fused multiply-add: the compiler does not contract without
    fastmath).  The conversion truncates, which for 255 c + 0.5 >= 0.5 is the floor:
    the same integer without a rounding instruction per channel.  It goes through int32
    (the value is in [0.5, 255.5]: the same integer): AVX2 converts float32 lanes to
    int32 in one instruction and has none for uint32 (five instead, measured)."""
    zero, one = np.float32(0.0), np.float32(1.0)
    return np.uint32(np.int32(min(max(c, zero), one) * np.float32(255.0) + np.float32(0.5)))


@inline_kernel
def rgba8_word(r, g, b, a):
    """The pixel (r, g, b, a), four float32 channels as a linear float32 colour buffer
    would hold them, converted as ``to_u8`` converts that buffer and packed in one uint32
    whose bytes in memory are r, g, b, a: a resolve that writes the 8-bit image directly
    gives the bytes of ``to_u8(linear)``, with a quarter of the memory traffic."""
    return ((u8_of_f32(r) << _SR) | (u8_of_f32(g) << _SG) | (u8_of_f32(b) << _SB)
            | (u8_of_f32(a) << _SA))


def rgb(value, name="colour", n=3):
    """Coerce a colour argument: a scalar (grey) or 3/4 components, finite floats.

    Returns float64 array of length ``n`` (alpha 1 appended when n == 4 and 3 were given).
    Integer arguments are *not* divided by 255 (design rule 8): 1 means full intensity.
    """
    a = np.asarray(value, dtype=np.float64).reshape(-1)
    if a.size == 1:
        a = np.repeat(a, 3)
    if a.size == 3 and n == 4:
        a = np.append(a, 1.0)
    if a.size == 4 and n == 3:
        a = a[:3]
    if a.size != n:
        raise ValueError(f"{name} must be a scalar or have 3 or 4 components, got {np.shape(value)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a
