# invert_rotation that returns the matrix unchanged (checks the input, forgets to transpose).
# expect: likely mistake (not inverted)
import numpy as np


def invert_rotation(R_AB):
    R = np.asarray(R_AB, float)
    if np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(R.shape[-1])).max() > 1e-9:
        raise ValueError("not a rotation")
    return R.copy()
