"""Real OpenGL (Mesa's llvmpipe through PyOpenGL + OSMesa) as the reference renderer.

A GL *program* is Python source defining ``draw(gl, glu[, glut])`` that makes GL calls only
through the modules it is given.  It runs in a subprocess (PyOpenGL must be told to use
OSMesa before it is first imported, and a crash in the driver must not take the test
run down) on a fresh RGBA8 + 24-bit depth + 8-bit stencil context, with
glViewport(0, 0, w, h) and colour cleared to (0,0,0,0), depth to 1.  The image comes back
top row first.

``compare`` applies the project's conformance policy: per-channel tolerance 2/255; a
differing pixel is forgiven when a reference pixel within 1 px matches (edge slack); at
most 0.2 % unforgiven pixels.
"""
import functools
import os
import subprocess
import sys
import tempfile
import textwrap

import numpy as np
import pytest

_RUNNER = textwrap.dedent("""
    import os, sys
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")
    import numpy as np
    from OpenGL import GL, GLU, arrays, osmesa
    w, h, prog, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    if not ctx:
        sys.exit("OSMesaCreateContextExt failed")
    buf = arrays.GLubyteArray.zeros((h, w, 4))
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h):
        sys.exit("OSMesaMakeCurrent failed")
    GL.glViewport(0, 0, w, h)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    ns = {"__name__": "glprogram"}
    exec(compile(open(prog).read(), prog, "exec"), ns)
    import inspect
    class _NoGlut:
        def __getattr__(self, name):
            raise RuntimeError("GLUT (%s) is not available in the Mesa reference harness" % name)
    draw = ns["draw"]
    if len(inspect.signature(draw).parameters) >= 3:
        draw(GL, GLU, _NoGlut())
    else:
        draw(GL, GLU)
    GL.glFinish()
    err = GL.glGetError()
    if err:
        sys.exit("GL error 0x%04x after draw()" % err)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    img = np.frombuffer(bytes(data), np.uint8).reshape(h, w, 4)[::-1]
    np.save(out, img)
    print(GL.glGetString(GL.GL_RENDERER).decode())
""")


@functools.lru_cache(maxsize=None)
def availability():
    """'' when Mesa renders here, else the reason it does not."""
    with tempfile.TemporaryDirectory() as d:
        prog = os.path.join(d, "p.py")
        with open(prog, "w") as f:
            f.write("def draw(gl, glu):\n    pass\n")
        try:
            r = subprocess.run([sys.executable, "-c", _RUNNER, "2", "2", prog, os.path.join(d, "o.npy")],
                               capture_output=True, text=True, timeout=120)
        except (OSError, subprocess.TimeoutExpired) as exc:
            return f"cannot run the Mesa reference: {exc}"
        if r.returncode != 0:
            tail = (r.stderr or r.stdout).strip().splitlines()[-1:] or ["?"]
            return f"Mesa/OSMesa unavailable (PyOpenGL + libosmesa6 needed): {tail[0]}"
    return ""


def require_mesa():
    """Skip where OSMesa is missing; in CI (CI set) a missing Mesa is a failure."""
    why = availability()
    if why:
        if os.environ.get("CI"):
            pytest.fail(f"CI must provide the Mesa reference: {why}")
        pytest.skip(why)


def render(program_source, width, height, data=None):
    """Run a GL program through Mesa: (height, width, 4) uint8, top row first.

    data: optional dict of numpy arrays, available to the program as ``DATA``.
    """
    require_mesa()
    with tempfile.TemporaryDirectory() as d:
        prog = os.path.join(d, "prog.py")
        src = program_source
        if data is not None:
            npz = os.path.join(d, "data.npz")
            np.savez(npz, **data)
            src = f"import numpy as _np\nDATA = dict(_np.load({npz!r}))\n" + src
        with open(prog, "w") as f:
            f.write(src)
        out = os.path.join(d, "out.npy")
        r = subprocess.run([sys.executable, "-c", _RUNNER, str(width), str(height), prog, out],
                           capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            raise RuntimeError(f"Mesa reference failed:\n{r.stderr[-3000:]}")
        return np.load(out)


def compare(ref, test, tol=2, edge_slack=1, max_bad=0.002):
    """Conformance verdict: dict(ok, bad_fraction, max_abs_diff, mean_abs_diff, bad_mask)."""
    a = ref[:, :, :3].astype(np.int16)
    b = test[:, :, :3].astype(np.int16)
    d = np.abs(a - b)
    over = (d > tol).any(axis=2)
    bad = over.copy()
    if edge_slack and over.any():
        h, w = over.shape
        ok = np.zeros_like(over)
        pad = np.pad(a, ((edge_slack, edge_slack), (edge_slack, edge_slack), (0, 0)), mode="edge")
        for dy in range(-edge_slack, edge_slack + 1):
            for dx in range(-edge_slack, edge_slack + 1):
                sh = pad[edge_slack + dy:edge_slack + dy + h, edge_slack + dx:edge_slack + dx + w]
                ok |= (np.abs(sh - b) <= tol).all(axis=2)
        bad = over & ~ok
    frac = float(bad.mean())
    return dict(ok=frac <= max_bad, bad_fraction=frac, max_abs_diff=int(d.max()),
                mean_abs_diff=float(d.mean()), bad_mask=bad)


def save_failure(name, ref, test, bad_mask):
    """Write reference, candidate and a diff picture to tests/_failures/; returns the folder."""
    from PIL import Image
    folder = os.path.join(os.path.dirname(__file__), "_failures")
    os.makedirs(folder, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(ref[:, :, :3])).save(os.path.join(folder, f"{name}.mesa.png"))
    Image.fromarray(np.ascontiguousarray(test[:, :, :3])).save(os.path.join(folder, f"{name}.speculum.png"))
    diff = np.abs(ref[:, :, :3].astype(int) - test[:, :, :3].astype(int)).max(axis=2)
    vis = np.stack([np.clip(diff * 16, 0, 255)] * 3, axis=2).astype(np.uint8)
    vis[bad_mask] = (255, 0, 255)
    Image.fromarray(vis).save(os.path.join(folder, f"{name}.diff.png"))
    return folder
