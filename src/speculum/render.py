"""``render(scene, camera, width, height, ...) -> Frame``: the scene API's one entry point.

It lowers the scene (meshes placed by their transforms, materials, lights in eye space,
the light model and fog) to the pipeline's arrays and calls ``raster.pipeline.draw``,
the same call the GL state machine makes.
"""
import io
import math

import numpy as np

from .core import transforms as T
from .core import workspace as ws
from .core.color import srgb_encode, to_u8
from .core.jit import sized
from .lighting.lights import pack_lights
from .lighting.material import CM_AMBIENT_AND_DIFFUSE, CM_BOTH, MATERIAL_SIZE, M_TEXTURE
from .lighting.models import SPECULAR_MODELS
from .raster.pipeline import Geometry, check_size, draw
from .shading.fog import FOG_MODES
from .shading.vertex import transform_vertices
from .shading.fragment import (P_AMBIENT, P_FOG_COLOR, P_FOG_DENSITY, P_FOG_END, P_FOG_MODE,
                               P_FOG_START, P_LIGHTING, P_LOCAL_VIEWER, P_N_LIGHTS,
                               P_SEPARATE_SPECULAR, P_SHADE, P_SIZE, P_SPECULAR, P_TWO_SIDED,
                               SHADING_MODELS)

OUTPUTS = ("linear", "srgb")


class Frame:
    """A rendered image and its auxiliary buffers (all top row first).

    color:     (H, W, 3) uint8   the image, encoded as ``output`` says
    rgba:      (H, W, 4) uint8   the image with ``alpha``
    alpha:     (H, W) float32    coverage / opacity: 1 on opaque surfaces, the composited
                                 alpha of transparent ones, the background's alpha elsewhere
    linear:    (H, W, 4) float32 the colour before 8-bit encoding (linear, clamped to [0, 1])
    depth:     (H, W) float32    eye-space depth -z_eye of the nearest opaque surface (the
                                 distance along the viewing axis, in scene units); +inf where
                                 there is background
    normal:    (H, W, 3) float32 world-space unit shading normal of that surface (the
                                 interpolated normal; the face normal when flat); 0 on background
    face_id:   (H, W) int32      index of that face within its object's mesh, -1 on background
    object_id: (H, W) int32      index of the object in ``scene.objects``, -1 on background

    Transparent surfaces are blended into ``color`` but, as drawn with depth writes off,
    do not change depth, normal, face_id or object_id.

    A rasterized frame with linear output and nothing transparent is resolved straight
    into its 8-bit image, the bytes ``to_u8`` makes of the float colour; ``linear`` (and
    ``alpha``) are then shaded on first access, by the same pass into a float buffer, so
    a render that only wants the image writes a quarter of the memory.
    """

    def __init__(self, linear, ids, aux, face_offsets, world_from_eye_rot, output="linear",
                 context=None, rgba8=None, face_orders=None):
        # linear: (H, W, 4) float32, or a function that makes it (called once, on first
        # use); rgba8: None, or (H, W) uint32, the 8-bit RGBA image (top row first) of
        # that linear colour, which ``color`` and ``rgba`` then read
        self._linear = linear
        self._rgba8 = rgba8
        self.output = output
        self._context = context
        # auxiliary buffers are derived on first use: a render that only wants the colour
        # does not pay for them.  aux() -> (eye-space normals, z_eye), top row first
        # ids are draw positions; face_orders (one per object, None: the mesh's order)
        # map an object's draw positions to its mesh's face numbers
        self._raw = dict(ids=ids, aux=aux, face_offsets=face_offsets, rot=world_from_eye_rot,
                         face_orders=face_orders)
        self._cache = {}

    def _aux(self, name):
        if name not in self._cache:
            r = self._raw
            ids = r["ids"]
            covered = ids >= 0
            if name in ("depth", "normal") and "normal_eye" not in r:
                r["normal_eye"], r["z_eye"] = r["aux"]()
            if name == "depth":
                v = np.where(covered, -r["z_eye"], np.inf).astype(np.float32)
            elif name == "normal":
                n = r["normal_eye"]
                v = (n.reshape(-1, 3) @ r["rot"].T).reshape(n.shape).astype(np.float32)
            elif name == "object_id":
                v = np.where(covered, np.searchsorted(r["face_offsets"], ids, side="right") - 1,
                             -1).astype(np.int32)
            else:  # face_id
                obj = self._aux("object_id")
                v = np.where(covered, ids - r["face_offsets"][np.maximum(obj, 0)], -1).astype(np.int32)
                orders = r["face_orders"] or ()
                for k, order in enumerate(orders):
                    if order is not None:        # drawn in a spatial order
                        here = obj == k
                        v[here] = order[v[here]]
            self._cache[name] = v
        return self._cache[name]

    depth = property(lambda self: self._aux("depth"))
    normal = property(lambda self: self._aux("normal"))
    face_id = property(lambda self: self._aux("face_id"))
    object_id = property(lambda self: self._aux("object_id"))

    @property
    def linear(self):
        if callable(self._linear):
            self._linear = self._linear()
        return self._linear

    @property
    def width(self):
        return self._raw["ids"].shape[1]

    @property
    def height(self):
        return self._raw["ids"].shape[0]

    @property
    def alpha(self):
        return self.linear[:, :, 3]

    def _bytes(self):
        """The 8-bit image as (H, W, 4) uint8 (a view), or None."""
        if self._rgba8 is None:
            return None
        H, W = self._rgba8.shape
        return self._rgba8.view(np.uint8).reshape(H, W, 4)

    @property
    def color(self):
        b = self._bytes()
        if b is not None:
            return np.ascontiguousarray(b[:, :, :3])
        rgb = self.linear[:, :, :3]
        return to_u8(srgb_encode(rgb) if self.output == "srgb" else rgb)

    @property
    def rgba(self):
        b = self._bytes()
        if b is not None:
            return b.copy()
        return np.concatenate([self.color, to_u8(self.alpha)[:, :, None]], axis=2)

    def to_pil(self, alpha=False):
        from PIL import Image
        return Image.fromarray(self.rgba if alpha else self.color, "RGBA" if alpha else "RGB")

    def save(self, path, alpha=False):
        """Write the image (PNG, JPEG, ... by the file extension, through Pillow)."""
        self.to_pil(alpha).save(path)

    def _repr_png_(self):
        buf = io.BytesIO()
        self.to_pil().save(buf, format="PNG")
        return buf.getvalue()

    def explain(self, x, y):
        """Every term of the lighting equation at pixel (x, y) (x right, y down from the
        top-left), evaluated with the plain NumPy reference at the surface point seen
        there.  Returns a dict; ``print(frame.explain(x, y)["text"])`` shows it."""
        from .lighting.reference import lighting_terms
        if self._context is None:
            raise RuntimeError("explain() needs a rasterized frame (method='raster') rendered "
                               "with samples=1")
        ctx = self._context
        H = self.height
        row = H - 1 - int(y)
        f_global = int(ctx["ids"][row, int(x)])
        if f_global < 0:
            return {"pixel": (x, y), "surface": None, "text": f"pixel ({x}, {y}): background"}
        g = ctx["geom"]
        binv = ctx["binv"]
        W = self.width
        xn = 2.0 * (int(x) + 0.5) / W - 1.0
        yn = 2.0 * (row + 0.5) / H - 1.0
        b = binv[f_global].reshape(3, 3) @ np.array([xn, yn, 1.0])
        b /= b.sum()
        vi = g.faces[f_global]
        p = b @ g.p_eye[vi]
        n = b @ g.n_eye[vi]
        n = n / np.linalg.norm(n) if np.linalg.norm(n) > 0 else n
        mat = ctx["materials"][g.fmat[f_global], 0].copy()
        if g.vcm[vi[0]]:
            c = b @ g.vcolor[vi]
            mat[3:6] = c[:3]
            mat[6:9] = c[:3]
        terms = lighting_terms(p, n, mat, ctx["lights"][:ctx["n_lights"]], ctx["ambient"],
                               ctx["local_viewer"], ctx["specular"])
        fmt = lambda a: "(" + ", ".join(f"{v:.4f}" for v in np.ravel(a)) + ")"
        lines = [f"pixel ({x}, {y}): object {int(self.object_id[int(y), int(x)])}, "
                 f"face {int(self.face_id[int(y), int(x)])}, p_eye {fmt(p)}, n_eye {fmt(n)}",
                 f"  emission      {fmt(terms['emission'][0])}",
                 f"  scene ambient {fmt(terms['scene_ambient'][0])}"]
        for i, t in enumerate(terms["lights"]):
            lines.append(f"  light {i}: N.L {t['N.L'][0]:.4f}  attenuation {t['attenuation'][0]:.4f}"
                         f"  spot {t['spot'][0]:.4f}")
            for k in ("ambient", "diffuse", "specular"):
                lines.append(f"    {k:<9} {fmt(t[k][0])}")
        lines.append(f"  primary   {fmt(terms['primary'][0])}  secondary {fmt(terms['secondary'][0])}")
        lines.append(f"  pixel     {fmt(self.linear[int(y), int(x)])}  "
                     f"(shading model {ctx['shading']}: only 'phong' evaluates the equation here)")
        terms.update(pixel=(x, y), p_eye=p, n_eye=n, text="\n".join(lines))
        return terms

    def __repr__(self):
        return f"Frame({self.width}x{self.height}, output={self.output!r})"


def _check_choice(name, value, choices):
    if value not in choices:
        raise ValueError(f"{name} must be one of {tuple(choices)}, got {value!r}")


_NORMAL_TRANSFORMS = {}      # eye_from_object bytes -> (normal matrix, mirrored)


def _normal_transform(eye_from_object):
    """(the normal matrix (3, 3), whether the transform mirrors) of an object's
    eye_from_object (4, 4), remembered for the matrices of the last frames: a static
    scene's objects ask for the same ones every frame (a 3x3 inverse through LAPACK costs
    more than a small mesh's vertex stage)."""
    key = eye_from_object.tobytes()
    out = _NORMAL_TRANSFORMS.get(key)
    if out is None:
        out = (T.normal_matrix(eye_from_object), bool(np.linalg.det(eye_from_object[:3, :3]) < 0))
        if len(_NORMAL_TRANSFORMS) >= 256:
            _NORMAL_TRANSFORMS.pop(next(iter(_NORMAL_TRANSFORMS)))
        _NORMAL_TRANSFORMS[key] = out
    return out


def lower_scene(scene, camera, width, height, spatial=True):
    """Scene -> (Geometry, materials, textures, lights, n_lights, face offsets per object,
    face orders per object).  spatial: opaque large meshes in a spatial face order (the
    rasterizer's; ``Mesh.draw_arrays``), their face_orders mapping draw positions to the
    mesh's faces (None: in order)."""
    eye_from_world = camera.eye_from_world
    if camera.near is not None and camera.far is not None:
        near, far = camera.near, camera.far      # no need to bound the scene
    else:
        near, far = camera.clip_range(*scene.bounds())
    clip_from_eye = camera.projection(width, height, near, far)

    textures, tex_index = [], {}
    mat_rows = []
    objects = scene.objects
    # what the draw's arrays need, in one walk over the objects (a frame's fixed cost is
    # most of a small draw's: measured)
    V_total = F_total = 0
    any_uv = any_color = False
    see_through = []
    for obj in objects:
        mesh = obj.mesh
        V_total += mesh.n_vertices
        F_total += mesh.n_faces
        any_uv = any_uv or mesh.uvs is not None
        colors = mesh.colors
        any_color = any_color or colors is not None
        # an opaque object's large mesh is drawn in a spatial order of its faces
        # (``geometry.fetch_order``); a transparent one's faces keep theirs
        see_through.append(obj.material.transparent or obj.back_material.transparent or (
            colors is not None and bool((colors[:, 3] < 1).any())))
    # the draw's arrays, filled object by object (no per-object temporaries to concatenate)
    # (from the workspace pool: memory of earlier frames, not fresh pages)
    p_eye = ws.empty("scene.p_eye", (V_total, 3))
    n_eye = ws.empty("scene.n_eye", (V_total, 3))
    clip = ws.empty("scene.clip", (V_total, 4))
    # what most draws have none of is read from shared zeros, not filled per frame
    uv = ws.zeros("scene.uv", (V_total, 2)) if any_uv else ws.shared_zeros((V_total, 2))
    vcolor = ws.zeros("scene.vcolor", (V_total, 4)) if any_color else ws.shared_zeros((V_total, 4))
    vcm = ws.zeros("scene.vcm", V_total, np.int8) if any_color else ws.shared_zeros(V_total, np.int8)
    in_order = [t or not spatial for t in see_through]
    one = len(objects) == 1      # one object: its face array as it is, no copy
    vmat = ws.shared_zeros(V_total, np.int32) if one else ws.empty("scene.vmat", V_total, np.int32)
    faces = (objects[0].mesh.draw_arrays(spatial=not in_order[0])[0] if one
             else ws.empty("scene.faces", (F_total, 3), np.int32))
    fmat = ws.shared_zeros(F_total, np.int32) if one else ws.empty("scene.fmat", F_total, np.int32)
    mirrored = ws.empty("scene.mirrored", F_total, np.bool_)
    transparent = ws.empty("scene.transparent", F_total, np.bool_)
    v_off = 0
    face_offsets = [0]
    face_orders = []
    for k, obj in enumerate(objects):
        mesh = obj.mesh
        rows = []
        for mat in (obj.material, obj.back_material):
            ti = -1
            if mat.texture is not None:
                key = id(mat.texture)
                if key not in tex_index:
                    tex_index[key] = len(textures)
                    textures.append(mat.texture)
                ti = tex_index[key]
            rows.append(mat.packed(ti))
        mat_rows.append(rows)
        eye_from_object = eye_from_world @ obj.transform
        V, F = mesh.n_vertices, mesh.n_faces
        f_off = face_offsets[-1]
        # (a large opaque mesh's faces in a spatial order and its vertices in the order
        # those faces use them: ``fetch_order``)
        mesh_faces, positions, normals, uvs, colors, face_order = mesh.draw_arrays(
            spatial=not in_order[k])
        face_orders.append(face_order)
        normal_matrix, mirrored_now = _normal_transform(eye_from_object)
        sized(transform_vertices, V)(positions, normals, eye_from_object, normal_matrix,
                                     clip_from_eye, p_eye, n_eye, clip, v_off)
        if uvs is not None:
            uv[v_off:v_off + V] = uvs
        if colors is not None:
            vcolor[v_off:v_off + V] = colors
            vcm[v_off:v_off + V] = CM_AMBIENT_AND_DIFFUSE | CM_BOTH
        if not one:
            vmat[v_off:v_off + V] = k
            np.add(mesh_faces, v_off, out=faces[f_off:f_off + F])
            fmat[f_off:f_off + F] = k
        mirrored[f_off:f_off + F] = mirrored_now
        transparent[f_off:f_off + F] = see_through[k]
        v_off += V
        face_offsets.append(f_off + F)
    geom = Geometry(p_eye=p_eye, n_eye=n_eye, clip=clip, uv=uv, vcolor=vcolor, vcm=vcm,
                    vmat=vmat, faces=faces, fmat=fmat, mirrored=mirrored, transparent=transparent,
                    any_transparent=any(t and o.mesh.n_faces > 0
                                        for t, o in zip(see_through, objects)),
                    any_color_material=any_color and any(
                        o.mesh.colors is not None and o.mesh.n_vertices > 0 for o in objects))
    materials = (np.array(mat_rows, dtype=np.float64) if mat_rows
                 else np.zeros((1, 2, MATERIAL_SIZE)))
    if not mat_rows:
        materials[:, :, M_TEXTURE] = -1
    lights = pack_lights(scene.lights, eye_from_world)
    return (geom, materials, textures, lights, len(scene.lights), np.array(face_offsets),
            face_orders)


def render(scene, camera, width=640, height=480, shading="phong", specular="blinn",
           perspective_correct=True, backface_culling=False, flat="centroid", samples=1,
           output="linear", lighting=True, threads=None, method="raster", max_depth=8, seed=0):
    """Render ``scene`` as seen by ``camera`` into a :class:`Frame`.

    shading: "flat" (the illumination model once per polygon), "gouraud" (per vertex,
        colours interpolated) or "phong" (normals interpolated, renormalised, per pixel).
    specular: "blinn" (N.H)^n or "phong" (R.V)^n.
    perspective_correct: False interpolates linearly in screen space (the lecture's
        perspective-distortion artefact).
    backface_culling: drop faces whose window-space winding is clockwise (N.V < 0).
    flat: "centroid" (the face normal at the centroid) or "provoking" (OpenGL's
        glShadeModel(GL_FLAT): the colour computed at the face's last vertex).
    samples: 1 (exact masks: every pixel is one face or background) or a square number
        (4, 9, 16): supersampling on a regular k x k grid per pixel, box-filtered (the
        mean of the samples); depth, normal and ids then come from the nearest sample.
    output: "linear" (default: the lighting values are written as they are, as OpenGL does
        without GL_FRAMEBUFFER_SRGB, so pixels match Mesa and the formulas can be read off
        the image: Lambert at 45 degrees gives round(255 / sqrt 2) = 180) or "srgb" (the
        values treated as linear light and sRGB-encoded for display).
    lighting: False draws the material's diffuse colour (or the vertex colours) unlit.
    threads: number of threads (default: Numba's); the image is the same for any number.
    method: "raster" (the pipeline) or "raytrace" (Whitted ray tracing of the same scene
        with the same local lighting equation, plus reflection, refraction and shadows;
        ``max_depth`` bounds the ray tree, ``samples`` are stratified per pixel with
        ``seed``; see ``speculum.raytrace``).
    """
    _check_choice("method", method, ("raster", "raytrace"))
    if method == "raytrace":
        from .raytrace import render_raytrace
        _check_choice("specular", specular, SPECULAR_MODELS)
        _check_choice("output", output, OUTPUTS)
        check_size(width, height)
        return render_raytrace(scene, camera, width, height, specular=specular, samples=samples,
                               max_depth=max_depth, seed=seed, output=output, threads=threads)
    _check_choice("shading", shading, SHADING_MODELS)
    _check_choice("specular", specular, SPECULAR_MODELS)
    _check_choice("flat", flat, ("centroid", "provoking"))
    _check_choice("output", output, OUTPUTS)
    k = math.isqrt(int(samples)) if isinstance(samples, (int, np.integer)) and samples > 0 else 0
    if k * k != samples:
        raise ValueError(f"samples must be a square number (1, 4, 9, 16, ...), got {samples!r}")
    check_size(width, height)
    if k != 1:
        check_size(width * k, height * k)
    W, H = width * k, height * k

    geom, materials, textures, lights, n_lights, face_offsets, face_orders = lower_scene(
        scene, camera, W, H)
    params = np.zeros(P_SIZE)
    params[P_AMBIENT:P_AMBIENT + 3] = scene.ambient
    params[P_LOCAL_VIEWER] = scene.local_viewer
    params[P_SPECULAR] = SPECULAR_MODELS[specular]
    params[P_TWO_SIDED] = scene.two_sided
    params[P_SHADE] = SHADING_MODELS[shading]
    params[P_LIGHTING] = bool(lighting)
    params[P_N_LIGHTS] = n_lights
    params[P_SEPARATE_SPECULAR] = scene.separate_specular
    if scene.fog is not None:
        params[P_FOG_MODE] = FOG_MODES[scene.fog.mode]
        params[P_FOG_START] = scene.fog.start
        params[P_FOG_END] = scene.fog.end
        params[P_FOG_DENSITY] = scene.fog.density
        params[P_FOG_COLOR:P_FOG_COLOR + 3] = scene.fog.color
    # the 8-bit image straight from the resolve when it is the float colour's to_u8
    # (linear output, one sample a pixel)
    buf = draw(geom, materials, textures, lights, n_lights, params, W, H,
               background=scene.background, cull_back=backface_culling,
               perspective_correct=perspective_correct, flat_provoking=(flat == "provoking"),
               n_threads=threads, keep_depth=k > 1, rgba8=k == 1 and output == "linear")

    # framebuffers are bottom row first (GL window y): flip to top row first
    rgba8 = None
    if buf.rgba8 is not None:
        rgba8 = buf.rgba8[::-1]
        color = _FlippedColor(buf)
    else:
        color = buf.color[::-1]
    ids = buf.ids[::-1]
    pick = None
    if k > 1:
        color = color.reshape(height, k, width, k, 4).mean(axis=(1, 3), dtype=np.float64)
        # aux buffers: the nearest of the k*k samples (smallest window depth)
        zz = buf.depth[::-1].reshape(height, k, width, k).transpose(0, 2, 1, 3).reshape(height, width, k * k)
        pick = np.argmin(zz, axis=2)

    def take(a):
        if pick is None:
            return a
        a = a.reshape(height, k, width, k, -1).transpose(0, 2, 1, 3, 4).reshape(height, width, k * k, -1)
        return np.take_along_axis(a, pick[:, :, None, None], axis=2)[:, :, 0]

    ids = take(ids[..., None])[..., 0] if k > 1 else ids

    def aux():
        normal, z_eye = buf.aux()
        return take(normal[::-1]), (take(z_eye[::-1][..., None])[..., 0] if k > 1 else z_eye[::-1])

    context = None
    if k == 1:
        context = dict(ids=buf.ids, geom=geom, binv=_FaceInverse(geom), materials=materials,
                       lights=lights, n_lights=n_lights, ambient=scene.ambient,
                       local_viewer=scene.local_viewer, specular=specular, shading=shading)
    # a bottom-up view, not a copy: the 8-bit image is made from it on access
    if rgba8 is None and color.dtype != np.float32:
        color = color.astype(np.float32)
    return Frame(color, ids, aux, face_offsets, camera.eye_from_world[:3, :3].T, output,
                 context, rgba8=rgba8, face_orders=face_orders)


class _FlippedColor:
    """The float colour of a draw that resolved into 8 bits, top row first, shaded when
    called (``Frame.linear``).  A class, not a closure in ``render``, for the reason
    ``_FaceInverse`` gives."""

    def __init__(self, buf):
        self.buf = buf

    def __call__(self):
        color = self.buf.color[::-1]
        self.buf = None
        return color


class _FaceInverse:
    """Lazy M^-1 per face for Frame.explain (computed on demand, not at render time).
    A module-level class: one defined per call would form a reference cycle that keeps
    the frame's arrays alive until the garbage collector runs."""

    def __init__(self, geom):
        self.geom = geom

    def __getitem__(self, f):
        vi = self.geom.faces[f]
        M = self.geom.clip[vi][:, [0, 1, 3]].T
        return np.linalg.inv(M).reshape(-1)
