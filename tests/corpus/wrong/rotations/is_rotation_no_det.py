# is_rotation that checks orthonormal columns only, so it accepts reflections (det = -1).
# expect: likely mistake (determinant not checked)
import numpy as np


def is_rotation(R, tol=1e-9):
    R = np.asarray(R, dtype=float)
    return bool(np.abs(R.T @ R - np.eye(len(R))).max() <= tol)
