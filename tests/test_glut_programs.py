"""Unmodified PyOpenGL GLUT programs through ``speculum run``, against real freeglut + Mesa.

The programs in tests/glut_programs/ use ``from OpenGL.GL import *`` ... ``glutMainLoop()``
exactly as a course assignment would.  The reference runs them on freeglut + Mesa llvmpipe
under Xvfb (started here); speculum runs them with ``speculum run``.  Policy: 2/255,
1-px edge slack, <= 0.2 % bad pixels.
"""
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

import mesa

HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAMS = sorted(f for f in os.listdir(os.path.join(HERE, "glut_programs")) if f.endswith(".py"))


@pytest.fixture(scope="module")
def display():
    """An X display for freeglut: $DISPLAY if set, else a private Xvfb."""
    mesa.require_mesa()
    if os.environ.get("DISPLAY") and not os.environ.get("CI"):
        yield os.environ["DISPLAY"]
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        if os.environ.get("CI"):
            pytest.fail("CI must provide Xvfb (apt-get install xvfb) for the GLUT reference")
        pytest.skip("Xvfb is not installed: no X display for the freeglut reference")
    num = 90 + os.getpid() % 500
    proc = subprocess.Popen([xvfb, f":{num}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.0)
    try:
        yield f":{num}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def reference(program, disp, tmp_path):
    out = tmp_path / "ref.npy"
    env = dict(os.environ, DISPLAY=disp)
    env.pop("PYOPENGL_PLATFORM", None)
    r = subprocess.run([sys.executable, os.path.join(HERE, "glut_reference.py"), program, str(out)],
                       capture_output=True, text=True, env=env, timeout=300)
    if r.returncode != 0 or not out.exists():
        pytest.fail(f"freeglut reference failed for {program}:\n{r.stderr[-2000:]}")
    return np.load(out)


def speculum_run(program, tmp_path, *extra):
    out = tmp_path / "spec.png"
    r = subprocess.run([sys.executable, "-m", "speculum", "run", program, "-o", str(out), *extra],
                       capture_output=True, text=True, timeout=600)
    return r, out


@pytest.mark.parametrize("name", PROGRAMS)
def test_program_matches_freeglut_and_mesa(name, display, tmp_path):
    program = os.path.join(HERE, "glut_programs", name)
    ref = reference(program, display, tmp_path)
    r, out = speculum_run(program, tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    img = np.asarray(Image.open(out).convert("RGBA"))
    assert img.shape == ref.shape, (img.shape, ref.shape)
    verdict = mesa.compare(ref, img)
    if not verdict["ok"]:
        folder = mesa.save_failure(name[:-3], ref, img, verdict["bad_mask"])
        pytest.fail(f"{name}: {verdict['bad_fraction']:.4%} bad pixels, max diff "
                    f"{verdict['max_abs_diff']}; images in {folder}")
    assert ref[:, :, :3].std() > 5      # the program draws something


def test_frames_run_idle_callbacks_and_write_a_gif(tmp_path):
    program = os.path.join(HERE, "glut_programs", "nehe_shapes3d.py")
    out = tmp_path / "anim.gif"
    r = subprocess.run([sys.executable, "-m", "speculum", "run", program, "-o", str(out),
                        "--frames", "4", "--size", "160x120"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    gif = Image.open(out)
    assert gif.size == (160, 120) and gif.n_frames == 4
    frames = []
    for k in range(4):
        gif.seek(k)
        frames.append(np.asarray(gif.convert("RGB")).astype(int))
    assert all(np.abs(frames[k + 1] - frames[k]).sum() > 0 for k in range(3))   # it rotates


def test_missing_function_is_named(tmp_path):
    prog = tmp_path / "uses_missing.py"
    prog.write_text("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
                    "glutInit([])\nglutCreateWindow(b'x')\n"
                    "glEvalMesh2(GL_FILL, 0, 10, 0, 10)\n")
    r, out = speculum_run(str(prog), tmp_path)
    assert r.returncode != 0
    assert "glEvalMesh2" in r.stderr and "not implemented by speculum" in r.stderr
