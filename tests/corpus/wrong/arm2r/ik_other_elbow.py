# ik_2r that returns the elbow-up branch when elbow="down" is asked for (and the reverse).
# expect: likely mistake (other elbow)
import numpy as np


def ik_2r(px, py, l1, l2, elbow="down"):
    c2 = (px**2 + py**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if abs(c2) > 1:
        raise ValueError("target out of reach")
    s2 = np.sqrt(1 - c2**2) * (-1.0 if elbow == "down" else 1.0)
    q2 = np.arctan2(s2, c2)
    return np.arctan2(py, px) - np.arctan2(l2 * s2, l1 + l2 * c2), q2
