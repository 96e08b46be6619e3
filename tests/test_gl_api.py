"""speculum.gl as an API: errors where the spec says, PyOpenGL's argument forms and return
types, state queries, stacks, display lists, the attribute stack, GL_PHONG_WIN, install()."""
import subprocess
import sys

import numpy as np
import pytest

import speculum.gl as gl
import speculum.glu as glu


@pytest.fixture(autouse=True)
def context():
    ctx = gl.create_context(32, 32)
    yield ctx
    gl.make_current(None)


def expect_error(code, fn, *args):
    with pytest.raises(gl.GLError) as e:
        fn(*args)
    assert e.value.err == code
    assert gl.glGetError() == gl.GL_NO_ERROR       # PyOpenGL's check consumed it


def test_defaults_written_once():
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), [1, 1, 1, 1])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE), [0, 0, 0, 1])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_POSITION), [0, 0, 1, 0])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION), [0, 0, -1])
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), [0.2, 0.2, 0.2, 1])
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 0
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH
    assert gl.glGetIntegerv(gl.GL_MAX_LIGHTS) == 8
    assert gl.glIsEnabled(gl.GL_DITHER) and not gl.glIsEnabled(gl.GL_LIGHTING)
    assert gl.glGetIntegerv(gl.GL_DEPTH_BITS) == 24 and gl.glGetIntegerv(gl.GL_STENCIL_BITS) == 8


def test_errors_recorded_where_the_spec_says():
    expect_error(gl.GL_INVALID_VALUE, gl.glLightf, gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 95.0)
    expect_error(gl.GL_INVALID_VALUE, gl.glLightf, gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 200.0)
    expect_error(gl.GL_INVALID_VALUE, gl.glMaterialf, gl.GL_FRONT, gl.GL_SHININESS, 129.0)
    expect_error(gl.GL_INVALID_ENUM, gl.glLightf, gl.GL_LIGHT0 + 8, gl.GL_SPOT_CUTOFF, 10.0)
    expect_error(gl.GL_INVALID_ENUM, gl.glEnable, 12345)
    expect_error(gl.GL_INVALID_ENUM, gl.glShadeModel, gl.GL_LINE)
    expect_error(gl.GL_INVALID_ENUM, gl.glMaterialf, gl.GL_FRONT, gl.GL_DIFFUSE, 1.0)
    expect_error(gl.GL_INVALID_VALUE, gl.glViewport, 0, 0, -1, 4)
    expect_error(gl.GL_INVALID_VALUE, gl.glFrustum, -1, 1, -1, 1, 0.0, 10)
    expect_error(gl.GL_INVALID_OPERATION, gl.glEnd)
    expect_error(gl.GL_STACK_UNDERFLOW, gl.glPopMatrix)
    for _ in range(31):
        gl.glPushMatrix()
    expect_error(gl.GL_STACK_OVERFLOW, gl.glPushMatrix)
    # the failed command had no effect
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180


def test_error_between_begin_and_end_surfaces_at_glEnd():
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnable(gl.GL_LIGHTING)          # not allowed here: recorded, reported by glEnd
    with pytest.raises(gl.GLError) as e:
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_OPERATION
    assert not gl.glIsEnabled(gl.GL_LIGHTING)


def test_raising_off_leaves_errors_to_glGetError():
    gl.set_raise_errors(False)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 95.0)
    gl.glEnable(12345)                     # a second error does not replace the first
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_argument_forms_and_integer_colours():
    gl.glColor3ub(255, 0, 128)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [1, 0, 128 / 255, 1], atol=1e-6)
    gl.glColor4fv(np.array([0.1, 0.2, 0.3, 0.4]))
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [0.1, 0.2, 0.3, 0.4], atol=1e-6)
    gl.glColor3f(0.5, 0.5, 0.5)                 # floats are not divided by 255
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [0.5, 0.5, 0.5, 1], atol=1e-6)
    gl.glNormal3fv((0, 1, 0))
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [0, 1, 0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.5, 0.25, 1.0, 1.0])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), [0.5, 0.25, 1, 1])
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [2 ** 31 - 1, 0, 0, 2 ** 31 - 1])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE), [1, 0, 0, 1], atol=1e-6)


def test_light_position_transformed_by_the_modelview_at_the_call():
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1, 2, 3)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 0, 1])
    gl.glRotatef(90, 0, 0, 1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [1, 0, 0])
    gl.glLoadIdentity()
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION), [1, 2, 3, 1])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION), [0, 1, 0], atol=1e-7)


def test_matrices_column_major_and_glu():
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1, 2, 3)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m.shape == (4, 4)
    np.testing.assert_allclose(m[3, :3], [1, 2, 3])           # column-major, as GL returns it
    gl.glLoadMatrixf(m)
    np.testing.assert_allclose(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), m)
    gl.glLoadIdentity()
    glu.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(60, 1, 1, 10)
    x, y, z = glu.gluProject(0, 0, 0)
    np.testing.assert_allclose([x, y], [16, 16])
    np.testing.assert_allclose(glu.gluUnProject(x, y, z), [0, 0, 0], atol=1e-9)


def test_display_lists_record_and_replay():
    base = gl.glGenLists(2)
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glColor3f(1, 0, 0)
    gl.glRectf(-1, -1, 1, 1)
    gl.glEndList()
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [1, 1, 1, 1])   # not executed
    gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glCallList(base)
    gl.glEndList()
    img = gl.read_image()
    assert (img[:, :, 0] == 255).all() and (img[:, :, 1] == 0).all()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glListBase(base)
    gl.glCallLists([1])
    assert (gl.read_image()[:, :, 0] == 255).all()
    gl.glDeleteLists(base, 2)
    assert not gl.glIsList(base)


def test_push_pop_attrib_restores_state():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.3, 0.3, 0.3, 1])
    gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_VIEWPORT_BIT | gl.GL_CURRENT_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1, 0, 0, 1])
    gl.glViewport(1, 2, 3, 4)
    gl.glColor3f(0, 1, 0)
    gl.glPopAttrib()
    assert gl.glIsEnabled(gl.GL_LIGHTING)
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), [0.3, 0.3, 0.3, 1])
    assert list(gl.glGetIntegerv(gl.GL_VIEWPORT)) == [0, 0, 32, 32]
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [1, 1, 1, 1])


def test_read_pixels_forms():
    gl.glClearColor(1, 0.5, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    data = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert isinstance(data, bytes) and len(data) == 24
    assert list(data[:4]) == [255, 128, 0, 255]
    f = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGB, gl.GL_FLOAT)
    assert f.shape == (3, 2, 3) and f.dtype == np.float32           # PyOpenGL's (w, h, c)
    d = gl.glReadPixels(0, 0, 3, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    np.testing.assert_allclose(d, 1.0)


def test_phong_win_lights_per_pixel():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1, 1, 1, 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.1, 0.1, 0.1, 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0, 0, 0, 1])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 80)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 1, 0])
    imgs = {}
    for mode in (gl.GL_SMOOTH, gl.GL_PHONG_WIN):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glShadeModel(mode)
        # a big triangle whose vertex normals all tilt away: Gouraud misses the highlight
        # in the middle, per-pixel Phong finds it where the interpolated normal faces +z
        gl.glBegin(gl.GL_TRIANGLES)
        for (x, y) in ((-1, -1), (1, -1), (0, 1)):
            n = np.array([x * 0.6, y * 0.6, 1.0])
            gl.glNormal3fv(n / np.linalg.norm(n))
            gl.glVertex2f(x, y)
        gl.glEnd()
        imgs[mode] = gl.read_image().astype(int)
    centre = (16, 16)
    assert imgs[gl.GL_PHONG_WIN][centre][0] > imgs[gl.GL_SMOOTH][centre][0] + 40


def test_install_redirects_opengl_imports():
    code = ("import speculum.gl as sgl; sgl.install(); "
            "from OpenGL.GL import glEnable, GL_LIGHTING; import OpenGL.GLU as GLU; "
            "import OpenGL.GL as GL; assert GL.glEnable is sgl.glEnable; "
            "assert GLU.gluPerspective; "
            "import OpenGL.error; assert OpenGL.error.GLError is sgl.GLError\n"
            "try:\n    GL.glNotAThing\nexcept AttributeError as e:\n    assert 'not implemented by speculum' in str(e)\n"
            "else:\n    raise SystemExit('missing function did not fail')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_unsupported_state_is_refused_not_ignored():
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(0, 0)
    gl.glVertex2f(1, 0)
    gl.glVertex2f(0, 1)
    with pytest.raises(gl.GLNotSupported, match="GL_POLYGON_STIPPLE"):
        gl.glEnd()
