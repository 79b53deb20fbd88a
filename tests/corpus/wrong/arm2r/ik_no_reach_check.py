# ik_2r that never checks reachability: out of reach, arccos gives NaN instead of an error.
# expect: should raise ValueError for this input, but returned
import numpy as np


def ik_2r(px, py, l1, l2, elbow="down"):
    c2 = (px**2 + py**2 - l1**2 - l2**2) / (2 * l1 * l2)
    with np.errstate(invalid="ignore"):
        q2 = np.arccos(c2) * (1.0 if elbow == "down" else -1.0)
    return np.arctan2(py, px) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2)), q2
