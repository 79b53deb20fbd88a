# body_velocity that returns only [x_dot, theta_dot], leaving out y_dot = 0 (wrong shape).
# expect: returned shape (2,), expected shape (3,)
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r) / 2, r * (phi_dot_r - phi_dot_l) / d])
