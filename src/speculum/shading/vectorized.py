"""The lighting passes written to vectorise: the fast path of
``raster.passes.resolve_visibility`` for the common per-pixel (Phong) draw, and of
``shading.vertex.light_vertices`` for lit vertices (Gouraud, GL's flat shading): one
light loop, over the fragments of a span or over a block of vertices.

The reference (``shading.fragment.shade_span`` + ``lighting.equation.illuminate_span``)
evaluates the same equation light by light over spans of fragments, but its loops read
and write a dozen separate scratch arrays, which the compiler cannot prove apart, so
they stay scalar.  Here every per-fragment quantity lives in *one* flat float32 scratch
array, row r of the span at offset r * SPAN: the accesses of a loop differ by constant
distances, which the compiler proves independent, and the loops vectorise.

The pass, per row of the visibility buffer:

1. fragments are gathered into a span (up to SPAN of them, of one material and side)
   and interpolated, perspective-correct, the eye-space point P and the normal N: a
   run of LONG_RUN pixels of one face or more in its own loop, which vectorises (each
   attribute a line in the column over the perspective divisor, in float32, set up
   from M^-1 in float64), the fragments of shorter runs together in one loop over the
   span at its flush (barycentrics from M^-1 in float64, as the reference does); N is
   renormalised and the view vector V formed in float32, and stored;
2. the lighting equation runs light by light over the span, in float32 (OpenGL's
   precision): direction L and attenuation F per light kind, the spot cone, then
   Lambert and the specular term (Phong's R.V or Blinn's N.H) raised to the integer
   shininess by squaring (branch-free: one select per bit), accumulated into primary and
   secondary planes;
3. the colour sum, clamping and alpha, interleaved into the RGBA buffer.

The light loop is a run-time loop: each light's loop over the span is what vectorises,
so no code is generated per light configuration (an unrolled kernel for 8 lights took
70 s to compile and ran no faster).  Powers are cut to zero below 1e-30 before they
are formed, so the squarings never reach float32 denormals (which cost microcode
assists on x86).  ``eligible`` says which draws this pass covers; the others take the
reference path.  Tests compare the two on every light kind.
"""
import math

import numpy as np

from ..core.color import rgba8_word
from ..core.jit import inline_kernel, kernel, parallel_kernel, prange, spread, band_rows
from ..core.runs import fill_run, run_end
from ..lighting.lights import (L_AMBIENT, L_ATTEN, L_COS_CUTOFF, L_DIFFUSE, L_EXPONENT,
                               L_POSITION, L_SPECULAR, L_SPOT_DIR)
from ..lighting.material import (M_ALPHA, M_AMBIENT, M_DIFFUSE, M_EMISSION, M_SHININESS,
                                 M_SPECULAR)
from ..lighting.models import SPECULAR_BLINN
from .fragment import (FACE_FRONT, P_AMBIENT, P_FOG_MODE, P_LIGHTING, P_LOCAL_VIEWER,
                       P_N_LIGHTS, P_SEPARATE_SPECULAR, P_SHADE, P_SPECULAR, P_TWO_SIDED,
                       SHADE_PHONG)
from .vertex import front_to_back

SPAN = 256              # fragments per span: the scratch (19 rows, 19.5 KB) stays in L1
# (128: the full-screen quad's per-pixel pass took 1.1x as long, the set-up of a span's
# loops spread over half the fragments; 512: 0.98x, and 39 KB, over Zen 3's 32 KB L1)
LONG_RUN = 16           # runs of a face this long are interpolated in their own loop
MAX_EXPONENT = 128      # GL's range of GL_SHININESS and GL_SPOT_EXPONENT (8 bits)
POWER_FLOOR = 1e-30     # powers below this are 0 (far from float32's denormals, 1e-38)

# rows of the span scratch
R_PX, R_PY, R_PZ, R_NX, R_NY, R_NZ, R_VX, R_VY, R_VZ = 0, 1, 2, 3, 4, 5, 6, 7, 8
R_PR, R_PG, R_PB, R_SR, R_SG, R_SB = 9, 10, 11, 12, 13, 14       # primary, secondary
R_LX, R_LY, R_LZ, R_F = 15, 16, 17, 18                           # one light's L and F
N_ROWS = 19

# light table (per draw, float32 rows)
T_POSITIONAL = 0        # 1: point / spot (P - p, attenuated), 0: directional
T_X = 1                 # 3: position (w divided out), or the unit direction to the light
T_ATTEN = 4             # 3: kc, kl, kq
T_SPOT = 7              # 1: 1 if a spot (cut-off != 180)
T_SPOT_DIR = 8          # 3
T_COS_CUTOFF = 11
T_SPOT_EXP = 12         # integer exponent
T_SPOT_FLOOR = 13       # cos below which cos^e < POWER_FLOOR
T_SIZE = 14

# material table (per draw, per material and side, float32 rows)
U_BASE = 0              # 3: emission + ambient * scene ambient
U_ALPHA = 3
U_SHININESS = 4         # integer exponent
U_FLOOR = 5             # base below which base^shininess < POWER_FLOOR
U_SIZE = 6
# products (per material, side and light): ka Ia, kd Id, ks Is (3 each)
X_AMB, X_DIF, X_SPE, X_SIZE = 0, 3, 6, 9


def _int_exponent(e):
    """e as an int when it is an integer in [0, MAX_EXPONENT], else None."""
    if not math.isfinite(e) or e != int(e) or not 0 <= e <= MAX_EXPONENT:
        return None
    return int(e)


def _floor(e):
    """The base below which base ** e < POWER_FLOOR (0 for e = 0: x^0 = 1)."""
    return 0.0 if e == 0 else POWER_FLOOR ** (1.0 / e)


def eligible(params, n_textures, color_material):
    """Whether the draw is per-pixel lighting this pass covers (no texture, no fog, no
    colour material); exponents are checked by ``tables``."""
    return (int(params[P_SHADE]) == SHADE_PHONG and params[P_LIGHTING] != 0.0
            and n_textures == 0 and params[P_FOG_MODE] == 0.0 and not color_material)


_TABLES = {}            # (params, lights, materials) bytes -> tables: a frame's draws repeat
_TABLES_KEPT = 16


def tables(params, lights, materials):
    """The per-draw tables of the pass, or None where an exponent is not an integer in
    [0, 128] (the reference path then evaluates the power).

    params: (P_SIZE,); lights: (L, LIGHT_SIZE) eye-space rows; materials: (M, 2,
    MATERIAL_SIZE).  -> (light table (L, T_SIZE), material table (M, 2, U_SIZE),
    products (M, 2, L, X_SIZE)), float32, the products formed in float64 first.
    The same inputs give the same (shared, only read) arrays: an animation's frames and
    a GL program's draws repeat them, and forming them costs tens of microseconds.
    """
    key = (params.tobytes(), lights.shape, lights.tobytes(), materials.shape, materials.tobytes())
    if key in _TABLES:
        return _TABLES[key]
    out = _tables(params, lights, materials)
    if len(_TABLES) >= _TABLES_KEPT:
        _TABLES.pop(next(iter(_TABLES)))
    _TABLES[key] = out
    return out


def _tables(params, lights, materials):
    n = int(params[P_N_LIGHTS])
    lights = lights[:n]
    lt = np.zeros((n, T_SIZE))
    for li, light in enumerate(lights):
        w = light[L_POSITION + 3]
        if w != 0.0:
            lt[li, T_POSITIONAL] = 1.0
            lt[li, T_X:T_X + 3] = light[L_POSITION:L_POSITION + 3] / w
        else:
            lt[li, T_X:T_X + 3] = light[L_POSITION:L_POSITION + 3]
        lt[li, T_ATTEN:T_ATTEN + 3] = light[L_ATTEN:L_ATTEN + 3]
        if light[L_COS_CUTOFF] > -1.5:
            e = _int_exponent(light[L_EXPONENT])
            if e is None:
                return None
            lt[li, T_SPOT] = 1.0
            lt[li, T_SPOT_DIR:T_SPOT_DIR + 3] = light[L_SPOT_DIR:L_SPOT_DIR + 3]
            lt[li, T_COS_CUTOFF] = light[L_COS_CUTOFF]
            lt[li, T_SPOT_EXP] = e
            lt[li, T_SPOT_FLOOR] = _floor(e)
    M = materials.shape[0]
    mt = np.zeros((M, 2, U_SIZE))
    for m in range(M):
        for side in range(2):
            row = materials[m, side]
            e = _int_exponent(row[M_SHININESS])
            if e is None:
                return None
            mt[m, side, U_BASE:U_BASE + 3] = (row[M_EMISSION:M_EMISSION + 3]
                                              + row[M_AMBIENT:M_AMBIENT + 3] * params[P_AMBIENT:P_AMBIENT + 3])
            mt[m, side, U_ALPHA] = min(max(row[M_ALPHA], 0.0), 1.0)
            mt[m, side, U_SHININESS] = e
            mt[m, side, U_FLOOR] = _floor(e)
    prod = np.zeros((M, 2, n, X_SIZE))
    prod[..., X_AMB:X_AMB + 3] = materials[:, :, None, M_AMBIENT:M_AMBIENT + 3] * lights[None, None, :, L_AMBIENT:L_AMBIENT + 3]
    prod[..., X_DIF:X_DIF + 3] = materials[:, :, None, M_DIFFUSE:M_DIFFUSE + 3] * lights[None, None, :, L_DIFFUSE:L_DIFFUSE + 3]
    prod[..., X_SPE:X_SPE + 3] = materials[:, :, None, M_SPECULAR:M_SPECULAR + 3] * lights[None, None, :, L_SPECULAR:L_SPECULAR + 3]
    return lt.astype(np.float32), mt.astype(np.float32), prod.astype(np.float32)


@inline_kernel
def _start_fragment(sc, k, px, py, pz, nx, ny, nz, local_viewer):
    """Slot k of the span: point P, normal N and the view vector V (towards the eye, or
    (0, 0, 1) for a viewer at infinity).  (The primary and secondary accumulators are
    started by the first light, ``_light_span``.)"""
    if local_viewer:
        vn = math.sqrt(px * px + py * py + pz * pz)
        iv = np.float32(-1.0) / vn if vn > np.float32(0.0) else np.float32(0.0)
        vx, vy, vz = px * iv, py * iv, pz * iv
    else:
        vx, vy, vz = 0.0, 0.0, 1.0
    sc[R_PX * SPAN + k] = px
    sc[R_PY * SPAN + k] = py
    sc[R_PZ * SPAN + k] = pz
    sc[R_NX * SPAN + k] = nx
    sc[R_NY * SPAN + k] = ny
    sc[R_NZ * SPAN + k] = nz
    sc[R_VX * SPAN + k] = vx
    sc[R_VY * SPAN + k] = vy
    sc[R_VZ * SPAN + k] = vz


@kernel
def _interpolate_run(sc, n0, cnt, x0, yn, vp0, dxn, binv, f, faces, p_eye, n_eye, sgn,
                     local_viewer):
    """Span slots n0..n0+cnt-1 <- the fragments at columns x0..x0+cnt-1 of face f: P, N
    (renormalised, times sgn) and V.

    Along a row the unnormalised barycentrics are linear in the column offset k,
    b_i = g_i k + h_i, and so is each attribute's numerator sum_i b_i a_i = G k + H: the
    run's slopes and intercepts are formed once, in float64 from M^-1 (whose entries
    are large for small faces, where float32 would cancel), scaled so that
    s = sum_i b_i is 1 at the run's first pixel, and rounded to float32; a fragment then
    costs one multiply-add per attribute and the perspective division by s, in float32,
    eight lanes to a vector (OpenGL interpolates in float32 too).  Measured on one
    thread, AVX2, a run of 128: 4.3-5.0 ns a fragment with the three barycentrics and a
    weighted sum of three vertices per attribute in float64, 2.7 with these lines in
    float64, 1.55 in float32; against the float64 reference (``shade_span``) the
    largest difference on the tests' scenes and a wall seen at a grazing angle (depth
    changing along the row) is unchanged (``tests/test_vectorized.py``)."""
    f4 = np.float32
    xa = (np.float64(x0) + 0.5 - vp0) * dxn - 1.0       # the run's first column, in NDC
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    g0, g1, g2 = binv[f, 0] * dxn, binv[f, 3] * dxn, binv[f, 6] * dxn
    h0 = binv[f, 0] * xa + binv[f, 1] * yn + binv[f, 2]
    h1 = binv[f, 3] * xa + binv[f, 4] * yn + binv[f, 5]
    h2 = binv[f, 6] * xa + binv[f, 7] * yn + binv[f, 8]
    hs = h0 + h1 + h2
    r = 1.0 / hs if hs != 0.0 else 1.0
    g0, g1, g2, h0, h1, h2 = g0 * r, g1 * r, g2 * r, h0 * r, h1 * r, h2 * r
    gs, hs = f4(g0 + g1 + g2), f4(h0 + h1 + h2)
    gpx, hpx = _attribute_line(g0, g1, g2, h0, h1, h2, p_eye[i0, 0], p_eye[i1, 0], p_eye[i2, 0])
    gpy, hpy = _attribute_line(g0, g1, g2, h0, h1, h2, p_eye[i0, 1], p_eye[i1, 1], p_eye[i2, 1])
    gpz, hpz = _attribute_line(g0, g1, g2, h0, h1, h2, p_eye[i0, 2], p_eye[i1, 2], p_eye[i2, 2])
    gnx, hnx = _attribute_line(g0, g1, g2, h0, h1, h2, n_eye[i0, 0], n_eye[i1, 0], n_eye[i2, 0])
    gny, hny = _attribute_line(g0, g1, g2, h0, h1, h2, n_eye[i0, 1], n_eye[i1, 1], n_eye[i2, 1])
    gnz, hnz = _attribute_line(g0, g1, g2, h0, h1, h2, n_eye[i0, 2], n_eye[i1, 2], n_eye[i2, 2])
    sgn32 = f4(sgn)
    zero = f4(0.0)
    one = f4(1.0)
    sc = sc[n0:]        # slot k of the view: indices provably >= 0, the loop vectorises
    for k in range(cnt):
        kf = f4(np.int32(k))        # (through int32: AVX2 has no int64 vector conversion)
        s = gs * kf + hs
        inv = one / s if s != zero else one
        nx = (gnx * kf + hnx) * inv
        ny = (gny * kf + hny) * inv
        nz = (gnz * kf + hnz) * inv
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        q = sgn32 / nn if nn > zero else sgn32
        _start_fragment(sc, k, (gpx * kf + hpx) * inv, (gpy * kf + hpy) * inv,
                        (gpz * kf + hpz) * inv, nx * q, ny * q, nz * q, local_viewer)


@inline_kernel
def _attribute_line(g0, g1, g2, h0, h1, h2, a0, a1, a2):
    """The slope and intercept in k of sum_i b_i a_i, for barycentrics b_i = g_i k + h_i
    and vertex values a_i (float64), rounded to float32."""
    return (np.float32(g0 * a0 + g1 * a1 + g2 * a2), np.float32(h0 * a0 + h1 * a1 + h2 * a2))


@kernel
def _interpolate_short(sc, n, fs, xs, yn, vp0, dxn, binv, faces, p_eye, n_eye, sgn,
                       local_viewer):
    """``_interpolate_run`` for the fragments of short runs, in one loop over the span:
    slot k < n <- the fragment at column xs[k] of face fs[k] (none where fs[k] < 0: its
    run's own loop has interpolated it).  On a dense mesh runs are short (2.3 pixels on
    the bunny at 1080p) and a loop per run costs more in its set-up than in its
    arithmetic; this loop does not vectorise (its loads are gathers), the loop of a long
    run does, so each kind of run takes its own."""
    sgn32 = np.float32(sgn)
    for k in range(n):
        f = fs[k]
        if f < 0:
            continue
        xn = (xs[k] + 0.5 - vp0) * dxn - 1.0
        b0 = binv[f, 0] * xn + binv[f, 1] * yn + binv[f, 2]
        b1 = binv[f, 3] * xn + binv[f, 4] * yn + binv[f, 5]
        b2 = binv[f, 6] * xn + binv[f, 7] * yn + binv[f, 8]
        s = b0 + b1 + b2
        inv = 1.0 / s if s != 0.0 else 1.0
        b0, b1, b2 = b0 * inv, b1 * inv, b2 * inv
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        px = b0 * p_eye[i0, 0] + b1 * p_eye[i1, 0] + b2 * p_eye[i2, 0]
        py = b0 * p_eye[i0, 1] + b1 * p_eye[i1, 1] + b2 * p_eye[i2, 1]
        pz = b0 * p_eye[i0, 2] + b1 * p_eye[i1, 2] + b2 * p_eye[i2, 2]
        # P and N interpolated in float64, then in float32 (the lighting's precision):
        # the renormalisation and the view vector's square roots and divisions run at
        # twice the lanes (measured: 10 % of an 8-light full-screen frame)
        nx = np.float32(b0 * n_eye[i0, 0] + b1 * n_eye[i1, 0] + b2 * n_eye[i2, 0])
        ny = np.float32(b0 * n_eye[i0, 1] + b1 * n_eye[i1, 1] + b2 * n_eye[i2, 1])
        nz = np.float32(b0 * n_eye[i0, 2] + b1 * n_eye[i1, 2] + b2 * n_eye[i2, 2])
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        q = sgn32 / nn if nn > np.float32(0.0) else sgn32
        _start_fragment(sc, k, np.float32(px), np.float32(py), np.float32(pz), nx * q, ny * q,
                        nz * q, local_viewer)


@kernel
def _power(b, e, floor):
    """b ** e for an integer exponent 0 <= e <= 128 by squaring, branch-free (a select per
    bit, and no squaring past the top bit); b < floor gives 0 (no denormals)."""
    one = np.float32(1.0)
    b = b if b >= floor else np.float32(0.0)
    r = one
    for bit in range(8):
        r = r * b if (e >> bit) & 1 else r
        b = b * b if (e >> (bit + 1)) != 0 else b
    return r


@kernel
def _light_span(sc, n, lt, prod, m, side, shin, floor, blinn, e0, e1, e2):
    """The primary and secondary colour of the n fragments of the span (one material
    row m, side): (e0, e1, e2) (emission + ambient * scene ambient) and 0, plus every
    light's contribution: ``illuminate_span`` in float32.  The first light's loop writes
    the rows (the sum started from e and 0), the others' add to them: starting the rows
    apart stored six values a fragment and loaded them again."""
    zero = np.float32(0.0)
    one = np.float32(1.0)
    if lt.shape[0] == 0:
        for k in range(n):
            sc[R_PR * SPAN + k] = e0
            sc[R_PG * SPAN + k] = e1
            sc[R_PB * SPAN + k] = e2
            sc[R_SR * SPAN + k] = zero
            sc[R_SG * SPAN + k] = zero
            sc[R_SB * SPAN + k] = zero
    for li in range(lt.shape[0]):
        lx0, ly0, lz0 = lt[li, T_X], lt[li, T_X + 1], lt[li, T_X + 2]
        # direction to the light L and distance attenuation F
        if lt[li, T_POSITIONAL] != 0.0:
            kc, kl, kq = lt[li, T_ATTEN], lt[li, T_ATTEN + 1], lt[li, T_ATTEN + 2]
            for k in range(n):
                lx = lx0 - sc[R_PX * SPAN + k]
                ly = ly0 - sc[R_PY * SPAN + k]
                lz = lz0 - sc[R_PZ * SPAN + k]
                d = math.sqrt(lx * lx + ly * ly + lz * lz)
                inv = one / d if d > zero else zero
                sc[R_LX * SPAN + k] = lx * inv
                sc[R_LY * SPAN + k] = ly * inv
                sc[R_LZ * SPAN + k] = lz * inv
                sc[R_F * SPAN + k] = one / (kc + kl * d + kq * d * d)
        else:
            for k in range(n):
                sc[R_LX * SPAN + k] = lx0
                sc[R_LY * SPAN + k] = ly0
                sc[R_LZ * SPAN + k] = lz0
                sc[R_F * SPAN + k] = one
        if lt[li, T_SPOT] != 0.0:
            # inside the cone cos^e (0 outside, the ambient part too)
            sdx, sdy, sdz = lt[li, T_SPOT_DIR], lt[li, T_SPOT_DIR + 1], lt[li, T_SPOT_DIR + 2]
            cut = lt[li, T_COS_CUTOFF]
            e = int(lt[li, T_SPOT_EXP])
            sfloor = lt[li, T_SPOT_FLOOR]
            for k in range(n):
                c = -(sc[R_LX * SPAN + k] * sdx + sc[R_LY * SPAN + k] * sdy
                      + sc[R_LZ * SPAN + k] * sdz)
                inside = c >= cut
                s = _power(c if (inside and c > zero) else zero, e, sfloor)
                sc[R_F * SPAN + k] *= (s if inside else zero)
        ar, ag, ab = prod[m, side, li, X_AMB], prod[m, side, li, X_AMB + 1], prod[m, side, li, X_AMB + 2]
        dr, dg, db = prod[m, side, li, X_DIF], prod[m, side, li, X_DIF + 1], prod[m, side, li, X_DIF + 2]
        sr, sg, sb = prod[m, side, li, X_SPE], prod[m, side, li, X_SPE + 1], prod[m, side, li, X_SPE + 2]
        if li == 0:
            for k in range(n):
                F = sc[R_F * SPAN + k]
                ndl = _n_dot_l(sc, k)
                dif = max(ndl, zero)
                spec = _specular_at(sc, k, ndl, shin, floor, blinn)
                sc[R_PR * SPAN + k] = e0 + F * (ar + dr * dif)
                sc[R_PG * SPAN + k] = e1 + F * (ag + dg * dif)
                sc[R_PB * SPAN + k] = e2 + F * (ab + db * dif)
                sc[R_SR * SPAN + k] = F * sr * spec
                sc[R_SG * SPAN + k] = F * sg * spec
                sc[R_SB * SPAN + k] = F * sb * spec
        else:
            for k in range(n):
                F = sc[R_F * SPAN + k]
                ndl = _n_dot_l(sc, k)
                dif = max(ndl, zero)
                spec = _specular_at(sc, k, ndl, shin, floor, blinn)
                sc[R_PR * SPAN + k] += F * (ar + dr * dif)
                sc[R_PG * SPAN + k] += F * (ag + dg * dif)
                sc[R_PB * SPAN + k] += F * (ab + db * dif)
                sc[R_SR * SPAN + k] += F * sr * spec
                sc[R_SG * SPAN + k] += F * sg * spec
                sc[R_SB * SPAN + k] += F * sb * spec


# (helpers of one value each: one returning N.L, the diffuse and the specular term
# together kept the light loop from vectorising, measured)
@inline_kernel
def _n_dot_l(sc, k):
    """N.L at slot k of the span."""
    return (sc[R_NX * SPAN + k] * sc[R_LX * SPAN + k] + sc[R_NY * SPAN + k] * sc[R_LY * SPAN + k]
            + sc[R_NZ * SPAN + k] * sc[R_LZ * SPAN + k])


@inline_kernel
def _specular_at(sc, k, ndl, shin, floor, blinn):
    """The specular factor at slot k: Blinn's (N.H)^n (H the normalised L + V, 0 where
    L + V = 0) or Phong's (R.V)^n (R = 2 (N.L) N - L), 0 where N.L <= 0."""
    zero = np.float32(0.0)
    two = np.float32(2.0)
    lx, ly, lz = sc[R_LX * SPAN + k], sc[R_LY * SPAN + k], sc[R_LZ * SPAN + k]
    nx, ny, nz = sc[R_NX * SPAN + k], sc[R_NY * SPAN + k], sc[R_NZ * SPAN + k]
    vx, vy, vz = sc[R_VX * SPAN + k], sc[R_VY * SPAN + k], sc[R_VZ * SPAN + k]
    if blinn:
        hx, hy, hz = lx + vx, ly + vy, lz + vz
        hh = hx * hx + hy * hy + hz * hz
        base = (nx * hx + ny * hy + nz * hz) / math.sqrt(hh) if hh > zero else zero
    else:
        base = (two * ndl * nx - lx) * vx + (two * ndl * ny - ly) * vy + (two * ndl * nz - lz) * vz
    spec = _power(max(base, zero), shin, floor)
    return spec if ndl > zero else zero


@kernel
def _store_span(sc, n, xs, rgba, row_q, px, row_px, alpha, separate):
    """The colour sum and clamping of the span's fragments, into the RGBA row at flat
    offset row_q (fragment k at column xs[k]), or, when px is not empty, as 8-bit pixels
    (``rgba8_word``) into px from row_px."""
    packed = px.shape[0] > 0
    alpha = np.float32(alpha)
    if n > 0 and xs[n - 1] - xs[0] == n - 1:
        # consecutive columns (the usual span): through a view of the row from 0 with
        # flat indices, a loop that vectorises; the scattered stores below do not
        if packed:
            _store_run32(sc, n, px[row_px + xs[0]:row_px + xs[0] + n], alpha, separate)
        else:
            _store_run(sc, n, rgba[row_q + 4 * xs[0]:row_q + 4 * (xs[0] + n)], alpha, separate)
        return
    for k in range(n):
        cr, cg, cb = _sum_clamped(sc, k, separate)
        if packed:
            px[row_px + xs[k]] = rgba8_word(cr, cg, cb, alpha)
        else:
            q = row_q + 4 * xs[k]
            rgba[q], rgba[q + 1], rgba[q + 2], rgba[q + 3] = cr, cg, cb, alpha


@inline_kernel
def _sum_clamped(sc, k, separate):
    """Fragment k's primary + secondary colour, clamped as GL does (each part first when
    the specular colour is separate)."""
    zero = np.float32(0.0)
    one = np.float32(1.0)
    pr, pg, pb = sc[R_PR * SPAN + k], sc[R_PG * SPAN + k], sc[R_PB * SPAN + k]
    sr, sg, sb = sc[R_SR * SPAN + k], sc[R_SG * SPAN + k], sc[R_SB * SPAN + k]
    if separate:
        return (min(min(max(pr, zero), one) + min(max(sr, zero), one), one),
                min(min(max(pg, zero), one) + min(max(sg, zero), one), one),
                min(min(max(pb, zero), one) + min(max(sb, zero), one), one))
    return min(max(pr + sr, zero), one), min(max(pg + sg, zero), one), min(max(pb + sb, zero), one)


@kernel
def _store_run(sc, n, out, alpha, separate):
    """``_store_span`` for fragments in consecutive columns: out is the (4 n,) view of
    the colour buffer from the first."""
    for k in range(n):
        cr, cg, cb = _sum_clamped(sc, k, separate)
        out[4 * k], out[4 * k + 1], out[4 * k + 2], out[4 * k + 3] = cr, cg, cb, alpha


@kernel
def _store_run32(sc, n, out, alpha, separate):
    """``_store_run`` into the 8-bit image: out is the (n,) uint32 view from the first."""
    for k in range(n):
        cr, cg, cb = _sum_clamped(sc, k, separate)
        out[k] = rgba8_word(cr, cg, cb, alpha)


# (inlined into the pass: as a call, its 24 arguments cost the full-screen quad's
# per-pixel pass 1.04-1.09x, measured)
@inline_kernel
def _flush(sc, n, xs, nq, fs, yn, vp0, dxn, binv, faces, p_eye, n_eye, local_viewer,
           rgba, row_q, px, row_px, lt, mt, prod, m, side, blinn, separate):
    """The n fragments of the span (material row m, side), at columns xs: those of short
    runs (nq of them; fs: their faces, -1 for the others) interpolated, then all lit and
    stored."""
    sgn = 1.0 if side == 0 else -1.0     # two-sided: the back is lit with -N
    if nq > 0:
        _interpolate_short(sc, n, fs, xs, yn, vp0, dxn, binv, faces, p_eye, n_eye, sgn,
                           local_viewer)
    _light_span(sc, n, lt, prod, m, side, int(mt[m, side, U_SHININESS]), mt[m, side, U_FLOOR],
                blinn, mt[m, side, U_BASE], mt[m, side, U_BASE + 1], mt[m, side, U_BASE + 2])
    _store_span(sc, n, xs, rgba, row_q, px, row_px, mt[m, side, U_ALPHA], separate)


@parallel_kernel
def resolve_phong(ids, vp, background, color, color32, faces, binv, fflags, fmat, p_eye,
                  n_eye, params, lt, mt, prod):
    """Shade every pixel whose ids >= 0 with per-pixel lighting; background elsewhere.

    ids: (H, W) int32 visibility buffer; vp: (4,) viewport; background: (4,);
    color: (H, W, 4) float32 out (C-contiguous), or (0, 0, 4) with color32 (H, W) uint32
    out, the 8-bit image (``raster.passes.resolve_visibility``); faces, binv, fflags,
    fmat, p_eye, n_eye: the draw's shading inputs (``raster.pipeline.draw``); params: (P_SIZE,);
    lt, mt, prod: ``tables(...)``.  Rows are processed in a fixed number of bands
    (``band_rows``).
    """
    H, W = ids.shape
    rgba = color.reshape(-1)
    px = color32.reshape(-1)
    packed = px.shape[0] > 0
    f4 = np.float32
    dxn = 2.0 / vp[2]
    dyn = 2.0 / vp[3]
    vp0 = vp[0]
    two_sided = params[P_TWO_SIDED] != 0.0
    local_viewer = params[P_LOCAL_VIEWER] != 0.0
    blinn = int(params[P_SPECULAR]) == SPECULAR_BLINN
    separate = params[P_SEPARATE_SPECULAR] != 0.0
    n_bands = min(H, 64)
    for band in prange(n_bands):
        sc = np.empty(N_ROWS * SPAN, np.float32)
        xs = np.empty(SPAN, np.int64)       # the span's columns
        fs = np.empty(SPAN, np.int64)       # their faces (-1: interpolated with its run)
        for j in band_rows(band, n_bands, H):
            yn = (j + 0.5 - vp[1]) * dyn - 1.0
            row = ids[j]
            row_q = j * W * 4
            row_px = j * W
            n = nq = 0
            span_m, span_side = 0, 0
            i = 0
            while i < W:
                f = row[i]
                i_end = run_end(row, i, f)
                if f < 0:
                    if packed:
                        px[row_px + i:row_px + i_end] = rgba8_word(
                            f4(background[0]), f4(background[1]), f4(background[2]),
                            f4(background[3]))
                    else:
                        fill_run(rgba[row_q + 4 * i:row_q + 4 * i_end], i_end - i,
                                 background[0], background[1], background[2], background[3])
                    i = i_end
                    continue
                side = 0 if ((fflags[f] & FACE_FRONT) != 0 or not two_sided) else 1
                sgn = 1.0 if side == 0 else -1.0
                m = fmat[f]
                if n > 0 and (m != span_m or side != span_side):
                    _flush(sc, n, xs, nq, fs, yn, vp0, dxn, binv, faces, p_eye, n_eye, local_viewer,
                           rgba, row_q, px, row_px, lt, mt, prod, span_m, span_side, blinn,
                           separate)
                    n = nq = 0
                span_m, span_side = m, side
                x = i
                while x < i_end:
                    cnt = min(i_end - x, SPAN - n)
                    if cnt >= LONG_RUN:
                        _interpolate_run(sc, n, cnt, x, yn, vp0, dxn, binv, f, faces, p_eye,
                                         n_eye, sgn, local_viewer)
                        if nq > 0:
                            fs[n:n + cnt] = -1      # (done: _interpolate_short skips it)
                    else:
                        if nq == 0:
                            fs[:n] = -1             # the span's runs so far were long
                        fs[n:n + cnt] = f
                        nq += cnt
                    for k in range(cnt):
                        xs[n + k] = x + k
                    n += cnt
                    x += cnt
                    if n == SPAN:
                        _flush(sc, n, xs, nq, fs, yn, vp0, dxn, binv, faces, p_eye, n_eye,
                               local_viewer, rgba, row_q, px, row_px, lt, mt, prod, m, side,
                               blinn, separate)
                        n = nq = 0
                i = i_end
            if n > 0:
                _flush(sc, n, xs, nq, fs, yn, vp0, dxn, binv, faces, p_eye, n_eye, local_viewer,
                       rgba, row_q, px, row_px, lt, mt, prod, span_m, span_side, blinn, separate)


# --------------------------------------------------------------------------- per vertex
@kernel
def _light_vertex_span(sc, n, vs, p_eye, n_eye, m, sides, local_viewer, blinn, separate,
                       lt, mt, prod, vcol, vsec):
    """The lit colours of the n vertices vs[:n] (one material m) on each side: the same
    light loop as the per-pixel pass, over vertices instead of fragments."""
    zero = np.float32(0.0)
    one = np.float32(1.0)
    for side in range(sides):
        sgn = 1.0 if side == 0 else -1.0        # the back is lit with -N
        e0, e1, e2 = mt[m, side, U_BASE], mt[m, side, U_BASE + 1], mt[m, side, U_BASE + 2]
        for k in range(n):
            v = vs[k]
            _start_fragment(sc, k, p_eye[v, 0], p_eye[v, 1], p_eye[v, 2], sgn * n_eye[v, 0],
                            sgn * n_eye[v, 1], sgn * n_eye[v, 2], local_viewer)
        _light_span(sc, n, lt, prod, m, side, int(mt[m, side, U_SHININESS]),
                    mt[m, side, U_FLOOR], blinn, e0, e1, e2)
        alpha = mt[m, side, U_ALPHA]
        for k in range(n):
            v = vs[k]
            for c in range(3):
                p = sc[(R_PR + c) * SPAN + k]
                s = sc[(R_SR + c) * SPAN + k]
                if separate:
                    vcol[v, side, c] = min(max(p, zero), one)
                    vsec[v, side, c] = min(max(s, zero), one)
                else:
                    vcol[v, side, c] = min(max(p + s, zero), one)
                    vsec[v, side, c] = 0.0
            vcol[v, side, 3] = alpha
            if sides == 1:
                front_to_back(vcol, vsec, v)


@parallel_kernel
def light_vertices(p_eye, n_eye, vmat, need, params, lt, mt, prod, vcol, vsec):
    """Gouraud's vertex lighting in the vectorised light loop: ``shading.vertex.
    light_vertices`` for the draws ``eligible`` covers (no colour material).

    p_eye, n_eye: (V, 3) float64 (n as given: GL does not renormalise it); vmat: (V,)
    int32; need: (V,) bool (empty: every vertex); lt, mt, prod: ``tables(...)``.
    vcol: (V, 2, 4), vsec: (V, 2, 3) out, written where needed.  Vertices are taken in
    fixed blocks of SPAN, in runs of one material.
    """
    V = p_eye.shape[0]
    every = need.shape[0] == 0
    sides = 2 if params[P_TWO_SIDED] != 0.0 else 1
    local_viewer = params[P_LOCAL_VIEWER] != 0.0
    blinn = int(params[P_SPECULAR]) == SPECULAR_BLINN
    separate = params[P_SEPARATE_SPECULAR] != 0.0
    n_blocks = (V + SPAN - 1) // SPAN
    for bb in prange(n_blocks):
        block = spread(bb, n_blocks)     # the vertices needed lie in parts of the mesh
        sc = np.empty(N_ROWS * SPAN, np.float32)
        vs = np.empty(SPAN, np.int64)
        n = 0
        m_run = 0
        for v in range(block * SPAN, min(V, (block + 1) * SPAN)):
            if not every and not need[v]:
                continue
            m = vmat[v]
            if n > 0 and m != m_run:
                _light_vertex_span(sc, n, vs, p_eye, n_eye, m_run, sides, local_viewer, blinn,
                                   separate, lt, mt, prod, vcol, vsec)
                n = 0
            m_run = m
            vs[n] = v
            n += 1
        if n > 0:
            _light_vertex_span(sc, n, vs, p_eye, n_eye, m_run, sides, local_viewer, blinn,
                               separate, lt, mt, prod, vcol, vsec)
