# to_coords that multiplies by B instead of B^T.
# expect: likely mistake (no transpose)
import numpy as np


def to_coords(B, p):
    return np.asarray(B, float) @ np.asarray(p, float)
