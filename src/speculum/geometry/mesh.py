"""Mesh: an indexed triangle mesh with optional per-vertex normals, UVs and colours.

Arrays (validated on construction, bad input raises ``ValueError`` naming the problem):

    positions: (V, 3) float64      object-space vertex positions, finite
    faces:     (F, 3) int32        counter-clockwise vertex indices in [0, V)
                                   (quads (F, 4) are split into two triangles)
    normals:   (V, 3) float64      unit vertex normals, or None (computed on demand)
    uvs:       (V, 2) float64      texture coordinates (u right, v up: OBJ/GL), or None
    colors:    (V, 4) float64      per-vertex RGBA in [0, 1], or None; a uint8 array is
                                   read as bytes (/255), any other dtype as [0, 1] floats

The arrays are checked copies, shown read-only: assigning a new array (``mesh.uvs =
mesh.uvs * 6``) checks it in turn, an edit in place raises, so a draw can keep what it
derives from them.

Vertex normals, when the mesh has none, are the *area-weighted* average of the normals
of the faces around a vertex (the sum of the faces' un-normalised cross products, so a
big face counts more than a sliver); ``weighting="angle"`` (Thürmer & Wüthrich: each
face weighted by its angle at the vertex) and ``"uniform"`` (the lecture's plain mean)
are the alternatives.  Normals are never smoothed across vertices the caller gave as
separate: a file's split vertices (hard edges) stay split.  ``faceted()`` returns the
mesh with every face given its own three vertices and its face normal.
"""
import os

import numpy as np

from ..core.jit import parallel_kernel, prange
from .fetch_order import fetch_order, spatial_face_order

_WEIGHTINGS = ("area", "angle", "uniform")


def _read_only(a):
    """A read-only view of a (None stays None)."""
    if a is None:
        return None
    v = a.view()
    v.flags.writeable = False
    return v


def _as_float_array(a, name, cols):
    try:
        arr = np.asarray(a)
    except Exception as exc:  # ragged lists etc.
        raise ValueError(f"{name}: cannot be read as an array ({exc})") from None
    if arr.dtype == object or not (np.issubdtype(arr.dtype, np.number) or arr.dtype == bool):
        raise ValueError(f"{name} must be numeric, got dtype {arr.dtype}")
    if np.iscomplexobj(arr):
        raise ValueError(f"{name} must be real, got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] not in cols:
        want = " or ".join(f"(N, {c})" for c in cols)
        raise ValueError(f"{name} must have shape {want}, got {arr.shape}")
    return arr


def _check_finite(arr, name):
    bad = ~np.isfinite(arr)
    if bad.any():
        rows = np.unique(np.nonzero(bad)[0])
        raise ValueError(f"{name} contains NaN or inf in {rows.size} row(s), first at index "
                         f"{int(rows[0])}: {arr[rows[0]].tolist()}")


def triangle_normals(positions, faces):
    """Un-normalised face normals (cross products, length = 2 * area): (F, 3)."""
    p0, p1, p2 = positions[faces[:, 0]], positions[faces[:, 1]], positions[faces[:, 2]]
    return np.cross(p1 - p0, p2 - p0)


def _normalize_rows(v, fallback=None):
    n = np.linalg.norm(v, axis=1, keepdims=True)
    ok = n[:, 0] > 1e-300
    out = np.zeros_like(v)
    out[ok] = v[ok] / n[ok]
    if fallback is not None:
        out[~ok] = fallback[~ok] if np.ndim(fallback) == 2 else fallback
    return out, ok


def vertex_normals(positions, faces, weighting="area"):
    """Average of the face normals around each vertex: (V, 3) unit vectors.

    A vertex that touches only degenerate faces (or none) gets (0, 0, 0); the shading
    stage treats a zero normal as "no diffuse, no specular" (only ambient and emission),
    as OpenGL does.
    """
    if weighting not in _WEIGHTINGS:
        raise ValueError(f"weighting must be one of {_WEIGHTINGS}, got {weighting!r}")
    positions = np.asarray(positions, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    fn = triangle_normals(positions, faces)
    acc = np.zeros_like(positions)
    if weighting == "area":
        for k in range(3):
            np.add.at(acc, faces[:, k], fn)
    else:
        unit, _ = _normalize_rows(fn)
        for k in range(3):
            if weighting == "uniform":
                w = np.ones(len(faces))
            else:  # interior angle of the face at corner k
                a = positions[faces[:, (k + 1) % 3]] - positions[faces[:, k]]
                b = positions[faces[:, (k + 2) % 3]] - positions[faces[:, k]]
                na, nb = np.linalg.norm(a, axis=1), np.linalg.norm(b, axis=1)
                with np.errstate(invalid="ignore", divide="ignore"):
                    c = np.einsum("ij,ij->i", a, b) / (na * nb)
                w = np.arccos(np.clip(np.nan_to_num(c, nan=1.0), -1.0, 1.0))
            np.add.at(acc, faces[:, k], unit * w[:, None])
    out, _ = _normalize_rows(acc)
    return out


@parallel_kernel
def _min_max(p, lo, hi):
    """Per-column minimum and maximum of p (V, 3), V >= 1, in one parallel pass (chunks
    reduced in a fixed order: the same result for any thread count)."""
    n_chunks = 64
    V = p.shape[0]
    size = (V + n_chunks - 1) // n_chunks
    part = np.empty((n_chunks, 2, 3))
    for c in prange(n_chunks):
        for k in range(3):
            part[c, 0, k] = np.inf
            part[c, 1, k] = -np.inf
        for v in range(c * size, min(V, (c + 1) * size)):
            for k in range(3):
                part[c, 0, k] = min(part[c, 0, k], p[v, k])
                part[c, 1, k] = max(part[c, 1, k], p[v, k])
    for k in range(3):
        lo[k], hi[k] = part[0, 0, k], part[0, 1, k]
        for c in range(1, n_chunks):
            lo[k] = min(lo[k], part[c, 0, k])
            hi[k] = max(hi[k], part[c, 1, k])


class Mesh:
    """An indexed triangle mesh.  See the module docstring for the arrays.

    ``material`` (optional) is the :class:`speculum.Material` a file gave the mesh (OBJ's
    MTL); :meth:`speculum.Scene.add` uses it when no material is passed.
    """

    def __init__(self, positions, faces, normals=None, uvs=None, colors=None, material=None,
                 name=None):
        self._positions = self._checked_positions(positions)
        self._faces = self._checked_faces(faces, len(self._positions))
        self._normals = self._checked_normals(normals)
        self._uvs = self._checked_uvs(uvs)
        self._colors = self._checked_colors(colors)
        self._normals_computed = False
        self._draw = None
        self.material = material
        self.name = name

    # ------------------------------------------------------------------ checks
    @staticmethod
    def _checked_positions(positions):
        pos = _as_float_array(positions, "positions", (3,)).astype(np.float64)
        _check_finite(pos, "positions")
        return pos

    @staticmethod
    def _checked_faces(faces, V):
        try:
            f = np.asarray(faces)
        except Exception as exc:
            raise ValueError(f"faces: cannot be read as an array ({exc})") from None
        if f.size == 0:
            f = f.reshape(0, 3)
        if f.dtype == bool or not np.issubdtype(f.dtype, np.integer):
            raise ValueError(f"faces must be an integer array, got dtype {f.dtype}")
        if f.ndim != 2 or f.shape[1] not in (3, 4):
            raise ValueError(f"faces must have shape (F, 3) or (F, 4), got {f.shape}")
        if f.size:
            lo, hi = int(f.min()), int(f.max())
            if lo < 0 or hi >= V:
                bad = np.nonzero((f < 0) | (f >= V))[0]
                raise ValueError(
                    f"faces index out of range: {bad.size} face(s) refer to vertices outside "
                    f"[0, {V}) (first: face {int(bad[0])} = {f[bad[0]].tolist()})")
        if f.shape[1] == 4:  # quads a-b-c-d -> a-b-c, a-c-d
            f = np.concatenate([f[:, [0, 1, 2]], f[:, [0, 2, 3]]])
        return np.array(f, dtype=np.int32, order="C", copy=True)

    def _checked_normals(self, normals):
        if normals is None:
            return None
        V = len(self._positions)
        n = _as_float_array(normals, "normals", (3,)).astype(np.float64)
        if len(n) != V:
            raise ValueError(f"normals must have one row per vertex ({V}), got {len(n)}")
        _check_finite(n, "normals")
        # Zero-length normals cannot be normalised: replace them by the computed
        # (area-weighted) vertex normal so that the vertex is still lit.
        n, ok = _normalize_rows(n)
        if not ok.all():
            n[~ok] = vertex_normals(self._positions, self._faces)[~ok]
        return n

    def _checked_uvs(self, uvs):
        if uvs is None:
            return None
        V = len(self._positions)
        uv = _as_float_array(uvs, "uvs", (2,)).astype(np.float64)
        if len(uv) != V:
            raise ValueError(f"uvs must have one row per vertex ({V}), got {len(uv)}")
        _check_finite(uv, "uvs")
        return uv

    def _checked_colors(self, colors):
        if colors is None:
            return None
        V = len(self._positions)
        c = _as_float_array(colors, "colors", (3, 4))
        if len(c) != V:
            raise ValueError(f"colors must have one row per vertex ({V}), got {len(c)}")
        c = c.astype(np.float64) / 255.0 if c.dtype == np.uint8 else c.astype(np.float64)
        _check_finite(c, "colors")
        if c.shape[1] == 3:
            c = np.concatenate([c, np.ones((V, 1))], axis=1)
        return c

    # ------------------------------------------------------------------ the arrays
    # Each is a checked private copy, shown read-only; assigning a new array checks and
    # copies it in turn.  So what a draw derives from them (``draw_arrays``) stays valid:
    # it is made again after an assignment, and an edit in place raises.
    @property
    def positions(self):
        """(V, 3) float64 object-space positions (read-only; assign a new array to change
        them, of the same length)."""
        return _read_only(self._positions)

    @positions.setter
    def positions(self, value):
        pos = self._checked_positions(value)
        if len(pos) != len(self._positions):
            raise ValueError(f"positions: the mesh has {len(self._positions)} vertices, got "
                             f"{len(pos)} (a mesh with other vertices is a new Mesh)")
        self._positions = pos
        self._new_geometry()

    @property
    def faces(self):
        """(F, 3) int32 vertex indices (read-only; assign a new array to change them)."""
        return _read_only(self._faces)

    @faces.setter
    def faces(self, value):
        self._faces = self._checked_faces(value, len(self._positions))
        self._new_geometry()

    @property
    def normals(self):
        """(V, 3) unit vertex normals: the given ones, or area-weighted averages
        (read-only; assign new ones, or None to have them computed)."""
        if self._normals is None:
            self._normals = vertex_normals(self._positions, self._faces)
            self._normals_computed = True
        return _read_only(self._normals)

    @normals.setter
    def normals(self, value):
        self._normals = self._checked_normals(value)
        self._normals_computed = False
        self._draw = None

    def _new_geometry(self):
        # computed normals follow the new positions or faces; given ones stay
        if self._normals_computed:
            self._normals = None
            self._normals_computed = False
        self._draw = None

    @property
    def uvs(self):
        """(V, 2) float64 texture coordinates or None (read-only; assign to change)."""
        return _read_only(self._uvs)

    @uvs.setter
    def uvs(self, value):
        self._uvs = self._checked_uvs(value)
        self._draw = None

    @property
    def colors(self):
        """(V, 4) float64 RGBA vertex colours or None (read-only; assign to change)."""
        return _read_only(self._colors)

    @colors.setter
    def colors(self, value):
        self._colors = self._checked_colors(value)
        self._draw = None

    def draw_arrays(self, spatial=True):
        """(faces, positions, normals, uvs, colors, face_order) as a draw reads them: the
        mesh's own arrays, or for a large mesh copies with the vertices in the order its
        faces use them (``geometry.fetch_order``), and with spatial (an opaque draw) the
        faces of a large mesh in a spatial order: draw position k is the mesh's face
        face_order[k] (face_order None: the faces in their order).  Writable arrays that
        nothing may write; made once per mesh, its data and spatial."""
        key = bool(spatial)
        if self._draw is None:
            self._draw = {}
        if key not in self._draw:
            self.normals
            face_order = spatial_face_order(self._positions, self._faces) if key else None
            faces = self._faces
            if face_order is not None:
                faces = np.ascontiguousarray(faces[face_order])
            order, faces = fetch_order(faces, len(self._positions))
            arrays = (self._positions, self._normals, self._uvs, self._colors)
            if order is not None:
                arrays = tuple(None if a is None else np.ascontiguousarray(a[order]) for a in arrays)
            self._draw[key] = (faces,) + arrays + (face_order,)
        return self._draw[key]

    @property
    def has_normals(self):
        return self._normals is not None

    @property
    def face_normals(self):
        """(F, 3) unit face normals (zero for degenerate faces)."""
        return _normalize_rows(triangle_normals(self.positions, self.faces))[0]

    @property
    def n_vertices(self):
        return len(self._positions)

    @property
    def n_faces(self):
        return len(self._faces)

    @property
    def bounds(self):
        """(2, 3): min and max corner (zeros for an empty mesh)."""
        if len(self.positions) == 0:
            return np.zeros((2, 3))
        lo = np.empty(3)
        hi = np.empty(3)
        _min_max(self._positions, lo, hi)
        return np.stack([lo, hi])

    def degenerate_faces(self):
        """(F,) bool: faces with zero area (repeated indices or collinear vertices)."""
        fn = triangle_normals(self.positions, self.faces)
        return np.einsum("ij,ij->i", fn, fn) <= 0.0

    def with_normals(self, weighting="area"):
        """A copy whose vertex normals are recomputed with the given face weighting."""
        return Mesh(self.positions, self.faces, vertex_normals(self.positions, self.faces, weighting),
                    self.uvs, self.colors, self.material, self.name)

    def faceted(self):
        """A copy with unshared vertices, each face carrying its own face normal (hard edges)."""
        idx = self.faces.reshape(-1)
        fn = np.repeat(self.face_normals, 3, axis=0)
        F = len(self.faces)
        pick = lambda a: None if a is None else a[idx]
        return Mesh(self.positions[idx], np.arange(3 * F, dtype=np.int32).reshape(F, 3), fn,
                    pick(self.uvs), pick(self.colors), self.material, self.name)

    def __repr__(self):
        extras = [k for k, v in (("normals", self._normals), ("uvs", self.uvs), ("colors", self.colors))
                  if v is not None]
        return (f"Mesh({self.n_vertices} vertices, {self.n_faces} faces"
                + (", " + ", ".join(extras) if extras else "") + ")")

    # ------------------------------------------------------------------ I/O
    @classmethod
    def from_trimesh(cls, t, material=None):
        """From a ``trimesh.Trimesh`` (or ``trimesh.Scene``, whose geometry is concatenated
        with its transforms applied).  Normals are taken only when the source gave them
        (an OBJ's ``vn``), never invented by trimesh's merging; UVs and the MTL material
        (Ka/Kd/Ks/Ns/d and the map_Kd image) come along when present."""
        import trimesh

        if isinstance(t, trimesh.Scene):
            geoms = t.dump() if hasattr(t, "dump") else list(t.geometry.values())
            geoms = [g for g in geoms if isinstance(g, trimesh.Trimesh)]
            if not geoms:
                raise ValueError("the trimesh scene holds no triangle mesh")
            if len(geoms) > 1:
                # keep the first material found: one Mesh carries one material
                mat = material or next((m for m in (_material_from_visual(g.visual) for g in geoms)
                                        if m is not None), None)
                merged = [cls.from_trimesh(g) for g in geoms]
                return concatenate(merged, material=mat)
            t = geoms[0]
        if not isinstance(t, trimesh.Trimesh):
            raise ValueError(f"expected a trimesh.Trimesh or Scene, got {type(t).__name__}")
        normals = None
        # trimesh keeps file normals in its cache under 'vertex_normals' when the file had them
        if "vertex_normals" in t._cache and len(t._cache["vertex_normals"]) == len(t.vertices):
            normals = np.asarray(t._cache["vertex_normals"])
        uvs = None
        colors = None
        vis = t.visual
        if getattr(vis, "kind", None) == "texture" and getattr(vis, "uv", None) is not None \
                and len(vis.uv) == len(t.vertices):
            uvs = np.asarray(vis.uv, dtype=np.float64)
        elif getattr(vis, "kind", None) == "vertex":
            colors = np.asarray(vis.vertex_colors)
        if material is None:
            material = _material_from_visual(vis)
        return cls(np.asarray(t.vertices), np.asarray(t.faces), normals, uvs, colors, material,
                   name=t.metadata.get("name") if hasattr(t, "metadata") else None)

    @classmethod
    def load(cls, path):
        """Load any file trimesh reads (OBJ + MTL, PLY, STL, OFF, glTF/GLB, ...)."""
        import trimesh

        path = os.fspath(path)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"mesh file not found: {path}")
        try:
            t = trimesh.load(path, process=False)
        except Exception as exc:
            raise ValueError(f"cannot read mesh file {path}: {exc}") from exc
        try:
            mesh = cls.from_trimesh(t)
        except ValueError as exc:
            raise ValueError(f"{path}: {exc}") from exc
        if mesh.n_faces == 0:
            raise ValueError(f"{path}: the file holds no triangles")
        if mesh.name is None:
            mesh.name = os.path.basename(path)
        return mesh


def concatenate(meshes, material=None):
    """One mesh from several (attributes kept only when every part has them)."""
    offs = np.cumsum([0] + [m.n_vertices for m in meshes])
    faces = np.concatenate([m.faces + o for m, o in zip(meshes, offs)])
    cat = lambda name: (np.concatenate([getattr(m, name) for m in meshes])
                        if all(getattr(m, name) is not None for m in meshes) else None)
    normals = (np.concatenate([m.normals for m in meshes])
               if any(m.has_normals for m in meshes) else None)
    return Mesh(np.concatenate([m.positions for m in meshes]), faces, normals, cat("uvs"),
                cat("colors"), material)


def _material_from_visual(vis):
    """MTL Ka/Kd/Ks/Ns/d (as trimesh parsed them) -> Material, or None if there is none."""
    from ..lighting.material import Material

    mat = getattr(vis, "material", None)
    if mat is None:
        return None
    kw = {}
    to01 = lambda c: np.asarray(c, dtype=np.float64).reshape(-1)[:4] / (
        255.0 if np.asarray(c).dtype == np.uint8 else 1.0)
    for ours, theirs in (("ambient", "ambient"), ("diffuse", "diffuse"), ("specular", "specular")):
        v = getattr(mat, theirs, None)
        if v is not None:
            v = to01(v)
            kw[ours] = v[:3]
            if ours == "diffuse" and v.size == 4:
                kw["alpha"] = float(v[3])
    # trimesh keeps the MTL's own numbers (lower-cased keys) besides its 8-bit colours:
    # prefer them, so that Kd 0.1 stays 0.1 and not 26/255
    extra = {str(k).lower(): v for k, v in (getattr(mat, "kwargs", None) or {}).items()}
    num = lambda v: np.asarray(v, dtype=np.float64).reshape(-1)
    for ours, key in (("ambient", "ka"), ("diffuse", "kd"), ("specular", "ks"), ("emission", "ke")):
        if key in extra:
            v = num(extra[key])
            if v.size >= 3:
                kw[ours] = v[:3]
    ns = float(num(extra["ns"])[0]) if "ns" in extra else getattr(mat, "glossiness", None)
    if ns is not None:
        kw["shininess"] = float(np.clip(ns, 0.0, 1000.0))
    if "d" in extra:
        kw["alpha"] = float(num(extra["d"])[0])
    elif "tr" in extra:
        kw["alpha"] = 1.0 - float(num(extra["tr"])[0])
    img = getattr(mat, "image", None)
    if img is not None:
        from ..texture import Texture
        kw["texture"] = Texture(np.asarray(img.convert("RGBA") if img.mode not in ("RGB", "RGBA") else img))
    kw.update(_optics_from_mtl(extra, num, kw))
    if not kw:
        return None
    if "alpha" in kw:
        kw["alpha"] = float(np.clip(kw["alpha"], 0.0, 1.0))
    return Material(name=getattr(mat, "name", None), **kw)


def _optics_from_mtl(extra, num, kw):
    """The ray tracer's Material fields from MTL's Ni and illum models 3-7 (the raster's
    alpha keeps coming from d / Tr):

    Ni -> ior; illum 3 (reflection, ray traced) -> reflectivity = mean(Ks);
    4 (glass, no refraction) -> + transparency = 1 - d (or mean(Tf)), ior 1;
    5 (Fresnel reflection) -> reflectivity, fresnel; 6 (refraction) -> reflectivity,
    transparency, ior = Ni; 7 (refraction and Fresnel) -> the same with fresnel.
    """
    out = {}
    first = lambda key: float(num(extra[key])[0])
    if "ni" in extra:
        ni = first("ni")
        if np.isfinite(ni) and ni > 0:
            out["ior"] = ni
    illum = int(first("illum")) if "illum" in extra else 2
    if illum < 3 or illum > 7:
        return out
    ks = np.asarray(kw.get("specular", (0.0, 0.0, 0.0)), dtype=np.float64)
    refl = float(np.clip(ks.mean(), 0.0, 1.0))
    trans = 0.0
    if illum in (4, 6, 7):
        if "d" in extra:
            trans = 1.0 - first("d")
        elif "tr" in extra:
            trans = first("tr")
        if trans <= 0.0 and "tf" in extra:
            trans = float(num(extra["tf"]).mean())
        trans = float(np.clip(trans, 0.0, 1.0))
        if illum == 4:
            out["ior"] = 1.0            # thin glass: transparency without refraction
    out["reflectivity"] = min(refl, 1.0 - trans)
    out["transparency"] = trans
    out["fresnel"] = illum in (5, 7)
    return out
