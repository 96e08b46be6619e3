"""Interpolation of varyings and the camera models, against closed forms: perspective-
correct texture coordinates and colours at a grazing angle (and the lecture's distortion
artefact with ``perspective_correct=False``), and where each camera puts a known point.

Unlit renders: with lighting=False the colour is the material's diffuse colour (or the
interpolated vertex colours) for every shading model, and the texture env "modulate"
multiplies the texel by it, so Material(diffuse=(1, 1, 1)) shows the texel itself.
"""
import math

import numpy as np
import pytest

import speculum as sp


def world_rays(cam, W, H, fovy):
    """Pixel-centre rays (top row first) of a perspective look_at camera, in world space:
    (eye, directions (H, W, 3)) with the eye-space direction's z = -1."""
    tan = math.tan(math.radians(fovy) / 2)
    X, Y = np.meshgrid(2 * (np.arange(W) + 0.5) / W - 1, 1 - 2 * (np.arange(H) + 0.5) / H)
    d_eye = np.stack([X * tan * W / H, Y * tan, -np.ones_like(X)], -1)
    return cam.position, d_eye @ cam.eye_from_world[:3, :3]


def intersect_plane(eye, d, p0, n):
    """Ray eye + t d with the plane (p - p0) . n = 0: points (H, W, 3)."""
    t = ((p0 - eye) @ n) / (d @ n)
    return eye + t[..., None] * d


# ---------------------------------------------------------------------- 1. textures
def coordinate_texture(n=256):
    """Texel (i, j) = ((i + 0.5) / n, (j + 0.5) / n, 0): bilinear filtering of this linear
    ramp returns (s, t) itself, clamped to the outermost texel centres."""
    c = (np.arange(n) + 0.5) / n
    img = np.zeros((n, n, 3), np.float32)
    img[:, :, 0] = c[None, :]
    img[:, :, 1] = c[:, None]
    return sp.Texture(img, filter="bilinear", wrap="clamp", origin="lower"), n


@pytest.fixture(scope="module")
def grazing():
    tex, n = coordinate_texture()
    width, depth, zc = 3.0, 5.0, -1.5
    scene = sp.Scene()
    scene.add(sp.shapes.plane(width, depth, subdivisions=1), sp.Material(diffuse=(1, 1, 1), texture=tex),
              transform=sp.translate(0, 0, zc))
    theta, fovy, W, H = 75.0, 40.0, 96, 80        # 75 degrees from the plane's normal (+y)
    eye = 3.0 * np.array([0.0, math.cos(math.radians(theta)), math.sin(math.radians(theta))])
    cam = sp.Camera.look_at(eye=eye, target=(0, 0, 0), fovy=fovy)
    o, d = world_rays(cam, W, H, fovy)
    p = intersect_plane(o, d, np.zeros(3), np.array([0.0, 1.0, 0.0]))
    lo, hi = 0.5 / n, 1 - 0.5 / n
    s = np.clip(p[..., 0] / width + 0.5, lo, hi)            # plane(): u along +x,
    t = np.clip(0.5 - (p[..., 2] - zc) / depth, lo, hi)     # v along -z
    return scene, cam, W, H, s, t


@pytest.mark.parametrize("shading", ["gouraud", "phong", "flat"])
def test_perspective_correct_texture_at_grazing_angle(grazing, shading):
    scene, cam, W, H, s, t = grazing
    fr = sp.render(scene, cam, W, H, shading=shading, lighting=False, samples=1)
    cov = fr.face_id >= 0
    assert cov.sum() > 0.3 * W * H
    err = np.maximum(np.abs(fr.linear[..., 0] - s), np.abs(fr.linear[..., 1] - t))[cov]
    assert err.max() < 1e-4, f"max texture-coordinate error {err.max():.2e}"
    np.testing.assert_array_equal(fr.linear[..., 2][cov], 0)


def test_affine_texture_shows_the_perspective_distortion(grazing):
    scene, cam, W, H, s, t = grazing
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False, perspective_correct=False)
    cov = fr.face_id >= 0
    err = np.maximum(np.abs(fr.linear[..., 0] - s), np.abs(fr.linear[..., 1] - t))[cov]
    assert err.max() > 0.05          # about 0.29 here
    # (screen-linear across each of the two triangles: the texture bends at the diagonal)


# ---------------------------------------------------------------------- 2. colours
@pytest.fixture(scope="module")
def coloured_quad():
    pos = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]])
    colors = np.array([[1.0, 0.1, 0.0, 1.0], [0.0, 1.0, 0.2, 1.0], [0.1, 0.0, 1.0, 1.0], [0.9, 0.8, 0.05, 1.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    xf = sp.rotate(-68, (1, 0, 0)) @ sp.rotate(20, (0, 0, 1))
    scene = sp.Scene()
    scene.add(sp.Mesh(pos, faces, colors=colors), sp.Material(), transform=xf)
    fovy, W, H = 45.0, 96, 72
    cam = sp.Camera.look_at(eye=(0.2, 0.5, 2.6), target=(0, 0, 0), fovy=fovy)
    wpos = pos @ xf[:3, :3].T + xf[:3, 3]
    n = np.cross(wpos[1] - wpos[0], wpos[2] - wpos[0])
    o, d = world_rays(cam, W, H, fovy)
    p = intersect_plane(o, d, wpos[0], n / np.linalg.norm(n))
    return scene, cam, W, H, wpos, faces, colors, p


def analytic_colours(fr, wpos, faces, colors, p):
    """Barycentric (in object space) colour of the surface point seen at each pixel, in
    the face the pixel shows."""
    cov = fr.face_id >= 0
    f = faces[fr.face_id[cov]]
    a, b, c = wpos[f[:, 0]], wpos[f[:, 1]], wpos[f[:, 2]]
    q = p[cov]
    n = np.cross(b - a, c - a)
    nn = np.einsum("ij,ij->i", n, n)
    l0 = np.einsum("ij,ij->i", np.cross(c - b, q - b), n) / nn
    l1 = np.einsum("ij,ij->i", np.cross(a - c, q - c), n) / nn
    l2 = 1 - l0 - l1
    expect = l0[:, None] * colors[f[:, 0]] + l1[:, None] * colors[f[:, 1]] + l2[:, None] * colors[f[:, 2]]
    return cov, expect, np.stack([l0, l1, l2], -1)


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_gouraud_vertex_colours_are_perspective_correct(coloured_quad, shading):
    scene, cam, W, H, wpos, faces, colors, p = coloured_quad
    fr = sp.render(scene, cam, W, H, shading=shading, lighting=False)
    cov, expect, bary = analytic_colours(fr, wpos, faces, colors, p)
    assert cov.sum() > 0.25 * W * H
    assert bary.min() > -0.02                       # each pixel shows the face it hits
    inner = bary.min(axis=1) > 1e-3
    np.testing.assert_allclose(fr.linear[cov][inner], expect[inner].astype(np.float32), atol=2e-6)
    # (clamped to [0, 1] at the pixels that sample just outside a face)
    np.testing.assert_allclose(fr.linear[cov], np.clip(expect, 0, 1), atol=0.02)


def test_gouraud_colours_under_an_orthographic_camera():
    """Under a parallel projection every face is at one w, and a long run of a face's
    pixels is affine in its offset: the resolve divides its coefficients once for the run
    (``passes._constant_sum``).  Each pixel still has the barycentric mix of the vertex
    colours at its centre, to float32 rounding, in the 8-bit image as in the float one."""
    from speculum.core.color import to_u8
    W, H = 160, 90
    half_h = 1.0
    half_w = half_h * W / H
    # a quad wider than the view, in the plane z = 0, facing the camera
    pos = np.array([[-2.0, -1.2, 0], [2.1, -1.3, 0], [1.9, 1.25, 0], [-2.2, 1.1, 0]])
    colors = np.array([[1.0, 0.1, 0.0, 1.0], [0.0, 1.0, 0.2, 1.0], [0.1, 0.0, 1.0, 1.0],
                       [0.9, 0.8, 0.05, 1.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    scene = sp.Scene(background=(0, 0, 0, 1))
    scene.add(sp.Mesh(pos, faces, colors=colors), sp.Material())
    cam = sp.Camera.orthographic(2 * half_h, eye=(0, 0, 3), near=1.0, far=5.0)
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False)
    assert (fr.face_id >= 0).all()
    # pixel centres in the plane (rows top first)
    x = -half_w + (np.arange(W) + 0.5) * (2 * half_w / W)
    y = half_h - (np.arange(H) + 0.5) * (2 * half_h / H)
    q = np.stack(np.meshgrid(x, y), -1)                     # (H, W, 2)
    f = faces[fr.face_id]                                   # (H, W, 3)
    a, b, c = (pos[f[..., k], :2] for k in range(3))
    cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
    area = cross(b - a, c - a)
    l0, l1 = cross(c - b, q - b) / area, cross(a - c, q - c) / area
    l2 = 1 - l0 - l1
    assert min(l0.min(), l1.min(), l2.min()) > -1e-9         # each pixel shows its face
    expect = (l0[..., None] * colors[f[..., 0]] + l1[..., None] * colors[f[..., 1]]
              + l2[..., None] * colors[f[..., 2]])
    assert fr._rgba8 is not None, "the frame did not take the 8-bit resolve"
    np.testing.assert_allclose(fr.linear, expect.astype(np.float32), atol=1e-6)
    assert np.array_equal(fr.rgba, to_u8(fr.linear))     # (the float colour, shaded on access)


def test_screen_linear_colours_differ_from_perspective_correct(coloured_quad):
    scene, cam, W, H, wpos, faces, colors, p = coloured_quad
    fr = sp.render(scene, cam, W, H, shading="gouraud", lighting=False, perspective_correct=False)
    cov, expect, bary = analytic_colours(fr, wpos, faces, colors, p)
    inner = bary.min(axis=1) > 1e-3
    assert np.abs(fr.linear[cov][inner] - expect[inner]).max() > 0.05


# ---------------------------------------------------------------------- 3. cameras
def tiny_square(center, du, dv):
    """A square around ``center`` spanned by the half-axes du, dv (counter-clockwise)."""
    c, du, dv = (np.asarray(a, dtype=np.float64) for a in (center, du, dv))
    pos = np.array([c - du - dv, c + du - dv, c + du + dv, c - du + dv])
    return sp.Mesh(pos, [[0, 1, 2], [0, 2, 3]])


def covered_pixels(scene, cam, W, H):
    fr = sp.render(scene, cam, W, H, shading="flat", lighting=False)
    return {(int(i), int(j)) for j, i in np.argwhere(fr.face_id >= 0)}      # (column, row from top)


@pytest.mark.parametrize("pose", ["identity", "posed"])
def test_from_intrinsics_projects_to_the_expected_pixel(pose):
    fx, fy, cx, cy, W, H = 50.0, 62.0, 20.3, 17.8, 48, 40
    world_from_eye = np.eye(4) if pose == "identity" else sp.translate(1, -2, 3) @ sp.rotate(25, (0.3, 1, 0.2))
    cam = sp.Camera.from_intrinsics(fx, fy, cx, cy, world_from_eye=world_from_eye, near=0.1, far=100)
    for (i, j, z) in [(30, 9, -4.0), (0, 0, -2.5), (47, 39, -7.0), (20, 17, -1.0), (5, 33, -12.0)]:
        # the eye-space point that u = cx + fx x / -z, v = cy - fy y / -z puts on (i + .5, j + .5)
        x = (i + 0.5 - cx) * -z / fx
        y = (cy - (j + 0.5)) * -z / fy
        # a square of +-0.3 px in the image plane around it, built in eye space
        sq = tiny_square([x, y, z], [0.3 * -z / fx, 0, 0], [0, 0.3 * -z / fy, 0])
        scene = sp.Scene()
        scene.add(sq, sp.Material(), transform=world_from_eye)
        assert covered_pixels(scene, cam, W, H) == {(i, j)}, (i, j)


def test_from_intrinsics_is_the_pinhole_formula_for_random_points():
    fx, fy, cx, cy, W, H = 40.0, 35.0, 33.1, 12.4, 64, 32
    cam = sp.Camera.from_intrinsics(fx, fy, cx, cy, near=0.1, far=100)
    P = cam.projection(W, H, 0.1, 100.0)
    rng = np.random.default_rng(5)
    p = np.c_[rng.uniform(-2, 2, 50), rng.uniform(-2, 2, 50), rng.uniform(-9, -1, 50), np.ones(50)]
    c = p @ P.T
    # window (y up) -> image (v down): v = H - y_window
    u = (c[:, 0] / c[:, 3] + 1) * W / 2
    v = H - (c[:, 1] / c[:, 3] + 1) * H / 2
    np.testing.assert_allclose(u, cx + fx * p[:, 0] / -p[:, 2], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(v, cy - fy * p[:, 1] / -p[:, 2], rtol=1e-12, atol=1e-9)


def test_look_at_fovy_edge_lands_on_the_top_row():
    W, H, fovy, dist = 60, 40, 60.0, 5.0
    cam = sp.Camera.look_at(eye=(0, 0, dist), target=(0, 0, 0), fovy=fovy)
    half = dist * math.tan(math.radians(fovy) / 2)      # half the view's height at z = 0
    px = 2 * half / H                                    # one pixel at z = 0 (square pixels)
    cases = [
        ((px / 2, half - px / 2, 0), {(W // 2, 0)}),                 # top row centre
        ((px / 2, -half + px / 2, 0), {(W // 2, H - 1)}),            # bottom row
        ((-half * W / H + px / 2, px / 2, 0), {(0, H // 2 - 1)}),    # left column
        ((half * W / H - px / 2, -px / 2, 0), {(W - 1, H // 2)}),    # right column
    ]
    for c, expect in cases:
        scene = sp.Scene()
        scene.add(tiny_square(c, (0.3 * px, 0, 0), (0, 0.3 * px, 0)), sp.Material())
        assert covered_pixels(scene, cam, W, H) == expect, c
    # a bar reaching past the top edge of the field of view covers only the top row
    scene = sp.Scene()
    scene.add(tiny_square((px / 2, half + 2 * px, 0), (0.3 * px, 0, 0), (0, 2.7 * px, 0)), sp.Material())
    assert covered_pixels(scene, cam, W, H) == {(W // 2, 0)}


@pytest.mark.parametrize("rect", [(0, 64, 0, 32), (0, 3, 0, 2), (61, 64, 30, 32), (10, 27, 5, 19), (31, 32, 16, 17)])
def test_ortho_maps_its_window_to_the_image_exactly(rect):
    l, r, b, t = -2.0, 6.0, -1.0, 3.0
    W, H = 64, 32
    px = (r - l) / W
    assert px == (t - b) / H
    cam = sp.Camera.ortho(l, r, b, t, 0.5, 10.0)
    i0, i1, j0, j1 = rect            # columns i0..i1-1, window rows j0..j1-1 (y up)
    x0, x1 = l + i0 * px, l + i1 * px
    y0, y1 = b + j0 * px, b + j1 * px
    scene = sp.Scene()
    scene.add(tiny_square(((x0 + x1) / 2, (y0 + y1) / 2, -5.0), ((x1 - x0) / 2, 0, 0), (0, (y1 - y0) / 2, 0)),
              sp.Material())
    expect = {(i, H - 1 - j) for i in range(i0, i1) for j in range(j0, j1)}
    assert covered_pixels(scene, cam, W, H) == expect
