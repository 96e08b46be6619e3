"""speculum: the classic illumination and shading pipeline, headless on the CPU.

    import speculum as sp
    scene = sp.Scene()
    scene.add(sp.shapes.sphere(), sp.Material(diffuse=(0.8, 0.2, 0.2), specular=1, shininess=50))
    scene.add(sp.DirectionalLight(direction=(-1, -1, -1)))
    frame = sp.render(scene, sp.Camera.look_at(eye=(0, 0, 5)), 640, 480, shading="phong")
    frame.save("out.png")
"""
from .camera import Camera
from .core.workspace import held_bytes as memory_held, release as release_memory
from .core.transforms import look_at, ortho, perspective, rotate, scale, translate
from .geometry import shapes
from .geometry.mesh import Mesh
from .lighting.lights import DirectionalLight, DiscLight, PointLight, RectLight, SpotLight
from .lighting.material import Material
from .render import Frame, render
from .scene import Scene
from .shading.fog import Fog
from .texture import Texture

__version__ = "0.1.0"

__all__ = [
    "Camera", "DirectionalLight", "DiscLight", "Fog", "Frame", "Material", "Mesh", "PointLight",
    "RectLight", "Scene", "SpotLight", "Texture", "look_at", "memory_held", "ortho", "perspective",
    "release_memory", "render", "rotate", "scale", "shapes", "translate",
]
