"""Scene: objects (mesh + material + transform), lights, fog and the light model.

The light-model settings are OpenGL's glLightModel state:

* ``ambient``: the scene's global ambient light (GL_LIGHT_MODEL_AMBIENT, default 0.2);
* ``two_sided``: back faces lit with the back material and the flipped normal
  (GL_LIGHT_MODEL_TWO_SIDE; off: every face uses the front material and its own normal,
  as in GL);
* ``local_viewer``: the specular term uses the true direction to the eye (True, the
  default here: highlights in the right place for a perspective camera) or (0, 0, 1) in
  eye space, the viewer at infinity (False: OpenGL's default, cheaper);
* ``separate_specular``: the specular colour is added after texturing
  (GL_SEPARATE_SPECULAR_COLOR), so a texture does not darken highlights.
"""
import os

import numpy as np

from .core.color import rgb
from .geometry.mesh import Mesh
from .geometry.shapes import Plane, Sphere
from .lighting.lights import Light
from .lighting.material import Material
from .shading.fog import Fog


class SceneObject:
    """One mesh placed in the scene: ``transform`` is world_from_object (4x4).

    ``analytic``: the exact shape (``shapes.Sphere`` or ``shapes.Plane``) the ray tracer
    intersects, or None; ``mesh`` is then its tessellation, which the rasterizer draws."""

    __slots__ = ("mesh", "material", "back_material", "transform", "name", "analytic")

    def __init__(self, mesh, material, back_material, transform, name, analytic=None):
        self.mesh = mesh
        self.material = material
        self.back_material = back_material
        self.transform = transform
        self.name = name
        self.analytic = analytic

    def __repr__(self):
        return f"SceneObject({self.name or self.mesh!r}, {self.material!r})"


class Scene:
    def __init__(self, ambient=(0.2, 0.2, 0.2), background=(0.0, 0.0, 0.0), two_sided=False,
                 local_viewer=True, separate_specular=False, fog=None):
        self.ambient = rgb(ambient, "ambient")
        self.background = rgb(background, "background", n=4) if np.size(background) == 4 else \
            np.append(rgb(background, "background"), 1.0)
        self.two_sided = bool(two_sided)
        self.local_viewer = bool(local_viewer)
        self.separate_specular = bool(separate_specular)
        if fog is not None and not isinstance(fog, Fog):
            raise TypeError(f"fog must be a speculum.Fog, got {type(fog).__name__}")
        self.fog = fog
        self.objects = []
        self.lights = []

    def add(self, item, material=None, transform=None, back_material=None, name=None):
        """Add a mesh (a :class:`Mesh`, a ``trimesh.Trimesh`` or a path to a mesh file), an
        exact ``shapes.Sphere`` or ``shapes.Plane`` (traced exactly, rasterized as its
        tessellation), a light or a :class:`Fog`.  Returns what was added (a
        :class:`SceneObject` for meshes and shapes).

        material: the front material (default: the mesh's own from its file, else
        ``Material()``); back_material: used for back faces with two-sided lighting
        (default: the front material); transform: world_from_object 4x4 (default identity).
        """
        if isinstance(item, Light):
            if material is not None or transform is not None:
                raise TypeError("a light takes no material or transform: give its position "
                                "and direction in world space (or space='camera')")
            self.lights.append(item)
            return item
        if isinstance(item, Fog):
            self.fog = item
            return item
        analytic = None
        if isinstance(item, (Sphere, Plane)):
            analytic, item = item, item.mesh()
        if isinstance(item, (str, os.PathLike)):
            item = Mesh.load(item)
        if not isinstance(item, Mesh):
            try:
                import trimesh
            except ImportError:  # pragma: no cover - trimesh is a dependency
                trimesh = None
            if trimesh is not None and isinstance(item, (trimesh.Trimesh, trimesh.Scene)):
                item = Mesh.from_trimesh(item)
            else:
                raise TypeError(f"cannot add a {type(item).__name__} to a scene: expected a Mesh, "
                                "a trimesh mesh, a file path, a light or a Fog")
        if material is None:
            material = item.material if item.material is not None else Material()
        if not isinstance(material, Material):
            raise TypeError(f"material must be a speculum.Material, got {type(material).__name__}")
        if back_material is not None and not isinstance(back_material, Material):
            raise TypeError("back_material must be a speculum.Material")
        m = np.eye(4) if transform is None else np.asarray(transform, dtype=np.float64)
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise ValueError("transform must be a finite 4x4 matrix")
        if abs(np.linalg.det(m[:3, :3])) < 1e-300:
            raise ValueError("transform is singular (zero scale): normals cannot be transformed")
        obj = SceneObject(item, material, back_material or material, m, name or item.name,
                          analytic)
        self.objects.append(obj)
        return obj

    def bounds(self):
        """World-space bounding sphere (centre (3,), radius) of all objects."""
        pts = []
        for o in self.objects:
            if o.mesh.n_vertices:
                b = o.mesh.bounds
                corners = np.array([[x, y, z] for x in b[:, 0] for y in b[:, 1] for z in b[:, 2]])
                pts.append(corners @ o.transform[:3, :3].T + o.transform[:3, 3])
        if not pts:
            return np.zeros(3), 0.0
        pts = np.concatenate(pts)
        lo, hi = pts.min(0), pts.max(0)
        c = (lo + hi) / 2
        return c, float(np.linalg.norm(pts - c, axis=1).max())

    def __repr__(self):
        return (f"Scene({len(self.objects)} objects, {len(self.lights)} lights"
                + (f", {self.fog!r}" if self.fog else "") + ")")
