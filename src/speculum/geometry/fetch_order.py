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
faster.

A large opaque mesh's faces are also drawn in a spatial order (``spatial_face_order``:
the Morton order of their centroids).  The passes after visibility read a face's data
(its set-up matrix, its vertices' colours or normals) per pixel, in screen order: in the
stored order of a scanned mesh, faces next to each other on screen are far apart in the
arrays (of the neighbouring pixels of the dragon at 1920x1080 that show different
faces, 37 % showed faces more than 4096 apart), and each such read is a cache miss.
Measured: the dragon's frame 30-45 % faster at 512x512 and 1920x1080.  The order is
stable, so faces with the same centroid (duplicates) keep their order and win depth
ties as before; face ids are the mesh's
(``Frame.face_id`` maps them back).  Only partly overlapping coplanar faces of one large
mesh, at a pixel where their depths are bit-equal, may show the other one of the two.
Transparent objects keep their order (they are sorted back to front in it).
"""
import numpy as np

from ..core.jit import kernel

MIN_VERTICES = 1 << 16   # below this the per-vertex arrays stay in cache: left as they are
MIN_FACES = 1 << 16      # below this the per-face arrays stay in cache: faces in their order
MORTON_BITS = 10         # per axis: 2^30 cells, about one face per cell for 1e9 faces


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


def _spread3(q):
    """The 10 low bits of q (uint64) moved to every third bit (bit k to bit 3 k)."""
    q = q & np.uint64(0x3FF)
    q = (q | (q << np.uint64(16))) & np.uint64(0x30000FF)
    q = (q | (q << np.uint64(8))) & np.uint64(0x300F00F)
    q = (q | (q << np.uint64(4))) & np.uint64(0x30C30C3)
    q = (q | (q << np.uint64(2))) & np.uint64(0x9249249)
    return q


def spatial_face_order(positions, faces):
    """(F,) int32: the faces in the Morton (Z-curve) order of their centroids on a grid of
    2^MORTON_BITS cells per axis over the mesh's bounding box, ties (same cell) in their
    stored order; or None for fewer than MIN_FACES faces.
    positions: (V, 3) float64; faces: (F, 3) int32."""
    if len(faces) < MIN_FACES:
        return None
    c = positions[faces[:, 0]] + positions[faces[:, 1]] + positions[faces[:, 2]]
    lo, hi = c.min(axis=0), c.max(axis=0)
    cells = (1 << MORTON_BITS) - 1
    q = ((c - lo) * (cells / np.maximum(hi - lo, 1e-300))).astype(np.uint64)
    np.minimum(q, cells, out=q)
    key = _spread3(q[:, 0]) | (_spread3(q[:, 1]) << np.uint64(1)) | (_spread3(q[:, 2]) << np.uint64(2))
    return np.argsort(key, kind="stable").astype(np.int32)
