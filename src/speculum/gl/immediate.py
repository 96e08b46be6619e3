"""The record of immediate-mode primitives, and the fast entry points that fill it.

Immediate mode is the hot path of a course program: a sphere of 20k triangles is 40k
Python calls per frame, so the cost of one glVertex or glNormal call is the frame rate.
A call is kept to a float conversion and one list append, and the record is turned into
arrays once per batch, not once per glEnd:

- glVertex appends its position (x, y, z, w) to ``Batch.positions``, a flat float list;
- the other attributes are recorded as *changes*: the length of ``positions`` at the
  change (4 per vertex emitted so far), then the new value, flat in a float list
  (``Batch.normals`` etc.).  A vertex takes the last change recorded before it.  glBegin
  records the current values that changed since the batch last recorded them, so most
  programs (a colour per primitive, a normal per vertex or per face) cost one append per
  call and nothing per vertex for the rest;
- a batch holds the consecutive primitives of one class (triangles, lines or points)
  drawn between two state changes, as ``parts`` [(mode, vertex count), ...], and is drawn
  in one pass of the pipeline (``api._flush``).

The fast entry points (``fast_vertex`` etc.) handle the plain case, a call between
glBegin and glEnd while no display list is being compiled, with float arguments.  They
only record: the context's current normal, colour and texture coordinates are set from
the record at glEnd (``Batch.sync``), since nothing reads them in between (glGet is an
error there; glArrayElement syncs first).  Any other call (outside glBegin, while
compiling a list, integer colours or normals that GL normalises, malformed arguments)
goes to the full entry point, which records the call, the GL error or raises exactly as
before.
"""
import struct

import numpy as np

_CHUNK = 4096                          # values packed a step: 32 KB, in the L1/L2 cache
_PACK_CHUNK = struct.Struct(f"{_CHUNK}d")


def float_array(values):
    """(len(values),) float64 of a record, a list of Python floats (and int stamps).

    struct packs a chunk of them into bytes, which NumPy copies into place: on CPython
    3.11 with NumPy 2 that took 0.4x as long as ``np.fromiter`` (1.5 against 3.5 ms for
    the 80,800 positions of the benchmark's immediate-mode sphere, a frame's largest
    record), since fromiter converts each value through NumPy's scalar machinery.
    Chunks keep the argument tuple small and in cache for records of any length."""
    n = len(values)
    out = np.empty(n)
    k = n - n % _CHUNK
    for i in range(0, k, _CHUNK):
        out[i:i + _CHUNK] = np.frombuffer(_PACK_CHUNK.pack(*values[i:i + _CHUNK]))
    if k < n:
        out[k:] = np.frombuffer(struct.pack(f"{n - k}d", *values[k:]))
    return out


class Batch:
    """Consecutive immediate-mode primitives of one class, with their attributes.

    klass: 0 points, 1 lines, 2 triangles (``api._CLASS``); material: the (front, back)
    material states current when the batch starts; modelview: the modelview matrix then
    (4, 4), or None (a display list's record, drawn with the modelview of its call).

    A state change flushes the batch, except for the two that a course program makes
    between its objects: glMaterial (``material``: the following vertices take the new
    states, an index per vertex) and the modelview matrix (``modelview``: glBegin
    records it when it differs from the one recorded last, and the draw transforms each
    primitive's vertices by the matrix current at its glBegin).  A scene of a hundred
    small objects, each with its own glPushMatrix / glTranslate / glMaterial, is then
    one draw instead of a hundred, each of which cost a whole pass of the pipeline.
    """
    __slots__ = ("klass", "positions", "normals", "colors", "secondaries", "texcoords",
                 "edge_flags", "material_changes", "material_states", "modelviews", "_mv",
                 "mesa_starts", "new_mesa_batch", "parts", "_mark", "_recorded", "_open")

    def __init__(self, klass, material, modelview=None):
        self.klass = klass
        self.positions = []
        self.normals = []
        self.colors = []
        self.secondaries = []
        self.texcoords = []
        self.edge_flags = []
        self.material_changes = [0.0, 0.0]
        self.material_states = [material]
        # [(first vertex, modelview (4, 4) copy)], in vertex order; _mv: the context's
        # matrix object recorded last (the API replaces its matrices, never writes them
        # in place, so the same object is the same matrix)
        self.modelviews = [] if modelview is None else [(0, modelview.copy())]
        self._mv = modelview
        # the first vertex of each of the vertex batches Mesa would have made of this one
        # (it ends one at a matrix change and at a glMaterial outside glBegin / glEnd):
        # llvmpipe decides per vertex batch how it splits quads (``draw._quads_13``);
        # new_mesa_batch: the next glBegin starts one
        self.mesa_starts = [0]
        self.new_mesa_batch = False
        self.parts = []
        self._mark = None
        # the current values (normal, colour, secondary colour, texture coordinates, edge
        # flag) that the logs' last changes are known to hold, as the objects glBegin was
        # given (None: not known): the context keeps the tuples ``sync`` gives it, so the
        # next glBegin finds the same objects and compares nothing
        self._recorded = [None] * 5
        self._open = None       # (normals, colours, texcoords) recorded at glBegin

    def _logs(self):
        return (self.positions, self.normals, self.colors, self.secondaries, self.texcoords,
                self.edge_flags, self.material_changes)

    def begin(self, mode, normal, color, secondary, texcoord, edge_flag):
        """glBegin(mode) with these current values (3-, 4-, 4-, 4-tuples and a bool)."""
        # (spelled out, not loops over the logs: a course program's frame has hundreds
        # of glBegin calls, and the loops took half of a glBegin/glEnd pair's time)
        self._mark = (mode, (len(self.positions), len(self.normals), len(self.colors),
                             len(self.secondaries), len(self.texcoords), len(self.edge_flags),
                             len(self.material_changes)))
        at = len(self.positions)
        if self.new_mesa_batch:
            self.mesa_starts.append(at // 4)
            self.new_mesa_batch = False
        known = self._recorded
        if normal is not known[0]:
            _record_current(self.normals, at, normal)
            known[0] = normal
        if color is not known[1]:
            _record_current(self.colors, at, color)
            known[1] = color
        if secondary is not known[2]:
            _record_current(self.secondaries, at, secondary)
            known[2] = secondary
        if texcoord is not known[3]:
            _record_current(self.texcoords, at, texcoord)
            known[3] = texcoord
        if edge_flag is not known[4]:
            _record_current(self.edge_flags, at, (1.0 if edge_flag else 0.0,))
            known[4] = edge_flag
        self._open = (len(self.normals), len(self.colors), len(self.texcoords))

    def open_vertices(self):
        """Vertices of the primitive begun last, so far."""
        return (len(self.positions) - self._mark[1][0]) // 4

    def end(self):
        """glEnd: the primitive begun last joins the batch; returns its vertex count."""
        mode, lens = self._mark
        n = (len(self.positions) - lens[0]) // 4
        if n:
            self.parts.append((mode, n))
        self._mark = None
        return n

    def discard(self):
        """Drop the primitive begun last (its glEnd raised)."""
        for log, n in zip(self._logs(), self._mark[1]):
            del log[n:]
        self._mark = None
        self._recorded = [None] * 5

    # the full entry points record through these; the fast ones inline the appends
    def vertex(self, x, y, z, w):
        self.positions.extend((x, y, z, w))

    def normal(self, n):
        self.normals.extend((len(self.positions), n[0], n[1], n[2]))

    def color(self, c):
        self.colors.extend((len(self.positions), c[0], c[1], c[2], c[3]))

    def secondary(self, c):
        self.secondaries.extend((len(self.positions), c[0], c[1], c[2], c[3]))

    def texcoord(self, t):
        self.texcoords.extend((len(self.positions), t[0], t[1], t[2], t[3]))

    def edge_flag(self, flag):
        self.edge_flags.extend((len(self.positions), float(bool(flag))))

    def material(self, front, back):
        """glMaterial (between glBegin and glEnd, or between primitives of the batch): the
        following vertices use (front, back)."""
        self.material_states.append((front, back))
        self.material_changes.extend((len(self.positions), float(len(self.material_states) - 1)))

    def fresh_material(self, front, back):
        """Whether (front, back) are states this batch copied for a glMaterial (not the
        ones current when it began, which draws queued before it may share), recorded
        last, with no vertex emitted since: a run of glMaterial calls between two
        vertices or primitives then writes the copies it already made."""
        last = self.material_states[-1]
        return (len(self.material_states) > 1 and last[0] is front and last[1] is back
                and self.material_changes[-2] == len(self.positions))

    def modelview(self, mv):
        """glBegin with modelview mv (4, 4) current: recorded when it is another matrix
        than the last one recorded (the primitives from here on are transformed by it)."""
        self._mv = mv
        last = self.modelviews[-1][1]
        # (the bytes first: a tenth of array_equal's time, and most often they differ)
        if mv.tobytes() != last.tobytes() and not np.array_equal(mv, last):
            self.modelviews.append((len(self.positions) // 4, mv.copy()))
            self.new_mesa_batch = True

    def sync(self, ctx):
        """Bring ctx's current normal, colour and texture coordinates up to date with the
        last changes recorded (the fast entry points only record them)."""
        # (a value with no change since glBegin is still the context's, which glBegin
        # recorded)
        known, (n_nrm, n_col, n_tex) = self._recorded, self._open
        if len(self.normals) != n_nrm:
            ctx.current_normal = known[0] = tuple(self.normals[-3:])
        if len(self.colors) != n_col:
            ctx.current_color = known[1] = tuple(self.colors[-4:])
        if len(self.texcoords) != n_tex:
            ctx.current_texcoord = known[3] = tuple(self.texcoords[-4:])

    def __len__(self):
        """Vertices recorded."""
        return len(self.positions) // 4

    def arrays(self):
        """(pos (N, 4), nrm (N, 3), col (N, 4), sec (N, 4), tex (N, 4) float64,
        edge (N,) bool, mat (N,) int32 index into ``material_states``)."""
        n = len(self)
        pos = float_array(self.positions).reshape(n, 4)
        stamps = 4 * np.arange(n)
        nrm = _per_vertex(self.normals, 3, stamps)
        col = _per_vertex(self.colors, 4, stamps)
        sec = _per_vertex(self.secondaries, 4, stamps)
        tex = _per_vertex(self.texcoords, 4, stamps)
        edge = _per_vertex(self.edge_flags, 1, stamps)[:, 0] != 0.0
        mat = _per_vertex(self.material_changes, 1, stamps)[:, 0].astype(np.int32)
        return pos, nrm, col, sec, tex, edge, mat

    def chunk(self):
        """The batch's primitives as a ``Chunk``.  (Its material states are not copied:
        while anything is queued, glMaterial copies the current states before it writes
        them, ``api._set_material``.)"""
        pos, nrm, col, sec, tex, edge, mat = self.arrays()
        return Chunk(self.klass, pos, nrm, col, sec, tex, edge, mat, self.material_states,
                     self.modelviews, self.mesa_starts, [False] * len(self.mesa_starts),
                     self.parts)


class Chunk:
    """Primitives of one class queued as arrays for a draw that several such chunks may
    share: a closed immediate-mode batch, a display list's compiled run or a vertex-array
    draw (glDrawArrays, glDrawElements).  A course program calls a display list or
    glDrawElements per object between matrix and material changes: queued, a hundred
    objects are one pass of the pipeline instead of a hundred.

    pos (N, 4), nrm (N, 3), col, sec, tex (N, 4) float64 and edge (N,) bool as
    ``Batch.arrays``; mat (N,) int32 indices into material_states [(front, back)];
    modelviews [(first vertex, (4, 4))]; mesa_starts: the first vertex of each vertex
    batch Mesa makes of them, and mesa_indexed, per such batch, whether it is a
    glDrawElements (llvmpipe splits its quads along v1-v3); parts [(mode, n)].
    """
    __slots__ = ("klass", "_pos", "_nrm", "_col", "_sec", "_tex", "edge", "mat",
                 "material_states", "modelviews", "mesa_starts", "mesa_indexed", "parts",
                 "shared")

    def __init__(self, klass, pos, nrm, col, sec, tex, edge, mat, material_states, modelviews,
                 mesa_starts, mesa_indexed, parts, shared=None):
        self.klass, self._pos, self._nrm, self._col, self._sec, self._tex = klass, pos, nrm, col, sec, tex
        self.edge, self.mat, self.material_states = edge, mat, material_states
        self.modelviews, self.mesa_starts, self.mesa_indexed = modelviews, mesa_starts, mesa_indexed
        self.parts = parts
        self.shared = shared

    def _expanded(name):
        """The per-vertex array ``name``; given None with shared vertices, made from them
        when first read (a draw that takes the shared vertices never reads it)."""
        slot = "_" + name

        def get(self):
            a = getattr(self, slot)
            if a is None:
                a = getattr(self.shared, name)[self.shared.index]
                setattr(self, slot, a)
            return a
        return property(get)

    pos, nrm, col, sec, tex = (_expanded("pos"), _expanded("nrm"), _expanded("col"),
                               _expanded("sec"), _expanded("tex"))
    del _expanded

    @classmethod
    def of_arrays(cls, klass, parts, pos, nrm, col, sec, tex, edge, front, back, modelview,
                  indexed, shared=None):
        """A draw of whole arrays under the current state: one Mesa vertex batch, with
        the material states (front, back) current now (glMaterial copies them before it
        writes them while anything is queued) and the modelview (4, 4), copied.  shared:
        the same vertices as ``SharedVertices``, or None."""
        n = len(pos) if pos is not None else len(shared.index)
        return cls(klass, pos, nrm, col, sec, tex,
                   np.ones(n, bool) if edge is None else edge, np.zeros(n, np.int32),
                   [(front, back)], [(0, np.array(modelview, dtype=np.float64))],
                   [0], [bool(indexed)], list(parts), shared)

    def __len__(self):
        return len(self.mat)


class SharedVertices:
    """A chunk's distinct vertices: what the vertex stage needs to run once per vertex
    that several primitives share (a triangle strip's vertex is also the next strip's,
    a closed mesh's is in six triangles), as a GPU's vertex cache or an index buffer
    does.  Each vertex of the chunk is row index[k] of the (U,) arrays pos (U, 4), nrm
    (U, 3), col, sec, tex (U, 4): bit for bit the vertex's own attributes, so that its
    transformed position and lit colour are the bits it gets unshared.  triangles: the
    chunk's triangles and provoking vertices in the shared numbering, filled in by the
    draw on first use and kept with the chunk (``api._flush``), as is shareable, whether
    the chunk's kinds of primitive allow the shared draw (``draw.shared_triangles_apply``;
    None: not asked yet)."""
    __slots__ = ("index", "pos", "nrm", "col", "sec", "tex", "triangles", "shareable")

    def __init__(self, index, pos, nrm, col, sec, tex):
        self.index, self.pos, self.nrm, self.col, self.sec, self.tex = index, pos, nrm, col, sec, tex
        self.triangles = None
        self.shareable = None


# a chunk's vertices are shared only when that leaves at most this fraction of them: the
# draw of the shared vertices then gathers the triangles' indices once more per draw
SHARED_AT_MOST = 0.9


def distinct_rows(key):
    """key (N, m) float64 -> (first (U,) int64, index (N,) int32): the distinct rows of
    key, bit patterns compared (so -0.0 and 0.0, or two NaNs of other payloads, are
    distinct, and a row is only merged with its exact copies), numbered in the order of
    their first occurrence (first: that row), and each row's number."""
    n, m = key.shape
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int32)
    rows = np.ascontiguousarray(key).view(np.dtype((np.void, 8 * m))).reshape(n)
    _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty(len(order), np.int32)
    rank[order] = np.arange(len(order), dtype=np.int32)
    return first[order], rank[inverse.reshape(-1)]


def merge_chunks(chunks):
    """One Chunk of consecutive chunks of one class, vertices in order (indices into the
    material states and the vertex offsets of modelviews and Mesa's batches shifted)."""
    if len(chunks) == 1:
        return chunks[0]
    mats, states, modelviews, starts, indexed, parts = [], [], [], [], [], []
    off = 0
    for c in chunks:
        mats.append(c.mat + np.int32(len(states)))
        states.extend(c.material_states)
        modelviews.extend((s + off, M) for s, M in c.modelviews)
        starts.extend(s + off for s in c.mesa_starts)
        indexed.extend(c.mesa_indexed)
        parts.extend(c.parts)
        off += len(c)
    cat = lambda name: np.concatenate([getattr(c, name) for c in chunks])
    return Chunk(chunks[0].klass, cat("pos"), cat("nrm"), cat("col"), cat("sec"), cat("tex"),
                 cat("edge"), np.concatenate(mats), states, modelviews, starts, indexed, parts)


def _record_current(log, at, value):
    """glBegin's record of a current value (a tuple) in its change log, stamped at: none
    when it is the value recorded last (an attribute constant over the batch is then one
    record, and needs no search per vertex)."""
    # (compared before any conversion: the value is most often the one recorded last,
    # and converting it first took half of glBegin's records)
    if log and log[-len(value):] == list(value):
        return
    log.append(at)
    log.extend(map(float, value))


def _change_rows(changes, k):
    """changes: flat [stamp, v_1..v_k, stamp, v_1..v_k, ...] -> (R, k + 1) float64 rows."""
    return float_array(changes).reshape(-1, k + 1)


def _last_change(rows, stamps):
    """(n,) which: vertex i (stamped stamps[i], the length of ``positions`` when it was
    emitted) takes rows[which[i] - 1], the last change stamped at or before it (which 0:
    none).  Changes are recorded in order, so the stamps are sorted; side="right" makes
    the last of several changes before one vertex win."""
    return np.searchsorted(rows[:, 0], stamps, side="right")


def _change_table(changes, k, stamps):
    """(which (n,), values (R, k)) of an attribute's changes at the vertices stamped
    ``stamps``: vertex i takes values[which[i] - 1] (``_last_change``)."""
    rows = _change_rows(changes, k)
    return _last_change(rows, stamps), np.ascontiguousarray(rows[:, 1:])


def _per_vertex(changes, k, stamps):
    """(n, k) values of an attribute at the vertices stamped ``stamps``: each takes the
    last change at or before it (``_last_change``); the first change is stamped 0 or
    earlier than every vertex."""
    if len(changes) == k + 1:           # one value for the whole batch
        out = np.empty((len(stamps), k))
        out[:] = changes[1:]
        return out
    n = len(stamps)
    rows = _change_rows(changes, k)
    if len(rows) >= n and np.array_equal(rows[len(rows) - n:, 0], stamps):
        # the last n changes are stamped one at each vertex (a normal per vertex, the
        # usual pattern): each vertex takes its own, and the search is not needed
        return rows[len(rows) - n:, 1:]
    return rows[_last_change(rows, stamps) - 1, 1:]


class CompiledBatch(Batch):
    """Immediate-mode primitives of a display list, recorded once at glEndList and
    replayed as arrays (``api._compile_list``): a glCallList of a 20k-triangle list is
    then one draw, not 40k calls.

    Recorded like a live batch, except that glBegin records no current values: those are
    the values current when the list is *called*, which ``arrays`` takes.  ``freeze``
    turns the record into arrays and, per attribute set in the run, the index of the
    value each vertex takes (0: the one current at the call).  ``finals`` are the current
    values the run leaves behind, as executing its calls would.
    """
    __slots__ = ("calls", "pos", "tables", "finals", "_last", "first", "index")

    def open(self, mode):
        """glBegin(mode) inside the run (no current values recorded)."""
        self._mark = (mode, tuple(len(log) for log in self._logs()))

    def freeze(self, calls, finals):
        """calls: the recorded (entry point, args) the run replaces (replayed as they are
        when the list is called between glBegin and glEnd); finals: {context attribute:
        value} of the current values set in the run."""
        n = len(self)
        self.calls = calls
        self.finals = finals
        self.pos = float_array(self.positions).reshape(n, 4)
        stamps = 4 * np.arange(n)
        # per attribute set in the run: (which, values), which 0 for the value current at
        # the call
        self.tables = [_change_table(log, k, stamps) if log else None
                       for log, k in ((self.normals, 3), (self.colors, 4), (self.secondaries, 4),
                                      (self.texcoords, 4), (self.edge_flags, 1))]
        self.positions = self.normals = self.colors = self.secondaries = None
        self.texcoords = self.edge_flags = None
        self._last = None
        # the distinct vertices (``SharedVertices``) of triangles (the draws of points
        # and lines take their vertices as they are): equal positions and equal values of
        # every attribute the run sets (one it does not set is the value current at the
        # call for all of them), the value current at the call kept apart from any
        # recorded one
        self.first = self.index = None
        if self.klass != 2:
            return
        key = [self.pos]
        for table in self.tables:
            if table is not None:
                which, values = table
                padded = np.concatenate([np.zeros((1, values.shape[1])), values])
                key += [(which == 0).astype(np.float64)[:, None], padded[which]]
        self.first, self.index = distinct_rows(np.concatenate(key, axis=1))
        if len(self.first) > SHARED_AT_MOST * n:
            self.first = self.index = None

    def arrays(self, initial):
        """(pos, nrm, col, sec, tex, edge) as ``Batch.arrays`` gives them, with initial =
        (normal, colour, secondary, texcoord, (edge flag,)) current at the call.  The
        arrays are kept for the next call with the same values (a list is usually called
        in the same state frame after frame).  The draw only reads them; they are not
        flagged read-only, because Numba types read-only arrays apart and would compile
        the vertex kernels a second time for them."""
        key = tuple(tuple(float(c) for c in v) for v in initial)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        n = len(self.pos)
        out = []
        for table, value in zip(self.tables, initial):
            value = np.asarray(value, dtype=np.float64)
            if table is None:
                a = np.empty((n, len(value)))
                a[:] = value
            else:
                which, values = table
                a = np.concatenate([value[None, :], values])[which]
            out.append(a)
        nrm, col, sec, tex, edge = out
        result = (self.pos, nrm, col, sec, tex, edge[:, 0] != 0.0)
        shared = None
        if self.first is not None:
            f = self.first
            shared = SharedVertices(self.index, self.pos[f], nrm[f], col[f], sec[f], tex[f])
        self._last = (key, result, shared)
        return result

    def shared(self):
        """The ``SharedVertices`` of the arrays ``arrays`` gave last (None when the run's
        vertices are nearly all distinct)."""
        return self._last[2] if self._last is not None else None

    def __len__(self):
        return len(self.positions) // 4 if self.positions is not None else len(self.pos)


# --------------------------------------------------------------------------- fast entry points
# Each takes the GL call's arguments, as the full entry point ``slow`` does: n scalars,
# or one sequence for the "v" forms (PyOpenGL accepts both for either name).  The common
# forms (three or four scalars) are spelled out as parameters: a call then builds no
# argument tuple, and the recording is one attribute read (``LIVE``), which together cut
# a quarter of a call's cost (measured).

class _Live:
    """What the fast entry points fill: the current context's batch between glBegin and
    glEnd while no list is compiled (``Context.recording``), else None.  The API module
    keeps it (glBegin, glEnd, make_current)."""
    __slots__ = ("rec",)

    def __init__(self):
        self.rec = None


LIVE = _Live()
_NOT_GIVEN = object()       # a parameter the call did not pass


def _given(*args):
    """The call's arguments as it passed them (for the full entry point)."""
    return tuple(a for a in args if a is not _NOT_GIVEN)


def _components(args, n):
    a = args[0] if len(args) == 1 else args
    if n == 2:
        return float(a[0]), float(a[1])
    if n == 3:
        return float(a[0]), float(a[1]), float(a[2])
    if n == 4:
        return float(a[0]), float(a[1]), float(a[2]), float(a[3])
    return (float(a[0]),)


def fast_vertex(n, slow):
    """glVertex{n}: the position (x, y, z, w) appended to the batch."""
    live = LIVE
    if n == 3:
        def glVertex(x, y=_NOT_GIVEN, z=_NOT_GIVEN, w=_NOT_GIVEN):
            rec = live.rec
            if rec is not None and w is _NOT_GIVEN:
                try:
                    if z is not _NOT_GIVEN:
                        rec.positions.extend((float(x), float(y), float(z), 1.0))
                        return None
                    if y is _NOT_GIVEN:
                        rec.positions.extend((float(x[0]), float(x[1]), float(x[2]), 1.0))
                        return None
                except (TypeError, ValueError, IndexError):
                    pass
            return slow(*_given(x, y, z, w))
        return glVertex
    tail = (0.0, 1.0)[n - 2:] if n < 4 else ()

    def glVertex(*args):
        rec = live.rec
        if rec is not None:
            try:
                p = _components(args, n) + tail
            except (TypeError, ValueError, IndexError):
                return slow(*args)
            rec.positions.extend(p)
            return None
        return slow(*args)
    return glVertex


def fast_normal(slow):
    """glNormal3f / glNormal3d (the integer forms are normalised by the slow path).  The
    change is only recorded: the context's current normal is brought up to date from the
    record at glEnd (``Batch.sync``), nothing reading it in between."""
    live = LIVE

    def glNormal(x, y=_NOT_GIVEN, z=_NOT_GIVEN, w=_NOT_GIVEN):
        rec = live.rec
        if rec is not None and w is _NOT_GIVEN:
            try:
                if z is not _NOT_GIVEN:
                    rec.normals.extend((len(rec.positions), float(x), float(y), float(z)))
                    return None
                if y is _NOT_GIVEN:
                    rec.normals.extend((len(rec.positions), float(x[0]), float(x[1]),
                                        float(x[2])))
                    return None
            except (TypeError, ValueError, IndexError):
                pass
        return slow(*_given(x, y, z, w))
    return glNormal


def fast_color(n, slow):
    """glColor{3,4}{f,d}: recorded as a change of the vertices' colour (the current colour
    follows at glEnd, and with it colour-material tracking)."""
    live = LIVE

    def glColor(r, g=_NOT_GIVEN, b=_NOT_GIVEN, *rest):
        rec = live.rec
        if rec is not None:
            try:
                if b is not _NOT_GIVEN:
                    if n == 3 and not rest:
                        rec.colors.extend((len(rec.positions), float(r), float(g), float(b), 1.0))
                        return None
                    if n == 4 and len(rest) == 1:
                        rec.colors.extend((len(rec.positions), float(r), float(g), float(b),
                                           float(rest[0])))
                        return None
                elif g is _NOT_GIVEN:
                    rec.colors.extend((len(rec.positions), float(r[0]), float(r[1]),
                                       float(r[2]), float(r[3]) if n == 4 else 1.0))
                    return None
            except (TypeError, ValueError, IndexError):
                pass
        return slow(*_given(r, g, b), *rest)
    return glColor


def fast_texcoord(n, slow):
    """glTexCoord{1,2,3,4}{f,d,i,s} (texture coordinates are not normalised); the current
    texture coordinates follow at glEnd."""
    live = LIVE
    tail = (0.0, 0.0, 0.0, 1.0)[n:]

    def glTexCoord(*args):
        rec = live.rec
        if rec is not None:
            try:
                t = _components(args, n) + tail
            except (TypeError, ValueError, IndexError):
                return slow(*args)
            rec.texcoords.extend((len(rec.positions),) + t)
            return None
        return slow(*args)
    return glTexCoord
