"""Swappable triangle intersectors: the same two calls on batches of rays.

    intersect(origins (N, 3), directions (N, 3), t_max (N,)) -> t, prim, u, v
        t (N,) float64 the nearest hit with 0 < t < t_max (t_max on a miss),
        prim (N,) int64 the triangle (index into the triangles given, -1 on a miss),
        u, v (N,) float64 the barycentric coordinates of its 2nd and 3rd vertex;
    occluded(origins, directions, t_max) -> (N,) bool, anything in (0, t_max).

``"numba"``: :class:`speculum.raytrace.bvh.BVH` (float64).  ``"embree"``: Intel Embree
through the optional ``embreex`` package (``pip install embreex``; float32, single rays,
run on a thread pool of Numba's thread count, as embreex releases the GIL).  Both report
the same hits on the same rays, up to float32 rounding where a ray grazes an edge.
"""
import numpy as np

from .bvh import BVH

INTERSECTORS = ("numba", "embree")


def embree_available():
    """True if ``embreex`` can be imported."""
    try:
        import embreex.mesh_construction  # noqa: F401
        import embreex.rtcore_scene  # noqa: F401
    except Exception:
        return False
    return True


class NumbaIntersector:
    name = "numba"

    def __init__(self, v0, v1, v2):
        self.bvh = BVH(v0, v1, v2)

    def intersect(self, origins, directions, t_max):
        return self.bvh.intersect(origins, directions, t_max)

    def occluded(self, origins, directions, t_max):
        return self.bvh.occluded(origins, directions, t_max)


class EmbreeIntersector:
    name = "embree"
    _CHUNK = 65536

    def __init__(self, v0, v1, v2):
        if not embree_available():
            raise ImportError("intersector='embree' needs the embreex package: pip install embreex")
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh
        tris = np.stack([np.asarray(v0), np.asarray(v1), np.asarray(v2)], axis=1)
        self.n_triangles = len(tris)
        self.scene = rtcore_scene.EmbreeScene()
        if self.n_triangles:
            self._mesh = TriangleMesh(self.scene, np.ascontiguousarray(tris, dtype=np.float32))

    def _map(self, fn, n):
        import numba
        from concurrent.futures import ThreadPoolExecutor
        parts = [slice(s, min(n, s + self._CHUNK)) for s in range(0, n, self._CHUNK)]
        workers = max(1, min(numba.get_num_threads(), len(parts)))
        if workers == 1:
            return [fn(p) for p in parts], parts
        with ThreadPoolExecutor(workers) as ex:
            return list(ex.map(fn, parts)), parts

    @staticmethod
    def _f32(a):
        return np.ascontiguousarray(a, dtype=np.float32)

    def intersect(self, origins, directions, t_max):
        N = len(origins)
        t = np.asarray(t_max, dtype=np.float64).copy()
        prim = np.full(N, -1, np.int64)
        u = np.zeros(N)
        v = np.zeros(N)
        if N == 0 or self.n_triangles == 0:
            return t, prim, u, v
        o32, d32, t32 = self._f32(origins), self._f32(directions), self._f32(t_max)

        def run(sl):
            return self.scene.run(o32[sl], d32[sl], dists=t32[sl].copy(), output=1)

        results, parts = self._map(run, N)
        for sl, res in zip(parts, results):
            p = res["primID"].astype(np.int64)
            hit = p >= 0
            prim[sl] = p
            t[sl] = np.where(hit, res["tfar"].astype(np.float64), t[sl])
            u[sl] = np.where(hit, res["u"], 0.0)
            v[sl] = np.where(hit, res["v"], 0.0)
        return t, prim, u, v

    def occluded(self, origins, directions, t_max):
        N = len(origins)
        out = np.zeros(N, np.bool_)
        if N == 0 or self.n_triangles == 0:
            return out
        o32, d32, t32 = self._f32(origins), self._f32(directions), self._f32(t_max)

        def run(sl):
            return self.scene.run(o32[sl], d32[sl], dists=t32[sl].copy(), query="OCCLUDED")

        results, parts = self._map(run, N)
        for sl, res in zip(parts, results):
            out[sl] = np.asarray(res) >= 0
        return out


def make_intersector(name, v0, v1, v2):
    """The intersector called ``name`` ("numba" or "embree") over triangles v0, v1, v2
    (F, 3) each."""
    if name not in INTERSECTORS:
        raise ValueError(f"intersector must be one of {INTERSECTORS}, got {name!r}")
    if name == "embree":
        return EmbreeIntersector(v0, v1, v2)
    return NumbaIntersector(v0, v1, v2)
