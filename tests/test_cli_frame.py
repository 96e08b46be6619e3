"""The CLI, the Frame's outputs (encoding, alpha, explain, notebook PNG), supersampling."""
import io
import math
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import speculum as sp
from speculum.cli import main


def test_demo_writes_an_image(tmp_path):
    out = tmp_path / "demo.png"
    assert main(["demo", "-o", str(out), "--size", "240x80"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (80, 240, 3)
    assert img.std() > 10                     # a picture, not a flat colour


def test_compiled_cache_exists_looks_for_the_named_kernel(tmp_path, monkeypatch):
    from speculum.core.jit import compiled_cache_exists
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert not compiled_cache_exists()
    assert not compiled_cache_exists("shading.vectorized", "resolve_phong")
    deep = tmp_path / "work" / "speculum" / "shading"
    deep.mkdir(parents=True)
    (deep / "vectorized.resolve_phong-401.py311.nbi").write_bytes(b"")
    assert compiled_cache_exists("shading.vectorized", "resolve_phong")
    assert not compiled_cache_exists("shading.vectorized", "light_vertices")
    assert not compiled_cache_exists()


def test_render_a_mesh_file(tmp_path, capsys):
    obj = tmp_path / "tet.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    out = tmp_path / "tet.png"
    assert main(["render", str(obj), "-o", str(out), "--size", "64x48", "--shading", "flat"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 64, 3) and img.max() > 0
    assert main(["render", str(tmp_path / "missing.obj"), "-o", str(out)]) == 2
    assert "missing.obj" in capsys.readouterr().err
    assert main(["render", str(obj), "-o", str(out), "--samples", "3"]) == 2


def test_the_command_exits_with_mains_code_and_everything_written(tmp_path):
    # the `speculum` command ends the process with os._exit once main() returned: what it
    # printed to a pipe, the image, and what the program's atexit handlers write must all
    # be there, and the exit code must be main's
    obj = tmp_path / "tet.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    out = tmp_path / "tet.png"
    cmd = [sys.executable, "-m", "speculum", "render", str(obj), "-o", str(out), "--size", "32x24"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "32x24, 4 triangles" in r.stdout
    assert Image.open(out).size == (32, 24)
    r = subprocess.run(cmd[:4] + [str(tmp_path / "missing.obj")], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 2 and "missing.obj" in r.stderr

    marker, prog = tmp_path / "atexit.txt", tmp_path / "prog.py"
    prog.write_text(
        "import atexit, threading, time\n"
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
        f"atexit.register(lambda: open({str(marker)!r}, 'a').write('atexit '))\n"
        "def display():\n    glClear(GL_COLOR_BUFFER_BIT)\n    glFlush()\n"
        # a thread of the program still running when main() returns: the exit waits for it
        f"    threading.Thread(target=lambda: (time.sleep(1.0), open({str(marker)!r}, 'a')"
        ".write('thread '))).start()\n"
        "glutInit([])\nglutInitWindowSize(8, 8)\nglutCreateWindow(b'x')\n"
        "glutDisplayFunc(display)\nglutMainLoop()\n")
    r = subprocess.run([sys.executable, "-m", "speculum", "run", str(prog), "-o",
                        str(tmp_path / "p.png")], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert sorted(marker.read_text().split()) == ["atexit", "thread"]


def test_a_warm_render_loads_kernels_without_numbas_compiler_registries_and_compiles_after():
    # speculum's kernels load from the cache without the registries that only compiling
    # needs (numba.np.arraymath is one: importing it is most of the cost); a compile that
    # follows in the same process, the user's own functions included, works as before.
    render = ("import speculum as sp; s = sp.Scene(); s.add(sp.shapes.sphere(1.0, 6, 8)); "
              "s.add(sp.DirectionalLight()); f = sp.render(s, sp.Camera.look_at(), 16, 12)\n")
    subprocess.run([sys.executable, "-c", render], check=True, timeout=900)   # warm the cache
    code = (
        "import sys, numpy as np\n" + render +
        "assert 'numba.np.arraymath' not in sys.modules\n"
        "assert (f.color[6, 8] != f.color[0, 0]).any()\n"
        "import numba\n"
        "from numba.typed import List\n"
        "g = numba.njit(lambda a, b: np.dot(a, b) + np.sum(a))\n"
        "assert g(np.ones(3), np.arange(3.0)) == 6.0\n"
        "h = numba.njit(lambda n: len([i * i for i in range(n)]))\n"
        "assert h(5) == 5\n"
        "lst = List([1.0, 2.0])\n"
        "assert numba.njit(lambda l: l[0] + l[1])(lst) == 3.0\n"
        "print('ok')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"


def test_kernels_take_the_loading_cache_only_where_numba_has_its_methods(monkeypatch):
    # a Numba whose cache lacks the methods, or passes other parameters, keeps its own
    # loading for speculum's kernels too
    import numba
    from numba.core import caching
    from speculum.core import jit
    from speculum.raster.scan import raster_visibility
    assert type(raster_visibility._cache) is jit._KernelCache
    assert jit._loads_without_refresh()
    monkeypatch.setattr(jit, "_LOADS_WITHOUT_REFRESH", False)
    assert type(jit.kernel(lambda x: x + 1)._cache) is caching.FunctionCache
    monkeypatch.setattr(caching.Cache, "load_overload", lambda self, sig, ctx, extra=None: None)
    assert not jit._loads_without_refresh()
    monkeypatch.undo()
    f = jit.kernel(lambda x: x + 1)
    assert type(f._cache) is jit._KernelCache
    uncached = numba.njit(lambda x: x)      # no on-disk cache: nothing to swap
    assert jit._cached(uncached) is uncached and type(uncached._cache) is not jit._KernelCache


def test_help_explains_the_models():
    r = subprocess.run([sys.executable, "-m", "speculum", "--help"], capture_output=True, text=True)
    assert r.returncode == 0
    for word in ("demo", "render", "gouraud", "blinn", "(N.H)^n"):
        assert word in r.stdout


def _lambert_scene():
    scene = sp.Scene(ambient=0.0, background=(0, 0, 0, 0))
    scene.add(sp.shapes.plane(2, 2), sp.Material(ambient=0, diffuse=1.0), transform=sp.rotate(90, (1, 0, 0)))
    scene.add(sp.DirectionalLight((-1, 0, -1)))     # 45 degrees from the plane's normal +z
    cam = sp.Camera.ortho(-0.5, 0.5, -0.5, 0.5, 1, 10, eye_from_world=sp.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)))
    return scene, cam


def test_linear_and_srgb_encoding():
    scene, cam = _lambert_scene()
    lin = sp.render(scene, cam, 8, 8)
    assert (lin.color == 180).all()                               # round(255 / sqrt 2)
    srgb = sp.render(scene, cam, 8, 8, output="srgb")
    c = 1 / math.sqrt(2)
    expect = round(255 * (1.055 * c ** (1 / 2.4) - 0.055))
    assert (srgb.color == expect).all()
    assert (lin.alpha == 1).all() and lin.rgba.shape == (8, 8, 4)


def test_repr_png_and_save(tmp_path):
    scene, cam = _lambert_scene()
    fr = sp.render(scene, cam, 8, 8)
    png = fr._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert np.asarray(Image.open(io.BytesIO(png))).shape == (8, 8, 3)
    fr.save(tmp_path / "a.png", alpha=True)
    assert np.asarray(Image.open(tmp_path / "a.png")).shape == (8, 8, 4)


def test_explain_prints_every_term():
    scene = sp.Scene(ambient=0.2)
    scene.add(sp.shapes.sphere(1, 32, 32), sp.Material(diffuse=(0.8, 0.2, 0.2), specular=1, shininess=30))
    scene.add(sp.DirectionalLight((0, 0, -1)))
    cam = sp.Camera.look_at((0, 0, 5), fovy=40)
    fr = sp.render(scene, cam, 64, 64)
    t = fr.explain(32, 32)
    # the centre of the sphere faces the light head-on: N.L = 1, diffuse = kd
    assert t["lights"][0]["N.L"][0] == pytest.approx(1.0, abs=2e-3)
    np.testing.assert_allclose(t["lights"][0]["diffuse"][0], [0.8, 0.2, 0.2], atol=2e-3)
    np.testing.assert_allclose(t["scene_ambient"][0], [0.04, 0.04, 0.04])
    np.testing.assert_allclose(np.clip(t["primary"][0] + t["secondary"][0], 0, 1), fr.linear[32, 32, :3], atol=1e-5)
    assert "diffuse" in t["text"] and "specular" in t["text"]
    assert fr.explain(0, 0)["surface"] is None


def test_supersampling_box_filters_the_edge():
    scene = sp.Scene(ambient=1.0, background=(0, 0, 0, 0))
    # a unit square covering exactly the left half of pixel column 2 (x in [0, 2.5] px)
    scene.add(sp.Mesh([[0, 0, 0], [2.5, 0, 0], [2.5, 4, 0], [0, 4, 0]], [[0, 1, 2, 3]]),
              sp.Material(ambient=1, diffuse=0), transform=sp.translate(0, 0, 0))
    cam = sp.Camera.ortho(0, 4, 0, 4, 1, 10, eye_from_world=sp.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)))
    one = sp.render(scene, cam, 4, 4, lighting=False)
    four = sp.render(scene, cam, 4, 4, samples=4, lighting=False)
    assert set(np.unique(one.alpha)) == {0.0, 1.0}                # exact masks at samples=1
    np.testing.assert_allclose(four.alpha[:, 2], 0.5)             # half the 2x2 samples covered
    np.testing.assert_allclose(four.alpha[:, :2], 1.0)
    assert (four.face_id[:, 3] == -1).all() and (four.face_id[:, 2] >= 0).all()


def test_same_image_for_any_thread_count():
    scene = sp.Scene()
    scene.add(sp.shapes.teapot(1, 6), sp.Material(specular=1, shininess=20))
    scene.add(sp.PointLight((2, 2, 3)))
    cam = sp.Camera.look_at((0, 1, 4))
    a = sp.render(scene, cam, 96, 72, threads=1)
    b = sp.render(scene, cam, 96, 72, threads=2)
    assert np.array_equal(a.rgba, b.rgba)           # resolved straight into 8 bits
    assert np.array_equal(a.linear, b.linear) and np.array_equal(a.face_id, b.face_id)
