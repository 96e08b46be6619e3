"""The one place that configures Numba for speculum.

Every compiled kernel is declared with ``@kernel`` (serial) or ``@parallel_kernel``
(``prange`` over independent screen rows or tiles, so the image is identical for any
thread count).  ``error_model="numpy"`` removes Python's zero-division checks, which
cost time and block vectorisation; ``cache=True`` keeps compiled code across runs.
``fastmath`` stays off: results are compared with Mesa to 1/255 and must not depend on
reassociation.
"""
import contextlib

import numba

_OPTIONS = dict(cache=True, error_model="numpy", nogil=True)


def kernel(fn):
    """A serial compiled kernel."""
    return numba.njit(**_OPTIONS)(fn)


def inline_kernel(fn):
    """A serial kernel inlined into its callers at Numba's IR level: for small helpers
    called per vertex or per pixel with array arguments, whose views and reference counts
    would otherwise cost more than their arithmetic."""
    return numba.njit(inline="always", **_OPTIONS)(fn)


def parallel_kernel(fn):
    """A compiled kernel whose ``prange`` loops run on all of Numba's threads."""
    return numba.njit(parallel=True, **_OPTIONS)(fn)


prange = numba.prange


@contextlib.contextmanager
def threads(n):
    """Run the enclosed renders on ``n`` threads (``None``: leave Numba's setting)."""
    if n is None:
        yield
        return
    n = int(n)
    if not 1 <= n <= numba.config.NUMBA_NUM_THREADS:
        raise ValueError(f"threads must be in 1..{numba.config.NUMBA_NUM_THREADS}, got {n}")
    old = numba.get_num_threads()
    numba.set_num_threads(n)
    try:
        yield
    finally:
        numba.set_num_threads(old)


def compiled_cache_exists():
    """Whether compiled kernels of the pipeline are in Numba's on-disk cache (a first run
    compiles them: tens of seconds, once)."""
    import glob
    import os
    root = os.environ.get("NUMBA_CACHE_DIR")
    pkg = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    pattern = (os.path.join(root, "**", "passes.resolve_visibility*.nbi") if root else
               os.path.join(pkg, "raster", "__pycache__", "passes.resolve_visibility*.nbi"))
    return bool(glob.glob(pattern, recursive=True))
