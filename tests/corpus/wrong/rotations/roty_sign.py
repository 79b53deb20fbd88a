# roty copied from the rotx/rotz pattern: the angle comes out with the opposite sign.
# expect: the angle with the opposite sign
import numpy as np


def roty(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
