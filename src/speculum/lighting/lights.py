"""Light sources (lecture: "Fontes de luz"): directional, point and spot lights.

Each light has ``ambient``, ``diffuse`` and ``specular`` RGB colours (OpenGL's three
light colours; ``color=`` sets diffuse and specular together, ``intensity=`` scales
them).  Positional lights (point, spot) are attenuated by 1/(kc + kl*d + kq*d^2);
directional lights never are.  A spot light lights only inside its cone: the spot
factor is max(-L.D, 0)^exponent where the angle to D is within ``cutoff`` degrees and 0
outside, and it scales the light's ambient term too (OpenGL's rule).  A cutoff of 180
means "not a spot".

Lights live in world space unless ``space="camera"``: then position and direction are
given in eye coordinates and the light moves with the camera (the classic headlight).

The kernels never see these objects: :func:`pack_lights` turns a list of them into one
(L, LIGHT_SIZE) float64 array in eye space, with the derived state (unit vectors, cos of
the cutoff) precomputed once per render, as Mesa keeps its ``_CosCutoff``.
"""
import math

import numpy as np

from ..core.color import rgb
from ..core.jit import inline_kernel, kernel

# Packed layout of one light row (float64), in eye space.
L_POSITION = 0      # 4: (x, y, z, w); w = 0: directional, xyz = unit vector *towards* the light
L_AMBIENT = 4       # 3
L_DIFFUSE = 7       # 3
L_SPECULAR = 10     # 3
L_SPOT_DIR = 13     # 3: unit spot direction (where the light points)
L_COS_CUTOFF = 16   # 1: cos(cutoff); -2 when cutoff = 180 (no spot)
L_EXPONENT = 17     # 1
L_ATTEN = 18        # 3: kc, kl, kq
LIGHT_SIZE = 21

NO_SPOT = -2.0
_SPACES = ("world", "camera")


def _finite3(v, name):
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be 3 finite numbers, got {v!r}")
    return a


def _unit(v, name):
    a = _finite3(v, name)
    n = np.linalg.norm(a)
    if n == 0:
        raise ValueError(f"{name} must be non-zero")
    return a / n


class _RowField:
    """A light's 3-vector attribute, kept in the light's own packed row (``Light._own``):
    reading it gives a view of the row, assigning it checks the value (``check(value,
    name)``) and writes it there.  ``pack_lights`` then copies whole rows, one per light,
    instead of assembling each from its attributes (that took 2 us a light, a tenth of
    a small frame with eight lights: measured)."""

    def __init__(self, offset, check):
        self.offset = offset
        self.check = check

    def __set_name__(self, owner, name):
        self.name = name

    def __get__(self, light, owner=None):
        if light is None:
            return self
        return light._own[self.offset:self.offset + 3]

    def __set__(self, light, value):
        light._own[self.offset:self.offset + 3] = self.check(value, self.name)


class Light:
    """Common colours of every light.  Not used directly: see the three kinds below.

    The attributes (colours, position, direction, attenuation, cut-off, exponent) can be
    changed after construction, checked as the constructor checks them; the vectors are
    views of the light's packed row (``_own``: position and directions in the light's own
    space, world or camera), so changing one in place changes the light."""

    ambient = _RowField(L_AMBIENT, rgb)
    diffuse = _RowField(L_DIFFUSE, rgb)
    specular = _RowField(L_SPECULAR, rgb)

    def __init__(self, color=None, intensity=1.0, ambient=(0.0, 0.0, 0.0), diffuse=None,
                 specular=None, space="world"):
        own = np.zeros(LIGHT_SIZE)
        own[L_SPOT_DIR:L_SPOT_DIR + 3] = (0.0, 0.0, -1.0)
        own[L_COS_CUTOFF] = NO_SPOT
        own[L_ATTEN:L_ATTEN + 3] = (1.0, 0.0, 0.0)
        self._own = own
        base = rgb(1.0 if color is None else color, "color")
        k = rgb(intensity, "intensity")
        self.ambient = ambient
        self.diffuse = rgb(base if diffuse is None else diffuse, "diffuse") * k
        self.specular = rgb(base if specular is None else specular, "specular") * k
        if space not in _SPACES:
            raise ValueError(f"space must be one of {_SPACES}, got {space!r}")
        self.space = space

    def __copy__(self):
        # a copy has a row of its own (the attributes are views of it)
        twin = object.__new__(type(self))
        twin.__dict__.update(self.__dict__)
        twin._own = self._own.copy()
        return twin

    def _row(self):
        row = np.zeros(LIGHT_SIZE)
        row[L_AMBIENT:L_AMBIENT + 3] = self.ambient
        row[L_DIFFUSE:L_DIFFUSE + 3] = self.diffuse
        row[L_SPECULAR:L_SPECULAR + 3] = self.specular
        row[L_SPOT_DIR:L_SPOT_DIR + 3] = (0.0, 0.0, -1.0)
        row[L_COS_CUTOFF] = NO_SPOT
        row[L_ATTEN:L_ATTEN + 3] = (1.0, 0.0, 0.0)
        return row

    def _colors_repr(self):
        f = lambda a: "(" + ", ".join(f"{x:g}" for x in a) + ")"
        return f"ambient={f(self.ambient)}, diffuse={f(self.diffuse)}, specular={f(self.specular)}"


class DirectionalLight(Light):
    """Light from infinitely far away travelling along ``direction``: L = -D everywhere."""

    # (unit, in the position's slot of the own row, w = 0: pack_lights turns it to eye
    # space and reverses it)
    direction = _RowField(L_POSITION, _unit)

    def __init__(self, direction=(0.0, 0.0, -1.0), **colors):
        super().__init__(**colors)
        self.direction = direction

    def packed(self, eye_from_world):
        row = self._row()
        d = self.direction if self.space == "camera" else eye_from_world[:3, :3] @ self.direction
        row[L_POSITION:L_POSITION + 3] = -d / np.linalg.norm(d)
        row[L_POSITION + 3] = 0.0
        return row

    def __repr__(self):
        return f"DirectionalLight(direction={self.direction.tolist()}, {self._colors_repr()})"


def _attenuation(att):
    a = np.asarray(att, dtype=np.float64).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or np.any(a < 0) or not a.any():
        raise ValueError(f"attenuation must be (kc, kl, kq), finite, >= 0, not all zero; got {att!r}")
    return a


class PointLight(Light):
    """Light radiating from ``position``; ``attenuation=(kc, kl, kq)``."""

    position = _RowField(L_POSITION, _finite3)
    attenuation = _RowField(L_ATTEN, lambda v, name: _attenuation(v))

    def __init__(self, position=(0.0, 0.0, 1.0), attenuation=(1.0, 0.0, 0.0), **colors):
        super().__init__(**colors)
        self.position = position
        self._own[L_POSITION + 3] = 1.0
        self.attenuation = attenuation

    def _position_row(self, eye_from_world):
        row = self._row()
        p = self.position if self.space == "camera" else eye_from_world[:3, :3] @ self.position + eye_from_world[:3, 3]
        row[L_POSITION:L_POSITION + 3] = p
        row[L_POSITION + 3] = 1.0
        row[L_ATTEN:L_ATTEN + 3] = self.attenuation
        return row

    def packed(self, eye_from_world):
        return self._position_row(eye_from_world)

    def __repr__(self):
        return (f"PointLight(position={self.position.tolist()}, "
                f"attenuation={self.attenuation.tolist()}, {self._colors_repr()})")


class SpotLight(PointLight):
    """A point light restricted to a cone around ``direction``.

    cutoff: half-angle of the cone in degrees, in [0, 90], or 180 (no cone: a point light).
    exponent: the fall-off n of cos(alpha)^n, >= 0 (GL limits it to 128).
    """

    def __init__(self, position=(0.0, 0.0, 1.0), direction=(0.0, 0.0, -1.0), cutoff=30.0,
                 exponent=0.0, attenuation=(1.0, 0.0, 0.0), **colors):
        super().__init__(position, attenuation, **colors)
        self.direction = direction
        self.cutoff = cutoff
        self.exponent = exponent

    direction = _RowField(L_SPOT_DIR, _unit)

    @property
    def cutoff(self):
        return self._cutoff

    @cutoff.setter
    def cutoff(self, cutoff):
        cutoff = float(cutoff)
        if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
            raise ValueError(f"cutoff must be in [0, 90] degrees or 180, got {cutoff}")
        self._cutoff = cutoff
        self._own[L_COS_CUTOFF] = self._cos_cutoff()

    @property
    def exponent(self):
        return float(self._own[L_EXPONENT])

    @exponent.setter
    def exponent(self, exponent):
        exponent = float(exponent)
        if not (np.isfinite(exponent) and exponent >= 0):
            raise ValueError(f"exponent must be >= 0, got {exponent}")
        self._own[L_EXPONENT] = exponent

    def packed(self, eye_from_world):
        row = self._position_row(eye_from_world)
        d = self.direction if self.space == "camera" else eye_from_world[:3, :3] @ self.direction
        row[L_SPOT_DIR:L_SPOT_DIR + 3] = d / np.linalg.norm(d)
        row[L_COS_CUTOFF] = self._cos_cutoff()
        row[L_EXPONENT] = self.exponent
        return row

    def _cos_cutoff(self):
        """The packed cut-off: cos(cutoff), or NO_SPOT for a cutoff of 180."""
        return NO_SPOT if self.cutoff == 180.0 else math.cos(math.radians(self.cutoff))

    def __repr__(self):
        return (f"SpotLight(position={self.position.tolist()}, direction={self.direction.tolist()}, "
                f"cutoff={self.cutoff:g}, exponent={self.exponent:g}, "
                f"attenuation={self.attenuation.tolist()}, {self._colors_repr()})")


def pack_lights(lights, eye_from_world):
    """(L, LIGHT_SIZE) float64 rows in eye space; L >= 1 rows are always allocated so that
    kernels compile with one type (the count of real lights is passed separately).

    Row k is ``lights[k].packed(eye_from_world)``, computed for all the lights at once:
    the rows the lights keep in their own space (``Light._own``), then one kernel call
    that takes them to eye space.  (Light by light, with NumPy, eight point lights took
    0.2 ms a frame, a tenth of a small frame: measured.)"""
    L = len(lights)
    if L == 0:
        return np.zeros((1, LIGHT_SIZE))
    out = np.array([lt._own for lt in lights])
    kinds = np.array([(lt.space != "camera") | (isinstance(lt, SpotLight) << 1) for lt in lights],
                     np.int8)
    _rows_to_eye(out, kinds, np.asarray(eye_from_world, dtype=np.float64))
    return out


@kernel
def _rows_to_eye(rows, kinds, e):
    """pack_lights' rows (L, LIGHT_SIZE) from their lights' own space to eye space, in
    place: kinds (L,) int8, bit 0 a world-space light (else camera space), bit 1 a spot
    light; e: (4, 4) eye_from_world.  As each light's ``packed``: a position p -> R p + t,
    a direction d -> R d (world space only), then towards a directional light -d / |d|
    and a spot's axis d / |d|."""
    for k in range(kinds.shape[0]):
        positional = rows[k, L_POSITION + 3] != 0.0
        spot = (kinds[k] & 2) != 0
        if (kinds[k] & 1) != 0:
            _turn(rows, k, L_POSITION, e, positional)
            if spot:
                _turn(rows, k, L_SPOT_DIR, e, False)
        if not positional:
            _unit_row(rows, k, L_POSITION, -1.0)
        if spot:
            _unit_row(rows, k, L_SPOT_DIR, 1.0)


@inline_kernel
def _turn(rows, k, at, e, translate):
    x, y, z = rows[k, at], rows[k, at + 1], rows[k, at + 2]
    for r in range(3):
        v = e[r, 0] * x + e[r, 1] * y + e[r, 2] * z
        rows[k, at + r] = v + e[r, 3] if translate else v


@inline_kernel
def _unit_row(rows, k, at, sign):
    x, y, z = rows[k, at], rows[k, at + 1], rows[k, at + 2]
    inv = sign / math.sqrt(x * x + y * y + z * z)
    rows[k, at], rows[k, at + 1], rows[k, at + 2] = x * inv, y * inv, z * inv


# ---------------------------------------------------------------------- area lights
# Packed layout of an area light's geometry (float64, eye space), for the ray tracer.
A_KIND = 0          # 1: AREA_NONE (not an area light), AREA_RECT, AREA_DISC
A_STRATA = 1        # 1: m, the m x m stratified shadow samples per shading point
A_CENTER = 2        # 3
A_U = 5             # 3: rect: the edge vector u; disc: radius * first tangent
A_V = 8             # 3: rect: the edge vector v; disc: radius * second tangent
AREA_SIZE = 11
AREA_NONE = 0
AREA_RECT = 1
AREA_DISC = 2


def _square_samples(samples):
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)):
        raise ValueError(f"samples must be a square integer (1, 4, 9, 16, ...), got {samples!r}")
    m = int(round(math.sqrt(samples))) if samples > 0 else 0
    if m < 1 or m * m != samples:
        raise ValueError(f"samples must be a square integer (1, 4, 9, 16, ...), got {samples!r}")
    return m


class _AreaLight(PointLight):
    """A point light spread uniformly over a surface: an isotropic emitter of the same
    colours and attenuation (no cos fall-off), so it converges to a point light at its
    centre as it shrinks.  The rasterizer (``pack_lights``) draws it as that point light;
    the ray tracer splits it into ``samples`` (a square number) point lights at stratified
    positions on the surface, each of 1/samples of the colours and each shadowed on its
    own, which gives soft shadows (umbra and penumbra)."""

    def __init__(self, center, samples, attenuation, **colors):
        super().__init__(center, attenuation, **colors)
        self.samples = int(samples)
        self._m = _square_samples(samples)

    @property
    def center(self):
        return self.position

    def _area_row(self, eye_from_world, kind, U, V):
        row = np.zeros(AREA_SIZE)
        row[A_KIND] = kind
        row[A_STRATA] = self._m
        R = np.eye(3) if self.space == "camera" else eye_from_world[:3, :3]
        row[A_CENTER:A_CENTER + 3] = self._position_row(eye_from_world)[L_POSITION:L_POSITION + 3]
        row[A_U:A_U + 3] = R @ U
        row[A_V:A_V + 3] = R @ V
        return row


class RectLight(_AreaLight):
    """A rectangular area light: the points center + a u + b v for a, b in [-1/2, 1/2]
    (``u`` and ``v`` are the edge vectors, full lengths).  ``samples``: shadow rays per
    shading point (a square number, stratified on the rectangle)."""

    def __init__(self, center=(0.0, 0.0, 1.0), u=(1.0, 0.0, 0.0), v=(0.0, 1.0, 0.0), samples=16,
                 attenuation=(1.0, 0.0, 0.0), **colors):
        super().__init__(center, samples, attenuation, **colors)
        _unit(u, "u"), _unit(v, "v")                         # validates: finite, non-zero
        self.u = np.asarray(u, dtype=np.float64).reshape(3)
        self.v = np.asarray(v, dtype=np.float64).reshape(3)
        if np.linalg.norm(np.cross(self.u, self.v)) < 1e-12 * np.linalg.norm(self.u) * np.linalg.norm(self.v):
            raise ValueError("u and v must not be parallel")

    @property
    def normal(self):
        n = np.cross(self.u, self.v)
        return n / np.linalg.norm(n)

    def area_packed(self, eye_from_world):
        """(AREA_SIZE,) eye-space geometry row for the ray tracer."""
        return self._area_row(eye_from_world, AREA_RECT, self.u, self.v)

    def __repr__(self):
        return (f"RectLight(center={self.position.tolist()}, u={self.u.tolist()}, "
                f"v={self.v.tolist()}, samples={self.samples}, {self._colors_repr()})")


class DiscLight(_AreaLight):
    """A disc-shaped area light of ``radius`` centred at ``center``, facing ``normal``.
    ``samples``: shadow rays per shading point (a square number, stratified on the disc by
    Shirley and Chiu's concentric map)."""

    def __init__(self, center=(0.0, 0.0, 1.0), normal=(0.0, 0.0, -1.0), radius=0.5, samples=16,
                 attenuation=(1.0, 0.0, 0.0), **colors):
        super().__init__(center, samples, attenuation, **colors)
        self.normal = _unit(normal, "normal")
        radius = float(radius)
        if not (np.isfinite(radius) and radius > 0):
            raise ValueError(f"radius must be a finite number > 0, got {radius}")
        self.radius = radius

    def area_packed(self, eye_from_world):
        n = self.normal
        a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        t1 = np.cross(n, a)
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(n, t1)
        return self._area_row(eye_from_world, AREA_DISC, self.radius * t1, self.radius * t2)

    def __repr__(self):
        return (f"DiscLight(center={self.position.tolist()}, normal={self.normal.tolist()}, "
                f"radius={self.radius:g}, samples={self.samples}, {self._colors_repr()})")


def pack_area_lights(lights, eye_from_world):
    """(L, AREA_SIZE) float64 eye-space rows, one per light in the order of
    :func:`pack_lights` (kind AREA_NONE for lights that are not area lights); L >= 1."""
    e = np.asarray(eye_from_world, dtype=np.float64)
    out = np.zeros((max(1, len(lights)), AREA_SIZE))
    for i, lt in enumerate(lights):
        if isinstance(lt, _AreaLight):
            out[i] = lt.area_packed(e)
    return out
