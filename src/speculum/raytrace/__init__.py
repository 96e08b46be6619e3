"""A Whitted ray tracer on the same scenes, lights, materials and local lighting equation
as the rasterizer: ``speculum.render(scene, camera, w, h, method="raytrace")`` or
:func:`render_raytrace` (which also takes ``intersector=`` and ``progress=``).

Modules: ``bvh`` (binned SAH BVH, Moller-Trumbore, the ray epsilon), ``primitives``
(exact spheres and planes), ``intersect`` (the swappable triangle intersectors: Numba or
Embree), ``sampling`` (deterministic random numbers, strata, lobes), ``whitted`` (the
integrator's stages), ``wavefront`` (the loop: generate -> intersect -> shade and spawn).
"""
from .bvh import BVH, RAY_EPSILON, intersect_brute  # noqa: F401
from .intersect import INTERSECTORS, embree_available, make_intersector  # noqa: F401
from .wavefront import render_raytrace, trace_ray  # noqa: F401

__all__ = ["render_raytrace", "trace_ray", "BVH", "RAY_EPSILON", "intersect_brute",
           "make_intersector", "embree_available", "INTERSECTORS"]
