# rot2d that converts its (radian) angle with np.radians, as if it were degrees.
# expect: likely mistake (degrees)
# expect: all angles in code are radians
import numpy as np


def rot2d(theta):
    a = np.radians(theta)
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
