# invert_transform that transposes the whole 4x4 matrix.
# expect: likely mistake (transposed the whole matrix)
import numpy as np


def invert_transform(T):
    return np.asarray(T, float).T
