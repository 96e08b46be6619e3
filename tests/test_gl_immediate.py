"""Immediate mode's record (``gl.immediate``) and the GL path's two triangle rasterizers.

- glBegin/glEnd primitives are recorded as positions plus attribute *changes* and drawn in
  batches: what reaches the pipeline must be what the same vertices give through vertex
  arrays, whatever the pattern of attribute calls (before, between and inside primitives,
  several before one vertex, none at all), and an erroneous primitive must drop alone.
- Opaque triangles in the plain fragment state take ``raster_gl_opaque`` (visibility per
  tile, then shading of the visible fragments); every other state takes ``raster_gl``.
  The two must give the same colour and depth bits: every conformance program is run
  through both.
"""
import importlib.util
import glob
import os

import numpy as np
import pytest

import speculum.gl as gl
import speculum.glu as glu
import speculum.glut as glut
from speculum.gl import draw as gl_draw

HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAMS = sorted(glob.glob(os.path.join(HERE, "conformance", "programs", "*.py")))
SIZE = 48


@pytest.fixture(autouse=True)
def context():
    ctx = gl.create_context(SIZE, SIZE)
    yield ctx
    gl.make_current(None)


def _lit_scene():
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
    gl.glShadeModel(gl.GL_SMOOTH)


def _buffers():
    gl.glFinish()
    ctx = gl.get_current_context()
    return ctx.color.copy(), ctx.depth.copy()


def _random_triangles(rng, n):
    """n triangles: positions (n, 3, 3) in [-1, 1] (z too), unit normals, RGBA colours."""
    pos = rng.uniform(-1, 1, (n, 3, 3))
    nrm = rng.normal(size=(n, 3, 3))
    nrm /= np.linalg.norm(nrm, axis=2, keepdims=True)
    col = rng.uniform(0, 1, (n, 3, 4))
    return pos, nrm, col


def test_immediate_mode_matches_vertex_arrays():
    """Attribute calls in every position: the image equals the vertex-array draw of the
    attributes each vertex should have."""
    rng = np.random.default_rng(7)
    pos, nrm, col = _random_triangles(rng, 40)
    # what each vertex must get, built by the rules of GL's current values
    want_n = np.empty_like(nrm)
    want_c = np.empty_like(col)
    _lit_scene()
    current_n, current_c = np.array([0.0, 0.0, 1.0]), np.array([1.0, 1.0, 1.0, 1.0])
    for t in range(len(pos)):
        kind = t % 4
        if kind == 1:                       # colour set between primitives
            gl.glColor4fv(col[t, 0])
            current_c = col[t, 0]
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(3):
            if kind == 0 or (kind == 2 and k == 1):
                gl.glNormal3f(*nrm[t, k])
                current_n = nrm[t, k]
            if kind == 2:
                gl.glNormal3d(0.0, 0.0, 1.0)  # overridden before the vertex: the last wins
                gl.glNormal3dv(nrm[t, k])
                current_n = nrm[t, k]
            if kind == 3 and k != 2:
                gl.glColor3f(*col[t, k, :3])
                current_c = np.r_[col[t, k, :3], 1.0]
            want_n[t, k], want_c[t, k] = current_n, current_c
            gl.glVertex3fv(pos[t, k])
        gl.glEnd()
    immediate = _buffers()
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), current_n, atol=1e-7)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), current_c, atol=1e-7)

    gl.create_context(SIZE, SIZE)
    _lit_scene()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    v = np.ascontiguousarray(pos.reshape(-1, 3))
    n = np.ascontiguousarray(want_n.reshape(-1, 3))
    c = np.ascontiguousarray(want_c.reshape(-1, 4))
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, v)
    gl.glNormalPointer(gl.GL_DOUBLE, 0, n)
    gl.glColorPointer(4, gl.GL_DOUBLE, 0, c)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(v))
    arrays = _buffers()
    assert immediate[0].any()
    np.testing.assert_array_equal(immediate[0], arrays[0])
    np.testing.assert_array_equal(immediate[1], arrays[1])


def test_slow_and_fast_entry_points_record_the_same():
    """Integer colours (normalised by the full entry point) and float ones, and other
    argument forms, mixed in one primitive give the vertices the same attributes as
    all-float calls."""
    def draw(ints):
        gl.create_context(SIZE, SIZE)
        _lit_scene()
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k, (x, y) in enumerate([(-0.9, -0.9), (0.9, -0.9), (-0.9, 0.9), (0.9, 0.9)]):
            if ints and k % 2:
                gl.glColor3ub(255, 51 * k, 0)
                gl.glNormal3fv(np.array([0.0, 0.0, 1.0], np.float32))
            else:
                gl.glColor3f(1.0, 51 * k / 255.0, 0.0)
                gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glTexCoord2f(x, y)
            gl.glVertex2d(x, y)
        gl.glEnd()
        return _buffers()

    a, b = draw(False), draw(True)
    assert a[0].any()
    np.testing.assert_array_equal(a[0], b[0])


@pytest.mark.parametrize("form", ["scalars", "tuple", "list", "float32 array", "numpy scalars",
                                  "int scalars"])
def test_fast_entry_point_argument_forms(form):
    """Each argument form of glVertex3*, glNormal3* and glColor{3,4}* gives through the
    fast entry points (between glBegin and glEnd) what the full entry points give (the
    same calls while a list is compiled with GL_COMPILE_AND_EXECUTE take those)."""
    def wrap(v):
        return {"scalars": lambda: tuple(float(c) for c in v), "tuple": lambda: (tuple(v),),
                "list": lambda: (list(v),), "float32 array": lambda: (np.array(v, np.float32),),
                "numpy scalars": lambda: tuple(np.float64(c) for c in v),
                "int scalars": lambda: tuple(int(round(c)) for c in v)}[form]()

    def draw(through_list):
        gl.create_context(SIZE, SIZE)
        _lit_scene()
        if through_list:
            gl.glNewList(gl.glGenLists(1), gl.GL_COMPILE_AND_EXECUTE)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (x, y) in enumerate([(-0.9, -0.9), (0.9, -0.9), (-0.9, 0.9)]):
            if k == 1:
                gl.glColor4f(*wrap((0.2, 1.0, 0.0, 1.0)))
            else:
                gl.glColor3f(*wrap((1.0, 0.0, 1.0 if form != "int scalars" else 0.0)))
            gl.glNormal3f(*wrap((0.0, 0.6 if form != "int scalars" else 0.0, 0.8 if form != "int scalars" else 1.0)))
            gl.glVertex3f(*wrap((x * 2, y * 2, 0.0) if form == "int scalars" else (x, y, 0.25)))
        gl.glEnd()
        if through_list:
            gl.glEndList()
        assert gl.glGetError() == gl.GL_NO_ERROR
        return _buffers()

    fast, full = draw(False), draw(True)
    assert fast[0].any()
    np.testing.assert_array_equal(fast[0], full[0])
    np.testing.assert_array_equal(fast[1], full[1])


@pytest.mark.parametrize("call", [lambda: gl.glVertex3f("a", 0, 0), lambda: gl.glVertex3f(0, 0),
                                  lambda: gl.glNormal3f(None, 0, 1), lambda: gl.glColor4f(1, 0, 0),
                                  lambda: gl.glVertex3fv([0.0, 1.0]),
                                  lambda: gl.glVertex3f(0, 0, 0, 1), lambda: gl.glNormal3f(0, 0, 1, 0),
                                  lambda: gl.glVertex3f(0, 0, 0, 1, 2)])
def test_fast_entry_points_fail_as_the_full_ones(call):
    """A malformed call between glBegin and glEnd fails as it does where the full entry
    point takes it (outside any primitive's fast path), and records nothing."""
    def outcome(inside):
        gl.create_context(SIZE, SIZE)
        if inside:
            gl.glBegin(gl.GL_POINTS)
        try:
            call()
        except Exception as e:          # the type of the failure is what is compared
            result = type(e)
        else:
            result = None
        if inside:
            assert len(gl.get_current_context().batch) == 0
            gl.glEnd()
        return result

    inside = outcome(True)
    gl.create_context(SIZE, SIZE)
    gl.glNewList(gl.glGenLists(1), gl.GL_COMPILE_AND_EXECUTE)
    gl.glBegin(gl.GL_POINTS)
    try:
        call()
    except Exception as e:
        full = type(e)
    else:
        full = None
    assert inside is full
    assert inside is not None


def test_fast_entry_points_follow_the_current_context():
    """Switching contexts between glBegin and glEnd: the vertices go to the context
    current at each call (here, none to the other one, which is outside a primitive)."""
    a = gl.create_context(SIZE, SIZE)
    _lit_scene()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    b = gl.create_context(SIZE, SIZE)
    gl.glVertex3f(1.0, -1.0, 0.0)             # b is outside glBegin: ignored
    assert b.batch is None or len(b.batch) == 0
    gl.make_current(a)
    gl.glVertex3f(1.0, -1.0, 0.0)
    gl.glVertex3f(-1.0, 1.0, 0.0)
    gl.glEnd()
    color, _ = _buffers()
    assert color[4, 4].any() and not color[SIZE - 4, SIZE - 4].any()


@pytest.mark.parametrize("n", [0, 1, 4095, 4096, 4097, 3 * 4096 + 5])
def test_a_record_becomes_the_same_float64_array(n):
    """``float_array`` (struct-packed chunks) gives the bits np.array gives a record of
    Python floats, int stamps and NumPy scalars, at every length around its chunk size:
    signed zeros, infinities, NaN and subnormals included."""
    from speculum.gl.immediate import float_array
    rng = np.random.default_rng(n)
    values = [float(v) for v in rng.normal(size=n) * 10.0 ** rng.integers(-300, 300, n)]
    specials = [-0.0, float("inf"), -float("inf"), float("nan"), 5e-324, 7,
                np.float64(0.25), np.float32(1.5), True]
    for k, v in enumerate(specials):
        if k * 7 < n:
            values[k * 7] = v
    out = float_array(values)
    assert out.dtype == np.float64 and out.shape == (n,) and out.flags.writeable
    expected = np.array(values, dtype=np.float64).reshape(n)
    assert np.array_equal(out.view(np.uint64), expected.view(np.uint64))


def test_erroneous_primitive_is_dropped_alone():
    """A primitive whose glEnd raises is not drawn; those batched before it are."""
    _lit_scene()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1, 0, 0)
    gl.glBegin(gl.GL_TRIANGLES)              # left half, kept
    for x, y in [(-1, -1), (0, -1), (-1, 1)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)              # right half, with an error inside
    gl.glVertex2f(0.2, -1)
    gl.glEnable(gl.GL_FOG)                   # not allowed between glBegin and glEnd
    gl.glVertex2f(1, -1)
    gl.glVertex2f(1, 1)
    with pytest.raises(gl.GLError):
        gl.glEnd()
    color, _ = _buffers()
    assert color[SIZE // 2, 2, 0] == 255                  # the first triangle
    assert not color[SIZE // 2, SIZE - 3].any()           # not the second
    gl.glBegin(gl.GL_LINES)                  # a new class after the discarded primitive
    gl.glVertex2f(-1, 0.5)
    gl.glVertex2f(1, 0.5)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_compiled_immediate_mode_replays_the_same():
    """While a list is compiled the calls take the full entry points (to be recorded);
    GL_COMPILE_AND_EXECUTE draws now, and the replay draws the same."""
    def primitive():
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.2, 0.8, 0.4)
        gl.glNormal3f(0, 0, 1)
        for x, y in [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)]:
            gl.glVertex3f(x, y, 0.0)
            gl.glColor3f(0.9, 0.1, 0.3)
        gl.glEnd()

    _lit_scene()
    primitive()
    direct = _buffers()
    gl.create_context(SIZE, SIZE)
    _lit_scene()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE_AND_EXECUTE)
    primitive()
    gl.glEndList()
    executed = _buffers()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glCallList(lst)
    replayed = _buffers()
    np.testing.assert_array_equal(direct[0], executed[0])
    np.testing.assert_array_equal(direct[0], replayed[0])


def _run_program(path, opaque_path):
    spec = importlib.util.spec_from_file_location("paths_prog", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    w, h = getattr(mod, "SIZE", (64, 64))
    gl_draw.OPAQUE_PATH = opaque_path
    try:
        gl.create_context(w, h)
        gl.glViewport(0, 0, w, h)
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        try:
            mod.draw(gl, glu, glut)
        except TypeError:
            mod.draw(gl, glu)
        return _buffers()
    finally:
        gl_draw.OPAQUE_PATH = True


@pytest.mark.parametrize("path", PROGRAMS, ids=[os.path.basename(p)[:-3] for p in PROGRAMS])
def test_opaque_path_matches_general_rasterizer(path):
    """The visibility-buffer path gives raster_gl's colour and depth bits."""
    fast = _run_program(path, True)
    general = _run_program(path, False)
    np.testing.assert_array_equal(fast[0], general[0])
    np.testing.assert_array_equal(fast[1], general[1])


def test_opaque_path_matches_on_dense_overlapping_draws():
    """Many overlapping lit triangles over several draws (state changes between them, every
    depth function the visibility path takes), in perspective, some crossing the near
    plane: equal colour and depth bits."""
    results = []
    for opaque in (True, False):
        gl_draw.OPAQUE_PATH = opaque
        try:
            gl.create_context(97, 61)
            _lit_scene()
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            glu.gluPerspective(50.0, 97 / 61, 0.5, 6.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glTranslatef(0, 0, -2.0)
            pos, nrm, col = _random_triangles(np.random.default_rng(3), 600)
            pos[:, :, 2] *= 1.6                           # some in front of the near plane
            # depth functions the visibility path takes: LESS, LEQUAL (then the same
            # triangles again: equal depths, the later wins), ALWAYS, and no depth test
            # (the last fragment wins, the depth buffer untouched)
            for d, (func, shade, span) in enumerate([
                    (gl.GL_LESS, gl.GL_SMOOTH, (0, 200)), (gl.GL_LEQUAL, gl.GL_FLAT, (200, 400)),
                    (gl.GL_LEQUAL, gl.GL_SMOOTH, (200, 400)), (gl.GL_ALWAYS, gl.GL_SMOOTH, (400, 450)),
                    (None, gl.GL_SMOOTH, (450, 600))]):
                gl.glShadeModel(shade)
                if func is None:
                    gl.glDisable(gl.GL_DEPTH_TEST)
                else:
                    gl.glDepthFunc(func)
                gl.glBegin(gl.GL_TRIANGLES)
                for t in range(*span):
                    for k in range(3):
                        gl.glColor4fv(col[t, k] if d != 2 else col[t, k, ::-1])
                        gl.glNormal3fv(nrm[t, k])
                        gl.glVertex3fv(pos[t, k])
                gl.glEnd()
            results.append(_buffers())
        finally:
            gl_draw.OPAQUE_PATH = True
    assert (results[0][1] < 1).mean() > 0.3
    np.testing.assert_array_equal(results[0][0], results[1][0])
    np.testing.assert_array_equal(results[0][1], results[1][1])


def _triangles(pos, nrm, col):
    gl.glBegin(gl.GL_TRIANGLES)
    for t in range(len(pos)):
        for k in range(3):
            gl.glColor4fv(col[t, k])
            gl.glNormal3fv(nrm[t, k])
            gl.glVertex3fv(pos[t, k])
    gl.glEnd()


def test_a_pending_clear_is_what_every_reader_and_draw_sees():
    """A glClear of the whole window is written by the next opaque draw as it draws
    (``Context.color``): over a framebuffer that held an earlier frame, with a clear
    colour and depth unlike a new context's, the next frame's draws (Gouraud, flat, fogged
    through the span shader, the depth test against the cleared 0.7, tiles left
    untouched) give raster_gl's bits, which fills the buffers first; pixels no draw
    covers hold the clear values, and a read with no draw after the clear sees them."""
    w, h = 150, 70                                  # 3 x 2 tiles, partial ones on two sides
    rng = np.random.default_rng(5)
    first = _random_triangles(rng, 80)
    second = _random_triangles(rng, 30)
    second[0][:, :, :2] = second[0][:, :, :2] * 0.3 - 0.5       # a corner of the window
    second[0][:, :, 2] = rng.uniform(-1, 0.8, second[0].shape[:2])  # some behind 0.7
    clear_rgba = np.array([0.2, 0.4, 0.6, 0.8], np.float32)
    want_word = np.floor(clear_rgba * 255 + 0.5).astype(np.uint8)
    results = []
    for opaque in (True, False):
        gl_draw.OPAQUE_PATH = opaque
        try:
            gl.create_context(w, h)
            gl.glViewport(0, 0, w, h)
            _lit_scene()
            gl.glViewport(0, 0, w, h)
            _triangles(*first)
            gl.glFinish()
            gl.glClearColor(*clear_rgba)
            gl.glClearDepth(0.7)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glShadeModel(gl.GL_SMOOTH)
            _triangles(second[0][:10], second[1][:10], second[2][:10])
            gl.glShadeModel(gl.GL_FLAT)
            _triangles(second[0][10:20], second[1][10:20], second[2][10:20])
            gl.glShadeModel(gl.GL_SMOOTH)
            gl.glEnable(gl.GL_FOG)
            _triangles(second[0][20:], second[1][20:], second[2][20:])
            gl.glDisable(gl.GL_FOG)
            results.append(_buffers())
        finally:
            gl_draw.OPAQUE_PATH = True
    color, depth = results[0]
    np.testing.assert_array_equal(color, results[1][0])
    np.testing.assert_array_equal(depth, results[1][1])
    untouched = depth == np.float32(0.7)
    assert 0.3 < untouched.mean() < 1.0
    assert (color[untouched] == want_word).all()
    # the far tiles, which no draw of the second frame touches, are cleared too
    assert (color[:, 128:] == want_word).all() and (depth[:, 128:] == np.float32(0.7)).all()
    # a read with no draw after the clear: the cleared buffers
    _triangles(*first)
    gl.glFinish()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ctx = gl.get_current_context()
    assert ctx.clear_word >= 0 and ctx.clear_z == np.float32(0.7)
    px = np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                       np.uint8).reshape(h, w, 4)
    assert (px == want_word).all()
    z = np.asarray(gl.glReadPixels(0, 0, w, h, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)).reshape(h, w)
    assert np.allclose(z, 0.7)
    assert ctx.clear_word == -1 and ctx.clear_z == -1.0


def test_array_element_takes_the_recorded_current_values():
    """glArrayElement inside glBegin reads the current normal and colour set by the fast
    entry points (which only record them until glEnd)."""
    v = np.array([[-0.9, -0.9, 0.0], [0.9, -0.9, 0.0], [0.0, 0.9, 0.0]])

    def draw(elements):
        gl.create_context(SIZE, SIZE)
        _lit_scene()
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_DOUBLE, 0, v)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0.6, 0.0, 0.8)
        gl.glColor3f(0.9, 0.5, 0.1)
        for k in range(3):
            if elements:
                gl.glArrayElement(k)
            else:
                gl.glVertex3dv(v[k])
        gl.glEnd()
        return _buffers()

    a, b = draw(True), draw(False)
    assert a[0][SIZE // 2, SIZE // 2, 0] > 0
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [0.6, 0.0, 0.8], atol=1e-7)


# --------------------------------------------------------------------------- display lists
def _list_program(gl_):
    """Primitives of every class with attributes set in, between and before them, some
    left to the values current at the call; and one primitive with glMaterial inside
    (which stays a list of calls)."""
    gl_.glColor3f(0.2, 0.9, 0.3)                        # set in the list, before a primitive
    gl_.glBegin(gl_.GL_TRIANGLES)
    for x, y in [(-0.9, -0.9), (0.0, -0.9), (-0.9, 0.0)]:
        gl_.glVertex2f(x, y)                            # normal: the one current at the call
    gl_.glEnd()
    gl_.glBegin(gl_.GL_QUADS)
    for k, (x, y) in enumerate([(0.1, -0.9), (0.9, -0.9), (0.9, -0.1), (0.1, -0.1)]):
        gl_.glNormal3f(0.3 * k, 0.2, 1.0)
        gl_.glColor4ub(255, 40 * k, 10, 255)
        gl_.glVertex3f(x, y, -0.2 * k)
    gl_.glEnd()
    gl_.glVertex2f(5.0, 5.0)                            # outside glBegin: does nothing
    gl_.glBegin(gl_.GL_LINES)                           # another class
    gl_.glVertex2f(-0.9, 0.5)
    gl_.glVertex2f(0.9, 0.6)
    gl_.glEnd()
    gl_.glBegin(gl_.GL_TRIANGLE_FAN)                    # glMaterial inside: stays calls
    gl_.glMaterialfv(gl_.GL_FRONT_AND_BACK, gl_.GL_DIFFUSE, [0.9, 0.2, 0.2, 1.0])
    for x, y in [(-0.8, 0.1), (-0.1, 0.1), (-0.1, 0.4), (-0.8, 0.4)]:
        gl_.glVertex2f(x, y)
    gl_.glEnd()
    gl_.glBegin(gl_.GL_POINTS)
    gl_.glTexCoord2f(0.5, 0.5)
    gl_.glVertex2f(0.5, 0.5)
    gl_.glEnd()
    gl_.glNormal3f(0.0, 0.6, 0.8)                       # left current after the list


def _list_scene(before):
    _lit_scene()
    gl.glPointSize(3.0)
    gl.glLineWidth(2.0)
    gl.glNormal3f(*before)                              # the values current at the call


def test_compiled_display_list_matches_direct_execution():
    """A list's immediate-mode runs are compiled to arrays at glEndList: calling it draws
    what executing its calls draws, with the unset attributes taken at the call, and leaves
    the same current values."""
    results = []
    for via_list in (False, True):
        gl.create_context(SIZE, SIZE)
        lst = None
        if via_list:
            lst = gl.glGenLists(1)
            gl.glNewList(lst, gl.GL_COMPILE)
            _list_program(gl)
            gl.glEndList()
        images = []
        for before in [(0.0, 0.0, 1.0), (0.7, 0.0, 0.7)]:   # two calls, different state
            _list_scene(before)
            if via_list:
                gl.glCallList(lst)
            else:
                _list_program(gl)
            images.append(_buffers())
        state = [tuple(np.round(gl.glGetFloatv(q), 6)) for q in
                 (gl.GL_CURRENT_NORMAL, gl.GL_CURRENT_COLOR, gl.GL_CURRENT_TEXTURE_COORDS)]
        results.append((images, state))
    (direct, s_direct), (listed, s_listed) = results
    assert not np.array_equal(direct[0][0], direct[1][0])   # the call-time normal matters
    for a, b in zip(direct, listed):
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])
    assert s_direct == s_listed


def test_display_list_is_compiled_into_replays():
    """The runs become compiled replays; the primitive with glMaterial inside stays calls,
    as does a primitive the list leaves open."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    _list_program(gl)
    gl.glBegin(gl.GL_TRIANGLES)                          # left open: glEnd comes later
    gl.glVertex2f(0, 0)
    gl.glEndList()
    calls = gl.get_current_context().lists[lst]
    names = [fn.__name__ for fn, _ in calls]
    # triangles and quads; lines (another class); points and the last normal
    assert names.count("compiled immediate mode") == 3
    assert "glMaterialfv" in names and names[-2:] == ["glBegin", "glVertex2f"]
    _lit_scene()
    gl.glCallList(lst)
    gl.glVertex2f(1, 0)
    gl.glVertex2f(0, 1)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_display_list_errors_still_come_at_the_call():
    """A run that cannot be compiled (an invalid primitive) stays calls: the error is
    reported when the list is called, as before."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(0x7777)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glEndList()
    with pytest.raises(gl.GLError) as e:
        gl.glCallList(lst)
    assert e.value.err == gl.GL_INVALID_ENUM


def _smooth_window_context(w, h, clear):
    """A new w x h context cleared to ``clear`` (RGBA), depth test on, smooth shading,
    one GL unit per pixel from the window's lower left corner (glOrtho 0..w, 0..h)."""
    gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(*clear)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def test_opaque_rows_keep_the_pixels_between_short_runs():
    """Gouraud stripes 1 to 9 pixels wide with gaps of 1 to 3 pixels between them, over a
    cleared colour, on a framebuffer 150 pixels wide (its last tile column partial): the
    row pass writes runs in whole steps of eight pixels into scratch, so a step past a
    run's end must not reach a gap, the row's end or the next tile.  Both rasterizers give
    the same bits, and the gaps keep the clear colour."""
    w, h = 150, 20
    results = []
    for opaque in (True, False):
        gl_draw.OPAQUE_PATH = opaque
        try:
            _smooth_window_context(w, h, (0.2, 0.4, 0.6, 1.0))
            x, k, gaps = 0, 0, []
            gl.glBegin(gl.GL_QUADS)
            while x < w:
                width, gap = 1 + k % 9, 1 + k % 3
                x1 = min(x + width, w)
                for (vx, vy, c) in ((x, 0, (1, 0, 0)), (x1, 0, (0, 1, 0)),
                                    (x1, h, (0, 0, 1)), (x, h, (1, 1, 0))):
                    gl.glColor3f(*c)
                    gl.glVertex3f(vx, vy, 0.25 * (k % 4) - 0.5)
                gaps.extend(range(x1, min(x1 + gap, w)))
                x, k = x1 + gap, k + 1
            gl.glEnd()
            results.append(_buffers())
        finally:
            gl_draw.OPAQUE_PATH = True
    color = results[0][0]
    np.testing.assert_array_equal(color, results[1][0])
    np.testing.assert_array_equal(results[0][1], results[1][1])
    clear = np.array([51, 102, 153, 255], np.uint8)
    assert (color[:, gaps] == clear).all()
    drawn = np.setdiff1d(np.arange(w), gaps)
    assert (color[:, drawn] != clear).any(axis=2).all()


def _gouraud_quad_rows(w, h, x0, x1, left, right, opaque):
    """A smooth-shaded quad from column x0 to x1 (window units, orthographic, over the
    framebuffer's full height), colour ``left`` at x0 and ``right`` at x1: the colour
    buffer through one rasterizer."""
    gl_draw.OPAQUE_PATH = opaque
    try:
        _smooth_window_context(w, h, (0, 0, 0, 0))
        gl.glBegin(gl.GL_QUADS)
        for (vx, vy, c) in ((x0, 0, left), (x1, 0, right), (x1, h, right), (x0, h, left)):
            gl.glColor4f(*c)
            gl.glVertex2f(vx, vy)
        gl.glEnd()
        return _buffers()[0]
    finally:
        gl_draw.OPAQUE_PATH = True


@pytest.mark.parametrize("opaque", [True, False])
def test_gouraud_colours_are_the_closed_form_at_every_pixel(opaque):
    """Colours interpolated along rows (both rasterizers: the same float32 form, from the
    first column of each 64-pixel tile) against the closed form: red rising linearly from
    0 at x = 0 to 1 at x = 150 is (i + 0.5) / 150 at column i, whose byte
    floor(255 v + 0.5) is never within 0.05 of a rounding tie, so every pixel must be
    exact; a constant channel (green 0.3, alpha 0.6) stays exactly its byte.  A narrow
    quad far from its tile's first column (columns 121-127: 57-63 columns from the
    anchor at 64) checks the cancellation of the form's terms there."""
    w, h = 150, 9
    color = _gouraud_quad_rows(w, h, 0, w, (0.0, 0.3, 1.0, 0.6), (1.0, 0.3, 0.0, 0.6), opaque)
    i = np.arange(w)
    red = np.floor(255 * (i + 0.5) / w + 0.5).astype(np.uint8)
    np.testing.assert_array_equal(color[:, :, 0], np.broadcast_to(red, (h, w)))
    np.testing.assert_array_equal(color[:, :, 2], np.broadcast_to(255 - red, (h, w)))
    assert (color[:, :, 1] == 77).all() and (color[:, :, 3] == 153).all()   # 0.3, 0.6
    narrow = _gouraud_quad_rows(w, h, 121, 128, (0.0, 0.0, 0.0, 1.0), (1.0, 1.0, 1.0, 1.0),
                                opaque)
    cols = np.arange(121, 128)
    exact = 255 * (cols + 0.5 - 121) / 7
    assert (np.abs(narrow[:, 121:128, 0].astype(float) - exact) <= 0.5 + 1e-3).all()
    assert (narrow[:, :121] == 0).all() and (narrow[:, 128:] == 0).all()


def _strip_program(gl_):
    """A grid of triangle strips whose vertices are shared between neighbouring strips,
    with a normal and a colour per vertex (two strips' copies of a vertex are equal
    calls), a fan, a quad strip and a polygon; the texture coordinate is left to the
    value current at the call."""
    n = 7
    for i in range(n):
        gl_.glBegin(gl_.GL_TRIANGLE_STRIP)
        for j in range(n + 1):
            for y in (i, i + 1):
                u, v = -0.9 + 1.8 * j / n, -0.9 + 1.2 * y / n
                gl_.glNormal3f(0.3 * u, 0.4 * v, 1.0)
                gl_.glColor4f(0.5 + 0.5 * u, 0.5 + 0.5 * v, 0.3, 1.0)
                gl_.glVertex3f(u, v, 0.2 * u * v)
        gl_.glEnd()
    gl_.glColor3f(0.9, 0.8, 0.1)
    gl_.glBegin(gl_.GL_TRIANGLE_FAN)
    for x, y in [(0.0, 0.6), (-0.3, 0.4), (-0.2, 0.9), (0.2, 0.9), (0.3, 0.4)]:
        gl_.glVertex2f(x, y)
    gl_.glEnd()
    gl_.glBegin(gl_.GL_QUAD_STRIP)
    for x in (-0.9, -0.7, -0.5):
        gl_.glVertex2f(x, 0.5)
        gl_.glVertex2f(x, 0.8)
    gl_.glEnd()
    gl_.glBegin(gl_.GL_POLYGON)
    for x, y in [(0.5, 0.4), (0.9, 0.4), (0.9, 0.8), (0.7, 0.9), (0.5, 0.8)]:
        gl_.glVertex2f(x, y)
    gl_.glEnd()


@pytest.mark.parametrize("state", ["smooth", "flat", "two_sided_culled", "lines"])
def test_shared_vertices_draw_the_same_bits(state, monkeypatch):
    """A display list's vertices that several primitives share are transformed and lit
    once (``immediate.SharedVertices``): the list then draws what executing its calls
    draws, bit for bit, and what the list draws with sharing turned off; the draw really
    ran on the distinct vertices.  Under GL_LINE polygon mode the list is drawn from its
    full arrays."""
    import speculum.gl.api as api
    import speculum.gl.immediate as immediate
    seen = []
    real = api.draw

    def recorded(*args, **kwargs):
        seen.append((len(args[2]), kwargs.get("triangles") is not None))
        return real(*args, **kwargs)

    monkeypatch.setattr(api, "draw", recorded)

    def frame(how):
        gl.create_context(SIZE, SIZE)
        if how != "direct":
            if how == "unshared":
                monkeypatch.setattr(immediate, "SHARED_AT_MOST", 0.0)
            lst = gl.glGenLists(1)
            gl.glNewList(lst, gl.GL_COMPILE)
            _strip_program(gl)
            gl.glEndList()
            monkeypatch.setattr(immediate, "SHARED_AT_MOST", 0.9)
        _lit_scene()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glTexCoord2f(0.25, 0.75)
        if state == "flat":
            gl.glShadeModel(gl.GL_FLAT)
        if state == "two_sided_culled":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_FRONT)
        if state == "lines":
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glRotatef(20.0, 1.0, 0.3, 0.0)
        del seen[:]
        if how == "direct":
            _strip_program(gl)
        else:
            gl.glCallList(lst)
        out = _buffers()
        return out, list(seen)

    (direct, _), (shared, drawn), (unshared, drawn_unshared) = (
        frame(how) for how in ("direct", "shared", "unshared"))
    assert direct[0].any()
    for a, b, c in zip(direct, shared, unshared):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)
    n = 7 * 2 * 8 + 5 + 6 + 5                   # the primitives' vertices
    assert drawn_unshared == [(n, False)]
    if state == "lines":
        assert drawn == [(n, False)]
    else:
        # the strips' 8 x 8 grid vertices, the fan, quad strip and polygon's own
        assert drawn == [(8 * 8 + 5 + 6 + 5, True)]


@pytest.mark.parametrize("mode", ["triangles", "strip", "list", "two_draws", "lines"])
def test_draw_elements_fetch_each_element_once(mode, monkeypatch):
    """glDrawElements of a mesh whose elements repeat runs the vertex stage once per
    element used (``api._indexed_attributes``): the image is, bit for bit, glDrawArrays
    of the same vertices written out, and the current colour is the last element's.
    Also compiled into a display list; and the draws that take the written-out vertices
    after all: two glDrawElements queued into one draw, and GL_LINE polygon mode."""
    import speculum.gl.api as api
    seen = []
    real = api.draw

    def recorded(*args, **kwargs):
        seen.append(len(args[2]))
        return real(*args, **kwargs)

    monkeypatch.setattr(api, "draw", recorded)
    # a 6 x 6 grid of vertices (the last one unused), ubyte colours (normalised at fetch)
    g = 6
    u, v = np.meshgrid(np.linspace(-0.9, 0.9, g), np.linspace(-0.9, 0.9, g))
    verts = np.stack([u.ravel(), v.ravel(), 0.3 * u.ravel() * v.ravel()], 1)
    nrms = np.stack([0.3 * u.ravel(), -0.2 * v.ravel(), np.ones(g * g)], 1)
    cols = np.random.default_rng(3).integers(0, 256, (g * g, 4)).astype(np.uint8)
    if mode == "strip":
        prim = gl.GL_TRIANGLE_STRIP
        # the rows of the grid in one strip, joined by degenerate triangles: each inner
        # row's vertices are in two of its runs
        idx = []
        for r in range(g - 1):
            run = [k for c in range(g) for k in (r * g + c, (r + 1) * g + c)]
            idx += ([idx[-1], run[0]] if idx else []) + run
        idx = np.array(idx)
    else:
        prim = gl.GL_TRIANGLES
        quads = [(r * g + c, r * g + c + 1, (r + 1) * g + c + 1, (r + 1) * g + c)
                 for r in range(g - 1) for c in range(g - 1) if (r, c) != (g - 2, g - 2)]
        idx = np.array([q[k] for q in quads for k in (0, 1, 2, 0, 2, 3)])
    idx = idx.astype(np.uint32)

    def frame(indexed):
        gl.create_context(SIZE, SIZE)
        _lit_scene()
        gl.glRotatef(25.0, 0.4, 1.0, 0.0)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
            gl.glEnableClientState(array)
        gl.glColor4f(0.1, 0.2, 0.3, 0.4)
        if mode == "lines":
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        del seen[:]
        if indexed and mode == "two_draws":
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, verts)
            gl.glNormalPointer(gl.GL_DOUBLE, 0, nrms)
            gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, cols)
            half = len(idx) // 6 * 3
            gl.glDrawElements(prim, half, gl.GL_UNSIGNED_INT, idx[:half])
            gl.glDrawElements(prim, len(idx) - half, gl.GL_UNSIGNED_INT, idx[half:])
        elif indexed:
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, verts)
            gl.glNormalPointer(gl.GL_DOUBLE, 0, nrms)
            gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, cols)
            if mode == "list":
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glDrawElements(prim, len(idx), gl.GL_UNSIGNED_INT, idx)
                gl.glEndList()
                gl.glCallList(lst)
            else:
                gl.glDrawElements(prim, len(idx), gl.GL_UNSIGNED_INT, idx)
        else:
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, np.ascontiguousarray(verts[idx]))
            gl.glNormalPointer(gl.GL_DOUBLE, 0, np.ascontiguousarray(nrms[idx]))
            gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, np.ascontiguousarray(cols[idx]))
            gl.glDrawArrays(prim, 0, len(idx))
        out = _buffers()
        return out, list(seen), tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR))

    (written, n_written, c_written), (indexed, n_indexed, c_indexed) = frame(False), frame(True)
    assert written[0].any()
    np.testing.assert_array_equal(written[0], indexed[0])
    np.testing.assert_array_equal(written[1], indexed[1])
    assert n_written == [len(idx)]
    if mode in ("two_draws", "lines"):
        assert n_indexed == [len(idx)]
    else:
        assert n_indexed == [len(np.unique(idx))] and len(np.unique(idx)) < len(idx)
    if mode != "list":
        assert c_written == c_indexed
        np.testing.assert_allclose(c_indexed, cols[idx[-1]] / 255.0, atol=1e-6)


def test_draw_elements_sparse_and_out_of_range_indices():
    """glDrawElements with a few indices near the end of a long vertex array takes the
    elements it uses (sorted, no table as long as the array) and draws what glDrawArrays
    of them written out draws; an index past the array's end is the same clear error as
    without sharing, raised before anything is drawn or allocated for it."""
    rng = np.random.default_rng(5)
    verts = rng.uniform(-0.9, 0.9, (20000, 3))
    idx = np.array([19990, 19991, 19992, 19990, 19992, 19993, 19991, 19993, 19992],
                   np.uint32)
    images = []
    for indexed in (True, False):
        gl.create_context(SIZE, SIZE)
        _lit_scene()
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        if indexed:
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, verts)
            gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)
        else:
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, np.ascontiguousarray(verts[idx]))
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(idx))
        images.append(_buffers())
    assert images[0][0].any()
    np.testing.assert_array_equal(images[0][0], images[1][0])
    np.testing.assert_array_equal(images[0][1], images[1][1])
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, verts[:3].copy())
    bad = np.array([0, 1, 2, 0, 2, 2 ** 31], np.uint32)
    with pytest.raises(IndexError, match="past its end"):
        gl.glDrawElements(gl.GL_TRIANGLES, len(bad), gl.GL_UNSIGNED_INT, bad)


def test_distinct_rows_compares_bits_and_keeps_first_order():
    """``immediate.distinct_rows``: rows numbered in the order they first occur, each
    row's number, exact copies merged and nothing else (-0.0 is not 0.0)."""
    from speculum.gl.immediate import distinct_rows
    key = np.array([[3.0, 1.0], [1.0, 2.0], [3.0, 1.0], [-0.0, 0.0], [0.0, 0.0],
                    [1.0, 2.0], [np.nan, 1.0], [np.nan, 1.0]])
    first, index = distinct_rows(key)
    assert first.tolist() == [0, 1, 3, 4, 6]
    assert index.tolist() == [0, 1, 0, 2, 3, 1, 4, 4]
    assert index.dtype == np.int32
    np.testing.assert_array_equal(key[first][index].view(np.int64), key.view(np.int64))
    first, index = distinct_rows(np.zeros((0, 3)))
    assert len(first) == 0 and len(index) == 0


@pytest.fixture
def draw_calls(monkeypatch):
    """The mode of every draw the GL API hands to the pipeline (``gl.draw.draw``), in
    order."""
    import speculum.gl.api as api
    calls = []
    real = api.draw

    def counted(*args, **kwargs):
        calls.append(args[1])
        return real(*args, **kwargs)

    monkeypatch.setattr(api, "draw", counted)
    return calls


def _objects(flush_each, normal_mode):
    """A dozen small lit objects, each drawn between glPushMatrix and glPopMatrix with
    its own translation, rotation and scale (one mirrored, one non-uniform, one flat to
    a plane: a singular matrix) and its own glMaterial: triangle strips, quads (one,
    object 3, past the viewport's side: llvmpipe splits the quads of its vertex batch,
    which a matrix change ends, along v1-v3, and object 1's along v0-v2), and lines and
    points among them.  flush_each: glFlush after every object."""
    _lit_scene()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    if normal_mode is not None:
        gl.glEnable(normal_mode)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(12.0, 0.3, 1.0, 0.0)
    F = gl.GL_FRONT_AND_BACK
    for k in range(12):
        gl.glPushMatrix()
        gl.glTranslatef(-0.82 + 0.15 * k, 0.6 - 0.11 * k, 0.05 * (k % 3))
        gl.glRotatef(17.0 * k, 0.2, 0.5, 1.0)
        scale = [(1.0, 1.0, 1.0), (-0.8, 0.8, 0.8), (1.6, 0.5, 1.0), (1.0, 1.0, 0.0)][k % 4]
        gl.glScalef(*scale)
        gl.glMaterialfv(F, gl.GL_DIFFUSE, [0.1 + 0.07 * k, 0.9 - 0.06 * k, 0.4, 1.0])
        gl.glMaterialfv(F, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
        gl.glMaterialf(F, gl.GL_SHININESS, 5.0 + 3.0 * k)
        if k % 5 == 4:
            gl.glBegin(gl.GL_LINES if k % 2 else gl.GL_POINTS)
            for x in (-0.1, 0.1, 0.05, -0.07):
                gl.glNormal3f(x, 0.3, 1.0)
                gl.glVertex3f(x, 0.13 * x + 0.01, 0.0)
            gl.glEnd()
        elif k % 3 == 1 or k == 3:
            # an emission per vertex, bright on one diagonal: the quad's colours are far
            # from affine, so the diagonal it is split along shows
            gl.glBegin(gl.GL_QUADS)
            for (x, y), c in zip([(-0.23, -0.21), (0.22, -0.2), (0.24, 0.23), (-0.2, 0.22)],
                                 [0.9, 0.0, 0.7, 0.1]):
                gl.glMaterialfv(F, gl.GL_EMISSION, [c, c, c, 1.0])
                gl.glNormal3f(c - 0.5, 0.5 - c, 1.0)
                gl.glVertex3f(x + (1.0 if k == 3 else 0.0), y, 0.1 * c)
            gl.glEnd()
            gl.glMaterialfv(F, gl.GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
        else:
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            for i in range(6):
                gl.glNormal3f(0.2 * (i - 2.5), 0.3, 1.0)
                gl.glVertex3f(-0.15 + 0.06 * i, 0.1 if i % 2 else -0.1, 0.02 * i)
            gl.glEnd()
        gl.glPopMatrix()
        if flush_each:
            gl.glFlush()
    return _buffers()


@pytest.mark.parametrize("normal_mode", [None, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL],
                         ids=["plain", "normalize", "rescale"])
def test_batch_across_matrix_and_material_changes(normal_mode, draw_calls):
    """glPushMatrix / glTranslate / glRotate / glScale / glPopMatrix and glMaterial between
    primitives no longer flush the batch: each primitive is transformed by the modelview
    current at its glBegin and lit with the material current at its vertices.  The image
    and depth must be those of the same program drawn object by object (glFlush after
    each), bit for bit, and the batched program must reach the pipeline as one draw per
    class run, not one per object."""
    calls = draw_calls
    one_by_one = _objects(True, normal_mode)
    draws_one_by_one = len(calls)
    calls.clear()
    gl.create_context(SIZE, SIZE)
    batched = _objects(False, normal_mode)
    assert draws_one_by_one == 12
    # objects 4 and 9 (points, lines) break the triangle runs: 5 draws
    assert len(calls) == 5, calls
    assert (batched[0][..., :3] > 0).any(axis=2).sum() > 100       # the objects show
    np.testing.assert_array_equal(batched[0], one_by_one[0])
    np.testing.assert_array_equal(batched[1], one_by_one[1])


def test_matrix_calls_flush_outside_the_modelview():
    """A projection or texture matrix applies to the whole batch: changing one draws what
    was queued first (the queued quad keeps the projection it was issued under)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in [(-0.5, -0.5), (0.0, -0.5), (0.0, 0.0), (-0.5, 0.0)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glTranslatef(0.6, 0.6, 0.0)         # must not move the quad above
    gl.glMatrixMode(gl.GL_MODELVIEW)
    img, _ = _buffers()
    # the quad covers window x, y in [12, 24): the lower-left quarter's upper half
    assert img[18, 18, 0] == 255
    assert img[18 + 14, 18 + 14, 0] == 0


def test_load_matrix_takes_the_values_at_the_call():
    """glLoadMatrixd copies its argument (GL takes the values at the call): changing the
    caller's array afterwards moves nothing, batched or not."""
    m = np.eye(4)
    gl.glLoadMatrixd(m)
    m[3, 0] = 0.5               # (column-major: a translation by 0.5 in x, if it leaked)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in [(-0.2, -0.2), (0.2, -0.2), (0.0, 0.2)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    img, _ = _buffers()
    assert img[SIZE // 2, SIZE // 2, 1] == 255
    assert img[SIZE // 2, SIZE // 2 + 12, 1] == 0
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), np.eye(4))


def _queued_objects(flush_each):
    """Objects drawn by a display list (compiled immediate mode), glDrawArrays and
    glDrawElements (quads: llvmpipe splits an indexed draw's along v1-v3) and glBegin /
    glEnd in turn, each with its own matrix and material (the list is called by several
    objects; one glDrawArrays reaches past the viewport's side).  The quads' colours are
    red, black, green, black at their corners (colour material), so the diagonal they are
    split along shows."""
    _lit_scene()
    gl.glEnable(gl.GL_NORMALIZE)
    RKGK = np.array([(1.0, 0, 0, 1), (0, 0, 0, 1), (0, 1.0, 0, 1), (0, 0, 0, 1)])
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(6):
        gl.glNormal3f(0.2 * (i - 2.5), 0.3, 1.0)
        gl.glVertex3f(-0.15 + 0.06 * i, 0.1 if i % 2 else -0.1, 0.02 * i)
    gl.glEnd()
    gl.glEndList()
    quad = np.array([(-0.2, -0.19, 0.0), (0.21, -0.2, 0.05), (0.19, 0.2, 0.1), (-0.2, 0.21, 0.0)])
    qn = np.array([(0.4, -0.4, 1.0), (-0.5, 0.1, 1.0), (0.0, 0.6, 1.0), (0.3, 0.3, 1.0)])
    tri = np.array([(-0.2, -0.15, 0.0), (0.2, -0.17, 0.0), (0.01, 0.2, 0.1)])
    F = gl.GL_FRONT_AND_BACK
    for k in range(10):
        gl.glPushMatrix()
        gl.glTranslatef(-0.8 + 0.17 * k, 0.7 - 0.15 * k, 0.0)
        gl.glRotatef(23.0 * k, 0.3, 0.4, 1.0)
        gl.glMaterialfv(F, gl.GL_SPECULAR, [0.1 * k, 0.1 * k, 0.1 * k, 1.0])
        gl.glMaterialf(F, gl.GL_SHININESS, 3.0 + 2.0 * k)
        gl.glColor3f(0.2 + 0.07 * k, 0.8 - 0.05 * k, 0.3)
        kind = k % 4
        if kind == 0:
            gl.glCallList(lst)
        elif kind == 1:
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, tri + (1.0 if k == 5 else 0.0))
            gl.glNormalPointer(gl.GL_DOUBLE, 0, np.array([(0, 0, 1.0)] * 3))
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
            gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        elif kind == 2:
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, quad)
            gl.glNormalPointer(gl.GL_DOUBLE, 0, qn)
            gl.glColorPointer(4, gl.GL_DOUBLE, 0, RKGK)
            gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        else:
            gl.glBegin(gl.GL_QUADS)
            for p, nv, c in zip(quad, qn, RKGK):
                gl.glColor4f(*c)
                gl.glNormal3f(*nv)
                gl.glVertex3f(*p)
            gl.glEnd()
        gl.glPopMatrix()
        if flush_each:
            gl.glFlush()
    return _buffers()


def test_lists_and_vertex_arrays_join_the_queued_draw(draw_calls):
    """glCallList and glDrawArrays / glDrawElements per object queue their arrays behind
    the objects before them (and the immediate-mode batch closes into the queue): the
    scene is one draw, with the bits of drawing each object alone."""
    calls = draw_calls
    one_by_one = _queued_objects(True)
    assert len(calls) == 10
    calls.clear()
    gl.create_context(SIZE, SIZE)
    queued = _queued_objects(False)
    assert len(calls) == 1, calls
    assert (queued[0][..., :3] > 0).any(axis=2).sum() > 100
    np.testing.assert_array_equal(queued[0], one_by_one[0])
    np.testing.assert_array_equal(queued[1], one_by_one[1])


def test_material_table_follows_glMaterial_between_frames():
    """The pipeline's material row is kept on the material state until a field of it is
    set: a glMaterial between two frames (nothing queued, the state written in place)
    must reach the next draw, and glPushAttrib / glPopAttrib's copies must keep theirs."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])

    def frame(diffuse):
        if diffuse is not None:
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, diffuse)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in [(-0.6, -0.6), (0.6, -0.6), (0.0, 0.6)]:
            gl.glVertex2f(x, y)
        gl.glEnd()
        img, _ = _buffers()
        return img[SIZE // 2, SIZE // 2, :3].tolist()

    assert frame([1.0, 0.0, 0.0, 1.0]) == [255, 0, 0]
    assert frame([0.0, 1.0, 0.0, 1.0]) == [0, 255, 0]
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    assert frame([0.0, 0.0, 1.0, 1.0]) == [0, 0, 255]
    gl.glPopAttrib()
    assert frame(None) == [0, 255, 0]


def test_material_rows_are_patched_as_they_would_be_built():
    """glMaterial on a state whose table row is kept patches the row
    (``MaterialState.__setattr__``): each field, on shallow copies that share the row,
    gives the row a state with those fields builds afresh."""
    from speculum.gl.state import MaterialState
    rng = np.random.default_rng(3)
    m = MaterialState()
    m.row()
    for name in ["diffuse", "ambient", "specular", "emission", "shininess", "diffuse"] * 3:
        m = m.shallow_copy()
        setattr(m, name, float(rng.uniform(0, 128)) if name == "shininess"
                else rng.uniform(0, 1, 4))
        fresh = MaterialState()
        for field in ("ambient", "diffuse", "specular", "emission", "shininess"):
            setattr(fresh, field, getattr(m, field))
        assert m.row() == fresh.row()
        assert len(m.row()) == gl_draw.MATERIAL_SIZE


def test_queued_draws_keep_their_material():
    """A draw queued by glCallList shares the material state current at its call; a
    glMaterial after it, inside the next glBegin before any vertex (which writes the
    batch's own copy when it has one), must not reach the queued draw."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in [(-0.9, -0.9), (-0.1, -0.9), (-0.5, 0.5)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
    gl.glCallList(lst)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.0, 1.0, 0.0, 1.0])
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in [(0.1, -0.9), (0.9, -0.9), (0.5, 0.5)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    img, _ = _buffers()
    assert img[12, 12, :3].tolist() == [255, 0, 0]         # the list's triangle, queued
    assert img[12, SIZE - 12, :3].tolist() == [0, 255, 0]


def test_matrix_calls_give_the_transforms_of_core():
    """glRotate / glTranslate / glScale build their matrices in Python floats: the
    products must be those of ``core.transforms`` (the axis normalised as glRotate
    does), to within 2 units in the last place (equal here)."""
    from speculum.core.transforms import rotate
    rng = np.random.default_rng(7)
    for _ in range(500):
        M0 = rng.normal(size=(4, 4))
        angle = float(rng.uniform(-720.0, 720.0))
        axis = rng.normal(size=3) * 10.0 ** rng.uniform(-3, 3)
        t = rng.normal(size=3)
        s = rng.normal(size=3)
        gl.glLoadMatrixd(M0.T.copy())
        gl.glRotated(angle, *axis)
        gl.glTranslated(*t)
        gl.glScaled(*s)
        got = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).reshape(4, 4).T
        T = np.eye(4)
        T[:3, 3] = t
        ref = M0 @ rotate(angle, axis / np.linalg.norm(axis)) @ T @ np.diag([*s, 1.0])
        np.testing.assert_array_max_ulp(got, ref, maxulp=2)
    with pytest.raises(ValueError):
        gl.glRotatef(float("nan"), 0.0, 0.0, 1.0)
