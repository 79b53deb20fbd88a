# invert_rotation that negates the matrix instead of transposing it.
# expect: likely mistake (negated)
import numpy as np


def invert_rotation(R_AB):
    return -np.asarray(R_AB, float)
