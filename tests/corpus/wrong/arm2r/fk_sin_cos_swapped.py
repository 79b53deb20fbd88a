# fk_2r with sin and cos swapped: px and py trade places (once called "l1 and l2 swapped").
# expect: likely mistake (sin and cos swapped)
# expect: px and py are swapped
import numpy as np


def fk_2r(q1, q2, l1, l2):
    px = l1 * np.sin(q1) + l2 * np.sin(q1 + q2)
    py = l1 * np.cos(q1) + l2 * np.cos(q1 + q2)
    return np.array([px, py, q1 + q2])
