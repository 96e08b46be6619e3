"""The Whitted integrator: what a wave of rays sees, and the next wave.

The ray tracer is a *wavefront* loop (``wavefront.py``): generate rays -> intersect ->
shade and spawn -> intersect the spawned rays ...  This module holds the shading stages,
which never call the intersector themselves (so it can be swapped):

1. :func:`surface_records`: the hit surface of every ray (point, geometric and
   interpolated normals, uv and its tangents, barycentrics), from the intersector's
   (t, triangle, u, v) or an analytic primitive;
2. :func:`shadow_rays`: the shadow rays of every hit, one per light (point, spot,
   directional) and one per stratified sample of each area light, only where the light
   can contribute (inside the spot cone, N.L > 0): counted, then written;
3. (the intersector decides which shadow rays are occluded;)
4. :func:`shade`: at each hit the *same* lighting equation as the rasterizer
   (``lighting.equation.illuminate``, with the same material row, colour material,
   two-sided rule, texture sampler and environment, colour sum and fog as
   ``shading.fragment.shade_fragment``), evaluated with a light table in which every
   light (or area-light sample) that its shadow ray found occluded has its diffuse and
   specular colours set to 0 (the light's ambient term is not shadowed); plus the
   children: mirror / glossy reflection, refraction by Snell's law (total internal
   reflection, Fresnel split) / translucent transmission, and the straight continuation
   behind a surface with alpha < 1 (as the rasterizer's blending).

Weights at a hit with reflectivity r, transparency T (``Material``):

    fresnel off:  k_r = r, k_t = T (k_r = r + T, k_t = 0 under total internal reflection)
    fresnel on:   transparent: k_r = r + T R_fresnel(cos_i, n1, n2), k_t = T (1 - R_fresnel)
                  opaque:      k_r = r + (1 - r)(1 - cos_i)^5  (Schlick with R0 = r)
    local:        the material's emission, ambient and diffuse scaled by 1 - k_r - k_t

n1 = 1 and n2 = ior entering a surface from its front, the reverse leaving it; a ray
leaving a transparent object has travelled inside it and is attenuated by Beer-Lambert,
exp(-absorption * t).  Media are not nested (glass in water is not modelled).

The viewer: for rays from the camera (and their continuations behind alpha-blended
surfaces) V is the rasterizer's (the true direction to the eye, or (0, 0, 1) without
local viewer); for reflected and refracted rays V points back along the ray (the
equation is evaluated in a frame translated to the ray's origin).

Details that keep the traced image equal to the rasterizer's where they should agree:
shadow rays of a smooth-shaded mesh start on the smooth surface the vertex normals
describe (:func:`smooth_shadow_point`), so coarse meshes do not shadow themselves in
steps near the terminator; textures are sampled with derivatives from a ray cone (the
footprint of a camera sample, widened along the path), so mipmapping works as in the
rasterizer.  Glossy and translucent rays are sampled from a Phong lobe cos^e around the
mirror / refracted direction (e = 2 / spread^2 - 2), turned back to the right side of
the surface when they fall below it; a translucent medium scatters its total internal
reflections too.  Limits: shadows are opaque (a glass sphere casts a full shadow; no
caustics), a point seen from inside a transparent object gets no direct light from
lights outside it, media are not nested, the lights themselves are invisible.
"""
import math

import numpy as np

from ..core.jit import kernel, parallel_kernel, prange
from ..lighting.attenuation import incident
from ..lighting.equation import illuminate
from ..lighting.lights import (A_CENTER, A_KIND, A_STRATA, A_U, A_V, AREA_DISC, AREA_NONE,
                               L_AMBIENT, L_DIFFUSE, L_POSITION, L_SPECULAR, LIGHT_SIZE)
from ..lighting.material import (M_ALPHA, M_AMBIENT, M_DIFFUSE, M_EMISSION, M_TEXTURE,
                                 MATERIAL_SIZE, O_ABSORPTION, O_FRESNEL, O_GLOSSINESS, O_IOR,
                                 O_REFLECTIVITY, O_TRANSLUCENCY, O_TRANSPARENCY,
                                 apply_color_material)
from ..optics.optics import fresnel_dielectric, reflect, refract
from ..shading.fog import fog_factor
from ..texture.env import apply_env
from ..texture.sampler import sample_texture
from .primitives import AN_FACE, AN_OBJECT, analytic_surface
from .sampling import concentric_disc, hash2, lobe_exponent, onb, sample2d, sample_lobe, uniform

# surface record (SURF_SIZE,) float64 per ray
S_KIND = 0          # HIT_NONE, HIT_TRIANGLE, HIT_ANALYTIC
S_T = 1
S_FACE = 2          # global face id (the ids buffer's)
S_OBJ = 3           # object index (material row)
S_P = 4             # 3: eye-space point
S_NG = 7            # 3: unit geometric normal (the winding's / the shape's outward side)
S_NS = 10           # 3: unit shading normal (interpolated; not flipped)
S_UV = 13           # 2
S_TU = 15           # 3: dP/du (eye space)
S_TV = 18           # 3: dP/dv
S_B = 21            # 3: barycentric coordinates (triangles)
SURF_SIZE = 24
HIT_NONE = 0
HIT_TRIANGLE = 1
HIT_ANALYTIC = 2

# render parameters (RP_SIZE,) float64
RP_AMBIENT = 0          # 3: scene ambient
RP_LOCAL_VIEWER = 3
RP_SPECULAR = 4         # SPECULAR_PHONG / SPECULAR_BLINN
RP_TWO_SIDED = 5
RP_SEPARATE_SPECULAR = 6
RP_FOG_MODE = 7
RP_FOG_START = 8
RP_FOG_END = 9
RP_FOG_DENSITY = 10
RP_FOG_COLOR = 11       # 3
RP_BACKGROUND = 14      # 4
RP_EPS = 18             # ray offset (scene units)
RP_N_LIGHTS = 19
RP_MAX_DEPTH = 20
RP_SPP = 21             # samples per pixel k^2
RP_STRATA = 22          # k
RP_MIN_WEIGHT = 23      # a branch below this weight is not traced
RP_ROWS = 24            # rows of the expanded light table (lights + area samples)
RP_SIZE = 25

MIN_WEIGHT = 1.0 / 1024.0       # a quarter of an 8-bit step

# dimensions of the random numbers a ray uses at its hit (sampling.uniform)
D_GLOSSY = 2            # + 8 * depth, 2 numbers
D_TRANSLUCENT = 4       # + 8 * depth, 2 numbers
D_AREA = 1024           # + 2 * (sample + 65536 * light)

# children per ray: slots 3 r + CHILD_*
CHILD_REFLECT = 0
CHILD_TRANSMIT = 1
CHILD_BEHIND = 2
N_CHILDREN = 3


# ----------------------------------------------------------------------------- surfaces
@kernel
def _triangle_surface(f, u, v, faces, p_eye, n_eye, uv, mirrored, s):
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    b0 = 1.0 - u - v
    s[S_B], s[S_B + 1], s[S_B + 2] = b0, u, v
    for c in range(3):
        s[S_P + c] = b0 * p_eye[i0, c] + u * p_eye[i1, c] + v * p_eye[i2, c]
    e1x = p_eye[i1, 0] - p_eye[i0, 0]
    e1y = p_eye[i1, 1] - p_eye[i0, 1]
    e1z = p_eye[i1, 2] - p_eye[i0, 2]
    e2x = p_eye[i2, 0] - p_eye[i0, 0]
    e2y = p_eye[i2, 1] - p_eye[i0, 1]
    e2z = p_eye[i2, 2] - p_eye[i0, 2]
    gx = e1y * e2z - e1z * e2y
    gy = e1z * e2x - e1x * e2z
    gz = e1x * e2y - e1y * e2x
    gn = math.sqrt(gx * gx + gy * gy + gz * gz)
    if mirrored[f]:                 # the transform flips handedness: the winding's normal too
        gn = -gn
    if gn != 0.0:
        gx, gy, gz = gx / gn, gy / gn, gz / gn
    s[S_NG], s[S_NG + 1], s[S_NG + 2] = gx, gy, gz
    nx = b0 * n_eye[i0, 0] + u * n_eye[i1, 0] + v * n_eye[i2, 0]
    ny = b0 * n_eye[i0, 1] + u * n_eye[i1, 1] + v * n_eye[i2, 1]
    nz = b0 * n_eye[i0, 2] + u * n_eye[i1, 2] + v * n_eye[i2, 2]
    nn = math.sqrt(nx * nx + ny * ny + nz * nz)
    if nn > 0.0:
        nx, ny, nz = nx / nn, ny / nn, nz / nn
    s[S_NS], s[S_NS + 1], s[S_NS + 2] = nx, ny, nz
    s[S_UV] = b0 * uv[i0, 0] + u * uv[i1, 0] + v * uv[i2, 0]
    s[S_UV + 1] = b0 * uv[i0, 1] + u * uv[i1, 1] + v * uv[i2, 1]
    # tangents: [e1 e2] = [Tu Tv] J with J = [[du1 du2], [dv1 dv2]]
    du1 = uv[i1, 0] - uv[i0, 0]
    dv1 = uv[i1, 1] - uv[i0, 1]
    du2 = uv[i2, 0] - uv[i0, 0]
    dv2 = uv[i2, 1] - uv[i0, 1]
    det = du1 * dv2 - du2 * dv1
    if det != 0.0:
        inv = 1.0 / det
        s[S_TU] = (e1x * dv2 - e2x * dv1) * inv
        s[S_TU + 1] = (e1y * dv2 - e2y * dv1) * inv
        s[S_TU + 2] = (e1z * dv2 - e2z * dv1) * inv
        s[S_TV] = (e2x * du1 - e1x * du2) * inv
        s[S_TV + 1] = (e2y * du1 - e1y * du2) * inv
        s[S_TV + 2] = (e2z * du1 - e1z * du2) * inv
    else:
        for c in range(6):
            s[S_TU + c] = 0.0


@parallel_kernel
def surface_records(org, dirs, t, face, u, v, aid, fobj, faces, p_eye, n_eye, uv, mirrored,
                    an_rows, surf):
    """surf (N, SURF_SIZE) <- the surface each ray hit (S_KIND = HIT_NONE on a miss).

    t, u, v (N,) and face (N,) int64 (global face id or -1) from the triangle
    intersector, aid (N,) int64 analytic row or -1 (nearer than the triangle when set);
    fobj (F,) int32: the object of each face."""
    N = org.shape[0]
    nb = (N + 255) // 256
    for blk in prange(nb):
        tmp = np.empty(14)
        for r in range(blk * 256, min(N, (blk + 1) * 256)):
            _surface_one(r, org, dirs, t, face, u, v, aid, fobj, faces, p_eye, n_eye, uv,
                         mirrored, an_rows, surf[r], tmp)


@kernel
def _surface_one(r, org, dirs, t, face, u, v, aid, fobj, faces, p_eye, n_eye, uv, mirrored,
                 an_rows, s, tmp):
    s[S_T] = t[r]
    if aid[r] >= 0:
        a = an_rows[aid[r]]
        analytic_surface(a, org[r, 0], org[r, 1], org[r, 2], dirs[r, 0], dirs[r, 1],
                         dirs[r, 2], t[r], tmp)
        s[S_KIND] = HIT_ANALYTIC
        s[S_FACE] = a[AN_FACE]
        s[S_OBJ] = a[AN_OBJECT]
        for c in range(3):
            s[S_P + c] = tmp[c]
            s[S_NG + c] = tmp[3 + c]
            s[S_NS + c] = tmp[3 + c]
            s[S_TU + c] = tmp[8 + c]
            s[S_TV + c] = tmp[11 + c]
            s[S_B + c] = 0.0
        s[S_UV] = tmp[6]
        s[S_UV + 1] = tmp[7]
    elif face[r] >= 0:
        f = face[r]
        s[S_KIND] = HIT_TRIANGLE
        s[S_FACE] = f
        s[S_OBJ] = fobj[f]
        _triangle_surface(f, u[r], v[r], faces, p_eye, n_eye, uv, mirrored, s)
        if s[S_NS] == 0.0 and s[S_NS + 1] == 0.0 and s[S_NS + 2] == 0.0:
            for c in range(3):
                s[S_NS + c] = s[S_NG + c]
    else:
        s[S_KIND] = HIT_NONE


@kernel
def lighting_side(s, dx, dy, dz, two_sided):
    """The rasterizer's facing rule at a hit: front (the ray sees the geometric normal's
    side), the side (0 front, 1 back: back material and -N, only with two-sided
    lighting), and the normal the lighting equation gets."""
    front = s[S_NG] * dx + s[S_NG + 1] * dy + s[S_NG + 2] * dz < 0.0
    side = 0 if (front or not two_sided) else 1
    sg = 1.0 if side == 0 else -1.0
    return front, side, sg * s[S_NS], sg * s[S_NS + 1], sg * s[S_NS + 2]


@kernel
def area_sample(arow, light, k, key):
    """Sample k (of m x m) of the area light with geometry row arow: a jittered point of
    stratum (k mod m, k div m) (concentric disc map for discs)."""
    m = int(arow[A_STRATA])
    dim = D_AREA + 2 * (k + 65536 * light)
    a = ((k % m) + uniform(key, dim)) / m
    b = ((k // m) + uniform(key, dim + 1)) / m
    if int(arow[A_KIND]) == AREA_DISC:
        x, y = concentric_disc(a, b)
    else:
        x, y = a - 0.5, b - 0.5
    return (arow[A_CENTER] + x * arow[A_U] + y * arow[A_V],
            arow[A_CENTER + 1] + x * arow[A_U + 1] + y * arow[A_V + 1],
            arow[A_CENTER + 2] + x * arow[A_U + 2] + y * arow[A_V + 2])


# ----------------------------------------------------------------------------- shadows
@kernel
def _emit(fill, j, px, py, pz, gx, gy, gz, lx, ly, lz, qx, qy, qz, positional, eps,
          slot, owner, s_org, s_dir, s_tmax, s_owner, s_slot):
    if not fill:
        return
    # start on the light's side of the surface
    sg = eps if gx * lx + gy * ly + gz * lz >= 0.0 else -eps
    ox, oy, oz = px + sg * gx, py + sg * gy, pz + sg * gz
    if positional:
        dx, dy, dz = qx - ox, qy - oy, qz - oz
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        if d > 0.0:
            dx, dy, dz = dx / d, dy / d, dz / d
        tmax = d * (1.0 - 1e-9) - eps          # geometry touching the light does not count
    else:
        dx, dy, dz = lx, ly, lz
        tmax = np.inf
    s_org[j, 0], s_org[j, 1], s_org[j, 2] = ox, oy, oz
    s_dir[j, 0], s_dir[j, 1], s_dir[j, 2] = dx, dy, dz
    s_tmax[j] = max(tmax, 0.0)
    s_owner[j] = owner
    s_slot[j] = slot


@kernel
def smooth_shadow_point(s, faces, p_eye, n_eye):
    """The shadow-ray origin of a triangle hit lifted onto the smooth surface that the
    interpolated normals describe (Hanika 2021, "Hacking the shadow terminator"): the
    point pushed onto each vertex's tangent plane it lies below, blended barycentrically.
    Without it a coarse mesh shadows itself in steps near the terminator, where the
    rasterizer's Phong shading (which has no shadows) is smooth."""
    px, py, pz = s[S_P], s[S_P + 1], s[S_P + 2]
    if s[S_KIND] != HIT_TRIANGLE:
        return px, py, pz
    f = int(s[S_FACE])
    qx, qy, qz = 0.0, 0.0, 0.0
    for j in range(3):
        i = faces[f, j]
        b = s[S_B + j]
        tx, ty, tz = px - p_eye[i, 0], py - p_eye[i, 1], pz - p_eye[i, 2]
        d = min(0.0, tx * n_eye[i, 0] + ty * n_eye[i, 1] + tz * n_eye[i, 2])
        qx += b * (p_eye[i, 0] + tx - d * n_eye[i, 0])
        qy += b * (p_eye[i, 1] + ty - d * n_eye[i, 1])
        qz += b * (p_eye[i, 2] + tz - d * n_eye[i, 2])
    return qx, qy, qz


@kernel
def _shadow_one(r, fill, base, dirs, surf, keys, lights, area, params, G,
                s_org, s_dir, s_tmax, s_owner, s_slot):
    s = surf[r]
    if s[S_KIND] == HIT_NONE:
        return 0
    front, side, nx, ny, nz = lighting_side(s, dirs[r, 0], dirs[r, 1], dirs[r, 2],
                                            params[RP_TWO_SIDED] != 0.0)
    px, py, pz = s[S_P], s[S_P + 1], s[S_P + 2]
    gx, gy, gz = s[S_NG], s[S_NG + 1], s[S_NG + 2]
    # seen from inside a transparent object, a light outside it reaches the point only
    # through the surface itself: no direct light (no highlights on the inner side)
    inside = (not front) and G[3][int(s[S_OBJ]), O_TRANSPARENCY] > 0.0
    # where the light is on the side the vertex normals point to, shadow rays start on
    # the smooth surface (smooth_shadow_point); the lighting still uses p
    mx, my, mz = px, py, pz
    if fill:
        mx, my, mz = smooth_shadow_point(s, G[0], G[1], G[2])
    ux, uy, uz = s[S_NS], s[S_NS + 1], s[S_NS + 2]
    eps = params[RP_EPS]
    n = 0
    slot = 0
    for i in range(int(params[RP_N_LIGHTS])):
        if int(area[i, A_KIND]) == AREA_NONE:
            lx, ly, lz, f = incident(lights[i], px, py, pz)
            if (f != 0.0 and nx * lx + ny * ly + nz * lz > 0.0
                    and not (inside and gx * lx + gy * ly + gz * lz > 0.0)):
                w = lights[i, L_POSITION + 3]
                positional = w != 0.0
                qx, qy, qz = 0.0, 0.0, 0.0
                if positional:
                    qx = lights[i, L_POSITION] / w
                    qy = lights[i, L_POSITION + 1] / w
                    qz = lights[i, L_POSITION + 2] / w
                if ux * lx + uy * ly + uz * lz > 0.0:
                    _emit(fill, base + n, mx, my, mz, gx, gy, gz, lx, ly, lz, qx, qy, qz,
                          positional, eps, slot, r, s_org, s_dir, s_tmax, s_owner, s_slot)
                else:
                    _emit(fill, base + n, px, py, pz, gx, gy, gz, lx, ly, lz, qx, qy, qz,
                          positional, eps, slot, r, s_org, s_dir, s_tmax, s_owner, s_slot)
                n += 1
            slot += 1
        else:
            m = int(area[i, A_STRATA])
            for k in range(m * m):
                qx, qy, qz = area_sample(area[i], i, k, keys[r])
                lx, ly, lz = qx - px, qy - py, qz - pz
                d = math.sqrt(lx * lx + ly * ly + lz * lz)
                if d > 0.0:
                    lx, ly, lz = lx / d, ly / d, lz / d
                    if (nx * lx + ny * ly + nz * lz > 0.0
                            and not (inside and gx * lx + gy * ly + gz * lz > 0.0)):
                        if ux * lx + uy * ly + uz * lz > 0.0:
                            _emit(fill, base + n, mx, my, mz, gx, gy, gz, lx, ly, lz, qx, qy,
                                  qz, True, eps, slot, r, s_org, s_dir, s_tmax, s_owner, s_slot)
                        else:
                            _emit(fill, base + n, px, py, pz, gx, gy, gz, lx, ly, lz, qx, qy,
                                  qz, True, eps, slot, r, s_org, s_dir, s_tmax, s_owner, s_slot)
                        n += 1
                slot += 1
    return n


@parallel_kernel
def count_shadow_rays(dirs, surf, keys, lights, area, params, G, counts):
    """counts (N,) int64 <- the number of shadow rays of each ray's hit."""
    e3 = np.empty((0, 3))
    e1 = np.empty(0)
    ei = np.empty(0, np.int64)
    for r in prange(dirs.shape[0]):
        counts[r] = _shadow_one(r, False, 0, dirs, surf, keys, lights, area, params, G,
                                e3, e3, e1, ei, ei)


@parallel_kernel
def shadow_rays(dirs, surf, keys, lights, area, params, G, offsets, s_org, s_dir, s_tmax,
                s_owner, s_slot):
    """Write the shadow rays of ray r at offsets[r]..: origin, direction, t_max, owner
    (the ray), slot (the row of the expanded light table it tests).
    G: (faces, p_eye, n_eye, optics) (:func:`smooth_shadow_point`; optics (M, OPTICS_SIZE)
    to know transparent objects)."""
    for r in prange(dirs.shape[0]):
        _shadow_one(r, True, offsets[r], dirs, surf, keys, lights, area, params, G,
                    s_org, s_dir, s_tmax, s_owner, s_slot)


# ----------------------------------------------------------------------------- shading
@kernel
def light_table(lights, area, params, key, vis, shift, ox, oy, oz, tab):
    """The expanded light table of a hit: every light, each area light split into its
    samples (point lights of 1/samples of its colours), diffuse and specular times the
    visibility vis[row] in {0, 1}; positions translated by -o when ``shift``.  Returns
    the number of rows."""
    row = 0
    for i in range(int(params[RP_N_LIGHTS])):
        if int(area[i, A_KIND]) == AREA_NONE:
            for c in range(LIGHT_SIZE):
                tab[row, c] = lights[i, c]
            row += 1
        else:
            m = int(area[i, A_STRATA])
            inv = 1.0 / (m * m)
            for k in range(m * m):
                for c in range(LIGHT_SIZE):
                    tab[row, c] = lights[i, c]
                qx, qy, qz = area_sample(area[i], i, k, key)
                tab[row, L_POSITION] = qx
                tab[row, L_POSITION + 1] = qy
                tab[row, L_POSITION + 2] = qz
                tab[row, L_POSITION + 3] = 1.0
                for c in range(3):
                    tab[row, L_AMBIENT + c] *= inv
                    tab[row, L_DIFFUSE + c] *= inv
                    tab[row, L_SPECULAR + c] *= inv
                row += 1
    for j in range(row):
        g = vis[j]
        for c in range(3):
            tab[j, L_DIFFUSE + c] *= g
            tab[j, L_SPECULAR + c] *= g
        if shift:
            w = tab[j, L_POSITION + 3]
            if w != 0.0:
                tab[j, L_POSITION] -= ox * w
                tab[j, L_POSITION + 1] -= oy * w
                tab[j, L_POSITION + 2] -= oz * w
    return row


@kernel
def _footprint_axis(bx, by, bz, dx, dy, dz, gx, gy, gz, dn, width, tux, tuy, tuz, tvx, tvy, tvz,
                    g11, g12, g22, det):
    k = (bx * gx + by * gy + bz * gz) / dn
    ax = width * (bx - k * dx)
    ay = width * (by - k * dy)
    az = width * (bz - k * dz)
    r1 = ax * tux + ay * tuy + az * tuz
    r2 = ax * tvx + ay * tvy + az * tvz
    return (g22 * r1 - g12 * r2) / det, (g11 * r2 - g12 * r1) / det


@kernel
def _footprint(s, dx, dy, dz, width):
    """Texture derivatives (ds/dx, dt/dx, ds/dy, dt/dy) of a ray cone of this width at the
    hit: two orthogonal offsets of the ray, projected along it onto the surface's plane,
    expressed in uv through the tangents dP/du, dP/dv (least squares)."""
    tux, tuy, tuz = s[S_TU], s[S_TU + 1], s[S_TU + 2]
    tvx, tvy, tvz = s[S_TV], s[S_TV + 1], s[S_TV + 2]
    g11 = tux * tux + tuy * tuy + tuz * tuz
    g12 = tux * tvx + tuy * tvy + tuz * tvz
    g22 = tvx * tvx + tvy * tvy + tvz * tvz
    det = g11 * g22 - g12 * g12
    if not (width > 0.0 and det > 0.0):
        return 0.0, 0.0, 0.0, 0.0
    gx, gy, gz = s[S_NG], s[S_NG + 1], s[S_NG + 2]
    dn = dx * gx + dy * gy + dz * gz
    if abs(dn) < 1e-3:                  # grazing: cap the stretch
        dn = 1e-3 if dn >= 0.0 else -1e-3
    b1, b2 = onb(dx, dy, dz)
    s1, t1 = _footprint_axis(b1[0], b1[1], b1[2], dx, dy, dz, gx, gy, gz, dn, width,
                             tux, tuy, tuz, tvx, tvy, tvz, g11, g12, g22, det)
    s2, t2 = _footprint_axis(b2[0], b2[1], b2[2], dx, dy, dz, gx, gy, gz, dn, width,
                             tux, tuy, tuz, tvx, tvy, tvz, g11, g12, g22, det)
    return s1, t1, s2, t2


@kernel
def _orient_out(x, y, z, gx, gy, gz, outward):
    """Reflect direction (x, y, z) about the plane of g when it is on the wrong side
    (outward: must have d.g > 0; else d.g < 0)."""
    c = x * gx + y * gy + z * gz
    if (outward and c <= 0.0) or ((not outward) and c >= 0.0):
        x, y, z = x - 2.0 * c * gx, y - 2.0 * c * gy, z - 2.0 * c * gz
    return x, y, z


@kernel
def _spawn(j, ox, oy, oz, dx, dy, dz, wr, wg, wb, aw, sample, pix, sidx, key, width, spread,
           aux, eye, C):
    (c_valid, c_org, c_dir, c_w, c_aw, c_sample, c_pix, c_sidx, c_key, c_cone, c_aux,
     c_eye) = C
    c_valid[j] = True
    c_org[j, 0], c_org[j, 1], c_org[j, 2] = ox, oy, oz
    c_dir[j, 0], c_dir[j, 1], c_dir[j, 2] = dx, dy, dz
    c_w[j, 0], c_w[j, 1], c_w[j, 2] = wr, wg, wb
    c_aw[j] = aw
    c_sample[j] = sample
    c_pix[j] = pix
    c_sidx[j] = sidx
    c_key[j] = key
    c_cone[j, 0] = width
    c_cone[j, 1] = spread
    c_aux[j] = aux
    c_eye[j] = eye


@kernel
def _shade_one(r, depth, R, surf, s_off, occluded, s_slot, G, MT, TX, lights, area, params,
               seed_key, mat, tab, vis, lit, texel, frag, out, contrib, C, AUX):
    (org, dirs, w, aw, sample, pix, sidx, keys, cone, aux, eye) = R
    (faces, vcolor, vcm) = G
    (materials, optics) = MT
    (texels, levels, tinfo, tparams) = TX
    (aux_face, aux_n, aux_z) = AUX
    c_valid = C[0]
    for j in range(N_CHILDREN):
        c_valid[N_CHILDREN * r + j] = False
    s = surf[r]
    dx, dy, dz = dirs[r, 0], dirs[r, 1], dirs[r, 2]
    wr, wg, wb = w[r, 0], w[r, 1], w[r, 2]
    if s[S_KIND] == HIT_NONE:
        contrib[r, 0] = wr * params[RP_BACKGROUND]
        contrib[r, 1] = wg * params[RP_BACKGROUND + 1]
        contrib[r, 2] = wb * params[RP_BACKGROUND + 2]
        contrib[r, 3] = aw[r] * params[RP_BACKGROUND + 3]
        return
    t = s[S_T]
    k = int(s[S_OBJ])
    front, side, nx, ny, nz = lighting_side(s, dx, dy, dz, params[RP_TWO_SIDED] != 0.0)
    px, py, pz = s[S_P], s[S_P + 1], s[S_P + 2]
    for c in range(MATERIAL_SIZE):
        mat[c] = materials[k, side, c]
    if s[S_KIND] == HIT_TRIANGLE:
        f = int(s[S_FACE])
        cm = vcm[faces[f, 0]]          # the face's colour-material code (its first vertex's)
        if cm != 0:
            b0, b1, b2 = s[S_B], s[S_B + 1], s[S_B + 2]
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            apply_color_material(mat, cm, side,
                                 b0 * vcolor[i0, 0] + b1 * vcolor[i1, 0] + b2 * vcolor[i2, 0],
                                 b0 * vcolor[i0, 1] + b1 * vcolor[i1, 1] + b2 * vcolor[i2, 1],
                                 b0 * vcolor[i0, 2] + b1 * vcolor[i1, 2] + b2 * vcolor[i2, 2],
                                 b0 * vcolor[i0, 3] + b1 * vcolor[i1, 3] + b2 * vcolor[i2, 3])

    # ---- the optics of the boundary: incident-side normals, cos_i, weights
    opt = optics[k]
    T = opt[O_TRANSPARENCY]
    Rf = opt[O_REFLECTIVITY]
    ior = opt[O_IOR]
    gx, gy, gz = s[S_NG], s[S_NG + 1], s[S_NG + 2]
    if not front:
        gx, gy, gz = -gx, -gy, -gz     # g: the geometric normal on the incident side
    sx, sy, sz = s[S_NS], s[S_NS + 1], s[S_NS + 2]
    if sx * gx + sy * gy + sz * gz < 0.0:
        sx, sy, sz = -sx, -sy, -sz
    cos_i = -(dx * sx + dy * sy + dz * sz)
    if cos_i <= 0.0:                   # the interpolated normal faces away: use the true one
        sx, sy, sz = gx, gy, gz
        cos_i = -(dx * gx + dy * gy + dz * gz)
    n1, n2 = (1.0, ior) if front else (ior, 1.0)
    eta = n1 / n2
    tir = False
    if T > 0.0:
        tir = eta * eta * (1.0 - cos_i * cos_i) >= 1.0
    if opt[O_FRESNEL] != 0.0:
        if T > 0.0:
            F = fresnel_dielectric(cos_i, n1, n2)[0]
            kr = Rf + T * F
            kt = T * (1.0 - F)
        elif Rf > 0.0:
            m5 = 1.0 - min(cos_i, 1.0)
            kr = Rf + (1.0 - Rf) * m5 * m5 * m5 * m5 * m5
            kt = 0.0
        else:
            kr = 0.0
            kt = 0.0
    else:
        kr = Rf
        kt = T
        if tir:
            kr += kt
            kt = 0.0
    wloc = max(0.0, 1.0 - kr - kt)
    if T > 0.0 and not front:          # left a medium: Beer-Lambert over the path inside
        wr *= math.exp(-opt[O_ABSORPTION] * t)
        wg *= math.exp(-opt[O_ABSORPTION + 1] * t)
        wb *= math.exp(-opt[O_ABSORPTION + 2] * t)

    # ---- the local illumination: the rasterizer's equation with shadowed lights
    if wloc != 1.0:
        for c in range(3):
            mat[M_EMISSION + c] *= wloc
            mat[M_AMBIENT + c] *= wloc
            mat[M_DIFFUSE + c] *= wloc
    rows = int(params[RP_ROWS])
    for j in range(rows):
        vis[j] = 0.0
    for q in range(s_off[r], s_off[r + 1]):
        if not occluded[q]:
            vis[s_slot[q]] = 1.0
    is_eye = eye[r]
    ox, oy, oz = org[r, 0], org[r, 1], org[r, 2]
    n_rows = light_table(lights, area, params, keys[r], vis, not is_eye, ox, oy, oz, tab)
    if is_eye:
        illuminate(px, py, pz, nx, ny, nz, mat, tab, n_rows, params[RP_AMBIENT:RP_AMBIENT + 3],
                   params[RP_LOCAL_VIEWER] != 0.0, int(params[RP_SPECULAR]), lit)
    else:
        illuminate(px - ox, py - oy, pz - oz, nx, ny, nz, mat, tab, n_rows,
                   params[RP_AMBIENT:RP_AMBIENT + 3], True, int(params[RP_SPECULAR]), lit)
    if params[RP_SEPARATE_SPECULAR] != 0.0:
        for c in range(3):
            frag[c] = min(max(lit[c], 0.0), 1.0)
            lit[3 + c] = min(max(lit[3 + c], 0.0), 1.0)
    else:
        for c in range(3):
            frag[c] = min(max(lit[c] + lit[3 + c], 0.0), 1.0)
            lit[3 + c] = 0.0
    frag[3] = min(max(mat[M_ALPHA], 0.0), 1.0)
    width = cone[r, 0] + cone[r, 1] * t
    tex = int(materials[k, side, M_TEXTURE])
    if tex >= 0:
        dsdx, dtdx, dsdy, dtdy = _footprint(s, dx, dy, dz, width)
        sample_texture(texels, levels, tinfo, tparams, tex, s[S_UV], s[S_UV + 1],
                       dsdx, dtdx, dsdy, dtdy, texel)
        apply_env(tinfo[tex, 5], tinfo[tex, 6], frag, texel, tparams[tex, 4:8], out)
    else:
        for c in range(4):
            out[c] = frag[c]
    for c in range(3):
        out[c] = min(out[c] + lit[3 + c], 1.0)
    alpha = out[3] if T == 0.0 else 1.0    # refraction replaces alpha blending

    # ---- fog over the segment: |z_eye| for camera rays (as the rasterizer), else t
    fs = 1.0
    fog_mode = int(params[RP_FOG_MODE])
    if fog_mode != 0:
        fs = fog_factor(fog_mode, abs(pz) if is_eye else t, params[RP_FOG_START],
                        params[RP_FOG_END], params[RP_FOG_DENSITY])
        for c in range(3):
            out[c] = fs * out[c] + (1.0 - fs) * params[RP_FOG_COLOR + c]
    contrib[r, 0] = wr * alpha * out[0]
    contrib[r, 1] = wg * alpha * out[1]
    contrib[r, 2] = wb * alpha * out[2]
    contrib[r, 3] = aw[r] * alpha

    if aux[r] and alpha >= 1.0:          # the nearest opaque surface of the camera sample
        q = sample[r]
        aux_face[q] = int(s[S_FACE])
        aux_n[q, 0], aux_n[q, 1], aux_n[q, 2] = s[S_NS], s[S_NS + 1], s[S_NS + 2]
        aux_z[q] = pz

    # ---- the children
    if depth >= int(params[RP_MAX_DEPTH]):
        return
    eps = params[RP_EPS]
    min_w = params[RP_MIN_WEIGHT]
    spp = int(params[RP_SPP])
    strata = int(params[RP_STRATA])
    key = keys[r]
    pkey = hash2(seed_key, pix[r])
    base = N_CHILDREN * r
    if kr > 0.0:
        cr, cg, cb = wr * alpha * kr * fs, wg * alpha * kr * fs, wb * alpha * kr * fs
        if max(cr, max(cg, cb)) > min_w:
            rx, ry, rz = reflect(dx, dy, dz, sx, sy, sz)
            gl = opt[O_GLOSSINESS]
            if tir:     # a translucent medium scatters what it reflects internally too
                gl = max(gl, opt[O_TRANSLUCENCY])
            if gl > 0.0:
                a, b = sample2d(key, pkey, sidx[r], spp, strata, D_GLOSSY + 8 * depth)
                rx, ry, rz = sample_lobe(rx, ry, rz, lobe_exponent(gl), a, b)
            rx, ry, rz = _orient_out(rx, ry, rz, gx, gy, gz, True)
            _spawn(base + CHILD_REFLECT, px + eps * gx, py + eps * gy, pz + eps * gz, rx, ry, rz,
                   cr, cg, cb, 0.0, sample[r], pix[r], sidx[r], hash2(key, 1 + CHILD_REFLECT),
                   width, cone[r, 1], False, False, C)
    if kt > 0.0:
        cr, cg, cb = wr * alpha * kt * fs, wg * alpha * kt * fs, wb * alpha * kt * fs
        if max(cr, max(cg, cb)) > min_w:
            tx, ty, tz, ok = refract(dx, dy, dz, sx, sy, sz, eta)
            if ok:
                tl = opt[O_TRANSLUCENCY]
                if tl > 0.0:
                    a, b = sample2d(key, pkey, sidx[r], spp, strata, D_TRANSLUCENT + 8 * depth)
                    tx, ty, tz = sample_lobe(tx, ty, tz, lobe_exponent(tl), a, b)
                tx, ty, tz = _orient_out(tx, ty, tz, gx, gy, gz, False)
                _spawn(base + CHILD_TRANSMIT, px - eps * gx, py - eps * gy, pz - eps * gz,
                       tx, ty, tz, cr, cg, cb, 0.0, sample[r], pix[r], sidx[r],
                       hash2(key, 1 + CHILD_TRANSMIT), width, cone[r, 1], False, False, C)
    if alpha < 1.0:
        g = 1.0 if is_eye else fs
        cr, cg, cb = wr * (1.0 - alpha) * g, wg * (1.0 - alpha) * g, wb * (1.0 - alpha) * g
        if max(cr, max(cg, cb)) > min_w or aux[r]:
            _spawn(base + CHILD_BEHIND, px - eps * gx, py - eps * gy, pz - eps * gz, dx, dy, dz,
                   cr, cg, cb, aw[r] * (1.0 - alpha), sample[r], pix[r], sidx[r],
                   hash2(key, 1 + CHILD_BEHIND), width, cone[r, 1], aux[r], is_eye, C)


@parallel_kernel
def shade(depth, R, surf, s_off, occluded, s_slot, G, MT, TX, lights, area, params, seed_key,
          contrib, C, AUX):
    """Shade every ray's hit: contrib (N, 4) <- its weighted colour and coverage; the
    children into the slots 3 r + CHILD_* of C (c_valid False where none)."""
    N = surf.shape[0]
    rows = max(1, int(params[RP_ROWS]))
    nb = (N + 63) // 64
    for blk in prange(nb):
        mat = np.empty(MATERIAL_SIZE)
        tab = np.empty((rows, LIGHT_SIZE))
        vis = np.empty(rows)
        lit = np.empty(6)
        texel = np.empty(4)
        frag = np.empty(4)
        out = np.empty(4)
        for r in range(blk * 64, min(N, (blk + 1) * 64)):
            _shade_one(r, depth, R, surf, s_off, occluded, s_slot, G, MT, TX, lights, area,
                       params, seed_key, mat, tab, vis, lit, texel, frag, out, contrib, C, AUX)


@kernel
def accumulate(sample, contrib, acc):
    """acc[sample[r]] += contrib[r], in ray order (serial: deterministic sums)."""
    for r in range(sample.shape[0]):
        q = sample[r]
        for c in range(4):
            acc[q, c] += contrib[r, c]


@parallel_kernel
def primary_rays(row0, W, H, spp, k, inv_proj, origin_at_eye, use_far, seed_key, width0,
                 spread, org, dirs, tmax, keys, pix, sidx, sample, cone):
    """The camera rays of image rows row0.. (top row first): spp = k^2 per pixel, in a
    k x k grid jittered per cell (the pixel centre when spp = 1), through the inverse
    projection inv_proj (4, 4).  Origins at the eye (perspective, near not given) or on the
    near plane; t_max at the far plane when use_far, else inf."""
    N = org.shape[0]
    for q in prange(N):
        s = q % spp
        pl = q // spp
        row = row0 + pl // W
        col = pl % W
        p = row * W + col
        pk = hash2(seed_key, p)
        key = hash2(pk, s)
        if spp == 1:
            fx, fy = 0.5, 0.5
        else:
            fx = ((s % k) + uniform(key, 0)) / k
            fy = ((s // k) + uniform(key, 1)) / k
        xn = 2.0 * (col + fx) / W - 1.0
        yn = 2.0 * ((H - 1 - row) + fy) / H - 1.0      # window y is up
        # the pixel's points on the near (z_ndc = -1) and far (+1) planes, in eye space
        aw_ = inv_proj[3, 0] * xn + inv_proj[3, 1] * yn - inv_proj[3, 2] + inv_proj[3, 3]
        bw_ = inv_proj[3, 0] * xn + inv_proj[3, 1] * yn + inv_proj[3, 2] + inv_proj[3, 3]
        nx = (inv_proj[0, 0] * xn + inv_proj[0, 1] * yn - inv_proj[0, 2] + inv_proj[0, 3]) / aw_
        ny = (inv_proj[1, 0] * xn + inv_proj[1, 1] * yn - inv_proj[1, 2] + inv_proj[1, 3]) / aw_
        nz = (inv_proj[2, 0] * xn + inv_proj[2, 1] * yn - inv_proj[2, 2] + inv_proj[2, 3]) / aw_
        fx3 = (inv_proj[0, 0] * xn + inv_proj[0, 1] * yn + inv_proj[0, 2] + inv_proj[0, 3]) / bw_
        fy3 = (inv_proj[1, 0] * xn + inv_proj[1, 1] * yn + inv_proj[1, 2] + inv_proj[1, 3]) / bw_
        fz3 = (inv_proj[2, 0] * xn + inv_proj[2, 1] * yn + inv_proj[2, 2] + inv_proj[2, 3]) / bw_
        dx, dy, dz = fx3 - nx, fy3 - ny, fz3 - nz
        dn = math.sqrt(dx * dx + dy * dy + dz * dz)
        dx, dy, dz = dx / dn, dy / dn, dz / dn
        if origin_at_eye:
            ox, oy, oz = 0.0, 0.0, 0.0
        else:
            ox, oy, oz = nx, ny, nz
        org[q, 0], org[q, 1], org[q, 2] = ox, oy, oz
        dirs[q, 0], dirs[q, 1], dirs[q, 2] = dx, dy, dz
        if use_far:
            tmax[q] = math.sqrt((fx3 - ox) ** 2 + (fy3 - oy) ** 2 + (fz3 - oz) ** 2)
        else:
            tmax[q] = np.inf
        keys[q] = key
        pix[q] = p
        sidx[q] = s
        sample[q] = q
        cone[q, 0] = width0 + spread * math.sqrt(ox * ox + oy * oy + oz * oz)
        cone[q, 1] = spread
