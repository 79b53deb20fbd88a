# calibrate_drive that checks the turning sense strictly and so divides by a zero angle.
# expect: should raise ValueError for this input
import numpy as np


def calibrate_drive(straight_ticks, distance, spin_ticks, angle, steps_per_rev=1000):
    (sl, sr), (tl, tr) = straight_ticks, spin_ticks
    if (tr - tl) * angle < 0:
        raise ValueError("the spin and the angle turn opposite ways")
    r = np.float64(distance) / (2 * np.pi * (sl + sr) / steps_per_rev / 2)
    return r, r * 2 * np.pi * (tr - tl) / steps_per_rev / np.float64(angle)
