"""Where the illumination model is evaluated for the flat and Gouraud shading models:
once per vertex (Gouraud) or once per polygon (flat), before rasterization.

Results are clamped to [0, 1] per vertex, as OpenGL clamps vertex colours, and then
interpolated (Gouraud) or copied (flat).  Without separate specular the specular term is
folded into the primary colour here; with it, it travels as the secondary colour and is
added after texturing.  Index 0 of the side axis holds the front colour, 1 the back
colour (computed only for two-sided lighting: the back material and -N).
"""
import math

import numpy as np

from ..core.jit import inline_kernel, parallel_kernel, prange, spread
from ..lighting.equation import illuminate
from ..lighting.material import M_ALPHA, M_DIFFUSE, MATERIAL_SIZE, apply_color_material
from .fragment import P_AMBIENT, P_LIGHTING, P_LOCAL_VIEWER, P_N_LIGHTS, P_SEPARATE_SPECULAR, \
    P_SPECULAR, P_TWO_SIDED


@inline_kernel
def _light_point(px, py, pz, nx, ny, nz, m, side, cm, cr, cg, cb, ca,
                 materials, lights, params, mat, lit, col, sec):
    """Lit, clamped primary (col, 4) and secondary (sec, 3) colour at one point.

    cm: colour-material code (``material.CM_*``) saying what (cr, cg, cb, ca) replaces.
    Unlit: the vertex colour if there is one, else the material's diffuse colour.
    """
    if params[P_LIGHTING] == 0.0:
        if cm != 0:
            col[0], col[1], col[2], col[3] = cr, cg, cb, ca
        else:
            for c in range(3):
                col[c] = materials[m, side, M_DIFFUSE + c]
            col[3] = materials[m, side, M_ALPHA]
        for c in range(4):
            col[c] = min(max(col[c], 0.0), 1.0)
        for c in range(3):
            sec[c] = 0.0
        return
    for c in range(MATERIAL_SIZE):
        mat[c] = materials[m, side, c]
    apply_color_material(mat, cm, side, cr, cg, cb, ca)
    sgn = 1.0 if side == 0 else -1.0
    illuminate(px, py, pz, sgn * nx, sgn * ny, sgn * nz, mat, lights, int(params[P_N_LIGHTS]),
               params[P_AMBIENT:P_AMBIENT + 3], params[P_LOCAL_VIEWER] != 0.0,
               int(params[P_SPECULAR]), lit)
    separate = params[P_SEPARATE_SPECULAR] != 0.0
    for c in range(3):
        if separate:
            col[c] = min(max(lit[c], 0.0), 1.0)
            sec[c] = min(max(lit[3 + c], 0.0), 1.0)
        else:
            col[c] = min(max(lit[c] + lit[3 + c], 0.0), 1.0)
            sec[c] = 0.0
    col[3] = min(max(mat[M_ALPHA], 0.0), 1.0)


@inline_kernel
def front_to_back(vcol, vsec, v):
    """One-sided lighting: vertex v's back colours (side 1) are its front ones."""
    for c in range(4):
        vcol[v, 1, c] = vcol[v, 0, c]
    for c in range(3):
        vsec[v, 1, c] = vsec[v, 0, c]


@parallel_kernel
def light_vertices(p_eye, n_eye, vcolor, vcm, vmat, materials, lights, params,
                   vcol, vsec, need):
    """Gouraud: the lighting equation at every vertex.

    p_eye, n_eye: (V, 3) float64 (n as the caller wants it: unit for the scene API, as GL
    leaves it without GL_NORMALIZE); vcolor: (V, 4) vertex colours, applied as the
    colour-material code vcm (V,) int8 says; vmat: (V,) int32 material index;
    materials: (M, 2, MATERIAL_SIZE).
    vcol: (V, 2, 4) out, vsec: (V, 2, 3) out (side 1 = side 0 unless two-sided), written
    where need (V,) bool (empty: all): a vertex that no visible face uses is not lit.
    """
    V = p_eye.shape[0]
    every = need.shape[0] == 0
    sides = 2 if params[P_TWO_SIDED] != 0.0 else 1
    n_chunks = (V + 1023) // 1024
    for cc in prange(n_chunks):
        chunk = spread(cc, n_chunks)     # (the vertices needed lie in parts of the mesh)
        mat = np.empty(MATERIAL_SIZE)
        lit = np.empty(6)
        for v in range(chunk * 1024, min(V, chunk * 1024 + 1024)):
            if not every and not need[v]:
                continue
            for side in range(sides):
                _light_point(p_eye[v, 0], p_eye[v, 1], p_eye[v, 2],
                             n_eye[v, 0], n_eye[v, 1], n_eye[v, 2], vmat[v], side, vcm[v],
                             vcolor[v, 0], vcolor[v, 1], vcolor[v, 2], vcolor[v, 3],
                             materials, lights, params, mat, lit, vcol[v, side], vsec[v, side])
            if sides == 1:
                front_to_back(vcol, vsec, v)


@parallel_kernel
def light_faces(p_eye, faces, fnormal, vcolor, vcm, fmat, materials, lights, params,
                fcol, fsec, need):
    """Flat: the lighting equation once per face, at its centroid with its face normal.

    fnormal: (F, 3) unit eye-space face normals; fmat: (F,) int32.
    fcol: (F, 2, 4) out, fsec: (F, 2, 3) out, written where need (F,) bool (empty: all).
    Vertex colours are averaged.
    """
    F = faces.shape[0]
    every = need.shape[0] == 0
    sides = 2 if params[P_TWO_SIDED] != 0.0 else 1
    n_chunks = (F + 1023) // 1024
    third = 1.0 / 3.0
    for cc in prange(n_chunks):
        chunk = spread(cc, n_chunks)     # (the vertices needed lie in parts of the mesh)
        mat = np.empty(MATERIAL_SIZE)
        lit = np.empty(6)
        for f in range(chunk * 1024, min(F, chunk * 1024 + 1024)):
            if not every and not need[f]:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            px = (p_eye[i0, 0] + p_eye[i1, 0] + p_eye[i2, 0]) * third
            py = (p_eye[i0, 1] + p_eye[i1, 1] + p_eye[i2, 1]) * third
            pz = (p_eye[i0, 2] + p_eye[i1, 2] + p_eye[i2, 2]) * third
            hc = vcm[i0]
            cr = (vcolor[i0, 0] + vcolor[i1, 0] + vcolor[i2, 0]) * third
            cg = (vcolor[i0, 1] + vcolor[i1, 1] + vcolor[i2, 1]) * third
            cb = (vcolor[i0, 2] + vcolor[i1, 2] + vcolor[i2, 2]) * third
            ca = (vcolor[i0, 3] + vcolor[i1, 3] + vcolor[i2, 3]) * third
            for side in range(sides):
                _light_point(px, py, pz, fnormal[f, 0], fnormal[f, 1], fnormal[f, 2], fmat[f],
                             side, hc, cr, cg, cb, ca, materials, lights, params, mat, lit,
                             fcol[f, side], fsec[f, side])


@parallel_kernel
def transform_vertices(positions, normals, eye_from_object, normal_matrix, clip_from_eye,
                       p_eye, n_eye, clip, offset):
    """The vertex stage's transforms for one object, written at rows offset.. of the
    draw's arrays: p_eye = M p, n_eye = normalise(N n) (N the inverse transpose of M's
    upper 3x3; zero stays zero), clip = P p_eye.

    positions, normals: (V, 3) float64; eye_from_object, clip_from_eye: (4, 4);
    normal_matrix: (3, 3); p_eye, n_eye: (>= offset + V, 3) out; clip: (..., 4) out.
    """
    V = positions.shape[0]
    M, N, P = eye_from_object, normal_matrix, clip_from_eye
    for v in prange(V):
        x, y, z = positions[v, 0], positions[v, 1], positions[v, 2]
        ex = M[0, 0] * x + M[0, 1] * y + M[0, 2] * z + M[0, 3]
        ey = M[1, 0] * x + M[1, 1] * y + M[1, 2] * z + M[1, 3]
        ez = M[2, 0] * x + M[2, 1] * y + M[2, 2] * z + M[2, 3]
        o = offset + v
        p_eye[o, 0], p_eye[o, 1], p_eye[o, 2] = ex, ey, ez
        for r in range(4):
            clip[o, r] = P[r, 0] * ex + P[r, 1] * ey + P[r, 2] * ez + P[r, 3]
        a, b, c = normals[v, 0], normals[v, 1], normals[v, 2]
        nx = N[0, 0] * a + N[0, 1] * b + N[0, 2] * c
        ny = N[1, 0] * a + N[1, 1] * b + N[1, 2] * c
        nz = N[2, 0] * a + N[2, 1] * b + N[2, 2] * c
        ln = math.sqrt(nx * nx + ny * ny + nz * nz)
        inv = 1.0 / ln if ln > 0.0 else 0.0
        n_eye[o, 0], n_eye[o, 1], n_eye[o, 2] = nx * inv, ny * inv, nz * inv


@parallel_kernel
def transform_homogeneous(pos, nrm, tex, MV, Minv, P, T, normal_mode, rescale, run,
                          p_eye, n_eye, clip, uv):
    """The GL vertex stage's transforms, for homogeneous object-space positions:
    p4 = MV pos, p_eye = p4.xyz / p4.w (0 where w = 0), clip = P p4; n_eye = n^T Minv
    (Minv the inverse of MV's upper 3x3), then normalised (normal_mode 1: GL_NORMALIZE;
    zero stays zero) or divided by rescale (2: GL_RESCALE_NORMAL); texture coordinates
    (T tex).st / q (as they are where q = 0).

    The modelview may differ from run to run of the vertices (a batch of primitives
    drawn between glPushMatrix / glTranslate / ...): vertex v takes run[v]'s MV, Minv,
    normal_mode and rescale (run empty: run 0 for every vertex), the arithmetic a draw of
    its run alone would do.

    pos, tex: (N, 4); nrm: (N, 3); MV: (G, 4, 4); Minv: (G, 3, 3); normal_mode: (G,)
    int64; rescale: (G,); run: (N,) int32 or (0,); P, T: (4, 4); out: p_eye, n_eye
    (N, 3), clip (N, 4), uv (N, 2), float64.
    """
    runs = run.shape[0] > 0
    for v in prange(pos.shape[0]):
        g = run[v] if runs else 0
        x, y, z, w = pos[v, 0], pos[v, 1], pos[v, 2], pos[v, 3]
        ex = MV[g, 0, 0] * x + MV[g, 0, 1] * y + MV[g, 0, 2] * z + MV[g, 0, 3] * w
        ey = MV[g, 1, 0] * x + MV[g, 1, 1] * y + MV[g, 1, 2] * z + MV[g, 1, 3] * w
        ez = MV[g, 2, 0] * x + MV[g, 2, 1] * y + MV[g, 2, 2] * z + MV[g, 2, 3] * w
        ew = MV[g, 3, 0] * x + MV[g, 3, 1] * y + MV[g, 3, 2] * z + MV[g, 3, 3] * w
        if ew != 0.0:
            p_eye[v, 0], p_eye[v, 1], p_eye[v, 2] = ex / ew, ey / ew, ez / ew
        else:
            p_eye[v, 0], p_eye[v, 1], p_eye[v, 2] = 0.0, 0.0, 0.0
        for r in range(4):
            clip[v, r] = P[r, 0] * ex + P[r, 1] * ey + P[r, 2] * ez + P[r, 3] * ew
        a, b, c = nrm[v, 0], nrm[v, 1], nrm[v, 2]
        nx = a * Minv[g, 0, 0] + b * Minv[g, 1, 0] + c * Minv[g, 2, 0]
        ny = a * Minv[g, 0, 1] + b * Minv[g, 1, 1] + c * Minv[g, 2, 1]
        nz = a * Minv[g, 0, 2] + b * Minv[g, 1, 2] + c * Minv[g, 2, 2]
        mode = normal_mode[g]
        if mode == 1:
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
            else:
                nx, ny, nz = 0.0, 0.0, 0.0
        elif mode == 2:
            k = rescale[g]
            nx, ny, nz = nx / k, ny / k, nz / k
        n_eye[v, 0], n_eye[v, 1], n_eye[v, 2] = nx, ny, nz
        s0, t0, r0, q0 = tex[v, 0], tex[v, 1], tex[v, 2], tex[v, 3]
        ts = T[0, 0] * s0 + T[0, 1] * t0 + T[0, 2] * r0 + T[0, 3] * q0
        tt = T[1, 0] * s0 + T[1, 1] * t0 + T[1, 2] * r0 + T[1, 3] * q0
        tq = T[3, 0] * s0 + T[3, 1] * t0 + T[3, 2] * r0 + T[3, 3] * q0
        if tq != 0.0:
            ts, tt = ts / tq, tt / tq
        uv[v, 0], uv[v, 1] = ts, tt
