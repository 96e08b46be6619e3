"""The ``speculum`` command line: ``demo`` and ``render``."""
import argparse
import atexit
import math
import os
import sys
import threading
import time

import numpy as np

EPILOG = """\
examples:
  speculum demo -o demo.png                  the three shading models side by side
  speculum render bunny.obj -o bunny.png     any mesh file (OBJ/MTL, PLY, STL, glTF, ...)
  speculum render cow.obj --shading flat --specular phong --size 800x600
  speculum run lesson05.py -o frame.png      an unmodified PyOpenGL/GLUT program

shading models (where the illumination model is evaluated):
  flat     once per polygon (face normal at its centroid)
  gouraud  once per vertex, colours interpolated across the polygon
  phong    once per pixel, with the vertex normals interpolated and renormalised
specular models:
  blinn    (N.H)^n with the half vector H = (L+V)/|L+V|   (what OpenGL computes)
  phong    (R.V)^n with the mirror direction R = 2N(N.L) - L
"""


def _size(text):
    try:
        w, h = text.lower().split("x")
        w, h = int(w), int(h)
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 640x480, got {text!r}") from None
    if w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"size must be positive, got {text!r}")
    return w, h


def _checker(n=8, texels=64, a=(0.85, 0.85, 0.8), b=(0.25, 0.3, 0.35)):
    i = (np.arange(texels) * n // texels)
    mask = (i[:, None] + i[None, :]) % 2 == 0
    return np.where(mask[:, :, None], np.asarray(a), np.asarray(b)).astype(np.float32)


def demo_scene():
    """The built-in scene: a low-poly sphere and a high-poly teapot on a checkered floor,
    under a spot light and a dim directional fill, in linear fog."""
    import speculum as sp

    scene = sp.Scene(ambient=(0.15, 0.15, 0.18), background=(0.62, 0.66, 0.72),
                     fog=sp.Fog("linear", color=(0.62, 0.66, 0.72), start=7.0, end=20.0))
    floor = sp.Material(diffuse=(1.0, 1.0, 1.0), ambient=(0.6, 0.6, 0.6),
                        texture=sp.Texture(_checker(), filter="trilinear"))
    plane = sp.shapes.plane(width=24.0, depth=24.0, subdivisions=24)
    plane.uvs = plane.uvs * 6.0           # 6 repeats of the 8x8 checker across the floor
    scene.add(plane, floor, transform=sp.translate(0, -1.0, 0))
    scene.add(sp.shapes.sphere(radius=0.9, stacks=10, slices=14),
              sp.Material(diffuse=(0.75, 0.18, 0.12), ambient=(0.75, 0.18, 0.12),
                          specular=(0.9, 0.9, 0.9), shininess=40),
              transform=sp.translate(-1.25, -0.1, 0.0))
    scene.add(sp.shapes.teapot(size=1.0, subdivisions=12),
              sp.Material(diffuse=(0.2, 0.45, 0.8), ambient=(0.2, 0.45, 0.8),
                          specular=(1.0, 1.0, 1.0), shininess=60),
              transform=sp.translate(1.3, -0.2, 0.3) @ sp.rotate(-35, (0, 1, 0)))
    scene.add(sp.SpotLight(position=(0.0, 6.0, 3.0), direction=(0.0, -1.0, -0.45), cutoff=24,
                           exponent=4, color=(1.0, 0.95, 0.85), attenuation=(1.0, 0.02, 0.005)))
    scene.add(sp.DirectionalLight(direction=(1.0, -0.6, -1.0), intensity=0.3))
    cam = sp.Camera.look_at(eye=(0.0, 2.4, 8.0), target=(0.0, -0.4, 0.0), fovy=36)
    return scene, cam


def _label(img, text):
    from PIL import ImageDraw
    d = ImageDraw.Draw(img)
    d.rectangle([0, 0, 8 + 7 * len(text), 16], fill=(0, 0, 0))
    d.text((4, 2), text, fill=(255, 255, 255))


def _warn_first_run():
    from .core.jit import compiled_cache_exists
    if not compiled_cache_exists():
        print("speculum: first run: compiling the renderer's kernels (once; one and a half to "
              "seven minutes on two cores)...", file=sys.stderr, flush=True)


def cmd_demo(args):
    import speculum as sp
    from PIL import Image

    _warn_first_run()
    W, H = args.size
    pw = max(1, W // 3)
    scene, cam = demo_scene()
    t0 = time.perf_counter()
    out = Image.new("RGB", (3 * pw, H))
    for k, shading in enumerate(("flat", "gouraud", "phong")):
        frame = sp.render(scene, cam, pw, H, shading=shading, specular=args.specular,
                          samples=args.samples, threads=args.threads)
        img = frame.to_pil()
        _label(img, f"{shading} / {args.specular}")
        out.paste(img, (k * pw, 0))
    out.save(args.output)
    print(f"{args.output}: {3 * pw}x{H}, flat | gouraud | phong, {time.perf_counter() - t0:.2f} s")
    from .core.jit import compiled_cache_exists
    if not compiled_cache_exists("shading.vectorized", "resolve_phong"):
        _compile_common_paths()
    return 0


def _compile_common_paths():
    """The demo doubles as the install check that compiles the kernels: its scene is
    textured and fogged, which per-pixel lighting shades on the reference path, so a
    tiny untextured frame also compiles the vectorised one that most renders take (run
    only while that is not in the cache: loading it costs a warm demo tens of ms)."""
    import speculum as sp
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(1.0, 6, 8), sp.Material(specular=0.5, shininess=20))
    scene.add(sp.DirectionalLight())
    sp.render(scene, sp.Camera.look_at(), 16, 12, shading="phong")


def default_view(scene, fovy=40.0, yaw=25.0, pitch=15.0):
    """A camera that frames the scene's bounding sphere from the front-right, above."""
    import speculum as sp
    c, r = scene.bounds()
    r = r if r > 0 else 1.0
    d = r / math.sin(math.radians(fovy) / 2) * 1.05
    y, p = math.radians(yaw), math.radians(pitch)
    eye = c + d * np.array([math.sin(y) * math.cos(p), math.sin(p), math.cos(y) * math.cos(p)])
    return sp.Camera.look_at(eye=eye, target=c, up=(0, 1, 0), fovy=fovy)


def cmd_render(args):
    import speculum as sp

    _warn_first_run()
    try:
        mesh = sp.Mesh.load(args.model)
    except (OSError, ValueError) as exc:
        print(f"speculum render: {exc}", file=sys.stderr)
        return 2
    scene = sp.Scene(background=(*args.background, 0.0 if args.alpha else 1.0), two_sided=True)
    material = mesh.material or sp.Material(diffuse=(0.8, 0.6, 0.4), ambient=(0.8, 0.6, 0.4),
                                            specular=(0.5, 0.5, 0.5), shininess=40)
    scene.add(mesh, material)
    cam = default_view(scene)
    scene.add(sp.DirectionalLight(direction=(-0.4, -0.6, -1.0), space="camera", intensity=0.8))
    scene.add(sp.DirectionalLight(direction=(0.8, 0.2, -0.5), space="camera", intensity=0.25,
                                  specular=0))
    W, H = args.size
    t0 = time.perf_counter()
    frame = sp.render(scene, cam, W, H, shading=args.shading, specular=args.specular,
                      samples=args.samples, output=args.output_encoding, threads=args.threads,
                      backface_culling=args.cull,
                      method="raytrace" if args.raytrace else "raster", max_depth=args.max_depth)
    frame.save(args.output, alpha=args.alpha)
    how = f"ray traced (depth {args.max_depth})" if args.raytrace else args.shading
    print(f"{args.output}: {W}x{H}, {mesh.n_faces} triangles, {how}/{args.specular}, "
          f"{time.perf_counter() - t0:.2f} s")
    return 0


def cmd_run(args):
    """Run an unmodified PyOpenGL (GLUT) program with OpenGL.* resolved to speculum."""
    import runpy

    from . import glut
    from ._redirect import install_opengl
    from .gl.errors import GLNotSupported

    prog = os.path.abspath(args.program)
    if not os.path.isfile(prog):
        print(f"speculum run: no such program: {args.program}", file=sys.stderr)
        return 2
    out = os.path.abspath(args.output)
    install_opengl()
    glut.reset()
    glut.configure(output=out, size=args.size, frames=args.frames)
    old_argv, old_cwd = sys.argv, os.getcwd()
    sys.argv = [prog] + list(args.args)
    os.chdir(os.path.dirname(prog))
    sys.path.insert(0, os.path.dirname(prog))
    t0 = time.perf_counter()
    try:
        runpy.run_path(prog, run_name="__main__")
    except SystemExit as exc:          # programs often sys.exit() from a key handler or at the end
        if exc.code not in (None, 0):
            raise
    except NameError as exc:
        # "from OpenGL.GL import *" cannot import what speculum lacks: say so, naming it
        name = getattr(exc, "name", None) or str(exc).split("'")[1] if "'" in str(exc) else None
        if name and name.lower().startswith(("gl", "glu", "glut")):
            print(f"speculum run: {args.program} calls {name}, which is not implemented by "
                  f"speculum (stopped rather than drawing a wrong image)", file=sys.stderr)
            return 3
        raise
    except GLNotSupported as exc:
        print(f"speculum run: {args.program}: {exc}", file=sys.stderr)
        return 3
    finally:
        sys.argv = old_argv
        os.chdir(old_cwd)
    written = glut._state["frames_written"]
    if not written:
        print(f"speculum run: {args.program} never reached glutMainLoop with a display callback: "
              "nothing was drawn", file=sys.stderr)
        return 1
    print(f"{', '.join(written[:3])}{' ...' if len(written) > 3 else ''}: "
          f"{glut._state['size'][0]}x{glut._state['size'][1]}, {len(written)} file(s), "
          f"{time.perf_counter() - t0:.2f} s")
    return 0


def build_parser():
    ap = argparse.ArgumentParser(
        prog="speculum",
        description="Render 3-D scenes on the CPU with the classic illumination and shading "
                    "models (OpenGL 1.x), headless: no GPU, no OpenGL driver, no display.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")

    def common(p, size):
        p.add_argument("--size", type=_size, default=size, metavar="WxH",
                       help=f"image size in pixels (default {size[0]}x{size[1]})")
        p.add_argument("--specular", choices=("blinn", "phong"), default="blinn",
                       help="specular model (default blinn)")
        p.add_argument("--samples", type=int, default=1,
                       help="supersamples per pixel: 1, 4, 9 or 16 (anti-aliasing; default 1)")
        p.add_argument("--threads", type=int, default=None,
                       help="threads to render with (default: all cores; same image for any)")

    d = sub.add_parser("demo", help="render the built-in demo scene (no download needed)",
                       description="Render the built-in scene: a low-poly sphere and a high-poly "
                                   "teapot under a spot light, in fog, once per shading model "
                                   "(flat | gouraud | phong), side by side.")
    d.add_argument("-o", "--output", default="demo.png", help="output image (default demo.png)")
    common(d, (1200, 400))
    d.set_defaults(func=cmd_demo)

    r = sub.add_parser("render", help="render a mesh file with a default camera and lights",
                       description="Render any mesh file trimesh reads (OBJ with its MTL "
                                   "material, PLY, STL, OFF, glTF/GLB) framed by a default camera "
                                   "with two camera-attached directional lights.")
    r.add_argument("model", help="mesh file")
    r.add_argument("-o", "--output", default="out.png", help="output image (default out.png)")
    r.add_argument("--shading", choices=("flat", "gouraud", "phong"), default="phong",
                   help="shading model (default phong)")
    r.add_argument("--encoding", dest="output_encoding", choices=("linear", "srgb"),
                   default="linear", help="8-bit encoding: linear (as OpenGL writes it, default) "
                                          "or srgb")
    r.add_argument("--background", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                   metavar=("R", "G", "B"), help="background colour in [0, 1] (default black)")
    r.add_argument("--alpha", action="store_true", help="write an RGBA image (background transparent)")
    r.add_argument("--cull", action="store_true", help="back-face culling")
    r.add_argument("--raytrace", action="store_true",
                   help="Whitted ray tracing with the same lights and materials (shadows, "
                        "reflection, refraction) instead of rasterizing")
    r.add_argument("--max-depth", type=int, default=8,
                   help="with --raytrace: the longest ray path (default 8)")
    common(r, (640, 480))
    r.set_defaults(func=cmd_render)

    g = sub.add_parser("run", help="run an unmodified PyOpenGL/GLUT program headless",
                       description="Run a PyOpenGL program (from OpenGL.GL import * ... "
                                   "glutMainLoop()) with OpenGL.GL, OpenGL.GLU and OpenGL.GLUT "
                                   "resolved to speculum: glutMainLoop calls the reshape and "
                                   "display callbacks and writes the frame.  A function speculum "
                                   "lacks stops the program with an error naming it.")
    g.add_argument("program", help="the PyOpenGL program (.py)")
    g.add_argument("args", nargs="*", help="arguments passed to the program")
    g.add_argument("-o", "--output", default="out.png",
                   help="output image (default out.png); with --frames > 1: a .gif, or "
                        "numbered PNGs (out_0000.png ...)")
    g.add_argument("--size", type=_size, default=None, metavar="WxH",
                   help="force the window size (default: the program's glutInitWindowSize)")
    g.add_argument("--frames", type=int, default=1,
                   help="frames to run: idle and timer callbacks run between frames on a "
                        "simulated 30 Hz clock (default 1)")
    g.set_defaults(func=cmd_run)
    return ap


def main(argv=None):
    ap = build_parser()
    args = ap.parse_args(argv)
    if not getattr(args, "command", None):
        ap.print_help()
        return 2
    try:
        return args.func(args)
    except ValueError as exc:       # bad sizes, sample counts...: a message, not a traceback
        print(f"speculum {args.command}: {exc}", file=sys.stderr)
        return 2


def console(argv=None):
    """The ``speculum`` command: :func:`main`, then, when it returned, a quick exit.

    The interpreter's teardown after a render frees every loaded kernel's machine code and
    numba's type registries object by object: 0.3-0.5 s of a warm demo's 2 s on two cores,
    for memory that the exit returns anyway.  So once the output is flushed and the atexit
    handlers have run (as a normal exit runs them), the process ends with os._exit.  Not
    while a thread of the user's program (``run``) is still running: a normal exit waits
    for it.  An exception takes the normal path, traceback included.
    """
    rc = main(argv)
    others = [t for t in threading.enumerate()
              if t is not threading.main_thread() and not t.daemon]
    if others:
        return rc
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):     # a closed or broken pipe: the normal exit's handling
        return rc
    atexit._run_exitfuncs()
    os._exit(rc if isinstance(rc, int) else 1)


if __name__ == "__main__":
    sys.exit(console())
