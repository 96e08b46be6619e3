"""Analytic primitives, traced exactly: spheres (a quadratic) and infinite planes (a
linear equation), in their object space, under any affine transform.

A ray (o, d) in eye space becomes (A o + b, A d) in object space (A, b: object_from_eye;
d is not renormalised, so the ray parameter t is the same in both spaces), is intersected
with the shape there, and the object-space normal n_obj goes back by the inverse
transpose, n_eye ~ A^T n_obj (a sphere under a non-uniform scale is traced as the exact
ellipsoid).

Packed rows (A, ANALYTIC_SIZE) float64, one per analytic scene object (see
:func:`pack_analytic`): AN_KIND (sphere or plane), AN_OBJECT (the object's index, which
selects its material), AN_FACE (the global face id the ids buffer reports for it: the
first face of its tessellation), AN_OFE (object_from_eye, 3 x 4), AN_EFO
(eye_from_object, 3 x 3), then the shape in object space: a sphere's centre and radius,
a plane's point, size (one uv repeat), normal and u, v axes (``shapes.Plane.frame``).
"""
import math

import numpy as np

from ..core.jit import kernel, parallel_kernel, prange
from ..geometry.shapes import Plane, Sphere

AN_KIND = 0        # 1: KIND_SPHERE or KIND_PLANE
AN_OBJECT = 1      # 1: index of the object in scene.objects (its material row)
AN_FACE = 2        # 1: global face id reported for it (its tessellation's first face)
AN_OFE = 3         # 12: object_from_eye, 3 x 4 row-major
AN_EFO = 15        # 9: eye_from_object 3 x 3 (tangents back to eye space)
AN_CENTER = 24     # 3: sphere centre / plane point (object space)
AN_RADIUS = 27     # 1: sphere radius / plane size (one uv repeat)
AN_NORMAL = 28     # 3: plane normal (object space)
AN_UAXIS = 31      # 3: plane u axis
AN_VAXIS = 34      # 3: plane v axis
ANALYTIC_SIZE = 37
KIND_SPHERE = 0
KIND_PLANE = 1


def pack_analytic(scene, eye_from_world, face_offsets):
    """(A, ANALYTIC_SIZE) rows for the scene's analytic objects (at least one row; the
    count is returned separately) and the list of their object indices."""
    rows, objs = [], []
    for k, obj in enumerate(scene.objects):
        shape = getattr(obj, "analytic", None)
        if shape is None:
            continue
        eye_from_object = eye_from_world @ obj.transform
        ofe = np.linalg.inv(eye_from_object)
        row = np.zeros(ANALYTIC_SIZE)
        row[AN_OBJECT] = k
        row[AN_FACE] = face_offsets[k]
        row[AN_OFE:AN_OFE + 12] = ofe[:3, :4].reshape(-1)
        row[AN_EFO:AN_EFO + 9] = eye_from_object[:3, :3].reshape(-1)
        if isinstance(shape, Sphere):
            row[AN_KIND] = KIND_SPHERE
            row[AN_CENTER:AN_CENTER + 3] = shape.center
            row[AN_RADIUS] = shape.radius
        elif isinstance(shape, Plane):
            row[AN_KIND] = KIND_PLANE
            row[AN_CENTER:AN_CENTER + 3] = shape.point
            row[AN_RADIUS] = shape.size
            u, n, v = shape.frame()
            row[AN_NORMAL:AN_NORMAL + 3] = n
            row[AN_UAXIS:AN_UAXIS + 3] = u
            row[AN_VAXIS:AN_VAXIS + 3] = v
        else:  # pragma: no cover - Scene.add only stores these two
            raise TypeError(f"unknown analytic shape {shape!r}")
        rows.append(row)
        objs.append(k)
    out = np.zeros((max(1, len(rows)), ANALYTIC_SIZE))
    if rows:
        out[:len(rows)] = rows
    return out, objs


@kernel
def _to_object(a, ox, oy, oz, dx, dy, dz):
    m = AN_OFE
    qx = a[m + 0] * ox + a[m + 1] * oy + a[m + 2] * oz + a[m + 3]
    qy = a[m + 4] * ox + a[m + 5] * oy + a[m + 6] * oz + a[m + 7]
    qz = a[m + 8] * ox + a[m + 9] * oy + a[m + 10] * oz + a[m + 11]
    ex = a[m + 0] * dx + a[m + 1] * dy + a[m + 2] * dz
    ey = a[m + 4] * dx + a[m + 5] * dy + a[m + 6] * dz
    ez = a[m + 8] * dx + a[m + 9] * dy + a[m + 10] * dz
    return qx, qy, qz, ex, ey, ez


@kernel
def ray_analytic(a, ox, oy, oz, dx, dy, dz, t_max):
    """The nearest t in (0, t_max) where the eye-space ray meets analytic row a, or inf."""
    qx, qy, qz, ex, ey, ez = _to_object(a, ox, oy, oz, dx, dy, dz)
    cx, cy, cz = a[AN_CENTER], a[AN_CENTER + 1], a[AN_CENTER + 2]
    if a[AN_KIND] == KIND_SPHERE:
        r = a[AN_RADIUS]
        fx, fy, fz = qx - cx, qy - cy, qz - cz
        A = ex * ex + ey * ey + ez * ez
        B = ex * fx + ey * fy + ez * fz                 # half of the linear coefficient
        C = fx * fx + fy * fy + fz * fz - r * r
        disc = B * B - A * C
        if disc < 0.0 or A == 0.0:
            return np.inf
        sq = math.sqrt(disc)
        # the numerically stable pair of roots: q / A and C / q
        q = -(B + sq) if B >= 0.0 else -(B - sq)
        t0 = q / A
        t1 = C / q if q != 0.0 else t0
        if t0 > t1:
            t0, t1 = t1, t0
        if t0 > 0.0 and t0 < t_max:
            return t0
        if t1 > 0.0 and t1 < t_max:
            return t1
        return np.inf
    nx, ny, nz = a[AN_NORMAL], a[AN_NORMAL + 1], a[AN_NORMAL + 2]
    den = ex * nx + ey * ny + ez * nz
    if den == 0.0:
        return np.inf
    t = ((cx - qx) * nx + (cy - qy) * ny + (cz - qz) * nz) / den
    if t > 0.0 and t < t_max:
        return t
    return np.inf


@kernel
def analytic_surface(a, ox, oy, oz, dx, dy, dz, t, s):
    """Surface at the hit t of the eye-space ray on row a, into s[0:18]:
    p (3), unit outward normal (3), uv (2), dP/du (3), dP/dv (3), all in eye space
    (the point is projected back onto the exact surface)."""
    qx, qy, qz, ex, ey, ez = _to_object(a, ox, oy, oz, dx, dy, dz)
    px, py, pz = qx + t * ex, qy + t * ey, qz + t * ez
    cx, cy, cz = a[AN_CENTER], a[AN_CENTER + 1], a[AN_CENTER + 2]
    if a[AN_KIND] == KIND_SPHERE:
        r = a[AN_RADIUS]
        nx, ny, nz = px - cx, py - cy, pz - cz
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        nx, ny, nz = nx / nn, ny / nn, nz / nn
        px, py, pz = cx + r * nx, cy + r * ny, cz + r * nz
        # shapes.sphere's uv: d(u) = (-sin 2pi u, 0, -cos 2pi u), y = -cos(pi v)
        u = math.atan2(-nx, -nz) / (2.0 * math.pi)
        if u < 0.0:
            u += 1.0
        theta = math.acos(min(1.0, max(-1.0, -ny)))
        v = theta / math.pi
        st = math.sin(theta)
        ct = math.cos(theta)
        su = math.sin(2.0 * math.pi * u)
        cu = math.cos(2.0 * math.pi * u)
        tux, tuy, tuz = -r * st * 2.0 * math.pi * cu, 0.0, r * st * 2.0 * math.pi * su
        tvx, tvy, tvz = -r * math.pi * ct * su, r * math.pi * st, -r * math.pi * ct * cu
    else:
        nx, ny, nz = a[AN_NORMAL], a[AN_NORMAL + 1], a[AN_NORMAL + 2]
        size = a[AN_RADIUS]
        rx, ry, rz = px - cx, py - cy, pz - cz
        u = 0.5 + (rx * a[AN_UAXIS] + ry * a[AN_UAXIS + 1] + rz * a[AN_UAXIS + 2]) / size
        v = 0.5 + (rx * a[AN_VAXIS] + ry * a[AN_VAXIS + 1] + rz * a[AN_VAXIS + 2]) / size
        tux, tuy, tuz = size * a[AN_UAXIS], size * a[AN_UAXIS + 1], size * a[AN_UAXIS + 2]
        tvx, tvy, tvz = size * a[AN_VAXIS], size * a[AN_VAXIS + 1], size * a[AN_VAXIS + 2]
    # back to eye space: points and tangents by eye_from_object, normals by A^T
    e = AN_EFO
    m = AN_OFE
    # the eye-space point: o plus eye_from_object applied to the object-space offset of
    # the (projected) hit from q, the ray origin's image
    ddx, ddy, ddz = px - qx, py - qy, pz - qz
    s[0] = ox + a[e + 0] * ddx + a[e + 1] * ddy + a[e + 2] * ddz
    s[1] = oy + a[e + 3] * ddx + a[e + 4] * ddy + a[e + 5] * ddz
    s[2] = oz + a[e + 6] * ddx + a[e + 7] * ddy + a[e + 8] * ddz
    gx = a[m + 0] * nx + a[m + 4] * ny + a[m + 8] * nz
    gy = a[m + 1] * nx + a[m + 5] * ny + a[m + 9] * nz
    gz = a[m + 2] * nx + a[m + 6] * ny + a[m + 10] * nz
    gn = math.sqrt(gx * gx + gy * gy + gz * gz)
    s[3], s[4], s[5] = gx / gn, gy / gn, gz / gn
    s[6], s[7] = u, v
    s[8] = a[e + 0] * tux + a[e + 1] * tuy + a[e + 2] * tuz
    s[9] = a[e + 3] * tux + a[e + 4] * tuy + a[e + 5] * tuz
    s[10] = a[e + 6] * tux + a[e + 7] * tuy + a[e + 8] * tuz
    s[11] = a[e + 0] * tvx + a[e + 1] * tvy + a[e + 2] * tvz
    s[12] = a[e + 3] * tvx + a[e + 4] * tvy + a[e + 5] * tvz
    s[13] = a[e + 6] * tvx + a[e + 7] * tvy + a[e + 8] * tvz


@parallel_kernel
def intersect_analytic(rows, n_rows, org, dirs, t, aid):
    """Lower t (N,) where an analytic primitive is nearer, setting aid (N,) int64 to its
    row (aid is left alone elsewhere; initialise it to -1)."""
    for r in prange(org.shape[0]):
        best = t[r]
        for k in range(n_rows):
            tk = ray_analytic(rows[k], org[r, 0], org[r, 1], org[r, 2], dirs[r, 0], dirs[r, 1],
                              dirs[r, 2], best)
            if tk < best:
                best = tk
                aid[r] = k
        t[r] = best


@parallel_kernel
def occluded_analytic(rows, n_rows, org, dirs, t_max, hit):
    """Set hit (N,) bool where an analytic primitive lies in (0, t_max)."""
    for r in prange(org.shape[0]):
        if hit[r]:
            continue
        for k in range(n_rows):
            if ray_analytic(rows[k], org[r, 0], org[r, 1], org[r, 2], dirs[r, 0], dirs[r, 1],
                            dirs[r, 2], t_max[r]) < np.inf:
                hit[r] = True
                break
