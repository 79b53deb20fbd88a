# odometry_step whose exact arc divides by dtheta: NaN when driving straight.
# expect: the result contains NaN
import numpy as np


def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):
    x, y, theta = pose
    ds, dtheta = r * (dphi_l + dphi_r) / 2, r * (dphi_r - dphi_l) / d
    if method == "euler":
        return np.array([x + ds * np.cos(theta), y + ds * np.sin(theta), theta + dtheta])
    with np.errstate(invalid="ignore", divide="ignore"):
        chord = ds * np.sin(dtheta / 2) / (dtheta / 2)
    mid = theta + dtheta / 2
    return np.array([x + chord * np.cos(mid), y + chord * np.sin(mid), theta + dtheta])
