"""Reusable memory for the per-frame arrays of the pipeline.

A frame of a 1.6M-triangle mesh goes through a few hundred megabytes of per-vertex,
per-face and per-pixel arrays.  Fresh memory is expensive to touch the first time (the
kernel maps and zeroes every page; in a virtual machine that returns freed memory to its
host, much more so): on such a machine, writing a freshly allocated 50 MB array took
~15x as long as writing one already in use.  So the pipeline takes its arrays from
this pool, which hands back memory of earlier frames once nothing refers to it.

Safety comes from reference counts, not from a protocol: a pooled buffer is handed out
only while the pool's own references are the only ones.  Every array given out is a
view of its buffer and keeps it alive, so a Frame that still holds its arrays (for
lazy depth or normals) keeps its memory out of reuse for as long as the Frame lives.

``release()`` (``speculum.release_memory()``) frees the pooled buffers; ``held_bytes()``
says how much the pool keeps between frames.
"""
import sys
import threading

import numpy as np

MAX_PER_KEY = 2          # buffers kept per call site: the frame being drawn and the one a
                         # caller still holds (`frame = render(...)` in a loop); more frames
                         # kept at once get plain NumPy memory, so the pool never holds
                         # more than two frames' worth
MIN_BYTES = 1 << 16      # smaller arrays come from NumPy directly

_lock = threading.Lock()
_pool = {}               # key -> list of (1-D uint8 buffer, offset of its first cache line)
_zeros = np.zeros(0, np.uint8)   # the read-only zeros behind ``shared_zeros``
_zero_views = {}                 # (shape, dtype) -> a view of _zeros given out before


def _baseline():
    """The reference count that sys.getrefcount reports, inside a loop over a pool
    list, for a buffer that only its entry holds (the entry, the loop's local name and
    getrefcount's argument)."""
    bufs = [(np.empty(1, np.uint8), 0)]
    for entry in bufs:
        buf = entry[0]
        return sys.getrefcount(buf)


_BASE = _baseline()


_LAYOUTS = {}             # (shape, dtype) -> _layout's answer: a frame asks for ~30


def _layout(shape, dtype):
    """(dtype, shape tuple, size in bytes)."""
    try:
        return _LAYOUTS[shape, dtype]
    except (KeyError, TypeError):          # TypeError: an unhashable shape (a list)
        pass
    out = _compute_layout(shape, dtype)
    if len(_LAYOUTS) < 4096:
        try:
            _LAYOUTS[shape, dtype] = out
        except TypeError:
            pass
    return out


def _compute_layout(shape, dtype):
    dtype = np.dtype(dtype)
    shape = (shape,) if isinstance(shape, (int, np.integer)) else tuple(int(s) for s in shape)
    n = dtype.itemsize
    for s in shape:
        n *= s
    return dtype, shape, n


def empty(key, shape, dtype=np.float64):
    """An uninitialised array of the given shape and dtype, from the pool entry key
    (a name per call site, e.g. "draw.binv")."""
    dtype, shape, n = _layout(shape, dtype)
    if n < MIN_BYTES:
        return np.empty(shape, dtype)
    # (a frame asks for ~20 arrays: the offset is kept with its buffer, since reading
    # an address through ``ndarray.ctypes`` took 3.3 us, and the view is one constructor
    # call, not a slice, a view and a reshape: 7.6 us a call before, measured)
    with _lock:
        bufs = _pool.get(key)
        if bufs is None:
            bufs = _pool[key] = []
        pick = None
        for entry in bufs:
            buf = entry[0]
            if (sys.getrefcount(buf) <= _BASE and buf.size >= n
                    and (pick is None or buf.size < pick[0].size)):
                pick = entry
        if pick is None:
            buf = np.empty(n + 64, np.uint8)
            pick = (buf, (-buf.ctypes.data) % 64)    # rows start on cache lines
            # replace a free buffer that is too small, else grow the entry up to its limit
            for k in range(len(bufs)):
                buf = bufs[k][0]
                if sys.getrefcount(buf) <= _BASE:
                    bufs[k] = pick
                    break
            else:
                if len(bufs) < MAX_PER_KEY:
                    bufs.append(pick)
        view = np.ndarray(shape, dtype, pick[0], pick[1])
    return view


def zeros(key, shape, dtype=np.float64):
    a = empty(key, shape, dtype)
    a.fill(0)
    return a


def full(key, shape, value, dtype=np.float64):
    a = empty(key, shape, dtype)
    a.fill(value)
    return a


def shared_zeros(shape, dtype=np.float64):
    """An array of zeros that callers only read, a view of one process-wide buffer (grown
    on demand): for inputs that are zero in most draws (texture coordinates and vertex
    colours of meshes that have none), so no frame fills them.  The buffer comes from
    calloc, whose untouched pages all read from the kernel's one zero page: it costs no
    memory.  (It is not flagged read-only: Numba types read-only arrays apart, which would
    compile every kernel twice; nothing in the pipeline writes its inputs, and a test
    checks that the zeros stay zero.)"""
    global _zeros
    key = (shape, dtype)
    view = _zero_views.get(key) if isinstance(shape, (int, tuple)) else None
    if view is not None:
        return view
    dtype, shape, n = _layout(shape, dtype)
    with _lock:
        if _zeros.size < n + 64:
            _zeros = np.zeros(max(n + 64, 2 * _zeros.size), np.uint8)
            _zero_views.clear()        # views of the old buffer stay valid for their holders
        skip = (-_zeros.ctypes.data) % 64
        view = _zeros[skip:skip + n].view(dtype).reshape(shape)
        if len(_zero_views) < 256 and isinstance(key[0], (int, tuple)):
            _zero_views[key] = view     # the same view again: a frame asks for ~5
    return view


def held_bytes():
    """Bytes the pool holds (in use or free)."""
    with _lock:
        return sum(entry[0].size for bufs in _pool.values() for entry in bufs)


def release():
    """Forget every pooled buffer (those still in use stay alive with their users)."""
    global _zeros
    with _lock:
        _pool.clear()
        _zeros = np.zeros(0, np.uint8)
        _zero_views.clear()
