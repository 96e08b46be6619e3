"""Golden-image tests, each golden also checked against closed forms written here.

Scenes (128 x 128 each; PNGs in ``tests/golden/``, see README.md there):

* ``sphere_{flat,gouraud,phong}_{phong,blinn}``: the standard scene, a 24 x 24 UV sphere
  of radius 1, red material (specular 1, shininess 30, a little emission), one
  directional and one attenuated point light (both with an ambient part), scene ambient
  0.2, an orthographic camera on +z.  The camera window is shifted by half a pixel and
  spans 2.56 units, so that pixel (i, j) (column, row from the top) has its centre at
  x = 0.02 (i - 64), y = -0.02 (j - 64): the vertices (0, 0, 1), (+-0.5, 0, .866) and
  (0, +-0.5, .866) of the mesh project exactly onto pixel centres.  local_viewer is
  False in the "phong" (R.V) scenes and True in the "blinn" (N.H) scenes.
* ``fog_linear``, ``fog_exp2``: five spheres receding from a perspective camera.
* ``two_sided_cylinder``: an open cylinder seen from above, a different back material,
  two-sided lighting.
* ``textured_plane``: a checkerboard (built here), trilinear, perspective, grazing.
* ``transparency``: an alpha 0.5 sphere in front of an opaque one.

Golden tolerance.  The renderer is deterministic (the same image for any thread count),
so a render is compared with its golden by the per-channel absolute difference of the
8-bit images: it must be <= 2/255 on at least 99.8 % of the pixels and <= 8/255 on every
pixel.  The slack is only for numerical drift across NumPy / Numba / LLVM versions.  On a
failure the candidate and an amplified (x32) difference image are written to
``tests/golden/_failures/`` and the failure message names them.

Closed forms.  The goldens are not just the code's own output: every scene is also
checked against the lighting equation evaluated *here*, in plain NumPy, without
importing speculum's lighting code:

    C = ke + ka Ia_scene + sum_l att_l spot_l (ka Ia_l + kd Id_l max(N.L, 0) + ks Is_l spec_l)

clamped to [0, 1], spec = (N.H)^n (Blinn) or (R.V)^n (Phong), 0 where N.L <= 0, V the
true direction to the eye (local viewer) or the camera's +z (viewer at infinity), att =
1 / (kc + kl d + kq d^2) for a point light, 1 for a directional one.  The pixel-centre
ray of the camera (built here from the camera's definition) is intersected with the
triangle that ``frame.face_id`` names; the test checks that the ray really hits that
triangle and that it faces the right way, then evaluates the shading model from first
principles: flat = C at the face's centroid with its face normal; Gouraud = the
barycentric blend of C clamped at the three vertices; Phong = C at the hit point with
the renormalised barycentric blend of the vertex normals.  These model the renderer's
discretisation exactly, so they are compared with ``frame.linear`` to EXACT = 1e-5 on
*every* covered pixel of the sphere, cylinder and transparency scenes.

Named pixels (printed with ``-s``): the vertex pixels above (where Gouraud and Phong
both equal C at the vertex with its exact sphere normal), the brightest highlight pixel,
a dark pixel (both lights behind the exact sphere there) and a grazing pixel near the
silhouette (exact n_z in [0.15, 0.3)); the other scenes have their own (see each test).  At these
the stored golden PNG itself must also match the closed form to GOLDEN_8BIT = 1/255
(0.5/255 of 8-bit rounding plus 0.5/255 of drift).

Against the exact sphere.  Phong shading of a 96 x 96 sphere is compared with C at the
exact ray/sphere hit point with the exact normal p / r, on every pixel whose exact normal
has n_z >= 0.3 (away from the silhouette), to TESSELLATION = 3/255.  Derivation: with an
angular step h = pi / 96 the renormalised interpolated normal is within about h^2 / 8
(1.3e-4 rad) of the true one at the same surface point, and the mesh point seen through
a pixel lies about r (1 - cos(h / 2)) / n_z <= 4.5e-4 r from the sphere point, another
<= 4.5e-4 rad of normal.  The colour changes by at most about |kd Id| + |ks Is| max
d(cos^n)/d(theta) ~ 1.4 + 3.4 (n = 30) per radian summed over the lights, so the error
is below ~6e-3 (1.5/255); 3/255 leaves a factor of two.  (The clamp to [0, 1] is
1-Lipschitz, so the highlight edge does not add to this.)

Fog: s from the GL formula at the distance |z_eye| = frame.depth, fogged = s C + (1 - s)
fog colour with C from the same scene rendered without fog (and C itself against the
closed form); the depth itself is checked against the exact ray/sphere distance.  Texture:
at pixels where the analytic uv of the pixel centre lies far enough inside a check (and
the mipmap lambda, computed here from the analytic uv of the neighbouring pixel centres,
is small enough that every level used is pure there) the colour is checker colour x the
constant lit colour (MODULATE); far away, where lambda >= 5.5, every level used is the
uniform mean of the two colours.  Transparency: 0.5 C_sphere + 0.5 background where the
glass sphere covers the background, 0.5 C_sphere + 0.5 C_opaque where it covers the
opaque sphere, C_sphere from the scene rendered with the sphere made opaque.

Plus a closed-form classic: Lambert at 45 degrees gives 1/sqrt(2) everywhere (180/255),
head-on 1 (255/255).
"""
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import speculum as sp

GOLDEN_DIR = Path(__file__).parent / "golden"
FAILURE_DIR = GOLDEN_DIR / "_failures"
REGENERATE = "python -m pytest tests/test_golden.py --update-golden"

W = H = 128
GOLDEN_TOL = 2          # 8-bit levels, on >= GOLDEN_FRACTION of the pixels
GOLDEN_MAX = 8          # 8-bit levels, everywhere
GOLDEN_FRACTION = 0.998
EXACT = 1e-5            # closed form of the renderer's own discretisation vs frame.linear
GOLDEN_8BIT = 1.0       # 8-bit levels: stored golden vs closed form at the named pixels
TESSELLATION = 3 / 255  # exact sphere vs Phong shading of a 96 x 96 sphere

# GL defaults, used wherever a dict below leaves a coefficient out
MATERIAL_DEFAULTS = dict(ambient=0.2, diffuse=0.8, specular=0.0, emission=0.0, shininess=0.0,
                         alpha=1.0)
LIGHT_DEFAULTS = dict(ambient=0.0, diffuse=1.0, specular=1.0, attenuation=(1.0, 0.0, 0.0))


def rgb3(x):
    return np.broadcast_to(np.asarray(x, dtype=np.float64), (3,)).copy()


def unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# ---------------------------------------------------------------------------- scenes
@dataclass
class Obj:
    mesh: object
    material: dict
    back: dict = None
    transform: np.ndarray = field(default_factory=lambda: np.eye(4))


@dataclass
class Setup:
    """One scene, described once: built into a speculum Scene for rendering and read
    by the closed forms below."""
    objects: list
    lights: list                  # dicts: kind "directional" (direction) or "point"
    camera: dict                  # kind "ortho" (window) or "perspective" (fovy); eye, target, up
    ambient: float = 0.2
    background: tuple = (0.0, 0.0, 0.0)
    two_sided: bool = False
    local_viewer: bool = True
    fog: dict = None

    def scene(self, fog=True):
        s = sp.Scene(ambient=self.ambient, background=self.background, two_sided=self.two_sided,
                     local_viewer=self.local_viewer,
                     fog=sp.Fog(**self.fog) if (fog and self.fog) else None)
        for o in self.objects:
            s.add(o.mesh, sp.Material(**o.material), transform=o.transform,
                  back_material=None if o.back is None else sp.Material(**o.back))
        for lt in self.lights:
            colors = {k: lt[k] for k in ("ambient", "diffuse", "specular") if k in lt}
            if lt["kind"] == "directional":
                s.add(sp.DirectionalLight(direction=lt["direction"], **colors))
            else:
                s.add(sp.PointLight(position=lt["position"],
                                    attenuation=lt.get("attenuation", (1, 0, 0)), **colors))
        return s

    def sp_camera(self):
        c = self.camera
        if c["kind"] == "ortho":
            return sp.Camera.ortho(*c["window"], c["near"], c["far"],
                                   eye_from_world=sp.look_at(c["eye"], c["target"], c["up"]))
        return sp.Camera.look_at(c["eye"], c["target"], c["up"], fovy=c["fovy"],
                                 near=c["near"], far=c["far"])

    def render(self, fog=True, **kw):
        return sp.render(self.scene(fog), self.sp_camera(), W, H, **kw)

    # ------------------------------------------------------------ the camera, by hand
    def basis(self):
        c = self.camera
        eye = np.asarray(c["eye"], float)
        f = unit(np.subtract(c["target"], eye))
        s = unit(np.cross(f, c["up"]))
        u = np.cross(s, f)
        return eye, f, s, u

    def rays(self, i, j):
        """World-space rays through the centres of pixels (i, j) (column, row from the
        top): origins (N, 3), unit directions (N, 3)."""
        i = np.asarray(i, float).ravel()
        j = np.asarray(j, float).ravel()
        eye, f, s, u = self.basis()
        xn = 2.0 * (i + 0.5) / W - 1.0
        yn = 1.0 - 2.0 * (j + 0.5) / H
        c = self.camera
        if c["kind"] == "ortho":
            left, right, bottom, top = c["window"]
            xe = left + (right - left) * (xn + 1) / 2
            ye = bottom + (top - bottom) * (yn + 1) / 2
            o = eye + xe[:, None] * s + ye[:, None] * u
            d = np.broadcast_to(f, o.shape).copy()
        else:
            th = math.tan(math.radians(c["fovy"]) / 2)
            d = unit(f + (xn * th * W / H)[:, None] * s + (yn * th)[:, None] * u)
            o = np.broadcast_to(eye, d.shape).copy()
        return o, d

    def project(self, x):
        """Continuous pixel coordinates (column, row from the top; the centre of pixel k
        is at k) of world points x (N, 3)."""
        eye, f, s, u = self.basis()
        rel = np.atleast_2d(x) - eye
        xe, ye, ze = rel @ s, rel @ u, rel @ f
        c = self.camera
        if c["kind"] == "ortho":
            left, right, bottom, top = c["window"]
            xn = 2 * (xe - left) / (right - left) - 1
            yn = 2 * (ye - bottom) / (top - bottom) - 1
        else:
            th = math.tan(math.radians(c["fovy"]) / 2)
            xn = xe / ze / (th * W / H)
            yn = ye / ze / th
        return (xn + 1) * W / 2 - 0.5, (1 - yn) * H / 2 - 0.5


def lighting(p, n, mat, setup, specular):
    """The lighting equation at world points p (N, 3) with unit normals n (N, 3), the
    lights of ``setup`` and the ``specular`` model ("phong" (R.V)^n or "blinn" (N.H)^n):
    clamped RGB (N, 3).  Written from the equation, independent of speculum.lighting."""
    p = np.atleast_2d(np.asarray(p, float))
    n = np.atleast_2d(np.asarray(n, float))
    m = {**MATERIAL_DEFAULTS, **mat}
    ke, ka, kd, ks = (rgb3(m[k]) for k in ("emission", "ambient", "diffuse", "specular"))
    shin = float(m["shininess"])
    eye, f, _, _ = setup.basis()
    if setup.local_viewer:
        V = unit(eye - p)
    else:
        V = np.broadcast_to(-f, p.shape)            # the camera's +z axis
    c = ke + ka * rgb3(setup.ambient)
    c = np.broadcast_to(c, p.shape).copy()
    for lt in setup.lights:
        lt = {**LIGHT_DEFAULTS, **lt}
        if lt["kind"] == "directional":
            L = np.broadcast_to(-unit(lt["direction"]), p.shape)
            att = np.ones(len(p))
        else:
            dvec = np.asarray(lt["position"], float) - p
            dist = np.linalg.norm(dvec, axis=1)
            L = dvec / dist[:, None]
            kc, kl, kq = lt["attenuation"]
            att = 1.0 / (kc + kl * dist + kq * dist * dist)
        ndl = np.einsum("ij,ij->i", n, L)
        if specular == "phong":
            R = 2.0 * ndl[:, None] * n - L
            base = np.einsum("ij,ij->i", R, V)
        else:
            Hv = unit(L + V)
            base = np.einsum("ij,ij->i", n, Hv)
        spec = np.where(ndl > 0, np.maximum(base, 0.0) ** shin, 0.0)
        c += att[:, None] * (ka * rgb3(lt["ambient"])
                             + kd * rgb3(lt["diffuse"]) * np.maximum(ndl, 0.0)[:, None]
                             + ks * rgb3(lt["specular"]) * spec[:, None])
    return np.clip(c, 0.0, 1.0)


def hits(setup, frame, i, j):
    """Intersect the pixel-centre rays of pixels (i, j) with the triangles that the frame
    says are visible there.  Returns a dict of arrays (N, ...): object index, face index,
    barycentrics b, hit point p, ray direction d, distance along the view axis, and the
    world-space vertex positions / normals of the face.  Asserts that each ray really
    hits its triangle, to within 1/128 pixel (see below)."""
    i = np.asarray(i).ravel()
    j = np.asarray(j).ravel()
    obj = frame.object_id[j, i]
    face = frame.face_id[j, i]
    assert (obj >= 0).all(), "closed-form pixel on the background"
    o, d = setup.rays(i, j)
    P = np.empty((len(i), 3, 3))
    N = np.empty((len(i), 3, 3))
    for k in np.unique(obj):
        sel = obj == k
        ob = setup.objects[k]
        M = ob.transform
        tri = ob.mesh.faces[face[sel]]
        P[sel] = ob.mesh.positions[tri] @ M[:3, :3].T + M[:3, 3]
        N[sel] = unit(ob.mesh.normals[tri] @ np.linalg.inv(M[:3, :3]))
    # Moller-Trumbore
    e1, e2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    pv = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, pv)
    tv = o - P[:, 0]
    b1 = np.einsum("ij,ij->i", tv, pv) / det
    qv = np.cross(tv, e1)
    b2 = np.einsum("ij,ij->i", d, qv) / det
    t = np.einsum("ij,ij->i", e2, qv) / det
    b = np.stack([1 - b1 - b2, b1, b2], axis=1)
    # The rasterizer snaps vertices to 1/256 pixel (8 subpixel bits, as GL), so a pixel
    # centre within ~1/360 pixel of an edge may go to the neighbouring face: allow 1/128
    # pixel outside the exact triangle, measured with the triangle's altitudes in pixels.
    u, v = setup.project(P.reshape(-1, 3))
    q = np.stack([u, v], axis=1).reshape(-1, 3, 2)
    e1q, e2q = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    area2 = np.abs(e1q[:, 0] * e2q[:, 1] - e1q[:, 1] * e2q[:, 0])
    opp = np.linalg.norm(np.roll(q, -1, axis=1) - np.roll(q, -2, axis=1), axis=2)  # edge k+1,k+2
    slack = (1 / 128) * opp / area2[:, None]                  # 1/128 px / altitude_k
    assert (b >= -slack).all() and (t > 0).all(), \
        (f"frame.face_id names a triangle the pixel ray misses by up to "
         f"{(-b / slack).max() / 128:.3g} px")
    p = o + t[:, None] * d
    _, f, _, _ = setup.basis()
    return dict(obj=obj, face=face, b=b, p=p, d=d, depth=(p - setup.basis()[0]) @ f, P=P, N=N,
                face_normal=unit(np.cross(e1, e2)))


def expect_model(setup, frame, i, j, shading, specular):
    """Closed-form colour (N, 3) of the shading model at pixels (i, j), from the face the
    frame names there (see the module docstring)."""
    h = hits(setup, frame, i, j)
    back = np.einsum("ij,ij->i", h["face_normal"], h["d"]) > 0     # seen from behind
    out = np.empty((len(h["obj"]), 3))
    for k in np.unique(h["obj"]):
        for side in (False, True):
            sel = (h["obj"] == k) & (back == side)
            if not sel.any():
                continue
            ob = setup.objects[k]
            flip = side and setup.two_sided
            mat = (ob.back or ob.material) if flip else ob.material
            sgn = -1.0 if flip else 1.0
            if shading == "flat":
                out[sel] = lighting(h["P"][sel].mean(axis=1), sgn * h["face_normal"][sel],
                                    mat, setup, specular)
            elif shading == "gouraud":
                bb = h["b"][sel]
                cols = [lighting(h["P"][sel, v], sgn * h["N"][sel, v], mat, setup, specular)
                        for v in range(3)]
                out[sel] = sum(bb[:, v:v + 1] * cols[v] for v in range(3))
            else:
                n = unit(np.einsum("ik,ikj->ij", h["b"][sel], h["N"][sel]))
                out[sel] = lighting(h["p"][sel], sgn * n, mat, setup, specular)
    return out


# ---------------------------------------------------------------------------- goldens
def _golden_path(name):
    return GOLDEN_DIR / f"{name}.png"


def check_golden(name, frame, update):
    """Compare frame.color with tests/golden/NAME.png (or rewrite it with
    --update-golden).  Returns the golden image (H, W, 3) uint8."""
    path = _golden_path(name)
    cand = frame.color
    stale = [FAILURE_DIR / f"{name}.png", FAILURE_DIR / f"{name}_diff.png"]
    if update:
        GOLDEN_DIR.mkdir(exist_ok=True)
        Image.fromarray(cand, "RGB").save(path)
        for s in stale:
            s.unlink(missing_ok=True)
        return cand
    if not path.exists():
        pytest.fail(f"missing golden image {path}; create it with: {REGENERATE}")
    with Image.open(path) as im:
        gold = np.asarray(im.convert("RGB"))
    if gold.shape == cand.shape:
        diff = np.abs(cand.astype(np.int16) - gold.astype(np.int16))
        worst = diff.max(axis=2)
        frac = float(np.mean(worst <= GOLDEN_TOL))
        if frac >= GOLDEN_FRACTION and worst.max() <= GOLDEN_MAX:
            for s in stale:
                s.unlink(missing_ok=True)
            return gold
        why = (f"{100 * (1 - frac):.3f} % of pixels differ by more than {GOLDEN_TOL}/255 "
               f"(allowed {100 * (1 - GOLDEN_FRACTION):.1f} %), max difference "
               f"{int(worst.max())}/255 (allowed {GOLDEN_MAX}/255)")
    else:
        diff = np.zeros_like(cand, dtype=np.int16)
        why = f"size {cand.shape} != golden {gold.shape}"
    FAILURE_DIR.mkdir(parents=True, exist_ok=True)
    Image.fromarray(cand, "RGB").save(stale[0])
    Image.fromarray(np.clip(diff * 32, 0, 255).astype(np.uint8), "RGB").save(stale[1])
    pytest.fail(f"{name}: render differs from {path}: {why}.\n  candidate: {stale[0]}\n"
                f"  difference (x32): {stale[1]}\n  if the change is intended, regenerate "
                f"with: {REGENERATE}")


def check_pixels(name, frame, gold, pixels, expected, tol, what):
    """expected (N, 3) vs frame.linear (within tol) and vs the golden PNG (within
    GOLDEN_8BIT 8-bit levels) at the named pixels {label: (i, j)}.  Prints the errors."""
    labels = list(pixels)
    ii = np.array([pixels[k][0] for k in labels])
    jj = np.array([pixels[k][1] for k in labels])
    got = frame.linear[jj, ii, :3].astype(np.float64)
    err = np.abs(got - expected).max(axis=1)
    gerr = np.abs(gold[jj, ii].astype(np.float64) - 255.0 * expected).max(axis=1)
    lines = [f"{name}: {what}"]
    for k, lab in enumerate(labels):
        lines.append(f"  {lab:<22} ({ii[k]:3d},{jj[k]:3d}) expected "
                     f"{np.array2string(expected[k], precision=4)}  |render - cf| {err[k]:.2e}"
                     f"  |golden - 255 cf| {gerr[k]:.3f}")
    print("\n".join(lines))
    assert (err <= tol).all(), "\n".join(lines) + f"\nrender vs closed form over {tol:.2e}"
    assert (gerr <= GOLDEN_8BIT).all(), \
        "\n".join(lines) + f"\ngolden vs closed form over {GOLDEN_8BIT}/255"
    return err.max(), gerr.max()


def covered(frame, obj=None):
    j, i = np.nonzero(frame.object_id >= 0 if obj is None else frame.object_id == obj)
    return i, j


# ---------------------------------------------------------------------------- the sphere
RED = dict(ambient=(0.3, 0.06, 0.06), diffuse=(0.8, 0.16, 0.12), specular=(1.0, 1.0, 1.0),
           emission=(0.03, 0.0, 0.01), shininess=30.0)
SPHERE_LIGHTS = [
    dict(kind="directional", direction=(-0.45, -0.7, -0.55), ambient=0.05,
         diffuse=(0.9, 0.9, 0.85), specular=(0.9, 0.9, 0.85)),
    dict(kind="point", position=(2.5, -1.5, 3.0), attenuation=(1.0, 0.05, 0.02),
         ambient=0.1, diffuse=(0.5, 0.55, 0.7), specular=(0.6, 0.6, 0.8)),
]
# half a pixel off centre: pixel (i, j) has its centre at (0.02 (i - 64), -0.02 (j - 64))
ORTHO = dict(kind="ortho", window=(-1.29, 1.27, -1.27, 1.29), near=1.0, far=10.0,
             eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0))
VERTEX_PIXELS = {"vertex (0,0,1)": (64, 64), "vertex (.5,0,.87)": (89, 64),
                 "vertex (-.5,0,.87)": (39, 64), "vertex (0,.5,.87)": (64, 39),
                 "vertex (0,-.5,.87)": (64, 89)}
SPHERE_CASES = [("flat", "phong", False), ("flat", "blinn", True),
                ("gouraud", "phong", False), ("gouraud", "blinn", True),
                ("phong", "phong", False), ("phong", "blinn", True)]


def sphere_setup(local_viewer, n=24):
    return Setup([Obj(sp.shapes.sphere(1.0, stacks=n, slices=n), RED)], SPHERE_LIGHTS, ORTHO,
                 ambient=0.2, background=(0.0, 0.0, 0.0), local_viewer=local_viewer)


def exact_sphere(setup, specular):
    """Per pixel of the image: the exact ray / unit-sphere hit, its normal and the closed
    form there (NaN off the sphere)."""
    j, i = np.mgrid[0:H, 0:W]
    o, d = setup.rays(i, j)
    # |o + t d|^2 = 1, d = (0, 0, -1), o at z = 5
    r2 = o[:, 0] ** 2 + o[:, 1] ** 2
    inside = r2 < 1.0
    p = np.full(o.shape, np.nan)
    p[inside] = np.stack([o[inside, 0], o[inside, 1], np.sqrt(1.0 - r2[inside])], axis=1)
    c = np.full(o.shape, np.nan)
    c[inside] = lighting(p[inside], p[inside], RED, setup, specular)
    return p.reshape(H, W, 3), c.reshape(H, W, 3)


def named_sphere_pixels(setup, specular):
    """Vertex pixels plus the highlight, a dark (ambient only) and a grazing pixel, found
    from the exact sphere (not from the render)."""
    p, c = exact_sphere(setup, specular)
    lum = np.nan_to_num(c.sum(axis=2), nan=-1.0)
    jh, ih = np.unravel_index(np.argmax(lum), lum.shape)
    # dark: both lights behind (N.L <= 0), as far from the silhouette as possible
    nz = np.nan_to_num(p[:, :, 2], nan=-1.0)
    q = np.nan_to_num(p)                                   # n = p on the unit sphere
    lit_any = np.zeros((H, W), bool)
    for lt in SPHERE_LIGHTS:
        if lt["kind"] == "directional":
            L = np.broadcast_to(-unit(lt["direction"]), q.shape)
        else:
            L = unit(np.asarray(lt["position"]) - q)
        lit_any |= np.einsum("...j,...j->...", q, L) > 0
    dark = np.where(~lit_any & (nz > 0), nz, -1.0)
    jd, idk = np.unravel_index(np.argmax(dark), dark.shape)
    # grazing: on the diameter towards the directional light's side, the last pixel whose
    # exact normal still has n_z >= 0.15
    L = -unit(SPHERE_LIGHTS[0]["direction"])
    a = unit(L[:2])
    for t in np.arange(0.99, 0.5, -0.005):
        ig, jg = int(round(64 + 50 * t * a[0])), int(round(64 - 50 * t * a[1]))
        if 0.15 <= nz[jg, ig] < 0.3:
            break
    out = dict(VERTEX_PIXELS)
    out.update({"highlight": (int(ih), int(jh)), "dark (both N.L < 0)": (int(idk), int(jd)),
                "grazing": (ig, jg)})
    return out


def convex_hull(pts):
    """Counter-clockwise convex hull (Andrew's monotone chain) of 2-D points."""
    pts = sorted(set(map(tuple, np.round(pts, 12))))
    cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    for q in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    return np.array(lower[:-1] + upper[:-1])


def hull_margin(hull, x, y):
    """Signed distance-like margin of points inside a ccw convex polygon (> 0 inside)."""
    a = hull
    b = np.roll(hull, -1, axis=0)
    e = b - a
    # cross(e, q - a) / |e| for every edge; inside = all positive
    m = (e[:, 0, None] * (y[None] - a[:, 1, None]) - e[:, 1, None] * (x[None] - a[:, 0, None]))
    return (m / np.linalg.norm(e, axis=1)[:, None]).min(axis=0)


@pytest.mark.parametrize("shading,specular,local_viewer", SPHERE_CASES)
def test_sphere(shading, specular, local_viewer, update_golden):
    name = f"sphere_{shading}_{specular}"
    setup = sphere_setup(local_viewer)
    frame = setup.render(shading=shading, specular=specular)
    mesh = setup.objects[0].mesh

    # coverage: exactly the pixel centres inside the projected mesh (its convex hull)
    pv = mesh.positions
    hull = convex_hull(np.stack(setup.project(pv), axis=1))
    jj, ii = np.mgrid[0:H, 0:W]
    margin = hull_margin(hull, ii.ravel().astype(float), jj.ravel().astype(float)).reshape(H, W)
    cov = frame.object_id == 0
    sure = np.abs(margin) > 1 / 128           # pixels (vertices are snapped to 1/256)
    assert np.array_equal(cov[sure], margin[sure] > 0), "coverage differs from the silhouette"
    assert np.array_equal(frame.color[~cov], np.zeros(((~cov).sum(), 3), np.uint8))

    # every covered pixel against the closed form of the shading model on this mesh
    i, j = covered(frame)
    h = hits(setup, frame, i, j)
    # only front faces are visible (bar pixel centres exactly on the silhouette, where a
    # front and a back face meet at the same depth, e.g. the vertex (-1, 0, 0) at (14, 64))
    front = np.einsum("ij,ij->i", h["face_normal"], h["d"]) < 0
    assert front[margin[j, i] > 1 / 128].all(), "a back face is visible"
    exp = expect_model(setup, frame, i, j, shading, specular)
    err = np.abs(frame.linear[j, i, :3] - exp)
    print(f"{name}: all {len(i)} covered pixels, max |render - closed form| = {err.max():.2e}")
    assert err.max() <= EXACT, (f"{name}: {int((err.max(axis=1) > EXACT).sum())} pixels differ "
                                f"from the closed form by up to {err.max():.3g}")

    gold = check_golden(name, frame, update_golden)

    # the named pixels, against the render and the stored golden
    px = named_sphere_pixels(setup, specular)
    pi = np.array([v[0] for v in px.values()])
    pj = np.array([v[1] for v in px.values()])
    exp = expect_model(setup, frame, pi, pj, shading, specular)
    if shading != "flat":
        # at a vertex pixel Gouraud and Phong both give C at the vertex with its (exact)
        # sphere normal: check that directly, independently of any interpolation
        for k, (lab, (a, b)) in enumerate(px.items()):
            if lab.startswith("vertex"):
                x, y = 0.02 * (a - 64), -0.02 * (b - 64)
                v = np.array([x, y, math.sqrt(1 - x * x - y * y)])
                assert np.linalg.norm(pv - v, axis=1).min() < 1e-12, f"{lab} is not a mesh vertex"
                exp_v = lighting(v, v, RED, setup, specular)[0]
                assert np.abs(exp[k] - exp_v).max() < 1e-9
    check_pixels(name, frame, gold, px, exp, EXACT, f"{shading} shading, {specular} specular, "
                 f"local_viewer={local_viewer}")
    # sanity of the choice: the highlight is whitish, the dark pixel dark
    lab = list(px)
    assert exp[lab.index("highlight")][1:].min() > 0.5
    assert exp[lab.index("dark (both N.L < 0)")].max() < 0.2


@pytest.mark.parametrize("specular", ["phong", "blinn"])
@pytest.mark.parametrize("local_viewer", [False, True])
def test_phong_shading_matches_exact_sphere(specular, local_viewer):
    """Phong shading of a fine (96 x 96) sphere against the lighting equation at the exact
    sphere point with the exact normal, everywhere away from the silhouette."""
    setup = sphere_setup(local_viewer, n=96)
    frame = setup.render(shading="phong", specular=specular)
    p, c = exact_sphere(setup, specular)
    sel = np.nan_to_num(p[:, :, 2], nan=-1.0) >= 0.3
    assert (frame.object_id[sel] == 0).all()
    err = np.abs(frame.linear[:, :, :3] - c)[sel].max(axis=1)
    px = named_sphere_pixels(setup, specular)
    named = {k: float(np.abs(frame.linear[b, a, :3] - c[b, a]).max()) for k, (a, b) in px.items()
             if p[b, a, 2] >= 0.3}
    print(f"96x96 phong/{specular}/local_viewer={local_viewer}: {int(sel.sum())} pixels with "
          f"n_z >= 0.3, max |render - exact sphere| = {err.max():.2e} "
          f"({255 * err.max():.2f}/255), mean {err.mean():.1e}; named: "
          + ", ".join(f"{k} {v:.1e}" for k, v in named.items()))
    assert err.max() <= TESSELLATION


# ---------------------------------------------------------------------------- fog
GREY_BLUE = dict(ambient=(0.15, 0.2, 0.3), diffuse=(0.3, 0.45, 0.75), specular=0.6,
                 shininess=40.0)
FOG_COLOR = (0.62, 0.66, 0.72)
FOG_CENTRES = [(-0.9, 0.0, 2.1), (1.2, 0.1, -0.4), (-0.2, 0.25, -3.5), (3.2, 0.8, -7.0),
               (-3.5, 1.75, -11.2)]           # 4 to 17 units from the eye
FOG_RADIUS = 0.75
FOGS = {"linear": dict(mode="linear", color=FOG_COLOR, start=3.0, end=20.0),
        "exp2": dict(mode="exp2", color=FOG_COLOR, density=0.12)}


def fog_setup(mode):
    mesh = sp.shapes.sphere(FOG_RADIUS, stacks=32, slices=32)
    objs = [Obj(mesh, GREY_BLUE, transform=sp.translate(*c)) for c in FOG_CENTRES]
    cam = dict(kind="perspective", fovy=45.0, near=0.5, far=30.0, eye=(0.0, 1.0, 6.0),
               target=(0.0, 0.0, -4.0), up=(0.0, 1.0, 0.0))
    lights = [dict(kind="directional", direction=(-0.4, -0.8, -0.5), diffuse=0.85, specular=0.8),
              dict(kind="point", position=(2.0, 2.0, 3.0), attenuation=(1.0, 0.02, 0.01),
                   diffuse=0.4, specular=0.5)]
    return Setup(objs, lights, cam, ambient=0.2, background=FOG_COLOR, fog=FOGS[mode],
                 local_viewer=True)


def fog_s(fog, c):
    c = np.abs(c)
    if fog["mode"] == "linear":
        s = (fog["end"] - c) / (fog["end"] - fog["start"])
    elif fog["mode"] == "exp":
        s = np.exp(-fog["density"] * c)
    else:
        s = np.exp(-(fog["density"] * c) ** 2)
    return np.clip(s, 0.0, 1.0)


@pytest.mark.parametrize("mode", ["linear", "exp2"])
def test_fog(mode, update_golden):
    name = f"fog_{mode}"
    setup = fog_setup(mode)
    fog = setup.fog
    frame = setup.render(shading="phong", specular="blinn")
    clear = setup.render(fog=False, shading="phong", specular="blinn")
    assert np.array_equal(frame.face_id, clear.face_id)
    assert np.array_equal(frame.depth, clear.depth)

    # every pixel: fogged = s C + (1 - s) fog colour, s at frame.depth; background untouched
    cov = frame.object_id >= 0
    s = fog_s(fog, np.where(cov, frame.depth, 0.0))[..., None]
    want = s * clear.linear[..., :3] + (1 - s) * np.asarray(FOG_COLOR)
    err = np.abs(frame.linear[..., :3] - want)[cov]
    assert err.max() <= EXACT, f"fog relation off by {err.max():.3g}"
    assert np.allclose(frame.linear[~cov, :3], FOG_COLOR, atol=1e-7)

    # named pixels: the ray through each sphere's centre, plus one near its lit rim
    px = {}
    for k, c in enumerate(FOG_CENTRES):
        u, v = setup.project(np.asarray(c))
        px[f"sphere {k} centre"] = (int(round(u[0])), int(round(v[0])))
    u, v = setup.project(np.asarray(FOG_CENTRES[0]) + 0.95 * FOG_RADIUS * unit((0.5, 0.7, 0.5)))
    px["sphere 0 upper rim"] = (int(round(u[0])), int(round(v[0])))
    ii = np.array([a for a, _ in px.values()])
    jj = np.array([b for _, b in px.values()])
    assert (frame.object_id[jj, ii] == np.array([0, 1, 2, 3, 4, 0])).all()
    # depth: the exact ray/sphere distance along the view axis, to the chord sag (32 x 32)
    o, d = setup.rays(ii, jj)
    cen = np.array([FOG_CENTRES[k] for k in frame.object_id[jj, ii]])
    oc = o - cen
    bq = np.einsum("ij,ij->i", oc, d)
    t = -bq - np.sqrt(bq * bq - (np.einsum("ij,ij->i", oc, oc) - FOG_RADIUS ** 2))
    _, f, _, _ = setup.basis()
    depth_exact = (t[:, None] * d) @ f
    sag = FOG_RADIUS * (1 - math.cos(math.pi / 32)) * 2
    derr = np.abs(frame.depth[jj, ii] - depth_exact)
    assert derr.max() <= sag, f"depth off the exact sphere by {derr.max():.3g} (sag {sag:.3g})"
    h = hits(setup, frame, ii, jj)
    assert np.allclose(frame.depth[jj, ii], h["depth"], atol=1e-5)
    # the unfogged colour from the closed form, then the fog formula at the exact depth
    C = expect_model(setup, frame, ii, jj, "phong", "blinn")
    sk = fog_s(fog, h["depth"])[:, None]
    exp = sk * C + (1 - sk) * np.asarray(FOG_COLOR)
    print(f"{name}: fog factors s = {np.array2string(sk[:, 0], precision=3)}; "
          f"depth vs exact sphere max {derr.max():.2e} (sag bound {sag:.2e})")
    assert np.abs(clear.linear[jj, ii, :3] - C).max() <= EXACT
    gold = check_golden(name, frame, update_golden)
    check_pixels(name, frame, gold, px, exp, EXACT, f"{mode} fog")
    assert sk.max() - sk.min() > 0.3, "the spheres should be visibly fogged differently"


# ---------------------------------------------------------------------------- two-sided
GOLD = dict(ambient=(0.25, 0.2, 0.05), diffuse=(0.85, 0.65, 0.15), specular=0.7,
            shininess=25.0)
TEAL = dict(ambient=(0.05, 0.2, 0.22), diffuse=(0.1, 0.6, 0.65), specular=0.3, shininess=10.0)


def cylinder_setup():
    mesh = sp.shapes.cylinder(radius=0.8, height=1.6, slices=32, stacks=1, caps=False)
    cam = dict(kind="perspective", fovy=40.0, near=0.5, far=20.0, eye=(0.6, 2.6, 3.2),
               target=(0.0, -0.15, 0.0), up=(0.0, 1.0, 0.0))
    lights = [dict(kind="point", position=(0.2, 2.2, 0.4), attenuation=(1.0, 0.1, 0.05),
                   ambient=0.05, diffuse=0.9, specular=0.9),
              dict(kind="directional", direction=(-0.6, -0.5, -0.7), diffuse=0.6, specular=0.6)]
    return Setup([Obj(mesh, GOLD, back=TEAL)], lights, cam, ambient=0.2,
                 background=(0.08, 0.08, 0.1), two_sided=True, local_viewer=True)


def test_two_sided_cylinder(update_golden):
    name = "two_sided_cylinder"
    setup = cylinder_setup()
    frame = setup.render(shading="phong", specular="blinn")
    i, j = covered(frame)
    h = hits(setup, frame, i, j)
    back = np.einsum("ij,ij->i", h["face_normal"], h["d"]) > 0
    assert 500 < back.sum() and 500 < (~back).sum(), "need both the inside and outside in view"
    exp = expect_model(setup, frame, i, j, "phong", "blinn")
    err = np.abs(frame.linear[j, i, :3] - exp)
    print(f"{name}: {len(i)} covered pixels ({int(back.sum())} inside / back faces), "
          f"max |render - closed form| = {err.max():.2e}")
    assert err.max() <= EXACT

    # named pixels: inside brightest, inside darkest, outside brightest, outside grazing
    lum = exp.sum(axis=1)
    pick = lambda k: (int(i[k]), int(j[k]))
    ib, ob = np.nonzero(back)[0], np.nonzero(~back)[0]
    ndv = np.abs(np.einsum("ij,ij->i", h["face_normal"], h["d"]))
    px = {"inside brightest": pick(ib[np.argmax(lum[ib])]),
          "inside darkest": pick(ib[np.argmin(lum[ib])]),
          "inside centre": pick(ib[np.argmin(np.hypot(i[ib] - i[ib].mean(), j[ib] - j[ib].mean()))]),
          "outside highlight": pick(ob[np.argmax(lum[ob])]),
          "outside grazing": pick(ob[np.argmin(ndv[ob])])}
    ii = np.array([a for a, _ in px.values()])
    jj = np.array([b for _, b in px.values()])
    e = expect_model(setup, frame, ii, jj, "phong", "blinn")
    # the inside really is the back material, lit with the flipped normal: the same pixels
    # with one-sided lighting (front material, outward normal) come out differently
    one = Setup(setup.objects, setup.lights, setup.camera, setup.ambient, setup.background,
                two_sided=False, local_viewer=True)
    e_one = expect_model(one, frame, ii[:3], jj[:3], "phong", "blinn")
    assert (np.abs(e_one - e[:3]).max(axis=1) > 0.05).all()
    gold = check_golden(name, frame, update_golden)
    check_pixels(name, frame, gold, px, e, EXACT, "two-sided, back material inside")


# ---------------------------------------------------------------------------- texture
CHECKS = 8            # checks per side
TEX = 128             # texels per side
COLOR_A = np.array([0.92, 0.82, 0.25])
COLOR_B = np.array([0.12, 0.3, 0.78])
PLANE = 40.0          # side of the plane (world units)
REPEAT = 5            # the texture repeats REPEAT times across it: one check per unit


def checkerboard():
    """(TEX, TEX, 3) float image, row 0 = the top of the picture (t = 1): the check at
    (floor(8 s), floor(8 t)) is COLOR_A where the sum is even."""
    s = (np.arange(TEX) + 0.5) / TEX
    t = 1.0 - (np.arange(TEX) + 0.5) / TEX
    par = (np.floor(CHECKS * s)[None, :] + np.floor(CHECKS * t)[:, None]) % 2
    return np.where(par[..., None] == 0, COLOR_A, COLOR_B).astype(np.float32)


def plane_setup():
    tex = sp.Texture(checkerboard(), filter="trilinear", wrap="repeat", env="modulate")
    mat = dict(ambient=0.3, diffuse=0.8, specular=0.0, texture=tex)
    cam = dict(kind="perspective", fovy=50.0, near=0.05, far=60.0, eye=(0.0, 0.45, 4.3),
               target=(1.2, 0.0, -3.0), up=(0.0, 1.0, 0.0))
    lights = [dict(kind="directional", direction=(0.3, -1.0, -0.4), diffuse=0.9, specular=0.0)]
    base = sp.shapes.plane(PLANE, PLANE)
    mesh = sp.Mesh(base.positions, base.faces, base.normals, base.uvs * REPEAT)
    return Setup([Obj(mesh, mat)], lights, cam, ambient=0.2,
                 background=(0.55, 0.7, 0.9), local_viewer=True)


def plane_uv(setup, i, j):
    """Analytic (u, v) where the pixel-centre rays meet the plane y = 0 (u along +x, v
    along -z, as shapes.plane lays them out, times REPEAT), NaN where they miss."""
    o, d = setup.rays(i, j)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 1] / d[:, 1]
    p = o + t[:, None] * d
    u = REPEAT * (p[:, 0] / PLANE + 0.5)
    v = REPEAT * (0.5 - p[:, 2] / PLANE)
    depth = (p - setup.basis()[0]) @ setup.basis()[1]
    bad = ~(t > 0) | (u < 0) | (u > REPEAT) | (v < 0) | (v > REPEAT) | (depth > setup.camera["far"])
    u[bad] = np.nan
    v[bad] = np.nan
    return u, v


def test_textured_plane(update_golden):
    name = "textured_plane"
    setup = plane_setup()
    frame = setup.render(shading="phong", specular="blinn")
    # the constant lit colour (a directional light, no specular: ka Ia + kd Id N.L
    # everywhere on the plane), then MODULATE
    lit = lighting((0.0, 0.0, 0.0), (0.0, 1.0, 0.0), setup.objects[0].material, setup, "blinn")[0]
    assert np.ptp(lit) == 0
    lit = float(lit[0])
    jj, ii = np.mgrid[0:H, 0:W]
    ii, jj = ii.ravel(), jj.ravel()
    u, v = plane_uv(setup, ii, jj)
    cov = (frame.object_id[jj, ii] == 0)
    assert np.array_equal(cov, np.isfinite(u)), "coverage differs from the analytic plane"
    # lambda from the analytic uv of the neighbouring pixel centres (right, and up)
    ur, vr = plane_uv(setup, ii + 1, jj)
    uu, vu = plane_uv(setup, ii, jj - 1)
    rho = np.maximum(np.hypot((ur - u) * TEX, (vr - v) * TEX), np.hypot((uu - u) * TEX, (vu - v) * TEX))
    lam = np.log2(rho)
    # distance of the sample point from the nearest check edge, in level-0 texels
    cs = TEX / CHECKS
    fu, fv = (u * TEX) % cs, (v * TEX) % cs
    edge = np.minimum(np.minimum(fu, cs - fu), np.minimum(fv, cs - fv))
    parity = (np.floor(CHECKS * u) + np.floor(CHECKS * v)) % 2
    # pure: every mip level used (floor(lambda) + 1 <= 3) is uniform within 4 texels here
    pure = cov & np.isfinite(lam) & (lam <= 2.5) & (edge >= 4.5)
    flat = cov & np.isfinite(lam) & (lam >= 5.5)       # levels >= 5: the uniform mean
    want = np.where(parity[:, None] == 0, COLOR_A, COLOR_B) * lit
    got = frame.linear[jj, ii, :3]
    e_pure = np.abs(got - want)[pure].max()
    e_flat = np.abs(got - 0.5 * (COLOR_A + COLOR_B) * lit)[flat].max()
    print(f"{name}: lit = {lit:.4f}; {int(pure.sum())} pixels inside checks (lambda <= 2.5) "
          f"max err {e_pure:.2e}; {int(flat.sum())} grazing pixels (lambda >= 5.5) max err "
          f"{e_flat:.2e}")
    assert pure.sum() > 1000 and flat.sum() > 50
    assert e_pure <= 1e-5 and e_flat <= 1e-5

    # named pixels
    idx = np.arange(len(ii))
    near = idx[pure & (jj > 110)]
    mid = idx[pure & (lam > 1.5)]
    far = idx[flat]
    pick = lambda sel, key: int(sel[np.argmax(key[sel])])
    chosen = {"near, magnified": pick(near, edge), "mid, lambda 1.5-2.5": pick(mid, edge),
              "grazing, lambda>=5.5": pick(far, -np.abs(ii - 64).astype(float))}
    px = {k: (int(ii[q]), int(jj[q])) for k, q in chosen.items()}
    exp = np.array([want[q] if k != "grazing, lambda>=5.5" else 0.5 * (COLOR_A + COLOR_B) * lit
                    for k, q in chosen.items()])
    for k, q in chosen.items():
        print(f"  {k}: uv = ({u[q]:.4f}, {v[q]:.4f}), lambda = {lam[q]:.2f}")
    gold = check_golden(name, frame, update_golden)
    check_pixels(name, frame, gold, px, exp, 1e-5, "checkerboard x lit colour at the analytic uv")


# ---------------------------------------------------------------------------- transparency
GREEN = dict(ambient=(0.05, 0.25, 0.08), diffuse=(0.15, 0.7, 0.25), specular=0.5, shininess=20.0)
GLASS = dict(ambient=(0.1, 0.12, 0.3), diffuse=(0.2, 0.35, 0.9), specular=0.9, shininess=60.0,
             alpha=0.5)
TRANS_BG = (0.1, 0.12, 0.16)


def transparency_setup(glass=True, glass_alpha=0.5, opaque=True):
    objs = []
    if opaque:
        objs.append(Obj(sp.shapes.sphere(0.75, stacks=32, slices=32), GREEN,
                        transform=sp.translate(0.3, -0.25, -0.8)))
    if glass:
        objs.append(Obj(sp.shapes.sphere(0.6, stacks=32, slices=32), {**GLASS, "alpha": glass_alpha},
                        transform=sp.translate(-0.3, 0.3, 0.6)))
    return Setup(objs, SPHERE_LIGHTS, ORTHO, ambient=0.2, background=TRANS_BG, local_viewer=True)


def test_transparency(update_golden):
    name = "transparency"
    kw = dict(shading="phong", specular="blinn", backface_culling=True)
    setup = transparency_setup()
    frame = setup.render(**kw)
    behind = transparency_setup(glass=False).render(**kw)            # the opaque sphere alone
    solid_setup = transparency_setup(glass_alpha=1.0)
    solid = solid_setup.render(**kw)                                 # the glass made opaque
    # transparent surfaces write no depth, ids or normals
    assert np.array_equal(frame.object_id, behind.object_id)
    assert np.array_equal(frame.depth, behind.depth)
    glass_px = solid.object_id == 1
    over_bg = glass_px & (behind.object_id < 0)
    over_op = glass_px & (behind.object_id == 0)
    rest = ~glass_px
    assert over_bg.sum() > 300 and over_op.sum() > 300
    a = 0.5
    want = np.where(over_bg[..., None], a * solid.linear[..., :3] + (1 - a) * np.asarray(TRANS_BG),
                    np.where(over_op[..., None],
                             a * solid.linear[..., :3] + (1 - a) * behind.linear[..., :3],
                             behind.linear[..., :3]))
    err = np.abs(frame.linear[..., :3] - want).max()
    print(f"{name}: {int(over_bg.sum())} pixels glass over background, {int(over_op.sum())} "
          f"glass over the opaque sphere; max |render - blend| = {err:.2e}")
    assert err <= EXACT
    assert np.allclose(frame.alpha, 1.0)
    assert np.array_equal(frame.linear[rest], behind.linear[rest])

    # C of both spheres from the closed form, on every pixel each covers
    for fr, st, k in ((solid, solid_setup, 1), (behind, transparency_setup(glass=False), 0)):
        i, j = covered(fr, k)
        e = np.abs(fr.linear[j, i, :3] - expect_model(st, fr, i, j, "phong", "blinn")).max()
        assert e <= EXACT, f"sphere {k}: closed form off by {e:.3g}"

    # named pixels: glass over background (lit side and dark side), glass over the opaque
    # sphere, the glass highlight, the opaque sphere alone
    i, j = covered(solid, 1)
    Cg = expect_model(solid_setup, solid, i, j, "phong", "blinn")
    lum = Cg.sum(axis=1)
    ob = over_bg[j, i]
    oo = over_op[j, i]
    pick = lambda sel, key: (int(i[sel][np.argmax(key[sel])]), int(j[sel][np.argmax(key[sel])]))
    px = {"glass highlight": pick(ob | oo, lum), "glass over bg, dark": pick(ob, -lum),
          "glass over bg, lit": pick(ob, lum * (lum < 0.8 * lum.max())),
          "glass over opaque": pick(oo, -np.abs(i - i[oo].mean()) - np.abs(j - j[oo].mean()))}
    bi, bj = covered(behind, 0)
    free = ~glass_px[bj, bi]
    k = np.argmin(np.hypot(bi[free] - 96, bj[free] - 96))
    px["opaque alone"] = (int(bi[free][k]), int(bj[free][k]))
    ii = np.array([p[0] for p in px.values()])
    jj = np.array([p[1] for p in px.values()])
    Cg = np.zeros((len(ii), 3))
    m = solid.object_id[jj, ii] == 1
    Cg[m] = expect_model(solid_setup, solid, ii[m], jj[m], "phong", "blinn")
    bsetup = transparency_setup(glass=False)
    Co = np.tile(np.asarray(TRANS_BG), (len(ii), 1))
    mo = behind.object_id[jj, ii] == 0
    Co[mo] = expect_model(bsetup, behind, ii[mo], jj[mo], "phong", "blinn")
    exp = np.where(m[:, None], a * Cg + (1 - a) * Co, Co)
    gold = check_golden(name, frame, update_golden)
    check_pixels(name, frame, gold, px, exp, EXACT, "0.5 C_glass + 0.5 (background | C_opaque)")


# ---------------------------------------------------------------------------- Lambert
@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_lambert_45_degrees(shading):
    """A plane facing the orthographic camera, diffuse 1, no ambient anywhere, no
    specular: a directional light at 45 degrees gives cos 45 = 1/sqrt(2) on every pixel
    (round(255/sqrt 2) = 180), head-on 1 (255)."""
    def frame(direction):
        scene = sp.Scene(ambient=0.0, background=(0.0, 0.0, 0.0))
        scene.add(sp.shapes.plane(4.0, 4.0), sp.Material(ambient=0.0, diffuse=1.0, specular=0.0),
                  transform=sp.rotate(90.0, (1.0, 0.0, 0.0)))       # +y -> +z: faces the camera
        scene.add(sp.DirectionalLight(direction=direction))
        cam = sp.Camera.ortho(-1.2, 1.2, -1.2, 1.2, 1.0, 10.0,
                              eye_from_world=sp.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)))
        return sp.render(scene, cam, 32, 32, shading=shading)
    f45 = frame((0.0, -1.0, -1.0))
    assert (f45.object_id == 0).all()
    np.testing.assert_allclose(f45.linear[..., :3], 1 / math.sqrt(2), atol=1e-6, rtol=0)
    assert (f45.color == 180).all()
    f0 = frame((0.0, 0.0, -1.0))
    np.testing.assert_allclose(f0.linear[..., :3], 1.0, atol=1e-6, rtol=0)
    assert (f0.color == 255).all()
