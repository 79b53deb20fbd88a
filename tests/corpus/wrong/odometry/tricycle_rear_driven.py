# tricycle_velocity with the rear-driven car's formulas: the front wheel's speed taken as v.
# expect: likely mistake (rear-driven formula)
# expect: only part of its speed is along the robot's x axis
import numpy as np


def tricycle_velocity(v_front, alpha, L):
    if np.any(np.asarray(L) <= 0):
        raise ValueError("L must be positive")
    v_front, alpha = np.broadcast_arrays(np.asarray(v_front, float), np.asarray(alpha, float))
    return np.stack([v_front, v_front * np.tan(alpha) / L], axis=-1)
