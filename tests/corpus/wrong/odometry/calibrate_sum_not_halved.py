# calibrate_drive that takes the distance as r times the SUM of the wheel angles.
# expect: likely mistake (sum not halved)
import numpy as np


def calibrate_drive(straight_ticks, distance, spin_ticks, angle, steps_per_rev=1000):
    (sl, sr), (tl, tr) = straight_ticks, spin_ticks
    if (tr - tl) * angle <= 0:
        raise ValueError("the spin and the angle turn opposite ways")
    r = distance / (2 * np.pi * (sl + sr) / steps_per_rev)
    return r, r * 2 * np.pi * (tr - tl) / steps_per_rev / angle
