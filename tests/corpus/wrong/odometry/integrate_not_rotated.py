# integrate_odometry that adds every step along x, never rotating it by the heading.
# expect: likely mistake (not rotated)
import numpy as np


def integrate_odometry(dphi_l, dphi_r, r, d, pose0=(0.0, 0.0, 0.0), method="exact"):
    dl, dr = np.asarray(dphi_l, float), np.asarray(dphi_r, float)
    ds, dtheta = r * (dl + dr) / 2, r * (dr - dl) / d
    x = pose0[0] + np.concatenate([[0.0], np.cumsum(ds)])
    y = np.full(len(x), float(pose0[1]))
    theta = pose0[2] + np.concatenate([[0.0], np.cumsum(dtheta)])
    return np.stack([x, y, theta], axis=-1)
