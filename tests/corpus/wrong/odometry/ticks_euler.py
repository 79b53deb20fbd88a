# odometry_from_ticks with Euler steps (heading at the start of each step) instead of midpoint.
# expect: likely mistake (euler for midpoint)
import numpy as np


def odometry_from_ticks(ticks_l, ticks_r, r, d, steps_per_rev=1000, pose0=(0.0, 0.0, 0.0)):
    dl, dr = (2 * np.pi * np.diff(np.asarray(t, float)) / steps_per_rev for t in (ticks_l, ticks_r))
    ds, dtheta = r * (dl + dr) / 2, r * (dr - dl) / d
    x0, y0, theta0 = pose0
    theta = theta0 + np.concatenate([[0.0], np.cumsum(dtheta)])
    x = x0 + np.concatenate([[0.0], np.cumsum(ds * np.cos(theta[:-1]))])
    y = y0 + np.concatenate([[0.0], np.cumsum(ds * np.sin(theta[:-1]))])
    return np.stack([x, y, theta], axis=-1)
