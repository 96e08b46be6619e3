"""Differential tests: the scene API against real OpenGL (Mesa llvmpipe) on the same scene.

Each scene is rendered by speculum and, in the same test run, by a GL 1.x program that
draws the very same triangles (vertex arrays), lights, materials, light model, fog and
culling through PyOpenGL + OSMesa.  OpenGL's fixed function is per-vertex lighting with
Blinn's specular, so the speculum side uses shading="gouraud" (glShadeModel(GL_SMOOTH))
or shading="flat", flat="provoking" (GL_FLAT), specular="blinn".  The images must agree
under the conformance policy of ``tests/mesa.py`` (2/255, 1-px edge slack, <= 0.2 %).
"""

import numpy as np
import pytest

import speculum as sp
from speculum.lighting.lights import DirectionalLight, SpotLight

import mesa

GL_PROGRAM = '''
import numpy as np

def draw(gl, glu):
    D = DATA
    gl.glClearColor(*[float(c) for c in D["background"]])
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(np.ascontiguousarray(D["P"].T))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixd(np.ascontiguousarray(D["V"].T))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [*D["ambient"].tolist(), 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(D["local_viewer"]))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(D["two_sided"]))
    if int(D["separate_specular"]):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    for i in range(len(D["l_pos"])):
        L = gl.GL_LIGHT0 + i
        gl.glLightfv(L, gl.GL_POSITION, D["l_pos"][i].tolist())
        gl.glLightfv(L, gl.GL_SPOT_DIRECTION, D["l_dir"][i].tolist())
        gl.glLightf(L, gl.GL_SPOT_CUTOFF, float(D["l_cut"][i]))
        gl.glLightf(L, gl.GL_SPOT_EXPONENT, float(D["l_exp"][i]))
        for pname, key in ((gl.GL_AMBIENT, "l_amb"), (gl.GL_DIFFUSE, "l_dif"), (gl.GL_SPECULAR, "l_spe")):
            gl.glLightfv(L, pname, [*D[key][i].tolist(), 1.0])
        kc, kl, kq = D["l_att"][i].tolist()
        gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, kc)
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, kl)
        gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, kq)
        gl.glEnable(L)
    if int(D["lighting"]):
        gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glShadeModel(gl.GL_FLAT if int(D["flat"]) else gl.GL_SMOOTH)
    if int(D["cull"]):
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_BACK)
    fog = int(D["fog_mode"])
    if fog:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, [0, gl.GL_LINEAR, gl.GL_EXP, gl.GL_EXP2][fog])
        gl.glFogfv(gl.GL_FOG_COLOR, [*D["fog_color"].tolist(), 1.0])
        gl.glFogf(gl.GL_FOG_START, float(D["fog_start"]))
        gl.glFogf(gl.GL_FOG_END, float(D["fog_end"]))
        gl.glFogf(gl.GL_FOG_DENSITY, float(D["fog_density"]))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    for k in range(int(D["n_objects"])):
        gl.glPushMatrix()
        gl.glMultMatrixd(np.ascontiguousarray(D[f"T{k}"].T))
        for face, key in ((gl.GL_FRONT, f"front{k}"), (gl.GL_BACK, f"back{k}")):
            m = D[key]
            gl.glMaterialfv(face, gl.GL_EMISSION, [*m[0:3].tolist(), 1.0])
            gl.glMaterialfv(face, gl.GL_AMBIENT, [*m[3:6].tolist(), 1.0])
            gl.glMaterialfv(face, gl.GL_DIFFUSE, [*m[6:9].tolist(), float(m[9])])
            gl.glMaterialfv(face, gl.GL_SPECULAR, [*m[10:13].tolist(), 1.0])
            gl.glMaterialf(face, gl.GL_SHININESS, float(m[13]))
        if not int(D["lighting"]):
            gl.glColor4f(*D[f"front{k}"][6:10].tolist())
        pos = np.ascontiguousarray(D[f"pos{k}"], dtype=np.float64)
        nrm = np.ascontiguousarray(D[f"nrm{k}"], dtype=np.float64)
        idx = np.ascontiguousarray(D[f"idx{k}"], dtype=np.uint32)
        gl.glVertexPointer(3, gl.GL_DOUBLE, 0, pos)
        gl.glNormalPointer(gl.GL_DOUBLE, 0, nrm)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        gl.glPopMatrix()
'''


def scene_data(scene, cam, width, height, flat=False, cull=False, lighting=True):
    """The arrays the GL program needs to draw ``scene`` as speculum does."""
    c, r = scene.bounds()
    near, far = cam.clip_range(c, r)
    D = dict(P=cam.projection(width, height, near, far), V=cam.eye_from_world,
             background=scene.background, ambient=scene.ambient,
             local_viewer=int(scene.local_viewer), two_sided=int(scene.two_sided),
             separate_specular=int(scene.separate_specular), flat=int(flat), cull=int(cull),
             lighting=int(lighting), n_objects=len(scene.objects))
    cols = {k: [] for k in ("l_pos", "l_dir", "l_cut", "l_exp", "l_amb", "l_dif", "l_spe", "l_att")}
    for lt in scene.lights:
        assert lt.space == "world"
        if isinstance(lt, DirectionalLight):
            cols["l_pos"].append([*(-lt.direction), 0.0])
            cols["l_att"].append([1.0, 0.0, 0.0])
        else:
            cols["l_pos"].append([*lt.position, 1.0])
            cols["l_att"].append(lt.attenuation)
        if isinstance(lt, SpotLight):
            cols["l_dir"].append(lt.direction)
            cols["l_cut"].append(lt.cutoff)
            cols["l_exp"].append(lt.exponent)
        else:
            cols["l_dir"].append([0.0, 0.0, -1.0])
            cols["l_cut"].append(180.0)
            cols["l_exp"].append(0.0)
        cols["l_amb"].append(lt.ambient)
        cols["l_dif"].append(lt.diffuse)
        cols["l_spe"].append(lt.specular)
    for k, v in cols.items():
        a = np.asarray(v, dtype=np.float64)
        D[k] = a if v else np.zeros((0, 4))
    fog = scene.fog
    D.update(fog_mode=0 if fog is None else {"linear": 1, "exp": 2, "exp2": 3}[fog.mode],
             fog_color=np.zeros(3) if fog is None else fog.color,
             fog_start=0.0 if fog is None else fog.start, fog_end=1.0 if fog is None else fog.end,
             fog_density=1.0 if fog is None else fog.density)
    for k, o in enumerate(scene.objects):
        D[f"T{k}"] = o.transform
        D[f"front{k}"] = o.material.packed()
        D[f"back{k}"] = o.back_material.packed()
        D[f"pos{k}"] = o.mesh.positions
        D[f"nrm{k}"] = o.mesh.normals
        D[f"idx{k}"] = o.mesh.faces.astype(np.uint32)
    return D


def check(name, scene, cam, width=160, height=120, flat=False, cull=False, lighting=True):
    ref = mesa.render(GL_PROGRAM, width, height, scene_data(scene, cam, width, height, flat, cull, lighting))
    frame = sp.render(scene, cam, width, height, shading="flat" if flat else "gouraud",
                      specular="blinn", flat="provoking", backface_culling=cull, lighting=lighting)
    verdict = mesa.compare(ref, frame.rgba)
    if not verdict["ok"]:
        folder = mesa.save_failure(name, ref, frame.rgba, verdict["bad_mask"])
        pytest.fail(f"{name}: {verdict['bad_fraction']:.4%} bad pixels (max diff "
                    f"{verdict['max_abs_diff']}, mean {verdict['mean_abs_diff']:.3f}); images in {folder}")
    # the comparison must be about something: the scene covers a fair part of the image
    assert (frame.face_id >= 0).mean() > 0.05


def red_plastic(**kw):
    d = dict(ambient=(0.3, 0.05, 0.05), diffuse=(0.8, 0.15, 0.1), specular=(0.9, 0.9, 0.9), shininess=40)
    d.update(kw)
    return sp.Material(**d)


@pytest.fixture(autouse=True)
def _need_mesa():
    mesa.require_mesa()


@pytest.mark.parametrize("local_viewer", [False, True])
def test_sphere_directional_light(local_viewer):
    scene = sp.Scene(local_viewer=local_viewer)
    scene.add(sp.shapes.sphere(1.0, 20, 24), red_plastic())
    scene.add(sp.DirectionalLight((-1, -1, -1)))
    check(f"sphere_dir_local{int(local_viewer)}", scene, sp.Camera.look_at((0, 0.5, 4), fovy=40, near=1, far=10))


def test_point_and_spot_lights_with_attenuation():
    scene = sp.Scene(ambient=(0.1, 0.1, 0.1), local_viewer=True)
    scene.add(sp.shapes.plane(4, 4, 40), sp.Material(diffuse=(0.9, 0.9, 0.9), specular=(0.4, 0.4, 0.4), shininess=20))
    scene.add(sp.shapes.sphere(0.5, 16, 16), red_plastic(), transform=sp.translate(0.3, 0.5, 0.2))
    scene.add(sp.PointLight((1.5, 1.2, 1.0), attenuation=(1, 0.3, 0.1), color=(0.9, 0.8, 0.6), ambient=0.1))
    scene.add(sp.SpotLight((-1.0, 2.0, 0.5), (0.4, -1, -0.2), cutoff=35.5, exponent=6,
                           color=(0.3, 0.5, 1.0), ambient=(0.05, 0.05, 0.1)))
    scene.add(sp.DirectionalLight((0.3, -1, 0.5), intensity=0.25))
    check("point_spot", scene, sp.Camera.look_at((0, 3, 4), (0, 0, 0), fovy=45, near=1, far=12))


def test_flat_shading_takes_the_provoking_vertex():
    scene = sp.Scene(local_viewer=False)
    scene.add(sp.shapes.sphere(1.0, 10, 12), red_plastic())
    scene.add(sp.DirectionalLight((-0.5, -1, -1)))
    check("flat_provoking", scene, sp.Camera.look_at((0, 0, 4), fovy=40, near=1, far=10), flat=True)


def test_two_sided_lighting_of_an_open_cylinder():
    scene = sp.Scene(two_sided=True, local_viewer=True)
    cyl = sp.shapes.cylinder(0.8, 2.0, 32, 4, caps=False)
    scene.add(cyl, red_plastic(), back_material=sp.Material(diffuse=(0.2, 0.7, 0.3), ambient=(0.1, 0.3, 0.1),
                                                            specular=(0.5, 0.5, 0.5), shininess=10),
              transform=sp.rotate(35, (1, 0, 0)))
    scene.add(sp.PointLight((0.5, 2.5, 2.0)))
    check("two_sided", scene, sp.Camera.look_at((0, 2.2, 3.0), fovy=45, near=0.5, far=10))


@pytest.mark.parametrize("mode", ["linear", "exp", "exp2"])
def test_fog_modes(mode):
    scene = sp.Scene(background=(0.6, 0.6, 0.65), local_viewer=False,
                     fog=sp.Fog(mode, color=(0.6, 0.6, 0.65), start=2, end=12,
                                density=0.15 if mode == "exp" else 0.12))
    for k in range(5):
        scene.add(sp.shapes.sphere(0.7, 14, 18), red_plastic(), transform=sp.translate(-2 + 1.4 * k, -0.4, -4 - 2 * k))
    scene.add(sp.DirectionalLight((-0.5, -0.8, -1.0)))
    check(f"fog_{mode}", scene, sp.Camera.look_at((0, 0, 0), (0, -0.1, -1), fovy=30, near=1, far=30),
          width=192, height=96)


def test_backface_culling_and_transformed_teapot():
    scene = sp.Scene(local_viewer=True)
    scene.add(sp.shapes.teapot(1.0, 6), red_plastic(diffuse=(0.2, 0.4, 0.8)),
              transform=sp.rotate(30, (0, 1, 0)) @ sp.scale(1.0, 1.3, 1.0))
    scene.add(sp.SpotLight((2, 3, 3), (-2, -3, -3), cutoff=30, exponent=2))
    scene.add(sp.DirectionalLight((1, -0.5, -0.5), intensity=0.4))
    check("teapot_cull", scene, sp.Camera.look_at((0, 1.5, 4.5), fovy=40, near=1, far=10), cull=True)


def test_unlit_and_separate_specular():
    scene = sp.Scene(separate_specular=True, local_viewer=True)
    scene.add(sp.shapes.torus(1.0, 0.35, 32, 16), red_plastic(specular=(1, 1, 1), shininess=12),
              transform=sp.rotate(60, (1, 0, 0)))
    scene.add(sp.DirectionalLight((-1, -1, -1)))
    cam = sp.Camera.look_at((0, 0, 4), fovy=45, near=1, far=10)
    check("separate_specular", scene, cam)
    check("unlit", scene, cam, lighting=False)
