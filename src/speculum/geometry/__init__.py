"""Geometry: meshes, vertex normals, procedural shapes, file I/O through trimesh."""
from .mesh import Mesh, concatenate, vertex_normals  # noqa: F401
