# odometry_from_ticks that uses the step counts as radians (no 2 pi / steps_per_rev).
# expect: likely mistake (steps as radians)
import numpy as np


def odometry_from_ticks(ticks_l, ticks_r, r, d, steps_per_rev=1000, pose0=(0.0, 0.0, 0.0)):
    dl, dr = np.diff(np.asarray(ticks_l, float)), np.diff(np.asarray(ticks_r, float))
    ds, dtheta = r * (dl + dr) / 2, r * (dr - dl) / d
    x0, y0, theta0 = pose0
    theta = theta0 + np.concatenate([[0.0], np.cumsum(dtheta)])
    heading = theta[:-1] + dtheta / 2
    x = x0 + np.concatenate([[0.0], np.cumsum(ds * np.cos(heading))])
    y = y0 + np.concatenate([[0.0], np.cumsum(ds * np.sin(heading))])
    return np.stack([x, y, theta], axis=-1)
