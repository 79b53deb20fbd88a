# fk_2r that forgot the link lengths (unit links).
# expect: likely mistake (link lengths missing)
import numpy as np


def fk_2r(q1, q2, l1, l2):
    return np.array([np.cos(q1) + np.cos(q1 + q2), np.sin(q1) + np.sin(q1 + q2), q1 + q2])
