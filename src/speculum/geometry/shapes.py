"""Procedural shapes: sphere, torus, cube, cylinder, cone, plane and the Utah teapot.

Every function returns a :class:`speculum.geometry.mesh.Mesh` with all four arrays filled:

    positions: (V, 3) float64   object-space vertex positions
    faces:     (F, 3) int32     triangles, counter-clockwise seen from *outside*: the
                                right-hand cross product (p1 - p0) x (p2 - p0) points
                                outward and agrees with the vertex normals
    normals:   (V, 3) float64   unit outward normals, computed analytically from the
                                surface (never averaged from the faces)
    uvs:       (V, 2) float64   texture coordinates, u right and v up (OpenGL/OBJ), laid
                                out so that a texture reads the right way round (not
                                mirrored) seen from outside: dP/du x dP/dv points outward

Axes: y is up; the round shapes (sphere, torus, cylinder, cone) turn about the y axis.
Their angular coordinate u starts at -z (the back, so the seam is away from a default
camera on +z looking down -z), passes -x at u = 1/4, +z (the front) at u = 1/2 and +x at
u = 3/4: counter-clockwise about +y seen from above.  The seam column (u = 0 and u = 1)
is duplicated so that uvs are continuous across it; hard edges (cube edges, cap rims)
are made of separate vertices so each side keeps its own normal.

Parametric surfaces are tessellated as vertex grids stored row-major with the row
index along v and the column index along u; each grid cell (i, j) is split into the
triangles (a, b, c) and (a, c, d) with a = (i, j), b = (i, j+1), c = (i+1, j+1),
d = (i+1, j), which is counter-clockwise in the (u, v) plane and hence, because
dP/du x dP/dv points outward, counter-clockwise seen from outside.

Arguments are validated: counts must be integers within their documented minimum,
lengths finite and positive; a bad one raises ``ValueError`` naming the argument.
"""
import functools
import operator
from importlib.resources import files

import numpy as np

from .mesh import Mesh

__all__ = ["sphere", "torus", "cube", "cylinder", "cone", "plane", "teapot"]

_TWO_PI = 2.0 * np.pi


# ---------------------------------------------------------------------- validation
def _count(name, value, minimum):
    """``value`` as an int >= ``minimum``; ValueError naming ``name`` otherwise.

    Floats (even integral ones) and bools are refused: a count of 7.5 or True is far
    more likely a mistake than an intention.
    """
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    try:
        n = operator.index(value)
    except TypeError:
        raise ValueError(f"{name} must be an integer, got {value!r}") from None
    if n < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {n}")
    return n


def _length(name, value):
    """``value`` as a finite float > 0; ValueError naming ``name`` otherwise."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not np.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0, got {x}")
    return x


def _point(name, value):
    """``value`` as a finite (3,) float64 array; ValueError naming ``name`` otherwise."""
    try:
        p = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be 3 numbers, got {value!r}") from None
    if p.shape != (3,):
        raise ValueError(f"{name} must be 3 numbers (x, y, z), got shape {p.shape}")
    if not np.isfinite(p).all():
        raise ValueError(f"{name} must be finite, got {p.tolist()}")
    return p


# ---------------------------------------------------------------------- helpers
def _grid_faces(rows, cols, offset=0):
    """Triangles of a (rows + 1) x (cols + 1) vertex grid: (2 * rows * cols, 3) int64.

    The grid is stored row-major (vertex (i, j) has index ``offset + i * (cols + 1) + j``)
    with i along v and j along u; see the module docstring for the split of a cell.
    """
    i, j = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = offset + i * (cols + 1) + j
    b, c, d = a + 1, a + cols + 2, a + cols + 1
    quads = np.stack([a, b, c, d], axis=-1).reshape(-1, 4)
    return np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])


def _ring(u):
    """Unit radial directions d(u) in the xz plane for the fractions ``u``: (N, 3).

    d(0) = -z, d(1/4) = -x, d(1/2) = +z, d(3/4) = +x (counter-clockwise about +y seen
    from above).  Its u-derivative crossed with +y is a positive multiple of d, which makes
    the round shapes' (u, v) grids face outward.
    """
    a = _TWO_PI * np.asarray(u, dtype=np.float64)
    return np.stack([-np.sin(a), np.zeros_like(a), -np.cos(a)], axis=-1)


def _disc(radius, y, slices, up):
    """A flat cap of ``slices`` triangles at height ``y`` facing +y (``up``) or -y.

    Returns (positions (slices + 1, 3), faces (slices, 3) local indices, normals, uvs).
    Vertex 0 is the centre, 1..slices the rim (at the same angles as the side's columns,
    so the rim meets the side exactly).  The uvs map the disc's bounding square onto
    [0, 1]^2, u along +x, and v along -z on a top cap (upright seen from above, as on
    :func:`plane`) or +z on a bottom cap (upright seen from below, not mirrored).
    """
    d = _ring(np.arange(slices) / slices)
    pos = np.concatenate([[[0.0, y, 0.0]], radius * d + [0.0, y, 0.0]])
    normals = np.tile([0.0, 1.0 if up else -1.0, 0.0], (slices + 1, 1))
    sign = -1.0 if up else 1.0
    uvs = np.stack([0.5 + 0.5 * pos[:, 0] / radius, 0.5 + sign * 0.5 * pos[:, 2] / radius], -1)
    rim = 1 + np.arange(slices)
    nxt = 1 + (np.arange(slices) + 1) % slices
    centre = np.zeros(slices, dtype=np.int64)
    # the rim runs counter-clockwise seen from above, so (centre, j, j+1) faces +y
    faces = np.stack([centre, rim, nxt] if up else [centre, nxt, rim], axis=-1)
    return pos, faces, normals, uvs


def _assemble(parts):
    """Concatenate (positions, faces, normals, uvs) parts into one Mesh, offsetting faces."""
    offsets = np.cumsum([0] + [len(p[0]) for p in parts[:-1]])
    return Mesh(np.concatenate([p[0] for p in parts]),
                np.concatenate([p[1] + o for p, o in zip(parts, offsets)]),
                np.concatenate([p[2] for p in parts]),
                np.concatenate([p[3] for p in parts]))


# ---------------------------------------------------------------------- shapes
def sphere(radius=1.0, stacks=32, slices=32, center=(0.0, 0.0, 0.0)):
    """A UV sphere with its poles on the y axis.

    Parameters
    ----------
    radius : float > 0
    stacks : int >= 2
        Bands of latitude between the south pole (y = -radius) and the north pole.
    slices : int >= 3
        Segments of longitude around the y axis.
    center : 3 floats
        Where the centre goes.

    Layout: the ``stacks - 1`` interior rings (south to north) of ``slices + 1``
    vertices each (the seam column duplicated) come first, then ``slices`` south-pole
    vertices, then ``slices`` north-pole vertices.  Each pole is one point repeated once
    per slice, with u at the middle of its slice, so that every pole triangle gets a
    sensible u instead of a shared vertex's arbitrary one; the pole caps are fans of
    one triangle per slice (no zero-area triangles anywhere).

    Counts: V = (stacks - 1) * (slices + 1) + 2 * slices, F = 2 * slices * (stacks - 1).
    uvs: u = longitude fraction (see the module docstring for where u = 0 is),
    v = 0 at the south pole to 1 at the north pole (v = latitude angle / pi).
    Normals: the exact (position - center) / radius.
    """
    radius = _length("radius", radius)
    stacks = _count("stacks", stacks, 2)
    slices = _count("slices", slices, 3)
    center = _point("center", center)

    # polar angle from the south pole, interior rings only
    v = np.arange(1, stacks) / stacks
    theta = np.pi * v
    u = np.arange(slices + 1) / slices
    d = _ring(u)                                                   # (slices+1, 3)
    ring_n = (np.sin(theta)[:, None, None] * d[None, :, :]
              + np.array([0.0, 1.0, 0.0]) * -np.cos(theta)[:, None, None])
    ring_n = ring_n.reshape(-1, 3)
    uu, vv = np.meshgrid(u, v)
    ring_uv = np.stack([uu.ravel(), vv.ravel()], axis=-1)

    pole_u = (np.arange(slices) + 0.5) / slices
    south_n = np.tile([0.0, -1.0, 0.0], (slices, 1))
    north_n = np.tile([0.0, 1.0, 0.0], (slices, 1))
    normals = np.concatenate([ring_n, south_n, north_n])
    uvs = np.concatenate([ring_uv,
                          np.stack([pole_u, np.zeros(slices)], -1),
                          np.stack([pole_u, np.ones(slices)], -1)])

    n_ring = (stacks - 1) * (slices + 1)
    j = np.arange(slices)
    south = n_ring + j
    north = n_ring + slices + j
    first, last = j, (stacks - 2) * (slices + 1) + j   # first and last ring, column j
    faces = np.concatenate([
        _grid_faces(stacks - 2, slices),                          # bands between rings
        np.stack([south, first + 1, first], -1),                 # south fan
        np.stack([last, last + 1, north], -1),                   # north fan
    ])
    # Unit normals times the radius give the positions exactly on the sphere.
    return Mesh(radius * normals + center, faces, normals, uvs)


def torus(major_radius=1.0, minor_radius=0.25, rings=48, sides=24):
    """A ring torus around the y axis, lying in the xz plane, centred at the origin.

    Parameters
    ----------
    major_radius : float > 0
        Distance from the y axis to the centre circle of the tube (R).
    minor_radius : float, 0 < minor_radius < major_radius
        Radius of the tube (r).  r >= R (horn and spindle tori) is refused: the surface
        would pass through the axis or intersect itself.
    rings : int >= 3
        Segments around the y axis (along u).
    sides : int >= 3
        Segments around the tube (along v).

    A point is P(u, v) = (R + r cos b) d(u) + r sin b y, b = 2 pi v, with d(u) the
    radial direction of the module docstring: v = 0 is the outer equator, v = 1/4 the
    top, v = 1/2 the inner equator.  Both seams are duplicated.
    Counts: V = (rings + 1) * (sides + 1), F = 2 * rings * sides.
    Normals: the exact cos(b) d(u) + sin(b) y.
    """
    R = _length("major_radius", major_radius)
    r = _length("minor_radius", minor_radius)
    if r >= R:
        raise ValueError(f"minor_radius must be < major_radius ({R}), got {r}")
    rings = _count("rings", rings, 3)
    sides = _count("sides", sides, 3)

    u = np.arange(rings + 1) / rings
    v = np.arange(sides + 1) / sides
    b = _TWO_PI * v
    d = _ring(u)[None, :, :]                                      # (1, rings+1, 3)
    cb, sb = np.cos(b)[:, None, None], np.sin(b)[:, None, None]  # (sides+1, 1, 1)
    up = np.array([0.0, 1.0, 0.0])
    normals = (cb * d + sb * up).reshape(-1, 3)
    positions = ((R + r * cb) * d + r * sb * up).reshape(-1, 3)
    uu, vv = np.meshgrid(u, v)
    uvs = np.stack([uu.ravel(), vv.ravel()], axis=-1)
    return Mesh(positions, _grid_faces(sides, rings), normals, uvs)


# (normal, u axis, v axis) per cube face, u x v = normal so each face's texture reads
# the right way round seen from outside; side faces have v up (+y), the top has v
# towards -z (like plane()), the bottom v towards +z.
_CUBE_FACES = np.array([
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]],     # +x
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],     # -x
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]],     # +y
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]],     # -y
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],      # +z
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],    # -z
], dtype=np.float64)


def cube(size=1.0, center=(0.0, 0.0, 0.0)):
    """An axis-aligned cube with edge length ``size``.

    Parameters
    ----------
    size : float > 0
        Edge length; the cube spans center +- size / 2 on every axis.
    center : 3 floats

    Hard edges: 24 vertices, 4 per face in the order +x, -x, +y, -y, +z, -z, each
    carrying its face's normal; 12 triangles, 2 per face in the same order.
    uvs: (0, 0), (1, 0), (1, 1), (0, 1) at a face's corners, upright and unmirrored seen
    from outside: v up (+y) on the four sides, v towards -z on the top, +z on the bottom.
    """
    size = _length("size", size)
    center = _point("center", center)
    corner_uv = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    n, du, dv = (_CUBE_FACES[:, k][:, None, :] for k in range(3))   # (6, 1, 3) each
    s = 2.0 * corner_uv - 1.0                                         # corners in [-1, 1]
    positions = 0.5 * size * (n + s[None, :, :1] * du + s[None, :, 1:] * dv) + center
    normals = np.broadcast_to(n, (6, 4, 3))
    uvs = np.broadcast_to(corner_uv, (6, 4, 2))
    quads = np.arange(24).reshape(6, 4)
    faces = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    faces = faces.reshape(2, 6, 3).transpose(1, 0, 2).reshape(12, 3)  # both halves of a face together
    return Mesh(positions.reshape(24, 3), faces, normals.reshape(24, 3), uvs.reshape(24, 2))


def cylinder(radius=1.0, height=2.0, slices=32, stacks=1, caps=True):
    """A cylinder with its axis along y, centred at the origin (y from -height/2 to +height/2).

    Parameters
    ----------
    radius, height : float > 0
    slices : int >= 3
        Segments around the axis.
    stacks : int >= 1
        Rows of quads along the axis.
    caps : bool
        Close both ends with flat discs.

    Side: (stacks + 1) x (slices + 1) vertices (seam duplicated) with the smooth radial
    normals d(u); uvs u = angle fraction, v = 0 at the bottom to 1 at the top.
    Caps (if ``caps``): bottom then top, each a centre vertex plus ``slices`` rim
    vertices of their own with normal -y / +y (a hard edge at the rim) and a fan of
    ``slices`` triangles; cap uvs map the disc onto [0, 1]^2 (see ``_disc``).
    Counts: V = (stacks + 1) * (slices + 1) [+ 2 * (slices + 1)],
    F = 2 * slices * stacks [+ 2 * slices].
    """
    radius = _length("radius", radius)
    height = _length("height", height)
    slices = _count("slices", slices, 3)
    stacks = _count("stacks", stacks, 1)

    u = np.arange(slices + 1) / slices
    v = np.arange(stacks + 1) / stacks
    d = _ring(u)
    y = height * (v - 0.5)
    positions = (radius * d[None, :, :] + y[:, None, None] * np.array([0.0, 1.0, 0.0])).reshape(-1, 3)
    normals = np.broadcast_to(d, (stacks + 1, slices + 1, 3)).reshape(-1, 3)
    uu, vv = np.meshgrid(u, v)
    parts = [(positions, _grid_faces(stacks, slices), normals,
              np.stack([uu.ravel(), vv.ravel()], -1))]
    if caps:
        parts.append(_disc(radius, -0.5 * height, slices, up=False))
        parts.append(_disc(radius, 0.5 * height, slices, up=True))
    return _assemble(parts)


def cone(radius=1.0, height=2.0, slices=32, stacks=1, cap=True):
    """A cone with its axis along y: base circle at y = -height/2, apex at y = +height/2.

    Parameters
    ----------
    radius : float > 0
        Base radius.
    height : float > 0
    slices : int >= 3
        Segments around the axis.
    stacks : int >= 1
        Rows along the side (the last row is the ring of apex triangles).
    cap : bool
        Close the base with a flat disc.

    Side: ``stacks`` rings (from the base up to t = (stacks - 1) / stacks of the way to
    the apex) of ``slices + 1`` vertices (seam duplicated), then ``slices`` apex
    vertices: the apex is one point repeated per slice, each copy with the cone normal
    of its slice's middle angle and u at the slice's middle, because the apex has no
    single normal and one shared vertex would shade every apex triangle alike.
    Side normals are the true (tilted) cone normals normalize(height * d + radius * y);
    uvs u = angle fraction, v = 0 at the base to 1 at the apex.
    Base cap (if ``cap``): centre + ``slices`` rim vertices of its own, normal -y, a fan
    of ``slices`` triangles, uvs mapping the disc onto [0, 1]^2 (see ``_disc``).
    Counts: V = stacks * (slices + 1) + slices [+ slices + 1],
    F = slices * (2 * stacks - 1) [+ slices].
    """
    radius = _length("radius", radius)
    height = _length("height", height)
    slices = _count("slices", slices, 3)
    stacks = _count("stacks", stacks, 1)

    up = np.array([0.0, 1.0, 0.0])
    # The side line runs from (radius, -h/2) to (0, h/2) in (radial, y); its outward
    # perpendicular is (h, radius).
    slant = np.hypot(height, radius)
    cone_n = lambda d: (height * d + radius * up) / slant

    u = np.arange(slices + 1) / slices
    t = np.arange(stacks) / stacks                           # fraction of the way to the apex
    d = _ring(u)
    ring_pos = ((radius * (1.0 - t))[:, None, None] * d[None, :, :]
                + (height * (t - 0.5))[:, None, None] * up).reshape(-1, 3)
    ring_n = np.broadcast_to(cone_n(d), (stacks, slices + 1, 3)).reshape(-1, 3)
    uu, vv = np.meshgrid(u, t)
    ring_uv = np.stack([uu.ravel(), vv.ravel()], -1)

    apex_u = (np.arange(slices) + 0.5) / slices
    apex_pos = np.tile(0.5 * height * up, (slices, 1))
    apex_n = cone_n(_ring(apex_u))
    apex_uv = np.stack([apex_u, np.ones(slices)], -1)

    j = np.arange(slices)
    top = (stacks - 1) * (slices + 1) + j                    # last ring, column j
    apex = stacks * (slices + 1) + j
    faces = np.concatenate([_grid_faces(stacks - 1, slices),
                            np.stack([top, top + 1, apex], -1)])
    parts = [(np.concatenate([ring_pos, apex_pos]), faces,
              np.concatenate([ring_n, apex_n]), np.concatenate([ring_uv, apex_uv]))]
    if cap:
        parts.append(_disc(radius, -0.5 * height, slices, up=False))
    return _assemble(parts)


def plane(width=2.0, depth=2.0, subdivisions=1):
    """A flat rectangle in the y = 0 plane, centred at the origin, facing +y.

    Parameters
    ----------
    width : float > 0
        Extent along x.
    depth : float > 0
        Extent along z.
    subdivisions : int >= 1, or (nx, nz) ints >= 1
        Cells along x and along z.

    Counts: V = (nx + 1) * (nz + 1), F = 2 * nx * nz.  Vertices are row-major with
    rows from z = +depth/2 to z = -depth/2 and columns from x = -width/2 to +width/2.
    uvs: u = 0..1 along +x, v = 0..1 along -z, so that seen from above with -z away
    from the viewer the texture is upright.  All normals are +y.
    """
    width = _length("width", width)
    depth = _length("depth", depth)
    if np.ndim(subdivisions) != 0 or isinstance(subdivisions, (tuple, list)):
        if len(subdivisions) != 2:
            raise ValueError(f"subdivisions must be an int or (nx, nz), got {subdivisions!r}")
        nx = _count("subdivisions[0] (nx)", subdivisions[0], 1)
        nz = _count("subdivisions[1] (nz)", subdivisions[1], 1)
    else:
        nx = nz = _count("subdivisions", subdivisions, 1)

    u = np.arange(nx + 1) / nx
    v = np.arange(nz + 1) / nz
    uu, vv = np.meshgrid(u, v)
    positions = np.stack([width * (uu - 0.5), np.zeros_like(uu), depth * (0.5 - vv)], -1)
    normals = np.tile([0.0, 1.0, 0.0], ((nx + 1) * (nz + 1), 1))
    return Mesh(positions.reshape(-1, 3), _grid_faces(nz, nx), normals,
                np.stack([uu.ravel(), vv.ravel()], -1))


# ---------------------------------------------------------------------- teapot
_TEAPOT_DATA = "newell-teapot-bezier.txt"
# data (x, y, z) with z up -> ours (x, z, -y) with y up: a rotation of -90 degrees about
# x (determinant +1), so handedness and the faces' winding are kept.
_Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0],
                          [0.0, 0.0, 1.0],
                          [0.0, -1.0, 0.0]])


def _bernstein(t):
    """Cubic Bernstein basis and its derivative at the parameters ``t``: two (N, 4) arrays."""
    t = np.asarray(t, dtype=np.float64)[..., None]
    s = 1.0 - t
    b = np.concatenate([s ** 3, 3.0 * t * s * s, 3.0 * t * t * s, t ** 3], axis=-1)
    db = np.concatenate([-3.0 * s * s, 3.0 * s * s - 6.0 * t * s,
                         6.0 * t * s - 3.0 * t * t, 3.0 * t * t], axis=-1)
    return b, db


def _eval_grid(grid, n):
    """Evaluate bicubic patches on an (n + 1) x (n + 1) parameter grid.

    grid: (P, 4, 4, 3) control points, [patch, row (along v), column (along u)].
    Returns P(u, v), dP/du, dP/dv, each (P, n + 1, n + 1, 3) indexed [patch, v, u].
    """
    b, db = _bernstein(np.arange(n + 1) / n)
    pos = np.einsum("vi,uj,pijc->pvuc", b, b, grid)
    du = np.einsum("vi,uj,pijc->pvuc", b, db, grid)
    dv = np.einsum("vi,uj,pijc->pvuc", db, b, grid)
    # An edge whose four control points coincide is that one point, but the weights
    # sum to 1 only up to rounding, so its vertices would scatter by ~1e-16 and the
    # triangles against it would get tiny random normals instead of exactly zero area.
    # Snap such edges (rows v = 0, 1 and columns u = 0, 1) onto the point.
    for ctrl, sel in ((grid[:, 0], np.s_[:, 0]), (grid[:, 3], np.s_[:, -1]),
                      (grid[:, :, 0], np.s_[:, :, 0]), (grid[:, :, 3], np.s_[:, :, -1])):
        flat = (ctrl == ctrl[:, :1]).all(axis=(1, 2))          # (P,) collapsed edges
        pos[sel][flat] = ctrl[flat, :1]                        # pos[sel] is a view
    return pos, du, dv


def _eval_points(grid, patch, u, v):
    """Evaluate patches at scattered points: patch (N,) indices, u, v (N,) parameters.

    Returns P, dP/du, dP/dv, each (N, 3).
    """
    bu, dbu = _bernstein(u)
    bv, dbv = _bernstein(v)
    g = grid[patch]
    return (np.einsum("ni,nj,nijc->nc", bv, bu, g),
            np.einsum("ni,nj,nijc->nc", bv, dbu, g),
            np.einsum("ni,nj,nijc->nc", dbv, bu, g))


def _read_teapot_data():
    """Newell's control points as read from the package data: (32, 4, 4, 3), data axes (z up).

    File format: the number of patches; one line of 16 comma-separated 1-based vertex
    indices per patch (4 rows of 4, row-major); the number of vertices; one "x, y, z"
    line per vertex.
    """
    lines = [ln.strip() for ln in
             (files("speculum") / "data" / _TEAPOT_DATA).read_text().splitlines() if ln.strip()]
    n_patches = int(lines[0])
    index = np.array([[int(s) for s in ln.split(",")] for ln in lines[1:1 + n_patches]]) - 1
    n_verts = int(lines[1 + n_patches])
    verts = np.array([[float(s) for s in ln.split(",")]
                      for ln in lines[2 + n_patches:2 + n_patches + n_verts]])
    if index.shape != (n_patches, 16) or verts.shape != (n_verts, 3) \
            or index.min() < 0 or index.max() >= n_verts:
        raise ValueError(f"{_TEAPOT_DATA}: malformed patch data")
    return verts[index].reshape(n_patches, 4, 4, 3)


def _patch_normal_scale(grid):
    """(P,) per patch: a squared length of dP/du x dP/dv below which the normal has vanished.

    The cross product scales as (patch extent)^2, so the threshold is (1e-9 extent^2)^2:
    a collapsed edge, whose derivative is rounding noise (~1e-16 relative), is caught
    whatever the units, and no genuine normal comes near it.
    """
    ext = np.ptp(grid.reshape(len(grid), -1, 3), axis=1).max(axis=1)
    return (1e-9 * ext * ext) ** 2


def _inward_patches(grid, n=12, samples=(0.3, 0.5, 0.7)):
    """(P,) bool: the patches whose dP/du x dP/dv points into the teapot.

    Ray parity: from sample points inside each patch, a ray along dP/du x dP/dv that
    crosses the (coarsely tessellated) teapot an odd number of times started inside,
    so that patch's normal points inward.  Crossings closer than a small distance are
    ignored: they are the sample's own patch, whose tessellation lies within the chord
    error of the true surface.  Each patch takes the majority of its samples' votes,
    so a ray slipping through a gap (the teapot is not watertight: the spout is open,
    the handle pokes into the body) cannot flip a patch on its own.
    """
    P = len(grid)
    pos, _, _ = _eval_grid(grid, n)
    pos = pos.reshape(P * (n + 1) ** 2, 3)
    faces = np.concatenate([_grid_faces(n, n, k * (n + 1) ** 2) for k in range(P)])
    p0, p1, p2 = pos[faces[:, 0]], pos[faces[:, 1]], pos[faces[:, 2]]
    e1, e2 = p1 - p0, p2 - p0
    keep = np.abs(np.cross(e1, e2)).sum(axis=1) > 0.0       # drop the zero-area ones
    p0, e1, e2 = p0[keep], e1[keep], e2[keep]
    extent = np.ptp(pos, axis=0).max()
    t_min = 2e-3 * extent       # above the chord error of an n = 12 tessellation

    su, sv = np.meshgrid(samples, samples)
    su, sv = su.ravel(), sv.ravel()
    inward = np.zeros(P, dtype=bool)
    for k in range(P):          # one patch's rays against all triangles at a time
        idx = np.full(su.size, k)
        o, du, dv = _eval_points(grid, idx, su, sv)
        d = np.cross(du, dv)
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        # Moller-Trumbore, rays (S, 1, 3) against triangles (1, T, 3)
        pvec = np.cross(d[:, None, :], e2[None])
        det = np.einsum("stc,tc->st", pvec, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            tvec = o[:, None, :] - p0[None]
            bu = np.einsum("stc,stc->st", tvec, pvec) * inv
            qvec = np.cross(tvec, e1[None])
            bv = np.einsum("sc,stc->st", d, qvec) * inv
            t = np.einsum("stc,tc->st", qvec, e2) * inv
        hit = (np.abs(det) > 1e-300) & (bu >= 0) & (bv >= 0) & (bu + bv <= 1) & (t > t_min)
        votes = hit.sum(axis=1) % 2 == 1
        inward[k] = votes.sum() * 2 > votes.size
    return inward


# The patches of the packaged data whose dP/du x dP/dv points inward: none, Newell's data
# is consistently ordered.  ``_inward_patches`` finds them by ray parity; a test checks this
# list against it, so that the check is not paid at every start (0.6 s of ray casting,
# a third of the demo's warm run).
_TEAPOT_INWARD = ()


@functools.lru_cache(maxsize=1)
def _teapot_patches():
    """The 32 control grids, y up, each ordered so that dP/du x dP/dv points outward.

    A patch in ``_TEAPOT_INWARD`` has its u direction reversed (columns reversed) rather
    than its triangles flipped, so that its uvs stay upright seen from outside.  Cached
    (read-only): the data is read once.
    """
    grid = _read_teapot_data() @ _Z_UP_TO_Y_UP.T
    flip = np.zeros(len(grid), dtype=bool)
    flip[list(_TEAPOT_INWARD)] = True
    grid[flip] = grid[flip][:, :, ::-1]
    grid.setflags(write=False)
    return grid


def teapot(size=1.0, subdivisions=8):
    """Newell's Utah teapot (with the bottom), tessellated from its 32 bicubic Bezier patches.

    Parameters
    ----------
    size : float > 0
        The largest half-extent of the result: the bounding box is centred at the origin
        and scaled uniformly so that its largest half-side (the spout-to-handle x
        direction) equals ``size``.
    subdivisions : int >= 1
        Each patch becomes a subdivisions x subdivisions grid of quads, two triangles each.

    Axes: y up (the data's z up is rotated to +y), spout towards +x, handle towards -x.
    Each patch is evaluated in Bernstein form on its own (subdivisions + 1)^2 vertex
    grid, so vertices along patch seams are duplicated.
    Counts: V = 32 * (subdivisions + 1)^2, F = 32 * subdivisions^2 * 2.  Eight patches
    (four at the knob top, four at the bottom centre) have a whole edge collapsed to one
    point, so the 8 * subdivisions triangles against those edges have zero area (at
    subdivisions = 1, four coarse spout triangles too): they are kept so that the counts
    stay regular.
    Normals: normalize(dP/du x dP/dv), outward.  Where the cross product vanishes (the
    collapsed edges), it is taken at a point 1e-5 inside the patch instead, which gives
    the limit normal there (+-y, to ~1e-5); none is zero or NaN.
    Use subdivisions >= 3 for the triangles to follow the surface everywhere: at 1 or 2
    a single quad spans a whole half-tube of the handle or spout, or the rim's curl, and
    some of those lie flat across it, edge-on to their vertex normals.
    uvs: the patch's own (u, v) in [0, 1]^2 (u along a patch row of the data).
    """
    size = _length("size", size)
    n = _count("subdivisions", subdivisions, 1)
    grid = _teapot_patches()
    P = len(grid)

    pos, du, dv = _eval_grid(grid, n)
    normals = np.cross(du, dv)
    length2 = np.einsum("pvuc,pvuc->pvu", normals, normals)
    bad = length2 <= _patch_normal_scale(grid)[:, None, None]
    if bad.any():
        # Step slightly towards the patch centre, off the collapsed edge: there the
        # cross product is ~1e-5 of its usual size, far above rounding noise, and its
        # direction is within ~1e-5 of the limit normal at the edge.
        k, iv, iu = np.nonzero(bad)
        shrink = lambda t: t + 2e-5 * (0.5 - t)
        _, du2, dv2 = _eval_points(grid, k, shrink(iu / n), shrink(iv / n))
        normals[k, iv, iu] = np.cross(du2, dv2)
        length2[k, iv, iu] = np.einsum("nc,nc->n", normals[k, iv, iu], normals[k, iv, iu])
        still = length2 <= _patch_normal_scale(grid)[:, None, None]
        if still.any():     # not reached with Newell's data: point away from the centre
            centre = 0.5 * (grid.reshape(-1, 3).min(0) + grid.reshape(-1, 3).max(0))
            normals[still] = pos[still] - centre
    normals = normals.reshape(-1, 3)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)

    pos = pos.reshape(-1, 3)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    pos = (pos - 0.5 * (lo + hi)) * (size / (0.5 * (hi - lo).max()))

    t = np.arange(n + 1) / n
    uu, vv = np.meshgrid(t, t)
    uvs = np.tile(np.stack([uu.ravel(), vv.ravel()], -1), (P, 1))
    faces = np.concatenate([_grid_faces(n, n, k * (n + 1) ** 2) for k in range(P)])
    return Mesh(pos, faces, normals, uvs)


# ---------------------------------------------------------------------- analytic shapes
class Sphere:
    """An exact sphere: the ray tracer intersects it analytically (a quadratic), the
    rasterizer draws its tessellation :meth:`mesh` (a UV sphere of ``stacks`` x
    ``slices``).  ``Scene.add(Sphere(...), material, transform)`` accepts it like a mesh;
    under a non-uniform scale it is traced exactly as the ellipsoid it becomes.

    uv (for textures) are those of :func:`sphere`: u the longitude fraction from -z,
    v = polar angle / pi from the south pole.
    """

    def __init__(self, center=(0.0, 0.0, 0.0), radius=1.0, stacks=48, slices=64):
        self.center = _point("center", center)
        self.radius = _length("radius", radius)
        self.stacks = _count("stacks", stacks, 2)
        self.slices = _count("slices", slices, 3)

    def mesh(self):
        """The tessellation the rasterizer draws (:func:`sphere` at ``center``)."""
        return sphere(self.radius, self.stacks, self.slices, self.center)

    def __repr__(self):
        return f"Sphere(center={self.center.tolist()}, radius={self.radius:g})"


class Plane:
    """An exact, infinite plane through ``point`` with unit ``normal`` (the front side):
    the ray tracer intersects it analytically, the rasterizer draws :meth:`mesh`, a
    ``size`` x ``size`` square of ``subdivisions``^2 cells centred at ``point``.

    Its tangent frame is the rotation taking +y to ``normal`` by the smallest angle applied
    to :func:`plane`'s: u runs along ``frame()[0]`` and v along ``frame()[2]`` (for the
    normal +y: +x and -z), one texture repeat per ``size``, u = v = 0.5 at ``point``, so
    the traced plane and the drawn square have the same uvs where they overlap.
    """

    def __init__(self, point=(0.0, 0.0, 0.0), normal=(0.0, 1.0, 0.0), size=20.0, subdivisions=16):
        self.point = _point("point", point)
        n = _point("normal", normal)
        nn = float(np.linalg.norm(n))
        if nn == 0.0:
            raise ValueError("normal must be non-zero")
        self.normal = n / nn
        self.size = _length("size", size)
        self.subdivisions = _count("subdivisions", subdivisions, 1)

    def rotation(self):
        """The 3x3 rotation taking +y to ``normal`` by the smallest angle (Rodrigues)."""
        y = np.array([0.0, 1.0, 0.0])
        n = self.normal
        c = float(y @ n)
        if c > 1.0 - 1e-12:
            return np.eye(3)
        if c < -1.0 + 1e-12:              # half turn about x
            return np.diag([1.0, -1.0, -1.0])
        k = np.cross(y, n)
        K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
        return np.eye(3) + K + K @ K / (1.0 + c)

    def frame(self):
        """(u axis, normal, v axis): unit vectors, the images of +x, +y and -z."""
        R = self.rotation()
        return R[:, 0].copy(), R[:, 1].copy(), -R[:, 2]

    def mesh(self):
        """The square the rasterizer draws."""
        m = plane(self.size, self.size, self.subdivisions)
        R = self.rotation()
        return Mesh(m.positions @ R.T + self.point, m.faces, m.normals @ R.T, m.uvs)

    def __repr__(self):
        return f"Plane(point={self.point.tolist()}, normal={self.normal.tolist()})"


__all__ += ["Sphere", "Plane"]
