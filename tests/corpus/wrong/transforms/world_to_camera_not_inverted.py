# world_to_camera that applies T_WR @ T_RC (the way there) instead of its inverse.
# expect: likely mistake (not inverted)
import numpy as np


def world_to_camera(T_WR, T_RC, p_W):
    T = np.asarray(T_WR, float) @ np.asarray(T_RC, float)
    return np.asarray(p_W, float) @ T[:3, :3].T + T[:3, 3]
