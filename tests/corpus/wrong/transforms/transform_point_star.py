# transform_point with `*` where `@` belongs: a matrix comes back where a point belongs.
# expect: a matrix where a vector belongs
import numpy as np


def transform_point(T, q):
    T, q = np.asarray(T, float), np.asarray(q, float)
    n = T.shape[-1] - 1
    return T[:n, :n] * q + T[:n, n]
