# body_velocity that uses half the axle length (d / 2) where the full d belongs.
# expect: likely mistake (half axle)
# expect: d is the full distance between the wheels
import numpy as np


def body_velocity(phi_dot_l, phi_dot_r, r, d):
    return np.array([r * (phi_dot_l + phi_dot_r) / 2, 0.0, r * (phi_dot_r - phi_dot_l) / (d / 2)])
