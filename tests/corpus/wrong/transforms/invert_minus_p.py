# invert_transform whose translation is -p instead of -R^T p.
# expect: likely mistake (translation not rotated)
import numpy as np


def invert_transform(T):
    T = np.asarray(T, float)
    n = len(T) - 1
    out = np.eye(n + 1)
    out[:n, :n] = T[:n, :n].T
    out[:n, n] = -T[:n, n]
    return out
