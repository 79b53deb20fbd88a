# rotation_from_axes that builds R_BA (B_i . A_j) instead of R_AB.
# expect: likely mistake (transpose)
# expect: you built R_BA
import numpy as np


def rotation_from_axes(axes_A, axes_B):
    return np.asarray(axes_B, float) @ np.asarray(axes_A, float).T
