"""The pipeline orchestrator: vertex data in eye and clip space in, framebuffers out.

Both public faces lower to :func:`draw`: ``speculum.render`` (the scene API) and the GL
state machine.  Stages, in the course's order:

1. face setup (``face_setup``): facing from the sign of det M (M = the face's clip-space
   (X, Y, W) columns; the lecture's N.V test, valid behind the eye too), back-face
   culling and degenerate faces;
2. clipping and the per-vertex part of setup (``clip.prepare_triangles``), binning and
   scan conversion with a z-buffer (``scan``) into a visibility buffer for opaque faces;
3. what shading needs, for the faces seen (``setup_seen``) and the transparent ones
   only, and their vertices: M^-1 for perspective-correct interpolation, and the shading
   model's lighting stage (``shading.vertex``): per vertex (Gouraud) or per face (flat);
   per pixel (Phong) happens in the fragment pass;
4. ``passes.resolve_visibility`` shades each visible pixel once;
5. transparent faces, sorted back to front, go through ``passes.raster_forward``
   (blended over the opaque image, depth-tested, no depth writes).

Per-frame arrays come from ``core.workspace`` (memory of earlier frames, reused once
nothing refers to it).
"""
import functools
from dataclasses import dataclass

import numpy as np

from ..core import workspace as ws
from ..core.jit import inline_kernel, parallel_kernel, prange, sized, spread, threads
from ..shading.fragment import (FACE_FRONT, P_FLAT_VERTEX, P_FOG_MODE, P_LIGHTING,
                                P_SEPARATE_SPECULAR, P_SHADE, P_SIZE, SHADE_FLAT,
                                SHADE_GOURAUD, SHADE_PHONG)
from ..shading import vectorized
from ..shading.vertex import light_faces, light_vertices
from ..texture import pack_textures
from .clip import GUARD_BAND_PX, det_validity, prepare_triangles
from .passes import raster_forward, resolve_aux, resolve_visibility
from .scan import SEEN_PAD, TILE, bin_triangles, raster_visibility

# lighting (per pixel and per vertex) through the vectorised passes where they apply
# (tests compare them with the reference paths by turning this off)
VECTORIZED = True

MAX_SIZE = 16384                 # pixels per side
MAX_PIXELS = 64 * 1024 * 1024    # 64 Mpixel per framebuffer (about 1.5 GB of buffers)


def check_size(width, height):
    """Refuse absurd framebuffer sizes before allocating anything."""
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise ValueError(f"{name} must be an integer number of pixels, got {v!r}")
        if not 1 <= v <= MAX_SIZE:
            raise ValueError(f"{name} must be in 1..{MAX_SIZE} pixels, got {v}")
    if width * height > MAX_PIXELS:
        raise ValueError(f"{width}x{height} is {width * height / 1e6:.0f} Mpixel; "
                         f"the limit is {MAX_PIXELS // (1024 * 1024)} Mpixel per frame")


# per-face loops run over blocks of this many consecutive faces, dealt out to the threads
# by ``spread``: the faces a frame needs (those seen) lie in parts of a spatially ordered
# mesh (the bunny at 1080p: 80 % of them in the second half of its faces)
FACE_BLOCK = 1024


@dataclass
class Geometry:
    """Everything the pipeline needs about the triangles of one draw.

    p_eye, n_eye: (V, 3) float64 (n unit or zero); clip: (V, 4) float64;
    uv: (V, 2) float64; vcolor: (V, 4) float64; vcm: (V,) int8 colour-material code
    (``lighting.material.CM_*``: what the vertex colour replaces); vmat: (V,) int32;
    faces: (F, 3) int32; fmat: (F,) int32; mirrored: (F,) bool (the face's transform
    flips handedness, so its window winding is reversed); transparent: (F,) bool.
    any_transparent, any_color_material: whether transparent, vcm have a nonzero entry,
    when the caller knows (None: the draw looks).
    """
    p_eye: np.ndarray
    n_eye: np.ndarray
    clip: np.ndarray
    uv: np.ndarray
    vcolor: np.ndarray
    vcm: np.ndarray
    vmat: np.ndarray
    faces: np.ndarray
    fmat: np.ndarray
    mirrored: np.ndarray
    transparent: np.ndarray
    any_transparent: bool = None
    any_color_material: bool = None


class Buffers:
    """Framebuffers, rows bottom first (GL window y); see ``draw``.

    color: (H, W, 4) float32; depth: (H, W) float32 window depth in [0, 1] (1 =
    background), or None when the draw was not asked to keep it; ids: (H, W) int32 face
    index (-1 = background).  ``aux()`` computes, on
    first call, normal (H, W, 3) float32 eye-space shading normals and z_eye (H, W)
    float32 (-inf = background) of the visible surface: a render that only wants the
    image does not pay for them.
    rgba8: (H, W) uint32, the 8-bit image (a pixel's bytes r, g, b, a: ``to_u8`` of
    color), or None.  A draw asked for it (``draw(..., rgba8=True)``) with nothing
    blended resolves into it alone, and color is then shaded on first access, by the
    same resolve into a float buffer: the same values it would have had.
    """

    def __init__(self, color, depth, ids, vp, S, face_normal_inputs=None, rgba8=None,
                 resolve=None):
        self._color, self.depth, self.ids, self.rgba8 = color, depth, ids, rgba8
        self._vp, self._S, self._aux = vp, S, None
        # (p_eye, faces, mirrored, need): flat shading's face normals, formed only if the
        # normal buffer is asked for (GL's flat shading does not light with them)
        self._fn_inputs = face_normal_inputs
        # (function, args, threads): the draw's resolve, into a float colour buffer
        self._resolve = resolve

    @property
    def color(self):
        if self._color is None:
            H, W = self.ids.shape
            color = np.empty((H, W, 4), np.float32)
            fn, args, n_threads = self._resolve
            with threads(n_threads):        # the draw's: the same bits for any, as always
                fn(color, np.zeros((0, 0), np.uint32), *args)
            self._color, self._resolve = color, None
        return self._color

    def aux(self):
        if self._aux is None:
            H, W = self.ids.shape
            normal = np.empty((H, W, 3), np.float32)
            z_eye = np.empty((H, W), np.float32)
            S = self._S
            if self._fn_inputs is not None:
                p_eye, faces, mirrored, need = self._fn_inputs
                fnormal = np.empty((len(faces), 3))
                face_normals(p_eye, faces, mirrored, need, fnormal)
                S = S[:4] + (fnormal,) + S[5:]
                self._fn_inputs = None
            resolve_aux(self.ids, self._vp, normal, z_eye, S)
            self._aux = (normal, z_eye)
            self._S = None
        return self._aux


def _resolve_phong(color, color32, ids, vp, background, faces, binv, fflags, fmat, p_eye,
                   n_eye, params, lt, mt, prod):
    """``vectorized.resolve_phong`` with the output buffers first (``Buffers._resolve``)."""
    vectorized.resolve_phong(ids, vp, background, color, color32, faces, binv, fflags, fmat,
                             p_eye, n_eye, params, lt, mt, prod)


def _resolve_general(color, color32, ids, vp, background, S, interpolated_only):
    """``passes.resolve_visibility`` with the output buffers first."""
    resolve_visibility(ids, vp, background, color, color32, S, interpolated_only)


@parallel_kernel
def face_setup(clip, faces, mirrored, ndc, need, binv, front, ok):
    """Per face: facing and validity (as ``clip.facing``), and M^-1 (perspective-correct)
    or the screen-space inverse.

    ndc: (V, 2) float64 projected vertices (used when binv is to be screen-linear and
    all three w > 0; pass an empty (0, 2) array for perspective-correct).
    front: (F,) bool out (not written with need); ok: (F,) bool out (False: degenerate);
    binv: (F, 9) out, written only where ok and need (F,) bool (an empty binv: facing and
    validity only; an empty need: every face).  Returns the number of faces visited that
    are not valid.
    """
    F = faces.shape[0]
    affine = ndc.shape[0] > 0
    inverses = binv.shape[0] > 0
    invalid = 0
    n_blocks = (F + FACE_BLOCK - 1) // FACE_BLOCK
    for bb in prange(n_blocks):
        blk = spread(bb, n_blocks)   # (the faces needed lie in parts of the mesh)
        for f in range(blk * FACE_BLOCK, min(F, (blk + 1) * FACE_BLOCK)):
            if inverses and need.shape[0] > 0 and not need[f]:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            # columns = vertices: rows X, Y, W (``clip.facing``'s matrix)
            a, b, c = clip[i0, 0], clip[i1, 0], clip[i2, 0]
            d, e, g = clip[i0, 1], clip[i1, 1], clip[i2, 1]
            h, k, m = clip[i0, 3], clip[i1, 3], clip[i2, 3]
            det, valid = det_validity(a, b, c, d, e, g, h, k, m)
            if not (inverses and need.shape[0] > 0):
                # (with need: the facing the draw was decided with stays)
                front[f] = (det > 0.0) != mirrored[f]
            if affine and h > 0.0 and k > 0.0 and m > 0.0:
                # screen-linear interpolation: rows x, y, 1 of the projected vertices
                a, b, c = ndc[i0, 0], ndc[i1, 0], ndc[i2, 0]
                d, e, g = ndc[i0, 1], ndc[i1, 1], ndc[i2, 1]
                h, k, m = 1.0, 1.0, 1.0
                det = a * (e * m - g * k) - b * (d * m - g * h) + c * (d * k - e * h)
                if det == 0.0:
                    valid = False
            ok[f] = valid
            if not valid:
                invalid += 1
            if not valid or not inverses:
                continue
            _inverse_into(binv, f, a, b, c, d, e, g, h, k, m, 1.0 / det)
    return invalid


@parallel_kernel
def setup_seen(clip, faces, mirrored, vcm, extra, face_need, vert_need, binv, ok, front, fflags):
    """What shading needs of the faces it will read, in one walk over the faces (each walk
    over a large mesh's faces costs milliseconds, most of it the unpredictable test of
    whether a face is needed): face_need (F,) bool, set by the visibility pass for the
    faces seen, gains extra (F,) bool (the transparent ones, drawn after); for each of
    those faces, its vertices are marked in vert_need (V,) bool (cleared by the caller;
    threads may store the same True to the same byte), its M^-1 written to binv (F, 9) and
    its validity to ok (``face_setup``, perspective-correct), and fflags (F,) int32 =
    FACE_FRONT if front (the facing the draw was decided with), | the colour-material
    code of its first vertex << 8.  Returns the number of needed faces that are not
    valid (a sliver whose matrix is singular: the draw leaves it out and runs again)."""
    invalid = 0
    n_blocks = (faces.shape[0] + FACE_BLOCK - 1) // FACE_BLOCK
    for bb in prange(n_blocks):
        blk = spread(bb, n_blocks)   # (the faces needed lie in parts of the mesh)
        for f in range(blk * FACE_BLOCK, min(faces.shape[0], (blk + 1) * FACE_BLOCK)):
            if extra[f]:
                face_need[f] = True
            if not face_need[f]:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            vert_need[i0] = True
            vert_need[i1] = True
            vert_need[i2] = True
            fflags[f] = (FACE_FRONT if front[f] else 0) | (np.int32(vcm[i0]) << 8)
            a, b, c = clip[i0, 0], clip[i1, 0], clip[i2, 0]
            d, e, g = clip[i0, 1], clip[i1, 1], clip[i2, 1]
            h, k, m = clip[i0, 3], clip[i1, 3], clip[i2, 3]
            det, valid = det_validity(a, b, c, d, e, g, h, k, m)
            ok[f] = valid
            if not valid:
                invalid += 1
                continue
            _inverse_into(binv, f, a, b, c, d, e, g, h, k, m, 1.0 / det)
    return invalid


@inline_kernel
def _inverse_into(binv, f, a, b, c, d, e, g, h, k, m, inv):
    """binv[f] = the inverse of [[a, b, c], [d, e, g], [h, k, m]] (inv: 1 / its det), row by row."""
    binv[f, 0] = (e * m - g * k) * inv
    binv[f, 1] = (c * k - b * m) * inv
    binv[f, 2] = (b * g - c * e) * inv
    binv[f, 3] = (g * h - d * m) * inv
    binv[f, 4] = (a * m - c * h) * inv
    binv[f, 5] = (c * d - a * g) * inv
    binv[f, 6] = (d * k - e * h) * inv
    binv[f, 7] = (b * h - a * k) * inv
    binv[f, 8] = (a * e - b * d) * inv


@parallel_kernel
def face_flags(front, vcm, faces, need, fflags):
    """fflags[f] = FACE_FRONT if front[f], | the colour-material code of the face's first
    vertex << 8 (the shading pass reads both), written where need (F,) bool."""
    n_blocks = (faces.shape[0] + FACE_BLOCK - 1) // FACE_BLOCK
    for bb in prange(n_blocks):
        blk = spread(bb, n_blocks)   # (the faces needed lie in parts of the mesh)
        for f in range(blk * FACE_BLOCK, min(faces.shape[0], (blk + 1) * FACE_BLOCK)):
            if need[f]:
                fflags[f] = (FACE_FRONT if front[f] else 0) | (np.int32(vcm[faces[f, 0]]) << 8)


@parallel_kernel
def mark_needed(faces, extra, face_need, vert_need):
    """The faces whose attributes shading will read: face_need (F,) bool, set by the
    visibility pass for the faces seen, gains those where extra (F,) bool (the transparent
    ones, drawn after); vert_need (V,) bool, out, cleared by the caller: their vertices.
    (Threads may store the same True to the same byte: the result does not depend on the
    order.)"""
    n_blocks = (faces.shape[0] + FACE_BLOCK - 1) // FACE_BLOCK
    for bb in prange(n_blocks):
        blk = spread(bb, n_blocks)   # (the faces needed lie in parts of the mesh)
        for f in range(blk * FACE_BLOCK, min(faces.shape[0], (blk + 1) * FACE_BLOCK)):
            if extra[f]:
                face_need[f] = True
            if face_need[f]:
                vert_need[faces[f, 0]] = True
                vert_need[faces[f, 1]] = True
                vert_need[faces[f, 2]] = True


@parallel_kernel
def face_normals(p_eye, faces, mirrored, need, out):
    """Unit eye-space face normals (F, 3) from counter-clockwise windings (flipped for
    mirrored transforms, zero for degenerate faces), where need (F,) bool (empty: all)."""
    every = need.shape[0] == 0
    n_blocks = (faces.shape[0] + FACE_BLOCK - 1) // FACE_BLOCK
    for bb in prange(n_blocks):
        blk = spread(bb, n_blocks)   # (the faces needed lie in parts of the mesh)
        for f in range(blk * FACE_BLOCK, min(faces.shape[0], (blk + 1) * FACE_BLOCK)):
            if not every and not need[f]:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            ax, ay, az = p_eye[i1, 0] - p_eye[i0, 0], p_eye[i1, 1] - p_eye[i0, 1], p_eye[i1, 2] - p_eye[i0, 2]
            bx, by, bz = p_eye[i2, 0] - p_eye[i0, 0], p_eye[i2, 1] - p_eye[i0, 1], p_eye[i2, 2] - p_eye[i0, 2]
            nx, ny, nz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
            ln = np.sqrt(nx * nx + ny * ny + nz * nz)
            inv = (-1.0 if mirrored[f] else 1.0) / ln if ln > 0.0 else 0.0
            out[f, 0], out[f, 1], out[f, 2] = nx * inv, ny * inv, nz * inv


@functools.cache
def _no_textures():
    """``pack_textures([])``, made once: a draw without textures reads these arrays only
    (and packing them anew cost 20 us a frame, measured on a small frame)."""
    return pack_textures([])


def _rasterize(geom, keep, order, vp, rect, width, height, gx, gy, facing_out=None,
               records=False):
    """Clip, set up and bin the faces where keep (F,) bool, in their order, or, when order
    (K,) is given, the faces order[k] in that order, or (facing_out, see
    ``prepare_triangles``) the faces kept by their facing.  -> (R, tile_start, tile_tris,
    ntx, nty), tile_tris a pair (rxy, rz) with records (``bin_triangles``); the triangles
    write their face ids."""
    faces = geom.faces
    if order is not None:
        faces = np.ascontiguousarray(faces[order])
        keep = np.ones(len(order), np.bool_)
    R = prepare_triangles(geom.clip, faces, keep, vp, np.array([0.0, 1.0]), gx, gy, rect,
                          fid=order, facing_out=facing_out)
    ntx = (width + TILE - 1) // TILE
    nty = (height + TILE - 1) // TILE
    if records:
        tile_start, rxy, rz = bin_triangles(R, ntx, nty, records=True)
        return R, tile_start, (rxy, rz), ntx, nty
    tile_start, tile_tris = bin_triangles(R, ntx, nty)
    return R, tile_start, tile_tris, ntx, nty


def draw(geom, materials, textures, lights, n_lights, params, width, height,
         background=(0.0, 0.0, 0.0, 0.0), cull_back=False, perspective_correct=True,
         flat_provoking=False, n_threads=None, keep_depth=True, rgba8=False):
    """Render one set of triangles into new framebuffers.

    keep_depth: False when the caller does not read the window depth buffer (the scene
    API's Frame computes eye depth from the visible surface instead): it is then written
    only where transparent surfaces need it, which spares a full-screen write.
    rgba8: the caller wants the 8-bit image of the colour (``to_u8``) and may not read
    the float colour at all: a draw with nothing blended then resolves straight into the
    8-bit image (``Buffers.rgba8``), a quarter of the float buffer's memory traffic (16
    bytes a pixel against 4: at 1920x1080, 33 MB written a frame against 8), and the
    float colour is shaded on first access (``Buffers.color``).

    materials: (M, 2, MATERIAL_SIZE) float64 front/back rows; textures: list of Texture
    (material rows refer to them by index); lights: (L, LIGHT_SIZE) eye-space rows;
    params: (P_SIZE,) float64 render state (``shading.fragment``).
    Returns :class:`Buffers`.
    """
    check_size(width, height)
    params = np.ascontiguousarray(params, dtype=np.float64)
    assert params.shape == (P_SIZE,)
    vp = np.array([0.0, 0.0, float(width), float(height)])
    rect = np.array([0, 0, width, height], np.int64)
    gx = 1.0 + 2.0 * GUARD_BAND_PX / width
    gy = 1.0 + 2.0 * GUARD_BAND_PX / height
    F = len(geom.faces)
    V = len(geom.p_eye)
    with threads(n_threads):
        front = ws.empty("draw.front", F, np.bool_)
        ok = ws.empty("draw.ok", F, np.bool_)
        if perspective_correct:
            ndc = np.zeros((0, 2))
        else:
            w = geom.clip[:, 3:4]
            ndc = np.divide(geom.clip[:, :2], w, out=np.zeros((V, 2)), where=w > 0)
        no_mask = np.zeros(0, np.bool_)
        any_glass = (bool(geom.transparent.any()) if geom.any_transparent is None
                     else geom.any_transparent)

        # visibility first: what shading needs is then computed only for the faces that
        # are seen (and the transparent ones, drawn after), and their vertices
        depth = (ws.empty("draw.depth", (height, width), np.float32) if keep_depth or any_glass
                 else np.zeros((0, 0), np.float32))
        ids = ws.empty("draw.ids", (height, width), np.int32)
        exclude = geom.transparent if any_glass else no_mask
        binv = ws.empty("draw.binv", (F, 9))
        while True:
            if perspective_correct:
                # what is drawn is decided in the same walk over the faces as clipping
                r = _rasterize(geom, None, None, vp, rect, width, height, gx, gy,
                               facing_out=(geom.mirrored, exclude, cull_back, front, ok,
                                           (width + TILE - 1) // TILE, (height + TILE - 1) // TILE),
                               records=True)
            else:
                # screen-linear interpolation adds a validity condition of its own
                sized(face_setup, F)(geom.clip, geom.faces, geom.mirrored, ndc, no_mask,
                                     np.zeros((0, 9)), front, ok)
            keep = ok & front if cull_back else ok
            if not perspective_correct:
                r = _rasterize(geom, keep & ~exclude if len(exclude) else keep, None,
                               vp, rect, width, height, gx, gy, records=True)
            R, tile_start, (rxy, rz), ntx, nty = r
            # (its last entry: raster_visibility's spare)
            face_need = ws.zeros("draw.face_need", F + 1 + SEEN_PAD, np.bool_)
            raster_visibility(tile_start, rxy, rz, R[10], ntx, nty, depth, ids, face_need,
                              R[1].shape[0] == 0)
            face_need = face_need[:F]
            vert_need = ws.zeros("draw.vert_need", V, np.bool_)
            # (no transparent faces: read-only zeros, not an (F,) array filled per frame)
            glass = keep & geom.transparent if any_glass else ws.shared_zeros(F, np.bool_)
            fflags = ws.empty("draw.fflags", F, np.int32)
            # M^-1 of the faces seen; one whose matrix is singular (a sliver whose snapped
            # vertices are apart while the true ones are collinear: rare) cannot be
            # interpolated: it is left out and visibility drawn again without it
            if perspective_correct:
                invalid = sized(setup_seen, F)(geom.clip, geom.faces, geom.mirrored, geom.vcm,
                                               glass, face_need, vert_need, binv, ok, front,
                                               fflags)
            else:
                sized(mark_needed, F)(geom.faces, glass, face_need, vert_need)
                invalid = sized(face_setup, F)(geom.clip, geom.faces, geom.mirrored, ndc,
                                               face_need, binv, front, ok)
                sized(face_flags, F)(front, geom.vcm, geom.faces, face_need, fflags)
            if invalid == 0:
                break
            exclude = (exclude if len(exclude) else np.zeros(F, np.bool_)) | (face_need & ~ok)

        # face normals in eye space (flat shading, and the aux normal buffer for flat)
        p = geom.p_eye
        shade = int(params[P_SHADE])
        fnormal = np.zeros((1, 3))
        if shade == SHADE_FLAT and not flat_provoking:   # lit with its face normals
            fnormal = ws.empty("draw.fnormal", (F, 3))
            sized(face_normals, F)(geom.p_eye, geom.faces, geom.mirrored, face_need, fnormal)

        sides = 2
        vcol = np.zeros((1, sides, 4))
        vsec = np.zeros((1, sides, 3))
        fcol = np.zeros((1, sides, 4))
        fsec = np.zeros((1, sides, 3))
        unlit = params[P_LIGHTING] == 0.0
        color_material = (bool(geom.vcm.any()) if geom.any_color_material is None
                          else geom.any_color_material)
        # per-vertex colours: Gouraud, GL's provoking-vertex flat shading, and unlit Phong
        # (which then just interpolates the unlit colours)
        if shade == SHADE_GOURAUD or (shade == SHADE_FLAT and flat_provoking) or \
                (shade == SHADE_PHONG and unlit):
            vcol = ws.empty("draw.vcol", (V, sides, 4))
            vsec = ws.empty("draw.vsec", (V, sides, 3))
            fast = None
            if VECTORIZED and not unlit and not color_material:
                fast = vectorized.tables(params, lights, materials)
            if fast is not None:
                # the lights in the vectorised loop (``shading.vectorized``)
                sized(vectorized.light_vertices, V)(geom.p_eye, geom.n_eye, geom.vmat,
                                                    vert_need, params, *fast, vcol, vsec)
            else:
                sized(light_vertices, V)(geom.p_eye, geom.n_eye, geom.vcolor, geom.vcm,
                                         geom.vmat, materials, lights, params, vcol, vsec,
                                         vert_need)
        if shade == SHADE_FLAT:
            if flat_provoking:
                # OpenGL: a flat-shaded triangle takes the colour of its last vertex; the
                # passes read it there (P_FLAT_VERTEX), with no per-face copy
                fcol, fsec = vcol, vsec
                params = params.copy()
                params[P_FLAT_VERTEX] = 1.0
            else:
                fcol = ws.empty("draw.fcol", (F, sides, 4))
                fsec = ws.empty("draw.fsec", (F, sides, 3))
                sized(light_faces, F)(geom.p_eye, geom.faces, fnormal, geom.vcolor, geom.vcm,
                                      geom.fmat, materials, lights, params, fcol, fsec,
                                      face_need)
        texels, levels, tinfo, tparams = pack_textures(list(textures)) if textures else _no_textures()
        S = (geom.faces, binv, fflags, geom.fmat, fnormal, geom.p_eye, geom.n_eye, geom.uv,
             geom.vcolor, vcol, vsec, fcol, fsec, materials, lights, params,
             texels, levels, tinfo, tparams)

        # the 8-bit image alone where nothing is blended into the float colour afterwards
        direct8 = rgba8 and not (any_glass and glass.any())
        if direct8:
            color = np.zeros((0, 0, 4), np.float32)
            color32 = ws.empty("draw.color32", (height, width), np.uint32)
        else:
            color = ws.empty("draw.color", (height, width, 4), np.float32)
            color32 = np.zeros((0, 0), np.uint32)
        interpolated_only = bool((shade != SHADE_PHONG or params[P_LIGHTING] == 0.0)
                                 and not textures and params[P_FOG_MODE] == 0.0
                                 and params[P_SEPARATE_SPECULAR] == 0.0)
        background = np.asarray(background, dtype=np.float64)
        fast = None
        if VECTORIZED and vectorized.eligible(params, len(textures), color_material):
            fast = vectorized.tables(params, lights, materials)
        if fast is not None:
            # per-pixel lighting in the pass written to vectorise (``shading.vectorized``)
            resolve = (_resolve_phong, (ids, vp, background, geom.faces, binv, fflags,
                                        geom.fmat, geom.p_eye, geom.n_eye, params) + tuple(fast))
        else:
            S_resolve = S
            if interpolated_only and unlit and not color_material and shade != SHADE_FLAT:
                # unlit, no vertex colours: every vertex of a face has the face's colour
                # (its material's, on the side seen), so interpolating gives that colour
                # (v0 + b1 (v1 - v0) + b2 (v2 - v0), the differences zero): the resolve
                # copies it from the face's last vertex, GL's flat shading, and
                # interpolates nothing (the same bits, but for long runs, whose float32
                # interpolation it rounded)
                flat_params = params.copy()
                flat_params[P_SHADE] = SHADE_FLAT
                flat_params[P_FLAT_VERTEX] = 1.0
                S_resolve = S[:11] + (vcol, vsec) + S[13:15] + (flat_params,) + S[16:]
            resolve = (_resolve_general, (ids, vp, background, S_resolve, interpolated_only))
        resolve[0](color, color32, *resolve[1])

        glass = np.nonzero(glass)[0] if any_glass else ()
        if len(glass):
            # back to front by the centroid's eye depth (most negative z_eye first)
            zc = p[geom.faces[glass], 2].mean(axis=1)
            glass = glass[np.argsort(zc, kind="stable")].astype(np.int64)
            r = _rasterize(geom, None, glass, vp, rect, width, height, gx, gy)
            R, tile_start, tile_tris, ntx, nty = r
            raster_forward(R, tile_start, tile_tris, TILE, ntx, nty, vp, depth, False, color, S)
    lazy_normals = ((geom.p_eye, geom.faces, geom.mirrored, face_need)
                    if shade == SHADE_FLAT and flat_provoking else None)
    if direct8:
        return Buffers(None, depth if depth.size else None, ids, vp, S, lazy_normals,
                       rgba8=color32, resolve=resolve + (n_threads,))
    return Buffers(color, depth if depth.size else None, ids, vp, S, lazy_normals)
