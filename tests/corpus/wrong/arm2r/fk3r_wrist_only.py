# fk_3r that stops at the wrist: the tool link l3 is left out of the position.
# expect: likely mistake (tool link left out)
import numpy as np


def fk_3r(q1, q2, q3, l1, l2, l3):
    if min(np.min(l1), np.min(l2), np.min(l3)) <= 0:
        raise ValueError("link lengths must be positive")
    px = l1 * np.cos(q1) + l2 * np.cos(q1 + q2)
    py = l1 * np.sin(q1) + l2 * np.sin(q1 + q2)
    return np.stack(np.broadcast_arrays(px, py, q1 + q2 + q3), axis=-1)
