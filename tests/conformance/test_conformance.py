"""Conformance of speculum.gl / speculum.glu with real OpenGL (Mesa llvmpipe through OSMesa).

Every GL program in ``programs/`` (``draw(gl, glu, glut)`` plus optional ``SIZE``) is
rendered twice in the same test: through Mesa (``tests/mesa.py``: a subprocess on OSMesa)
and through speculum (``speculum_backend.render``).  The two images must agree under the
project's policy (``mesa.compare``: 2/255 per channel, 1-px edge slack, <= 0.2 % bad
pixels); on failure the images and a diff go to ``tests/_failures/conformance_<name>.*``.

``test_formula_probe`` runs ``programs/formula_probes.py`` -- one pixel per case, each the
colour GL computes for ONE vertex -- and checks Mesa's and speculum's pixels against the GL
2.1 lighting and fog equations evaluated here in closed form, within 1/255 (RGBA).

A known difference is marked ``xfail(strict=True)`` with its diagnosis in XFAIL /
PROBE_XFAIL below: it XPASSes (and so fails the run) as soon as speculum is fixed, so the
mark must then be removed.  See README.md.
"""
import functools
import glob
import importlib.util
import math
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(HERE)
sys.path.insert(0, TESTS)
sys.path.insert(0, HERE)

import mesa  # noqa: E402
import speculum_backend  # noqa: E402

PROGRAM_DIR = os.path.join(HERE, "programs")
PROBES = "formula_probes"

# program name -> why speculum differs from Mesa there (strict xfail: XPASS once fixed)
XFAIL = {
}

# formula-probe case name -> reason (speculum differs from the closed form there)
PROBE_XFAIL = {}


def _program_names():
    return sorted(os.path.splitext(os.path.basename(p))[0]
                  for p in glob.glob(os.path.join(PROGRAM_DIR, "*.py")))


def load_program(name):
    path = os.path.join(PROGRAM_DIR, name + ".py")
    spec = importlib.util.spec_from_file_location("conformance_prog_" + name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    with open(path) as f:
        source = f.read()
    return mod, source


def _size(mod):
    return tuple(getattr(mod, "SIZE", None) or (128, 128))


def _params():
    out = []
    for name in _program_names():
        if name == PROBES:
            continue        # checked pixel by pixel against the closed form instead
        if name in XFAIL:
            out.append(pytest.param(name, id=name,
                                    marks=pytest.mark.xfail(strict=True, reason=XFAIL[name])))
        else:
            out.append(pytest.param(name, id=name))
    return out


def test_xfail_marks_name_existing_programs():
    names = set(_program_names())
    assert set(XFAIL) <= names, sorted(set(XFAIL) - names)


@pytest.mark.parametrize("name", _params())
def test_program(name):
    mesa.require_mesa()
    mod, source = load_program(name)
    w, h = _size(mod)
    ref = mesa.render(source, w, h)
    img = speculum_backend.render(mod.draw, w, h)
    assert img.shape == ref.shape == (h, w, 4)
    r = mesa.compare(ref, img)
    if not r["ok"]:
        folder = mesa.save_failure("conformance_" + name, ref, img, r["bad_mask"])
        ys, xs = np.nonzero(r["bad_mask"])
        where = ""
        if len(xs):
            k = len(xs) // 2
            x, y = int(xs[k]), int(ys[k])
            where = (f"; e.g. pixel (x={x}, row {y} from the top): Mesa {ref[y, x].tolist()} "
                     f"speculum {img[y, x].tolist()}")
        pytest.fail(f"{name}: {r['bad_fraction'] * 100:.3f} % bad pixels (policy <= 0.2 %), max "
                    f"|diff| {r['max_abs_diff']}, mean |diff| {r['mean_abs_diff']:.3f}{where}; "
                    f"images in {folder}/conformance_{name}.*.png")


# ----------------------------------------------------------------------------- formula probes
def _unit(v):
    v = np.asarray(v, float)
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def _apply_color_material(c, front, back):
    cm = c.get("cm")
    front, back = dict(front), dict(back)
    if not cm:
        return front, back
    face, mode, colour = cm
    pnames = {"AMBIENT": ("ambient",), "DIFFUSE": ("diffuse",),
              "AMBIENT_AND_DIFFUSE": ("ambient", "diffuse"), "SPECULAR": ("specular",),
              "EMISSION": ("emission",)}[mode]
    for m, f in ((front, "FRONT"), (back, "BACK")):
        if face in (f, "FRONT_AND_BACK"):
            for p in pnames:
                m[p] = list(colour)
    return front, back


def closed_form(c):
    """The RGBA colour (floats in [0, 1]) GL 2.1 computes for the case's probe vertex."""
    mv = np.asarray(c["mv"], float)
    lmv = np.asarray(c.get("light_mv", mv), float)
    p4 = mv @ np.append(np.asarray(c["vertex"], float), 1.0)
    p = p4[:3] / p4[3]
    if not c.get("lighting", True):
        col = np.clip(np.asarray(c.get("color", (1, 1, 1, 1)), float), 0.0, 1.0)
    else:
        inv3 = np.linalg.inv(mv[:3, :3])
        n = inv3.T @ np.asarray(c["normal"], float)
        if c.get("nmode") == "NORMALIZE":
            n = _unit(n)
        elif c.get("nmode") == "RESCALE_NORMAL":
            n = n / math.sqrt(inv3[2, 0] ** 2 + inv3[2, 1] ** 2 + inv3[2, 2] ** 2)
        md = c["model"]
        front, back = _apply_color_material(c, c["front"], c["back"])
        m = front
        if c["prim"] == "back" and md.get("two_side"):
            m, n = back, -n
        prim = (np.asarray(m["emission"][:3], float)
                + np.asarray(m["ambient"][:3], float) * np.asarray(md.get("ambient", [0.2] * 3)[:3], float))
        spec = np.zeros(3)
        for lt in c["lights"]:
            pos = lmv @ np.asarray(lt["position"], float)
            sd = _unit(lmv[:3, :3] @ np.asarray(lt["spot_dir"], float))
            if pos[3] != 0.0:
                vp = pos[:3] / pos[3] - p
                d = np.linalg.norm(vp)
                vp = vp / d
                kc, kl, kq = lt["att"]
                att = 1.0 / (kc + kl * d + kq * d * d)
            else:
                vp = _unit(pos[:3])
                att = 1.0
            if lt["cutoff"] != 180.0:
                cs = float(np.dot(-vp, sd))
                spot = max(cs, 0.0) ** lt["exponent"] if cs >= math.cos(math.radians(lt["cutoff"])) else 0.0
            else:
                spot = 1.0
            ndl = float(np.dot(n, vp))
            eye = _unit(-p) if md.get("local") else np.array([0.0, 0.0, 1.0])
            ndh = max(float(np.dot(n, _unit(vp + eye))), 0.0)
            amb = np.asarray(m["ambient"][:3], float) * np.asarray(lt["ambient"][:3], float)
            dif = max(ndl, 0.0) * np.asarray(m["diffuse"][:3], float) * np.asarray(lt["diffuse"][:3], float)
            spc = ((ndh ** m["shininess"]) if ndl > 0.0 else 0.0) * \
                np.asarray(m["specular"][:3], float) * np.asarray(lt["specular"][:3], float)
            prim = prim + att * spot * (amb + dif)
            spec = spec + att * spot * spc
        alpha = float(m["diffuse"][3])
        if md.get("separate"):
            rgb = np.clip(np.clip(prim, 0, 1) + np.clip(spec, 0, 1), 0, 1)
        else:
            rgb = np.clip(prim + spec, 0, 1)
        col = np.append(rgb, min(max(alpha, 0.0), 1.0))
    fog = c.get("fog")
    if fog:
        z = abs(p[2])
        if fog["mode"] == "LINEAR":
            f = (fog["end"] - z) / (fog["end"] - fog["start"])
        elif fog["mode"] == "EXP":
            f = math.exp(-fog["density"] * z)
        else:
            f = math.exp(-(fog["density"] * z) ** 2)
        f = min(max(f, 0.0), 1.0)
        col = col.copy()
        col[:3] = f * col[:3] + (1.0 - f) * np.asarray(fog["color"][:3], float)
    return col


@functools.lru_cache(maxsize=None)
def _probe_images():
    mod, source = load_program(PROBES)
    w, h = _size(mod)
    ref = mesa.render(source, w, h)[0].astype(int)
    try:
        img = speculum_backend.render(mod.draw, w, h)[0].astype(int)
    except Exception as exc:        # reported per case
        img = exc
    expected = np.array([np.floor(closed_form(c) * 255.0 + 0.5) for c in mod.CASES]).astype(int)
    return mod.CASES, ref, img, expected


def _probe_params():
    mod, _ = load_program(PROBES)
    out = []
    for i, c in enumerate(mod.CASES):
        pid = f"{i:02d}-" + "".join(ch if ch.isalnum() else "_" for ch in c["name"])[:60]
        marks = ()
        if c["name"] in PROBE_XFAIL:
            marks = (pytest.mark.xfail(strict=True, reason=PROBE_XFAIL[c["name"]]),)
        out.append(pytest.param(i, id=pid, marks=marks))
    return out


@pytest.mark.parametrize("index", _probe_params())
def test_formula_probe(index):
    mesa.require_mesa()
    cases, ref, img, expected = _probe_images()
    c, exp = cases[index], expected[index]
    d_mesa = int(np.abs(ref[index] - exp).max())
    assert d_mesa <= 1, (f"{c['name']}: Mesa {ref[index].tolist()} differs from the closed form "
                         f"{exp.tolist()} by {d_mesa}/255: the case or the formula is wrong")
    if isinstance(img, Exception):
        pytest.fail(f"speculum raised {type(img).__name__}: {img}")
    d = int(np.abs(img[index] - exp).max())
    assert d <= 1, (f"{c['name']}: speculum {img[index].tolist()}, closed form (= Mesa "
                    f"{ref[index].tolist()}) {exp.tolist()}: off by {d}/255")


def test_probe_xfail_marks_name_existing_cases():
    mod, _ = load_program(PROBES)
    names = {c["name"] for c in mod.CASES}
    assert len(names) == len(mod.CASES), "probe case names must be unique"
    assert set(PROBE_XFAIL) <= names, sorted(set(PROBE_XFAIL) - names)
