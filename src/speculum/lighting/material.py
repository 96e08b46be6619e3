"""Material: the reflectance coefficients of the empirical illumination model.

Defaults are OpenGL's (glMaterial): ambient 0.2, diffuse 0.8, specular 0, emission 0,
shininess 0, alpha 1.  Colours are linear RGB in [0, 1] (values above 1 are allowed:
the lighting equation clamps its result, as GL does).
"""
import numpy as np

from ..core.color import rgb
from ..core.jit import kernel

# Packed layout of one material row (float64), shared by every kernel.
M_EMISSION = 0      # 3
M_AMBIENT = 3       # 3
M_DIFFUSE = 6       # 3
M_ALPHA = 9         # 1: the diffuse alpha, which GL gives to a lit vertex
M_SPECULAR = 10     # 3
M_SHININESS = 13    # 1
M_TEXTURE = 14      # 1: texture index in the render's texture table, -1 for none
MATERIAL_SIZE = 15

# Colour material (glColorMaterial): a per-vertex code saying which material colours the
# vertex colour replaces, and on which sides.  Bits 0-2: the mode; bit 3: front; bit 4: back.
CM_NONE = 0
CM_AMBIENT = 1
CM_DIFFUSE = 2
CM_AMBIENT_AND_DIFFUSE = 3
CM_SPECULAR = 4
CM_EMISSION = 5
CM_FRONT = 8
CM_BACK = 16
CM_BOTH = CM_FRONT | CM_BACK


class Material:
    """Reflectance of a surface.

    ambient, diffuse, specular, emission: RGB (a scalar means grey); ``diffuse`` may carry
    a fourth component which then sets ``alpha``.
    shininess: the specular exponent n (GL restricts it to [0, 128]; any n >= 0 is
    accepted here).
    alpha: opacity in [0, 1]; alpha < 1 makes the surface transparent (blended after the
    opaque geometry, back to front).
    texture: a :class:`speculum.Texture` (or anything :class:`Texture` accepts: an image
    array or a file path), applied with the texture's environment mode.
    """

    __slots__ = ("ambient", "diffuse", "specular", "emission", "shininess", "alpha", "texture", "name")

    def __init__(self, ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8), specular=(0.0, 0.0, 0.0),
                 emission=(0.0, 0.0, 0.0), shininess=0.0, alpha=None, texture=None, name=None):
        d = np.asarray(diffuse, dtype=np.float64).reshape(-1)
        if alpha is None:
            alpha = d[3] if d.size == 4 else 1.0
        self.ambient = rgb(ambient, "ambient")
        self.diffuse = rgb(d[:3] if d.size == 4 else d, "diffuse")
        self.specular = rgb(specular, "specular")
        self.emission = rgb(emission, "emission")
        shininess = float(shininess)
        if not (np.isfinite(shininess) and shininess >= 0):
            raise ValueError(f"shininess must be a finite number >= 0, got {shininess}")
        self.shininess = shininess
        alpha = float(alpha)
        if not 0.0 <= alpha <= 1.0:
            raise ValueError(f"alpha must be in [0, 1], got {alpha}")
        self.alpha = alpha
        if texture is not None:
            from ..texture import Texture
            if not isinstance(texture, Texture):
                texture = Texture(texture)
        self.texture = texture
        self.name = name

    @property
    def transparent(self):
        return self.alpha < 1.0 or (self.texture is not None and self.texture.has_alpha)

    def packed(self, texture_index=-1):
        """(MATERIAL_SIZE,) float64 row for the kernels."""
        row = np.zeros(MATERIAL_SIZE)
        row[M_EMISSION:M_EMISSION + 3] = self.emission
        row[M_AMBIENT:M_AMBIENT + 3] = self.ambient
        row[M_DIFFUSE:M_DIFFUSE + 3] = self.diffuse
        row[M_ALPHA] = self.alpha
        row[M_SPECULAR:M_SPECULAR + 3] = self.specular
        row[M_SHININESS] = self.shininess
        row[M_TEXTURE] = texture_index
        return row

    def copy(self, **changes):
        kw = {k: getattr(self, k) for k in self.__slots__}
        kw.update(changes)
        return Material(**kw)

    def __repr__(self):
        f = lambda a: "(" + ", ".join(f"{x:g}" for x in a) + ")"
        return (f"Material(ambient={f(self.ambient)}, diffuse={f(self.diffuse)}, "
                f"specular={f(self.specular)}, emission={f(self.emission)}, "
                f"shininess={self.shininess:g}, alpha={self.alpha:g}"
                + (", texture=..." if self.texture is not None else "") + ")")


@kernel
def apply_color_material(mat, cm, side, r, g, b, a):
    """Replace the material colours that colour-material code ``cm`` tracks by (r, g, b, a),
    in the (MATERIAL_SIZE,) row ``mat`` of side 0 (front) or 1 (back).  The diffuse colour
    carries the alpha (GL: a lit vertex's alpha is the diffuse alpha)."""
    if cm == 0 or (side == 0 and (cm & CM_FRONT) == 0) or (side == 1 and (cm & CM_BACK) == 0):
        return
    mode = cm & 7
    if mode == CM_AMBIENT or mode == CM_AMBIENT_AND_DIFFUSE:
        mat[M_AMBIENT], mat[M_AMBIENT + 1], mat[M_AMBIENT + 2] = r, g, b
    if mode == CM_DIFFUSE or mode == CM_AMBIENT_AND_DIFFUSE:
        mat[M_DIFFUSE], mat[M_DIFFUSE + 1], mat[M_DIFFUSE + 2] = r, g, b
        mat[M_ALPHA] = a
    if mode == CM_SPECULAR:
        mat[M_SPECULAR], mat[M_SPECULAR + 1], mat[M_SPECULAR + 2] = r, g, b
    if mode == CM_EMISSION:
        mat[M_EMISSION], mat[M_EMISSION + 1], mat[M_EMISSION + 2] = r, g, b
