"""speculum.glut: GLUT without a display.

A "window" is an offscreen speculum.gl context.  ``glutMainLoop`` calls the reshape
callback with the window size (or glViewport), then the display callback, captures the
colour buffer and writes it where ``speculum run`` (or :func:`configure`) asked; with
``frames > 1`` it runs the idle callback and the timers that fall due between frames on
a simulated clock (FRAME_MS per frame, so GLUT_ELAPSED_TIME and animations are
deterministic) and writes a numbered sequence or an animated GIF.  Input callbacks are
registered and never called (there is no input).  Solid and wire shapes are tessellated
as freeglut 3.x does (``shapes.py``).
"""
import os

import numpy as np

from .. import gl as _gl
from ..gl.errors import GLNotSupported
from . import shapes as _shapes
from .constants import *  # noqa: F401,F403

FRAME_MS = 1000.0 / 30.0

_state = {
    "init": False, "display_mode": 0, "size": (300, 300), "position": (0, 0), "window": None,
    "callbacks": {}, "timers": [], "clock_ms": 0.0, "redisplay": False, "leave": False,
    "title": "", "frames_written": [],
}
_config = {"output": None, "size": None, "frames": 1, "on_frame": None}


def configure(output=None, size=None, frames=1, on_frame=None):
    """Where glutMainLoop writes: ``output`` (a .png path; with frames > 1 a .gif, or a
    pattern with '{}' or one that gets _0001 numbers), forced window ``size`` (w, h),
    ``frames`` to run, or ``on_frame(index, rgba)`` to receive each frame."""
    _config.update(output=output, size=size, frames=int(frames), on_frame=on_frame)


def reset():
    """Forget windows, callbacks and the clock (between programs)."""
    _state.update(init=False, display_mode=0, size=(300, 300), position=(0, 0), window=None,
                  callbacks={}, timers=[], clock_ms=0.0, redisplay=False, leave=False, title="",
                  frames_written=[])


# --------------------------------------------------------------------------- initialisation
def glutInit(*args):
    _state["init"] = True
    return list(args[0]) if args and isinstance(args[0], (list, tuple)) else []


def glutInitDisplayMode(mode):
    _state["display_mode"] = int(mode)


def glutInitDisplayString(string):
    pass


def glutInitWindowSize(width, height):
    if width <= 0 or height <= 0:
        raise ValueError(f"glutInitWindowSize: size must be positive, got {width}x{height}")
    _state["size"] = (int(width), int(height))


def glutInitWindowPosition(x, y):
    _state["position"] = (int(x), int(y))


def glutInitContextVersion(major, minor):
    pass


def glutInitContextProfile(profile):
    pass


def glutInitContextFlags(flags):
    pass


def glutSetOption(what, value):
    pass


def glutCreateWindow(title=b""):
    w, h = _config["size"] or _state["size"]
    _state["size"] = (w, h)
    _state["title"] = title
    _state["window"] = _gl.create_context(w, h)
    return 1


def glutDestroyWindow(win):
    _state["window"] = None


def glutGetWindow():
    return 1 if _state["window"] is not None else 0


def glutSetWindow(win):
    pass


def glutSetWindowTitle(title):
    _state["title"] = title


def glutSetIconTitle(title):
    pass


def glutReshapeWindow(width, height):
    """Resize the offscreen framebuffer (its contents are lost, as a new window's are)."""
    if _config["size"]:
        return
    ctx = _state["window"]
    if ctx is None:
        return
    ctx.width, ctx.height = int(width), int(height)
    ctx.color = np.zeros((ctx.height, ctx.width, 4), np.uint8)
    ctx.depth = np.ones((ctx.height, ctx.width), np.float32)
    ctx.stencil = np.zeros((ctx.height, ctx.width), np.uint8)
    _state["size"] = (ctx.width, ctx.height)
    cb = _state["callbacks"].get("reshape")
    if cb:
        cb(ctx.width, ctx.height)


def glutPositionWindow(x, y):
    _state["position"] = (int(x), int(y))


def glutFullScreen():
    pass


def glutLeaveFullScreen():
    pass


def glutShowWindow():
    pass


def glutHideWindow():
    pass


def glutIconifyWindow():
    pass


def glutSetCursor(cursor):
    pass


def glutWarpPointer(x, y):
    pass


def glutIgnoreKeyRepeat(ignore):
    pass


def glutGetModifiers():
    return 0


def glutSwapBuffers():
    pass        # single offscreen buffer: the frame is captured after the display callback


def glutPostRedisplay():
    _state["redisplay"] = True


def glutLeaveMainLoop():
    _state["leave"] = True


def glutGet(state):
    s = int(state)
    w, h = _state["size"]
    table = {GLUT_WINDOW_WIDTH: w, GLUT_WINDOW_HEIGHT: h,  # noqa: F405
             GLUT_WINDOW_X: _state["position"][0], GLUT_WINDOW_Y: _state["position"][1],  # noqa: F405
             GLUT_SCREEN_WIDTH: 1920, GLUT_SCREEN_HEIGHT: 1080,  # noqa: F405
             GLUT_ELAPSED_TIME: int(_state["clock_ms"]),  # noqa: F405
             GLUT_WINDOW_DOUBLEBUFFER: int(bool(_state["display_mode"] & GLUT_DOUBLE)),  # noqa: F405
             GLUT_WINDOW_DEPTH_SIZE: 24, GLUT_WINDOW_STENCIL_SIZE: 8,  # noqa: F405
             GLUT_WINDOW_RED_SIZE: 8, GLUT_WINDOW_GREEN_SIZE: 8, GLUT_WINDOW_BLUE_SIZE: 8,  # noqa: F405
             GLUT_WINDOW_ALPHA_SIZE: 8, GLUT_WINDOW_RGBA: 1, GLUT_INIT_STATE: int(_state["init"]),  # noqa: F405
             GLUT_DISPLAY_MODE_POSSIBLE: 1, GLUT_INIT_WINDOW_WIDTH: w, GLUT_INIT_WINDOW_HEIGHT: h}  # noqa: F405
    return table.get(s, 0)


def glutDeviceGet(what):
    return 0


# --------------------------------------------------------------------------- callbacks
def _register(name):
    def f(func, *rest):
        _state["callbacks"][name] = func
    f.__name__ = name
    return f


glutDisplayFunc = _register("display")
glutReshapeFunc = _register("reshape")
glutKeyboardFunc = _register("keyboard")
glutKeyboardUpFunc = _register("keyboard_up")
glutSpecialFunc = _register("special")
glutSpecialUpFunc = _register("special_up")
glutMouseFunc = _register("mouse")
glutMotionFunc = _register("motion")
glutPassiveMotionFunc = _register("passive_motion")
glutEntryFunc = _register("entry")
glutVisibilityFunc = _register("visibility")
glutIdleFunc = _register("idle")
glutCloseFunc = _register("close")
glutWMCloseFunc = _register("close")
glutMouseWheelFunc = _register("wheel")


def glutTimerFunc(msecs, func, value):
    _state["timers"].append((_state["clock_ms"] + float(msecs), len(_state["timers"]), func, value))


def glutCreateMenu(func):
    return 1


def glutAddMenuEntry(label, value):
    pass


def glutAddSubMenu(label, submenu):
    pass


def glutAttachMenu(button):
    pass


def glutSetMenu(menu):
    pass


# --------------------------------------------------------------------------- main loop
def _advance(dt):
    """Move the simulated clock by dt ms, firing idle once and every timer that falls due."""
    target = _state["clock_ms"] + dt
    while True:
        due = [t for t in _state["timers"] if t[0] <= target]
        if not due:
            break
        t = min(due)
        _state["timers"].remove(t)
        _state["clock_ms"] = max(_state["clock_ms"], t[0])
        t[2](t[3])
    _state["clock_ms"] = target
    idle = _state["callbacks"].get("idle")
    if idle:
        idle()


def _write(frames):
    out = _config["output"]
    if out is None:
        return
    from PIL import Image
    imgs = [Image.fromarray(f[:, :, :3]) for f in frames]
    if len(imgs) == 1:
        imgs[0].save(out)
        _state["frames_written"] = [out]
        return
    if out.lower().endswith(".gif"):
        imgs[0].save(out, save_all=True, append_images=imgs[1:], duration=int(FRAME_MS), loop=0)
        _state["frames_written"] = [out]
        return
    root, ext = os.path.splitext(out)
    names = [out.format(i) if "{}" in out else f"{root}_{i:04d}{ext or '.png'}" for i in range(len(imgs))]
    for im, name in zip(imgs, names):
        im.save(name)
    _state["frames_written"] = names


def glutMainLoop():
    ctx = _state["window"]
    if ctx is None:
        raise RuntimeError("glutMainLoop: no window (call glutCreateWindow first)")
    display = _state["callbacks"].get("display")
    if display is None:
        raise RuntimeError("glutMainLoop: no display callback (glutDisplayFunc)")
    w, h = _state["size"]
    reshape = _state["callbacks"].get("reshape")
    if reshape:
        reshape(w, h)
    else:
        _gl.glViewport(0, 0, w, h)
    frames = []
    for k in range(max(1, _config["frames"])):
        if k > 0:
            _advance(FRAME_MS)
            if _state["leave"]:
                break
        _state["redisplay"] = False
        display()
        _gl.glFinish()
        img = ctx.image_rgba()
        frames.append(img)
        if _config["on_frame"]:
            _config["on_frame"](k, img)
        if _state["leave"]:
            break
    _write(frames)
    return frames


def glutMainLoopEvent():
    pass


# --------------------------------------------------------------------------- text
def _no_text(*args):
    raise GLNotSupported("GLUT text (glutBitmapCharacter / glutStrokeCharacter) is not implemented")


glutBitmapCharacter = glutStrokeCharacter = glutBitmapString = glutStrokeString = _no_text


def glutBitmapWidth(font, character):
    return 8


def glutStrokeWidth(font, character):
    return 104


GLUT_BITMAP_9_BY_15 = "GLUT_BITMAP_9_BY_15"
GLUT_BITMAP_8_BY_13 = "GLUT_BITMAP_8_BY_13"
GLUT_BITMAP_TIMES_ROMAN_10 = "GLUT_BITMAP_TIMES_ROMAN_10"
GLUT_BITMAP_TIMES_ROMAN_24 = "GLUT_BITMAP_TIMES_ROMAN_24"
GLUT_BITMAP_HELVETICA_10 = "GLUT_BITMAP_HELVETICA_10"
GLUT_BITMAP_HELVETICA_12 = "GLUT_BITMAP_HELVETICA_12"
GLUT_BITMAP_HELVETICA_18 = "GLUT_BITMAP_HELVETICA_18"
GLUT_STROKE_ROMAN = "GLUT_STROKE_ROMAN"
GLUT_STROKE_MONO_ROMAN = "GLUT_STROKE_MONO_ROMAN"


# --------------------------------------------------------------------------- shapes (freeglut 3.x)
def glutSolidSphere(radius, slices, stacks):
    _shapes.solid_sphere(radius, slices, stacks, gl=_gl)


def glutWireSphere(radius, slices, stacks):
    _shapes.wire_sphere(radius, slices, stacks, gl=_gl)


def glutSolidCube(size):
    _shapes.solid_cube(size, gl=_gl)


def glutWireCube(size):
    _shapes.wire_cube(size, gl=_gl)


def glutSolidCone(base, height, slices, stacks):
    _shapes.solid_cone(base, height, slices, stacks, gl=_gl)


def glutWireCone(base, height, slices, stacks):
    _shapes.wire_cone(base, height, slices, stacks, gl=_gl)


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _shapes.solid_torus(innerRadius, outerRadius, nsides, rings, gl=_gl)


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _shapes.wire_torus(innerRadius, outerRadius, nsides, rings, gl=_gl)


def glutSolidTeapot(size):
    _shapes.solid_teapot(size, gl=_gl)


def glutWireTeapot(size):
    _shapes.wire_teapot(size, gl=_gl)


def _solid(name):
    def f(*args):
        getattr(_shapes, name)(*args, gl=_gl)
    f.__name__ = name
    return f


glutSolidTetrahedron = _solid("solid_tetrahedron")
glutWireTetrahedron = _solid("wire_tetrahedron")
glutSolidOctahedron = _solid("solid_octahedron")
glutWireOctahedron = _solid("wire_octahedron")
glutSolidDodecahedron = _solid("solid_dodecahedron")
glutWireDodecahedron = _solid("wire_dodecahedron")
glutSolidIcosahedron = _solid("solid_icosahedron")
glutWireIcosahedron = _solid("wire_icosahedron")
if hasattr(_shapes, "solid_cylinder"):
    glutSolidCylinder = _solid("solid_cylinder")
    glutWireCylinder = _solid("wire_cylinder")
if hasattr(_shapes, "solid_rhombic_dodecahedron"):
    glutSolidRhombicDodecahedron = _solid("solid_rhombic_dodecahedron")
    glutWireRhombicDodecahedron = _solid("wire_rhombic_dodecahedron")
