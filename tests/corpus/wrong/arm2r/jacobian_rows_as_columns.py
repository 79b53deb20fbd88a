# jacobian_2r built by rows: each joint's tip velocity written as a row, not a column.
# expect: likely mistake (transpose)
import numpy as np


def jacobian_2r(q1, q2, l1, l2):
    if np.any(np.asarray(l1) <= 0) or np.any(np.asarray(l2) <= 0):
        raise ValueError("link lengths must be positive")
    q1, q2 = np.broadcast_arrays(np.asarray(q1, dtype=float), np.asarray(q2, dtype=float))
    col1 = np.stack([-l1 * np.sin(q1) - l2 * np.sin(q1 + q2), l1 * np.cos(q1) + l2 * np.cos(q1 + q2)], -1)
    col2 = np.stack([-l2 * np.sin(q1 + q2), l2 * np.cos(q1 + q2)], -1)
    return np.stack([col1, col2], axis=-2)
