# world_to_camera with the inverses in the wrong order: inv(T_WR) @ inv(T_RC).
# expect: likely mistake (inverses in the wrong order)
import numpy as np


def world_to_camera(T_WR, T_RC, p_W):
    T = np.linalg.inv(np.asarray(T_WR, float)) @ np.linalg.inv(np.asarray(T_RC, float))
    return np.asarray(p_W, float) @ T[:3, :3].T + T[:3, 3]
