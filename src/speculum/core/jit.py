"""The one place that configures Numba for speculum.

Every compiled kernel is declared with ``@kernel`` (serial) or ``@parallel_kernel``
(``prange`` over independent screen rows or tiles, so the image is identical for any
thread count).  ``error_model="numpy"`` removes Python's zero-division checks, which
cost time and block vectorisation; ``cache=True`` keeps compiled code across runs.
``fastmath`` stays off: results are compared with Mesa to 1/255 and must not depend on
reassociation.  The kernels' caches load compiled code without first preparing Numba to
compile (``_KernelCache``).
"""

import types

import numba
import numpy as np
from numba.core import caching as _caching

_OPTIONS = dict(cache=True, error_model="numpy", nogil=True)


class _KernelCache(_caching.FunctionCache):
    """Numba's on-disk cache of a kernel, loaded without preparing to compile.

    Before it loads a cached kernel, Numba's cache "refreshes" its compilation contexts:
    it imports and installs every typing and lowering registry Numba has (numba.np,
    numba.typed, numba.cpython, ...), a quarter to half a second of a warm
    ``speculum demo`` on two cores, for machine code that is not compiled again.  Loading
    needs only Numba's runtime (NRT) initialised, which the cached code calls.  A compile
    that does follow (a new specialisation, or the user's own functions) refreshes the
    contexts itself, in the compiler.  Set as the class of the kernels' caches
    (:func:`_cached`) only where this Numba's cache has the methods used here.
    """

    def load_overload(self, sig, target_context):
        from numba.core.runtime import rtsys
        rtsys.initialize(target_context)
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)


def _loads_without_refresh():
    """Whether this Numba's cache has the methods ``_KernelCache`` uses, with the
    parameters it passes (a later Numba may change them: its own loading then runs)."""
    import inspect
    try:
        return (list(inspect.signature(_caching.Cache.load_overload).parameters)
                == ["self", "sig", "target_context"]
                and list(inspect.signature(_caching.Cache._load_overload).parameters)
                == ["self", "sig", "target_context"]
                and callable(_caching.Cache._guard_against_spurious_io_errors))
    except (AttributeError, TypeError, ValueError):
        return False


_LOADS_WITHOUT_REFRESH = _loads_without_refresh()


def _cached(dispatcher):
    """``dispatcher`` with its on-disk cache loading as :class:`_KernelCache` does."""
    if _LOADS_WITHOUT_REFRESH and type(getattr(dispatcher, "_cache", None)) is _caching.FunctionCache:
        dispatcher._cache.__class__ = _KernelCache
    return dispatcher


def kernel(fn):
    """A serial compiled kernel."""
    return _cached(numba.njit(**_OPTIONS)(fn))


def inline_kernel(fn):
    """A serial kernel inlined into its callers at Numba's IR level: for small helpers
    called per vertex or per pixel with array arguments, whose views and reference counts
    would otherwise cost more than their arithmetic."""
    return _cached(numba.njit(inline="always", **_OPTIONS)(fn))


SMALL_WORK = 256     # work items (vertices, faces) below which ``sized`` picks the serial twin


def parallel_kernel(fn):
    """A compiled kernel whose ``prange`` loops run on all of Numba's threads.

    It carries a serial twin, ``.serial``: the same source compiled without threads
    (``prange`` is then ``range``), for the small inputs where starting the threads costs
    more than the work (``sized``).  Each work item computes the same values either way,
    so the results are the same bits.  The twin has a name of its own, so that Numba's
    on-disk cache keeps the two compilations apart (it names its files by the function's
    qualified name); it is compiled on its first call."""
    twin = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__ + "_serial",
                              fn.__defaults__, fn.__closure__)
    twin.__qualname__ = fn.__qualname__ + "_serial"
    twin.__doc__ = fn.__doc__
    dispatcher = _cached(numba.njit(parallel=True, **_OPTIONS)(fn))
    dispatcher.serial = _cached(numba.njit(**_OPTIONS)(twin))
    return dispatcher


def sized(parallel, n):
    """The parallel kernel for n work items, or its serial twin below SMALL_WORK: a
    parallel launch costs ~2 us on two cores (OpenMP's threads woken and joined), a
    serial call ~0.3, and a full-screen quad's vertex and face kernels have four vertices
    and two faces of work (six such launches were a twentieth of its 512x512 frame)."""
    # (any other callable, a test's wrapper of a kernel, is returned as it is)
    return getattr(parallel, "serial", parallel) if n < SMALL_WORK else parallel


prange = numba.prange

SPREAD_GROUPS = 64      # groups that ``spread`` deals work items into


def _dealt(g, G):
    """The g-th of 0..G-1 in bit-reversed order (of the next power of two's range, the
    values from G on left out): 0, G/2, G/4, 3G/4, ... for a power of two.  Any block of
    consecutive positions, and so each thread's block of prange iterations, takes values
    from the whole range (the first half of the positions the even values, each quarter
    every fourth one); for G = 64 it is a bit reversal, a few operations."""
    # (signed: a prange index is unsigned, and Numba's mixed uint64 / int64 arithmetic
    # gives floats)
    g, G = np.int64(g), np.int64(G)
    b = 0
    while (1 << b) < G:
        b += 1
    if (1 << b) == G:
        return _reversed_bits(g, b)
    c = 0
    for i in range(1 << b):
        v = _reversed_bits(i, b)
        if v < G:
            if c == g:
                return v
            c += 1
    return g


def _reversed_bits(i, b):
    """The b low bits of i (int64) in reverse order."""
    v = np.int64(0)
    for t in range(b):
        v |= ((i >> t) & 1) << (b - 1 - t)
    return v


_reversed_bits = inline_kernel(_reversed_bits)
dealt = inline_kernel(_dealt)


def _spread(k, n):
    """The k-th of n work items (0 <= k < n) in the order that deals them out into
    G = min(n, SPREAD_GROUPS) groups: group g holds items g, g + G, g + 2 G, ..., and
    the groups come one after another; n <= SPREAD_GROUPS items (one a group) come in
    ``dealt`` order.

    Numba's prange gives each of its T threads one contiguous block of the iterations
    (static scheduling): a loop over the screen's rows or tiles in order gives one
    thread the lower part of the image and the other the upper part, whose work differs
    with what the image shows (the bunny at 1920x1080 has 70 % of its pixels in the lower
    half of the rows: one thread did 70 % of the shading).  Iteration k taking item
    spread(k, n) gives every thread's block items from the whole range (for 64 items or
    fewer, the tiles of a 512 x 512 frame, without ``dealt`` one thread took the lower
    half of the tiles).  Which thread does an item never changes what it computes: the
    image is the same for any number of threads."""
    if n <= SPREAD_GROUPS:
        return dealt(k, n)      # (an int64)
    G = SPREAD_GROUPS
    q, r = n // G, n % G
    big = r * (q + 1)           # the first r groups hold q + 1 items, the others q
    if k < big:
        g, i = k // (q + 1), k % (q + 1)
    else:
        g, i = r + (k - big) // q, (k - big) % q
    return g + i * G


spread = inline_kernel(_spread)


@inline_kernel
def band_rows(band, n_bands, H):
    """The rows of the image (H of them) that band ``band`` of n_bands shades: blocks of
    R consecutive rows, every n_bands-th block (R = H // (4 n_bands), at least 1: four
    rounds over the bands or more), so that each thread's bands cover the whole image
    (``spread``) while a band still takes neighbouring rows, which read the same faces
    (rows one apart each: the 1.6M-triangle dragon's shading took 1.04x as long).
    -> (n,) int64 row indices, increasing."""
    R = max(1, H // (4 * n_bands))
    n = 0
    for jb in range(band * R, H, n_bands * R):
        n += min(R, H - jb)
    rows = np.empty(n, np.int64)
    n = 0
    for jb in range(band * R, H, n_bands * R):
        for j in range(jb, min(jb + R, H)):
            rows[n] = j
            n += 1
    return rows


class _Threads:
    """``threads(n)``'s context (a class, not a generator: entered once a frame, and a
    generator's context cost 3 us of a small frame's 100)."""
    __slots__ = ("n", "old")

    def __init__(self, n):
        self.n = n
        self.old = None

    def __enter__(self):
        if self.n is None:
            return None
        n = int(self.n)
        if not 1 <= n <= numba.config.NUMBA_NUM_THREADS:
            raise ValueError(f"threads must be in 1..{numba.config.NUMBA_NUM_THREADS}, got {n}")
        self.old = numba.get_num_threads()
        numba.set_num_threads(n)
        return None

    def __exit__(self, *exc):
        if self.old is not None:
            numba.set_num_threads(self.old)
            self.old = None
        return False


_SAME_THREADS = _Threads(None)


def threads(n):
    """Run the enclosed renders on ``n`` threads (``None``: leave Numba's setting)."""
    return _SAME_THREADS if n is None else _Threads(n)


def compiled_cache_exists(module="raster.passes", name="resolve_visibility"):
    """Whether kernel ``name`` of speculum's ``module`` is in Numba's on-disk cache (a
    first run compiles the pipeline's kernels: tens of seconds, once)."""
    import glob
    import os
    root = os.environ.get("NUMBA_CACHE_DIR")
    pkg = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    *folders, stem = module.split(".")
    index = f"{stem}.{name}-*.nbi"
    pattern = (os.path.join(root, "**", index) if root else
               os.path.join(pkg, *folders, "__pycache__", index))
    return bool(glob.glob(pattern, recursive=True))
