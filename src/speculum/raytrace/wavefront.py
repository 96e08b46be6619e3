"""``render_raytrace``: the wavefront loop of the Whitted ray tracer.

For a band of image rows at a time (about ``CHUNK_SAMPLES`` camera samples):

    rays = camera rays (k x k stratified per pixel)
    for depth in 0 .. max_depth:
        hits   = intersector.intersect(rays)          (+ exact spheres and planes)
        surf   = surface records of the hits
        shadow = shadow rays of the hits;  occluded = intersector.occluded(shadow)
        colour += shade(surf, occluded) ;  rays = the children (reflection, refraction,
                                                  continuation behind alpha < 1)

Each stage is a batch call over arrays, so the triangle intersector can be swapped
(``intersector="numba"`` or ``"embree"``).  Geometry, materials, textures and lights
come from ``render.lower_scene`` (eye space, the same arrays the rasterizer draws).
Every ray's random numbers derive from (seed, pixel, sample, branch), its outputs go to
its own slots, and the per-sample sums are added in ray order, so the image depends on
the seed only: not on the thread count nor on the band size.
"""
import math
import sys
import time

import numpy as np

from ..core.jit import threads as numba_threads
from ..lighting.lights import A_KIND, A_STRATA, AREA_NONE, pack_area_lights
from ..lighting.material import O_IOR, OPTICS_SIZE
from ..lighting.models import SPECULAR_MODELS
from ..shading.fog import FOG_MODES
from ..texture import pack_textures
from .bvh import RAY_EPSILON
from .intersect import make_intersector
from .primitives import intersect_analytic, occluded_analytic, pack_analytic
from .sampling import hash2, mix64
from .whitted import (MIN_WEIGHT, N_CHILDREN, RP_AMBIENT, RP_BACKGROUND, RP_EPS, RP_FOG_COLOR,
                      RP_FOG_DENSITY, RP_FOG_END, RP_FOG_MODE, RP_FOG_START, RP_LOCAL_VIEWER,
                      RP_MAX_DEPTH, RP_MIN_WEIGHT, RP_N_LIGHTS, RP_ROWS, RP_SEPARATE_SPECULAR,
                      RP_SIZE, RP_SPECULAR, RP_SPP, RP_STRATA, RP_TWO_SIDED, S_KIND, S_NG,
                      S_OBJ, S_P, S_T, SURF_SIZE, HIT_NONE,
                      accumulate, count_shadow_rays, primary_rays, shade, shadow_rays,
                      surface_records)

CHUNK_SAMPLES = 1 << 17         # camera samples per band of rows
MAX_SIZE = 16384                # pixels per side (as the rasterizer's)
PROGRESS_AFTER_S = 1.0          # show a progress bar once a render has run this long


class _Progress:
    """A one-line progress bar on stderr, for renders longer than PROGRESS_AFTER_S, only
    when stderr is a terminal (or ``enabled=True``); ``enabled=False`` never draws."""

    def __init__(self, total, enabled):
        self.total = total
        self.t0 = time.perf_counter()
        if enabled is None:
            try:
                enabled = sys.stderr.isatty()
            except Exception:
                enabled = False
        self.enabled = bool(enabled)
        self.shown = False

    def update(self, done):
        if not self.enabled:
            return
        el = time.perf_counter() - self.t0
        if el < PROGRESS_AFTER_S or done >= self.total and not self.shown:
            return
        f = done / self.total
        bar = "#" * int(30 * f)
        left = el / f - el if f > 0 else 0.0
        sys.stderr.write(f"\rraytrace {100 * f:5.1f}% |{bar:<30}| {el:6.1f} s, ~{left:5.1f} s left ")
        sys.stderr.flush()
        self.shown = True

    def close(self):
        if self.shown:
            sys.stderr.write(f"\rraytrace 100.0% |{'#' * 30}| {time.perf_counter() - self.t0:6.1f} s"
                             + " " * 16 + "\n")
            sys.stderr.flush()


def _square(samples):
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise ValueError(f"samples must be a square number (1, 4, 9, 16, ...), got {samples!r}")
    k = int(round(math.sqrt(samples)))
    if k * k != samples:
        raise ValueError(f"samples must be a square number (1, 4, 9, 16, ...), got {samples!r}")
    return k


class Tracer:
    """Triangles through the chosen intersector plus the exact spheres and planes.

    ``trace(org, dirs, t_max)`` -> t, face (global face id or -1), u, v, aid (analytic
    row or -1); ``occluded(org, dirs, t_max)`` -> bool."""

    def __init__(self, geom, analytic_rows, n_analytic, analytic_objects, intersector):
        tri = np.flatnonzero(~np.isin(geom.fmat, np.asarray(analytic_objects, dtype=np.int64)))
        self.tri_faces = tri.astype(np.int64)
        f = geom.faces[tri]
        p = geom.p_eye
        self.triangles = make_intersector(intersector, p[f[:, 0]], p[f[:, 1]], p[f[:, 2]])
        self.rows = analytic_rows
        self.n_rows = n_analytic
        self.stats = dict(rays=0, shadow_rays=0)

    def trace(self, org, dirs, t_max):
        self.stats["rays"] += len(org)
        t, prim, u, v = self.triangles.intersect(org, dirs, t_max)
        face = np.full(len(prim), -1, np.int64)
        hit = prim >= 0
        face[hit] = self.tri_faces[prim[hit]]
        aid = np.full(len(org), -1, np.int64)
        if self.n_rows:
            intersect_analytic(self.rows, self.n_rows, org, dirs, t, aid)
        return t, face, u, v, aid

    def occluded(self, org, dirs, t_max):
        self.stats["shadow_rays"] += len(org)
        hit = self.triangles.occluded(org, dirs, t_max)
        if self.n_rows:
            occluded_analytic(self.rows, self.n_rows, org, dirs, t_max, hit)
        return hit


def prepare(scene, camera, width, height, specular="blinn", samples=1, max_depth=8,
            intersector="numba"):
    """Everything the wavefront loop needs, lowered once: a dict (see render_raytrace)."""
    from ..render import lower_scene
    k = _square(samples)
    # the faces in their order (the BVH does not need a spatial one): ids are face numbers
    geom, materials, textures, lights, n_lights, face_offsets, _ = lower_scene(
        scene, camera, width, height, spatial=False)
    eye_from_world = camera.eye_from_world
    center, radius = scene.bounds()
    near, far = camera.clip_range(center, radius)
    proj = camera.projection(width, height, near, far)
    perspective = proj[3, 3] == 0.0
    an_rows, an_objs = pack_analytic(scene, eye_from_world, face_offsets)
    tracer = Tracer(geom, an_rows, len(an_objs), an_objs, intersector)
    optics = np.zeros((max(1, len(scene.objects)), OPTICS_SIZE))
    optics[:, O_IOR] = 1.0
    for i, obj in enumerate(scene.objects):
        optics[i] = obj.material.packed_optics()
    area = pack_area_lights(scene.lights, eye_from_world)
    rows = sum(1 if int(area[i, A_KIND]) == AREA_NONE else int(area[i, A_STRATA]) ** 2
               for i in range(n_lights))
    c_eye = eye_from_world[:3, :3] @ center + eye_from_world[:3, 3]
    scale = max(radius + float(np.linalg.norm(c_eye)), 1e-6)

    params = np.zeros(RP_SIZE)
    params[RP_AMBIENT:RP_AMBIENT + 3] = scene.ambient
    params[RP_LOCAL_VIEWER] = scene.local_viewer
    params[RP_SPECULAR] = SPECULAR_MODELS[specular]
    params[RP_TWO_SIDED] = scene.two_sided
    params[RP_SEPARATE_SPECULAR] = scene.separate_specular
    if scene.fog is not None:
        params[RP_FOG_MODE] = FOG_MODES[scene.fog.mode]
        params[RP_FOG_START] = scene.fog.start
        params[RP_FOG_END] = scene.fog.end
        params[RP_FOG_DENSITY] = scene.fog.density
        params[RP_FOG_COLOR:RP_FOG_COLOR + 3] = scene.fog.color
    params[RP_BACKGROUND:RP_BACKGROUND + 4] = scene.background
    params[RP_EPS] = RAY_EPSILON * scale
    params[RP_N_LIGHTS] = n_lights
    params[RP_MAX_DEPTH] = max_depth
    params[RP_SPP] = k * k
    params[RP_STRATA] = k
    params[RP_MIN_WEIGHT] = MIN_WEIGHT
    params[RP_ROWS] = rows
    # the angle (perspective) or width (parallel) of one sample's footprint at the camera
    pix = 2.0 / (abs(proj[1, 1]) * height * k)
    return dict(geom=geom, materials=np.ascontiguousarray(materials),
                textures=pack_textures(textures),
                lights=np.ascontiguousarray(lights), area=area, optics=optics, params=params,
                tracer=tracer, face_offsets=face_offsets, inv_proj=np.linalg.inv(proj),
                origin_at_eye=bool(perspective and camera.near is None),
                use_far=camera.far is not None, k=k, width=width, height=height,
                spread=pix if perspective else 0.0, width0=0.0 if perspective else pix,
                rot=eye_from_world[:3, :3].T.copy())


def _new_rays(n):
    return dict(org=np.empty((n, 3)), dirs=np.empty((n, 3)), tmax=np.empty(n),
                keys=np.empty(n, np.uint64), pix=np.empty(n, np.int64),
                sidx=np.empty(n, np.int64), sample=np.empty(n, np.int64), cone=np.empty((n, 2)),
                w=np.ones((n, 3)), aw=np.ones(n), aux=np.ones(n, np.bool_),
                eye=np.ones(n, np.bool_))


def _waves(ctx, rays, seed_key, max_depth, acc, AUX, on_wave=None):
    """Trace a wave of rays and its descendants up to max_depth: per-sample (rgb, alpha)
    sums into acc (S, 4), the aux buffers into AUX.  on_wave(depth, rays, surf, contrib,
    live) is called after each wave (live: the slots 3 r + branch of the children)."""
    geom, params, tracer = ctx["geom"], ctx["params"], ctx["tracer"]
    G = (geom.faces, geom.vcolor, geom.vcm)
    GS = (geom.faces, geom.p_eye, geom.n_eye, ctx["optics"])
    MT = (ctx["materials"], ctx["optics"])
    TX = ctx["textures"]
    lights, area = ctx["lights"], ctx["area"]
    names = ("org", "dirs", "w", "aw", "sample", "pix", "sidx", "keys", "cone", "aux", "eye")
    for depth in range(max_depth + 1):
        N = len(rays["org"])
        if N == 0:
            break
        org, dirs, keys = rays["org"], rays["dirs"], rays["keys"]
        t, face, u, v, aid = tracer.trace(org, dirs, rays["tmax"])
        surf = np.empty((N, SURF_SIZE))
        surface_records(org, dirs, t, face, u, v, aid, geom.fmat, geom.faces, geom.p_eye,
                        geom.n_eye, geom.uv, geom.mirrored, tracer.rows, surf)
        counts = np.empty(N, np.int64)
        count_shadow_rays(dirs, surf, keys, lights, area, params, GS, counts)
        s_off = np.zeros(N + 1, np.int64)
        np.cumsum(counts, out=s_off[1:])
        S = int(s_off[-1])
        s_org = np.empty((S, 3))
        s_dir = np.empty((S, 3))
        s_tmax = np.empty(S)
        s_owner = np.empty(S, np.int64)
        s_slot = np.empty(S, np.int64)
        shadow_rays(dirs, surf, keys, lights, area, params, GS, s_off, s_org, s_dir, s_tmax,
                    s_owner, s_slot)
        occ = tracer.occluded(s_org, s_dir, s_tmax) if S else np.zeros(0, np.bool_)
        M = N * N_CHILDREN
        C = (np.empty(M, np.bool_), np.empty((M, 3)), np.empty((M, 3)), np.empty((M, 3)),
             np.empty(M), np.empty(M, np.int64), np.empty(M, np.int64), np.empty(M, np.int64),
             np.empty(M, np.uint64), np.empty((M, 2)), np.empty(M, np.bool_),
             np.empty(M, np.bool_))
        contrib = np.empty((N, 4))
        R = tuple(rays[k] for k in names)
        shade(depth, R, surf, s_off, occ, s_slot, G, MT, TX, lights, area, params, seed_key,
              contrib, C, AUX)
        accumulate(rays["sample"], contrib, acc)
        live = np.flatnonzero(C[0])
        if on_wave is not None:
            on_wave(depth, rays, surf, contrib, live)
        rays = {k: a[live] for k, a in zip(names, C[1:])}
        rays["tmax"] = np.full(len(live), np.inf)


def _aux_buffers(n):
    return (np.full(n, -1, np.int32), np.zeros((n, 3), np.float32),
            np.full(n, -np.inf, np.float32))


def _trace_band(ctx, row0, n_rows, seed_key, max_depth):
    """Trace the camera samples of rows row0 .. row0 + n_rows: per-sample (rgb, alpha)
    sums and the aux buffers of each sample's nearest opaque surface."""
    W, H, k = ctx["width"], ctx["height"], ctx["k"]
    spp = k * k
    n = n_rows * W * spp
    rays = _new_rays(n)
    primary_rays(row0, W, H, spp, k, ctx["inv_proj"], ctx["origin_at_eye"], ctx["use_far"],
                 seed_key, ctx["width0"], ctx["spread"], rays["org"], rays["dirs"],
                 rays["tmax"], rays["keys"], rays["pix"], rays["sidx"], rays["sample"],
                 rays["cone"])
    acc = np.zeros((n, 4))
    AUX = _aux_buffers(n)
    _waves(ctx, rays, seed_key, max_depth, acc, AUX)
    return (acc,) + AUX


BRANCHES = ("reflect", "transmit", "behind")


def trace_ray(scene, origin, direction, max_depth=8, specular="blinn", seed=0,
              intersector="numba"):
    """Follow one ray from ``origin`` along ``direction`` (world space) through the scene,
    as the ray tracer does, and return its ray tree: a list of dicts, parents first,

        depth, parent (index, -1 for the first ray), branch ("camera", "reflect",
        "transmit" or "behind": the continuation behind an alpha-blended surface),
        origin, direction (unit), weight (RGB throughput), and at its hit (None where
        the ray escapes): t, point, normal (the shape's outward unit normal), object
        (index in scene.objects), front (whether it hit the outward side), color
        (the RGB it adds to the pixel).

    The viewer of its lighting is the ray's origin (as for reflected rays)."""
    from ..camera import Camera
    d = np.asarray(direction, dtype=np.float64).reshape(3)
    o = np.asarray(origin, dtype=np.float64).reshape(3)
    if not (np.all(np.isfinite(d)) and np.all(np.isfinite(o)) and np.linalg.norm(d) > 0):
        raise ValueError("origin and direction must be finite, the direction non-zero")
    with numba_threads(None):
        ctx = prepare(scene, Camera(np.eye(4)), 1, 1, specular, 1, int(max_depth), intersector)
        seed_key = np.uint64(mix64(np.uint64(int(seed) % (1 << 64))))
        rays = _new_rays(1)
        rays["org"][0] = o
        rays["dirs"][0] = d / np.linalg.norm(d)
        rays["tmax"][0] = np.inf
        rays["keys"][0] = hash2(hash2(seed_key, 0), 0)
        rays["pix"][0] = 0
        rays["sidx"][0] = 0
        rays["sample"][0] = 0
        rays["cone"][0] = (0.0, 0.0)
        rays["eye"][0] = False
        nodes = []
        parents = [-1]
        branches = ["camera"]

        def on_wave(depth, rays, surf, contrib, live):
            first = len(nodes)
            for r in range(len(rays["org"])):
                s = surf[r]
                hit = int(s[S_KIND]) != HIT_NONE
                node = dict(depth=depth, parent=parents[r], branch=branches[r],
                            origin=rays["org"][r].copy(), direction=rays["dirs"][r].copy(),
                            weight=rays["w"][r].copy(), t=None, point=None, normal=None,
                            object=None, front=None, color=contrib[r, :3].copy())
                if hit:
                    node.update(t=float(s[S_T]), point=s[S_P:S_P + 3].copy(),
                                normal=s[S_NG:S_NG + 3].copy(), object=int(s[S_OBJ]),
                                front=bool(np.dot(s[S_NG:S_NG + 3], rays["dirs"][r]) < 0))
                nodes.append(node)
            parents[:] = [first + int(j) // N_CHILDREN for j in live]
            branches[:] = [BRANCHES[int(j) % N_CHILDREN] for j in live]

        _waves(ctx, rays, seed_key, int(max_depth), np.zeros((1, 4)), _aux_buffers(1), on_wave)
    return nodes


def render_raytrace(scene, camera, width, height, specular="blinn", samples=1, max_depth=8,
                    seed=0, output="linear", threads=None, intersector="numba", progress=None):
    """Whitted ray tracing of ``scene`` seen by ``camera``: a :class:`speculum.Frame`.

    The same lights, materials and local lighting equation as the rasterizer's per-pixel
    Phong shading (``render(..., shading="phong")``), plus hard shadows (point, spot and
    directional lights count only where unoccluded), soft shadows of ``RectLight`` /
    ``DiscLight``, mirror and glossy reflection, refraction (Snell, total internal
    reflection, Fresnel), translucency and Beer-Lambert absorption (``Material``'s optics
    fields), exact ``shapes.Sphere`` / ``shapes.Plane``.

    samples: a square number k^2: stratified, jittered camera samples per pixel (1: the
        pixel centre), which also stratify glossy and translucent rays; box-filtered after
        clamping each sample to [0, 1] (as the rasterizer's supersampling).
    max_depth: the longest ray path (0: camera rays only, lit and shadowed).
    seed: the image is a function of the seed (and not of ``threads``).
    intersector: "numba" (the SAH BVH) or "embree" (needs ``embreex``).
    progress: None (a bar on stderr for renders over a second, when it is a terminal),
        False (never), True (always after a second).

    Frame: ``linear`` (H, W, 4), ``depth``/``normal``/``face_id``/``object_id`` of the
    nearest opaque surface of the nearest camera sample (an exact sphere or plane reports
    the first face of its tessellation); ``frame.stats`` counts the rays traced.
    """
    from ..render import Frame, OUTPUTS
    if specular not in SPECULAR_MODELS:
        raise ValueError(f"specular must be one of {tuple(SPECULAR_MODELS)}, got {specular!r}")
    if output not in OUTPUTS:
        raise ValueError(f"output must be one of {OUTPUTS}, got {output!r}")
    if isinstance(max_depth, bool) or not isinstance(max_depth, (int, np.integer)) or max_depth < 0:
        raise ValueError(f"max_depth must be an integer >= 0, got {max_depth!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed must be an integer, got {seed!r}")
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= MAX_SIZE:
            raise ValueError(f"{name} must be an integer number of pixels in 1..{MAX_SIZE}, "
                             f"got {v!r}")
    k = _square(samples)
    t0 = time.perf_counter()
    with numba_threads(threads):
        ctx = prepare(scene, camera, width, height, specular, samples, int(max_depth), intersector)
        W, H = width, height
        spp = k * k
        seed_key = np.uint64(mix64(np.uint64(int(seed) % (1 << 64))))
        linear = np.empty((H, W, 4), np.float32)
        ids = np.full((H, W), -1, np.int32)
        normal = np.zeros((H, W, 3), np.float32)
        z_eye = np.full((H, W), -np.inf, np.float32)
        band = max(1, CHUNK_SAMPLES // (W * spp))
        bar = _Progress(H, progress)
        for row0 in range(0, H, band):
            n_rows = min(band, H - row0)
            acc, af, an, az = _trace_band(ctx, row0, n_rows, seed_key, int(max_depth))
            np.clip(acc, 0.0, 1.0, out=acc)
            rows = slice(row0, row0 + n_rows)
            linear[rows] = acc.reshape(n_rows, W, spp, 4).mean(axis=2)
            # aux: the nearest (largest z_eye) sample that saw an opaque surface
            az = np.where(af >= 0, az, -np.inf).reshape(n_rows, W, spp)
            pick = np.argmax(az, axis=2)[..., None]
            ids[rows] = np.take_along_axis(af.reshape(n_rows, W, spp), pick, 2)[..., 0]
            normal[rows] = np.take_along_axis(an.reshape(n_rows, W, spp, 3), pick[..., None],
                                              2)[:, :, 0]
            z_eye[rows] = np.take_along_axis(az, pick, 2)[..., 0]
            bar.update(row0 + n_rows)
        bar.close()
    frame = Frame(linear, ids, lambda: (normal, z_eye), ctx["face_offsets"], ctx["rot"], output)
    frame.stats = dict(ctx["tracer"].stats, seconds=time.perf_counter() - t0,
                       intersector=ctx["tracer"].triangles.name, samples=spp,
                       max_depth=int(max_depth))
    return frame
