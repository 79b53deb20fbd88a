# body_to_inertial with sin and cos swapped (once called "not rotated": right at theta = pi/2 only).
# expect: likely mistake (sin and cos swapped)
# expect: the cosine goes on the diagonal
import numpy as np


def body_to_inertial(xi_R, theta):
    xi_R = np.asarray(xi_R, float)
    c, s = np.sin(theta), np.cos(theta)
    return np.array([c * xi_R[0] - s * xi_R[1], s * xi_R[0] + c * xi_R[1], xi_R[2]])
