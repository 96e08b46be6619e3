"""GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) as GL calls.

This is a re-implementation of the tessellation done by the SGI / Mesa GLU library
(libGLU 9.0.x, ``src/libutil/quad.c``).  It issues, for every draw style, normal mode,
orientation and texture setting, the same sequence of GL calls as the real library:
the same primitives (GL_QUAD_STRIP / GL_TRIANGLE_FAN for GLU_FILL, GL_LINE_STRIP for
GLU_LINE and GLU_SILHOUETTE, GL_POINTS for GLU_POINT), the same vertex order, and the
same normals and texture coordinates, bit for bit: the intermediate values are rounded
to single precision exactly where the C code stores them in ``GLfloat`` variables and
kept in double precision where the C expression is evaluated in ``double``.  With the
same GL underneath, the pictures are therefore identical to the real ``gluSphere`` etc.

Every drawing function takes the GL module as the keyword-only argument ``gl``: any
object with PyOpenGL's names (``gl.glBegin``, ``gl.glEnd``, ``gl.glNormal3f``,
``gl.glTexCoord2f``, ``gl.glVertex3f`` and the ``GL_*`` primitive constants), e.g.
``OpenGL.GL`` itself or ``speculum.gl``.

Errors.  Real GLU reports a bad argument (GLU_INVALID_VALUE) or enumerant
(GLU_INVALID_ENUM) through the quadric's GLU_ERROR callback and draws nothing.  Here
the error code is always recorded in ``Quadric.error`` (``None`` until an error
occurs); if a callback was installed with ``quadric_callback(q, GLU_ERROR, fn)`` it is
called with the code, exactly like GLU, and nothing is drawn; without a callback a
``GLUError`` (a ``ValueError`` carrying ``.code``) is raised, before any GL call.

Where the C code reads memory it never wrote, there is no value to reproduce; this
module then uses the value the intent of the code asks for:

* GLU_FLAT with GLU_POINT or GLU_SILHOUETTE reads the per-vertex ("smooth") normal
  cache, which GLU only fills for GLU_SMOOTH and for GLU_FLAT + GLU_LINE: here the
  smooth normals are used.
* gluSphere(GLU_FILL, GLU_SMOOTH, no texture) sets the normal of the lower pole from
  the slice table at index ``stacks``, which GLU only filled when ``stacks <= slices``:
  here 0 is used beyond, so that the pole normal is (0, 0, -1) (up to the sign of the
  zero components) as at every other size.

Other GLU quirks are reproduced as they are, e.g. the clamping of ``slices`` (and
``stacks`` of the sphere) to 239, and GLU_FLAT leaving the first vertex of a sphere's
polar fans and of each quad-strip pair with the normal current before it.
"""
import math
import struct

__all__ = [
    "GLUError", "Quadric", "new_quadric", "delete_quadric", "quadric_callback",
    "quadric_normals", "quadric_draw_style", "quadric_orientation", "quadric_texture",
    "sphere", "cylinder", "disk", "partial_disk",
    "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_POINT", "GLU_LINE", "GLU_FILL",
    "GLU_SILHOUETTE", "GLU_OUTSIDE", "GLU_INSIDE", "GLU_ERROR", "GLU_INVALID_ENUM",
    "GLU_INVALID_VALUE",
]

# Enumerants, as in <GL/glu.h>.
GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002
GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013
GLU_OUTSIDE = 100020
GLU_INSIDE = 100021
GLU_ERROR = 100103
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901

# The size of GLU's sin/cos tables; slices (and the sphere's stacks) are clamped below it.
_CACHE_SIZE = 240
_PI = 3.14159265358979323846

_F32 = struct.Struct("<f")


def _f(x):
    """x rounded to the nearest IEEE single (what storing into a GLfloat does)."""
    try:
        return _F32.unpack(_F32.pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


class GLUError(ValueError):
    """A GLU error (GLU_INVALID_VALUE, GLU_INVALID_ENUM) raised where no callback is set."""

    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


class Quadric:
    """The state of a GLU quadric object (what gluNewQuadric allocates)."""

    __slots__ = ("normals", "texture", "orientation", "draw_style", "error_callback", "error")

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback = None
        self.error = None

    def __repr__(self):
        names = {GLU_SMOOTH: "GLU_SMOOTH", GLU_FLAT: "GLU_FLAT", GLU_NONE: "GLU_NONE",
                 GLU_POINT: "GLU_POINT", GLU_LINE: "GLU_LINE", GLU_FILL: "GLU_FILL",
                 GLU_SILHOUETTE: "GLU_SILHOUETTE", GLU_OUTSIDE: "GLU_OUTSIDE",
                 GLU_INSIDE: "GLU_INSIDE"}
        return (f"Quadric(normals={names[self.normals]}, draw_style={names[self.draw_style]}, "
                f"orientation={names[self.orientation]}, texture={self.texture})")


def _error(q, code, message):
    q.error = code
    if q.error_callback is not None:
        q.error_callback(code)
        return
    raise GLUError(code, message)


def new_quadric():
    """gluNewQuadric: smooth normals, no texture coordinates, outside, filled."""
    return Quadric()


def delete_quadric(q):
    """gluDeleteQuadric (nothing to free here)."""


def quadric_callback(q, which, fn):
    """gluQuadricCallback: only GLU_ERROR exists; fn(code) is called on errors (None removes it)."""
    if which != GLU_ERROR:
        return _error(q, GLU_INVALID_ENUM, f"quadric_callback: {which!r} is not GLU_ERROR")
    q.error_callback = fn


def quadric_normals(q, normals):
    """gluQuadricNormals: GLU_SMOOTH (per vertex), GLU_FLAT (per facet) or GLU_NONE."""
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        return _error(q, GLU_INVALID_ENUM, f"quadric_normals: invalid enumerant {normals!r}")
    q.normals = normals


def quadric_draw_style(q, style):
    """gluQuadricDrawStyle: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."""
    if style not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        return _error(q, GLU_INVALID_ENUM, f"quadric_draw_style: invalid enumerant {style!r}")
    q.draw_style = style


def quadric_orientation(q, orientation):
    """gluQuadricOrientation: GLU_OUTSIDE or GLU_INSIDE."""
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        return _error(q, GLU_INVALID_ENUM,
                      f"quadric_orientation: invalid enumerant {orientation!r}")
    q.orientation = orientation


def quadric_texture(q, flag):
    """gluQuadricTexture: generate texture coordinates or not."""
    q.texture = bool(flag)


# ---------------------------------------------------------------------------------------
# gluCylinder
# ---------------------------------------------------------------------------------------

def cylinder(q, base, top, height, slices, stacks, *, gl):
    """gluCylinder(q, base, top, height, slices, stacks): around +z from z=0 to z=height."""
    slices, stacks = int(slices), int(stacks)
    base, top, height = float(base), float(top), float(height)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return _error(q, GLU_INVALID_VALUE,
                      f"cylinder: invalid value (base={base}, top={top}, height={height}, "
                      f"slices={slices}, stacks={stacks}): need slices >= 2, stacks >= 1 "
                      "and no negative radius or height")
    delta = _f(base - top)
    length = _f(math.sqrt(_f(delta * delta) + height * height))
    if length == 0.0:
        return _error(q, GLU_INVALID_VALUE,
                      "cylinder: invalid value: zero height and equal radii")

    normals, style, tex = q.normals, q.draw_style, q.texture
    outside = q.orientation == GLU_OUTSIDE
    z_normal = _f(delta / length)
    xy_ratio = _f(height / length)
    sgn_ratio = xy_ratio if outside else -xy_ratio

    sin_v, cos_v, sin_n, cos_n, sin_f, cos_f = ([0.0] * (slices + 1) for _ in range(6))
    for i in range(slices):
        a = _f(2 * _PI * i / slices)
        s, c = math.sin(a), math.cos(a)
        sin_n[i], cos_n[i] = _f(sgn_ratio * s), _f(sgn_ratio * c)
        sin_v[i], cos_v[i] = _f(s), _f(c)
        a = _f(2 * _PI * (i - 0.5) / slices)
        sin_f[i], cos_f[i] = _f(sgn_ratio * math.sin(a)), _f(sgn_ratio * math.cos(a))
    for t in (sin_v, cos_v, sin_n, cos_n, sin_f, cos_f):
        t[slices] = t[0]

    begin, end, vertex, normal, texcoord = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.glNormal3f, gl.glTexCoord2f
    s_tex = [_f(1 - _f(i / slices)) for i in range(slices + 1)]

    def z_at(j):
        return _f(j * height / stacks)

    def r_at(j):
        return _f(base - _f(delta * _f(j / stacks)))

    def strip_normal(i):
        if normals == GLU_FLAT:
            normal(sin_f[i], cos_f[i], z_normal)
        elif normals == GLU_SMOOTH:
            normal(sin_n[i], cos_n[i], z_normal)

    if style == GLU_FILL:
        for j in range(stacks):
            z_lo, z_hi = z_at(j), z_at(j + 1)
            r_lo, r_hi = r_at(j), r_at(j + 1)
            t_lo, t_hi = _f(j / stacks), _f((j + 1) / stacks)
            begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                strip_normal(i)
                lo = (_f(r_lo * sin_v[i]), _f(r_lo * cos_v[i]), z_lo)
                hi = (_f(r_hi * sin_v[i]), _f(r_hi * cos_v[i]), z_hi)
                pair = ((t_lo, lo), (t_hi, hi)) if outside else ((t_hi, hi), (t_lo, lo))
                for t, p in pair:
                    if tex:
                        texcoord(s_tex[i], t)
                    vertex(*p)
            end()
    elif style == GLU_POINT:
        begin(gl.GL_POINTS)
        for i in range(slices):
            if normals != GLU_NONE:
                normal(sin_n[i], cos_n[i], z_normal)
            for j in range(stacks + 1):
                z, r = z_at(j), r_at(j)
                if tex:
                    texcoord(s_tex[i], _f(j / stacks))
                vertex(_f(r * sin_v[i]), _f(r * cos_v[i]), z)
        end()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks]
        for j in rings:
            z, r = z_at(j), r_at(j)
            t = _f(j / stacks)
            begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                strip_normal(i)
                if tex:
                    texcoord(s_tex[i], t)
                vertex(_f(r * sin_v[i]), _f(r * cos_v[i]), z)
            end()
        for i in range(slices):
            if normals != GLU_NONE:
                normal(sin_n[i], cos_n[i], 0.0)
            begin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                z, r = z_at(j), r_at(j)
                if tex:
                    texcoord(s_tex[i], _f(j / stacks))
                vertex(_f(r * sin_v[i]), _f(r * cos_v[i]), z)
            end()


# ---------------------------------------------------------------------------------------
# gluDisk / gluPartialDisk
# ---------------------------------------------------------------------------------------

def disk(q, inner, outer, slices, loops, *, gl):
    """gluDisk(q, inner, outer, slices, loops): an annulus in the z=0 plane."""
    return partial_disk(q, inner, outer, slices, loops, 0.0, 360.0, gl=gl)


def partial_disk(q, inner, outer, slices, loops, start, sweep, *, gl):
    """gluPartialDisk: angles in degrees, clockwise from +y (as GLU: x = r sin a, y = r cos a)."""
    slices, loops = int(slices), int(loops)
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return _error(q, GLU_INVALID_VALUE,
                      f"partial_disk: invalid value (inner={inner}, outer={outer}, "
                      f"slices={slices}, loops={loops}): need slices >= 2, loops >= 1 and "
                      "0 <= inner <= outer, outer > 0")
    if sweep < -360.0:
        sweep = 360.0
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1

    normals, style, tex = q.normals, q.draw_style, q.texture
    outside = q.orientation == GLU_OUTSIDE
    delta = _f(outer - inner)
    offset = _f(start / 180.0 * _PI)
    sin_v, cos_v = [0.0] * (slices + 1), [0.0] * (slices + 1)
    for i in range(slices + 1):
        a = _f(offset + ((_PI * sweep) / 180.0) * i / slices)
        sin_v[i], cos_v[i] = _f(math.sin(a)), _f(math.cos(a))
    if full:
        sin_v[slices], cos_v[slices] = sin_v[0], cos_v[0]

    begin, end, vertex, texcoord = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.glTexCoord2f
    if normals != GLU_NONE:
        gl.glNormal3f(0.0, 0.0, 1.0 if outside else -1.0)

    def r_at(j):
        return _f(outer - _f(delta * _f(j / loops)))

    def tex_radius(r):
        return _f(r / outer / 2)

    def emit(r, t, i):
        if tex:
            texcoord(_f(_f(t * sin_v[i]) + 0.5), _f(_f(t * cos_v[i]) + 0.5))
        vertex(_f(r * sin_v[i]), _f(r * cos_v[i]), 0.0)

    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            begin(gl.GL_TRIANGLE_FAN)
            if tex:
                texcoord(0.5, 0.5)
            vertex(0.0, 0.0, 0.0)
            r = _f(outer - _f(delta * _f((loops - 1) / loops)))
            t = tex_radius(r)
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                emit(r, t, i)
            end()
        else:
            finish = loops
        for j in range(finish):
            r_lo, r_hi = r_at(j), r_at(j + 1)
            t_lo, t_hi = tex_radius(r_lo), tex_radius(r_hi)
            begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    emit(r_lo, t_lo, i)
                    emit(r_hi, t_hi, i)
                else:
                    emit(r_hi, t_hi, i)
                    emit(r_lo, t_lo, i)
            end()
    elif style == GLU_POINT:
        begin(gl.GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                r = r_at(j)
                emit(r, tex_radius(r), i)
        end()
    elif style == GLU_LINE:
        if inner == outer:
            begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    texcoord(_f(_f(sin_v[i] / 2) + 0.5), _f(_f(cos_v[i] / 2) + 0.5))
                vertex(_f(inner * sin_v[i]), _f(inner * cos_v[i]), 0.0)
            end()
            return
        for j in range(loops + 1):
            r = r_at(j)
            t = tex_radius(r)
            begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                emit(r, t, i)
            end()
        for i in range(slices2):
            begin(gl.GL_LINE_STRIP)
            for j in range(loops + 1):
                r = r_at(j)
                emit(r, tex_radius(r), i)
            end()
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                begin(gl.GL_LINE_STRIP)
                for j in range(loops + 1):
                    r = r_at(j)
                    emit(r, tex_radius(r), i)
                end()
        for j in (0, loops):
            r = r_at(j)
            t = tex_radius(r)
            begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                emit(r, t, i)
            end()
            if inner == outer:
                break


# ---------------------------------------------------------------------------------------
# gluSphere
# ---------------------------------------------------------------------------------------

def sphere(q, radius, slices, stacks, *, gl):
    """gluSphere(q, radius, slices, stacks): centred at the origin, poles on the z axis."""
    slices, stacks = int(slices), int(stacks)
    radius = float(radius)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        return _error(q, GLU_INVALID_VALUE,
                      f"sphere: invalid value (radius={radius}, slices={slices}, "
                      f"stacks={stacks}): need slices >= 2, stacks >= 1, radius >= 0")

    normals, style, tex = q.normals, q.draw_style, q.texture
    outside = q.orientation == GLU_OUTSIDE
    smooth, flat = normals == GLU_SMOOTH, normals == GLU_FLAT
    sgn = 1.0 if outside else -1.0

    # Tables, as GLU names them: 1 = vertex positions, 2 = vertex normals, 3 = facet
    # normals; a = around z (slices), b = from the +z pole down (stacks).
    n = _CACHE_SIZE
    sin1a, cos1a, sin3a, cos3a = ([0.0] * n for _ in range(4))
    sin1b, cos1b, sin2b, cos2b, sin3b, cos3b = ([0.0] * n for _ in range(6))
    for i in range(slices):
        a = _f(2 * _PI * i / slices)
        sin1a[i], cos1a[i] = _f(math.sin(a)), _f(math.cos(a))
        a = _f(2 * _PI * (i - 0.5) / slices)
        sin3a[i], cos3a[i] = _f(math.sin(a)), _f(math.cos(a))
    for j in range(stacks + 1):
        a = _f(_PI * j / stacks)
        s, c = math.sin(a), math.cos(a)
        sin2b[j], cos2b[j] = _f(sgn * s), _f(sgn * c)
        sin1b[j], cos1b[j] = _f(radius * s), _f(radius * c)
        a = _f(_PI * (j - 0.5) / stacks)
        sin3b[j], cos3b[j] = _f(sgn * math.sin(a)), _f(sgn * math.cos(a))
    sin1b[0] = 0.0
    sin1b[stacks] = 0.0
    sin1a[slices], cos1a[slices] = sin1a[0], cos1a[0]
    sin3a[slices], cos3a[slices] = sin3a[0], cos3a[0]
    sin2a, cos2a = sin1a, cos1a

    begin, end, vertex, normal, texcoord = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.glNormal3f, gl.glTexCoord2f
    s_tex = [_f(1 - _f(i / slices)) for i in range(slices + 1)]
    t_tex = [_f(1 - _f(j / stacks)) for j in range(stacks + 1)]

    if style == GLU_FILL:
        if not tex:
            start, finish = 1, stacks - 1
            # The fan around the +z pole (the j == 0 band).
            ring_s, ring_z = sin1b[1], cos1b[1]
            ns = nc = 0.0
            if flat:
                ns, nc = sin3b[1], cos3b[1]
            elif smooth:
                ns, nc = sin2b[1], cos2b[1]
                normal(_f(sin2a[0] * sin2b[0]), _f(cos2a[0] * sin2b[0]), cos2b[0])
            begin(gl.GL_TRIANGLE_FAN)
            vertex(0.0, 0.0, _f(radius))
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                if smooth:
                    normal(_f(sin2a[i] * ns), _f(cos2a[i] * ns), nc)
                elif flat:
                    if not outside:
                        normal(_f(sin3a[i] * ns), _f(cos3a[i] * ns), nc)
                    elif i != slices:
                        normal(_f(sin3a[i + 1] * ns), _f(cos3a[i + 1] * ns), nc)
                vertex(_f(ring_s * sin1a[i]), _f(ring_s * cos1a[i]), ring_z)
            end()
            # The fan around the -z pole (the j == stacks - 1 band).
            ring_s, ring_z = sin1b[stacks - 1], cos1b[stacks - 1]
            if flat:
                ns, nc = sin3b[stacks], cos3b[stacks]
            elif smooth:
                ns, nc = sin2b[stacks - 1], cos2b[stacks - 1]
                # (entries past `slices` are 0: see the module docstring)
                normal(_f(sin2a[stacks] * sin2b[stacks]), _f(cos2a[stacks] * sin2b[stacks]),
                       cos2b[stacks])
            begin(gl.GL_TRIANGLE_FAN)
            vertex(0.0, 0.0, _f(-radius))
            for i in (range(slices + 1) if outside else range(slices, -1, -1)):
                if smooth:
                    normal(_f(sin2a[i] * ns), _f(cos2a[i] * ns), nc)
                elif flat:
                    if outside:
                        normal(_f(sin3a[i] * ns), _f(cos3a[i] * ns), nc)
                    elif i != slices:
                        normal(_f(sin3a[i + 1] * ns), _f(cos3a[i + 1] * ns), nc)
                vertex(_f(ring_s * sin1a[i]), _f(ring_s * cos1a[i]), ring_z)
            end()
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            z_lo, z_hi = cos1b[j], cos1b[j + 1]
            s_lo, s_hi = sin1b[j], sin1b[j + 1]
            ns1 = nc1 = ns2 = nc2 = 0.0
            if flat:
                ns2, nc2 = sin3b[j + 1], cos3b[j + 1]
            elif smooth:
                if outside:
                    ns1, nc1, ns2, nc2 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    ns1, nc1, ns2, nc2 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
            begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if smooth:
                    normal(_f(sin2a[i] * ns1), _f(cos2a[i] * ns1), nc1)
                if outside:
                    if tex:
                        texcoord(s_tex[i], t_tex[j + 1])
                    vertex(_f(s_hi * sin1a[i]), _f(s_hi * cos1a[i]), z_hi)
                else:
                    if tex:
                        texcoord(s_tex[i], t_tex[j])
                    vertex(_f(s_lo * sin1a[i]), _f(s_lo * cos1a[i]), z_lo)
                if smooth:
                    normal(_f(sin2a[i] * ns2), _f(cos2a[i] * ns2), nc2)
                elif flat:
                    normal(_f(sin3a[i] * ns2), _f(cos3a[i] * ns2), nc2)
                if outside:
                    if tex:
                        texcoord(s_tex[i], t_tex[j])
                    vertex(_f(s_lo * sin1a[i]), _f(s_lo * cos1a[i]), z_lo)
                else:
                    if tex:
                        texcoord(s_tex[i], t_tex[j + 1])
                    vertex(_f(s_hi * sin1a[i]), _f(s_hi * cos1a[i]), z_hi)
            end()
    elif style == GLU_POINT:
        begin(gl.GL_POINTS)
        for j in range(stacks + 1):
            rs, rz = sin1b[j], cos1b[j]
            ns, nc = sin2b[j], cos2b[j]
            for i in range(slices):
                if normals != GLU_NONE:
                    normal(_f(sin2a[i] * ns), _f(cos2a[i] * ns), nc)
                if tex:
                    texcoord(s_tex[i], t_tex[j])
                vertex(_f(rs * sin1a[i]), _f(rs * cos1a[i]), rz)
        end()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            rs, rz = sin1b[j], cos1b[j]
            ns, nc = sin2b[j], cos2b[j]
            begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if flat:
                    normal(_f(sin3a[i] * ns), _f(cos3a[i] * ns), nc)
                elif smooth:
                    normal(_f(sin2a[i] * ns), _f(cos2a[i] * ns), nc)
                if tex:
                    texcoord(s_tex[i], t_tex[j])
                vertex(_f(rs * sin1a[i]), _f(rs * cos1a[i]), rz)
            end()
        for i in range(slices):
            vs, vc = sin1a[i], cos1a[i]
            ns, nc = sin2a[i], cos2a[i]
            begin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                if flat:
                    normal(_f(ns * sin3b[j]), _f(nc * sin3b[j]), cos3b[j])
                elif smooth:
                    normal(_f(ns * sin2b[j]), _f(nc * sin2b[j]), cos2b[j])
                if tex:
                    texcoord(s_tex[i], t_tex[j])
                vertex(_f(vs * sin1b[j]), _f(vc * sin1b[j]), cos1b[j])
            end()
