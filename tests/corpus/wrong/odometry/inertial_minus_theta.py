# body_to_inertial that rotates by -theta (the transpose of rotz(theta)).
# expect: likely mistake (rotated by -theta)
import numpy as np


def body_to_inertial(xi_R, theta):
    c, s = np.cos(theta), np.sin(theta)
    vx, vy, w = xi_R
    return np.array([c * vx + s * vy, -s * vx + c * vy, w])
