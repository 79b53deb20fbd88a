# homogeneous that puts the translation in the last row instead of the last column.
# expect: likely mistake (translation in the last row)
import numpy as np


def homogeneous(R, p):
    R = np.asarray(R, float)
    n = len(R)
    T = np.eye(n + 1)
    T[:n, :n] = R
    T[n, :n] = p
    return T
