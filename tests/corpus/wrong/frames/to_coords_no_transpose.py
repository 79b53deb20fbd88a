# to_coords that multiplies by B instead of B^T (batches handled as the chapter says).
# expect: likely mistake (no transpose)
import numpy as np


def to_coords(B, p):
    return np.einsum("...ij,...j->...i", np.asarray(B, float), np.asarray(p, float))
