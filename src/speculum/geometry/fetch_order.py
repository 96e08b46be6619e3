"""Vertex fetch order: the vertices of a mesh renumbered in the order its faces first use
them.

Every per-face pass of a draw (setup, binning, shading) reads the per-vertex arrays
through the face indices.  A mesh whose vertex numbering is unrelated to its face order
makes each of those reads a cache miss: a Loop-subdivided mesh numbers the new edge
vertices after all the old ones, so consecutive faces of the benchmark's 1.6M-triangle
dragon refer to vertices ~200,000 rows apart (median).  Renumbering by first use (the
"vertex fetch" optimisation of mesh optimisers) puts the vertices of neighbouring faces
next to each other.  The mesh keeps its vertex arrays in that order too (made once, a
second copy of them: gathering them per frame cost as much as it saved), so the vertex
stage reads them in
sequence and every later pass reads nearby rows.  Measured: the dragon's frame 10 %
faster.  Faces keep their order and their numbers, so images, face ids and
depth ties are unchanged.
"""
import numpy as np

from ..core.jit import kernel

MIN_VERTICES = 1 << 16   # below this the per-vertex arrays stay in cache: left as they are


@kernel
def _first_use(faces, n_vertices, order, new_index):
    """order (V,) int32 out: new vertex k is old vertex order[k]; new_index (V,) int32
    out: its inverse.  Vertices no face uses go last, in their old order."""
    new_index[:] = -1
    n = 0
    for f in range(faces.shape[0]):
        for k in range(3):
            v = faces[f, k]
            if new_index[v] < 0:
                new_index[v] = n
                order[n] = v
                n += 1
    for v in range(n_vertices):
        if new_index[v] < 0:
            new_index[v] = n
            order[n] = v
            n += 1


def first_use_order(faces, n_vertices):
    """(order (V,) int32: new vertex k is old vertex order[k], faces (F, 3) int32
    renumbered) for faces (F, 3) int32 with indices in [0, n_vertices)."""
    order = np.empty(n_vertices, np.int32)
    new_index = np.empty(n_vertices, np.int32)
    _first_use(faces, n_vertices, order, new_index)
    return order, np.ascontiguousarray(new_index[faces])


def fetch_order(faces, n_vertices):
    """What a draw of the mesh uses: (None, faces) for a mesh small enough that its
    vertex order does not matter, else ``first_use_order``."""
    if n_vertices < MIN_VERTICES:
        return None, faces
    return first_use_order(faces, n_vertices)
