# body_to_inertial that returns the body velocity as it is, not rotated into the inertial frame.
# expect: likely mistake (not rotated)
# expect: the answer needs it in the inertial frame
import numpy as np


def body_to_inertial(xi_R, theta):
    return np.array(xi_R, dtype=float)
