"""Bounding volume hierarchy over triangles: a binned SAH build, collapsed to a 4-wide
tree, and stack traversal in Numba, with Moller-Trumbore ray/triangle tests.

Build (:func:`_build`): top-down binary; at each node the triangles' centroids are
binned into ``SAH_BINS`` bins along each axis and the split minimising the surface area
heuristic

    cost = C_trav + (A_left N_left + A_right N_right) / A_node      (C_isect = 1)

is taken; a node becomes a leaf when it holds at most ``LEAF_SIZE`` triangles or when no
split is cheaper than testing all its triangles (up to ``MAX_LEAF_SIZE``).  The binary
tree (``bounds`` (N, 6) min xyz / max xyz, ``child``: left child or first triangle,
``count``: 0 for inner nodes) is then collapsed (:func:`_collapse`) into 4-wide nodes,
each taking the (up to) four binary nodes below it found by opening its largest inner
children first: ``wbox`` (W, 6, 4) float64 (per child slot: min xyz, max xyz),
``wchild`` (W, 4) int64 (a wide node, or a leaf's first triangle), ``wcount`` (W, 4)
int64 (0: inner, > 0: leaf triangles, -1: empty slot).  Triangles are reordered to leaf
order as ``tris`` (F, 9) float64 rows (v0, e1 = v1 - v0, e2 = v2 - v0); ``prim`` (F,)
int64 maps them back.

Traversal (:func:`intersect_closest`, :func:`intersect_any`): iterative, with a small
explicit stack per ray; the four slab tests of a node pick each axis's near and far
planes by the sign of the ray direction (no comparisons); closest-hit pushes the hit
inner children farthest first and skips a popped subtree once its box is farther than
the closest hit.  Rays are (origin, unit direction, t_max); a hit needs 0 < t < t_max:
secondary rays start ``RAY_EPSILON`` (times the scene's size) off the surface they
leave, which is what keeps them from hitting it again (self-intersection, "shadow
acne").  Both tests are two-sided.

:func:`intersect_brute` is the NumPy reference (every ray against every triangle).
"""
import numpy as np

from ..core.jit import kernel, parallel_kernel, prange

RAY_EPSILON = 1e-6      # offset of spawned rays off their surface, relative to the scene size
SAH_BINS = 16
LEAF_SIZE = 2           # always a leaf at or below this many triangles
MAX_LEAF_SIZE = 16      # never a leaf above this many (unless they cannot be split)
TRAVERSAL_COST = 1.0    # C_trav relative to one triangle test
STACK_SIZE = 256       # a wide node pushes up to 3 entries per level
_BLOCK = 256            # rays per parallel work item (one traversal stack each)


# ----------------------------------------------------------------------------- build
@kernel
def _area(b):
    dx = b[3] - b[0]
    dy = b[4] - b[1]
    dz = b[5] - b[2]
    if dx < 0.0 or dy < 0.0 or dz < 0.0:
        return 0.0
    return 2.0 * (dx * dy + dy * dz + dz * dx)


@kernel
def _build(tmin, tmax, cent, order, bounds, child, count):
    """Binned SAH build.  tmin, tmax, cent: (F, 3) triangle boxes and centroids; order
    (F,) int64 is permuted in place into leaf order; bounds (2F, 6), child, count (2F,)
    are filled.  Returns the number of nodes."""
    F = tmin.shape[0]
    st_node = np.empty(STACK_SIZE * 2, np.int64)
    st_lo = np.empty(STACK_SIZE * 2, np.int64)
    st_hi = np.empty(STACK_SIZE * 2, np.int64)
    bin_b = np.empty((SAH_BINS, 6))
    bin_n = np.empty(SAH_BINS, np.int64)
    right_area = np.empty(SAH_BINS)
    right_n = np.empty(SAH_BINS, np.int64)
    acc = np.empty(6)
    n_nodes = 1
    sp = 0
    st_node[0] = 0
    st_lo[0] = 0
    st_hi[0] = F
    sp = 1
    while sp > 0:
        sp -= 1
        node = st_node[sp]
        lo = st_lo[sp]
        hi = st_hi[sp]
        n = hi - lo
        # node box and centroid box
        for a in range(3):
            bounds[node, a] = np.inf
            bounds[node, 3 + a] = -np.inf
        cmin0, cmin1, cmin2 = np.inf, np.inf, np.inf
        cmax0, cmax1, cmax2 = -np.inf, -np.inf, -np.inf
        for k in range(lo, hi):
            t = order[k]
            for a in range(3):
                if tmin[t, a] < bounds[node, a]:
                    bounds[node, a] = tmin[t, a]
                if tmax[t, a] > bounds[node, 3 + a]:
                    bounds[node, 3 + a] = tmax[t, a]
            c0, c1, c2 = cent[t, 0], cent[t, 1], cent[t, 2]
            cmin0 = min(cmin0, c0)
            cmin1 = min(cmin1, c1)
            cmin2 = min(cmin2, c2)
            cmax0 = max(cmax0, c0)
            cmax1 = max(cmax1, c1)
            cmax2 = max(cmax2, c2)
        if n <= LEAF_SIZE:
            child[node] = lo
            count[node] = n
            continue
        parent_area = _area(bounds[node])
        best_cost = np.inf
        best_axis = -1
        best_split = 0
        for axis in range(3):
            if axis == 0:
                c_lo, c_hi = cmin0, cmax0
            elif axis == 1:
                c_lo, c_hi = cmin1, cmax1
            else:
                c_lo, c_hi = cmin2, cmax2
            ext = c_hi - c_lo
            if not ext > 0.0:
                continue
            scale = SAH_BINS / ext
            for b in range(SAH_BINS):
                bin_n[b] = 0
                for a in range(3):
                    bin_b[b, a] = np.inf
                    bin_b[b, 3 + a] = -np.inf
            for k in range(lo, hi):
                t = order[k]
                b = int((cent[t, axis] - c_lo) * scale)
                if b >= SAH_BINS:
                    b = SAH_BINS - 1
                bin_n[b] += 1
                for a in range(3):
                    if tmin[t, a] < bin_b[b, a]:
                        bin_b[b, a] = tmin[t, a]
                    if tmax[t, a] > bin_b[b, 3 + a]:
                        bin_b[b, 3 + a] = tmax[t, a]
            # sweep from the right: area and count of bins b.. end
            for a in range(3):
                acc[a] = np.inf
                acc[3 + a] = -np.inf
            cnt = 0
            for b in range(SAH_BINS - 1, 0, -1):
                for a in range(3):
                    acc[a] = min(acc[a], bin_b[b, a])
                    acc[3 + a] = max(acc[3 + a], bin_b[b, 3 + a])
                cnt += bin_n[b]
                right_area[b] = _area(acc)
                right_n[b] = cnt
            for a in range(3):
                acc[a] = np.inf
                acc[3 + a] = -np.inf
            cnt = 0
            for b in range(SAH_BINS - 1):      # split between bins b and b + 1
                for a in range(3):
                    acc[a] = min(acc[a], bin_b[b, a])
                    acc[3 + a] = max(acc[3 + a], bin_b[b, 3 + a])
                cnt += bin_n[b]
                if cnt == 0 or right_n[b + 1] == 0:
                    continue
                cost = _area(acc) * cnt + right_area[b + 1] * right_n[b + 1]
                if cost < best_cost:
                    best_cost = cost
                    best_axis = axis
                    best_split = b + 1
        if parent_area > 0.0:
            best_cost = TRAVERSAL_COST + best_cost / parent_area
        else:
            best_cost = TRAVERSAL_COST + best_cost   # a degenerate (flat, zero-area) box
        if best_axis < 0:
            mid = lo + n // 2 if n > MAX_LEAF_SIZE else lo   # identical centroids
        elif best_cost >= n and n <= MAX_LEAF_SIZE:
            mid = lo
        else:
            # partition order[lo:hi] by bin < best_split
            if best_axis == 0:
                c_lo, c_hi = cmin0, cmax0
            elif best_axis == 1:
                c_lo, c_hi = cmin1, cmax1
            else:
                c_lo, c_hi = cmin2, cmax2
            scale = SAH_BINS / (c_hi - c_lo)
            i = lo
            j = hi - 1
            while i <= j:
                b = int((cent[order[i], best_axis] - c_lo) * scale)
                if b >= SAH_BINS:
                    b = SAH_BINS - 1
                if b < best_split:
                    i += 1
                else:
                    tmp = order[i]
                    order[i] = order[j]
                    order[j] = tmp
                    j -= 1
            mid = i
            if mid == lo or mid == hi:
                mid = lo + n // 2
        if mid == lo:
            child[node] = lo
            count[node] = n
            continue
        left = n_nodes
        n_nodes += 2
        child[node] = left
        count[node] = 0
        # push right first so that the left subtree is built (and laid out) first
        st_node[sp] = left + 1
        st_lo[sp] = mid
        st_hi[sp] = hi
        sp += 1
        st_node[sp] = left
        st_lo[sp] = lo
        st_hi[sp] = mid
        sp += 1
    return n_nodes


@kernel
def _collapse(bounds, child, count, wbox, wchild, wcount):
    """Binary tree -> 4-wide nodes (see the module docstring).  Returns their number."""
    src = np.empty(bounds.shape[0], np.int64)      # the binary node of each wide node
    kids = np.empty(4, np.int64)
    src[0] = 0
    n_wide = 1
    i = 0
    while i < n_wide:
        k = src[i]
        if count[k] > 0:            # a root leaf: one leaf slot
            kids[0] = k
            nk = 1
        else:
            kids[0] = child[k]
            kids[1] = child[k] + 1
            nk = 2
        while nk < 4:               # open the inner kid with the largest area
            best = -1
            best_area = -1.0
            for j in range(nk):
                if count[kids[j]] == 0:
                    a = _area(bounds[kids[j]])
                    if a > best_area:
                        best_area = a
                        best = j
            if best < 0:
                break
            c = kids[best]
            kids[best] = child[c]
            kids[nk] = child[c] + 1
            nk += 1
        for j in range(4):
            if j < nk:
                c = kids[j]
                for a in range(6):
                    wbox[i, a, j] = bounds[c, a]
                if count[c] > 0:
                    wchild[i, j] = child[c]
                    wcount[i, j] = count[c]
                else:
                    wchild[i, j] = n_wide
                    wcount[i, j] = 0
                    src[n_wide] = c
                    n_wide += 1
            else:                   # empty slot: a box no ray enters
                for a in range(3):
                    wbox[i, a, j] = np.inf
                    wbox[i, 3 + a, j] = -np.inf
                wchild[i, j] = 0
                wcount[i, j] = -1
        i += 1
    return n_wide


class BVH:
    """A BVH over triangles (v0, v1, v2: (F, 3) float64 each); see the module docstring.

    ``intersect(origins, directions, t_max)`` -> (t, prim, u, v) and
    ``occluded(origins, directions, t_max)`` -> bool, for (N, 3) float64 origins and unit
    directions and (N,) t_max; prim is the index into the triangles given (-1: miss),
    (u, v) the barycentric coordinates of v1 and v2 at the hit.
    """

    def __init__(self, v0, v1, v2):
        v0 = np.ascontiguousarray(v0, dtype=np.float64).reshape(-1, 3)
        v1 = np.ascontiguousarray(v1, dtype=np.float64).reshape(-1, 3)
        v2 = np.ascontiguousarray(v2, dtype=np.float64).reshape(-1, 3)
        F = len(v0)
        self.n_triangles = F
        tmin = np.minimum(np.minimum(v0, v1), v2)
        tmax = np.maximum(np.maximum(v0, v1), v2)
        cent = (tmin + tmax) * 0.5
        order = np.arange(F, dtype=np.int64)
        cap = max(1, 2 * F)
        bounds = np.zeros((cap, 6))
        child = np.zeros(cap, np.int64)
        count = np.zeros(cap, np.int64)
        n = _build(tmin, tmax, cent, order, bounds, child, count) if F else 0
        self.n_nodes = n
        self.bounds = bounds[:n]
        self.child = child[:n]
        self.count = count[:n]
        wbox = np.zeros((max(n, 1), 6, 4))
        wchild = np.zeros((max(n, 1), 4), np.int64)
        wcount = np.full((max(n, 1), 4), -1, np.int64)
        wbox[:, :3] = np.inf
        wbox[:, 3:] = -np.inf
        nw = _collapse(self.bounds, self.child, self.count, wbox, wchild, wcount) if F else 1
        self.n_wide = nw
        self.wbox = np.ascontiguousarray(wbox[:nw])
        self.wchild = np.ascontiguousarray(wchild[:nw])
        self.wcount = np.ascontiguousarray(wcount[:nw])
        self.prim = order
        tris = np.zeros((max(F, 1), 9))
        if F:
            a, b, c = v0[order], v1[order], v2[order]
            tris[:F, 0:3] = a
            tris[:F, 3:6] = b - a
            tris[:F, 6:9] = c - a
        self.tris = tris

    def intersect(self, origins, directions, t_max):
        N = len(origins)
        t = np.empty(N)
        prim = np.empty(N, np.int64)
        u = np.empty(N)
        v = np.empty(N)
        intersect_closest(self.wbox, self.wchild, self.wcount, self.tris, self.prim,
                          self.n_triangles, origins, directions, t_max, t, prim, u, v)
        return t, prim, u, v

    def occluded(self, origins, directions, t_max):
        hit = np.empty(len(origins), np.bool_)
        intersect_any(self.wbox, self.wchild, self.wcount, self.tris, self.n_triangles,
                      origins, directions, t_max, hit)
        return hit

    def depth(self):
        """The depth of the binary tree (root = 1)."""
        if self.n_nodes == 0:
            return 0
        best, stack = 0, [(0, 1)]
        while stack:
            k, d = stack.pop()
            best = max(best, d)
            if self.count[k] == 0:
                stack += [(self.child[k], d + 1), (self.child[k] + 1, d + 1)]
        return best


# ------------------------------------------------------------------------- traversal
@kernel
def ray_triangle(tris, k, ox, oy, oz, dx, dy, dz):
    """Moller-Trumbore: (t, u, v) of the ray against packed triangle k; t = inf on a miss
    (parallel, or outside the triangle).  Two-sided."""
    e1x, e1y, e1z = tris[k, 3], tris[k, 4], tris[k, 5]
    e2x, e2y, e2z = tris[k, 6], tris[k, 7], tris[k, 8]
    px = dy * e2z - dz * e2y
    py = dz * e2x - dx * e2z
    pz = dx * e2y - dy * e2x
    det = e1x * px + e1y * py + e1z * pz
    if det == 0.0:
        return np.inf, 0.0, 0.0
    inv = 1.0 / det
    sx = ox - tris[k, 0]
    sy = oy - tris[k, 1]
    sz = oz - tris[k, 2]
    u = (sx * px + sy * py + sz * pz) * inv
    if u < 0.0 or u > 1.0:
        return np.inf, 0.0, 0.0
    qx = sy * e1z - sz * e1y
    qy = sz * e1x - sx * e1z
    qz = sx * e1y - sy * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    if v < 0.0 or u + v > 1.0:
        return np.inf, 0.0, 0.0
    t = (e2x * qx + e2y * qy + e2z * qz) * inv
    if not t > 0.0:
        return np.inf, 0.0, 0.0
    return t, u, v


@kernel
def _slabs(wbox, node, sx, sy, sz, ix, iy, iz, oix, oiy, oiz, t_far, tt):
    """Entry distances of the ray into the 4 child boxes of a wide node (inf: missed,
    or entered beyond t_far); s*: 0 or 3, the offset of each axis's near plane."""
    for c in range(4):
        lo = wbox[node, sx, c] * ix - oix
        hi = wbox[node, 3 - sx, c] * ix - oix
        a = wbox[node, 1 + sy, c] * iy - oiy
        b = wbox[node, 4 - sy, c] * iy - oiy
        lo = a if a > lo else lo
        hi = b if b < hi else hi
        a = wbox[node, 2 + sz, c] * iz - oiz
        b = wbox[node, 5 - sz, c] * iz - oiz
        lo = a if a > lo else lo
        hi = b if b < hi else hi
        lo = lo if lo > 0.0 else 0.0
        hi = hi if hi < t_far else t_far
        tt[c] = lo if lo <= hi else np.inf


@kernel
def closest_hit(wbox, wchild, wcount, tris, n_tris, ox, oy, oz, dx, dy, dz, t_max,
                st_n, st_t, tt):
    """(t, k, u, v) of the nearest hit with 0 < t < t_max; k the packed triangle, -1 on a
    miss.  st_n (STACK_SIZE,) int64, st_t (STACK_SIZE,), tt (4,): scratch."""
    best = t_max
    hit = -1
    bu = 0.0
    bv = 0.0
    if n_tris == 0:
        return best, hit, bu, bv
    ix = 1.0 / dx
    iy = 1.0 / dy
    iz = 1.0 / dz
    sx = 3 if ix < 0.0 else 0
    sy = 3 if iy < 0.0 else 0
    sz = 3 if iz < 0.0 else 0
    oix, oiy, oiz = ox * ix, oy * iy, oz * iz
    node = 0
    sp = 0
    while True:
        _slabs(wbox, node, sx, sy, sz, ix, iy, iz, oix, oiy, oiz, best, tt)
        base = sp
        for c in range(4):
            tc = tt[c]
            if tc < best:
                n = wcount[node, c]
                if n > 0:
                    first = wchild[node, c]
                    for k in range(first, first + n):
                        t, u, v = ray_triangle(tris, k, ox, oy, oz, dx, dy, dz)
                        if t < best:
                            best = t
                            hit = k
                            bu = u
                            bv = v
                elif n == 0:
                    # insert (farthest first) into the new top of the stack
                    j = sp
                    while j > base and st_t[j - 1] < tc:
                        st_n[j] = st_n[j - 1]
                        st_t[j] = st_t[j - 1]
                        j -= 1
                    st_n[j] = wchild[node, c]
                    st_t[j] = tc
                    sp += 1
        node = -1
        while sp > 0:
            sp -= 1
            if st_t[sp] < best:          # else the subtree is beyond the closest hit
                node = st_n[sp]
                break
        if node < 0:
            return best, hit, bu, bv


@kernel
def any_hit(wbox, wchild, wcount, tris, n_tris, ox, oy, oz, dx, dy, dz, t_max, st_n, tt):
    """True if anything is hit with 0 < t < t_max (shadow rays)."""
    if n_tris == 0:
        return False
    ix = 1.0 / dx
    iy = 1.0 / dy
    iz = 1.0 / dz
    sx = 3 if ix < 0.0 else 0
    sy = 3 if iy < 0.0 else 0
    sz = 3 if iz < 0.0 else 0
    oix, oiy, oiz = ox * ix, oy * iy, oz * iz
    node = 0
    sp = 0
    while True:
        _slabs(wbox, node, sx, sy, sz, ix, iy, iz, oix, oiy, oiz, t_max, tt)
        for c in range(4):
            if tt[c] < np.inf:
                n = wcount[node, c]
                if n > 0:
                    first = wchild[node, c]
                    for k in range(first, first + n):
                        t, u, v = ray_triangle(tris, k, ox, oy, oz, dx, dy, dz)
                        if t < t_max:
                            return True
                elif n == 0:
                    st_n[sp] = wchild[node, c]
                    sp += 1
        if sp == 0:
            return False
        sp -= 1
        node = st_n[sp]


@parallel_kernel
def intersect_closest(wbox, wchild, wcount, tris, prim, n_tris, org, dirs, t_max,
                      t_out, prim_out, u_out, v_out):
    """Closest hits of N rays: org, dirs (N, 3), t_max (N,) -> t_out (N,) (t_max on a
    miss), prim_out (N,) int64 original triangle index or -1, u_out, v_out (N,)."""
    N = org.shape[0]
    nb = (N + _BLOCK - 1) // _BLOCK
    for b in prange(nb):
        st_n = np.empty(STACK_SIZE, np.int64)
        st_t = np.empty(STACK_SIZE)
        tt = np.empty(4)
        for r in range(b * _BLOCK, min(N, (b + 1) * _BLOCK)):
            t, k, u, v = closest_hit(wbox, wchild, wcount, tris, n_tris, org[r, 0], org[r, 1],
                                     org[r, 2], dirs[r, 0], dirs[r, 1], dirs[r, 2], t_max[r],
                                     st_n, st_t, tt)
            t_out[r] = t
            prim_out[r] = prim[k] if k >= 0 else -1
            u_out[r] = u
            v_out[r] = v


@parallel_kernel
def intersect_any(wbox, wchild, wcount, tris, n_tris, org, dirs, t_max, hit_out):
    """Occlusion of N rays: hit_out (N,) bool."""
    N = org.shape[0]
    nb = (N + _BLOCK - 1) // _BLOCK
    for b in prange(nb):
        st_n = np.empty(STACK_SIZE, np.int64)
        tt = np.empty(4)
        for r in range(b * _BLOCK, min(N, (b + 1) * _BLOCK)):
            hit_out[r] = any_hit(wbox, wchild, wcount, tris, n_tris, org[r, 0], org[r, 1],
                                 org[r, 2], dirs[r, 0], dirs[r, 1], dirs[r, 2], t_max[r],
                                 st_n, tt)


# ------------------------------------------------------------------------- reference
def intersect_brute(v0, v1, v2, origins, directions, t_max, chunk=64):
    """NumPy reference: every ray against every triangle (Moller-Trumbore, vectorised).
    Same arguments and results as :meth:`BVH.intersect`."""
    v0 = np.asarray(v0, np.float64)
    e1 = np.asarray(v1, np.float64) - v0
    e2 = np.asarray(v2, np.float64) - v0
    N = len(origins)
    t_out = np.asarray(t_max, np.float64).copy()
    prim = np.full(N, -1, np.int64)
    u_out = np.zeros(N)
    v_out = np.zeros(N)
    for s in range(0, N, chunk):
        o = origins[s:s + chunk, None, :]
        d = directions[s:s + chunk, None, :]
        p = np.cross(d, e2[None])
        det = np.sum(e1[None] * p, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            sv = o - v0[None]
            u = np.sum(sv * p, axis=-1) * inv
            q = np.cross(sv, e1[None])
            v = np.sum(d * q, axis=-1) * inv
            t = np.sum(e2[None] * q, axis=-1) * inv
        ok = (det != 0) & (u >= 0) & (u <= 1) & (v >= 0) & (u + v <= 1) & (t > 0)
        t = np.where(ok, t, np.inf)
        k = np.argmin(t, axis=1)
        tb = t[np.arange(len(k)), k]
        hit = tb < t_out[s:s + chunk]
        idx = np.nonzero(hit)[0]
        t_out[s + idx] = tb[idx]
        prim[s + idx] = k[idx]
        u_out[s + idx] = u[idx, k[idx]]
        v_out[s + idx] = v[idx, k[idx]]
    return t_out, prim, u_out, v_out


def occluded_brute(v0, v1, v2, origins, directions, t_max):
    """NumPy reference of :meth:`BVH.occluded`."""
    t, prim, _, _ = intersect_brute(v0, v1, v2, origins, directions, t_max)
    return prim >= 0

