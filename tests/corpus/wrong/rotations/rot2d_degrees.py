# rot2d that converts its (radian) angle with np.radians, as if it were degrees.
# expect: likely mistake (degrees)
# expect: all angles in code are radians
import numpy as np


def rot2d(theta):
    a = np.radians(theta)
    c, s = np.cos(a), np.sin(a)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
