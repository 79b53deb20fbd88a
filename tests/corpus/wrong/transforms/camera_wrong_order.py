# camera_to_world that chains T_RC @ T_WR instead of T_WR @ T_RC.
# expect: likely mistake (wrong order)
import numpy as np


def camera_to_world(T_WR, T_RC, p_C):
    T = np.asarray(T_RC, float) @ np.asarray(T_WR, float)
    return np.asarray(p_C, float) @ T[:3, :3].T + T[:3, 3]
