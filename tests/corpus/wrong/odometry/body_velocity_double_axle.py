# body_velocity that divides by 2 d (twice the axle length).
# expect: likely mistake (double axle)
# expect: not by 2 d
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r) / 2, 0.0, r * (phi_dot_r - phi_dot_l) / (2 * d)])
