# rotz written as the passive rotation: the minus sign on the wrong sine (the transpose).
# expect: likely mistake (transpose)
# expect: the passive rotation instead of the active one
import numpy as np


def rotz(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
