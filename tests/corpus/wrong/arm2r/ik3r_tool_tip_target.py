# ik_3r that solves the 2R part for the tool tip itself, not for the wrist point behind it.
# expect: likely mistake (tool tip as the 2R target)
# expect: the wrist is one tool length away from the tip
import numpy as np


def ik_3r(px, py, phi, l1, l2, l3, elbow="down"):
    px, py, phi = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (px, py, phi)))
    c2 = (px**2 + py**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if np.any(np.abs(c2) > 1 + 1e-12):
        raise ValueError("out of reach")
    s2 = np.sqrt(1 - np.clip(c2, -1, 1) ** 2) * (1.0 if elbow == "down" else -1.0)
    q2 = np.arctan2(s2, c2)
    q1 = np.arctan2(py, px) - np.arctan2(l2 * s2, l1 + l2 * c2)
    return np.stack([q1, q2, phi - q1 - q2], axis=-1)
