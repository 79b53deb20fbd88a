# fk_scara whose quill moves the tool up: the prismatic joint's travel added to the height.
# expect: likely mistake (quill sign)
import numpy as np


def fk_scara(q1, q2, d3, q4, a1, a2, h):
    if np.any(np.asarray(a1) <= 0) or np.any(np.asarray(a2) <= 0):
        raise ValueError("link lengths must be positive")
    q1, q2, d3, q4 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (q1, q2, d3, q4)))
    c, s = np.cos(q1 + q2 + q4), np.sin(q1 + q2 + q4)
    T = np.zeros(q1.shape + (4, 4))
    T[..., 0, 0], T[..., 0, 1], T[..., 1, 0], T[..., 1, 1] = c, -s, s, c
    T[..., 2, 2] = T[..., 3, 3] = 1.0
    T[..., 0, 3] = a1 * np.cos(q1) + a2 * np.cos(q1 + q2)
    T[..., 1, 3] = a1 * np.sin(q1) + a2 * np.sin(q1 + q2)
    T[..., 2, 3] = h + d3
    return T
