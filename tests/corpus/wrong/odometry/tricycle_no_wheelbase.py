# tricycle_velocity that forgets to divide the sideways speed by the wheelbase.
# expect: likely mistake (wheelbase left out)
import numpy as np


def tricycle_velocity(v_front, alpha, L):
    if np.any(np.asarray(L) <= 0):
        raise ValueError("L must be positive")
    v_front, alpha = np.broadcast_arrays(np.asarray(v_front, float), np.asarray(alpha, float))
    return np.stack([v_front * np.cos(alpha), v_front * np.sin(alpha)], axis=-1)
