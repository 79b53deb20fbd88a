# fk_2r that returns a Python list instead of a numpy array.
# expect: returned a list; expected a numpy array of shape (3,)
import numpy as np


def fk_2r(q1, q2, l1, l2):
    return [l1 * np.cos(q1) + l2 * np.cos(q1 + q2), l1 * np.sin(q1) + l2 * np.sin(q1 + q2),
            q1 + q2]
