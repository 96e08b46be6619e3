"""Runs of equal values in a row of the visibility buffer.

The resolve passes shade a row run by run (the pixels of one face in a row share its
set-up data).  Finding where a run ends one pixel at a time is a loop-carried compare
and branch per pixel, and measured on a full-screen quad it cost twice as much as
shading the pixels; so the row is scanned in blocks, with a test the compiler
vectorises, and one pixel at a time only inside the last block.
"""
from .jit import inline_kernel

BLOCK = 16
LONG_BLOCK = 64     # once a run has outlasted a block: a large triangle's run across the row


@inline_kernel
def _block_differs(row, k, f, n):
    """Whether any of row[k:k + n] differs from f (n a constant: one vector test)."""
    blk = row[k:k + n]
    differ = 0
    for t in range(n):
        differ |= blk[t] ^ f
    return differ != 0


@inline_kernel
def run_end(row, i, f):
    """The first index k > i with row[k] != f (len(row) if none); row[i] == f.
    row: (W,) int32 (one row of face ids).

    A run that fills its first block of 16 goes on 64 at a time: on a full-screen quad's
    rows the test of 64 values took 0.38x as long per value as that of 16 (measured, 512
    rows of 512), while a dense mesh's runs, a few pixels, end in the first block."""
    W = row.shape[0]
    k = i + 1
    if k + BLOCK <= W and not _block_differs(row, k, f, BLOCK):
        k += BLOCK
        while k + LONG_BLOCK <= W and not _block_differs(row, k, f, LONG_BLOCK):
            k += LONG_BLOCK
        while k + BLOCK <= W and not _block_differs(row, k, f, BLOCK):
            k += BLOCK
    while k < W and row[k] == f:
        k += 1
    return k


@inline_kernel
def fill_run(out, n, c0, c1, c2, c3):
    """out[4 k + c] = (c0, c1, c2, c3)[c] for k < n: one colour over a run of RGBA pixels.
    out: a flat float32 view of the colour buffer from the run's first pixel (indexed
    from 0 with flat indices, a loop that vectorises)."""
    for k in range(n):
        out[4 * k], out[4 * k + 1], out[4 * k + 2], out[4 * k + 3] = c0, c1, c2, c3
