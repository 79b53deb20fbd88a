# body_velocity with the left and right wheels swapped: it turns the wrong way.
# expect: likely mistake (turn sign)
# expect: the wheels swapped, or the difference taken the other way round
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r) / 2, 0.0, r * (phi_dot_l - phi_dot_r) / d])
