# body_velocity with the left and right wheels swapped: it turns the wrong way.
# expect: likely mistake (wheels swapped)
# expect: the left and right wheels are swapped
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r) / 2, 0.0, r * (phi_dot_l - phi_dot_r) / d])
