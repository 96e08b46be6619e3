#!/usr/bin/env python3
"""speculum vs Mesa llvmpipe, side by side in one run.

    python benchmarks/bench.py                      # the full table (several minutes)
    python benchmarks/bench.py --quick              # bunny + quad at 512x512, 2 repeats
    python benchmarks/bench.py --scenes bunny --res 1920x1080 --modes glsl_pt8

Every row renders the same mesh, camera, lights and material on both sides:
speculum through ``speculum.render`` (the scene API: vertex stage, rasterization and
shading included in the timed frame) and Mesa through PyOpenGL + OSMesa in a worker
process (the mesh uploaded once into a VBO + IBO; a timed frame is glClear +
glDrawElements + glFinish).  Fixed-function modes use GL's lighting on the Mesa side and
the matching shading model here; per-pixel modes use a GLSL Blinn-Phong shader there and
shading="phong" here.  Runs alternate between the two sides, each timing its frames (at
least 3, and for 0.1 s) after 1.5 s of warm-up frames (``timed_frames``); the table gives
medians, the ratio speculum / llvmpipe (and, last, the range of the repetitions' own ratios:
each speculum run against the Mesa run just before it), speculum's peak memory for the frame (tracemalloc: NumPy
and Numba arrays), and the mean absolute difference of the two images over pixels that
both cover away from silhouettes, so that a fast wrong image cannot win.

The ``sphere_immediate`` row is the GL immediate-mode path: the same program
(``immediate_frame``: a 20,000-triangle sphere in glBegin/glEnd triangle strips, glNormal3f
and glVertex3f per vertex, every frame) through speculum.gl and through PyOpenGL on Mesa;
``sphere_list`` draws the same sphere from a display list compiled once (glCallList per
frame), which the issue's list does not name but a course program often does.
``objects_immediate`` is a course program's scene of many small objects: 100 small
spheres (64 triangles each, glBegin/glEnd strips), each drawn between glPushMatrix and
glPopMatrix with its own glTranslatef, glRotatef, glScalef and glMaterialfv -- the cost
of a draw and of the calls around it, not of the pixels.
"""
import argparse
import gc
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.environ.get("SPECULUM_MODELS", os.path.join(HERE, "..", "..", "shared", "models"))
CACHE = os.environ.get("SPECULUM_BENCH_CACHE", os.path.join(os.path.expanduser("~"), ".cache", "speculum-bench"))

MODES = ["unlit", "ff_flat_dir1", "ff_dir1", "ff_pt8", "glsl_pt1", "glsl_pt8"]
FOVY = 40.0
AMBIENT = 0.2
MAT_AMB, MAT_DIF, MAT_SPE, MAT_SHI = (0.1, 0.1, 0.1), (0.8, 0.6, 0.4), (0.5, 0.5, 0.5), 40.0
ATTEN = (1.0, 0.05, 0.02)


# --------------------------------------------------------------------------- scenes
def mesh_arrays(name):
    """(positions (V,3) float32 in the unit sphere, normals (V,3) float32 area-weighted,
    faces (F,3) uint32)."""
    os.makedirs(CACHE, exist_ok=True)
    path = os.path.join(CACHE, f"speculum-{name}.npz")
    if os.path.exists(path):
        d = np.load(path)
        return d["v"], d["n"], d["f"]
    if name == "quad":
        v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
        n = np.array([[-0.3, -0.3, 1], [0.3, -0.3, 1], [0.3, 0.3, 1], [-0.3, 0.3, 1]], np.float32)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        f = np.array([[0, 1, 2], [0, 2, 3]], np.uint32)
    elif name == "overdraw":
        layers = []
        for k in range(10):                       # ten full-screen layers, back to front
            z = -0.9 + 0.18 * k
            layers.append([[-1, -1, z], [1, -1, z], [1, 1, z], [-1, 1, z]])
        v = np.array(layers, np.float32).reshape(-1, 3)
        n = np.tile(np.array([0, 0, 1], np.float32), (len(v), 1))
        base = np.arange(10, dtype=np.uint32)[:, None] * 4
        f = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]], axis=1).reshape(-1, 3).astype(np.uint32)
    else:
        import trimesh
        src = {"bunny": "stanford-bunny.obj", "dragon1p6m": "dragon-100k.obj"}[name]
        m = trimesh.load(os.path.join(MODELS, src), force="mesh")
        if name == "dragon1p6m":
            m = m.subdivide_loop(2)
        v = np.asarray(m.vertices, np.float64)
        f = np.asarray(m.faces, np.uint32)
        v = v - (v.min(0) + v.max(0)) / 2
        v /= np.linalg.norm(v, axis=1).max()
        fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
        n = np.zeros_like(v)
        for k in range(3):
            np.add.at(n, f[:, k], fn)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
        v, n = v.astype(np.float32), n.astype(np.float32)
    np.savez(path, v=v, n=n, f=f)
    return v, n, f


def view_matrix(name):
    """eye_from_world: identity for the screen-filling quads, else yaw 25, pitch 10."""
    if name in ("quad", "overdraw"):
        return np.eye(4)
    dist = 1.0 / math.sin(math.radians(FOVY / 2)) * 1.05
    y, p = math.radians(25.0), math.radians(10.0)
    ry = np.array([[math.cos(y), 0, math.sin(y), 0], [0, 1, 0, 0], [-math.sin(y), 0, math.cos(y), 0], [0, 0, 0, 1]])
    rx = np.array([[1, 0, 0, 0], [0, math.cos(p), -math.sin(p), 0], [0, math.sin(p), math.cos(p), 0], [0, 0, 0, 1]])
    t = np.eye(4)
    t[2, 3] = -dist
    return t @ rx @ ry


def projection(name, w, h):
    from speculum.core.transforms import ortho, perspective
    if name in ("quad", "overdraw"):
        return ortho(-1, 1, -1, 1, -1, 1)
    dist = 1.0 / math.sin(math.radians(FOVY / 2)) * 1.05
    return perspective(FOVY, w / h, dist - 1.2, dist + 1.2)


def eye_lights(mode, name):
    """[(position4 in eye space, diffuse, specular)]"""
    quad = name in ("quad", "overdraw")
    if mode == "unlit":
        return []
    if mode.endswith("dir1"):
        return [((0.577, 0.577, 0.577, 0.0), (0.9, 0.9, 0.9), (1.0, 1.0, 1.0))]
    n = 8 if mode.endswith("8") else 1
    if n == 1:
        return [((0.3, 0.4, 0.8, 1.0) if quad else (2.0, 2.0, 0.0, 1.0), (0.9, 0.9, 0.9), (1.0, 1.0, 1.0))]
    out = []
    for i in range(n):
        a = 2 * math.pi * i / n
        p = (0.8 * math.cos(a), 0.8 * math.sin(a), 0.6 + 0.1 * i, 1.0) if quad else \
            (3 * math.cos(a), 1.5 * math.sin(2 * a), -2.9 + 2.5 * math.sin(a), 1.0)
        c = 0.9 / n * 2.5
        out.append((p, (c, c * (0.6 + 0.05 * i), c * (1.0 - 0.05 * i)), (c, c, c)))
    return out


# --------------------------------------------------------------------------- immediate mode
# The GL immediate-mode row: a sphere of 20,000 triangles sent with glBegin/glEnd every
# frame (one triangle strip per stack, glNormal3f + glVertex3f per vertex), the same
# program on both sides: speculum.gl, and PyOpenGL on Mesa.
IMMEDIATE = "sphere_immediate"
DISPLAY_LIST = "sphere_list"        # the same sphere compiled once into a display list
OBJECTS = "objects_immediate"       # 100 small spheres, a matrix and a material each
GL_ROWS = (IMMEDIATE, DISPLAY_LIST, OBJECTS)
OBJECT_STACKS, OBJECT_SLICES, OBJECT_GRID = 4, 8, 10
IMMEDIATE_STACKS = IMMEDIATE_SLICES = 100       # 2 * 100 * 100 triangles


def immediate_rings():
    """(STACKS + 1) rings of (SLICES + 1) unit vectors, Python tuples: the per-frame work
    is the GL calls, as in a course program with its vertices precomputed."""
    rings = []
    for i in range(IMMEDIATE_STACKS + 1):
        t = math.pi * i / IMMEDIATE_STACKS
        rings.append([(math.sin(t) * math.cos(2 * math.pi * j / IMMEDIATE_SLICES), math.cos(t),
                       math.sin(t) * math.sin(2 * math.pi * j / IMMEDIATE_SLICES))
                      for j in range(IMMEDIATE_SLICES + 1)])
    return rings


def immediate_setup(gl, w, h):
    """The bunny's camera, light and material (Gouraud, one directional light)."""
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(projection(IMMEDIATE, w, h).T.copy())
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [AMBIENT] * 3 + [1.0])
    (pos, dif, spe), = eye_lights("ff_dir1", IMMEDIATE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, list(pos))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [*dif, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [*spe, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0, 0, 0, 1])
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLoadMatrixd(view_matrix(IMMEDIATE).T.copy())
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [*MAT_AMB, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [*MAT_DIF, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [*MAT_SPE, 1.0])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, MAT_SHI)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glClearColor(0, 0, 0, 1)


def _sphere_strips(gl, rings):
    """The sphere in immediate mode: a triangle strip per stack (rings: stacks + 1 rings
    of slices + 1 unit vectors)."""
    for i in range(len(rings) - 1):
        a, b = rings[i], rings[i + 1]
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(len(a)):
            x, y, z = a[j]
            gl.glNormal3f(x, y, z)
            gl.glVertex3f(x, y, z)
            x, y, z = b[j]
            gl.glNormal3f(x, y, z)
            gl.glVertex3f(x, y, z)
        gl.glEnd()


def object_rings():
    """The small sphere of ``objects_frame``: (OBJECT_STACKS + 1) rings of unit vectors."""
    return [[(math.sin(math.pi * i / OBJECT_STACKS) * math.cos(2 * math.pi * j / OBJECT_SLICES),
              math.cos(math.pi * i / OBJECT_STACKS),
              math.sin(math.pi * i / OBJECT_STACKS) * math.sin(2 * math.pi * j / OBJECT_SLICES))
             for j in range(OBJECT_SLICES + 1)] for i in range(OBJECT_STACKS + 1)]


def objects_frame(gl, rings):
    """One frame of the many-objects row: clear, OBJECT_GRID^2 small spheres on a grid,
    each with its own transform and diffuse colour, glFinish."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    n = OBJECT_GRID
    for k in range(n * n):
        gl.glPushMatrix()
        gl.glTranslatef(-0.81 + 1.8 * (k % n) / (n - 1), -0.79 + 1.8 * (k // n) / (n - 1), 0.0)
        gl.glRotatef(7.0 * k, 0.3, 1.0, 0.1)
        gl.glScalef(0.085, 0.085, 0.085)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE,
                        [0.2 + 0.6 * (k % n) / n, 0.8 - 0.6 * (k // n) / n, 0.4, 1.0])
        _sphere_strips(gl, rings)
        gl.glPopMatrix()
    gl.glFinish()


def gl_row_frame(gl, name, w, h):
    """The set-up of a GL row (``immediate_setup``, and the row's own: the display list,
    GL_NORMALIZE for the scaled objects) -> its frame function."""
    immediate_setup(gl, w, h)
    if name == OBJECTS:
        gl.glEnable(gl.GL_NORMALIZE)
        rings = object_rings()
        return lambda: objects_frame(gl, rings)
    rings = immediate_rings()
    if name == DISPLAY_LIST:
        lst = immediate_list(gl, rings)
        return lambda: list_frame(gl, lst)
    return lambda: immediate_frame(gl, rings)


def immediate_frame(gl, rings):
    """One frame: clear, the sphere in immediate mode, glFinish."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _sphere_strips(gl, rings)
    gl.glFinish()


def immediate_list(gl, rings):
    """The sphere compiled into a display list (GL_COMPILE, outside the timed frames)."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    _sphere_strips(gl, rings)
    gl.glEndList()
    return lst


def list_frame(gl, lst):
    """One frame of the display-list row: clear, glCallList, glFinish."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glCallList(lst)
    gl.glFinish()


class _GLFrame:
    """What a speculum.gl frame returns: the image read back on access."""

    @property
    def rgba(self):
        import speculum.gl as sgl
        return sgl.read_image()


def speculum_immediate_fn(w, h, threads=None, display_list=False, name=None):
    """A frame function of a GL row (name one of GL_ROWS; by default the immediate-mode
    sphere, or with display_list its display list)."""
    import speculum.gl as sgl
    from speculum.core.jit import threads as jit_threads
    name = name or (DISPLAY_LIST if display_list else IMMEDIATE)
    ctx = sgl.create_context(w, h)
    draw = gl_row_frame(sgl, name, w, h)

    def frame():
        sgl.make_current(ctx)
        with jit_threads(threads):
            draw()
        return _GLFrame()
    return frame


# --------------------------------------------------------------------------- speculum side
def speculum_frame_fn(name, mode, w, h, threads=None):
    """A zero-argument function rendering one frame (returns the Frame; its 8-bit image is
    made on access, outside the timed frame, as Mesa's readback is timed apart)."""
    import speculum as sp
    v, n, f = mesh_arrays(name)
    V = view_matrix(name)
    P = projection(name, w, h)
    cam = sp.Camera(V, "frustum", window=None)
    cam.projection = lambda W, H, near, far: P          # the exact matrix Mesa gets
    cam.near, cam.far = 1.0, 2.0
    scene = sp.Scene(ambient=AMBIENT, background=(0, 0, 0, 1), local_viewer=mode.startswith("glsl"))
    mesh = sp.Mesh(v.astype(np.float64), f.astype(np.int64), n.astype(np.float64))
    scene.add(mesh, sp.Material(ambient=MAT_AMB, diffuse=MAT_DIF, specular=MAT_SPE, shininess=MAT_SHI))
    for pos, dif, spe in eye_lights(mode, name):
        if pos[3] == 0:
            scene.add(sp.DirectionalLight(direction=[-c for c in pos[:3]], diffuse=dif, specular=spe,
                                          space="camera"))
        else:
            scene.add(sp.PointLight(position=pos[:3], diffuse=dif, specular=spe, attenuation=ATTEN,
                                    space="camera"))
    shading = {"unlit": "gouraud", "ff_flat_dir1": "flat"}.get(mode, "gouraud" if mode.startswith("ff") else "phong")

    def frame():
        return sp.render(scene, cam, w, h, shading=shading, specular="blinn", flat="provoking",
                         lighting=mode != "unlit", threads=threads)
    return frame


# --------------------------------------------------------------------------- timing
WARM_UP_S = 1.5
TIMED_S = 0.1


def timed_frames(frame, n):
    """Times (s) of at least n calls of frame() and as many as fit in TIMED_S, after
    warm-up calls for at least WARM_UP_S (and at least one), on either side.  On this kind
    of machine a process that has been idle while the other side ran computes slowly for
    a while after it wakes, with both CPUs busy and no steal time reported.  Measured: on
    one machine (AVX-512) the bunny's 512x512 frames took 14-20 ms for the first 0.3-0.5 s
    after a Mesa run, then 8-10 ms; on another (AVX2, 2026-12-21) the immediate-mode
    sphere's frames took 36 ms for the first second after a Mesa run against 19-21 ms
    before it, while after a 3 s sleep or a 3 s busy subprocess they took 19-22 ms from
    the start; with 0.6 s of warm-up the timed frames after each Mesa run read 37, 27, 22,
    21 ms, with 1.5 s 19, 20, 20, 20.  The warm-up outlasts that, on both sides alike
    (the Mesa worker times its frames with this function too); and three timed 1 ms
    frames are one interruption from a wrong median."""
    t_end = time.perf_counter() + WARM_UP_S
    frame()
    while time.perf_counter() < t_end:
        frame()
    times = []
    t_end = time.perf_counter() + TIMED_S
    while len(times) < n or time.perf_counter() < t_end:
        t0 = time.perf_counter()
        frame()
        times.append(time.perf_counter() - t0)
    return times


# --------------------------------------------------------------------------- Mesa side
MESA_WORKER = r'''
import json, os, sys, time
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
import OpenGL
OpenGL.ERROR_CHECKING = False
import numpy as np
from OpenGL import GL as gl, osmesa
from OpenGL.GL import shaders
sys.path.insert(0, sys.argv[1])
import bench
name, w, h, repeats, modes, out = sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), sys.argv[6].split(","), sys.argv[7]
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
buf = np.zeros((h, w, 4), np.uint8)
osmesa.OSMesaMakeCurrent(ctx, buf, gl.GL_UNSIGNED_BYTE, w, h)
gl.glViewport(0, 0, w, h)
if name in bench.GL_ROWS:
    frame = bench.gl_row_frame(gl, name, w, h)
    results = {}
    for mode in modes:
        results[mode] = bench.timed_frames(frame, repeats)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        img = np.frombuffer(bytes(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)), np.uint8).reshape(h, w, 4)[::-1]
        np.save(out + "." + mode + ".npy", img)
    json.dump(results, open(out, "w"))
    sys.exit(0)
v, n, f = bench.mesh_arrays(name)
vn = np.ascontiguousarray(np.hstack([v, n]).astype(np.float32))
vbo, ibo = gl.glGenBuffers(2)
gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo); gl.glBufferData(gl.GL_ARRAY_BUFFER, vn.nbytes, vn, gl.GL_STATIC_DRAW)
gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo); gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, f.nbytes, np.ascontiguousarray(f), gl.GL_STATIC_DRAW)
V = bench.view_matrix(name); P = bench.projection(name, w, h)
VS = """#version 130
in vec3 position; in vec3 normal;
uniform mat4 modelview; uniform mat4 proj; uniform mat3 normal_matrix;
out vec3 p_eye; out vec3 n_eye;
void main() { vec4 p = modelview * vec4(position, 1.0); p_eye = p.xyz; n_eye = normal_matrix * normal; gl_Position = proj * p; }"""
FS = """#version 130
#define N_LIGHTS %d
in vec3 p_eye; in vec3 n_eye;
uniform vec3 light_pos[N_LIGHTS]; uniform vec3 light_dif[N_LIGHTS]; uniform vec3 light_spe[N_LIGHTS];
uniform vec3 atten; uniform vec3 base; uniform vec3 kd; uniform vec3 ks; uniform float shininess;
out vec4 color;
void main() {
  vec3 nrm = normalize(n_eye); vec3 eye = normalize(-p_eye); vec3 sum = base;
  for (int k = 0; k < N_LIGHTS; k++) {
    vec3 to_light = light_pos[k] - p_eye; float d = length(to_light); vec3 l = to_light / d;
    float f = 1.0 / (atten.x + atten.y * d + atten.z * d * d);
    float lambert = max(dot(nrm, l), 0.0);
    float spec = lambert > 0.0 ? pow(max(dot(nrm, normalize(l + eye)), 0.0), shininess) : 0.0;
    sum += f * (lambert * kd * light_dif[k] + spec * ks * light_spe[k]);
  }
  color = vec4(min(sum, vec3(1.0)), 1.0);
}"""
results = {}
for mode in modes:
    lts = bench.eye_lights(mode, name)
    prog = None
    gl.glUseProgram(0)
    gl.glDisable(gl.GL_LIGHTING)
    for i in range(8):
        gl.glDisable(gl.GL_LIGHT0 + i)
    if mode.startswith("glsl"):
        prog = shaders.compileProgram(shaders.compileShader(VS, gl.GL_VERTEX_SHADER),
                                      shaders.compileShader(FS % len(lts), gl.GL_FRAGMENT_SHADER))
        gl.glBindAttribLocation(prog, 0, "position"); gl.glBindAttribLocation(prog, 1, "normal"); gl.glLinkProgram(prog)
        gl.glUseProgram(prog)
        loc = lambda s: gl.glGetUniformLocation(prog, s)
        gl.glUniformMatrix4fv(loc("modelview"), 1, gl.GL_TRUE, V.astype(np.float32))
        gl.glUniformMatrix4fv(loc("proj"), 1, gl.GL_TRUE, P.astype(np.float32))
        gl.glUniformMatrix3fv(loc("normal_matrix"), 1, gl.GL_TRUE, np.linalg.inv(V[:3, :3]).T.astype(np.float32))
        gl.glUniform3fv(loc("light_pos"), len(lts), np.array([l[0][:3] for l in lts], np.float32))
        gl.glUniform3fv(loc("light_dif"), len(lts), np.array([l[1] for l in lts], np.float32))
        gl.glUniform3fv(loc("light_spe"), len(lts), np.array([l[2] for l in lts], np.float32))
        gl.glUniform3f(loc("atten"), *bench.ATTEN)
        gl.glUniform3f(loc("base"), *[bench.MAT_AMB[c] * bench.AMBIENT for c in range(3)])
        gl.glUniform3f(loc("kd"), *bench.MAT_DIF); gl.glUniform3f(loc("ks"), *bench.MAT_SPE)
        gl.glUniform1f(loc("shininess"), bench.MAT_SHI)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
        gl.glEnableVertexAttribArray(0); gl.glEnableVertexAttribArray(1)
        gl.glVertexAttribPointer(0, 3, gl.GL_FLOAT, False, 24, None)
        gl.glVertexAttribPointer(1, 3, gl.GL_FLOAT, False, 24, gl.GLvoidp(12))
    else:
        gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadMatrixd(P.T.copy())
        gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [bench.AMBIENT] * 3 + [1.0])
        for i, (pos, dif, spe) in enumerate(lts):
            L = gl.GL_LIGHT0 + i
            gl.glLightfv(L, gl.GL_POSITION, list(pos)); gl.glLightfv(L, gl.GL_DIFFUSE, [*dif, 1.0])
            gl.glLightfv(L, gl.GL_SPECULAR, [*spe, 1.0]); gl.glLightfv(L, gl.GL_AMBIENT, [0, 0, 0, 1])
            if pos[3] != 0:
                gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, bench.ATTEN[0])
                gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, bench.ATTEN[1])
                gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, bench.ATTEN[2])
            gl.glEnable(L)
        gl.glLoadMatrixd(V.T.copy())
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [*bench.MAT_AMB, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [*bench.MAT_DIF, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [*bench.MAT_SPE, 1.0])
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, bench.MAT_SHI)
        gl.glShadeModel(gl.GL_FLAT if mode == "ff_flat_dir1" else gl.GL_SMOOTH)
        if mode == "unlit":
            gl.glColor3f(*bench.MAT_DIF)
        else:
            gl.glEnable(gl.GL_LIGHTING)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY); gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 24, None); gl.glNormalPointer(gl.GL_FLOAT, 24, gl.GLvoidp(12))
    gl.glEnable(gl.GL_DEPTH_TEST); gl.glDepthFunc(gl.GL_LESS); gl.glClearColor(0, 0, 0, 1)
    def draw():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glDrawElements(gl.GL_TRIANGLES, f.size, gl.GL_UNSIGNED_INT, None)
        gl.glFinish()
    times = bench.timed_frames(draw, repeats)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    img = np.frombuffer(bytes(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)), np.uint8).reshape(h, w, 4)[::-1]
    np.save(out + "." + mode + ".npy", img)
    results[mode] = times
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY); gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    if prog is not None:
        gl.glDisableVertexAttribArray(0); gl.glDisableVertexAttribArray(1)
json.dump(results, open(out, "w"))
'''


def mesa_run(name, w, h, repeats, modes, workdir):
    out = os.path.join(workdir, f"mesa-{name}-{w}x{h}.json")
    env = dict(os.environ)
    env.pop("LP_NUM_THREADS", None)
    r = subprocess.run([sys.executable, "-c", MESA_WORKER, HERE, name, str(w), str(h), str(repeats),
                        ",".join(modes), out], capture_output=True, text=True, env=env, timeout=1800)
    if r.returncode != 0:
        raise RuntimeError(f"Mesa worker failed:\n{r.stderr[-3000:]}")
    times = json.load(open(out))
    imgs = {m: np.load(out + "." + m + ".npy") for m in modes}
    return times, imgs


def image_difference(a, b):
    """Mean |a - b| (0-255 units) over pixels both cover, away from silhouettes."""
    cov_a = a[:, :, :3].max(axis=2) > 0
    cov_b = b[:, :, :3].max(axis=2) > 0
    both = cov_a & cov_b
    inner = both.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inner &= np.roll(np.roll(both, dy, 0), dx, 1)
    if not inner.any():
        return float("nan")
    return float(np.abs(a[inner, :3].astype(int) - b[inner, :3].astype(int)).mean())


# --------------------------------------------------------------------------- the table
def bench_rows(scenes, resolutions, modes, repeats, threads=None):
    import tracemalloc
    from speculum import release_memory
    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        for name in scenes:
            for (w, h) in resolutions:
                # each scene starts as the Mesa side does, in a fresh state: not with the
                # memory pool holding the previous scene's frames (after the dragon, 380
                # MB; measured: the display-list sphere's frames then took 1.5x as long)
                release_memory()
                gc.collect()
                row_modes = {"overdraw": ["glsl_pt8"], IMMEDIATE: ["ff_dir1"],
                             DISPLAY_LIST: ["ff_dir1"], OBJECTS: ["ff_dir1"]}.get(name, modes)
                if name in GL_ROWS:
                    fns = {m: speculum_immediate_fn(w, h, threads, name=name)
                           for m in row_modes}
                else:
                    fns = {m: speculum_frame_fn(name, m, w, h, threads) for m in row_modes}
                for fn in fns.values():            # compile and warm caches outside the timing
                    fn()
                spec_times = {m: [] for m in row_modes}
                mesa_times = {m: [] for m in row_modes}
                mesa_imgs = None
                peak = {}
                for rep in range(repeats):
                    # alternate: one Mesa run (all modes), then speculum, per repetition
                    t, imgs = mesa_run(name, w, h, 3, row_modes, workdir)
                    mesa_imgs = imgs
                    for m in row_modes:
                        mesa_times[m].append(statistics.median(t[m]))
                    for m in row_modes:
                        # as on the Mesa side (``timed_frames``)
                        spec_times[m].append(statistics.median(timed_frames(fns[m], 3)))
                for m in row_modes:
                    # the frame's whole footprint: with the workspace pool emptied first,
                    # every array the frame uses is allocated (and counted) again
                    release_memory()
                    tracemalloc.start()
                    img = fns[m]().rgba
                    peak[m] = tracemalloc.get_traced_memory()[1] / 2 ** 20
                    tracemalloc.stop()
                    s_ms = statistics.median(spec_times[m]) * 1e3
                    m_ms = statistics.median(mesa_times[m]) * 1e3
                    # each repetition's own ratio (its speculum run against the Mesa run
                    # just before it): how far the machine's phases move a row
                    reps = [s / t for s, t in zip(spec_times[m], mesa_times[m])]
                    rows.append(dict(scene=name, res=f"{w}x{h}", mode=m, speculum_ms=s_ms, llvmpipe_ms=m_ms,
                                     ratio=s_ms / m_ms, ratio_runs=reps, peak_mb=peak[m],
                                     mad=image_difference(img, mesa_imgs[m])))
                    print(f"{name:>10} {w}x{h:<5} {m:<13} {_ms(s_ms)} {_ms(m_ms)} {s_ms / m_ms:7.2f} "
                          f"{peak[m]:8.0f} {rows[-1]['mad']:6.3f} {min(reps):5.2f}-{max(reps):.2f}",
                          flush=True)
    return rows


def _ms(v):
    """A table cell of milliseconds: two decimals below 10 ms (the quad's 512x512 frames
    are a few tenths of a millisecond on either side), one above."""
    return f"{v:9.2f}" if v < 10 else f"{v:9.1f}"


WARM_RUNS = 5    # warm starts are a second or two each: a median of several, as elsewhere


def startup_times():
    """Cold (empty Numba cache) and warm `speculum demo` (the median of WARM_RUNS), and
    import + first render (warm cache, median of WARM_RUNS)."""
    out = {}
    with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)

        def wall(args):
            t0 = time.perf_counter()
            subprocess.run([sys.executable] + args, env=env, check=True, capture_output=True)
            return time.perf_counter() - t0
        demo = ["-m", "speculum", "demo", "-o", os.path.join(tmp, "d.png")]
        out["demo_cold_s"] = wall(demo)
        out["demo_warm_s"] = statistics.median(wall(demo) for _ in range(WARM_RUNS))
        code = ("import speculum as sp; s = sp.Scene(); s.add(sp.shapes.sphere()); "
                "s.add(sp.DirectionalLight()); sp.render(s, sp.Camera.look_at(), 640, 480)")
        out["first_image_s"] = statistics.median(wall(["-c", code]) for _ in range(WARM_RUNS))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=f"bunny,dragon1p6m,quad,overdraw,{IMMEDIATE},{DISPLAY_LIST},{OBJECTS}")
    ap.add_argument("--res", default="512x512,1920x1080")
    ap.add_argument("--modes", default=",".join(MODES))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--quick", action="store_true", help="bunny + quad at 512x512, 2 repeats")
    ap.add_argument("--no-startup", action="store_true", help="skip the cold/warm start timings")
    ap.add_argument("--json", help="also write the rows as JSON here")
    a = ap.parse_args(argv)
    if a.quick:
        a.scenes, a.res, a.repeats = "bunny,quad", "512x512", 2
    scenes, modes = a.scenes.split(","), a.modes.split(",")
    known_scenes = ("bunny", "dragon1p6m", "quad", "overdraw") + GL_ROWS
    for kind, given, known in (("scene", scenes, known_scenes), ("mode", modes, MODES)):
        unknown = [x for x in given if x not in known]
        if unknown:     # an unknown mode would silently render something else on each side
            ap.error(f"unknown {kind} {', '.join(unknown)}; choose from {', '.join(known)}")
    try:
        res = [tuple(int(x) for x in r.split("x")) for r in a.res.split(",")]
    except ValueError:
        ap.error(f"--res takes WxH[,WxH...], got {a.res!r}")
    print(f"{'scene':>10} {'res':<9} {'mode':<13} {'speculum':>9} {'llvmpipe':>9} {'ratio':>7} "
          f"{'peak MB':>8} {'MAD':>6} {'runs':>9}")
    print(f"{'':>10} {'':<9} {'':<13} {'ms':>9} {'ms':>9} {'':>7}")
    rows = bench_rows(scenes, res, modes, a.repeats, a.threads)
    extra = {} if a.no_startup else startup_times()
    for k, v in extra.items():
        print(f"{k}: {v:.2f}")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(dict(rows=rows, startup=extra), fh, indent=1)


if __name__ == "__main__":
    main()
