"""GLUT's geometric objects (glutSolidSphere, glutWireTeapot, ...) as GL calls.

A re-implementation of freeglut 3.4's ``fg_geometry.c`` and ``fg_teapot.c``.  freeglut
builds vertex and normal arrays for each object and, on the fixed-function path (no
shader attributes set), draws them with client-side vertex arrays: ``glDrawArrays`` /
``glDrawElements`` with GL_TRIANGLES (polyhedra, teapot), one GL_TRIANGLE_STRIP per
band (sphere, cone, cylinder, torus), one GL_LINE_LOOP per face (wire polyhedra),
GL_LINE_STRIP / GL_LINE_LOOP / GL_LINES (wire round objects and teapot).  This module
computes the same arrays -- positions, normals and (solid teapot) texture coordinates
rounded to single precision exactly as freeglut's ``GLfloat`` arithmetic does -- and
feeds the same vertex sequence, primitive by primitive, through immediate mode
(glBegin / glTexCoord2f / glNormal3f / glVertex3f / glEnd), which rasterizes the same.

Every drawing function takes the GL module as the keyword-only argument ``gl`` (any
object with PyOpenGL's names, e.g. ``OpenGL.GL`` or ``speculum.gl``).

Like freeglut: arguments that leave nothing to draw (sphere: slices == 0 or stacks < 2;
cone / cylinder: slices == 0 or stacks < 1; torus: sides < 2 or rings < 2) draw nothing;
indices are 16-bit, so they wrap past 65535 vertices as freeglut's GLushort indices do.
Negative slice counts, which make freeglut abort on a failed allocation, draw nothing.
After a call the current normal (and texture coordinate for the solid teapot) is the
last one sent, where GL leaves it undefined after freeglut's array draws.

The teapot is freeglut's: 10 of Newell's patches, read from speculum's
``data/newell-teapot-bezier.txt`` (rim, two body, two lid, bottom, repeated in the four
quadrants; two handle and two spout patches mirrored in z -- 32 patches in all, with a
bottom; the lid's degenerate apex corner nudged 0.002 off the axis as freeglut does),
rotated -90 degrees about x, scaled by size/2 and lowered by 1.575 in the data's z (so
it sits centred on the origin, spout along +x, lid up +y), evaluated on a fixed 8 x 8
(solid) or 10 x 10 (wire) grid per patch.  As in freeglut (and GLUT), its triangles are
wound clockwise about their outward normals: cull it with glFrontFace(GL_CW).  As in
freeglut, the normals are computed on the first call (per solid / wire) and reused
afterwards, whatever the size.
"""
import functools
import math
import struct
from importlib import resources

import numpy as np

__all__ = [
    "solid_sphere", "wire_sphere", "solid_cube", "wire_cube", "solid_cone", "wire_cone",
    "solid_cylinder", "wire_cylinder", "solid_torus", "wire_torus",
    "solid_teapot", "wire_teapot", "solid_tetrahedron", "wire_tetrahedron",
    "solid_octahedron", "wire_octahedron", "solid_dodecahedron", "wire_dodecahedron",
    "solid_icosahedron", "wire_icosahedron", "solid_rhombic_dodecahedron",
    "wire_rhombic_dodecahedron", "solid_sierpinski_sponge", "wire_sierpinski_sponge",
    "TEAPOT_PATCHES", "teapot_control_points",
]

_F32 = struct.Struct("<f")


def _f(x):
    """x rounded to the nearest IEEE single (what storing into a GLfloat does)."""
    try:
        return _F32.unpack(_F32.pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def _fv(values):
    return tuple(_f(v) for v in values)


# ---------------------------------------------------------------------------------------
# emitting
# ---------------------------------------------------------------------------------------

def _draw(gl, mode, parts, verts, norms, texcs=None):
    """One glBegin(mode)/glEnd per part (a sequence of vertex indices)."""
    begin, end, vertex, normal, texcoord = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.glNormal3f, gl.glTexCoord2f
    for part in parts:
        begin(mode)
        for k in part:
            k &= 0xFFFF
            if texcs is not None:
                texcoord(*texcs[k])
            normal(*norms[k])
            vertex(*verts[k])
        end()


# ---------------------------------------------------------------------------------------
# polyhedra
# ---------------------------------------------------------------------------------------

_CUBE_V = [(.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5),
           (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, -.5)]
_CUBE_N = [(0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
_CUBE_F = [(0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5)]

_X, _Z = 0.61803398875, 1.61803398875
_DODECA_V = [(0, _Z, _X), (-1, 1, 1), (-_X, 0, _Z), (_X, 0, _Z), (1, 1, 1),
             (0, _Z, -_X), (1, 1, -1), (_X, 0, -_Z), (-_X, 0, -_Z), (-1, 1, -1),
             (0, -_Z, _X), (1, -1, 1), (-1, -1, 1), (0, -_Z, -_X), (-1, -1, -1),
             (1, -1, -1), (_Z, -_X, 0), (_Z, _X, 0), (-_Z, _X, 0), (-_Z, -_X, 0)]
_A, _B = 0.525731112119, 0.850650808354
_DODECA_N = [(0, _A, _B), (0, _A, -_B), (0, -_A, _B), (0, -_A, -_B),
             (_B, 0, _A), (-_B, 0, _A), (_B, 0, -_A), (-_B, 0, -_A),
             (_A, _B, 0), (_A, -_B, 0), (-_A, _B, 0), (-_A, -_B, 0)]
_DODECA_F = [(0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
             (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
             (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12)]

_ICOSA_V = [(1.0, 0.0, 0.0),
            (0.447213595500, 0.894427191000, 0.0),
            (0.447213595500, 0.276393202252, 0.850650808354),
            (0.447213595500, -0.723606797748, 0.525731112119),
            (0.447213595500, -0.723606797748, -0.525731112119),
            (0.447213595500, 0.276393202252, -0.850650808354),
            (-0.447213595500, -0.894427191000, 0.0),
            (-0.447213595500, -0.276393202252, 0.850650808354),
            (-0.447213595500, 0.723606797748, 0.525731112119),
            (-0.447213595500, 0.723606797748, -0.525731112119),
            (-0.447213595500, -0.276393202252, -0.850650808354),
            (-1.0, 0.0, 0.0)]
# freeglut's face normals: all of length 0.9575, not 1 (kept as they are: they light the
# icosahedron ~4 % darker unless GL_NORMALIZE is on, as with the real glutSolidIcosahedron)
_ICOSA_N = [(0.760845213037948, 0.470228201835026, 0.341640786498800),
            (0.760845213036861, -0.179611190632978, 0.552786404500000),
            (0.760845213033849, -0.581234022404097, 0.0),
            (0.760845213036861, -0.179611190632978, -0.552786404500000),
            (0.760845213037948, 0.470228201835026, -0.341640786498800),
            (0.179611190628666, 0.760845213037948, 0.552786404498399),
            (0.179611190634277, -0.290617011204044, 0.894427191000000),
            (0.179611190633958, -0.940456403667806, 0.0),
            (0.179611190634278, -0.290617011204044, -0.894427191000000),
            (0.179611190628666, 0.760845213037948, -0.552786404498399),
            (-0.179611190633958, 0.940456403667806, 0.0),
            (-0.179611190634277, 0.290617011204044, 0.894427191000000),
            (-0.179611190628666, -0.760845213037948, 0.552786404498399),
            (-0.179611190628666, -0.760845213037948, -0.552786404498399),
            (-0.179611190634277, 0.290617011204044, -0.894427191000000),
            (-0.760845213036861, 0.179611190632978, -0.552786404500000),
            (-0.760845213033849, 0.581234022404097, 0.0),
            (-0.760845213036861, 0.179611190632978, 0.552786404500000),
            (-0.760845213037948, -0.470228201835026, 0.341640786498800),
            (-0.760845213037948, -0.470228201835026, -0.341640786498800)]
_ICOSA_F = [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 8, 2), (2, 7, 3),
            (3, 6, 4), (4, 10, 5), (5, 9, 1), (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10),
            (5, 10, 9), (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6)]

_OCTA_V = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
_S3 = 0.577350269189
_OCTA_N = [(sx * _S3, sy * _S3, sz * _S3)
           for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
_OCTA_F = [(0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4)]

_R2 = 0.707106781187
_RHOMBIC_V = [(0, 0, 1), (_R2, 0, .5), (0, _R2, .5), (-_R2, 0, .5), (0, -_R2, .5),
              (_R2, _R2, 0), (-_R2, _R2, 0), (-_R2, -_R2, 0), (_R2, -_R2, 0),
              (_R2, 0, -.5), (0, _R2, -.5), (-_R2, 0, -.5), (0, -_R2, -.5), (0, 0, -1)]
# freeglut's normals; the eight slanted ones have length 0.7071, not 1 (kept as they are)
_R4 = 0.353553390594
_RHOMBIC_N = [(_R4, _R4, .5), (-_R4, _R4, .5), (-_R4, -_R4, .5), (_R4, -_R4, .5),
              (0, 1, 0), (-1, 0, 0), (0, -1, 0), (1, 0, 0),
              (_R4, _R4, -.5), (-_R4, _R4, -.5), (-_R4, -_R4, -.5), (_R4, -_R4, -.5)]
_RHOMBIC_F = [(0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1), (5, 10, 6, 2),
              (6, 11, 7, 3), (7, 12, 8, 4), (8, 9, 5, 1), (5, 9, 13, 10), (6, 10, 13, 11),
              (7, 11, 13, 12), (8, 12, 13, 9)]

_TETRA_V = [(1.0, 0.0, 0.0), (-0.333333333333, 0.942809041582, 0.0),
            (-0.333333333333, -0.471404520791, 0.816496580928),
            (-0.333333333333, -0.471404520791, -0.816496580928)]
_TETRA_N = [(-1.0, 0.0, 0.0), (0.333333333333, -0.942809041582, 0.0),
            (0.333333333333, 0.471404520791, -0.816496580928),
            (0.333333333333, 0.471404520791, 0.816496580928)]
_TETRA_F = [(1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)]

# how a quad / pentagon face is cut into triangles (indices into the face's corners)
_DECOMPOSE = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _polyhedron_arrays(vertices, normals, faces, scale=None):
    """Per-face copies of the corners (each with its face normal), as freeglut builds them."""
    v32 = [_fv(v) for v in vertices]
    if scale is not None:
        v32 = [tuple(_f(scale * c) for c in v) for v in v32]
    verts, norms = [], []
    for face, n in zip(faces, normals):
        n32 = _fv(n)
        for k in face:
            verts.append(v32[k])
            norms.append(n32)
    return verts, norms


def _polyhedron(gl, wire, vertices, normals, faces, scale=None):
    verts, norms = _polyhedron_arrays(vertices, normals, faces, scale)
    m = len(faces[0])
    if wire:
        _draw(gl, gl.GL_LINE_LOOP, [range(i * m, (i + 1) * m) for i in range(len(faces))],
              verts, norms)
    elif m == 3:
        _draw(gl, gl.GL_TRIANGLES, [range(len(verts))], verts, norms)
    else:
        cut = _DECOMPOSE[m]
        _draw(gl, gl.GL_TRIANGLES, [[i * m + c for i in range(len(faces)) for c in cut]],
              verts, norms)


def solid_cube(size, *, gl):
    """glutSolidCube(size): centred at the origin, edges along the axes."""
    _polyhedron(gl, False, _CUBE_V, _CUBE_N, _CUBE_F, _f(size))


def wire_cube(size, *, gl):
    """glutWireCube(size)."""
    _polyhedron(gl, True, _CUBE_V, _CUBE_N, _CUBE_F, _f(size))


def solid_dodecahedron(*, gl):
    """glutSolidDodecahedron: circumradius sqrt(3)."""
    _polyhedron(gl, False, _DODECA_V, _DODECA_N, _DODECA_F)


def wire_dodecahedron(*, gl):
    """glutWireDodecahedron."""
    _polyhedron(gl, True, _DODECA_V, _DODECA_N, _DODECA_F)


def solid_icosahedron(*, gl):
    """glutSolidIcosahedron: circumradius 1."""
    _polyhedron(gl, False, _ICOSA_V, _ICOSA_N, _ICOSA_F)


def wire_icosahedron(*, gl):
    """glutWireIcosahedron."""
    _polyhedron(gl, True, _ICOSA_V, _ICOSA_N, _ICOSA_F)


def solid_octahedron(*, gl):
    """glutSolidOctahedron: circumradius 1."""
    _polyhedron(gl, False, _OCTA_V, _OCTA_N, _OCTA_F)


def wire_octahedron(*, gl):
    """glutWireOctahedron."""
    _polyhedron(gl, True, _OCTA_V, _OCTA_N, _OCTA_F)


def solid_tetrahedron(*, gl):
    """glutSolidTetrahedron: circumradius 1."""
    _polyhedron(gl, False, _TETRA_V, _TETRA_N, _TETRA_F)


def wire_tetrahedron(*, gl):
    """glutWireTetrahedron."""
    _polyhedron(gl, True, _TETRA_V, _TETRA_N, _TETRA_F)


def solid_rhombic_dodecahedron(*, gl):
    """glutSolidRhombicDodecahedron (freeglut extension)."""
    _polyhedron(gl, False, _RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_F)


def wire_rhombic_dodecahedron(*, gl):
    """glutWireRhombicDodecahedron (freeglut extension)."""
    _polyhedron(gl, True, _RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_F)


def _sponge_arrays(levels, offset, scale):
    tv = [_fv(v) for v in _TETRA_V]
    tn = [_fv(n) for n in _TETRA_N]
    verts, norms = [], []

    def rec(level, off, s):
        if level == 0:
            o32 = _fv(off)
            for face, n in zip(_TETRA_F, tn):
                for k in face:
                    verts.append(tuple(_f(o32[c] + _f(s * tv[k][c])) for c in range(3)))
                    norms.append(n)
            return
        s = _f(s / 2.0)
        for i in range(4):
            rec(level - 1, [off[c] + _f(s * tv[i][c]) for c in range(3)], s)

    if levels >= 0:
        rec(levels, [float(c) for c in offset], _f(scale))
    return verts, norms


def solid_sierpinski_sponge(levels, offset, scale, *, gl):
    """glutSolidSierpinskiSponge(levels, offset[3], scale) (freeglut extension)."""
    verts, norms = _sponge_arrays(int(levels), offset, scale)
    if verts:
        _draw(gl, gl.GL_TRIANGLES, [range(len(verts))], verts, norms)


def wire_sierpinski_sponge(levels, offset, scale, *, gl):
    """glutWireSierpinskiSponge(levels, offset[3], scale) (freeglut extension)."""
    verts, norms = _sponge_arrays(int(levels), offset, scale)
    _draw(gl, gl.GL_LINE_LOOP, [range(i, i + 3) for i in range(0, len(verts), 3)], verts, norms)


# ---------------------------------------------------------------------------------------
# round objects
# ---------------------------------------------------------------------------------------

def _circle_table(n, half):
    """sin/cos at |n| (+1, closing) steps around the circle, or half of it; n < 0 reverses."""
    size = abs(n)
    step = _f(_f((1 if half else 2) * _f(math.pi)) / _f(n if n != 0 else 1))
    sint, cost = [0.0] * (size + 1), [0.0] * (size + 1)
    cost[0] = 1.0
    for i in range(1, size):
        a = _f(step * i)
        sint[i], cost[i] = _f(math.sin(a)), _f(math.cos(a))
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _sphere_arrays(radius, slices, stacks):
    sin1, cos1 = _circle_table(-slices, False)
    sin2, cos2 = _circle_table(stacks, True)
    verts, norms = [(0.0, 0.0, radius)], [(0.0, 0.0, 1.0)]
    for i in range(1, stacks):
        for j in range(slices):
            x, y, z = _f(cos1[j] * sin2[i]), _f(sin1[j] * sin2[i]), cos2[i]
            verts.append((_f(x * radius), _f(y * radius), _f(z * radius)))
            norms.append((x, y, z))
    verts.append((0.0, 0.0, -radius))
    norms.append((0.0, 0.0, -1.0))
    return verts, norms


def _sphere(radius, slices, stacks, wire, gl):
    radius, slices, stacks = _f(radius), int(slices), int(stacks)
    if slices <= 0 or stacks < 2:
        return
    verts, norms = _sphere_arrays(radius, slices, stacks)
    last = len(verts) - 1
    if wire:
        meridians = [[0] + [1 + i + j * slices for j in range(stacks - 1)] + [last]
                     for i in range(slices)]
        parallels = [[1 + i * slices + j for j in range(slices)] for i in range(stacks - 1)]
        _draw(gl, gl.GL_LINE_STRIP, meridians, verts, norms)
        _draw(gl, gl.GL_LINE_LOOP, parallels, verts, norms)
        return
    strips = [[k for j in list(range(slices)) + [0] for k in (j + 1, 0)]]
    for i in range(stacks - 2):
        o = 1 + i * slices
        strips.append([k for j in list(range(slices)) + [0] for k in (o + j + slices, o + j)])
    o = 1 + (stacks - 2) * slices
    strips.append([k for j in list(range(slices)) + [0] for k in (last, o + j)])
    _draw(gl, gl.GL_TRIANGLE_STRIP, strips, verts, norms)


def solid_sphere(radius, slices, stacks, *, gl):
    """glutSolidSphere(radius, slices, stacks): centred at the origin, poles on z."""
    _sphere(radius, slices, stacks, False, gl)


def wire_sphere(radius, slices, stacks, *, gl):
    """glutWireSphere(radius, slices, stacks)."""
    _sphere(radius, slices, stacks, True, gl)


def _cone_arrays(base, height, slices, stacks):
    z, r = 0.0, base
    z_step = _f(height / stacks)
    r_step = _f(base / stacks)
    hyp = math.sqrt(_f(_f(height * height) + _f(base * base)))
    cosn, sinn = _f(height / hyp), _f(base / hyp)
    sint, cost = _circle_table(-slices, False)
    verts, norms = [(0.0, 0.0, z)], [(0.0, 0.0, -1.0)]
    for j in range(slices):
        verts.append((_f(cost[j] * r), _f(sint[j] * r), z))
        norms.append((0.0, 0.0, -1.0))
    for i in range(stacks + 1):
        for j in range(slices):
            verts.append((_f(cost[j] * r), _f(sint[j] * r), z))
            norms.append((_f(cost[j] * cosn), _f(sint[j] * cosn), sinn))
        z = _f(z + z_step)
        r = _f(r - r_step)
    return verts, norms


def _cone(base, height, slices, stacks, wire, gl):
    base, height, slices, stacks = _f(base), _f(height), int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return
    verts, norms = _cone_arrays(base, height, slices, stacks)
    if wire:
        lines = [[k for i in range(slices) for k in (1 + i + slices, 1 + i + (stacks + 1) * slices)]]
        rings = [[1 + (i + 1) * slices + j for j in range(slices)] for i in range(stacks)]
        _draw(gl, gl.GL_LINES, lines, verts, norms)
        _draw(gl, gl.GL_LINE_LOOP, rings, verts, norms)
        return
    strips = [[k for j in list(range(slices)) + [0] for k in (0, j + 1)]]
    for i in range(stacks):
        o = 1 + (i + 1) * slices
        strips.append([k for j in list(range(slices)) + [0] for k in (o + j, o + j + slices)])
    _draw(gl, gl.GL_TRIANGLE_STRIP, strips, verts, norms)


def solid_cone(base, height, slices, stacks, *, gl):
    """glutSolidCone(base, height, slices, stacks): base in z=0, apex at z=height."""
    _cone(base, height, slices, stacks, False, gl)


def wire_cone(base, height, slices, stacks, *, gl):
    """glutWireCone(base, height, slices, stacks)."""
    _cone(base, height, slices, stacks, True, gl)


def _cylinder_arrays(radius, height, slices, stacks):
    z_step = _f(height / stacks)
    sint, cost = _circle_table(-slices, False)
    z = 0.0
    verts, norms = [(0.0, 0.0, 0.0)], [(0.0, 0.0, -1.0)]
    for j in range(slices):
        verts.append((_f(cost[j] * radius), _f(sint[j] * radius), z))
        norms.append((0.0, 0.0, -1.0))
    for i in range(stacks + 1):
        for j in range(slices):
            verts.append((_f(cost[j] * radius), _f(sint[j] * radius), z))
            norms.append((cost[j], sint[j], 0.0))
        z = _f(z + z_step)
    z = _f(z - z_step)
    for j in range(slices):
        verts.append((_f(cost[j] * radius), _f(sint[j] * radius), z))
        norms.append((0.0, 0.0, 1.0))
    verts.append((0.0, 0.0, height))
    norms.append((0.0, 0.0, 1.0))
    return verts, norms


def _cylinder(radius, height, slices, stacks, wire, gl):
    radius, height, slices, stacks = _f(radius), _f(height), int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return
    verts, norms = _cylinder_arrays(radius, height, slices, stacks)
    last = len(verts) - 1
    if wire:
        lines = [[k for i in range(slices) for k in (1 + i + slices, 1 + i + (stacks + 1) * slices)]]
        rings = [[1 + (i + 1) * slices + j for j in range(slices)] for i in range(stacks + 1)]
        _draw(gl, gl.GL_LINES, lines, verts, norms)
        _draw(gl, gl.GL_LINE_LOOP, rings, verts, norms)
        return
    strips = [[k for j in list(range(slices)) + [0] for k in (0, j + 1)]]
    for i in range(stacks):
        o = 1 + (i + 1) * slices
        strips.append([k for j in list(range(slices)) + [0] for k in (o + j, o + j + slices)])
    o = 1 + (stacks + 2) * slices
    strips.append([k for j in list(range(slices)) + [0] for k in (o + j, last)])
    _draw(gl, gl.GL_TRIANGLE_STRIP, strips, verts, norms)


def solid_cylinder(radius, height, slices, stacks, *, gl):
    """glutSolidCylinder(radius, height, slices, stacks) (freeglut extension): z in [0, height]."""
    _cylinder(radius, height, slices, stacks, False, gl)


def wire_cylinder(radius, height, slices, stacks, *, gl):
    """glutWireCylinder(radius, height, slices, stacks) (freeglut extension)."""
    _cylinder(radius, height, slices, stacks, True, gl)


def _torus_arrays(inner, outer, sides, rings):
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    verts, norms = [], []
    for j in range(rings):
        for i in range(sides):
            d = _f(outer + _f(cphi[i] * inner))
            verts.append((_f(cpsi[j] * d), _f(spsi[j] * d), _f(sphi[i] * inner)))
            norms.append((_f(cpsi[j] * cphi[i]), _f(spsi[j] * cphi[i]), sphi[i]))
    return verts, norms


def _torus(inner, outer, sides, rings, wire, gl):
    inner, outer, sides, rings = _f(inner), _f(outer), int(sides), int(rings)
    if sides < 2 or rings < 2:
        return
    verts, norms = _torus_arrays(inner, outer, sides, rings)
    if wire:
        ring_loops = [[j * sides + i for i in range(sides)] for j in range(rings)]
        side_loops = [[j * sides + i for j in range(rings)] for i in range(sides)]
        _draw(gl, gl.GL_LINE_LOOP, ring_loops, verts, norms)
        _draw(gl, gl.GL_LINE_LOOP, side_loops, verts, norms)
        return
    strips = []
    for i in range(sides):
        step = 1 if i != sides - 1 else -i
        strip = []
        for j in list(range(rings)) + [0]:
            o = j * sides + i
            strip += [o, o + step]
        strips.append(strip)
    _draw(gl, gl.GL_TRIANGLE_STRIP, strips, verts, norms)


def solid_torus(inner_radius, outer_radius, sides, rings, *, gl):
    """glutSolidTorus(inner_radius, outer_radius, sides, rings): around z, in the xy plane."""
    _torus(inner_radius, outer_radius, sides, rings, False, gl)


def wire_torus(inner_radius, outer_radius, sides, rings, *, gl):
    """glutWireTorus(inner_radius, outer_radius, sides, rings)."""
    _torus(inner_radius, outer_radius, sides, rings, True, gl)


# ---------------------------------------------------------------------------------------
# the teapot
# ---------------------------------------------------------------------------------------

# freeglut's teapot is 10 of the 32 Newell patches of speculum/data/newell-teapot-bezier.txt
# (1-based patch numbers): rim, upper body, lower body, lid top, lid bottom, bottom --
# each then repeated in the four quadrants -- and the two handle and two spout patches,
# mirrored in z.  freeglut lists the same control points (identical as floats) except
# that its lid-top patch has the 2nd and 3rd corner points nudged 0.002 off the axis:
# those are the file's spare vertices 205 and 206, which no Newell patch uses.
TEAPOT_PATCHES = (1, 5, 9, 21, 25, 32, 13, 15, 17, 19)
_LID_TOP, _LID_NUDGE = 3, {1: 205, 2: 206}
_TEAPOT_FILE = "newell-teapot-bezier.txt"


@functools.lru_cache(maxsize=None)
def teapot_control_points():
    """freeglut's 10 input patches as a (10, 16, 3) float32 array (x, y, z; z up)."""
    lines = [ln.strip() for ln in
             (resources.files("speculum") / "data" / _TEAPOT_FILE).read_text().splitlines()
             if ln.strip()]
    npatch = int(lines[0])
    patches = [[int(k) - 1 for k in ln.split(",")] for ln in lines[1:1 + npatch]]
    nvert = int(lines[1 + npatch])
    verts = [[float(c) for c in ln.split(",")] for ln in lines[2 + npatch:2 + npatch + nvert]]
    if npatch != 32 or len(verts) != nvert or any(len(p) != 16 for p in patches):
        raise ValueError(f"{_TEAPOT_FILE}: not the 32-patch Newell teapot")
    out = []
    for k, number in enumerate(TEAPOT_PATCHES):
        idx = list(patches[number - 1])
        if k == _LID_TOP:
            for pos, vnum in _LID_NUDGE.items():
                idx[pos] = vnum - 1
        out.append([verts[i] for i in idx])
    return np.array(out, np.float32)


_SOLID_SUBDIV, _WIRE_SUBDIV = 8, 10
_TEAPOT_Z_OFFSET = 1.575
_f32 = np.float32


def _bernstein_tables(n):
    """Cubic Bernstein weights and their derivatives at n even steps, in GLfloat arithmetic."""
    b0 = np.zeros((n, 4), _f32)
    b1 = np.zeros((n, 4), _f32)
    for s in range(n):
        x = _f(s / _f(n - 1.0))
        ix = _f(1.0 - x)
        t = _f(ix * ix)
        b0[s, 0], b1[s, 0] = _f(ix * t), _f(-3 * t)
        b0[s, 1], b1[s, 1] = _f(_f(3 * x) * t), _f(_f(3 * t) - _f(_f(6 * x) * ix))
        t = _f(x * x)
        b0[s, 2], b1[s, 2] = _f(_f(3 * t) * ix), _f(_f(_f(6 * x) * ix) - _f(3 * t))
        b0[s, 3], b1[s, 3] = _f(x * t), _f(3 * t)
    return b0, b1


def _eval_patch(cp, b0, b1):
    """Points (n, n, 3), u rows by v columns, and unnormalised tangents, in float32."""
    n = b0.shape[0]
    pts = np.zeros((n, n, 3), _f32)
    tu = np.zeros((n, n, 3), _f32)
    tv = np.zeros((n, n, 3), _f32)
    for i in range(4):
        row0 = np.zeros((n, 3), _f32)
        row1 = np.zeros((n, 3), _f32)
        for j in range(4):
            row0 = row0 + b0[:, j:j + 1] * cp[i, j]
            row1 = row1 + b1[:, j:j + 1] * cp[i, j]
        wu0 = b0[:, i][:, None, None]
        wu1 = b1[:, i][:, None, None]
        pts = pts + wu0 * row0[None, :, :]
        tu = tu + wu0 * row1[None, :, :]
        tv = tv + wu1 * row0[None, :, :]
    return pts, tu, tv


def _patch_normals(t1, t2):
    with np.errstate(invalid="ignore", divide="ignore"):
        nx = t1[..., 1] * t2[..., 2] - t1[..., 2] * t2[..., 1]
        ny = t1[..., 2] * t2[..., 0] - t1[..., 0] * t2[..., 2]
        nz = t1[..., 0] * t2[..., 1] - t1[..., 1] * t2[..., 0]
        sq = nx * nx + ny * ny + nz * nz
        ln = np.sqrt(sq.astype(np.float64)).astype(_f32)
        return np.stack([nx / ln, ny / ln, nz / ln], axis=-1)


def _replicate(a, flag):
    """The patch (n, n, 3) and its copies: 3 rotations about y (flag 4) or a z mirror (flag 2)."""
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    if flag == 4:
        return [a, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)]
    return [a, np.stack([x, y, -z], -1)[::-1]]


_teapot_normals = {}


def _teapot_arrays(scale, wire):
    """(verts, norms, texcs) as float32 arrays over all 32 patches, freeglut's order."""
    n = _WIRE_SUBDIV if wire else _SOLID_SUBDIV
    b0, b1 = _bernstein_tables(n)
    cpd = teapot_control_points()
    s = _f32(scale)
    two = _f32(2.0)
    cps = np.stack([cpd[..., 0] * s / two,
                    (cpd[..., 2] - _f32(_TEAPOT_Z_OFFSET)) * s / two,
                    -cpd[..., 1] * s / two], axis=-1)
    verts, norms = [], []
    for p in range(len(TEAPOT_PATCHES)):
        cp = cps[p].reshape(4, 4, 3)
        pts, tu, tv = _eval_patch(cp, b0, b1)
        nrm = _patch_normals(tu, tv)
        if p in (3, 5):   # the lid's top and the bottom's centre: degenerate rows
            nrm[0] = (0.0, 1.0 if p == 3 else -1.0, 0.0)
        flag = 4 if p < 6 else 2
        verts += _replicate(pts, flag)
        norms += _replicate(nrm, flag)
    verts = np.concatenate([v.reshape(-1, 3) for v in verts])
    norms = np.concatenate([m.reshape(-1, 3) for m in norms])
    key = "wire" if wire else "solid"
    if key not in _teapot_normals:
        _teapot_normals[key] = norms
    norms = _teapot_normals[key]
    texcs = None
    if not wire:
        g = np.array([_f(r / _f(n - 1.0)) for r in range(n)], _f32)
        uv = np.stack(np.broadcast_arrays(g[:, None], g[None, :]), -1).reshape(-1, 2)
        texcs = np.tile(uv, (len(verts) // (n * n), 1))
    return verts, norms, texcs


def _teapot(size, wire, gl):
    scale = _f(size)
    verts, norms, texcs = _teapot_arrays(scale, wire)
    verts, norms = verts.tolist(), norms.tolist()
    n = _WIRE_SUBDIV if wire else _SOLID_SUBDIV
    npatch = len(verts) // (n * n)
    if wire:
        parts = []
        for p in range(npatch):
            base = n * n * p
            parts += [[base + r * n + c for r in range(n)] for c in range(n)]
        for p in range(npatch):
            base = n * n * p
            parts += [[base + r * n + c for c in range(n)] for r in range(n)]
        _draw(gl, gl.GL_LINE_STRIP, parts, verts, norms)
        return
    tri = []
    for p in range(npatch):
        base = n * n * p
        for r in range(n - 1):
            for c in range(n - 1):
                a = base + r * n + c
                b = a + n
                tri += [a, b, b + 1, a, b + 1, a + 1]
    _draw(gl, gl.GL_TRIANGLES, [tri], verts, norms, texcs.tolist())


def solid_teapot(size, *, gl):
    """glutSolidTeapot(size): freeglut's teapot, with texture coordinates per patch."""
    _teapot(size, False, gl)


def wire_teapot(size, *, gl):
    """glutWireTeapot(size)."""
    _teapot(size, True, gl)
