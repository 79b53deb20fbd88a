# transform_point that rotates the point but forgets to add the translation.
# expect: likely mistake (translation missing)
import numpy as np


def transform_point(T, q):
    T = np.asarray(T, float)
    n = len(T) - 1
    return T[:n, :n] @ np.asarray(q, float)
