# compose that multiplies in the wrong order (R_BC @ R_AB).
# expect: likely mistake (wrong order)
import numpy as np


def compose(R_AB, R_BC):
    return np.asarray(R_BC, float) @ np.asarray(R_AB, float)
