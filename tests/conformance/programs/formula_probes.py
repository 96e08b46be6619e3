"""Single-vertex probes of the fixed-function lighting and fog equations.

Each entry of CASES sets up lights, materials, light model, colour material, normal
rescaling and fog from scratch, then draws ONE primitive covering exactly one pixel of a
(len(CASES) x 1) image: case i is drawn into glViewport(i, 0, 1, 1) with an orthographic
projection centred on the probe vertex, so the pixel holds the colour GL computed for that
one vertex -- a size-1 GL_POINT, or (for two-sided lighting, since points are always
front-facing) a flat-shaded triangle whose provoking (last) vertex is the probe vertex,
wound CCW ("front") or CW ("back") in the window.

tests/conformance/test_conformance.py evaluates the GL 2.1 lighting (section 2.14.1) and
fog (3.11) equations in closed form for each case and requires both Mesa's and speculum's
pixel to match it within 1/255 per channel (RGBA: the lit alpha is the diffuse alpha).

Case keys (all optional but "name"):
  lights     list of dicts: position (4), ambient, diffuse, specular (4 each), att (kc, kl, kq),
             spot_dir (3), cutoff, exponent -- given to glLight under light_mv
  light_mv   4x4 row-major modelview current at the glLight calls (default: mv)
  mv         4x4 row-major modelview for the vertex (default identity)
  front, back  material dicts: ambient, diffuse, specular, emission (4), shininess
  model      dict: ambient (4), local (bool), two_side (bool), separate (bool)
  cm         (face, mode, colour4) colour material with glColor4f at the vertex; face and mode
             are the GL enum names
  color      glColor4f for unlit probes (lighting = False)
  lighting   default True
  nmode      None, "NORMALIZE" or "RESCALE_NORMAL"
  vertex, normal
  fog        dict: mode ("LINEAR", "EXP", "EXP2"), color (4), start, end, density
  prim       "point" (default), "front" or "back" (flat-shaded triangle)
"""
import math

import numpy as np

SIZE = None     # set below from the number of cases
DESCRIPTION = "one-pixel probes of the lighting / fog equations (closed form in the test)"


def rot(angle, x, y, z):
    a = math.radians(angle)
    v = np.array([x, y, z], float)
    v /= np.linalg.norm(v)
    c, s = math.cos(a), math.sin(a)
    K = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    m = np.eye(4)
    m[:3, :3] = c * np.eye(3) + s * K + (1 - c) * np.outer(v, v)
    return m


def trans(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def L(**kw):
    d = dict(position=[0.0, 0.0, 1.0, 0.0], ambient=[0.0, 0.0, 0.0, 1.0], diffuse=[1.0, 1.0, 1.0, 1.0],
             specular=[1.0, 1.0, 1.0, 1.0], att=(1.0, 0.0, 0.0), spot_dir=[0.0, 0.0, -1.0],
             cutoff=180.0, exponent=0.0)
    d.update(kw)
    return d


def M(**kw):
    d = dict(ambient=[0.2, 0.2, 0.2, 1.0], diffuse=[0.8, 0.8, 0.8, 1.0], specular=[0.0, 0.0, 0.0, 1.0],
             emission=[0.0, 0.0, 0.0, 1.0], shininess=0.0)
    d.update(kw)
    return d


DARK = dict(ambient=[0.0, 0.0, 0.0, 1.0])
CASES = []


def case(name, **kw):
    kw["name"] = name
    kw.setdefault("lights", [L()])
    kw.setdefault("mv", np.eye(4))
    kw.setdefault("front", M())
    kw.setdefault("back", M())
    kw.setdefault("model", {})
    kw.setdefault("vertex", (0.0, 0.0, 0.0))
    kw.setdefault("normal", (0.0, 0.0, 1.0))
    kw.setdefault("prim", "point")
    CASES.append(kw)


n1 = (0.2, 0.35, 0.915)
# ---- light pnames
case("light ambient only", lights=[L(ambient=[0.3, 0.2, 0.1, 1.0], diffuse=[0, 0, 0, 1], specular=[0, 0, 0, 1])],
     front=M(ambient=[0.6, 0.7, 0.9, 1.0]), model=dict(ambient=[0, 0, 0, 1]))
case("light diffuse, directional", lights=[L(position=[0.3, 0.4, 0.866, 0.0], diffuse=[0.9, 0.6, 0.3, 1.0])],
     model=dict(ambient=[0, 0, 0, 1]))
case("light specular, infinite viewer, shininess 32",
     lights=[L(position=[0.5, 0.3, 1.0, 0.0], specular=[0.8, 0.7, 0.2, 1.0], diffuse=[0.2, 0.2, 0.2, 1.0])],
     front=M(specular=[1.0, 1.0, 1.0, 1.0], shininess=32.0), normal=n1)
case("positional light w = 1", lights=[L(position=[1.0, 1.5, 2.0, 1.0])], vertex=(-0.3, 0.2, -1.0),
     front=M(specular=[0.5, 0.5, 0.5, 1.0], shininess=20.0), normal=n1)
case("positional light w = 2", lights=[L(position=[2.0, 3.0, 4.0, 2.0], diffuse=[0.7, 0.8, 0.5, 1.0])],
     vertex=(-0.3, 0.2, -1.0), normal=n1)
case("position under a rotated+translated modelview, vertex under identity",
     lights=[L(position=[0.0, 0.0, 2.0, 1.0], specular=[0.6, 0.6, 0.6, 1.0])],
     light_mv=trans(0.5, -0.2, 0.3) @ rot(-40.0, 0.0, 1.0, 0.0) @ rot(20.0, 1.0, 0.0, 0.0),
     front=M(specular=[1.0, 1.0, 1.0, 1.0], shininess=10.0), vertex=(0.2, 0.1, -0.5), normal=n1)
case("light and vertex under the same non-identity modelview",
     lights=[L(position=[0.8, 1.0, 1.5, 1.0])], mv=trans(0.3, 0.2, -2.0) @ rot(35.0, 0.3, 1.0, 0.2),
     vertex=(0.1, -0.2, 0.3), normal=(0.3, 0.5, 0.81))
case("directional light under a rotated modelview",
     lights=[L(position=[0.0, 0.0, 1.0, 0.0], diffuse=[0.5, 0.9, 0.6, 1.0])], light_mv=rot(50.0, 1.0, 0.0, 0.0),
     model=dict(ambient=[0, 0, 0, 1]), normal=(0.0, 0.6, 0.8))
case("spot inside the cone, cutoff 30 exponent 10",
     lights=[L(position=[0.0, 0.0, 2.0, 1.0], spot_dir=[0.1, 0.05, -1.0], cutoff=30.0, exponent=10.0,
               ambient=[0.2, 0.2, 0.2, 1.0])], vertex=(0.5, 0.3, 0.0))
case("spot outside the cone (light ambient off too)",
     lights=[L(position=[0.0, 0.0, 2.0, 1.0], spot_dir=[0.0, 0.0, -1.0], cutoff=12.0,
               ambient=[0.3, 0.3, 0.3, 1.0])], vertex=(0.8, 0.1, 0.0))
case("spot cutoff 90, in front, exponent 2",
     lights=[L(position=[0.0, 1.0, 1.0, 1.0], spot_dir=[0.0, -1.0, -0.3], cutoff=90.0, exponent=2.0)],
     vertex=(0.4, -0.2, 0.0))
case("spot cutoff 90, behind the light",
     lights=[L(position=[0.0, -0.5, 1.0, 1.0], spot_dir=[0.0, -1.0, 0.0], cutoff=90.0,
               ambient=[0.3, 0.3, 0.3, 1.0])], vertex=(0.2, 0.3, 0.0))
case("spot on a directional light, inside",
     lights=[L(position=[0.0, 0.0, 1.0, 0.0], spot_dir=[0.0, -0.5, -0.866], cutoff=45.0, exponent=3.0)])
case("spot on a directional light, outside",
     lights=[L(position=[0.0, 0.0, 1.0, 0.0], spot_dir=[0.0, -0.5, -0.866], cutoff=20.0,
               ambient=[0.4, 0.4, 0.4, 1.0])])
case("spot direction under a rotated modelview",
     lights=[L(position=[0.0, 0.0, 2.0, 1.0], spot_dir=[0.0, 0.0, -1.0], cutoff=25.0, exponent=5.0)],
     light_mv=rot(12.0, 0.0, 1.0, 0.0), vertex=(0.35, 0.0, 0.0))
case("cutoff 180 ignores the exponent and direction",
     lights=[L(position=[0.5, 0.5, 1.5, 1.0], spot_dir=[0.0, 0.0, 1.0], cutoff=180.0, exponent=40.0)],
     vertex=(0.2, -0.1, 0.0))
case("constant attenuation 2.5", lights=[L(position=[0.5, 0.5, 1.0, 1.0], att=(2.5, 0.0, 0.0),
                                           ambient=[0.2, 0.1, 0.1, 1.0])], vertex=(0.1, 0.0, 0.0))
case("linear attenuation 0.7", lights=[L(position=[0.5, 0.5, 2.0, 1.0], att=(0.0, 0.7, 0.0))],
     vertex=(-0.4, 0.1, 0.0))
case("quadratic attenuation 0.4", lights=[L(position=[-0.5, 0.8, 1.6, 1.0], att=(0.0, 0.0, 0.4))],
     vertex=(0.3, -0.2, 0.0), front=M(specular=[0.6, 0.6, 0.6, 1.0], shininess=8.0))
case("all attenuation terms, attenuated light ambient",
     lights=[L(position=[1.0, 1.5, 2.0, 1.0], att=(0.5, 0.3, 0.1), ambient=[0.2, 0.1, 0.0, 1.0])],
     front=M(specular=[0.5, 0.5, 0.5, 1.0], shininess=20.0), vertex=(-0.3, 0.2, -1.0))
case("attenuation on a directional light is ignored",
     lights=[L(position=[0.3, 0.2, 1.0, 0.0], att=(4.0, 2.0, 1.0), ambient=[0.2, 0.2, 0.2, 1.0])])
case("two lights summed, one coloured spot",
     lights=[L(position=[1.0, 0.0, 1.0, 0.0], diffuse=[0.6, 0.2, 0.2, 1.0]),
             L(position=[-0.5, 0.3, 1.5, 1.0], diffuse=[0.1, 0.3, 0.6, 1.0], specular=[0, 0, 0, 1],
               spot_dir=[0.2, -0.1, -1.0], cutoff=40.0, exponent=1.5)], vertex=(0.1, 0.1, 0.0))
# ---- materials
case("material ambient x model ambient + light ambient",
     lights=[L(ambient=[0.1, 0.3, 0.2, 1.0], diffuse=[0, 0, 0, 1], specular=[0, 0, 0, 1])],
     front=M(ambient=[0.9, 0.5, 0.7, 1.0]), model=dict(ambient=[0.3, 0.2, 0.1, 1.0]))
case("material emission", front=M(emission=[0.3, 0.1, 0.2, 1.0]),
     lights=[L(position=[0.0, 0.8, 0.6, 0.0])])
case("glMaterial GL_AMBIENT_AND_DIFFUSE", front=M(ambient=[0.5, 0.2, 0.8, 1.0], diffuse=[0.5, 0.2, 0.8, 1.0]),
     lights=[L(position=[0.3, 0.3, 0.9, 0.0], ambient=[0.2, 0.2, 0.2, 1.0])])
case("shininess 0: full specular wherever lit", lights=[L(position=[1.0, 0.0, 0.2, 0.0])],
     front=M(specular=[0.4, 0.5, 0.6, 1.0], diffuse=[0.0, 0.0, 0.0, 1.0]))
case("shininess 128", lights=[L(position=[0.1, 0.05, 1.0, 0.0])], normal=(0.05, 0.02, 1.0),
     front=M(specular=[1.0, 0.8, 0.6, 1.0], shininess=128.0, diffuse=[0.2, 0.2, 0.2, 1.0]))
case("diffuse alpha is the lit alpha", front=M(diffuse=[0.6, 0.5, 0.4, 0.35]))
case("N.L < 0: ambient and emission only", lights=[L(position=[0.0, 0.0, -1.0, 0.0], ambient=[0.2, 0.2, 0.2, 1.0])],
     front=M(specular=[1.0, 1.0, 1.0, 1.0], emission=[0.1, 0.0, 0.1, 1.0]))
# ---- light model
case("light model ambient", model=dict(ambient=[0.3, 0.1, 0.5, 1.0]),
     lights=[L(position=[0.0, 1.0, 0.2, 0.0])])
geo = dict(lights=[L(position=[0.2, 0.5, 1.0, 0.0])], vertex=(0.6, -0.4, -2.0), normal=(0.0, 0.3, 0.954),
           front=M(specular=[0.7, 0.7, 0.7, 1.0], shininess=30.0, diffuse=[0.1, 0.1, 0.1, 1.0]))
case("local viewer on", model=dict(local=True), **geo)
case("local viewer off (same geometry)", model=dict(local=False), **geo)
two = dict(lights=[L(position=[0.3, 0.4, -1.0, 0.0], specular=[0.5, 0.5, 0.5, 1.0])],
           front=M(diffuse=[0.9, 0.2, 0.1, 1.0], specular=[1, 1, 1, 1], shininess=5.0),
           back=M(ambient=[0.1, 0.2, 0.4, 1.0], diffuse=[0.2, 0.5, 0.9, 0.6], specular=[0.4, 0.8, 0.4, 1.0],
                  emission=[0.05, 0.0, 0.1, 1.0], shininess=12.0),
           normal=(0.1, -0.2, 0.97))
case("two-sided, back face: back material, reversed normal", model=dict(two_side=True), prim="back", **two)
case("two-sided off, back face: front material, normal as given", model=dict(two_side=False), prim="back", **two)
case("two-sided, front face", model=dict(two_side=True), prim="front",
     **dict(two, lights=[L(position=[0.3, 0.4, 1.0, 0.0], specular=[0.5, 0.5, 0.5, 1.0])]))
case("separate specular colour", model=dict(separate=True), lights=[L(position=[0.4, 0.2, 1.0, 0.0])],
     front=M(specular=[0.6, 0.5, 0.3, 1.0], shininess=10.0, diffuse=[0.5, 0.3, 0.2, 1.0]), normal=n1)
case("separate specular: primary clamped before the sum (negative emission)",
     model=dict(separate=True), lights=[L(position=[0.4, 0.2, 1.0, 0.0])], normal=n1,
     front=M(emission=[-0.6, -0.6, -0.6, 1.0], specular=[0.5, 0.6, 0.7, 1.0], shininess=4.0,
             diffuse=[0.3, 0.3, 0.3, 1.0]))
case("single colour: negative emission summed before the clamp",
     model=dict(separate=False), lights=[L(position=[0.4, 0.2, 1.0, 0.0])], normal=n1,
     front=M(emission=[-0.6, -0.6, -0.6, 1.0], specular=[0.5, 0.6, 0.7, 1.0], shininess=4.0,
             diffuse=[0.3, 0.3, 0.3, 1.0]))
# ---- colour material
cml = [L(position=[0.3, 0.5, 1.0, 0.0], ambient=[0.3, 0.3, 0.3, 1.0], specular=[0.7, 0.7, 0.7, 1.0])]
cmm = M(ambient=[0.1, 0.1, 0.1, 1.0], diffuse=[0.3, 0.3, 0.3, 1.0], specular=[0.2, 0.2, 0.2, 1.0],
        emission=[0.0, 0.05, 0.0, 1.0], shininess=6.0)
# every colour-material case uses its own colour: Mesa updates a tracked material only
# when the current colour CHANGES (a glColor repeating the current value, or glEnable(
# GL_COLOR_MATERIAL) alone, leaves a material reset by glMaterial as it is)
cols = iter([(0.9, 0.5, 0.2, 0.7), (0.8, 0.6, 0.1, 0.5), (0.3, 0.9, 0.6, 0.8), (0.7, 0.4, 0.9, 0.9),
             (0.5, 0.2, 0.1, 1.0), (0.6, 0.8, 0.3, 0.6), (0.95, 0.3, 0.45, 0.4), (0.4, 0.7, 0.2, 1.0),
             (0.85, 0.55, 0.75, 0.65), (0.2, 0.6, 0.95, 1.0)])
for mode in ("AMBIENT", "DIFFUSE", "AMBIENT_AND_DIFFUSE", "SPECULAR", "EMISSION"):
    case(f"colour material FRONT_AND_BACK {mode}", lights=cml, front=cmm, back=cmm, normal=n1,
         cm=("FRONT_AND_BACK", mode, next(cols)))
case("colour material FRONT DIFFUSE on a front face", lights=cml, front=cmm, back=cmm, normal=n1,
     cm=("FRONT", "DIFFUSE", next(cols)))
case("colour material BACK DIFFUSE leaves the front face alone", lights=cml, front=cmm, back=cmm,
     normal=n1, cm=("BACK", "DIFFUSE", next(cols)))
case("colour material BACK EMISSION on a back face (two-sided)", lights=cml, front=cmm, back=cmm,
     normal=(0.1, 0.2, -0.97), prim="back", model=dict(two_side=True), cm=("BACK", "EMISSION", next(cols)))
case("colour material FRONT_AND_BACK AMBIENT_AND_DIFFUSE on a back face", lights=cml, front=cmm,
     back=cmm, normal=(0.1, 0.2, -0.97), prim="back", model=dict(two_side=True),
     cm=("FRONT_AND_BACK", "AMBIENT_AND_DIFFUSE", next(cols)))
case("colour material FRONT SPECULAR on a back face: back material untouched", lights=cml, front=cmm,
     back=cmm, normal=(0.1, 0.2, -0.97), prim="back", model=dict(two_side=True),
     cm=("FRONT", "SPECULAR", next(cols)))
# ---- normals
nl = [L(position=[0.3, 0.4, 0.866, 0.0])]
dim = M(diffuse=[0.3, 0.25, 0.2, 1.0], ambient=[0.0, 0.0, 0.0, 1.0])
case("scale 0.5, no normalisation: normals twice as long", lights=nl, front=dim, mv=scale(0.5, 0.5, 0.5),
     normal=(0.3, 0.2, 0.93))
case("scale 0.5 + GL_NORMALIZE", lights=nl, front=dim, mv=scale(0.5, 0.5, 0.5), normal=(0.3, 0.2, 0.93),
     nmode="NORMALIZE")
case("scale 2 + GL_RESCALE_NORMAL", lights=nl, front=dim, mv=scale(2.0, 2.0, 2.0) @ rot(20, 1, 1, 0),
     normal=(0.3, 0.2, 0.93), nmode="RESCALE_NORMAL")
case("scale 2, no normalisation: normals half as long", lights=nl, front=dim, mv=scale(2.0, 2.0, 2.0),
     normal=(0.3, 0.2, 0.93))
case("non-uniform scale + GL_NORMALIZE", lights=nl, front=dim, mv=scale(1.8, 0.5, 1.0),
     normal=(0.5, 0.4, 0.77), nmode="NORMALIZE")
case("non-unit input normal + GL_NORMALIZE", lights=nl, front=dim, normal=(0.6, 0.4, 1.8), nmode="NORMALIZE")
case("non-unit input normal, unnormalised", lights=nl, front=dim, normal=(0.15, 0.1, 0.45))
case("GL_RESCALE_NORMAL with a non-unit input normal (rescale does not normalise)", lights=nl, front=dim,
     mv=scale(0.5, 0.5, 0.5), normal=(0.2, 0.1, 0.5), nmode="RESCALE_NORMAL")
# ---- fog
for mode, extra in (("LINEAR", dict(start=1.0, end=6.0)), ("EXP", dict(density=0.35)),
                    ("EXP2", dict(density=0.3))):
    for z in (-1.5, -3.2, -4.7):
        case(f"fog {mode} on a lit vertex, z_eye = {z}", lights=[L(position=[0.2, 0.3, 1.0, 0.0])],
             vertex=(0.0, 0.0, z), fog=dict(mode=mode, color=[0.5, 0.6, 0.7, 1.0], **extra))
case("fog LINEAR, unlit, before start (f = 1)", lighting=False, color=(0.9, 0.2, 0.3, 1.0),
     vertex=(0.0, 0.0, -0.5), fog=dict(mode="LINEAR", color=[0.1, 0.8, 0.1, 1.0], start=1.0, end=3.0))
case("fog LINEAR, unlit, beyond end (f = 0)", lighting=False, color=(0.9, 0.2, 0.3, 1.0),
     vertex=(0.0, 0.0, -3.5), fog=dict(mode="LINEAR", color=[0.1, 0.8, 0.1, 1.0], start=1.0, end=3.0))
case("fog EXP, unlit, fog alpha untouched", lighting=False, color=(0.2, 0.3, 0.9, 0.6),
     vertex=(0.0, 0.0, -2.0), fog=dict(mode="EXP", color=[0.9, 0.9, 0.2, 0.0], density=0.5))
case("fog EXP2 on a translated vertex (|z_eye|)", lights=[L(position=[0.0, 0.0, 1.0, 0.0])],
     mv=trans(0.3, -0.2, -2.5), vertex=(0.0, 0.0, 0.4), fog=dict(mode="EXP2", color=[0.3, 0.2, 0.1, 1.0],
                                                                   density=0.45))

SIZE = (len(CASES), 1)


def _enum(gl, name):
    return getattr(gl, "GL_" + name)


def draw(gl, glu, glut):
    gl.glPointSize(1.0)
    for i, c in enumerate(CASES):
        mv = np.asarray(c["mv"], float)
        lmv = np.asarray(c.get("light_mv", mv), float)
        p_eye = mv @ np.append(np.asarray(c["vertex"], float), 1.0)
        ex, ey = p_eye[0] / p_eye[3], p_eye[1] / p_eye[3]
        tri = c["prim"] != "point"
        cy = ey - 0.5 if tri else ey        # triangles: the probe vertex lands above the centre
        gl.glViewport(i, 0, 1, 1)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(ex - 1.0, ex + 1.0, cy - 1.0, cy + 1.0, -50.0, 50.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixd(np.ascontiguousarray(lmv.T))
        for k in range(8):
            gl.glDisable(gl.GL_LIGHT0 + k)
        for k, lt in enumerate(c["lights"]):
            Lk = gl.GL_LIGHT0 + k
            gl.glLightfv(Lk, gl.GL_AMBIENT, lt["ambient"])
            gl.glLightfv(Lk, gl.GL_DIFFUSE, lt["diffuse"])
            gl.glLightfv(Lk, gl.GL_SPECULAR, lt["specular"])
            gl.glLightfv(Lk, gl.GL_POSITION, lt["position"])
            gl.glLightfv(Lk, gl.GL_SPOT_DIRECTION, lt["spot_dir"])
            gl.glLightf(Lk, gl.GL_SPOT_CUTOFF, lt["cutoff"])
            gl.glLightf(Lk, gl.GL_SPOT_EXPONENT, lt["exponent"])
            gl.glLightf(Lk, gl.GL_CONSTANT_ATTENUATION, lt["att"][0])
            gl.glLightf(Lk, gl.GL_LINEAR_ATTENUATION, lt["att"][1])
            gl.glLightf(Lk, gl.GL_QUADRATIC_ATTENUATION, lt["att"][2])
            gl.glEnable(Lk)
        gl.glLoadMatrixd(np.ascontiguousarray(mv.T))
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        for face, key in ((gl.GL_FRONT, "front"), (gl.GL_BACK, "back")):
            m = c[key]
            gl.glMaterialfv(face, gl.GL_AMBIENT, m["ambient"])
            gl.glMaterialfv(face, gl.GL_DIFFUSE, m["diffuse"])
            gl.glMaterialfv(face, gl.GL_SPECULAR, m["specular"])
            gl.glMaterialfv(face, gl.GL_EMISSION, m["emission"])
            gl.glMaterialf(face, gl.GL_SHININESS, m["shininess"])
        md = c["model"]
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, md.get("ambient", [0.2, 0.2, 0.2, 1.0]))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(md.get("local", False)))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(md.get("two_side", False)))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                         gl.GL_SEPARATE_SPECULAR_COLOR if md.get("separate") else gl.GL_SINGLE_COLOR)
        if c.get("lighting", True):
            gl.glEnable(gl.GL_LIGHTING)
        else:
            gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_NORMALIZE)
        gl.glDisable(gl.GL_RESCALE_NORMAL)
        if c.get("nmode"):
            gl.glEnable(_enum(gl, c["nmode"]))
        fog = c.get("fog")
        if fog:
            gl.glEnable(gl.GL_FOG)
            gl.glFogi(gl.GL_FOG_MODE, _enum(gl, fog["mode"]))
            gl.glFogfv(gl.GL_FOG_COLOR, fog["color"])
            gl.glFogf(gl.GL_FOG_START, fog.get("start", 0.0))
            gl.glFogf(gl.GL_FOG_END, fog.get("end", 1.0))
            gl.glFogf(gl.GL_FOG_DENSITY, fog.get("density", 1.0))
        else:
            gl.glDisable(gl.GL_FOG)
        cm = c.get("cm")
        if cm:
            gl.glColorMaterial(_enum(gl, cm[0]), _enum(gl, cm[1]))
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        colour = cm[2] if cm else c.get("color", (1.0, 1.0, 1.0, 1.0))
        gl.glShadeModel(gl.GL_FLAT)
        gl.glNormal3f(*c["normal"])
        gl.glColor4f(*colour)
        if not tri:
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(*c["vertex"])
            gl.glEnd()
        else:
            # eye-space offsets of the two other vertices; object coordinates through mv^-1
            inv = np.linalg.inv(mv)
            pe = p_eye[:3] / p_eye[3]
            a = inv @ np.append(pe + (-0.9, -1.4, 0.0), 1.0)
            b = inv @ np.append(pe + (0.9, -1.4, 0.0), 1.0)
            first, second = (a, b) if c["prim"] == "front" else (b, a)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex4f(*first)
            gl.glVertex4f(*second)
            gl.glVertex3f(*c["vertex"])     # provoking vertex = the probe
            gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glDisable(gl.GL_FOG)
    gl.glDisable(gl.GL_LIGHTING)
