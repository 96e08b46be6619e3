"""The ray tracer: closed forms first (reflection, the lateral shift through a slab, total
internal reflection at the critical angle, the Fresnel split, Beer-Lambert, hard shadows
and the penumbra of an area light by similar triangles), then agreement with the
rasterizer's per-pixel Phong shading (same local model), the BVH against brute force
(and Embree when installed), determinism, and the API around it."""
import math

import numpy as np
import pytest

import speculum as sp
from speculum.lighting.lights import pack_lights
from speculum.optics import fresnel_dielectric
from speculum.raytrace import (BVH, embree_available, intersect_brute, make_intersector,
                               render_raytrace, trace_ray)
from speculum.raytrace import wavefront
from speculum.raytrace.sampling import lobe_exponent, sample_lobe

GLASS = dict(diffuse=0.0, ambient=0.0, specular=0.0, transparency=1.0, ior=1.5)


def _top_view(x0, x1, z0, z1, height=5.0):
    """Orthographic camera looking straight down (-y) at the rectangle [x0, x1] x [z0, z1]
    of the floor, image x along +x and image rows along +z."""
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    eye_from_world = sp.look_at((cx, height, cz), (cx, 0.0, cz), (0.0, 0.0, -1.0))
    hx, hz = (x1 - x0) / 2, (z1 - z0) / 2
    return sp.Camera.ortho(-hx, hx, -hz, hz, 0.1, 2 * height, eye_from_world=eye_from_world)


def _children(nodes, i):
    return {n["branch"]: n for n in nodes if n["parent"] == i}


# ------------------------------------------------------------------- ray optics, traced
def test_law_of_reflection_traced():
    scene = sp.Scene()
    scene.add(sp.shapes.Plane((0, 0, 0), (0, 1, 0)), sp.Material(reflectivity=1.0))
    for theta in (10.0, 37.0, 80.0):
        t = math.radians(theta)
        d = np.array([math.sin(t), -math.cos(t), 0.3 * math.sin(t)])
        d /= np.linalg.norm(d)
        nodes = trace_ray(scene, -2.0 * d + [0.1, 0, 0.2], d, max_depth=1)
        r = _children(nodes, 0)["reflect"]
        n = np.array([0.0, 1.0, 0.0])
        assert np.dot(r["direction"], n) == pytest.approx(-np.dot(d, n), abs=1e-12)
        assert np.dot(np.cross(d, n), r["direction"]) == pytest.approx(0.0, abs=1e-12)
        np.testing.assert_allclose(r["weight"], 1.0)


def _slab_scenes(d):
    """A glass slab of thickness d below y = 0: two exact planes, and a thin box mesh."""
    two_planes = sp.Scene()
    two_planes.add(sp.shapes.Plane((0, 0, 0), (0, 1, 0), size=4.0), sp.Material(**GLASS))
    two_planes.add(sp.shapes.Plane((0, -d, 0), (0, -1, 0), size=4.0), sp.Material(**GLASS))
    box = sp.Scene()
    box.add(sp.shapes.cube(1.0), sp.Material(**GLASS),
            transform=sp.translate(0, -d / 2, 0) @ sp.scale(4.0, d, 4.0))
    return {"two planes": two_planes, "box mesh": box}


@pytest.mark.parametrize("kind", ["two planes", "box mesh"])
@pytest.mark.parametrize("theta_deg", [0.0, 20.0, 45.0, 70.0])
def test_lateral_shift_through_a_slab(kind, theta_deg):
    """A ray through a parallel slab leaves parallel to itself, shifted sideways by
    d sin(theta - theta_t) / cos(theta_t), with sin(theta) = n sin(theta_t)."""
    d, n = 0.5, 1.5
    scene = _slab_scenes(d)[kind]
    th = math.radians(theta_deg)
    direction = np.array([math.sin(th), -math.cos(th), 0.0])
    origin = np.array([0.1, 0.0, 0.27]) - 2.0 * direction
    nodes = trace_ray(scene, origin, direction, max_depth=3)
    inside = _children(nodes, 0)["transmit"]
    out = _children(nodes, nodes.index(inside))["transmit"]
    np.testing.assert_allclose(out["direction"], direction, atol=1e-12)   # parallel
    exit_point = inside["point"]
    assert exit_point[1] == pytest.approx(-d, abs=1e-9)
    v = exit_point - origin
    shift = np.linalg.norm(v - np.dot(v, direction) * direction)
    tt = math.asin(math.sin(th) / n)
    # exact up to the ray epsilon: spawned rays start that far off their surface
    assert shift == pytest.approx(d * math.sin(th - tt) / math.cos(tt), abs=2e-5)
    # Snell inside the slab
    sin_t = np.linalg.norm(np.cross(inside["direction"], [0.0, 1.0, 0.0]))
    assert sin_t == pytest.approx(math.sin(th) / n, abs=1e-12)


@pytest.mark.parametrize("fresnel", [False, True])
@pytest.mark.parametrize("kind", ["two planes", "box mesh"])
def test_total_internal_reflection_at_the_critical_angle(kind, fresnel):
    d, n = 0.5, 1.5
    scene = _slab_scenes(d)[kind]
    for obj in scene.objects:
        obj.material = obj.back_material = obj.material.copy(fresnel=fresnel)
    tc = math.degrees(math.asin(1.0 / n))
    for delta, tir in ((-0.2, False), (0.2, True)):
        th = math.radians(tc + delta)
        direction = np.array([math.sin(th), math.cos(th), 0.0])     # upwards, inside
        nodes = trace_ray(scene, (0.0, -d / 2, 0.0), direction, max_depth=1)
        assert nodes[0]["front"] is False                           # leaving the glass
        kids = _children(nodes, 0)
        if tir:
            assert set(kids) == {"reflect"}
            np.testing.assert_allclose(kids["reflect"]["weight"], 1.0)
            assert kids["reflect"]["direction"][1] == pytest.approx(-math.cos(th))
        else:
            assert "transmit" in kids
            # just below the critical angle the transmitted ray grazes the surface
            assert kids["transmit"]["direction"][1] < 0.2


def test_fresnel_split_of_a_glass_surface():
    scene = sp.Scene()
    scene.add(sp.shapes.Plane((0, 0, 0), (0, 1, 0)), sp.Material(**GLASS, fresnel=True))
    for theta in (0.0, 45.0, 80.0):
        th = math.radians(theta)
        direction = np.array([math.sin(th), -math.cos(th), 0.0])
        kids = _children(trace_ray(scene, -direction, direction, max_depth=1), 0)
        F = fresnel_dielectric(math.cos(th), 1.0, 1.5)[0]
        np.testing.assert_allclose(kids["reflect"]["weight"], F, rtol=1e-12)
        np.testing.assert_allclose(kids["transmit"]["weight"], 1.0 - F, rtol=1e-12)


def test_beer_lambert_through_a_slab():
    """White background seen through a clear slab of thickness d with absorption sigma
    (normal incidence, constant weights): exp(-sigma d) per channel."""
    d = 0.8
    sigma = np.array([0.2, 0.9, 2.5])
    scene = sp.Scene(ambient=0.0, background=(1.0, 1.0, 1.0))
    scene.add(sp.shapes.cube(1.0), sp.Material(**GLASS, absorption=sigma),
              transform=sp.scale(4.0, 4.0, d))
    cam = sp.Camera.ortho(-1, 1, -1, 1, 0.1, 10,
                          eye_from_world=sp.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)))
    frame = render_raytrace(scene, cam, 10, 10, max_depth=4)
    np.testing.assert_allclose(frame.linear[3, 5, :3], np.exp(-sigma * d), rtol=1e-4)
    # the same through the ray tree
    nodes = trace_ray(scene, (0.1, 0.3, 3.0), (0.0, 0.0, -1.0), max_depth=3)
    out = _children(nodes, nodes.index(_children(nodes, 0)["transmit"]))["transmit"]
    np.testing.assert_allclose(out["weight"], np.exp(-sigma * d), rtol=1e-4)


# ------------------------------------------------------------------- same local model
def _sphere_scene(fog=None, mesh=True):
    scene = sp.Scene(ambient=(0.2, 0.2, 0.2), fog=fog)
    mat = sp.Material(diffuse=(0.8, 0.3, 0.2), ambient=(0.5, 0.4, 0.3), specular=0.6,
                      shininess=30)
    scene.add(sp.shapes.sphere(1.0, stacks=12, slices=16) if mesh else sp.shapes.Sphere((0, 0, 0), 1.0),
              mat)
    scene.add(sp.PointLight(position=(4.0, 1.5, 1.0), attenuation=(1.0, 0.05, 0.0)))
    scene.add(sp.SpotLight(position=(-3, 3, 4), direction=(3, -3, -4), cutoff=20, exponent=3,
                           intensity=0.5, ambient=0.1))
    return scene


def _interior(mask):
    """The mask eroded by one pixel (pixels whose 4 neighbours are in the mask too)."""
    m = mask.copy()
    m[1:] &= mask[:-1]
    m[:-1] &= mask[1:]
    m[:, 1:] &= mask[:, :-1]
    m[:, :-1] &= mask[:, 1:]
    m[0] = m[-1] = False
    m[:, 0] = m[:, -1] = False
    return m


@pytest.mark.parametrize("specular", ["blinn", "phong"])
@pytest.mark.parametrize("fog", [None, sp.Fog("linear", color=(0.5, 0.6, 0.7), start=2, end=7)])
def test_diffuse_sphere_equals_raster_phong(specular, fog):
    """A lone tessellated sphere: the traced image is the rasterizer's per-pixel Phong
    image (same triangles, same interpolated normals, same equation), and with no other
    object nothing casts a shadow; compared away from the silhouette."""
    scene = _sphere_scene(fog)
    cam = sp.Camera.look_at(eye=(0.3, 0.5, 4.0))
    traced = sp.render(scene, cam, 96, 80, method="raytrace", specular=specular)
    raster = sp.render(scene, cam, 96, 80, shading="phong", specular=specular)
    inside = _interior((raster.object_id == 0) & (traced.object_id == 0))
    assert inside.sum() > 1000
    diff = np.abs(traced.linear[..., :3] - raster.linear[..., :3]).max(-1)[inside]
    assert diff.max() < 1.0 / 255
    assert diff.mean() < 1e-4
    np.testing.assert_array_equal(traced.face_id[inside], raster.face_id[inside])
    np.testing.assert_allclose(traced.depth[inside], raster.depth[inside], rtol=1e-5)
    np.testing.assert_allclose(traced.normal[inside], raster.normal[inside], atol=1e-3)
    outside = (raster.object_id < 0) & (traced.object_id < 0)
    np.testing.assert_array_equal(traced.linear[outside], raster.linear[outside])


def test_exact_sphere_close_to_fine_tessellation_and_its_depth():
    scene = _sphere_scene(mesh=False)
    cam = sp.Camera.look_at(eye=(0.0, 0.0, 5.0))
    traced = sp.render(scene, cam, 65, 65, method="raytrace")
    assert traced.depth[32, 32] == pytest.approx(4.0, abs=1e-6)      # the exact surface
    assert traced.object_id[32, 32] == 0 and traced.face_id[32, 32] == 0
    raster = sp.render(scene, cam, 65, 65)                           # its tessellation
    inside = _interior((raster.object_id == 0) & (traced.object_id == 0))
    diff = np.abs(traced.linear[..., :3] - raster.linear[..., :3]).max(-1)[inside]
    assert diff.mean() < 0.01 and diff.max() < 0.06


def test_two_sided_lighting_and_vertex_colours_as_the_rasterizer():
    """Back faces with two-sided lighting (back material, -N) and colour material from
    vertex colours: the same rules at the traced hits as in the rasterizer."""
    sphere = sp.shapes.sphere(1.0, stacks=10, slices=12)
    rng = np.random.default_rng(0)
    sphere.colors = np.concatenate([rng.uniform(0.2, 1.0, (sphere.n_vertices, 3)),
                                    np.ones((sphere.n_vertices, 1))], axis=1)
    for two_sided in (False, True):
        scene = sp.Scene(two_sided=two_sided, ambient=0.3)
        scene.add(sphere, sp.Material(specular=0.4, shininess=20), transform=sp.translate(-1.2, 0, 0))
        # a sheet seen from behind (its normal points away from the camera), lit from behind too
        scene.add(sp.shapes.plane(1.5, 1.5), sp.Material(diffuse=(0.9, 0.9, 0.2)),
                  back_material=sp.Material(diffuse=(0.2, 0.3, 0.9)),
                  transform=sp.translate(1.2, 0, 0) @ sp.rotate(-90, (1, 0, 0)))
        scene.add(sp.PointLight(position=(0.5, 0.5, 4.0)))
        cam = sp.Camera.look_at(eye=(0, 0, 4.5))
        traced = sp.render(scene, cam, 80, 40, method="raytrace")
        raster = sp.render(scene, cam, 80, 40)
        both = _interior((raster.object_id >= 0) & (traced.object_id == raster.object_id))
        assert both.sum() > 400
        diff = np.abs(traced.linear[..., :3] - raster.linear[..., :3]).max(-1)[both]
        assert diff.max() < 1.0 / 255


def test_textured_plane_equals_raster():
    img = (np.indices((8, 8)).sum(0) % 2)[..., None] * np.array([0.9, 0.8, 0.1]) + 0.05
    tex = sp.Texture(img.astype(np.float32), filter="nearest")
    scene = sp.Scene()
    scene.add(sp.shapes.plane(4.0, 4.0), sp.Material(diffuse=1.0, texture=tex))
    scene.add(sp.PointLight(position=(1, 3, 1)))
    cam = sp.Camera.look_at(eye=(0.0, 2.0, 3.0), target=(0, 0, 0))
    traced = sp.render(scene, cam, 80, 60, method="raytrace")
    raster = sp.render(scene, cam, 80, 60)
    both = _interior((raster.object_id == 0) & (traced.object_id == 0))
    diff = np.abs(traced.linear[..., :3] - raster.linear[..., :3]).max(-1)[both]
    assert (diff < 1.0 / 255).mean() > 0.97           # all but texel boundaries


def test_alpha_blending_as_the_rasterizer():
    """Unlit (emission-only) squares: an alpha 0.5 one in front of an opaque one, over a
    transparent background: the traced continuation behind alpha < 1 blends as GL."""
    scene = sp.Scene(ambient=0.0, background=(0.0, 0.0, 0.0, 0.0))
    scene.add(sp.shapes.plane(2.0, 2.0), sp.Material(emission=(0.2, 0.4, 0.6), diffuse=0),
              transform=sp.translate(0.5, 0, -1) @ sp.rotate(90, (1, 0, 0)))
    scene.add(sp.shapes.plane(2.0, 2.0), sp.Material(emission=(1.0, 0.2, 0.0), diffuse=0, alpha=0.5),
              transform=sp.translate(-0.5, 0, 0) @ sp.rotate(90, (1, 0, 0)))
    cam = sp.Camera.look_at(eye=(0, 0, 5), fovy=50)
    traced = sp.render(scene, cam, 64, 48, method="raytrace")
    raster = sp.render(scene, cam, 64, 48)
    np.testing.assert_allclose(traced.linear[2:-2, 2:-2], raster.linear[2:-2, 2:-2], atol=1e-6)
    assert traced.alpha[24, 4] == 0.0                       # background
    np.testing.assert_array_equal(traced.object_id, raster.object_id)  # the opaque one


# ------------------------------------------------------------------- shadows
def test_point_behind_a_sphere_gets_only_ambient():
    """Point light at (3, 4, 0), sphere at (0, 1, 0): the floor point (-1, 0, 0) is on the
    line from the light through the centre, so only the ambient terms reach it."""
    scene = sp.Scene(ambient=(0.25, 0.25, 0.25))
    floor = sp.Material(diffuse=0.7, ambient=0.6)
    scene.add(sp.shapes.Plane((0, 0, 0), (0, 1, 0)), floor)
    scene.add(sp.shapes.Sphere((0, 1, 0), 0.5), sp.Material())
    scene.add(sp.PointLight(position=(3, 4, 0), ambient=0.1))
    cam = _top_view(-2, 2, -2, 2)
    traced = render_raytrace(scene, cam, 64, 64)
    raster = sp.render(scene, cam, 64, 64)
    shadowed = traced.linear[31:33, 15:17, :3]
    np.testing.assert_allclose(shadowed, 0.6 * (0.25 + 0.1), atol=1e-6)
    assert raster.linear[31, 15, 0] > 0.5                   # the rasterizer has no shadows
    # a floor point that sees the light is lit exactly as the rasterizer lights it
    np.testing.assert_allclose(traced.linear[10, 58], raster.linear[10, 58], atol=1e-6)


@pytest.mark.parametrize("light", ["rect", "disc"])
def test_penumbra_width_by_similar_triangles(light):
    """An area light of width w at height H over an occluder edge at height h casts a
    penumbra w h / (H - h) wide on the floor, centred where the line from the light's
    centre over the edge meets it; visibility rises linearly across it (rect)."""
    H, h, w, xc = 3.0, 1.0, 0.5, -2.0
    if light == "rect":
        lamp = sp.RectLight(center=(xc, H, 0), u=(w, 0, 0), v=(0, 0, w), samples=256)
    else:
        lamp = sp.DiscLight(center=(xc, H, 0), normal=(0, -1, 0), radius=w / 2, samples=256)

    def scene(occluded):
        s = sp.Scene(ambient=0.0)
        s.add(sp.shapes.Plane((0, 0, 0), (0, 1, 0)), sp.Material(diffuse=1.0, ambient=0.0))
        if occluded:      # a square at height h over x in [-4, 0]
            s.add(sp.shapes.plane(4.0, 4.0), sp.Material(), transform=sp.translate(-2, h, 0))
        s.add(lamp)
        return s

    centre = 0.0 + (0.0 - xc) * h / (H - h)
    cam = _top_view(centre - 0.5, centre + 0.5, -0.01, 0.01)
    W = 200
    lit = render_raytrace(scene(True), cam, W, 2).linear[:, :, 0].mean(0)
    free = render_raytrace(scene(False), cam, W, 2).linear[:, :, 0].mean(0)
    vis = lit / free
    x = centre - 0.5 + (np.arange(W) + 0.5) / W
    p = w * h / (H - h)
    assert np.all(vis[x < centre - p / 2 - 0.01] == 0.0)                 # umbra
    assert np.all(vis[x > centre + p / 2 + 0.01] == 1.0)                 # fully lit
    x10 = np.interp(0.1, vis, x)
    x90 = np.interp(0.9, vis, x)
    x50 = np.interp(0.5, vis, x)
    assert x50 == pytest.approx(centre, abs=0.01)
    if light == "rect":   # linear ramp: the 10-90 % width is 0.8 p
        assert (x90 - x10) / 0.8 == pytest.approx(p, rel=0.08)
    else:                 # a disc: the visible part is a circular segment, (10-90 %) ~ 0.69 p
        seg = lambda y: (math.acos(y) - y * math.sqrt(1 - y * y)) / math.pi   # area beyond y
        y10 = _solve(lambda y: seg(y) - 0.1)
        assert (x90 - x10) == pytest.approx(p * y10, rel=0.08)
    assert np.all(np.diff(vis[(x > x10 - 0.02) & (x < x90 + 0.02)]) > -0.02)


def _solve(f, lo=0.0, hi=1.0):
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if f(lo) * f(mid) <= 0 else (mid, hi)
    return (lo + hi) / 2


# ------------------------------------------------------------------- reflection chains
def test_mirror_reflects_an_emitter_and_max_depth():
    """A half mirror (reflectivity 0.5, no local colour) at z = 0 facing an orthographic
    camera at z = 3 shows 0.5 x the emission of a sphere behind the camera; with
    max_depth 0, only its (black) local colour."""
    scene = sp.Scene(ambient=0.0)
    scene.add(sp.shapes.Plane((0, 0, 0), (0, 0, 1)),
              sp.Material(diffuse=0.0, ambient=0.0, reflectivity=0.5))
    scene.add(sp.shapes.Sphere((0, 0.5, 4.0), 0.2), sp.Material(emission=(0.8, 0.6, 0.2), diffuse=0))
    cam = sp.Camera.ortho(-0.3, 0.3, -0.3, 0.3, 0.1, 20,
                          eye_from_world=sp.look_at((0, 0.5, 3.0), (0, 0.5, 2.0), (0, 1, 0)))
    one = render_raytrace(scene, cam, 9, 9, max_depth=1)
    zero = render_raytrace(scene, cam, 9, 9, max_depth=0)
    np.testing.assert_allclose(one.linear[4, 4, :3], [0.4, 0.3, 0.1], atol=1e-9)
    np.testing.assert_allclose(zero.linear[4, 4, :3], 0.0, atol=1e-12)
    assert one.object_id[4, 4] == 0                 # the mirror is the surface seen there


@pytest.mark.parametrize("spread", ["glossiness", "translucency"])
def test_spread_blurs_a_sharp_edge(spread):
    """An emissive half-plane's edge, seen in a mirror (glossiness) or through a clear
    sheet (translucency), sharp at 0 and spread over more pixels as the spread grows."""
    def width(amount):
        scene = sp.Scene(ambient=0.0)
        wall = sp.Material(emission=1.0, diffuse=0.0)
        if spread == "glossiness":
            scene.add(sp.shapes.Plane((0, 0, 0), (0, 0, 1)),
                      sp.Material(diffuse=0, ambient=0, reflectivity=1.0, glossiness=amount))
            scene.add(sp.shapes.plane(4, 4), wall,
                      transform=sp.translate(-2, 0, 3) @ sp.rotate(-90, (1, 0, 0)))
            eye_from_world = sp.look_at((0, 0, 1.0), (0, 0, 0), (0, 1, 0))
        else:
            scene.add(sp.shapes.plane(4, 4), sp.Material(diffuse=0, ambient=0, transparency=1.0,
                                                         translucency=amount),
                      transform=sp.translate(0, 0, 0.5) @ sp.rotate(90, (1, 0, 0)))
            scene.add(sp.shapes.plane(4, 4), wall,
                      transform=sp.translate(-2, 0, -1) @ sp.rotate(90, (1, 0, 0)))
            eye_from_world = sp.look_at((0, 0, 1.0), (0, 0, 0), (0, 1, 0))
        cam = sp.Camera.ortho(-0.5, 0.5, -0.02, 0.02, 0.01, 10, eye_from_world=eye_from_world)
        row = render_raytrace(scene, cam, 100, 4, samples=16, max_depth=3).linear[:, :, 0].mean(0)
        return int(np.sum((row > 0.05) & (row < 0.95)))
    w0, w1, w2 = width(0.0), width(0.05), width(0.15)
    assert w0 <= 2
    assert w0 < w1 < w2


def test_lobe_sampling_closed_form():
    """cos(alpha)^e lobe: E[cos alpha] = (e + 1) / (e + 2)."""
    rng = np.random.default_rng(3)
    for g in (0.1, 0.3, 0.7):
        e = lobe_exponent(g)
        axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
        c = [np.dot(sample_lobe(*axis, e, a, b), axis) for a, b in rng.random((4000, 2))]
        assert np.mean(c) == pytest.approx((e + 1) / (e + 2), abs=0.01)
        d = np.array(sample_lobe(*axis, e, 0.3, 0.6))
        assert np.linalg.norm(d) == pytest.approx(1.0)


# ------------------------------------------------------------------- BVH and intersectors
def _soup(n=400, seed=1):
    rng = np.random.default_rng(seed)
    c = rng.uniform(-1, 1, (n, 1, 3))
    v = c + rng.normal(scale=0.15, size=(n, 3, 3))
    return v[:, 0], v[:, 1], v[:, 2]


def _random_rays(n=3000, seed=2):
    rng = np.random.default_rng(seed)
    o = rng.uniform(-2, 2, (n, 3))
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    tmax = np.where(rng.random(n) < 0.3, rng.uniform(0.1, 3, n), np.inf)
    return o, d, tmax


def test_bvh_matches_brute_force():
    v0, v1, v2 = _soup()
    o, d, tmax = _random_rays()
    bvh = BVH(v0, v1, v2)
    t, prim, u, v = bvh.intersect(o, d, tmax)
    tb, pb, ub, vb = intersect_brute(v0, v1, v2, o, d, tmax)
    assert (pb >= 0).mean() > 0.1
    np.testing.assert_array_equal(prim, pb)
    np.testing.assert_allclose(t, tb)
    np.testing.assert_allclose(u, ub)
    np.testing.assert_allclose(v, vb)
    np.testing.assert_array_equal(bvh.occluded(o, d, tmax), pb >= 0)
    # a leaf holds few triangles and the tree is not degenerate
    assert bvh.depth() < 40


def test_bvh_edge_cases():
    empty = BVH(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))
    t, prim, _, _ = empty.intersect(np.zeros((2, 3)), np.tile([0, 0, 1.0], (2, 1)), np.full(2, 5.0))
    assert list(prim) == [-1, -1] and list(t) == [5.0, 5.0]
    # many identical triangles (centroids cannot be split) and axis-parallel rays
    tri = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    bvh = BVH(np.tile(tri[0], (50, 1)), np.tile(tri[1], (50, 1)), np.tile(tri[2], (50, 1)))
    t, prim, u, v = bvh.intersect(np.array([[0.2, 0.2, 1.0]]), np.array([[0, 0, -1.0]]),
                                  np.array([np.inf]))
    assert prim[0] >= 0 and t[0] == pytest.approx(1.0) and (u[0], v[0]) == pytest.approx((0.2, 0.2))


@pytest.mark.skipif(not embree_available(), reason="embreex is not installed")
def test_embree_gives_the_same_hits():
    v0, v1, v2 = _soup()
    o, d, tmax = _random_rays()
    a = make_intersector("numba", v0, v1, v2)
    b = make_intersector("embree", v0, v1, v2)
    ta, pa, ua, va = a.intersect(o, d, tmax)
    tb, pb, ub, vb = b.intersect(o, d, tmax)
    assert (pa == pb).mean() > 0.998              # float32 vs float64 at grazing edges
    same = (pa == pb) & (pa >= 0)
    np.testing.assert_allclose(tb[same], ta[same], rtol=1e-4, atol=1e-5)
    np.testing.assert_allclose(ub[same], ua[same], atol=1e-4)
    assert (a.occluded(o, d, tmax) == b.occluded(o, d, tmax)).mean() > 0.998
    # and the same image
    scene = _sphere_scene()
    scene.add(sp.shapes.plane(6, 6), sp.Material(), transform=sp.translate(0, -1, 0))
    cam = sp.Camera.look_at(eye=(0.3, 1.5, 4.0))
    fa = render_raytrace(scene, cam, 48, 40, intersector="numba")
    fb = render_raytrace(scene, cam, 48, 40, intersector="embree")
    assert (np.abs(fa.linear - fb.linear).max(-1) < 1.0 / 255).mean() > 0.99


def test_unknown_intersector():
    with pytest.raises(ValueError, match="intersector"):
        render_raytrace(sp.Scene(), sp.Camera.look_at(), 4, 4, intersector="optix")


# ------------------------------------------------------------------- determinism
def _busy_scene():
    scene = sp.Scene(ambient=0.15, background=(0.3, 0.4, 0.6))
    scene.add(sp.shapes.Plane((0, -1, 0), (0, 1, 0)), sp.Material(diffuse=0.7, reflectivity=0.2,
                                                                 glossiness=0.2))
    scene.add(sp.shapes.Sphere((-0.7, 0, 0), 0.6),
              sp.Material(**dict(GLASS, specular=1.0), fresnel=True, translucency=0.05,
                          absorption=(0.2, 0.1, 0.0)))
    scene.add(sp.shapes.sphere(0.5), sp.Material(diffuse=(0.8, 0.3, 0.2), specular=0.5,
                                                 shininess=20), transform=sp.translate(0.7, -0.3, 0))
    scene.add(sp.RectLight(center=(1, 3, 2), u=(1, 0, 0), v=(0, 0, 1), samples=4))
    scene.add(sp.DirectionalLight(direction=(-1, -1, -1), intensity=0.3))
    return scene, sp.Camera.look_at(eye=(0, 0.5, 4))


def test_deterministic_for_a_seed_and_any_thread_count(monkeypatch):
    import numba
    scene, cam = _busy_scene()
    kw = dict(samples=4, max_depth=4)
    a = render_raytrace(scene, cam, 40, 30, seed=5, threads=1, **kw)
    b = render_raytrace(scene, cam, 40, 30, seed=5, threads=min(2, numba.config.NUMBA_NUM_THREADS), **kw)
    np.testing.assert_array_equal(a.linear, b.linear)
    monkeypatch.setattr(wavefront, "CHUNK_SAMPLES", 40 * 4 * 3)      # other bands
    c = render_raytrace(scene, cam, 40, 30, seed=5, **kw)
    np.testing.assert_array_equal(a.linear, c.linear)
    d = render_raytrace(scene, cam, 40, 30, seed=6, **kw)
    assert not np.array_equal(a.linear, d.linear)
    assert a.stats["shadow_rays"] > 0 and a.stats["rays"] > 40 * 30 * 4


# ------------------------------------------------------------------- API
def test_render_dispatch_and_validation():
    scene, cam = _busy_scene()
    f = sp.render(scene, cam, 16, 12, method="raytrace", samples=1, max_depth=2, seed=1,
                  output="srgb")
    assert isinstance(f, sp.Frame) and f.color.shape == (12, 16, 3) and f.output == "srgb"
    assert set(np.unique(f.object_id)) <= {-1, 0, 1, 2}
    for bad in (dict(samples=3), dict(max_depth=-1), dict(seed=1.5)):
        with pytest.raises(ValueError):
            render_raytrace(scene, cam, 8, 8, **bad)


def test_progress_bar_only_when_asked_or_on_a_terminal(capsys, monkeypatch):
    scene, cam = _busy_scene()
    render_raytrace(scene, cam, 8, 8, progress=None)                 # stderr is not a TTY
    render_raytrace(scene, cam, 8, 8, progress=False)
    assert capsys.readouterr().err == ""
    monkeypatch.setattr(wavefront, "PROGRESS_AFTER_S", 0.0)
    monkeypatch.setattr(wavefront, "CHUNK_SAMPLES", 16)
    render_raytrace(scene, cam, 8, 8, progress=True)
    err = capsys.readouterr().err
    assert "raytrace" in err and "100.0%" in err


def test_analytic_shapes_in_the_scene_and_the_rasterizer():
    scene = sp.Scene()
    s = scene.add(sp.shapes.Sphere((0, 0, 0), 1.0), sp.Material())
    p = scene.add(sp.shapes.Plane((0, -1, 0), (0, 1, 0), size=6.0), sp.Material())
    assert s.analytic is not None and s.mesh.n_faces > 0 and p.analytic.size == 6.0
    scene.add(sp.DirectionalLight(direction=(0, -1, -1)))
    f = sp.render(scene, sp.Camera.look_at(eye=(0, 0, 5)), 33, 33)     # the tessellation
    assert f.object_id[16, 16] == 0 and f.depth[16, 16] == pytest.approx(4.0, abs=0.01)
    with pytest.raises(ValueError):
        sp.shapes.Plane(normal=(0, 0, 0))
    with pytest.raises(ValueError):
        sp.shapes.Sphere(radius=-1)


def test_area_lights_rasterize_as_point_lights_at_their_centre():
    e = sp.look_at((1, 2, 3), (0, 0, 0), (0, 1, 0))
    rect = sp.RectLight(center=(0, 3, 0), u=(1, 0, 0), v=(0, 0, 1), color=(1, 0.5, 0.2),
                        attenuation=(1, 0.1, 0))
    disc = sp.DiscLight(center=(0, 3, 0), normal=(0, -1, 0), radius=0.3, color=(1, 0.5, 0.2),
                        attenuation=(1, 0.1, 0))
    point = sp.PointLight(position=(0, 3, 0), color=(1, 0.5, 0.2), attenuation=(1, 0.1, 0))
    rows = pack_lights([rect, disc, point], e)
    np.testing.assert_array_equal(rows[0], rows[2])
    np.testing.assert_array_equal(rows[1], rows[2])
    with pytest.raises(ValueError, match="square"):
        sp.RectLight(samples=10)
    with pytest.raises(ValueError):
        sp.RectLight(u=(1, 0, 0), v=(2, 0, 0))


def test_material_optics_fields():
    m = sp.Material()
    assert (m.reflectivity, m.ior, m.transparency, m.glossiness, m.translucency, m.fresnel) == \
        (0.0, 1.0, 0.0, 0.0, 0.0, False)
    assert "reflectivity" not in repr(m)
    g = sp.Material(transparency=0.9, ior=1.5, fresnel=True, absorption=(0.1, 0.2, 0.3))
    assert g.packed().shape == m.packed().shape                 # the raster row is unchanged
    assert g.packed_optics()[1] == 1.5 and g.copy(ior=1.3).ior == 1.3
    for bad in (dict(reflectivity=1.2), dict(transparency=-0.1), dict(ior=0.0),
                dict(absorption=(-1, 0, 0)), dict(glossiness=2.0), dict(reflectivity=0.6,
                                                                       transparency=0.6),
                dict(fresnel="yes")):
        with pytest.raises(ValueError):
            sp.Material(**bad)


def test_mtl_illum_models_map_onto_the_optics(tmp_path):
    (tmp_path / "m.mtl").write_text(
        "newmtl glass\nKd 0.1 0.1 0.1\nKs 0.4 0.4 0.4\nNi 1.45\nd 0.25\nillum 7\n"
        "newmtl mirror\nKd 0.1 0.1 0.1\nKs 0.9 0.9 0.9\nillum 3\n")
    for name, tri in (("glass", "f 1 2 3"), ("mirror", "f 1 2 3")):
        (tmp_path / f"{name}.obj").write_text(
            f"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl {name}\n{tri}\n")
    g = sp.Mesh.load(tmp_path / "glass.obj").material
    assert g.ior == pytest.approx(1.45) and g.transparency == pytest.approx(0.75)
    assert g.fresnel and g.reflectivity == pytest.approx(0.25) and g.alpha == pytest.approx(0.25)
    m = sp.Mesh.load(tmp_path / "mirror.obj").material
    assert m.reflectivity == pytest.approx(0.9) and m.transparency == 0.0 and not m.fresnel


def test_cli_raytrace(tmp_path):
    from PIL import Image
    from speculum.cli import main
    obj = tmp_path / "tet.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    out = tmp_path / "tet.png"
    assert main(["render", str(obj), "-o", str(out), "--size", "32x24", "--raytrace",
                 "--max-depth", "2", "--samples", "4"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (24, 32, 3) and img.max() > 0
