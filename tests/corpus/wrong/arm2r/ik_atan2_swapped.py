# ik_2r with the arguments of the first atan2 swapped: the direction of the target is wrong.
# expect: likely mistake (atan2 arguments swapped)
# expect: np.arctan2 takes (y, x)
import numpy as np


def ik_2r(px, py, l1, l2, elbow="down"):
    c2 = (px**2 + py**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if np.any(np.abs(c2) > 1 + 1e-12):
        raise ValueError("target out of reach")
    c2 = np.clip(c2, -1.0, 1.0)
    s2 = np.sqrt(1 - c2**2) * (1.0 if elbow == "down" else -1.0)
    q2 = np.arctan2(s2, c2)
    q1 = np.arctan2(px, py) - np.arctan2(l2 * s2, l1 + l2 * c2)
    return q1, q2
