"""Batch kernels that fill their output one cache-sized block of items at a time.

A kernel that writes several entries per item (nine for a 3x3 matrix per angle) makes one pass
over its output per entry. Over a large batch each pass goes out to main memory; over a block of
a few thousand items it stays in the cache. Elementwise results do not depend on the blocking.
See ``benchmarks/solutions_kernels.py`` for what this buys.
"""

import numpy as np

BLOCK = 8192
"""Items per block: the block's output and temporaries (a few hundred KB) stay in the L2 cache."""


def blockwise(fill, item_shape, *args, block=BLOCK):
    """Array of shape ``batch + item_shape``, filled by ``fill(out_block, *arg_blocks)``.

    ``args`` are arrays of one common (already broadcast) batch shape; ``fill`` gets 1-D blocks of
    them and the matching ``(n,) + item_shape`` block of the output, which it must fill entirely.

    >>> def fill(out, x):
    ...     out[:, 0] = x
    ...     out[:, 1] = 2 * x
    >>> blockwise(fill, (2,), np.arange(5.0), block=2)[:, 1].tolist()
    [0.0, 2.0, 4.0, 6.0, 8.0]
    """
    item_shape = tuple(item_shape)
    out = np.empty(args[0].shape + item_shape)
    items = out.reshape((-1,) + item_shape)
    flat = [a.reshape(-1) for a in args]  # views where possible: no copy of a broadcast 1-D input
    for start in range(0, items.shape[0], block):
        part = slice(start, start + block)
        fill(items[part], *(a[part] for a in flat))
    return out
