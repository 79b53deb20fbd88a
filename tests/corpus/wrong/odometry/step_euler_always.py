# odometry_step that ignores method and always takes the Euler step.
# expect: likely mistake (euler for exact)
import numpy as np


def odometry_step(pose, dphi_l, dphi_r, r, d, method="euler"):
    x, y, theta = pose
    ds, dtheta = r * (dphi_l + dphi_r) / 2, r * (dphi_r - dphi_l) / d
    return np.array([x + ds * np.cos(theta), y + ds * np.sin(theta), theta + dtheta])
