"""Lowering of GL draws onto the shared pipeline.

A draw is a primitive type and per-vertex arrays (object-space positions, normals, colours,
secondary colours, texture coordinates).  The vertex stage is GL's: modelview, normals by
the inverse transpose (GL_NORMALIZE / GL_RESCALE_NORMAL), per-vertex lighting with the
state's lights, materials and colour material (the same compiled ``light_vertices`` as
the scene API's Gouraud shading), texture matrix, projection.  Primitive assembly turns
the ten primitive types into triangles with their provoking vertex (for flat shading),
lines and points; lines and points become screen-aligned quads (width / size in pixels)
so that one triangle rasterizer with one fill rule serves everything.  Fragments then go
through ``raster.fragment_ops`` on the context's framebuffer.
"""
import functools

import numpy as np

from ..core import workspace as ws
from ..core.jit import sized
from ..lighting.lights import (L_AMBIENT, L_ATTEN, L_COS_CUTOFF, L_DIFFUSE, L_EXPONENT,
                               L_POSITION, L_SPECULAR, L_SPOT_DIR, LIGHT_SIZE)
from ..lighting.material import (CM_AMBIENT, CM_AMBIENT_AND_DIFFUSE, CM_BACK, CM_DIFFUSE,
                                 CM_EMISSION, CM_FRONT, CM_SPECULAR, M_TEXTURE, MATERIAL_SIZE)
from ..lighting.models import SPECULAR_BLINN
from ..raster.clip import GUARD_BAND_PX, prepare_triangles
from ..raster.fragment_ops import (F_ALPHA_REF, F_BLEND_COLOR, O_ALPHA_FUNC,
                                   O_ALPHA_TEST, O_BLEND, O_DEPTH_FUNC, O_DEPTH_MASK,
                                   O_DEPTH_TEST, O_DST_A, O_DST_RGB, O_MASK_R, O_SRC_A,
                                   O_SRC_RGB, O_STENCIL_FAIL, O_STENCIL_FUNC, O_STENCIL_REF,
                                   O_STENCIL_TEST, O_STENCIL_VALUE_MASK, O_STENCIL_WRITE_MASK,
                                   O_STENCIL_ZFAIL, O_STENCIL_ZPASS, O_STIPPLE_FACTOR,
                                   O_STIPPLE_PATTERN, OPS_SIZE, OPSF_SIZE,
                                   raster_gl, raster_gl_opaque)
from ..raster import pipeline
from ..raster.pipeline import face_setup
from ..shading import vectorized
from ..raster.scan import DEPTH_ALWAYS, DEPTH_LEQUAL, DEPTH_LESS, TILE, bin_triangles
from ..shading.fog import FOG_EXP, FOG_EXP2, FOG_LINEAR
from ..shading.fragment import (FACE_FRONT, P_AMBIENT, P_FOG_COLOR, P_FOG_DENSITY, P_FOG_END,
                                P_FOG_MODE, P_FOG_START, P_LIGHTING, P_LOCAL_VIEWER,
                                P_N_LIGHTS, P_SEPARATE_SPECULAR, P_SHADE, P_SIZE, P_SPECULAR,
                                P_TWO_SIDED, SHADE_FLAT, SHADE_GOURAUD, SHADE_PHONG)
from ..shading.vertex import light_vertices, transform_homogeneous
from ..texture import Texture, pack_textures
from . import constants as C
from .immediate import float_array
from .state import cos_cutoff

_BLEND_CODES = {C.GL_ZERO: 0, C.GL_ONE: 1, C.GL_SRC_COLOR: 2, C.GL_ONE_MINUS_SRC_COLOR: 3,
                C.GL_DST_COLOR: 4, C.GL_ONE_MINUS_DST_COLOR: 5, C.GL_SRC_ALPHA: 6,
                C.GL_ONE_MINUS_SRC_ALPHA: 7, C.GL_DST_ALPHA: 8, C.GL_ONE_MINUS_DST_ALPHA: 9,
                C.GL_SRC_ALPHA_SATURATE: 10, C.GL_CONSTANT_COLOR: 11,
                C.GL_ONE_MINUS_CONSTANT_COLOR: 12, C.GL_CONSTANT_ALPHA: 13,
                C.GL_ONE_MINUS_CONSTANT_ALPHA: 14}
BLEND_FACTORS = frozenset(_BLEND_CODES)
_CM_MODES = {C.GL_AMBIENT: CM_AMBIENT, C.GL_DIFFUSE: CM_DIFFUSE,
             C.GL_AMBIENT_AND_DIFFUSE: CM_AMBIENT_AND_DIFFUSE, C.GL_SPECULAR: CM_SPECULAR,
             C.GL_EMISSION: CM_EMISSION}
_CM_FACES = {C.GL_FRONT: CM_FRONT, C.GL_BACK: CM_BACK, C.GL_FRONT_AND_BACK: CM_FRONT | CM_BACK}
_STENCIL_OPS = {C.GL_KEEP: 0, C.GL_ZERO: 1, C.GL_REPLACE: 2, C.GL_INCR: 3, C.GL_DECR: 4,
                C.GL_INVERT: 5, C.GL_INCR_WRAP: 6, C.GL_DECR_WRAP: 7}
_FOG = {C.GL_LINEAR: FOG_LINEAR, C.GL_EXP: FOG_EXP, C.GL_EXP2: FOG_EXP2}
_WRAP = {C.GL_REPEAT: "repeat", C.GL_CLAMP_TO_EDGE: "clamp_to_edge", C.GL_CLAMP: "clamp_gl",
         C.GL_MIRRORED_REPEAT: "mirrored_repeat", C.GL_CLAMP_TO_BORDER: "clamp_gl"}
_MIN = {C.GL_NEAREST: "nearest", C.GL_LINEAR: "linear",
        C.GL_NEAREST_MIPMAP_NEAREST: "nearest_mipmap_nearest",
        C.GL_LINEAR_MIPMAP_NEAREST: "linear_mipmap_nearest",
        C.GL_NEAREST_MIPMAP_LINEAR: "nearest_mipmap_linear",
        C.GL_LINEAR_MIPMAP_LINEAR: "linear_mipmap_linear"}
_ENV = {C.GL_MODULATE: "modulate", C.GL_REPLACE: "replace", C.GL_DECAL: "decal",
        C.GL_BLEND: "blend", C.GL_ADD: "add"}

TRIANGLE_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                  C.GL_QUAD_STRIP, C.GL_POLYGON)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
PRIMITIVES = (C.GL_POINTS,) + LINE_MODES + TRIANGLE_MODES


# --------------------------------------------------------------------------- assembly
def assemble_triangles(mode, n, quads_13=False):
    """Triangles (T, 3) and their provoking vertex (T,) for n vertices of a primitive.

    Winding follows the spec (strips alternate so every triangle keeps the strip's
    orientation).  Provoking vertex: the last vertex of each triangle, quad or strip
    element; the first vertex for GL_POLYGON (GL 2.1 table 2.12).  A quad v0 v1 v2 v3
    splits along its v0-v2 diagonal (v0 v1 v2, v0 v2 v3), or with ``quads_13`` along v1-v3
    (v0 v1 v3, v1 v2 v3).  The split matters for smooth colours across a non-planar colour
    field; llvmpipe (measured) uses v0-v2 for unclipped array or immediate-mode draws and
    v1-v3 for indexed draws and for any batch in which a vertex needs clipping.
    """
    i = np.arange(n)
    if mode == C.GL_TRIANGLES:
        m = n - n % 3
        tri = i[:m].reshape(-1, 3)
        return tri, tri[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        if n < 3:
            return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
        k = np.arange(n - 2)
        a = np.where(k % 2 == 0, k, k + 1)
        b = np.where(k % 2 == 0, k + 1, k)
        return np.stack([a, b, k + 2], axis=1), k + 2
    if mode == C.GL_TRIANGLE_FAN:
        if n < 3:
            return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
        k = np.arange(1, n - 1)
        return np.stack([np.zeros_like(k), k, k + 1], axis=1), k + 1
    if mode == C.GL_QUADS:
        q = i[:n - n % 4].reshape(-1, 4)
        tri = np.empty((2 * len(q), 3), np.int64)
        if quads_13:
            tri[0::2] = q[:, [0, 1, 3]]
            tri[1::2] = q[:, [1, 2, 3]]
        else:
            tri[0::2] = q[:, [0, 1, 2]]
            tri[1::2] = q[:, [0, 2, 3]]
        return tri, np.repeat(q[:, 3], 2)
    if mode == C.GL_QUAD_STRIP:
        nq = (n - 2) // 2 if n >= 4 else 0
        k = np.arange(nq) * 2
        # Mesa's draw module takes quad k as (v2k+2, v2k, v2k+1, v2k+3), so that the last
        # vertex is the provoking one, and splits it like GL_QUADS
        a = np.stack([k + 2, k, k + 3], axis=1)
        b = np.stack([k, k + 1, k + 3], axis=1)
        tri = np.empty((2 * nq, 3), np.int64)
        tri[0::2] = a
        tri[1::2] = b
        prov = np.repeat(k + 3, 2)
        return tri, prov
    # GL_POLYGON: a fan around v0, flat-shaded with v0's colour
    if n < 3:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    k = np.arange(1, n - 1)
    return np.stack([np.zeros_like(k), k, k + 1], axis=1), np.zeros(len(k), np.int64)


def polygon_edges(mode, n, quads_13=False):
    """The edges glPolygonMode(GL_LINE) draws, per triangle of ``assemble_triangles``:
    (T, 3) bools for the edges (v0 v1, v1 v2, v2 v0).  The diagonals that split quads and
    polygons are not edges of the primitive (GL's edge flags)."""
    tri, _ = assemble_triangles(mode, n, quads_13)
    mask = np.ones((len(tri), 3), bool)
    if mode == C.GL_QUADS and quads_13:
        mask[0::2, 1] = False       # (v0 v1 v3): v1-v3 is the diagonal
        mask[1::2, 2] = False       # (v1 v2 v3): v3-v1 is the diagonal
    elif mode == C.GL_QUADS:
        mask[0::2, 2] = False       # (v0 v1 v2): v2-v0 is the diagonal
        mask[1::2, 0] = False       # (v0 v2 v3): v0-v2 is the diagonal
    elif mode == C.GL_QUAD_STRIP:
        mask[0::2, :] = [True, False, True]     # (v2k+2, v2k, v2k+3): v2k-v2k+3 is the diagonal
        mask[1::2, :] = [True, True, False]
    elif mode == C.GL_POLYGON and len(tri):
        mask[:, 2] = False          # fan (v0, vk, vk+1): v0-vk+1 is internal ...
        mask[:, 0] = False          # ... and v0-vk too,
        mask[0, 0] = True           # except the first and last edges of the outline
        mask[-1, 2] = True
    return mask


def assemble_lines(mode, n):
    """Segments (S, 2); the provoking vertex is the second one of each segment."""
    i = np.arange(n)
    if mode == C.GL_LINES:
        return i[:n - n % 2].reshape(-1, 2)
    if n < 2:
        return np.zeros((0, 2), np.int64)
    seg = np.stack([i[:-1], i[1:]], axis=1)
    if mode == C.GL_LINE_LOOP:
        seg = np.concatenate([seg, [[n - 1, 0]]])
    return seg


# --------------------------------------------------------------------------- state packing
def packed_lights(ctx):
    """The enabled lights as rows (L, LIGHT_SIZE) and their count (a row of zeros for
    none).  Built as Python lists and converted once: per draw, a dozen NumPy element
    stores per light cost more than the rest of a small draw's set-up."""
    rows = []
    for i, L in enumerate(ctx.lights):
        if not ctx.enabled[C.GL_LIGHT0 + i]:
            continue
        r = [0.0] * LIGHT_SIZE
        pos = L.position
        r[L_POSITION:L_POSITION + 4] = pos.tolist()
        if pos[3] == 0.0:
            n = np.linalg.norm(pos[:3])
            r[L_POSITION:L_POSITION + 3] = (pos[:3] / n if n > 0 else pos[:3]).tolist()
        r[L_AMBIENT:L_AMBIENT + 3] = L.ambient[:3].tolist()
        r[L_DIFFUSE:L_DIFFUSE + 3] = L.diffuse[:3].tolist()
        r[L_SPECULAR:L_SPECULAR + 3] = L.specular[:3].tolist()
        d = L.spot_direction
        n = np.linalg.norm(d)
        r[L_SPOT_DIR:L_SPOT_DIR + 3] = (d / n if n > 0 else d).tolist()
        r[L_COS_CUTOFF] = cos_cutoff(L.spot_cutoff)
        r[L_EXPONENT] = float(L.spot_exponent)
        r[L_ATTEN:L_ATTEN + 3] = L.attenuation.tolist()
        rows.append(r)
    if not rows:
        return np.zeros((1, LIGHT_SIZE)), 0
    return np.array(rows, dtype=np.float64), len(rows)


def bound_texture(ctx):
    """The Texture for the enabled, complete GL_TEXTURE_2D binding, or None."""
    if not ctx.enabled[C.GL_TEXTURE_2D]:
        return None
    obj = ctx.textures.get(ctx.texture_binding[C.GL_TEXTURE_2D])
    if obj is None or 0 not in obj.levels:
        return None
    key = (obj.version, ctx.tex_env_mode, tuple(ctx.tex_env_color))
    if obj._cache is not None and obj._cache[0] == key:
        return obj._cache[1]
    base = obj.levels[0]
    mip = obj.min_filter not in (C.GL_NEAREST, C.GL_LINEAR)
    levels = [base]
    if mip:
        # a mipmapped filter needs the complete chain (GL: otherwise the texture is
        # incomplete and texturing is disabled for it)
        h, w = base.shape[:2]
        k = 1
        while (h, w) != (1, 1):
            h, w = max(1, h // 2), max(1, w // 2)
            lv = obj.levels.get(k)
            if lv is None or lv.shape[:2] != (h, w):
                obj._cache = (key, None)
                return None
            levels.append(lv)
            k += 1
    tex = Texture.from_levels(levels, min_filter=_MIN[obj.min_filter],
                              mag_filter="nearest" if obj.mag_filter == C.GL_NEAREST else "linear",
                              wrap_s=_WRAP[obj.wrap_s], wrap_t=_WRAP[obj.wrap_t],
                              env=_ENV.get(ctx.tex_env_mode, "modulate"),
                              border_color=obj.border_color, env_color=ctx.tex_env_color)
    tex.lod_approx = True       # Mesa's level of detail, so that mipmap blends match
    obj._cache = (key, tex)
    return tex


def render_params(ctx, n_lights, shade):
    p = [0.0] * P_SIZE
    p[P_AMBIENT:P_AMBIENT + 3] = np.asarray(ctx.light_model_ambient[:3], dtype=np.float64).tolist()
    p[P_LOCAL_VIEWER] = float(ctx.light_model_local_viewer)
    p[P_SPECULAR] = float(SPECULAR_BLINN)
    p[P_TWO_SIDED] = float(bool(ctx.light_model_two_side and ctx.enabled[C.GL_LIGHTING]))
    p[P_SHADE] = float(shade)
    p[P_LIGHTING] = float(bool(ctx.enabled[C.GL_LIGHTING]))
    p[P_N_LIGHTS] = float(n_lights)
    p[P_SEPARATE_SPECULAR] = float(ctx.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR)
    if ctx.enabled[C.GL_FOG]:
        p[P_FOG_MODE] = float(_FOG[ctx.fog_mode])
        p[P_FOG_START] = float(ctx.fog_start)
        p[P_FOG_END] = float(ctx.fog_end)
        p[P_FOG_DENSITY] = float(ctx.fog_density)
        p[P_FOG_COLOR:P_FOG_COLOR + 3] = np.asarray(ctx.fog_color[:3], dtype=np.float64).tolist()
    return np.array(p, dtype=np.float64)


def fragment_ops(ctx):
    """The fragment operations' state: (ops (OPS_SIZE,) int64, opsf (OPSF_SIZE,) float64),
    built as lists and converted once."""
    ops = [0] * OPS_SIZE
    opsf = [0.0] * OPSF_SIZE
    ops[O_DEPTH_TEST] = int(bool(ctx.enabled[C.GL_DEPTH_TEST]))
    ops[O_DEPTH_FUNC] = int(ctx.depth_func - C.GL_NEVER)
    ops[O_DEPTH_MASK] = int(bool(ctx.depth_mask))
    ops[O_BLEND] = int(bool(ctx.enabled[C.GL_BLEND]))
    ops[O_SRC_RGB] = _BLEND_CODES[ctx.blend_src_rgb]
    ops[O_DST_RGB] = _BLEND_CODES[ctx.blend_dst_rgb]
    ops[O_SRC_A] = _BLEND_CODES[ctx.blend_src_alpha]
    ops[O_DST_A] = _BLEND_CODES[ctx.blend_dst_alpha]
    for c in range(4):
        ops[O_MASK_R + c] = int(bool(ctx.color_mask[c]))
    ops[O_ALPHA_TEST] = int(bool(ctx.enabled[C.GL_ALPHA_TEST]))
    ops[O_ALPHA_FUNC] = int(ctx.alpha_func - C.GL_NEVER)
    ops[O_STENCIL_TEST] = int(bool(ctx.enabled[C.GL_STENCIL_TEST]))
    func, ref, mask = ctx.stencil_func
    ops[O_STENCIL_FUNC] = int(func - C.GL_NEVER)
    ops[O_STENCIL_REF] = int(min(max(ref, 0), 255))
    ops[O_STENCIL_VALUE_MASK] = int(mask) & 0xFF
    ops[O_STENCIL_WRITE_MASK] = int(ctx.stencil_mask) & 0xFF
    for slot, op in zip((O_STENCIL_FAIL, O_STENCIL_ZFAIL, O_STENCIL_ZPASS), ctx.stencil_op):
        ops[slot] = _STENCIL_OPS[op]
    opsf[F_ALPHA_REF] = float(ctx.alpha_ref)
    opsf[F_BLEND_COLOR:F_BLEND_COLOR + 4] = np.asarray(ctx.blend_color, dtype=np.float64).tolist()
    return np.array(ops, dtype=np.int64), np.array(opsf, dtype=np.float64)


# Opaque triangles in the plain fragment state take the visibility-buffer path
# (``raster_gl_opaque``): the same image, depths and ids as ``raster_gl``, which the tests
# check by switching this off.
OPAQUE_PATH = True


_OPAQUE_FUNCS = {C.GL_LESS - C.GL_NEVER: DEPTH_LESS, C.GL_LEQUAL - C.GL_NEVER: DEPTH_LEQUAL,
                 C.GL_ALWAYS - C.GL_NEVER: DEPTH_ALWAYS}


def _opaque_depth_func(ops):
    """The visibility pass's depth function (``scan.DEPTH_*``) for the fragment state
    ``raster_gl_opaque`` implements, or None: every colour channel written, no blending,
    alpha or stencil test, and either no depth test (the last fragment wins, depth
    untouched) or GL_LESS, GL_LEQUAL or GL_ALWAYS with the depth written (a test without
    writes lets a farther fragment of the same draw win: not a visibility pass)."""
    if ops[O_BLEND] or ops[O_ALPHA_TEST] or ops[O_STENCIL_TEST] or not (
            ops[O_MASK_R] and ops[O_MASK_R + 1] and ops[O_MASK_R + 2] and ops[O_MASK_R + 3]):
        return None
    if not ops[O_DEPTH_TEST]:
        return DEPTH_ALWAYS
    if not ops[O_DEPTH_MASK]:
        return None
    return _OPAQUE_FUNCS.get(int(ops[O_DEPTH_FUNC]))


def _raster_rect(ctx):
    x, y, w, h = ctx.viewport
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, ctx.width), min(y + h, ctx.height)
    if ctx.enabled[C.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return np.array([x0, y0, max(x0, x1), max(y0, y1)], np.int64)


# --------------------------------------------------------------------------- the draw
def _quads_13(ctx, parts, pos, clip, modelviews, starts, indexed=None):
    """Whether the quads of each part split along v1-v3: llvmpipe does so for all quads
    of a vertex batch (the glBegin/glEnd pairs between two of its flushes) in which some
    vertex needs clipping (near / far, the viewport's sides or an enabled user clip
    plane), and for those of a glDrawElements.  starts: the first vertex of each of
    Mesa's vertex batches (a matrix change starts one, so each lies under one of
    ``modelviews``); indexed: per batch, whether it is a glDrawElements (None: none is).
    -> a bool for all parts, or a tuple of one per part."""
    n = len(pos)
    wc = clip[:, 3:4]
    # per vertex whether it needs clipping, then per batch (its range of vertices)
    v_need = (np.abs(clip[:, :3]) > wc).any(axis=1) | (wc[:, 0] <= 0)
    s_arr = np.array(starts)
    nonempty = s_arr < n
    need = np.zeros(len(starts), bool)
    if nonempty.any():
        # (reduceat over the batches that have vertices; an empty one needs nothing)
        need[nonempty] = np.logical_or.reduceat(v_need, s_arr[nonempty])
        ends = np.append(s_arr[1:], n)
        need &= ends > s_arr
    planes = [ctx.clip_planes[i] for i in range(len(ctx.clip_planes))
              if ctx.enabled[C.GL_CLIP_PLANE0 + i]]
    if planes:
        mv_starts = np.array([s for s, _ in modelviews])
        for b, s in enumerate(starts):
            e = starts[b + 1] if b + 1 < len(starts) else n
            M = np.asarray(modelviews[int(np.searchsorted(mv_starts, s, side="right")) - 1][1])
            for plane in planes:
                if not need[b] and e > s:
                    need[b] = bool(((pos[s:e] @ M.T @ plane) < 0).any())
    if indexed is not None:
        need |= np.array(indexed, bool)
    need = need.tolist()
    if len(need) == 1:
        return need[0]
    first = np.concatenate([[0], np.cumsum([k for _, k in parts])[:-1]])
    which = np.searchsorted(np.array(starts), first, side="right") - 1
    return tuple(need[b] for b in which)


def _per_part(quads_13, parts):
    """``_quads_13``'s answer as one bool per part."""
    return quads_13 if isinstance(quads_13, tuple) else (bool(quads_13),) * len(parts)


def _batched_triangles(parts, quads_13=False, n=None):
    """Triangles and provoking vertices of consecutive primitives [(mode, n), ...]
    (read-only arrays: a program that draws the same primitives every frame gets them
    from a cache); quads_13: a bool for every part, or a tuple of one per part; n: their
    vertices, when the caller knows."""
    parts = tuple(parts)
    if n is None:
        n = sum(k for _, k in parts)
    if n <= _CACHED_VERTICES:
        return _assembled_cached(parts, quads_13)
    return _assembled(parts, quads_13)


_CACHED_VERTICES = 1 << 16      # a cache entry is then at most ~2 MB


def _assembled(parts, quads_13):
    faces, prov, off = [np.zeros((0, 3), np.int64)], [np.zeros(0, np.int64)], 0
    for (mode, n), q in zip(parts, _per_part(quads_13, parts)):
        f, p = assemble_triangles(mode, n, q)
        faces.append(f + off)
        prov.append(p + off)
        off += n
    # int32, the type the triangle stages take (converting 20k faces per draw cost
    # more than assembling them, for a cached batch)
    faces, prov = np.concatenate(faces).astype(np.int32), np.concatenate(prov)
    faces.flags.writeable = False
    prov.flags.writeable = False
    return faces, prov


_assembled_cached = functools.lru_cache(maxsize=8)(_assembled)


def _batched_lines(parts):
    """Segments of consecutive line primitives, and for each whether the stipple counter
    restarts there (every segment of GL_LINES, the first of a strip or loop)."""
    segs, resets, off = [np.zeros((0, 2), np.int64)], [np.zeros(0, bool)], 0
    for mode, n in parts:
        sg = assemble_lines(mode, n)
        segs.append(sg + off)
        r = np.full(len(sg), mode == C.GL_LINES)
        if len(r):
            r[0] = True
        resets.append(r)
        off += n
    return np.concatenate(segs), np.concatenate(resets)


def shared_triangles_apply(ctx, parts, shared):
    """Whether a draw of the primitives parts [(mode, n), ...] can take its vertices
    shared (``immediate.SharedVertices`` shared, ``draw``'s triangles): filled triangles,
    and no GL_QUADS, whose split follows Mesa's vertex batches (``_quads_13``).  (What
    the parts allow is kept on shared: a display list's hundred strips are asked every
    frame.)"""
    if shared.shareable is None:
        shared.shareable = all(m in TRIANGLE_MODES and m != C.GL_QUADS for m, _ in parts)
    return (shared.shareable and ctx.polygon_mode[0] == C.GL_FILL
            and ctx.polygon_mode[1] == C.GL_FILL)


def shared_triangles(parts, index):
    """The triangles and provoking vertices of parts [(mode, n), ...] in the numbering of
    shared vertices, vertex k of the primitives being shared vertex index[k] (N,) int32
    -> (faces (T, 3) int32, prov (T,) int64), read-only."""
    if len(parts) == 1 and parts[0][0] == C.GL_TRIANGLES:
        # (a glDrawElements of a mesh, per draw: the triangles are the indices, three at
        # a time, each provoked by its last: ``assemble_triangles``)
        n = parts[0][1]
        faces = index[:n - n % 3].reshape(-1, 3)
        prov = faces[:, 2].astype(np.int64)
    else:
        faces, prov = _batched_triangles(parts)
        faces, prov = index[faces], index[prov].astype(np.int64)
    faces.flags.writeable = False
    prov.flags.writeable = False
    return faces, prov


def draw(ctx, mode, pos, nrm, col, sec, tex, vmat=None, material_states=None, parts=None,
         edge_flags=None, modelviews=None, mesa_starts=None, mesa_indexed=None, triangles=None):
    """pos (N, 4), nrm (N, 3), col (N, 4), sec (N, 4), tex (N, 4) float64 object-space
    vertex arrays of one primitive of ``mode`` or, with ``parts`` = [(mode, n), ...], of
    consecutive primitives of one class (triangles, lines or points) drawn with the same
    state, batched into one pass.  vmat (N,) int32 and material_states (a list of (front,
    back) MaterialState) give per-vertex materials when glMaterial was called in the
    batch; by default every vertex has the current material.  modelviews: [(first vertex,
    (4, 4) matrix), ...] in vertex order, the modelview of each run of vertices (the
    batch's primitives between glPushMatrix, glTranslate, ...); by default the current
    one for all.  mesa_starts: the first vertex of each vertex batch Mesa would have made
    of these (``immediate.Batch``; by default one), and mesa_indexed whether each is a
    glDrawElements (by default none is).

    triangles: (faces, prov) of ``shared_triangles``, for a draw of shared vertices
    (``immediate.SharedVertices``, where ``shared_triangles_apply``): the arrays are then
    the U distinct vertices, the primitives' vertices index into them, and the vertex
    stage runs once per distinct vertex; modelviews must then be one matrix."""
    if parts is None:
        parts = [(mode, len(pos))]
    n = len(pos)
    if n == 0 or ctx.render_mode != C.GL_RENDER:
        return
    rect = _raster_rect(ctx)
    if rect[2] <= rect[0] or rect[3] <= rect[1]:
        return
    P = np.ascontiguousarray(ctx.projection, dtype=np.float64)
    T = np.ascontiguousarray(ctx.stacks[C.GL_TEXTURE][-1], dtype=np.float64)
    if modelviews is None:
        modelviews = [(0, ctx.modelview)]
    pos = np.ascontiguousarray(pos, dtype=np.float64)
    nrm = np.ascontiguousarray(nrm, dtype=np.float64)
    tex = np.ascontiguousarray(tex, dtype=np.float64)
    # per-draw arrays from the frame pool (``core.workspace``): memory of earlier draws,
    # not fresh pages to fault in
    p_eye = ws.empty("gl.p_eye", (n, 3))
    n_eye = ws.empty("gl.n_eye", (n, 3))
    clip = ws.empty("gl.clip", (n, 4))
    uv = ws.empty("gl.uv", (n, 2))
    # each run of vertices transformed by its own modelview, in one pass
    G = len(modelviews)
    MVs = np.array([M for _, M in modelviews], dtype=np.float64).reshape(G, 4, 4)
    Minvs = np.empty((G, 3, 3))
    if G == 1:
        Minvs[0] = _linear_inverse(MVs[0])
    else:
        try:
            # one LAPACK call for the stack (the same routine, and bits, per matrix)
            Minvs[:] = np.linalg.inv(MVs[:, :3, :3])
        except np.linalg.LinAlgError:
            for g in range(G):
                Minvs[g] = _linear_inverse(MVs[g])
    modes, scales = _normal_modes(ctx, Minvs)
    run = np.zeros(0, np.int32)
    if G > 1:
        starts = np.array([s for s, _ in modelviews], np.int64)
        run = (np.searchsorted(starts, np.arange(n), side="right") - 1).astype(np.int32)
    sized(transform_homogeneous, n)(pos, nrm, tex, MVs, Minvs, P, T, modes, scales, run,
                                    p_eye, n_eye, clip, uv)

    lighting = ctx.enabled[C.GL_LIGHTING]
    lights, n_lights = packed_lights(ctx)
    texture = bound_texture(ctx)
    t_index = 0 if texture is not None else -1
    if material_states is None:
        material_states = [(ctx.front, ctx.back)]
    # (the states' rows, kept on them, packed at once: a queue of a hundred objects has
    # two hundred)
    rows = []
    for front, back in material_states:
        rows += front.row()
        rows += back.row()
    materials = float_array(rows).reshape(-1, 2, MATERIAL_SIZE)
    materials[:, :, M_TEXTURE] = t_index
    if lighting and ctx.enabled[C.GL_COLOR_MATERIAL]:
        cm = _CM_MODES[ctx.color_material_mode] | _CM_FACES[ctx.color_material_face]
    elif lighting:
        cm = 0
    else:
        cm = CM_AMBIENT_AND_DIFFUSE | CM_FRONT | CM_BACK     # unlit: the vertex colour
    shade = {C.GL_FLAT: SHADE_FLAT, C.GL_SMOOTH: SHADE_GOURAUD}.get(ctx.shade_model, SHADE_PHONG)
    params = render_params(ctx, n_lights, shade)
    vcm = ws.full("gl.vcm", n, cm, np.int8)
    vmat = ws.shared_zeros(n, np.int32) if vmat is None else np.ascontiguousarray(vmat, dtype=np.int32)
    col = np.ascontiguousarray(col)
    # not cleared: vertex lighting (either kernel) writes both sides of every vertex
    vcol = ws.empty("gl.vcol", (n, 2, 4))
    vsec = ws.empty("gl.vsec", (n, 2, 3))
    fast = None
    if pipeline.VECTORIZED and lighting and not ctx.enabled[C.GL_COLOR_MATERIAL]:
        fast = vectorized.tables(params, lights, materials)
    if fast is not None:
        # the light loop written to vectorise (as the scene API's Gouraud draws)
        sized(vectorized.light_vertices, n)(np.ascontiguousarray(p_eye),
                                            np.ascontiguousarray(n_eye), vmat,
                                            np.zeros(0, np.bool_), params, *fast, vcol, vsec)
    else:
        sized(light_vertices, n)(np.ascontiguousarray(p_eye), np.ascontiguousarray(n_eye), col,
                                 vcm, vmat, materials, lights, params, vcol, vsec,
                                 np.zeros(0, np.bool_))
    if (not lighting or not params[P_SEPARATE_SPECULAR]) and ctx.enabled[C.GL_COLOR_SUM]:
        vsec[:] = np.clip(sec[:, None, :3], 0.0, 1.0)     # glSecondaryColor

    if triangles is not None:
        faces, prov = triangles
        _triangles(ctx, faces, prov, clip, p_eye, n_eye, uv, col, vcol, vsec, materials,
                   lights, params, texture, rect, cull=True, flat_colors=None, fmat=None)
    elif mode in TRIANGLE_MODES:
        quads_13 = False
        if C.GL_QUADS in {m for m, _ in parts}:
            quads_13 = _quads_13(ctx, parts, pos, clip, modelviews, mesa_starts or [0],
                                 mesa_indexed)
        faces, prov = _batched_triangles(parts, quads_13, n)
        fill_front, fill_back = ctx.polygon_mode
        if fill_front != C.GL_FILL or fill_back != C.GL_FILL:
            edges = np.concatenate([polygon_edges(m, k, q)
                                    for (m, k), q in zip(parts, _per_part(quads_13, parts))])
            point_ok = np.ones(n, bool)
            if edge_flags is not None and not edge_flags.all():
                # an edge is drawn when the flag of its first vertex is set (independent
                # triangles, quads and polygons; strips and fans ignore the flags), and a
                # vertex in point mode when its own flag is
                flagged = np.concatenate([np.full(len(assemble_triangles(m, k)[0]),
                                                  m in (C.GL_TRIANGLES, C.GL_QUADS, C.GL_POLYGON))
                                          for m, k in parts])
                first = edge_flags[faces]            # (T, 3): edge k starts at corner k
                edges = edges & np.where(flagged[:, None], first, True)
                applies = np.concatenate([np.full(k, m in (C.GL_TRIANGLES, C.GL_QUADS, C.GL_POLYGON))
                                          for m, k in parts])
                point_ok = edge_flags | ~applies
            _polygon_modes(ctx, faces, prov, edges, clip, p_eye, n_eye, uv, col,
                           vcol, vsec, materials, lights, params, texture, rect, point_ok)
            return
        _triangles(ctx, faces, prov, clip, p_eye, n_eye, uv, col, vcol, vsec, materials,
                   lights, params, texture, rect, cull=True, flat_colors=None,
                   fmat=vmat[prov] if len(material_states) > 1 else None)
    elif mode in LINE_MODES:
        seg, resets = _batched_lines(parts)
        _lines(ctx, seg, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights, params,
               texture, rect, resets=resets)
    else:
        _points(ctx, np.arange(n), clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights,
                params, texture, rect)


def _normal_modes(ctx, Minvs):
    """(normal_mode (G,) int64, rescale (G,) float64) of the vertex stage for modelviews
    whose upper 3x3 have inverses Minvs (G, 3, 3): 1 GL_NORMALIZE, 2 GL_RESCALE_NORMAL
    (by the factor GL derives from the matrix: the length of the inverse's third row),
    0 neither (or a rescale factor of 0).  (For all of a batch's modelviews at once: a
    hundred objects' are one call.)"""
    G = len(Minvs)
    if ctx.enabled[C.GL_NORMALIZE]:
        return np.ones(G, np.int64), np.ones(G)
    if ctx.enabled[C.GL_RESCALE_NORMAL]:
        r = Minvs[:, 2, :]
        s = np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + r[:, 2] ** 2)
        rescale = s > 0
        return np.where(rescale, 2, 0).astype(np.int64), np.where(rescale, s, 1.0)
    return np.zeros(G, np.int64), np.ones(G)


_INVERSES = {}          # the upper 3x3 of a modelview (bytes) -> its inverse


def _linear_inverse(MV):
    """The inverse of MV's upper 3x3 (the pseudo-inverse of a singular one), (3, 3)
    contiguous; remembered for the last modelviews, which a program's draws repeat (a 3x3
    inverse through LAPACK costs more than a small draw's vertex stage)."""
    m = np.ascontiguousarray(MV[:3, :3])
    key = m.tobytes()
    inv = _INVERSES.get(key)
    if inv is None:
        try:
            inv = np.linalg.inv(m)
        except np.linalg.LinAlgError:
            inv = np.linalg.pinv(m)
        inv = np.ascontiguousarray(inv)
        if len(_INVERSES) >= 256:
            _INVERSES.pop(next(iter(_INVERSES)))
        _INVERSES[key] = inv
    return inv


def _triangles(ctx, faces, prov, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights,
               params, texture, rect, cull=True, flat_colors=None, polygon_offset=None,
               always_front=False, fmat=None, stipple=None):
    F = len(faces)
    if F == 0:
        return
    faces = np.ascontiguousarray(faces, dtype=np.int32)
    # (binv is read only for the faces drawn, whose rows face_setup writes)
    binv = ws.empty("gl.binv", (F, 9))
    front = ws.empty("gl.front", F, np.bool_)
    ok = ws.empty("gl.ok", F, np.bool_)
    mirrored = ws.full("gl.mirrored", F, ctx.front_face == C.GL_CW, np.bool_)
    sized(face_setup, F)(clip, faces, mirrored, np.zeros((0, 2)), np.zeros(0, np.bool_), binv,
                         front, ok)
    keep = ok.copy()
    if cull and ctx.enabled[C.GL_CULL_FACE]:
        if ctx.cull_face == C.GL_BACK:
            keep &= front
        elif ctx.cull_face == C.GL_FRONT:
            keep &= ~front
        else:
            keep[:] = False
    if not keep.any():
        return
    if always_front:
        front[:] = True
    fflags = np.where(front, np.int32(FACE_FRONT), np.int32(0))
    if params[P_SHADE] == SHADE_PHONG and params[P_LIGHTING]:
        cm_code = 0
        if ctx.enabled[C.GL_COLOR_MATERIAL]:
            cm_code = _CM_MODES[ctx.color_material_mode] | _CM_FACES[ctx.color_material_face]
        fflags |= np.int32(cm_code) << 8
    # GL's flat shading takes the provoking vertex's colour, so face normals are not
    # needed (shading reads them only for the scene API's auxiliary buffers)
    fnormal = np.zeros((1, 3))
    if flat_colors is not None:
        fcol, fsec = flat_colors
    elif params[P_SHADE] == SHADE_FLAT:
        fcol = np.ascontiguousarray(vcol[prov])
        fsec = np.ascontiguousarray(vsec[prov])
    else:                              # read only by flat shading
        fcol, fsec = np.zeros((1, 2, 4)), np.zeros((1, 2, 3))
    textures = [texture] if texture is not None else []
    texels, levels, tinfo, tparams = pack_textures(textures)
    fmat = ws.zeros("gl.fmat", F, np.int32) if fmat is None else np.ascontiguousarray(fmat, dtype=np.int32)
    S = (faces, binv, fflags, fmat, fnormal, np.ascontiguousarray(p_eye), np.ascontiguousarray(n_eye),
         uv, col, vcol, vsec, fcol, fsec, materials, lights, params, texels, levels, tinfo, tparams)
    x, y, w, h = ctx.viewport
    vp = np.array([float(x), float(y), float(w), float(h)])
    gx = 1.0 + 2.0 * GUARD_BAND_PX / max(w, 1)
    gy = 1.0 + 2.0 * GUARD_BAND_PX / max(h, 1)
    R = prepare_triangles(clip, faces, keep, vp, np.array(ctx.depth_range, dtype=np.float64),
                          gx, gy, rect)
    ntx = (ctx.width + TILE - 1) // TILE
    nty = (ctx.height + TILE - 1) // TILE
    ops, opsf = fragment_ops(ctx)
    if polygon_offset is None and ctx.enabled[C.GL_POLYGON_OFFSET_FILL]:
        offset = np.array(ctx.polygon_offset, dtype=np.float64)
    else:
        offset = np.zeros(2)
    planes = [ctx.clip_planes[i] for i in range(len(ctx.clip_planes))
              if ctx.enabled[C.GL_CLIP_PLANE0 + i]]
    planes = np.array(planes, dtype=np.float64).reshape(-1, 4)
    func = _opaque_depth_func(ops)
    # colours only interpolated or copied: the secondary colour is then zero everywhere.
    # Only separate specular and glSecondaryColor with GL_COLOR_SUM can make it non-zero:
    # in other states the test over the array (a megabyte for a 20k-vertex draw) is
    # skipped.  Both rasterizers then interpolate Gouraud colours the same way
    # (``fragment_ops.anchored_colour``)
    maybe_secondary = bool(params[P_LIGHTING] and params[P_SEPARATE_SPECULAR]) or \
        ctx.enabled[C.GL_COLOR_SUM]
    interpolated_only = bool(
        (params[P_SHADE] != SHADE_PHONG or not params[P_LIGHTING]) and texture is None
        and params[P_FOG_MODE] == 0
        and not (maybe_secondary and (fsec if params[P_SHADE] == SHADE_FLAT else vsec).any()))
    if OPAQUE_PATH and stipple is None and not offset.any() and len(planes) == 0 and func is not None:
        tile_start, rxy, rz = bin_triangles(R, ntx, nty, records=True)
        if len(rxy):
            # (a GL draw's face ids are the faces' positions in it, no ``fid``: the scan
            # may draw one winding first)
            # (the buffers as they are, with any clear still pending: the kernel writes
            # the cleared values as it goes, ``Context.color``)
            raster_gl_opaque(tile_start, rxy, rz, R[10], ntx, nty, vp, ctx._depth, ctx._color, S,
                             interpolated_only, func, bool(ops[O_DEPTH_TEST]), R[1].shape[0] == 0,
                             ctx.clear_word, ctx.clear_z)
            ctx.clear_word, ctx.clear_z = -1, -1.0
        return
    tile_start, tile_tris = bin_triangles(R, ntx, nty)
    if len(tile_tris) == 0:
        return
    if stipple is None:
        stipple = np.zeros((0, 4))
    else:
        ops[O_STIPPLE_FACTOR] = ctx.line_stipple[0]
        ops[O_STIPPLE_PATTERN] = ctx.line_stipple[1]
    raster_gl(R, tile_start, tile_tris, TILE, ntx, nty, vp, ops, opsf, offset, planes, stipple,
              ctx.depth, ctx.color, ctx.stencil, S, interpolated_only)


def _quads_from_offsets(clip_a, clip_b, oxa, oya, oxb, oyb):
    """Four clip-space corners per element: a - o, a + o, b + o, b - o (o scaled by w)."""
    wa = clip_a[:, 3:4]
    wb = clip_b[:, 3:4]
    offa = np.stack([oxa, oya], axis=1) * wa
    offb = np.stack([oxb, oyb], axis=1) * wb
    corners = np.empty((len(clip_a), 4, 4))
    corners[:, 0] = clip_a
    corners[:, 0, :2] -= offa
    corners[:, 1] = clip_a
    corners[:, 1, :2] += offa
    corners[:, 2] = clip_b
    corners[:, 2, :2] += offb
    corners[:, 3] = clip_b
    corners[:, 3, :2] -= offb
    return corners


def _draw_quads(ctx, corners, src_index, prov, p_eye, n_eye, uv, col, vcol, vsec, materials,
                lights, params, texture, rect, stipple=None):
    """Rasterize screen-aligned quads (E, 4 corners) whose corners copy the attributes of
    vertices src_index (E, 4), flat-shaded from prov (E,) when the shade model is flat."""
    E = len(corners)
    if E == 0:
        return
    idx = src_index.reshape(-1)
    clip = np.ascontiguousarray(corners.reshape(-1, 4))
    base = np.arange(E) * 4
    faces = np.concatenate([np.stack([base, base + 1, base + 2], 1), np.stack([base, base + 2, base + 3], 1)])
    order = np.argsort(np.concatenate([np.arange(E) * 2, np.arange(E) * 2 + 1]), kind="stable")
    faces = faces[order]
    prov2 = np.repeat(prov, 2)
    fcol = np.ascontiguousarray(vcol[prov2])
    fsec = np.ascontiguousarray(vsec[prov2])
    # lines and points are never culled and always take the front colour (GL)
    _triangles(ctx, faces, None, clip, np.ascontiguousarray(p_eye[idx]),
               np.ascontiguousarray(n_eye[idx]), np.ascontiguousarray(uv[idx]),
               np.ascontiguousarray(col[idx]), np.ascontiguousarray(vcol[idx]),
               np.ascontiguousarray(vsec[idx]), materials, lights, params, texture, rect,
               cull=False, flat_colors=(fcol, fsec), polygon_offset=0.0, always_front=True,
               stipple=None if stipple is None else np.ascontiguousarray(np.repeat(stipple, 2, axis=0)))


def _plane_distances(ctx, clip, p_eye):
    """(V, K) signed distances of the vertices to the view volume's six planes and the
    enabled user clip planes (inside >= 0)."""
    x, y, z, w = clip[:, 0], clip[:, 1], clip[:, 2], clip[:, 3]
    d = [w + x, w - x, w + y, w - y, w + z, w - z]
    for i in range(len(ctx.clip_planes)):
        if ctx.enabled[C.GL_CLIP_PLANE0 + i]:
            pl = ctx.clip_planes[i]
            d.append(p_eye @ pl[:3] + pl[3])
    return np.stack(d, axis=1)


def _clip_segments(ctx, seg, provoking, arrays, per_segment=None):
    """Clip line segments against the view volume (and user planes) before they are
    widened, as GL clips lines: returns the surviving segments, their provoking vertices
    and the vertex arrays extended with the new endpoints (attributes interpolated
    linearly in clip space)."""
    clip, p_eye = arrays[0], arrays[1]
    d = _plane_distances(ctx, clip, p_eye)
    da, db = d[seg[:, 0]], d[seg[:, 1]]
    if (da >= 0).all() and (db >= 0).all():
        return seg, provoking, arrays, per_segment
    t0 = np.zeros(len(seg))
    t1 = np.ones(len(seg))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = da / (da - db)
    for k in range(d.shape[1]):
        out_a, out_b = da[:, k] < 0, db[:, k] < 0
        t0 = np.where(out_a & ~out_b, np.maximum(t0, t[:, k]), t0)
        t1 = np.where(out_b & ~out_a, np.minimum(t1, t[:, k]), t1)
        t1 = np.where(out_a & out_b, -1.0, t1)        # wholly outside this plane
    keep = t0 <= t1
    seg, provoking, t0, t1 = seg[keep], provoking[keep], t0[keep], t1[keep]
    if per_segment is not None:
        per_segment = per_segment[keep]
    V = len(clip)
    new = []
    for arr in arrays:
        va, vb = arr[seg[:, 0]], arr[seg[:, 1]]
        shape = (-1,) + (1,) * (arr.ndim - 1)
        ta, tb = t0.reshape(shape), t1.reshape(shape)
        new.append(np.ascontiguousarray(np.concatenate([arr, va + ta * (vb - va), va + tb * (vb - va)])))
    m = len(seg)
    seg = np.stack([V + np.arange(m), V + m + np.arange(m)], axis=1)
    # flat shading keeps the colour of the original provoking vertex
    return seg, provoking, tuple(new), per_segment


def _stipple_params(ctx, seg, clip, resets):
    """(S, 4) per segment: major axis (0 x, 1 y), window start along it, direction (+-1),
    the stipple counter at the start (GL 2.1 3.4.2: it counts the fragments produced along
    the major axis and restarts where ``resets``)."""
    a, b = clip[seg[:, 0]], clip[seg[:, 1]]
    x, y, w, h = ctx.viewport
    with np.errstate(divide="ignore", invalid="ignore"):
        ax_, ay_ = x + (a[:, 0] / a[:, 3] + 1) * w / 2, y + (a[:, 1] / a[:, 3] + 1) * h / 2
        bx_, by_ = x + (b[:, 0] / b[:, 3] + 1) * w / 2, y + (b[:, 1] / b[:, 3] + 1) * h / 2
    xmajor = np.abs(bx_ - ax_) >= np.abs(by_ - ay_)
    start = np.where(xmajor, ax_, ay_)
    end = np.where(xmajor, bx_, by_)
    count = np.abs(np.floor(end + 0.5) - np.floor(start + 0.5))
    offset = np.zeros(len(seg))
    run = 0.0
    for k in range(len(seg)):          # segments of a strip continue the count
        if resets is None or resets[k]:
            run = 0.0
        offset[k] = run
        run += count[k]
    return np.stack([np.where(xmajor, 0.0, 1.0), start, np.sign(end - start), offset], axis=1)


def _lines(ctx, seg, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights, params,
           texture, rect, provoking=None, resets=None):
    """Width-w lines as quads: an x-major line extends w/2 pixels up and down, a y-major one
    left and right (GL's non-antialiased wide lines), from endpoint to endpoint."""
    if len(seg) == 0:
        return
    if provoking is None:
        provoking = seg[:, 1]
    stipple = _stipple_params(ctx, seg, clip, resets) if ctx.enabled[C.GL_LINE_STIPPLE] else None
    seg, provoking, (clip, p_eye, n_eye, uv, col, vcol, vsec), stipple = _clip_segments(
        ctx, seg, provoking, (clip, p_eye, n_eye, uv, col, vcol, vsec), stipple)
    if len(seg) == 0:
        return
    a, b = clip[seg[:, 0]], clip[seg[:, 1]]
    x, y, w, h = ctx.viewport
    with np.errstate(divide="ignore", invalid="ignore"):
        wa, wb = a[:, 3], b[:, 3]
        dx = (b[:, 0] / wb - a[:, 0] / wa) * w / 2
        dy = (b[:, 1] / wb - a[:, 1] / wa) * h / 2
    xmajor = np.abs(np.nan_to_num(dx)) >= np.abs(np.nan_to_num(dy))
    half = max(ctx.line_width, 1.0) / 2.0
    ox = np.where(xmajor, 0.0, half * 2.0 / w)
    oy = np.where(xmajor, half * 2.0 / h, 0.0)
    corners = _quads_from_offsets(a, b, ox, oy, ox, oy)
    src = np.stack([seg[:, 0], seg[:, 0], seg[:, 1], seg[:, 1]], axis=1)
    _draw_quads(ctx, corners, src, provoking, p_eye, n_eye, uv, col, vcol, vsec, materials,
                lights, params, texture, rect, stipple=stipple)


def _points(ctx, idx, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights, params,
            texture, rect, provoking=None):
    """Size-s points as squares of s x s pixels centred on the vertex."""
    if len(idx) == 0:
        return
    # GL discards a point whose vertex is outside the view volume (or a user clip plane),
    # however big the point
    inside = (_plane_distances(ctx, clip[idx], p_eye[idx]) >= 0).all(axis=1)
    idx = idx[inside]
    if provoking is not None:
        provoking = provoking[inside]
    if len(idx) == 0:
        return
    c = clip[idx]
    x, y, w, h = ctx.viewport
    half = max(ctx.point_size, 1.0) / 2.0
    ox = np.full(len(idx), half * 2.0 / w)
    oy = np.full(len(idx), half * 2.0 / h)
    # corners (-,-), (+,-), (+,+), (-,+): a = b = the vertex with the y offset flipped
    lo = c.copy()
    corners = np.empty((len(idx), 4, 4))
    for k, (sxn, syn) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        corners[:, k] = lo
        corners[:, k, 0] += sxn * ox * c[:, 3]
        corners[:, k, 1] += syn * oy * c[:, 3]
    src = np.repeat(idx[:, None], 4, axis=1)
    _draw_quads(ctx, corners, src, idx if provoking is None else provoking, p_eye, n_eye, uv, col,
                vcol, vsec, materials, lights, params, texture, rect)


def _polygon_modes(ctx, faces, prov, edge_mask, clip, p_eye, n_eye, uv, col, vcol, vsec,
                   materials, lights, params, texture, rect, point_ok=None):
    """glPolygonMode GL_LINE / GL_POINT: the polygon's edges or vertices, per facing."""
    F = len(faces)
    binv = np.zeros((F, 9))
    front = np.empty(F, np.bool_)
    ok = np.empty(F, np.bool_)
    sized(face_setup, F)(clip, np.ascontiguousarray(faces, dtype=np.int32),
                         np.full(F, ctx.front_face == C.GL_CW), np.zeros((0, 2)),
                         np.zeros(0, np.bool_), binv, front, ok)
    keep = np.ones(F, bool)
    if ctx.enabled[C.GL_CULL_FACE]:
        keep = front if ctx.cull_face == C.GL_BACK else (~front if ctx.cull_face == C.GL_FRONT else ~keep)
    mode_of = np.where(front, ctx.polygon_mode[0], ctx.polygon_mode[1])
    fill = keep & (mode_of == C.GL_FILL)
    if fill.any():
        _triangles(ctx, faces[fill], prov[fill], clip, p_eye, n_eye, uv, col, vcol, vsec,
                   materials, lights, params, texture, rect, cull=False)
    # flat shading colours every edge and vertex of a polygon with its provoking vertex
    flat = params[P_SHADE] == SHADE_FLAT
    line = keep & (mode_of == C.GL_LINE)
    if line.any():
        # polygon by polygon, its edges in order (an edge shared by two polygons is drawn
        # twice, the later colour winning, as GL draws it)
        f, m, pv = faces[line], edge_mask[line], prov[line]
        seg = np.stack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]], axis=1)[m]
        seg_prov = np.repeat(pv[:, None], 3, axis=1)[m]
        _lines(ctx, seg, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights, params,
               texture, rect, provoking=seg_prov if flat else None)
    point = keep & (mode_of == C.GL_POINT)
    if point.any():
        f, pv = faces[point], prov[point]
        idx = f.reshape(-1)
        pts_prov = np.repeat(pv, 3)
        if point_ok is not None:
            ok = point_ok[idx]
            idx, pts_prov = idx[ok], pts_prov[ok]
        # polygon by polygon, as GL draws them: a shared vertex is drawn once per polygon
        _points(ctx, idx, clip, p_eye, n_eye, uv, col, vcol, vsec, materials, lights, params,
                texture, rect, provoking=pts_prov if flat else None)
