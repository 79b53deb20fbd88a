# joint_positions_2r with l1 and l2 swapped.
# expect: likely mistake (l1 and l2 swapped)
# expect: l1 is the first link
import numpy as np


def joint_positions_2r(q1, q2, l1, l2):
    elbow = [l2 * np.cos(q1), l2 * np.sin(q1)]
    tip = [elbow[0] + l1 * np.cos(q1 + q2), elbow[1] + l1 * np.sin(q1 + q2)]
    return np.array([[0.0, 0.0], elbow, tip])
