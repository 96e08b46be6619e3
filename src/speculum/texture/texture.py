"""Texture: an image with its mipmap chain and the GL texture-object / texture-env state.

Conventions
-----------
* Levels are stored as float32 arrays of shape (h, w, components), values in [0, 1],
  **row 0 at t = 0** (the bottom of the picture, OpenGL's convention).  ``origin="upper"``
  (default: files, PIL images, ordinary arrays whose row 0 is the top of the picture)
  flips the rows once at construction; ``origin="lower"`` takes row 0 as t = 0
  (glTexImage2D's convention).
* ``components`` is GL's base internal format: 1 LUMINANCE, 2 LUMINANCE_ALPHA, 3 RGB,
  4 RGBA.  The kernels see RGBA texels (L -> (L, L, L, 1), LA -> (L, L, L, A),
  RGB -> (R, G, B, 1)); the env functions still branch on ``components``.
* Input scaling: uint8 is divided by 255, uint16 by 65535, floats (and bools) are taken
  as [0, 1] values and clipped.  Other integer dtypes are accepted only if every value is
  0 or 1 (an int64 array of bytes is almost certainly a mistake: pass uint8).
* Texel values are not re-quantised to 8 bits (GL would store RGBA8); the difference is
  below 0.5/255.

Mipmaps
-------
Level k+1 is built from level k; each side is ``max(1, floor(size / 2))``.  Every texel
of the new level is the **area-weighted box filter over its footprint** in the previous
level: along an axis of n source texels reduced to m, output texel i covers the source
interval [i n/m, (i+1) n/m) and each source texel is weighted by its overlap with it.
For an even size this is exactly the 2x2 mean of gluBuild2DMipmaps /
glGenerateMipmap; for an odd size n = 2m + 1 the footprint is 2 + 1/m texels wide (the
last row/column is not dropped, as Mesa's generator does, but shared).  A side of 1 is
copied.  The chain is built lazily, the first time a mipmap minification filter needs it
(``levels`` / ``mipmaps()``), in float64, and stored as float32.

Filter, wrap and env state are small ints (module constants below, shared with the
kernels in :mod:`.sampler` and :mod:`.env`); the properties accept either the int code or
a name (``"linear_mipmap_linear"``, ``"GL_CLAMP_TO_EDGE"``, ...).
"""
import os

import numpy as np

from ..core.color import rgb
from .env import ENV_MODES, ENV_NAMES
from .sampler import (  # noqa: F401  (re-exported codes)
    FILTER_LINEAR,
    FILTER_LINEAR_MIPMAP_LINEAR,
    FILTER_LINEAR_MIPMAP_NEAREST,
    FILTER_NEAREST,
    FILTER_NEAREST_MIPMAP_LINEAR,
    FILTER_NEAREST_MIPMAP_NEAREST,
    INFO_COMPONENTS,
    INFO_LOD_APPROX,
    INFO_ENV,
    INFO_MAG,
    INFO_MIN,
    INFO_NLEVELS,
    INFO_WRAP_S,
    INFO_WRAP_T,
    MAX_LEVELS,
    PARAM_BORDER,
    PARAM_ENV_COLOR,
    WRAP_CLAMP,
    WRAP_CLAMP_TO_EDGE,
    WRAP_MIRRORED_REPEAT,
    WRAP_REPEAT,
)

MAX_SIZE = 16384

# Min-filter names (GL names, lower case, without the GL_ prefix) -> code.
MIN_FILTERS = {
    "nearest": FILTER_NEAREST,
    "linear": FILTER_LINEAR,
    "nearest_mipmap_nearest": FILTER_NEAREST_MIPMAP_NEAREST,
    "linear_mipmap_nearest": FILTER_LINEAR_MIPMAP_NEAREST,
    "nearest_mipmap_linear": FILTER_NEAREST_MIPMAP_LINEAR,
    "linear_mipmap_linear": FILTER_LINEAR_MIPMAP_LINEAR,
}
MAG_FILTERS = {"nearest": FILTER_NEAREST, "linear": FILTER_LINEAR}
# Friendly ``filter=`` names -> (min, mag).  A GL min-filter name given as ``filter``
# magnifies with its within-level filter (nearest_mipmap_* -> NEAREST, linear_* -> LINEAR).
FILTERS = {
    "nearest": (FILTER_NEAREST, FILTER_NEAREST),
    "bilinear": (FILTER_LINEAR, FILTER_LINEAR),
    "linear": (FILTER_LINEAR, FILTER_LINEAR),
    "trilinear": (FILTER_LINEAR_MIPMAP_LINEAR, FILTER_LINEAR),
    "nearest_mipmap_nearest": (FILTER_NEAREST_MIPMAP_NEAREST, FILTER_NEAREST),
    "linear_mipmap_nearest": (FILTER_LINEAR_MIPMAP_NEAREST, FILTER_LINEAR),
    "nearest_mipmap_linear": (FILTER_NEAREST_MIPMAP_LINEAR, FILTER_NEAREST),
    "linear_mipmap_linear": (FILTER_LINEAR_MIPMAP_LINEAR, FILTER_LINEAR),
}
WRAPS = {
    "repeat": WRAP_REPEAT,
    "clamp": WRAP_CLAMP_TO_EDGE,
    "clamp_to_edge": WRAP_CLAMP_TO_EDGE,
    "mirrored_repeat": WRAP_MIRRORED_REPEAT,
    "mirror": WRAP_MIRRORED_REPEAT,
    "clamp_gl": WRAP_CLAMP,
}
MIPMAP_FILTERS = (FILTER_NEAREST_MIPMAP_NEAREST, FILTER_LINEAR_MIPMAP_NEAREST,
                  FILTER_NEAREST_MIPMAP_LINEAR, FILTER_LINEAR_MIPMAP_LINEAR)
COMPONENT_NAMES = {1: "luminance", 2: "luminance_alpha", 3: "rgb", 4: "rgba"}


def _code(value, table, what):
    """A state value given as an int code or a (GL) name -> the int code."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        if int(value) in set(table.values()):
            return int(value)
        raise ValueError(f"{what}: unknown code {value}; valid: {sorted(set(table.values()))}")
    if isinstance(value, str):
        key = value.strip().lower()
        if key.startswith("gl_"):
            key = key[3:]
        if key in table:
            return table[key]
    raise ValueError(f"{what} must be one of {sorted(table)}, got {value!r}")


def _from_pil(img):
    """PIL.Image -> numpy array (uint8 / uint16 / float32) with 1..4 channels."""
    mode = img.mode
    if mode in ("L", "LA", "RGB", "RGBA"):
        pass
    elif mode == "1":
        img = img.convert("L")
    elif mode in ("P", "PA"):
        has_t = mode == "PA" or "transparency" in img.info
        img = img.convert("RGBA" if has_t else "RGB")
    elif mode == "La":
        img = img.convert("LA")
    elif mode in ("RGBa", "RGBX"):
        img = img.convert("RGBA" if mode == "RGBa" else "RGB")
    elif mode.startswith("I;16"):
        return np.asarray(img).astype(np.uint16)
    elif mode == "I":
        a = np.asarray(img)
        return np.clip(a, 0, 65535).astype(np.uint16)
    elif mode == "F":
        return np.asarray(img, dtype=np.float32)
    else:  # CMYK, YCbCr, LAB, HSV, ...
        img = img.convert("RGB")
    return np.asarray(img)


def _read_path(path):
    from PIL import Image
    try:
        with Image.open(path) as img:
            img.load()
            return _from_pil(img)
    except Exception as exc:
        raise ValueError(f"cannot read texture image {os.fspath(path)!r}: {exc}") from exc


def _as_image(image):
    """Any accepted ``image`` -> float32 (H, W, C) in [0, 1], row 0 as given."""
    if isinstance(image, (str, os.PathLike)):
        arr = _read_path(image)
    else:
        try:
            from PIL import Image
            is_pil = isinstance(image, Image.Image)
        except ImportError:  # pragma: no cover
            is_pil = False
        if is_pil:
            arr = _from_pil(image)
        else:
            try:
                arr = np.asarray(image)
            except Exception as exc:
                raise ValueError(f"texture image cannot be read as an array ({exc})") from None
    if arr.dtype == object or not (np.issubdtype(arr.dtype, np.number) or arr.dtype == bool):
        raise ValueError(f"texture image must be numeric, got dtype {arr.dtype}")
    if np.iscomplexobj(arr):
        raise ValueError(f"texture image must be real, got dtype {arr.dtype}")
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.ndim != 3:
        raise ValueError(f"texture image must be (H, W) or (H, W, C), got shape {arr.shape}")
    h, w, c = arr.shape
    if h == 0 or w == 0 or c == 0:
        raise ValueError(f"texture image is empty, shape {arr.shape}")
    if c > 4:
        raise ValueError(f"texture image must have 1 to 4 components (L, LA, RGB, RGBA), got {c}")
    if h > MAX_SIZE or w > MAX_SIZE:
        raise ValueError(f"texture image is {w}x{h}; at most {MAX_SIZE} texels per side")
    if arr.dtype == np.uint8:
        out = arr.astype(np.float32) / np.float32(255.0)
    elif arr.dtype == np.uint16:
        out = arr.astype(np.float32) / np.float32(65535.0)
    elif arr.dtype == bool:
        out = arr.astype(np.float32)
    elif np.issubdtype(arr.dtype, np.integer):
        if arr.min() < 0 or arr.max() > 1:
            raise ValueError(f"texture image of dtype {arr.dtype} has values outside [0, 1]: "
                             "pass bytes as uint8 (divided by 255) or floats in [0, 1]")
        out = arr.astype(np.float32)
    else:
        if not np.all(np.isfinite(arr)):
            raise ValueError("texture image must be finite (found NaN or infinity)")
        out = np.clip(arr, 0.0, 1.0).astype(np.float32)
    return np.ascontiguousarray(out)


def _box_taps(n, m):
    """Area-weighted box filter from n texels to m: (m, P) source indices and weights."""
    r = n / m
    k = np.arange(m)
    a = k * r
    b = (k + 1) * r
    p = int(np.ceil(r)) + 1                       # enough taps for any footprint
    idx = np.floor(a).astype(np.int64)[:, None] + np.arange(p)[None, :]
    lo = np.maximum(a[:, None], idx)
    hi = np.minimum(b[:, None], idx + 1)
    wts = np.clip(hi - lo, 0.0, None) / r
    idx = np.minimum(idx, n - 1)                  # zero-weight taps past the end
    return idx, wts


def _downsample_axis(a, axis, m):
    n = a.shape[axis]
    if n == m:
        return a
    idx, wts = _box_taps(n, m)
    out = None
    for p in range(idx.shape[1]):
        shape = [1] * a.ndim
        shape[axis] = m
        term = np.take(a, idx[:, p], axis=axis) * wts[:, p].reshape(shape)
        out = term if out is None else out + term
    return out


def downsample(level):
    """The next mipmap level of ``level`` (h, w, C): sides floor(/2) (min 1), box filter."""
    h, w = level.shape[:2]
    a = level.astype(np.float64)
    a = _downsample_axis(a, 1, max(1, w // 2))
    a = _downsample_axis(a, 0, max(1, h // 2))
    return np.ascontiguousarray(a.astype(np.float32))


def expand_rgba(level, components):
    """(h, w, C) -> (h, w, 4) float32: L -> (L,L,L,1), LA -> (L,L,L,A), RGB -> (R,G,B,1)."""
    h, w = level.shape[:2]
    out = np.ones((h, w, 4), dtype=np.float32)
    if components == 1:
        out[..., :3] = level[..., :1]
    elif components == 2:
        out[..., :3] = level[..., :1]
        out[..., 3] = level[..., 1]
    else:
        out[..., :components] = level
    return out


class Texture:
    """A 2-D texture: image, lazily built mipmaps, filter / wrap / env state.

    image: (H, W) or (H, W, 1..4) array (uint8 bytes or [0, 1] floats), a file path, or a
        PIL image.  1 component = luminance, 2 = luminance-alpha, 3 = RGB, 4 = RGBA.
    filter: "nearest", "bilinear", "trilinear" (min LINEAR_MIPMAP_LINEAR, mag LINEAR) or a
        GL min-filter name; ``min_filter=`` / ``mag_filter=`` override it.
    wrap: "repeat", "clamp" / "clamp_to_edge", "mirrored_repeat", "clamp_gl" (legacy
        GL_CLAMP: linear filtering at the edge blends with ``border_color``);
        ``wrap_s=`` / ``wrap_t=`` override it.
    env: GL_TEXTURE_ENV_MODE: "modulate", "replace", "decal", "blend", "add".
    border_color: GL_TEXTURE_BORDER_COLOR (RGBA, clamped to [0, 1]).
    env_color: GL_TEXTURE_ENV_COLOR (RGBA, clamped to [0, 1]), used by "blend".
    origin: "upper" (row 0 is the top of the picture) or "lower" (row 0 is t = 0).
    """

    def __init__(self, image, filter="trilinear", wrap="repeat", env="modulate",
                 border_color=(0.0, 0.0, 0.0, 0.0), env_color=(0.0, 0.0, 0.0, 0.0),
                 origin="upper", *, min_filter=None, mag_filter=None, wrap_s=None,
                 wrap_t=None, name=None):
        if origin not in ("upper", "lower"):
            raise ValueError(f"origin must be 'upper' or 'lower', got {origin!r}")
        if name is None and isinstance(image, (str, os.PathLike)):
            name = os.fspath(image)
        level0 = _as_image(image)
        if origin == "upper":
            level0 = np.ascontiguousarray(level0[::-1])
        self._levels = [level0]
        self._full_chain = level0.shape[0] == 1 and level0.shape[1] == 1
        self._has_alpha = None
        self.name = name

        if not isinstance(filter, str):
            raise ValueError(f"filter must be one of {sorted(FILTERS)}, got {filter!r}")
        fmin, fmag = _code(filter, FILTERS, "filter")
        self.min_filter = fmin if min_filter is None else min_filter
        self.mag_filter = fmag if mag_filter is None else mag_filter
        self.wrap_s = wrap if wrap_s is None else wrap_s
        self.wrap_t = wrap if wrap_t is None else wrap_t
        self.env_mode = env
        self.border_color = border_color
        self.env_color = env_color

    @classmethod
    def from_levels(cls, levels, **kwargs):
        """A texture whose mipmap chain is given (the GL API: the levels glTexImage2D
        uploaded), each (h, w, components) float in [0, 1] with row 0 at t = 0.  A
        single level means no chain was given: mipmaps are then built as usual."""
        tex = cls(levels[0], origin="lower", **kwargs)
        if len(levels) > 1:
            c = tex.components
            for lv in levels[1:]:
                a = np.asarray(lv, dtype=np.float32)
                if a.ndim == 2:
                    a = a[:, :, None]
                if a.shape[2] != c:
                    raise ValueError("every mipmap level must have the components of level 0")
                tex._levels.append(np.ascontiguousarray(a))
            tex._full_chain = True
        return tex

    # -- state ------------------------------------------------------------------------
    @property
    def min_filter(self):
        return self._min_filter

    @min_filter.setter
    def min_filter(self, value):
        self._min_filter = _code(value, MIN_FILTERS, "min_filter")

    @property
    def mag_filter(self):
        return self._mag_filter

    @mag_filter.setter
    def mag_filter(self, value):
        self._mag_filter = _code(value, MAG_FILTERS, "mag_filter")

    @property
    def wrap_s(self):
        return self._wrap_s

    @wrap_s.setter
    def wrap_s(self, value):
        self._wrap_s = _code(value, WRAPS, "wrap_s")

    @property
    def wrap_t(self):
        return self._wrap_t

    @wrap_t.setter
    def wrap_t(self, value):
        self._wrap_t = _code(value, WRAPS, "wrap_t")

    @property
    def env_mode(self):
        """GL_TEXTURE_ENV_MODE as an int code (:data:`.env.ENV_MODES`)."""
        return self._env_mode

    @env_mode.setter
    def env_mode(self, value):
        self._env_mode = _code(value, ENV_MODES, "env")

    env = env_mode

    @property
    def border_color(self):
        return self._border_color

    @border_color.setter
    def border_color(self, value):
        self._border_color = np.clip(rgb(value, "border_color", n=4), 0.0, 1.0)

    @property
    def env_color(self):
        return self._env_color

    @env_color.setter
    def env_color(self, value):
        self._env_color = np.clip(rgb(value, "env_color", n=4), 0.0, 1.0)

    # -- image ------------------------------------------------------------------------
    @property
    def image(self):
        """Level 0, float32 (height, width, components), row 0 at t = 0."""
        return self._levels[0]

    @property
    def components(self):
        return self._levels[0].shape[2]

    @property
    def width(self):
        return self._levels[0].shape[1]

    @property
    def height(self):
        return self._levels[0].shape[0]

    @property
    def shape(self):
        return self._levels[0].shape

    @property
    def uses_mipmaps(self):
        return self._min_filter in MIPMAP_FILTERS

    @property
    def has_alpha(self):
        """True for a luminance-alpha / RGBA image with some alpha < 1."""
        if self._has_alpha is None:
            c = self.components
            self._has_alpha = bool(c in (2, 4) and np.any(self._levels[0][..., c - 1] < 1.0))
        return self._has_alpha

    def mipmaps(self):
        """The full chain [level 0, ..., 1x1] (built on first use, then cached)."""
        if not self._full_chain:
            lv = self._levels
            while lv[-1].shape[0] > 1 or lv[-1].shape[1] > 1:
                lv.append(downsample(lv[-1]))
            self._full_chain = True
        return list(self._levels)

    @property
    def levels(self):
        """The levels the current min filter samples: the full chain for a mipmap filter,
        else [level 0]."""
        return self.mipmaps() if self.uses_mipmaps else [self._levels[0]]

    def rgba(self, level=0):
        """Level ``level`` expanded to RGBA, float32 (h, w, 4), row 0 at t = 0."""
        lv = self.mipmaps() if level > 0 else self._levels
        return expand_rgba(lv[level], self.components)

    def __repr__(self):
        return (f"Texture({self.width}x{self.height} {COMPONENT_NAMES[self.components]}, "
                f"min={self._min_filter}, mag={self._mag_filter}, wrap=({self._wrap_s}, "
                f"{self._wrap_t}), env={ENV_NAMES[self._env_mode]}"
                + (f", name={self.name!r}" if self.name else "") + ")")


def pack_textures(textures):
    """Pack textures for the kernels: ``texels, levels, info, params``.

    texels: (N, 4) float32 RGBA of every level of every texture, each level row-major
            with its t = 0 row first.
    levels: (T, MAX_LEVELS, 3) int64: (offset into texels, width, height) per level;
            unused levels are zero.
    info:   (T, 8) int64: (n_levels, min_filter, mag_filter, wrap_s, wrap_t, env_mode,
            components, 0) (columns INFO_*).
    params: (T, 8) float32: border_color RGBA, env_color RGBA (columns PARAM_*).

    Only the levels the min filter uses are packed (the mip chain for mipmap filters).
    An empty list gives zero-filled arrays of shapes (1, 4), (1, 16, 3), (1, 8), (1, 8)
    with n_levels 0, so the kernels always compile with the same types.
    """
    textures = list(textures)
    t = max(1, len(textures))
    levels = np.zeros((t, MAX_LEVELS, 3), dtype=np.int64)
    info = np.zeros((t, 8), dtype=np.int64)
    params = np.zeros((t, 8), dtype=np.float32)
    chunks = []
    offset = 0
    for i, tex in enumerate(textures):
        if not isinstance(tex, Texture):
            raise ValueError(f"pack_textures: item {i} is not a Texture ({type(tex).__name__})")
        lv = tex.levels
        for l, level in enumerate(lv):
            h, w = level.shape[:2]
            levels[i, l] = (offset, w, h)
            chunks.append(expand_rgba(level, tex.components).reshape(h * w, 4))
            offset += h * w
        info[i, INFO_NLEVELS] = len(lv)
        info[i, INFO_MIN] = tex.min_filter
        info[i, INFO_MAG] = tex.mag_filter
        info[i, INFO_WRAP_S] = tex.wrap_s
        info[i, INFO_WRAP_T] = tex.wrap_t
        info[i, INFO_ENV] = tex.env_mode
        info[i, INFO_COMPONENTS] = tex.components
        info[i, INFO_LOD_APPROX] = int(getattr(tex, "lod_approx", False))
        params[i, PARAM_BORDER:PARAM_BORDER + 4] = tex.border_color
        params[i, PARAM_ENV_COLOR:PARAM_ENV_COLOR + 4] = tex.env_color
    texels = np.concatenate(chunks) if chunks else np.zeros((1, 4), dtype=np.float32)
    return np.ascontiguousarray(texels, dtype=np.float32), levels, info, params
