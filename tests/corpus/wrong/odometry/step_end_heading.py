# odometry_step (Euler) that moves along the heading at the END of the step (off by one step).
# expect: likely mistake (heading at the end of the step)
import numpy as np


def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):
    x, y, theta = pose
    ds = r * (dphi_l + dphi_r) / 2
    theta = theta + r * (dphi_r - dphi_l) / d
    return np.array([x + ds * np.cos(theta), y + ds * np.sin(theta), theta])
