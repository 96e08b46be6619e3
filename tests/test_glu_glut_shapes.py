"""GLU quadrics (speculum.glu.quadrics) and GLUT shapes (speculum.glut.shapes).

Two kinds of tests:

* Without any GL: the shapes drive a recording fake ``gl`` that accepts only the calls the
  modules may use (glBegin/glEnd/glNormal3f/glTexCoord2f/glVertex3f and the primitive
  constants), so every test also checks that nothing else is called and that every value
  sent is a single-precision number.  On the recorded primitives: vertex counts, unit
  normals, outward (or, GLU_INSIDE, inward) winding of the filled surfaces, errors.

* Against the real libraries: the same scene is drawn once with the real function and
  once with ours driving the *same* PyOpenGL GL, in the same context.  GLU (Mesa's
  libGLU) runs on an OSMesa context (tests/mesa.py); GLUT (freeglut) needs a display, so
  it runs in a GLX window on a private Xvfb server.  Since the GL calls are meant to be
  the same, the pictures must be identical (max abs diff 0) -- and so must the GL
  feedback-mode streams (window coordinates, lit colours and texture coordinates of
  every vertex of every primitive, as floats), a much finer check than pixels.
"""
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest

from speculum.glu import quadrics as Q
from speculum.glut import shapes as S

import mesa

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), os.pardir, "src"))

# ---------------------------------------------------------------------------------------
# a recording fake GL
# ---------------------------------------------------------------------------------------

POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, \
    QUAD_STRIP = range(9)


def _is_f32(x):
    return isinstance(x, float) and (math.isnan(x) or float(np.float32(x)) == x)


class RecordingGL:
    """Collects (mode, [(position, normal, texcoord), ...]) per glBegin/glEnd."""
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = POINTS, LINES, LINE_LOOP, LINE_STRIP
    GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN
    GL_QUADS, GL_QUAD_STRIP = QUADS, QUAD_STRIP

    def __init__(self):
        self.prims = []
        self.normal = (0.0, 0.0, 1.0)
        self.tex = (0.0, 0.0)
        self._open = None

    def glBegin(self, mode):
        assert self._open is None, "glBegin inside glBegin/glEnd"
        assert mode in range(9)
        self._open = (mode, [])

    def glEnd(self):
        assert self._open is not None, "glEnd without glBegin"
        self.prims.append(self._open)
        self._open = None

    def glNormal3f(self, x, y, z):
        assert all(map(_is_f32, (x, y, z))), (x, y, z)
        self.normal = (x, y, z)

    def glTexCoord2f(self, s, t):
        assert all(map(_is_f32, (s, t))), (s, t)
        self.tex = (s, t)

    def glVertex3f(self, x, y, z):
        assert self._open is not None, "glVertex3f outside glBegin/glEnd"
        assert all(map(_is_f32, (x, y, z))), (x, y, z)
        self._open[1].append(((x, y, z), self.normal, self.tex))


def record(fn, *args, **kw):
    gl = RecordingGL()
    fn(*args, gl=gl, **kw)
    assert gl._open is None
    return gl.prims


def layout(prims):
    return [(mode, len(v)) for mode, v in prims]


def triangles(mode, verts):
    """The triangles GL makes of one primitive, in GL's front-face vertex order."""
    n = len(verts)
    if mode == TRIANGLES:
        return [verts[k:k + 3] for k in range(0, n - 2, 3)]
    if mode == TRIANGLE_STRIP:
        return [(verts[k], verts[k + 1], verts[k + 2]) if k % 2 == 0 else
                (verts[k + 1], verts[k], verts[k + 2]) for k in range(n - 2)]
    if mode == TRIANGLE_FAN:
        return [(verts[0], verts[k], verts[k + 1]) for k in range(1, n - 1)]
    if mode in (QUADS, QUAD_STRIP):
        quads = ([verts[k:k + 4] for k in range(0, n - 3, 4)] if mode == QUADS else
                 [(verts[k], verts[k + 1], verts[k + 3], verts[k + 2]) for k in range(0, n - 3, 2)])
        return [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return []


def faces(prims, min_area=1e-9):
    """(geometric normal, centroid, mean vertex normal) of every non-degenerate triangle."""
    out = []
    for mode, verts in prims:
        for tri in triangles(mode, verts):
            p = np.array([v[0] for v in tri])
            g = np.cross(p[1] - p[0], p[2] - p[0])
            if np.linalg.norm(g) > min_area:
                out.append((g / np.linalg.norm(g), p.mean(0), np.mean([v[1] for v in tri], 0)))
    assert out
    return out


def all_normals(prims):
    return np.array([v[1] for _, vs in prims for v in vs])


def quadric(normals=Q.GLU_SMOOTH, style=Q.GLU_FILL, orientation=Q.GLU_OUTSIDE, texture=False):
    q = Q.new_quadric()
    Q.quadric_normals(q, normals)
    Q.quadric_draw_style(q, style)
    Q.quadric_orientation(q, orientation)
    Q.quadric_texture(q, texture)
    return q


# ---------------------------------------------------------------------------------------
# GLU quadrics, without GL
# ---------------------------------------------------------------------------------------

def test_glu_constants():
    assert (Q.GLU_SMOOTH, Q.GLU_FLAT, Q.GLU_NONE) == (100000, 100001, 100002)
    assert (Q.GLU_POINT, Q.GLU_LINE, Q.GLU_FILL, Q.GLU_SILHOUETTE) == (100010, 100011, 100012, 100013)
    assert (Q.GLU_OUTSIDE, Q.GLU_INSIDE) == (100020, 100021)
    assert (Q.GLU_ERROR, Q.GLU_INVALID_ENUM, Q.GLU_INVALID_VALUE) == (100103, 100900, 100901)
    q = Q.new_quadric()
    assert (q.normals, q.draw_style, q.orientation, q.texture) == \
        (Q.GLU_SMOOTH, Q.GLU_FILL, Q.GLU_OUTSIDE, False)


def test_glu_sphere_layout():
    s, t = 10, 6
    fill = layout(record(Q.sphere, quadric(), 1.0, s, t))
    assert fill == [(TRIANGLE_FAN, s + 2)] * 2 + [(QUAD_STRIP, 2 * (s + 1))] * (t - 2)
    tex = layout(record(Q.sphere, quadric(texture=True), 1.0, s, t))
    assert tex == [(QUAD_STRIP, 2 * (s + 1))] * t
    grid = [(LINE_STRIP, s + 1)] * (t - 1) + [(LINE_STRIP, t + 1)] * s
    assert layout(record(Q.sphere, quadric(style=Q.GLU_LINE), 1.0, s, t)) == grid
    assert layout(record(Q.sphere, quadric(style=Q.GLU_SILHOUETTE), 1.0, s, t)) == grid
    assert layout(record(Q.sphere, quadric(style=Q.GLU_POINT), 1.0, s, t)) == [(POINTS, (t + 1) * s)]
    # GLU's tables hold 240 entries: slices and stacks are clamped to 239
    big = layout(record(Q.sphere, quadric(), 1.0, 1000, 500))
    assert big[0] == (TRIANGLE_FAN, 241) and len(big) == 2 + 237


def test_glu_cylinder_disk_layout():
    s, t = 10, 3
    assert layout(record(Q.cylinder, quadric(), 1.0, 0.5, 2.0, s, t)) == [(QUAD_STRIP, 22)] * t
    assert layout(record(Q.cylinder, quadric(style=Q.GLU_LINE), 1.0, 0.5, 2.0, s, t)) == \
        [(LINE_STRIP, s + 1)] * (t + 1) + [(LINE_STRIP, t + 1)] * s
    assert layout(record(Q.cylinder, quadric(style=Q.GLU_SILHOUETTE), 1.0, 0.5, 2.0, s, t)) == \
        [(LINE_STRIP, s + 1)] * 2 + [(LINE_STRIP, t + 1)] * s
    assert layout(record(Q.cylinder, quadric(style=Q.GLU_POINT), 1.0, 0.5, 2.0, s, t)) == \
        [(POINTS, s * (t + 1))]
    assert layout(record(Q.disk, quadric(), 0.3, 1.0, s, t)) == [(QUAD_STRIP, 22)] * t
    assert layout(record(Q.disk, quadric(), 0.0, 1.0, s, t)) == \
        [(TRIANGLE_FAN, s + 2)] + [(QUAD_STRIP, 22)] * (t - 1)
    assert layout(record(Q.disk, quadric(style=Q.GLU_LINE), 0.3, 1.0, s, t)) == \
        [(LINE_STRIP, s + 1)] * (t + 1) + [(LINE_STRIP, t + 1)] * s
    assert layout(record(Q.disk, quadric(style=Q.GLU_SILHOUETTE), 0.3, 1.0, s, t)) == \
        [(LINE_STRIP, s + 1)] * 2
    assert layout(record(Q.partial_disk, quadric(style=Q.GLU_LINE), 0.3, 1.0, s, t, 10, 90)) == \
        [(LINE_STRIP, s + 1)] * (t + 1) + [(LINE_STRIP, t + 1)] * (s + 1)
    assert layout(record(Q.partial_disk, quadric(style=Q.GLU_SILHOUETTE), 0.3, 1.0, s, t, 10, 90)) == \
        [(LINE_STRIP, t + 1)] * 2 + [(LINE_STRIP, s + 1)] * 2
    assert layout(record(Q.partial_disk, quadric(style=Q.GLU_POINT), 0.3, 1.0, s, t, 10, 90)) == \
        [(POINTS, (s + 1) * (t + 1))]


@pytest.mark.parametrize("orientation", [Q.GLU_OUTSIDE, Q.GLU_INSIDE])
@pytest.mark.parametrize("normals", [Q.GLU_SMOOTH, Q.GLU_FLAT])
@pytest.mark.parametrize("texture", [False, True])
def test_glu_winding_and_normals(orientation, normals, texture):
    sign = 1.0 if orientation == Q.GLU_OUTSIDE else -1.0
    q = quadric(normals=normals, orientation=orientation, texture=texture)

    prims = record(Q.sphere, q, 1.5, 12, 7)
    for g, c, n in faces(prims):
        assert sign * g @ c > 0                          # front faces look out (in)
        assert g @ n > 0 or normals == Q.GLU_FLAT and abs(c[2]) > 1.2   # normals agree
    r = np.linalg.norm(np.array([v[0] for _, vs in prims for v in vs]), axis=1)
    assert np.allclose(r, 1.5, atol=1e-6)
    if normals == Q.GLU_SMOOTH:
        nn = all_normals(prims)
        assert np.allclose(np.linalg.norm(nn, axis=1), 1, atol=1e-6)
        p = np.array([v[0] for _, vs in prims for v in vs])
        assert np.allclose(nn, sign * p / 1.5, atol=1e-6)

    prims = record(Q.cylinder, q, 1.0, 0.4, 2.0, 11, 3)
    for g, c, n in faces(prims):
        assert sign * (g[0] * c[0] + g[1] * c[1]) > 0
        assert g @ n > 0
    assert np.allclose(np.linalg.norm(all_normals(prims), axis=1), 1, atol=1e-6)

    for prims in (record(Q.disk, q, 0.0, 1.0, 9, 3), record(Q.disk, q, 0.5, 1.0, 9, 2),
                  record(Q.partial_disk, q, 0.2, 1.0, 9, 2, 30.0, -200.0)):
        assert all(sign * g[2] > 0.999 for g, _, _ in faces(prims))

    if texture:
        st = np.array([v[2] for _, vs in record(Q.sphere, q, 1.0, 8, 5) for v in vs])
        assert st.min() >= 0 and st.max() <= 1 and len(np.unique(st, axis=0)) == 9 * 6


def test_glu_disk_texture_and_sweep():
    q = quadric(texture=True)
    prims = record(Q.disk, q, 0.0, 2.0, 16, 4)
    for _, vs in prims:
        for p, _, (s, t) in vs:
            assert abs(s - (0.5 + p[0] / 4)) < 1e-6 and abs(t - (0.5 + p[1] / 4)) < 1e-6
    # negative sweeps are turned round; sweeps beyond +-360 become a full circle
    a = record(Q.partial_disk, quadric(), 0.5, 1.0, 8, 1, 100.0, -60.0)
    b = record(Q.partial_disk, quadric(), 0.5, 1.0, 8, 1, 40.0, 60.0)
    assert a == b
    full = record(Q.disk, quadric(), 0.5, 1.0, 8, 1)
    assert record(Q.partial_disk, quadric(), 0.5, 1.0, 8, 1, 0.0, 400.0) == full


def test_glu_errors():
    q = Q.new_quadric()
    with pytest.raises(ValueError) as e:
        record(Q.sphere, q, -1.0, 8, 8)
    assert isinstance(e.value, Q.GLUError) and e.value.code == Q.GLU_INVALID_VALUE
    assert q.error == Q.GLU_INVALID_VALUE
    bad = [(Q.sphere, (1.0, 1, 4)), (Q.sphere, (1.0, 4, 0)),
           (Q.cylinder, (1.0, -0.1, 1.0, 8, 1)), (Q.cylinder, (1.0, 1.0, 0.0, 8, 1)),
           (Q.cylinder, (1.0, 1.0, -1.0, 8, 1)), (Q.disk, (0.0, 0.0, 8, 1)),
           (Q.disk, (1.0, 0.5, 8, 1)), (Q.partial_disk, (-0.5, 1.0, 8, 1, 0, 90)),
           (Q.disk, (0.0, 1.0, 8, 0))]
    for fn, args in bad:
        with pytest.raises(Q.GLUError):
            record(fn, Q.new_quadric(), *args)
    # with a GLU_ERROR callback: GLU's behaviour, the callback gets the code, nothing drawn
    codes = []
    q = Q.new_quadric()
    Q.quadric_callback(q, Q.GLU_ERROR, codes.append)
    for fn, args in bad:
        assert record(fn, q, *args) == []
    assert codes == [Q.GLU_INVALID_VALUE] * len(bad)
    Q.quadric_normals(q, 12345)
    Q.quadric_draw_style(q, Q.GLU_OUTSIDE)
    assert codes[-2:] == [Q.GLU_INVALID_ENUM] * 2 and q.normals == Q.GLU_SMOOTH and q.draw_style == Q.GLU_FILL
    with pytest.raises(Q.GLUError):
        Q.quadric_orientation(Q.new_quadric(), Q.GLU_FILL)
    # a cone (zero top) and a flat ring (zero height, different radii) are fine
    assert record(Q.cylinder, Q.new_quadric(), 1.0, 0.0, 1.0, 8, 2)
    assert record(Q.cylinder, Q.new_quadric(), 1.0, 0.5, 0.0, 8, 2)


# ---------------------------------------------------------------------------------------
# GLUT shapes, without GL
# ---------------------------------------------------------------------------------------

GLUT_SOLIDS = {
    "sphere": (S.solid_sphere, (0.9, 10, 6)),
    "cube": (S.solid_cube, (1.3,)),
    "cone": (S.solid_cone, (0.8, 1.5, 10, 3)),
    "cylinder": (S.solid_cylinder, (0.7, 1.4, 10, 3)),
    "torus": (S.solid_torus, (0.3, 1.0, 8, 12)),
    "teapot": (S.solid_teapot, (1.0,)),
    "tetrahedron": (S.solid_tetrahedron, ()),
    "octahedron": (S.solid_octahedron, ()),
    "dodecahedron": (S.solid_dodecahedron, ()),
    "icosahedron": (S.solid_icosahedron, ()),
    "rhombic_dodecahedron": (S.solid_rhombic_dodecahedron, ()),
    "sierpinski_sponge": (S.solid_sierpinski_sponge, (2, (0.0, 0.0, 0.0), 1.0)),
}


def test_glut_layout():
    L = lambda fn, *a: layout(record(fn, *a))                         # noqa: E731
    assert L(S.solid_sphere, 1.0, 10, 6) == [(TRIANGLE_STRIP, 22)] * 6
    assert L(S.wire_sphere, 1.0, 10, 6) == [(LINE_STRIP, 7)] * 10 + [(LINE_LOOP, 10)] * 5
    assert L(S.solid_cone, 1.0, 2.0, 10, 3) == [(TRIANGLE_STRIP, 22)] * 4
    assert L(S.wire_cone, 1.0, 2.0, 10, 3) == [(LINES, 20)] + [(LINE_LOOP, 10)] * 3
    assert L(S.solid_cylinder, 1.0, 2.0, 10, 3) == [(TRIANGLE_STRIP, 22)] * 5
    assert L(S.wire_cylinder, 1.0, 2.0, 10, 3) == [(LINES, 20)] + [(LINE_LOOP, 10)] * 4
    assert L(S.solid_torus, 0.3, 1.0, 8, 12) == [(TRIANGLE_STRIP, 26)] * 8
    assert L(S.wire_torus, 0.3, 1.0, 8, 12) == [(LINE_LOOP, 8)] * 12 + [(LINE_LOOP, 12)] * 8
    for fn, wire, tris, nfaces, per_face in (
            (S.solid_cube, S.wire_cube, 12, 6, 4), (S.solid_tetrahedron, S.wire_tetrahedron, 4, 4, 3),
            (S.solid_octahedron, S.wire_octahedron, 8, 8, 3),
            (S.solid_dodecahedron, S.wire_dodecahedron, 36, 12, 5),
            (S.solid_icosahedron, S.wire_icosahedron, 20, 20, 3),
            (S.solid_rhombic_dodecahedron, S.wire_rhombic_dodecahedron, 24, 12, 4)):
        args = (1.0,) if fn is S.solid_cube else ()
        assert L(fn, *args) == [(TRIANGLES, 3 * tris)]
        assert L(wire, *args) == [(LINE_LOOP, per_face)] * nfaces
    assert L(S.solid_teapot, 1.0) == [(TRIANGLES, 32 * 7 * 7 * 2 * 3)]
    assert L(S.wire_teapot, 1.0) == [(LINE_STRIP, 10)] * (32 * 10 * 2)
    assert L(S.solid_sierpinski_sponge, 2, (0, 0, 0), 1.0) == [(TRIANGLES, 16 * 12)]
    assert L(S.wire_sierpinski_sponge, 1, (0, 0, 0), 1.0) == [(LINE_LOOP, 3)] * 16
    # freeglut draws nothing for these
    for fn, args in ((S.solid_sphere, (1.0, 0, 5)), (S.wire_sphere, (1.0, 5, 1)),
                     (S.solid_cone, (1.0, 1.0, 0, 3)), (S.wire_cone, (1.0, 1.0, 5, 0)),
                     (S.solid_torus, (0.2, 1.0, 1, 8)), (S.wire_torus, (0.2, 1.0, 8, 1)),
                     (S.solid_sierpinski_sponge, (-1, (0, 0, 0), 1.0))):
        assert record(fn, *args) == []


@pytest.mark.parametrize("name", sorted(GLUT_SOLIDS))
def test_glut_solid_winding_and_normals(name):
    fn, args = GLUT_SOLIDS[name]
    prims = record(fn, *args)
    nn = all_normals(prims)
    assert np.isfinite(nn).all()
    lengths = np.linalg.norm(nn, axis=1)
    if name == "icosahedron":              # freeglut's own normals: all of length 0.9575
        assert np.allclose(lengths, 0.957454, atol=2e-6)
    elif name == "rhombic_dodecahedron":   # ... and 8 of these 12 of length 1/sqrt(2)
        assert np.allclose(np.sort(lengths), [0.5 ** 0.5] * 48 + [1.0] * 24, atol=2e-6)
    else:
        assert np.allclose(lengths, 1, atol=2e-6)
    centre = {"cone": (0, 0, 1.5 / 4), "cylinder": (0, 0, 0.7)}.get(name, (0, 0, 0))
    fs = faces(prims, min_area=1e-7)
    agree = np.array([g @ n > 0 for g, c, n in fs])
    if name == "teapot":
        # freeglut's teapot, like GLUT's, is wound clockwise (front faces are GL_CW) about its
        # outward normals -- except a dozen tiny folded triangles at the lid's nudged apex
        near_apex = np.array([np.linalg.norm(c - (0, 0.7875, 0)) < 0.1 for _, c, _ in fs])
        assert not agree[~near_apex].any() and agree.sum() <= 12
        return
    assert agree.all(), f"{(~agree).sum()} of {len(fs)} triangles wound against their normals"
    if name not in ("torus", "teapot", "sierpinski_sponge"):           # convex ones
        assert all(g @ (c - centre) > 0 for g, c, _ in fs)


def test_glut_shape_geometry():
    p = np.array([v[0] for _, vs in record(S.solid_sphere, 0.75, 9, 5) for v in vs])
    assert np.allclose(np.linalg.norm(p, axis=1), 0.75, atol=1e-6)
    p = np.array([v[0] for _, vs in record(S.solid_cube, 2.5) for v in vs])
    assert np.allclose(np.abs(p), 1.25)
    p = np.array([v[0] for _, vs in record(S.solid_torus, 0.25, 1.0, 6, 9) for v in vs])
    ring = np.hypot(p[:, 0], p[:, 1]) - 1.0
    assert np.allclose(np.hypot(ring, p[:, 2]), 0.25, atol=1e-6)
    for fn, radius in ((S.solid_tetrahedron, 1), (S.solid_octahedron, 1), (S.solid_icosahedron, 1),
                       (S.solid_dodecahedron, math.sqrt(3))):
        p = np.array([v[0] for _, vs in record(fn) for v in vs])
        assert np.allclose(np.linalg.norm(p, axis=1), radius, atol=1e-6)


def _newell_file():
    from importlib.resources import files
    lines = [ln for ln in (files("speculum") / "data" / "newell-teapot-bezier.txt").read_text().split()]
    n = int(lines[0])
    patches = [[int(k) - 1 for k in ln.split(",")] for ln in lines[1:1 + n]]
    verts = np.array([[float(c) for c in ln.split(",")] for ln in lines[2 + n:]], np.float32)
    return patches, verts


def test_teapot_data_is_newells():
    patches, verts = _newell_file()
    cp = S.teapot_control_points()
    assert cp.shape == (10, 16, 3)
    for k, number in enumerate(S.TEAPOT_PATCHES):
        ref = verts[patches[number - 1]]
        if k == 3:    # freeglut's lid top: the apex corner's 2nd/3rd points nudged 0.002
            assert np.array_equal(cp[k][[1, 2]], np.float32([[0, -0.002, 3.15], [0.002, 0, 3.15]]))
            assert np.array_equal(np.delete(cp[k], [1, 2], 0), np.delete(ref, [1, 2], 0))
        else:
            assert np.array_equal(cp[k], ref)


def test_teapot_placement_and_normal_cache(monkeypatch):
    monkeypatch.setattr(S, "_teapot_normals", {})
    a = record(S.solid_teapot, 2.0)
    p = np.array([v[0] for _, vs in a for v in vs])
    assert np.allclose(p[:, 1].min(), -1.575, atol=1e-6) and np.allclose(p[:, 1].max(), 1.575, atol=1e-6)
    assert np.isclose(p[:, 0].max(), 3.434, atol=1e-3)                   # spout tip along +x
    assert np.isclose(p[:, 0].min(), -3.0, atol=1e-6)                     # handle along -x
    assert np.allclose([p[:, 2].min(), p[:, 2].max()], [-2.0, 2.0], atol=1e-6)
    st = np.array([v[2] for _, vs in a for v in vs])
    assert np.array_equal(np.unique(st), np.float32(np.arange(8) / np.float32(7)))
    # like freeglut, the normals of the first call are reused at other sizes
    b = record(S.solid_teapot, 0.37)
    assert [v[1] for _, vs in a for v in vs] == [v[1] for _, vs in b for v in vs]
    pb = np.array([v[0] for _, vs in b for v in vs])
    assert np.allclose(pb, p * 0.37 / 2.0, atol=1e-6)


# ---------------------------------------------------------------------------------------
# against the real libraries
# ---------------------------------------------------------------------------------------

# The scene, shared by the GLU (OSMesa) and GLUT (GLX) programs: a perspective view, one
# directional light with a white specular, a specular material, optionally a bilinear
# checker texture modulating the lit colour.  `capture` draws one object twice -- into
# the framebuffer (read back) and in feedback mode -- from the same starting state.
SCENE = r'''
import numpy as np
from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode as _raw_render_mode

_TEX = []

def _texture(gl):
    if not _TEX:
        _TEX.append(gl.glGenTextures(1))
        gl.glBindTexture(gl.GL_TEXTURE_2D, _TEX[0])
        i, j = np.mgrid[0:16, 0:16]
        img = np.where(((i // 2 + j // 2) % 2)[..., None] == 1, [255, 230, 60], [40, 90, 230])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        img.astype(np.uint8).tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    gl.glBindTexture(gl.GL_TEXTURE_2D, _TEX[0])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)

def setup(gl, w, h, opt):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(0.05, 0.07, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glShadeModel(gl.GL_FLAT if opt.get("flat_shading") else gl.GL_SMOOTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.55, 0.55, -0.55, 0.55, 2.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -5.0)
    for angle, x, y, z in opt.get("rot", [(25, 1, 0, 0), (-30, 0, 1, 0)]):
        gl.glRotatef(angle, x, y, z)
    s = opt.get("scale", 1.0)
    gl.glScalef(s, s, s)
    gl.glTranslatef(*opt.get("shift", (0.0, 0.0, 0.0)))
    if opt.get("lit", True):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1 if opt.get("two_side") else 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.4, 0.7, 1.0, 0.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.9, 0.9, 0.85, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [0.3, 0.2, 0.2, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.8, 0.55, 0.3, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 40.0)
    else:
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1.0, 0.85, 0.4)
    if opt.get("tex"):
        _texture(gl)
    else:
        gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord2f(0.0, 0.0)

def capture(gl, w, h, opt, draw_object):
    setup(gl, w, h, opt)
    draw_object()
    gl.glFinish()
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    img = np.frombuffer(bytes(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)),
                        np.uint8).reshape(h, w, 4)[::-1].copy()
    setup(gl, w, h, opt)
    buf = np.zeros(1 << 21, np.float32)
    gl.glFeedbackBuffer(buf.size, gl.GL_4D_COLOR_TEXTURE, buf)
    _raw_render_mode(gl.GL_FEEDBACK)
    draw_object()
    n = _raw_render_mode(gl.GL_RENDER)
    if n < 0:
        raise RuntimeError("feedback buffer overflow")
    return img, buf[:n].copy()
'''

# name: (function, args, normals, draw style, orientation, texture, scene options)
SM, FL, NO = "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"
FILL, LINE, SIL, PT = "GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"
OUT, IN = "GLU_OUTSIDE", "GLU_INSIDE"
CUT = {"rot": [(70, 1, 0, 0), (20, 0, 0, 1)], "two_side": True}    # looking into a tube
UNLIT = {"lit": False}
TWO = {"two_side": True}
CYL = {"shift": (0, 0, -0.8)}                                      # centre the tube on the origin
TUBE = dict(CUT, **CYL)
GLU_CASES = {
    "sphere_smooth": ("sphere", (1.1, 18, 12), SM, FILL, OUT, False, {}),
    "sphere_flat": ("sphere", (1.1, 18, 12), FL, FILL, OUT, False, {}),
    "sphere_flat_shademodel": ("sphere", (1.1, 12, 8), FL, FILL, OUT, False, {"flat_shading": True}),
    "sphere_smooth_inside": ("sphere", (1.1, 16, 10), SM, FILL, IN, False, TWO),
    "sphere_flat_inside": ("sphere", (1.1, 16, 10), FL, FILL, IN, False, TWO),
    "sphere_textured": ("sphere", (1.1, 20, 14), SM, FILL, OUT, True, {}),
    "sphere_textured_inside": ("sphere", (1.1, 20, 14), SM, FILL, IN, True, TWO),
    "sphere_line": ("sphere", (1.1, 14, 9), SM, LINE, OUT, False, {}),
    "sphere_line_flat_textured": ("sphere", (1.1, 14, 9), FL, LINE, OUT, True, {}),
    "sphere_silhouette": ("sphere", (1.1, 14, 9), SM, SIL, OUT, False, {}),
    "sphere_point": ("sphere", (1.1, 14, 9), SM, PT, OUT, False, {}),
    "sphere_no_normals": ("sphere", (1.1, 14, 9), NO, FILL, OUT, False, {}),
    "sphere_more_stacks_than_slices": ("sphere", (1.1, 6, 11), SM, FILL, OUT, False, {}),
    "sphere_coarse": ("sphere", (1.1, 3, 2), FL, FILL, OUT, False, {}),
    "sphere_clamped_slices": ("sphere", (1.1, 300, 7), SM, FILL, OUT, True, {}),
    "cylinder_smooth": ("cylinder", (0.8, 0.4, 1.6, 16, 4), SM, FILL, OUT, False, CYL),
    "cylinder_flat": ("cylinder", (0.8, 0.4, 1.6, 16, 4), FL, FILL, OUT, False, CYL),
    "cylinder_inside": ("cylinder", (0.8, 0.8, 1.6, 16, 2), SM, FILL, IN, False, TUBE),
    "cylinder_textured": ("cylinder", (0.6, 0.9, 1.6, 18, 3), SM, FILL, OUT, True, CYL),
    "cylinder_textured_inside": ("cylinder", (0.8, 0.8, 1.6, 18, 3), SM, FILL, IN, True, TUBE),
    "cone": ("cylinder", (0.9, 0.0, 1.6, 20, 3), SM, FILL, OUT, False, CYL),
    "cylinder_line": ("cylinder", (0.8, 0.4, 1.6, 12, 4), SM, LINE, OUT, False, CYL),
    "cylinder_line_flat": ("cylinder", (0.8, 0.4, 1.6, 12, 4), FL, LINE, OUT, False, CYL),
    "cylinder_silhouette": ("cylinder", (0.8, 0.4, 1.6, 12, 4), SM, SIL, OUT, True, CYL),
    "cylinder_point": ("cylinder", (0.8, 0.4, 1.6, 12, 4), SM, PT, OUT, False, CYL),
    "disk": ("disk", (0.35, 1.2, 20, 3), SM, FILL, OUT, False, {}),
    "disk_full": ("disk", (0.0, 1.2, 20, 3), FL, FILL, OUT, False, {}),
    "disk_inside": ("disk", (0.35, 1.2, 20, 3), SM, FILL, IN, False, TWO),
    "disk_textured": ("disk", (0.0, 1.2, 24, 4), SM, FILL, OUT, True, {}),
    "disk_textured_ring": ("disk", (0.4, 1.2, 24, 2), SM, FILL, IN, True, TWO),
    "disk_line": ("disk", (0.35, 1.2, 16, 3), SM, LINE, OUT, True, {}),
    "disk_silhouette": ("disk", (0.35, 1.2, 16, 3), SM, SIL, OUT, False, {}),
    "disk_point": ("disk", (0.35, 1.2, 16, 3), SM, PT, OUT, True, {}),
    "disk_circle": ("disk", (1.0, 1.0, 16, 3), SM, LINE, OUT, True, {}),
    "partial_disk": ("partial_disk", (0.3, 1.2, 14, 3, 30.0, 250.0), SM, FILL, OUT, False, {}),
    "partial_disk_full": ("partial_disk", (0.0, 1.2, 14, 3, -40.0, -120.0), SM, FILL, OUT, True, {}),
    "partial_disk_inside": ("partial_disk", (0.3, 1.2, 14, 3, 30.0, 250.0), FL, FILL, IN, True, TWO),
    "partial_disk_line": ("partial_disk", (0.3, 1.2, 14, 3, 30.0, 250.0), SM, LINE, OUT, True, {}),
    "partial_disk_silhouette": ("partial_disk", (0.3, 1.2, 14, 3, 30.0, 250.0), SM, SIL, OUT, False, {}),
    "partial_disk_point": ("partial_disk", (0.3, 1.2, 14, 3, 30.0, 250.0), NO, PT, OUT, False, {}),
    # GLU reads memory it never wrote for these normals (see speculum.glu.quadrics): unlit
    "sphere_silhouette_flat": ("sphere", (1.1, 14, 9), FL, SIL, OUT, False, UNLIT),
    "sphere_point_flat": ("sphere", (1.1, 14, 9), FL, PT, OUT, False, UNLIT),
    "cylinder_silhouette_flat": ("cylinder", (0.8, 0.4, 1.6, 12, 4), FL, SIL, OUT, False, UNLIT),
}

GLU_PROGRAM = r'''
import sys
sys.path.insert(0, {src!r})
from speculum.glu import quadrics as Q
CASES = {cases!r}
W, H = {w}, {h}
FUNCS = {{"sphere": ("gluSphere", Q.sphere), "cylinder": ("gluCylinder", Q.cylinder),
          "disk": ("gluDisk", Q.disk), "partial_disk": ("gluPartialDisk", Q.partial_disk)}}

def draw(gl, glu):
    out = {{}}
    for name, (fn, args, normals, style, orient, tex, opt) in CASES.items():
        real_fn, mine_fn = FUNCS[fn]

        def real():
            q = glu.gluNewQuadric()
            glu.gluQuadricNormals(q, getattr(glu, normals))
            glu.gluQuadricDrawStyle(q, getattr(glu, style))
            glu.gluQuadricOrientation(q, getattr(glu, orient))
            glu.gluQuadricTexture(q, gl.GL_TRUE if tex else gl.GL_FALSE)
            getattr(glu, real_fn)(q, *args)
            glu.gluDeleteQuadric(q)

        def mine():
            q = Q.new_quadric()
            Q.quadric_normals(q, getattr(Q, normals))
            Q.quadric_draw_style(q, getattr(Q, style))
            Q.quadric_orientation(q, getattr(Q, orient))
            Q.quadric_texture(q, tex)
            mine_fn(q, *args, gl=gl)

        for impl, fn_ in (("real", real), ("mine", mine)):
            img, fb = capture(gl, W, H, opt, fn_)
            out[name + "/img/" + impl] = img
            out[name + "/fb/" + impl] = fb
    np.savez(str(DATA["out"]), **out)
'''

W = H = 96


def _check_pair(name, res, store_failures=True):
    real_img, mine_img = res[name + "/img/real"], res[name + "/img/mine"]
    real_fb, mine_fb = res[name + "/fb/real"], res[name + "/fb/mine"]
    background = real_img[0, 0]
    assert (real_img != background).any(axis=2).sum() >= 20, f"{name}: nothing drawn"
    assert len(real_fb) > 0
    diff = np.abs(real_img.astype(int) - mine_img.astype(int))
    if diff.max() != 0:
        verdict = mesa.compare(real_img, mine_img)
        if store_failures:
            mesa.save_failure(name, real_img, mine_img, verdict["bad_mask"])
        pytest.fail(f"{name}: images differ: max abs diff {diff.max()}, "
                    f"{(diff.max(axis=2) > 0).mean():.4%} of pixels; conformance policy "
                    f"{'met' if verdict['ok'] else 'NOT met'} "
                    f"(bad fraction {verdict['bad_fraction']:.4%})")
    assert real_fb.shape == mine_fb.shape, f"{name}: feedback lengths differ"
    same = (real_fb == mine_fb) | (np.isnan(real_fb) & np.isnan(mine_fb))
    assert same.all(), f"{name}: feedback streams differ at {np.flatnonzero(~same)[:10]}"


@pytest.fixture(scope="module")
def glu_results():
    mesa.require_mesa()
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "quadrics.npz")
        prog = SCENE + GLU_PROGRAM.format(src=SRC, cases=GLU_CASES, w=W, h=H)
        mesa.render(prog, W, H, data={"out": np.array(out)})
        with np.load(out) as z:
            return {k: z[k] for k in z.files}


@pytest.mark.parametrize("name", list(GLU_CASES))
def test_glu_matches_mesa_glu(glu_results, name):
    _check_pair(name, glu_results)


# -- GLUT under Xvfb ---------------------------------------------------------------------

def _skip_or_fail(why):
    if os.environ.get("CI"):
        pytest.fail(f"CI must provide the GLUT reference: {why}")
    pytest.skip(why)


@pytest.fixture(scope="module")
def x_display():
    exe = shutil.which("Xvfb")
    if not exe:
        _skip_or_fail("Xvfb is not installed (apt-get install xvfb)")
    rng = random.Random()
    for _ in range(10):
        n = rng.randint(100, 899)
        if os.path.exists(f"/tmp/.X{n}-lock") or os.path.exists(f"/tmp/.X11-unix/X{n}"):
            continue
        proc = subprocess.Popen([exe, f":{n}", "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and proc.poll() is None \
                and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            time.sleep(0.05)
        if proc.poll() is not None:
            continue                     # lost a race for that display number: try another
        try:
            yield f":{n}"
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
        return
    _skip_or_fail("could not start Xvfb")


# name: (real freeglut call, our call, scene options); run in this order in one window,
# so that the teapot's normal cache goes through the same history in both libraries.
TILT = {"rot": [(-70, 1, 0, 0), (20, 0, 0, 1)]}
GLUT_CASES = {
    "solid_sphere": ("GLUT.glutSolidSphere(1.1, 18, 12)", "S.solid_sphere(1.1, 18, 12, gl=GL)", {}),
    "wire_sphere": ("GLUT.glutWireSphere(1.1, 14, 9)", "S.wire_sphere(1.1, 14, 9, gl=GL)", {}),
    "solid_sphere_coarse": ("GLUT.glutSolidSphere(1.1, 3, 2)", "S.solid_sphere(1.1, 3, 2, gl=GL)", {}),
    "solid_cube": ("GLUT.glutSolidCube(1.3)", "S.solid_cube(1.3, gl=GL)", {}),
    "solid_cube_unit": ("GLUT.glutSolidCube(1.0)", "S.solid_cube(1.0, gl=GL)", {}),
    "wire_cube": ("GLUT.glutWireCube(1.3)", "S.wire_cube(1.3, gl=GL)", {}),
    "solid_cone": ("GLUT.glutSolidCone(0.8, 1.6, 16, 4)", "S.solid_cone(0.8, 1.6, 16, 4, gl=GL)",
                   dict(TILT, shift=(0, 0, -0.6))),
    "wire_cone": ("GLUT.glutWireCone(0.8, 1.6, 12, 4)", "S.wire_cone(0.8, 1.6, 12, 4, gl=GL)",
                  dict(TILT, shift=(0, 0, -0.6))),
    "solid_torus": ("GLUT.glutSolidTorus(0.3, 0.85, 12, 20)", "S.solid_torus(0.3, 0.85, 12, 20, gl=GL)",
                    TILT),
    "wire_torus": ("GLUT.glutWireTorus(0.3, 0.85, 8, 14)", "S.wire_torus(0.3, 0.85, 8, 14, gl=GL)", TILT),
    "solid_teapot": ("GLUT.glutSolidTeapot(0.7)", "S.solid_teapot(0.7, gl=GL)", {}),
    "solid_teapot_textured": ("GLUT.glutSolidTeapot(0.7)", "S.solid_teapot(0.7, gl=GL)", {"tex": True}),
    "solid_teapot_resized": ("GLUT.glutSolidTeapot(0.55)", "S.solid_teapot(0.55, gl=GL)", {}),
    "wire_teapot": ("GLUT.glutWireTeapot(0.7)", "S.wire_teapot(0.7, gl=GL)", {}),
    "wire_teapot_resized": ("GLUT.glutWireTeapot(0.6)", "S.wire_teapot(0.6, gl=GL)", {}),
    "solid_tetrahedron": ("GLUT.glutSolidTetrahedron()", "S.solid_tetrahedron(gl=GL)", {}),
    "wire_tetrahedron": ("GLUT.glutWireTetrahedron()", "S.wire_tetrahedron(gl=GL)", {}),
    "solid_octahedron": ("GLUT.glutSolidOctahedron()", "S.solid_octahedron(gl=GL)", {}),
    "wire_octahedron": ("GLUT.glutWireOctahedron()", "S.wire_octahedron(gl=GL)", {}),
    "solid_dodecahedron": ("GLUT.glutSolidDodecahedron()", "S.solid_dodecahedron(gl=GL)", {"scale": 0.6}),
    "wire_dodecahedron": ("GLUT.glutWireDodecahedron()", "S.wire_dodecahedron(gl=GL)", {"scale": 0.6}),
    "solid_icosahedron": ("GLUT.glutSolidIcosahedron()", "S.solid_icosahedron(gl=GL)", {}),
    "wire_icosahedron": ("GLUT.glutWireIcosahedron()", "S.wire_icosahedron(gl=GL)", {}),
    "solid_rhombic_dodecahedron": ("GLUT.glutSolidRhombicDodecahedron()",
                                   "S.solid_rhombic_dodecahedron(gl=GL)", {}),
    "wire_rhombic_dodecahedron": ("GLUT.glutWireRhombicDodecahedron()",
                                  "S.wire_rhombic_dodecahedron(gl=GL)", {}),
    "solid_cylinder": ("GLUT.glutSolidCylinder(0.7, 1.4, 16, 3)", "S.solid_cylinder(0.7, 1.4, 16, 3, gl=GL)",
                       dict(TILT, shift=(0, 0, -0.7))),
    "wire_cylinder": ("GLUT.glutWireCylinder(0.7, 1.4, 12, 3)", "S.wire_cylinder(0.7, 1.4, 12, 3, gl=GL)",
                      dict(TILT, shift=(0, 0, -0.7))),
    "solid_sierpinski_sponge": ("GLUT.glutSolidSierpinskiSponge(2, (0.1, -0.05, 0.0), 1.2)",
                                "S.solid_sierpinski_sponge(2, (0.1, -0.05, 0.0), 1.2, gl=GL)", {}),
    "wire_sierpinski_sponge": ("GLUT.glutWireSierpinskiSponge(2, (0.1, -0.05, 0.0), 1.2)",
                               "S.wire_sierpinski_sponge(2, (0.1, -0.05, 0.0), 1.2, gl=GL)", {}),
}

GLUT_HEADER = '''
import os
os.environ["PYOPENGL_PLATFORM"] = "glx"       # before anything imports OpenGL
'''

GLUT_PROGRAM = r'''
import sys, traceback
sys.path.insert(0, {src!r})
from OpenGL import GL, GLUT
from speculum.glut import shapes as S
CASES = {cases!r}
W, H, OUT = {w}, {h}, {out!r}
from OpenGL.error import NullFunctionError
try:
    GLUT.glutInit([b"speculum-test"])
except NullFunctionError:
    sys.exit(3)                                   # no GLUT library
if not bool(getattr(GLUT, "glutSolidRhombicDodecahedron", None)):
    sys.exit(4)                                   # a GLUT, but not freeglut
GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_SINGLE)
GLUT.glutInitWindowSize(W, H)
GLUT.glutCreateWindow(b"speculum shapes")

def display():
    try:
        out = {{"glut_version": np.array(GLUT.glutGet(0x01FC)),
                "renderer": np.array(GL.glGetString(GL.GL_RENDERER).decode())}}
        for name, (real, mine, opt) in CASES.items():
            for impl, src in (("real", real), ("mine", mine)):
                img, fb = capture(GL, W, H, opt, lambda: eval(src))
                out[name + "/img/" + impl] = img
                out[name + "/fb/" + impl] = fb
        err = GL.glGetError()
        if err:
            raise RuntimeError("GL error 0x%04x" % err)
        np.savez(OUT, **out)
        code = 0
    except BaseException:
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)

GLUT.glutDisplayFunc(display)
GLUT.glutMainLoop()
'''


@pytest.fixture(scope="module")
def glut_results(x_display):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "shapes.npz")
        prog = os.path.join(d, "glut_prog.py")
        with open(prog, "w") as f:
            f.write(GLUT_HEADER + SCENE + GLUT_PROGRAM.format(src=SRC, cases=GLUT_CASES, w=W, h=H, out=out))
        env = dict(os.environ, DISPLAY=x_display, PYOPENGL_PLATFORM="glx")
        env.pop("WAYLAND_DISPLAY", None)
        r = subprocess.run([sys.executable, prog], env=env, capture_output=True, text=True, timeout=300)
        if r.returncode in (3, 4):
            _skip_or_fail("freeglut (libglut.so.3) is not installed" if r.returncode == 3 else
                          "the GLUT library is not freeglut")
        if r.returncode != 0 or not os.path.exists(out):
            raise RuntimeError(f"the GLUT reference program failed ({r.returncode}):\n{r.stderr[-3000:]}")
        with np.load(out) as z:
            return {k: z[k] for k in z.files}


def test_glut_reference_is_freeglut3(glut_results):
    assert int(glut_results["glut_version"]) >= 30000            # freeglut 3.x


@pytest.mark.parametrize("name", list(GLUT_CASES))
def test_glut_matches_freeglut(glut_results, name):
    _check_pair(name, glut_results)
