"""Clipping in homogeneous clip space, before the perspective divide, and triangle setup.

A clip-space point (x, y, z, w) is inside the view volume when -w <= x, y, z <= w.  The
clipper (Sutherland-Hodgman, one plane at a time) cuts every triangle that crosses the
near or far plane, so geometry behind the eye never reaches the divide.  The side
planes use a guard band (|x| <= g_x * w): triangles that merely overhang the viewport
are not cut (their pixels are bounded by the viewport rectangle during scan
conversion), only those that reach GUARD_BAND_PX pixels beyond it, so fixed-point
window coordinates stay far inside int64.

Setup then divides, maps to window coordinates (GL: y up, pixel (i, j) covers
[i, i+1) x [j, j+1), its centre at (i + 0.5, j + 0.5)), snaps x and y to 1/256 pixel
(SUBPIXEL_BITS = 8, as llvmpipe does) for coverage, orders each sub-triangle
counter-clockwise, and gives it its depth plane from the unsnapped coordinates.
"""
import math

import numpy as np

from ..core.jit import kernel, parallel_kernel, prange

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
GUARD_BAND_PX = 8192.0
MAX_POLY = 12           # a triangle clipped by 6 planes has at most 9 vertices


@kernel
def _plane_distance(k, x, y, z, w, gx, gy):
    """Signed distance-like value of a clip-space point to clip plane k (inside >= 0)."""
    if k == 0:
        return x + gx * w
    if k == 1:
        return gx * w - x
    if k == 2:
        return y + gy * w
    if k == 3:
        return gy * w - y
    if k == 4:
        return z + w          # near
    return w - z              # far


@kernel
def _outcode(x, y, z, w, gx, gy):
    c = 0
    for k in range(6):
        if _plane_distance(k, x, y, z, w, gx, gy) < 0.0:
            c |= 1 << k
    return c


@kernel
def classify(clip, faces, keep, gx, gy, codes):
    """Per face: 0 = inside, 1 = needs clipping, 2 = outside or not kept.

    clip: (V, 4) float64; faces: (F, 3) int32; keep: (F,) bool; codes: (F,) int8 out.
    Returns the number of faces that need clipping.
    """
    V = clip.shape[0]
    vcode = np.empty(V, np.int32)
    for i in range(V):
        vcode[i] = _outcode(clip[i, 0], clip[i, 1], clip[i, 2], clip[i, 3], gx, gy)
    n_partial = 0
    for f in range(faces.shape[0]):
        if not keep[f]:
            codes[f] = 2
            continue
        a, b, c = vcode[faces[f, 0]], vcode[faces[f, 1]], vcode[faces[f, 2]]
        if (a | b | c) == 0:
            codes[f] = 0
        elif (a & b & c) != 0:
            codes[f] = 2
        else:
            codes[f] = 1
            n_partial += 1
    return n_partial


@kernel
def _clip_polygon(poly, n, tmp, gx, gy):
    """Clip the n-vertex polygon in poly (MAX_POLY, 4) against the 6 planes, in place.

    Returns the new vertex count (0 when nothing is left)."""
    for k in range(6):
        if n == 0:
            return 0
        m = 0
        for i in range(n):
            j = (i + 1) % n
            di = _plane_distance(k, poly[i, 0], poly[i, 1], poly[i, 2], poly[i, 3], gx, gy)
            dj = _plane_distance(k, poly[j, 0], poly[j, 1], poly[j, 2], poly[j, 3], gx, gy)
            if di >= 0.0:
                for c in range(4):
                    tmp[m, c] = poly[i, c]
                m += 1
            if (di >= 0.0) != (dj >= 0.0):
                # the edge crosses the plane: the intersection, computed from the inside
                # vertex so that both triangles sharing this edge get the same point
                if di >= 0.0:
                    t = di / (di - dj)
                    for c in range(4):
                        tmp[m, c] = poly[i, c] + t * (poly[j, c] - poly[i, c])
                else:
                    t = dj / (dj - di)
                    for c in range(4):
                        tmp[m, c] = poly[j, c] + t * (poly[i, c] - poly[j, c])
                m += 1
        for i in range(m):
            for c in range(4):
                poly[i, c] = tmp[i, c]
        n = m
    return n


@kernel
def _emit(x0, y0, z0, x1, y1, z1, x2, y2, z2, f0x, f0y, f1x, f1y, f2x, f2y, face, sx, sy, zp,
          sface, t):
    """Store one window-space sub-triangle, counter-clockwise; skip zero area.

    Coverage uses the snapped integer coordinates; the depth plane zp[t] = (zx, zy, zc),
    z = zx x + zy y + zc in the same fixed-point units, comes from the unsnapped ones, so
    that coplanar polygons get the same depths (glPolygonOffset decals, multi-pass)."""
    area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
    if area == 0:
        return t
    if area < 0:
        x1, y1, z1, x2, y2, z2 = x2, y2, z2, x1, y1, z1
        f1x, f1y, f2x, f2y = f2x, f2y, f1x, f1y
    sx[t, 0], sx[t, 1], sx[t, 2] = x0, x1, x2
    sy[t, 0], sy[t, 1], sy[t, 2] = y0, y1, y2
    fa = (f1x - f0x) * (f2y - f0y) - (f1y - f0y) * (f2x - f0x)
    if fa == 0.0:           # degenerate before snapping: fall back to the snapped plane
        f0x, f0y, f1x, f1y, f2x, f2y = float(x0), float(y0), float(x1), float(y1), float(x2), float(y2)
        fa = float(area) if area > 0 else -float(area)
    zx = ((z1 - z0) * (f2y - f0y) - (z2 - z0) * (f1y - f0y)) / fa
    zy = ((z2 - z0) * (f1x - f0x) - (z1 - z0) * (f2x - f0x)) / fa
    zp[t, 0], zp[t, 1], zp[t, 2] = zx, zy, z0 - zx * f0x - zy * f0y
    sface[t] = face
    return t + 1


@kernel
def _to_window(x, y, z, w, vp, depth_range):
    """Divide, viewport-transform, snap: -> (x_fixed, y_fixed, z_window, x, y) with x, y the
    unsnapped window coordinates in the same 1/256-pixel units."""
    xn, yn, zn = x / w, y / w, z / w
    xw = (vp[0] + (xn + 1.0) * 0.5 * vp[2]) * SUBPIXEL
    yw = (vp[1] + (yn + 1.0) * 0.5 * vp[3]) * SUBPIXEL
    zw = depth_range[0] + (zn + 1.0) * 0.5 * (depth_range[1] - depth_range[0])
    return (np.int64(math.floor(xw + 0.5)), np.int64(math.floor(yw + 0.5)), zw, xw, yw)


@parallel_kernel
def _setup_all(clip, faces, codes, slots, vp, depth_range, gx, gy, sx, sy, zp, sface):
    """Clip, divide and snap every face f into its slots slots[f], slots[f] + 1, ...
    (unused ones get sface = -1).  The per-face work is written out in the chunk loop: a
    call per face with these arrays would cost more in reference counting than the work."""
    F = faces.shape[0]
    n_chunks = (F + 4095) // 4096
    for chunk in prange(n_chunks):
        poly = np.empty((MAX_POLY, 4))
        tmp = np.empty((MAX_POLY, 4))
        wx = np.empty(MAX_POLY, np.int64)
        wy = np.empty(MAX_POLY, np.int64)
        wz = np.empty(MAX_POLY)
        fx = np.empty(MAX_POLY)
        fy = np.empty(MAX_POLY)
        for f in range(chunk * 4096, min(F, chunk * 4096 + 4096)):
            code = codes[f]
            if code == 2:
                continue
            if code == 0:
                n = 3
                for k in range(3):
                    v = faces[f, k]
                    wx[k], wy[k], wz[k], fx[k], fy[k] = _to_window(
                        clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3], vp, depth_range)
            else:
                for k in range(3):
                    v = faces[f, k]
                    for c in range(4):
                        poly[k, c] = clip[v, c]
                n = _clip_polygon(poly, 3, tmp, gx, gy)
                for k in range(n):
                    wx[k], wy[k], wz[k], fx[k], fy[k] = _to_window(
                        poly[k, 0], poly[k, 1], poly[k, 2], poly[k, 3], vp, depth_range)
            # after clipping every vertex has w > 0, except a vertex exactly at the
            # clip-space origin (0, 0, 0, 0), which no plane excludes: degenerate
            degenerate = False
            if code == 0:
                for k in range(3):
                    if clip[faces[f, k], 3] <= 0.0:
                        degenerate = True
            else:
                for k in range(n):
                    if poly[k, 3] <= 0.0:
                        degenerate = True
            t = slots[f]
            if not degenerate:
                for k in range(1, n - 1):    # the clipped polygon is convex: a fan
                    t = _emit(wx[0], wy[0], wz[0], wx[k], wy[k], wz[k], wx[k + 1], wy[k + 1],
                              wz[k + 1], fx[0], fy[0], fx[k], fy[k], fx[k + 1], fy[k + 1], f,
                              sx, sy, zp, sface, t)
            for u in range(t, slots[f + 1]):
                sface[u] = -1


def setup_triangles(clip, faces, codes, n_partial, vp, depth_range, gx, gy):
    """Clip, divide, snap.  Returns (sx, sy, zp, sface, T):

    sx, sy: (T, 3) int64 window coordinates in 1/256 pixel, counter-clockwise;
    zp: (T, 3) float64 depth planes (zx, zy, zc) in those units (see ``_emit``);
    sface: (T,) int32 the face each sub-triangle came from, -1 for an unused slot.

    Every face owns a fixed range of output slots (one if it is inside, MAX_POLY - 2 if
    it needs clipping), so faces are set up in parallel and the sub-triangles stay in
    submission order.
    """
    need = np.where(codes == 0, 1, np.where(codes == 1, MAX_POLY - 2, 0)).astype(np.int64)
    slots = np.zeros(len(faces) + 1, np.int64)
    np.cumsum(need, out=slots[1:])
    T = int(slots[-1])
    sx = np.empty((T, 3), np.int64)
    sy = np.empty((T, 3), np.int64)
    zp = np.empty((T, 3), np.float64)
    sface = np.empty(T, np.int32)
    _setup_all(clip, faces, codes, slots, vp, depth_range, gx, gy, sx, sy, zp, sface)
    return sx, sy, zp, sface, T
