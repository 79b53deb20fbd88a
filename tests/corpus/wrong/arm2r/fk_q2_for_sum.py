# fk_2r that points the second link along q2 instead of q1 + q2.
# expect: likely mistake (q2 for q1 + q2)
# expect: a joint turns everything after it
import numpy as np


def fk_2r(q1, q2, l1, l2):
    px = l1 * np.cos(q1) + l2 * np.cos(q2)
    py = l1 * np.sin(q1) + l2 * np.sin(q2)
    return np.array([px, py, q1 + q2])
