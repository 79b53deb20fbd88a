# ik_3r that finds the wrist point right but returns the tool's direction phi as q3.
# expect: likely mistake (q3 = phi)
import numpy as np


def ik_3r(px, py, phi, l1, l2, l3, elbow="down"):
    px, py, phi = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (px, py, phi)))
    wx, wy = px - l3 * np.cos(phi), py - l3 * np.sin(phi)
    c2 = (wx**2 + wy**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if np.any(np.abs(c2) > 1 + 1e-12):
        raise ValueError("out of reach")
    s2 = np.sqrt(1 - np.clip(c2, -1, 1) ** 2) * (1.0 if elbow == "down" else -1.0)
    q2 = np.arctan2(s2, c2)
    q1 = np.arctan2(wy, wx) - np.arctan2(l2 * s2, l1 + l2 * c2)
    return np.stack([q1, q2, phi], axis=-1)
