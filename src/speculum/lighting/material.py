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

# Packed layout of a material's optics row (float64), read only by the ray tracer (the
# raster pipeline never sees it; see Material.packed_optics).
O_REFLECTIVITY = 0  # 1: mirror reflection weight (at normal incidence with fresnel)
O_IOR = 1           # 1: index of refraction of the medium inside the surface
O_TRANSPARENCY = 2  # 1: transmitted (refracted) weight
O_ABSORPTION = 3    # 3: Beer-Lambert sigma_a per RGB channel, per unit length, inside
O_GLOSSINESS = 6    # 1: spread of reflected rays around the mirror direction, 0 = mirror
O_TRANSLUCENCY = 7  # 1: spread of transmitted rays around the refracted direction
O_FRESNEL = 8       # 1: 1 = weights from Fresnel's equations, 0 = constant weights
OPTICS_SIZE = 9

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


def _unit_interval(v, name):
    x = float(v)
    if not 0.0 <= x <= 1.0:
        raise ValueError(f"{name} must be in [0, 1], got {x}")
    return x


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

    Optics, used only by the ray tracer (``render(..., method="raytrace")``; the raster
    pipeline ignores them, and their defaults leave every image unchanged):

    reflectivity: in [0, 1], the weight of the mirror-reflected ray (with ``fresnel``:
        the reflectance at normal incidence, rising to 1 at grazing angles, Schlick);
    transparency: in [0, 1], the weight of the refracted ray (Snell's law with ``ior``;
        total internal reflection sends it to the reflected ray);
        reflectivity + transparency <= 1, and the local (Phong/Blinn) colour's emission,
        ambient and diffuse terms are weighted by what remains,
        1 - reflectivity - transparency (the specular highlight is kept);
    ior: index of refraction of the medium inside the surface (> 0; glass 1.5, water
        1.33); outside is air (1);
    absorption: Beer-Lambert sigma_a per RGB channel (per unit length, >= 0) of the
        medium inside a transparent surface;
    glossiness: in [0, 1], the spread of reflected rays around the mirror direction (a
        Phong lobe cos^e with e = 2 / glossiness^2 - 2: 0 is a perfect mirror, 1 spreads
        over the hemisphere);
    translucency: in [0, 1], the same spread for transmitted rays (frosted glass);
    fresnel: weight reflection and transmission with Fresnel's equations (exact for a
        transparent dielectric: reflected transparency * R, transmitted
        transparency * (1 - R)) instead of constant weights.
    """

    __slots__ = ("ambient", "diffuse", "specular", "emission", "shininess", "alpha", "texture", "name",
                 "reflectivity", "ior", "transparency", "absorption", "glossiness", "translucency",
                 "fresnel")

    def __init__(self, ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8), specular=(0.0, 0.0, 0.0),
                 emission=(0.0, 0.0, 0.0), shininess=0.0, alpha=None, texture=None, name=None,
                 reflectivity=0.0, ior=1.0, transparency=0.0, absorption=(0.0, 0.0, 0.0),
                 glossiness=0.0, translucency=0.0, fresnel=False):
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
        unit = lambda v, what: _unit_interval(v, what)
        self.reflectivity = unit(reflectivity, "reflectivity")
        self.transparency = unit(transparency, "transparency")
        if self.reflectivity + self.transparency > 1.0 + 1e-12:
            raise ValueError(f"reflectivity + transparency must be <= 1, got "
                             f"{self.reflectivity:g} + {self.transparency:g}")
        ior = float(ior)
        if not (np.isfinite(ior) and ior > 0.0):
            raise ValueError(f"ior must be a finite number > 0, got {ior}")
        self.ior = ior
        self.absorption = rgb(absorption, "absorption")
        if np.any(self.absorption < 0):
            raise ValueError(f"absorption must be >= 0, got {self.absorption.tolist()}")
        self.glossiness = unit(glossiness, "glossiness")
        self.translucency = unit(translucency, "translucency")
        if not isinstance(fresnel, (bool, np.bool_)):
            raise ValueError(f"fresnel must be True or False, got {fresnel!r}")
        self.fresnel = bool(fresnel)

    @property
    def transparent(self):
        return self.alpha < 1.0 or (self.texture is not None and self.texture.has_alpha)

    def packed(self, texture_index=-1):
        """(MATERIAL_SIZE,) float64 row for the kernels."""
        row = np.empty(MATERIAL_SIZE)          # (every field is written below)
        row[M_EMISSION:M_EMISSION + 3] = self.emission
        row[M_AMBIENT:M_AMBIENT + 3] = self.ambient
        row[M_DIFFUSE:M_DIFFUSE + 3] = self.diffuse
        row[M_ALPHA] = self.alpha
        row[M_SPECULAR:M_SPECULAR + 3] = self.specular
        row[M_SHININESS] = self.shininess
        row[M_TEXTURE] = texture_index
        return row

    def packed_optics(self):
        """(OPTICS_SIZE,) float64 row of the optics fields, for the ray tracer (a separate
        array from :meth:`packed`, whose layout the raster kernels share)."""
        row = np.zeros(OPTICS_SIZE)
        row[O_REFLECTIVITY] = self.reflectivity
        row[O_IOR] = self.ior
        row[O_TRANSPARENCY] = self.transparency
        row[O_ABSORPTION:O_ABSORPTION + 3] = self.absorption
        row[O_GLOSSINESS] = self.glossiness
        row[O_TRANSLUCENCY] = self.translucency
        row[O_FRESNEL] = self.fresnel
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
                + (", texture=..." if self.texture is not None else "")
                + "".join(f", {k}={getattr(self, k):g}" for k in ("reflectivity", "transparency",
                                                                   "glossiness", "translucency")
                          if getattr(self, k) != 0.0)
                + (f", ior={self.ior:g}" if self.ior != 1.0 else "")
                + (f", absorption={f(self.absorption)}" if self.absorption.any() else "")
                + (", fresnel=True" if self.fresnel else "") + ")")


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
