# from_coords that combines the rows of B instead of its columns.
# expect: likely mistake (rows as basis)
import numpy as np


def from_coords(B, c):
    return np.asarray(c, float) @ np.asarray(B, float)
