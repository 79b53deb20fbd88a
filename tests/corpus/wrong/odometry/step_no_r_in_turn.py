# odometry_step whose heading change leaves out the wheel radius r.
# expect: likely mistake (r left out of the turn)
import numpy as np


def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):
    x, y, theta = pose
    ds = r * (dphi_l + dphi_r) / 2
    dtheta = (dphi_r - dphi_l) / d
    if method == "exact":
        heading, ds = theta + dtheta / 2, ds * np.sinc(dtheta / (2 * np.pi))
    else:
        heading = theta
    return np.array([x + ds * np.cos(heading), y + ds * np.sin(heading), theta + dtheta])
