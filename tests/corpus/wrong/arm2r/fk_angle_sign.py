# fk_2r with the sines negated: the arm turns clockwise for positive angles.
# expect: likely mistake (angle sign)
# expect: positive joint angles turn counter-clockwise
import numpy as np


def fk_2r(q1, q2, l1, l2):
    px = l1 * np.cos(q1) + l2 * np.cos(q1 + q2)
    py = -l1 * np.sin(q1) - l2 * np.sin(q1 + q2)
    return np.array([px, py, -(q1 + q2)])
