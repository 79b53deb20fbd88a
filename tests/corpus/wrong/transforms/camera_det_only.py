# camera_to_world that refuses a reflection (det < 0) but not a scaled or sheared block.
# expect: should raise ValueError for this input
import numpy as np


def camera_to_world(T_WR, T_RC, p_C):
    T_WR, T_RC = np.asarray(T_WR, float), np.asarray(T_RC, float)
    if np.linalg.det(T_RC[:3, :3]) < 0:
        raise ValueError("the rotation block of T_RC is a reflection")
    T = T_WR @ T_RC
    return np.asarray(p_C, float) @ T[:3, :3].T + T[:3, 3]
