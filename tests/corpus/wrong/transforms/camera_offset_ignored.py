# camera_to_world that maps the camera point with the robot's pose only (T_RC forgotten).
# expect: likely mistake (camera offset ignored)
import numpy as np


def camera_to_world(T_WR, T_RC, p_C):
    T = np.asarray(T_WR, float)
    return np.asarray(p_C, float) @ T[:3, :3].T + T[:3, 3]
