"""The workspace pool: frame memory is reused, never while something still refers to it."""
import gc

import numpy as np

import speculum as sp
from speculum.core import workspace as ws


def test_pool_never_hands_out_memory_in_use():
    a = ws.empty("test.a", (300, 100))
    b = ws.empty("test.a", (300, 100))
    assert not np.shares_memory(a, b)
    view = a[::-1, 3:]                    # a view keeps the buffer busy
    del a
    c = ws.empty("test.a", (300, 100))
    assert not np.shares_memory(c, view) and not np.shares_memory(c, b)


def test_pool_reuses_memory_once_free():
    a = ws.empty("test.b", (256, 256))
    address = a.ctypes.data
    assert address % 64 == 0
    del a
    assert ws.empty("test.b", (256, 256)).ctypes.data == address
    # a larger request takes a larger buffer; small arrays bypass the pool
    assert ws.empty("test.b", (512, 256)).shape == (512, 256)
    assert ws.zeros("test.b", 10).sum() == 0
    assert (ws.full("test.b", (300, 300), 7, np.int32) == 7).all()


def _scene(color):
    scene = sp.Scene(ambient=0.1)
    scene.add(sp.shapes.sphere(), sp.Material(diffuse=color, specular=0.5, shininess=20))
    scene.add(sp.PointLight(position=(2, 2, 3)))
    return scene


def test_a_kept_frame_is_not_overwritten_by_later_renders():
    cam = sp.Camera.look_at(eye=(0, 0, 4), fovy=40)
    first = sp.render(_scene((0.9, 0.2, 0.1)), cam, 96, 80, shading="gouraud")
    image = first.linear.copy()
    for color in ((0.1, 0.9, 0.2), (0.2, 0.1, 0.9)):
        other = sp.render(_scene(color), cam, 96, 80, shading="phong")
        assert not np.array_equal(other.linear, image)
    assert np.array_equal(first.linear, image)
    # its lazily computed buffers still come from its own arrays
    depth = first.depth
    assert np.isfinite(depth[40, 48]) and 2.9 < depth[40, 48] < 3.1
    assert np.isinf(depth[0, 0])


def test_repeated_renders_do_not_grow_the_pool():
    cam = sp.Camera.look_at(eye=(0, 0, 4), fovy=40)
    scene = _scene((0.5, 0.5, 0.5))
    sp.render(scene, cam, 200, 150)
    gc.collect()
    held = sp.memory_held()
    for _ in range(4):
        sp.render(scene, cam, 200, 150)
    assert sp.memory_held() == held
    sp.release_memory()
    assert sp.memory_held() == 0


def test_shared_zeros_stay_zero_through_renders():
    """Meshes without texture coordinates or colours read them from shared zeros: no
    stage may write there."""
    import speculum as sp
    from speculum.core import workspace as ws
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(1.0, 12, 16), sp.Material(diffuse=(0.8, 0.4, 0.2)))
    scene.add(sp.PointLight(position=(1, 2, 3)))
    cam = sp.Camera.look_at(eye=(0, 0, 4))
    for shading in ("flat", "gouraud", "phong"):
        sp.render(scene, cam, 48, 40, shading=shading)
    sp.render(scene, cam, 32, 32, method="raytrace")
    z = ws.shared_zeros(4096, np.uint8)
    assert not ws._zeros.any() and not z.any()


def test_remembered_per_frame_inputs_follow_changes():
    """A frame reuses what it computed for the same inputs before (the vectorised pass's
    light tables, an object's normal matrix, the shared-zeros views): a change of a light,
    a material or a transform between frames must show, as in a fresh process, where
    nothing is remembered."""
    import importlib
    render_module = importlib.import_module("speculum.render")
    from speculum.shading import vectorized

    def fresh(scene, **kw):
        vectorized._TABLES.clear()
        render_module._NORMAL_TRANSFORMS.clear()
        ws._zero_views.clear()
        return sp.render(scene, cam, 64, 48, **kw).rgba

    cam = sp.Camera.look_at(eye=(0, 0, 4), fovy=40)
    scene = sp.Scene(ambient=0.1)
    mat = sp.Material(diffuse=(0.7, 0.5, 0.3), specular=0.6, shininess=20)
    obj = scene.add(sp.shapes.torus(0.8, 0.3, 24, 12), mat, transform=sp.rotate(30, (1, 0, 0)))
    light = scene.add(sp.PointLight(position=(2, 2, 3), attenuation=(1, 0.1, 0.0)))
    for shading in ("gouraud", "phong"):
        before = sp.render(scene, cam, 64, 48, shading=shading).rgba
        light.diffuse = np.array([0.2, 0.9, 0.4])
        changed_light = sp.render(scene, cam, 64, 48, shading=shading).rgba
        assert not np.array_equal(before, changed_light)
        assert np.array_equal(changed_light, fresh(scene, shading=shading))
        mat.shininess = 64
        changed_material = sp.render(scene, cam, 64, 48, shading=shading).rgba
        assert not np.array_equal(changed_light, changed_material)
        assert np.array_equal(changed_material, fresh(scene, shading=shading))
        # a mirroring transform: the normals turn with it and the winding flips
        obj.transform = sp.scale(-1, 1, 1) @ sp.rotate(30, (1, 0, 0))
        mirrored = sp.render(scene, cam, 64, 48, shading=shading).rgba
        assert np.array_equal(mirrored, fresh(scene, shading=shading))
        obj.transform = sp.rotate(30, (1, 0, 0))
        light.diffuse = np.array([1.0, 1.0, 1.0])
        mat.shininess = 20
        assert np.array_equal(sp.render(scene, cam, 64, 48, shading=shading).rgba, before)
    # the same zeros view is handed out again, of the shape asked for
    a = ws.shared_zeros((10, 3))
    assert ws.shared_zeros((10, 3)) is a and a.shape == (10, 3) and not a.any()
    assert ws.shared_zeros(7, np.int32).dtype == np.int32
