"""Per-fragment work: interpolation of the varyings, the per-pixel (Phong) shading model,
texturing, the colour sum and fog.  One function, ``shade_fragment``, serves the
visibility-buffer resolve pass and the forward (blended) pass.

Perspective-correct interpolation.  A face's clip-space vertices (X_k, Y_k, W_k) form the
matrix M = [[X0 X1 X2], [Y0 Y1 Y2], [W0 W1 W2]].  A point of the face with barycentric
coordinates b (in object space, sum 1) lands at (X, Y, W) = M b, so at the pixel whose NDC
centre is (x, y):  b ~ M^-1 (x, y, 1), normalised to sum 1 (homogeneous rasterization,
Olano & Greer 1997).  This holds for clipped faces and vertices behind the eye alike; the
pipeline stores M^-1 per face.  With ``perspective_correct=False`` the pipeline stores the
inverse of the *screen-space* matrix [[x0 x1 x2], [y0 y1 y2], [1 1 1]] instead: plain
screen-linear (Gouraud's original) interpolation, which shows the lecture's perspective
distortion.  Texture derivatives come from evaluating b one pixel to the right and up.
"""
import math

import numpy as np

from ..core.jit import kernel
from ..lighting.equation import illuminate, illuminate_span
from ..lighting.material import M_ALPHA, M_SHININESS, M_TEXTURE, MATERIAL_SIZE, apply_color_material
from ..texture.env import apply_env
from ..texture.sampler import INFO_NLEVELS, sample_texture
from .fog import fog_factor

# shading models
SHADE_FLAT = 0
SHADE_GOURAUD = 1
SHADE_PHONG = 2
SHADING_MODELS = {"flat": SHADE_FLAT, "gouraud": SHADE_GOURAUD, "phong": SHADE_PHONG}

# face flags
FACE_FRONT = 1          # front-facing (counter-clockwise in window space)
# bits 8..15: the colour-material code (lighting.material.CM_*) of the face's vertices

# params: (P_SIZE,) float64 render state shared by all fragments
P_AMBIENT = 0           # 3: scene (global) ambient
P_LOCAL_VIEWER = 3
P_SPECULAR = 4          # SPECULAR_PHONG / SPECULAR_BLINN
P_TWO_SIDED = 5
P_SHADE = 6             # SHADE_*
P_LIGHTING = 7          # 0: unlit (colours are the vertex/material colours)
P_FOG_MODE = 8
P_FOG_START = 9
P_FOG_END = 10
P_FOG_DENSITY = 11
P_FOG_COLOR = 12        # 3
P_N_LIGHTS = 15
P_SEPARATE_SPECULAR = 16
P_FLAT_VERTEX = 17      # 1: flat colours are per vertex, taken from a face's last vertex
                        # (GL's provoking vertex): fcol / fsec are indexed by faces[f, 2]
P_SIZE = 18


@kernel
def barycentric(binv, f, x, y):
    """b ~ M^-1 (x, y, 1), normalised to sum 1: (b0, b1, b2)."""
    b0 = binv[f, 0] * x + binv[f, 1] * y + binv[f, 2]
    b1 = binv[f, 3] * x + binv[f, 4] * y + binv[f, 5]
    b2 = binv[f, 6] * x + binv[f, 7] * y + binv[f, 8]
    s = b0 + b1 + b2
    if s != 0.0:
        inv = 1.0 / s        # one division (the resolve loops use the same arithmetic)
        b0 *= inv
        b1 *= inv
        b2 *= inv
    return b0, b1, b2


@kernel
def _shading_normal(b0, b1, b2, i0, i1, i2, n_eye):
    """The interpolated vertex normal, renormalised (it is shorter between vertices)."""
    nx = b0 * n_eye[i0, 0] + b1 * n_eye[i1, 0] + b2 * n_eye[i2, 0]
    ny = b0 * n_eye[i0, 1] + b1 * n_eye[i1, 1] + b2 * n_eye[i2, 1]
    nz = b0 * n_eye[i0, 2] + b1 * n_eye[i1, 2] + b2 * n_eye[i2, 2]
    nn = math.sqrt(nx * nx + ny * ny + nz * nz)
    if nn > 0.0:
        return nx / nn, ny / nn, nz / nn
    return nx, ny, nz


@kernel
def _interpolate_run(k0, k1, xs, vp, dxn, yn, m, pa, pb, pc, na, nb, nc, sgn, BARY, ZE, P, N):
    """Fragments k0..k1-1 of one face (M^-1 m (9,), vertex points pa, pb, pc and normals
    na, nb, nc (3,) in eye space): barycentrics, z_eye, P and the renormalised shading
    normal N (times sgn), with the arithmetic of ``barycentric`` and ``_shading_normal``."""
    m0, m1, m2, m3, m4, m5, m6, m7, m8 = m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]
    pax, pay, paz, pbx, pby, pbz, pcx, pcy, pcz = pa[0], pa[1], pa[2], pb[0], pb[1], pb[2], pc[0], pc[1], pc[2]
    nax, nay, naz, nbx, nby, nbz, ncx, ncy, ncz = na[0], na[1], na[2], nb[0], nb[1], nb[2], nc[0], nc[1], nc[2]
    for k in range(k0, k1):
        x = (xs[k] + 0.5 - vp[0]) * dxn - 1.0
        b0 = m0 * x + m1 * yn + m2
        b1 = m3 * x + m4 * yn + m5
        b2 = m6 * x + m7 * yn + m8
        s = b0 + b1 + b2
        if s != 0.0:
            inv = 1.0 / s
            b0 *= inv
            b1 *= inv
            b2 *= inv
        BARY[0, k], BARY[1, k], BARY[2, k] = b0, b1, b2
        ze = b0 * paz + b1 * pbz + b2 * pcz
        ZE[k] = ze
        P[0, k] = b0 * pax + b1 * pbx + b2 * pcx
        P[1, k] = b0 * pay + b1 * pby + b2 * pcy
        P[2, k] = ze
        nx = b0 * nax + b1 * nbx + b2 * ncx
        ny = b0 * nay + b1 * nby + b2 * ncy
        nz = b0 * naz + b1 * nbz + b2 * ncz
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        if nn > 0.0:
            nx, ny, nz = nx / nn, ny / nn, nz / nn
        N[0, k], N[1, k], N[2, k] = sgn * nx, sgn * ny, sgn * nz


@kernel
def surface_aux(f, xn, yn, S, aux):
    """The auxiliary buffers' values at face f, pixel (xn, yn): aux (4,) <- eye-space
    shading normal (the face normal for flat shading), z_eye."""
    faces, binv, fnormal, p_eye, n_eye, params = S[0], S[1], S[4], S[5], S[6], S[15]
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    b0, b1, b2 = barycentric(binv, f, xn, yn)
    if int(params[P_SHADE]) == SHADE_FLAT:
        aux[0], aux[1], aux[2] = fnormal[f, 0], fnormal[f, 1], fnormal[f, 2]
    else:
        aux[0], aux[1], aux[2] = _shading_normal(b0, b1, b2, i0, i1, i2, n_eye)
    aux[3] = b0 * p_eye[i0, 2] + b1 * p_eye[i1, 2] + b2 * p_eye[i2, 2]


@kernel
def span_scratch(width):
    """Per-thread scratch for ``shade_span`` over spans of at most ``width`` fragments."""
    return (np.empty((width, 4)),              # 0 out: the shaded RGBA
            np.empty(MATERIAL_SIZE),           # 1 a material row
            np.empty(6),                       # 2 lit: primary + secondary of one fragment
            np.empty(4),                       # 3 texel
            np.empty(4),                       # 4 frag
            np.empty((3, width)),              # 5 barycentrics
            np.empty(width),                   # 6 z_eye
            np.empty(width, np.int64),         # 7 side (0 front, 1 back)
            np.empty((4, width)),              # 8 primary RGBA before texturing
            np.empty((3, width)),              # 9 secondary RGB
            np.empty((3, width)),              # 10 P: eye-space points (per-pixel lighting)
            np.empty((3, width)),              # 11 N: shading normals
            np.empty((width, MATERIAL_SIZE)),  # 12 per-fragment materials
            np.empty((3, width)),              # 13 lit primary
            np.empty((3, width)),              # 14 lit secondary
            np.empty((12, width)))             # 15 illuminate_span's work


@kernel
def shade_span(n, fids, xs, j, vp, scr, S):
    """Colours of n fragments of window row j: fragment k is face fids[k] at column xs[k].

    scr: ``span_scratch(width)`` with width >= n; the colours land in scr[0][:n] (RGBA
    after texture, colour sum and fog, in [0, 1]).
    S: the *shading inputs*, one tuple built once per draw by ``raster.pipeline.draw``:
    (faces, binv, fflags, fmat, fnormal, p_eye, n_eye, uv, vcolor, vcol, vsec, fcol, fsec,
    materials, lights, params, texels, levels, tinfo, tparams); fcol, fsec: per face, or
    per vertex with params[P_FLAT_VERTEX].

    Fragments are shaded in spans (a row of the visibility buffer, or a triangle's
    fragments in one row) rather than one call per pixel: the arrays are bound once per
    span, where a per-pixel call costs more in reference counting than the shading, and
    per-pixel lighting runs light by light over the whole span (``illuminate_span``), in
    loops the compiler vectorises.
    """
    (faces, binv, fflags, fmat, fnormal, p_eye, n_eye, uv, vcolor, vcol, vsec, fcol, fsec,
     materials, lights, params, texels, levels, tinfo, tparams) = S
    (out, mat_scratch, lit, texel, frag, BARY, ZE, SIDE, FR, SC, P, N, MATS, PRIM, SEC,
     work) = scr
    dxn = 2.0 / vp[2]
    dyn = 2.0 / vp[3]
    yn = (j + 0.5 - vp[1]) * dyn - 1.0
    two_sided = params[P_TWO_SIDED] != 0.0
    shade = int(params[P_SHADE])
    flat_vertex = params[P_FLAT_VERTEX] != 0.0
    per_pixel = shade == SHADE_PHONG and params[P_LIGHTING] != 0.0
    separate = params[P_SEPARATE_SPECULAR] != 0.0
    n_lights = int(params[P_N_LIGHTS])
    local_viewer = params[P_LOCAL_VIEWER] != 0.0
    specular_model = int(params[P_SPECULAR])
    scene_ambient = params[P_AMBIENT:P_AMBIENT + 3]
    fog_mode = int(params[P_FOG_MODE])
    fog_start, fog_end, fog_density = params[P_FOG_START], params[P_FOG_END], params[P_FOG_DENSITY]

    # pass 1: interpolation; the geometry for Phong, the colour for flat / Gouraud
    uniform_shininess = True
    one_material = True          # every fragment so far has MATS[0]'s material
    if per_pixel:
        # run by run of fragments of one face: the face's data is read once per run and
        # the loop over the run's fragments has no gathers, so the compiler vectorises it
        # (a full-screen quad is one run per row, a small triangle a few pixels)
        k = 0
        m0, side0 = 0, 0
        while k < n:
            f = fids[k]
            k1 = k + 1
            while k1 < n and fids[k1] == f:
                k1 += 1
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            front = (fflags[f] & FACE_FRONT) != 0
            side = 0 if (front or not two_sided) else 1
            sgn = 1.0 if side == 0 else -1.0     # two-sided: the back is lit with -N
            m = fmat[f]
            cm = fflags[f] >> 8                  # the face's colour-material code
            _interpolate_run(k, k1, xs, vp, dxn, yn, binv[f], p_eye[i0], p_eye[i1], p_eye[i2],
                             n_eye[i0], n_eye[i1], n_eye[i2], sgn, BARY, ZE, P, N)
            for q in range(k, k1):
                SIDE[q] = side
            if k == 0:
                m0, side0 = m, side
                for c in range(MATERIAL_SIZE):
                    MATS[0, c] = materials[m, side, c]
            if one_material and (cm != 0 or m != m0 or side != side0):
                one_material = False     # rows 1..k-1 were MATS[0]'s: fill them in
                for q in range(1, k):
                    for c in range(MATERIAL_SIZE):
                        MATS[q, c] = MATS[0, c]
            if not one_material:
                for q in range(max(k, 1), k1):
                    for c in range(MATERIAL_SIZE):
                        MATS[q, c] = materials[m, side, c]
                if materials[m, side, M_SHININESS] != MATS[0, M_SHININESS]:
                    uniform_shininess = False
            if cm != 0:
                for q in range(k, k1):
                    b0, b1, b2 = BARY[0, q], BARY[1, q], BARY[2, q]
                    apply_color_material(MATS[q], cm, side,
                                         b0 * vcolor[i0, 0] + b1 * vcolor[i1, 0] + b2 * vcolor[i2, 0],
                                         b0 * vcolor[i0, 1] + b1 * vcolor[i1, 1] + b2 * vcolor[i2, 1],
                                         b0 * vcolor[i0, 2] + b1 * vcolor[i1, 2] + b2 * vcolor[i2, 2],
                                         b0 * vcolor[i0, 3] + b1 * vcolor[i1, 3] + b2 * vcolor[i2, 3])
            k = k1
    for k in range(n if not per_pixel else 0):
        f = fids[k]
        xn = (xs[k] + 0.5 - vp[0]) * dxn - 1.0
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        b0, b1, b2 = barycentric(binv, f, xn, yn)
        BARY[0, k], BARY[1, k], BARY[2, k] = b0, b1, b2
        front = (fflags[f] & FACE_FRONT) != 0
        side = 0 if (front or not two_sided) else 1
        SIDE[k] = side
        ZE[k] = b0 * p_eye[i0, 2] + b1 * p_eye[i1, 2] + b2 * p_eye[i2, 2]
        if shade == SHADE_FLAT:
            src = i2 if flat_vertex else f
            for c in range(4):
                FR[c, k] = fcol[src, side, c]
            for c in range(3):
                SC[c, k] = fsec[src, side, c]
        else:
            # v0 + b1 (v1 - v0) + b2 (v2 - v0): equal to the weighted sum, and exact for a
            # constant colour (an alpha test of GL_EQUAL must pass a constant alpha)
            for c in range(4):
                a = vcol[i0, side, c]
                FR[c, k] = a + b1 * (vcol[i1, side, c] - a) + b2 * (vcol[i2, side, c] - a)
            for c in range(3):
                a = vsec[i0, side, c]
                SC[c, k] = a + b1 * (vsec[i1, side, c] - a) + b2 * (vsec[i2, side, c] - a)

    # pass 2 (Phong): the lighting equation at every fragment of the span
    if per_pixel:
        if uniform_shininess:
            illuminate_span(n, P, N, MATS, one_material, lights, n_lights, scene_ambient,
                            local_viewer, specular_model, PRIM, SEC, work)
        else:
            for k in range(n):
                illuminate(P[0, k], P[1, k], P[2, k], N[0, k], N[1, k], N[2, k], MATS[k],
                           lights, n_lights, scene_ambient, local_viewer, specular_model, lit)
                for c in range(3):
                    PRIM[c, k] = lit[c]
                    SEC[c, k] = lit[3 + c]
        for k in range(n):
            for c in range(3):
                if separate:
                    FR[c, k] = min(max(PRIM[c, k], 0.0), 1.0)
                    SC[c, k] = min(max(SEC[c, k], 0.0), 1.0)
                else:
                    FR[c, k] = min(max(PRIM[c, k] + SEC[c, k], 0.0), 1.0)
                    SC[c, k] = 0.0
            FR[3, k] = min(max(MATS[0 if one_material else k, M_ALPHA], 0.0), 1.0)

    # pass 3: texturing, the colour sum, fog
    textured = False
    for t in range(tinfo.shape[0]):
        textured = textured or tinfo[t, INFO_NLEVELS] > 0
    if not textured:
        # no texture in the draw: the colour sum and fog as loops over the span
        for c in range(3):
            for k in range(n):
                FR[c, k] = min(FR[c, k] + SC[c, k], 1.0)
        if fog_mode != 0:
            for k in range(n):
                g = fog_factor(fog_mode, abs(ZE[k]), fog_start, fog_end, fog_density)
                for c in range(3):
                    FR[c, k] = g * FR[c, k] + (1.0 - g) * params[P_FOG_COLOR + c]
        for k in range(n):
            for c in range(4):
                out[k, c] = FR[c, k]
        return
    for k in range(n):
        f = fids[k]
        side = SIDE[k]
        for c in range(4):
            frag[c] = FR[c, k]
        tex = int(materials[fmat[f], side, M_TEXTURE])
        if tex >= 0:
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            b0, b1, b2 = BARY[0, k], BARY[1, k], BARY[2, k]
            xn = (xs[k] + 0.5 - vp[0]) * dxn - 1.0
            s = b0 * uv[i0, 0] + b1 * uv[i1, 0] + b2 * uv[i2, 0]
            t = b0 * uv[i0, 1] + b1 * uv[i1, 1] + b2 * uv[i2, 1]
            # derivatives as a GPU takes them: differences across the pixel's 2x2 quad
            # (columns and rows aligned to even window coordinates), evaluated from the
            # face's rational function, so one level of detail serves the whole quad
            qx = (xs[k] & ~1) + 0.5
            qy = (j & ~1) + 0.5
            xq = (qx - vp[0]) * dxn - 1.0
            yq = (qy - vp[1]) * dyn - 1.0
            c0, c1, c2 = barycentric(binv, f, xq, yq)
            s0 = c0 * uv[i0, 0] + c1 * uv[i1, 0] + c2 * uv[i2, 0]
            t0 = c0 * uv[i0, 1] + c1 * uv[i1, 1] + c2 * uv[i2, 1]
            c0, c1, c2 = barycentric(binv, f, xq + dxn, yq)
            sx = c0 * uv[i0, 0] + c1 * uv[i1, 0] + c2 * uv[i2, 0]
            tx = c0 * uv[i0, 1] + c1 * uv[i1, 1] + c2 * uv[i2, 1]
            c0, c1, c2 = barycentric(binv, f, xq, yq + dyn)
            sy = c0 * uv[i0, 0] + c1 * uv[i1, 0] + c2 * uv[i2, 0]
            ty = c0 * uv[i0, 1] + c1 * uv[i1, 1] + c2 * uv[i2, 1]
            sample_texture(texels, levels, tinfo, tparams, tex, s, t, sx - s0, tx - t0, sy - s0,
                           ty - t0, texel)
            apply_env(tinfo[tex, 5], tinfo[tex, 6], frag, texel, tparams[tex, 4:8], frag)
        # colour sum: the secondary (separate specular) colour is added after texturing
        for c in range(3):
            frag[c] = min(frag[c] + SC[c, k], 1.0)
        if fog_mode != 0:
            g = fog_factor(fog_mode, abs(ZE[k]), fog_start, fog_end, fog_density)
            for c in range(3):
                frag[c] = g * frag[c] + (1.0 - g) * params[P_FOG_COLOR + c]
        for c in range(4):
            out[k, c] = frag[c]
