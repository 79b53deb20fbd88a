# body_velocity without the 1/2: the sum of the wheel speeds, not their mean.
# expect: likely mistake (missing 1/2)
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r), 0.0, r * (phi_dot_r - phi_dot_l) / d])
