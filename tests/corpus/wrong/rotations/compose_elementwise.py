# compose with the elementwise product * instead of the matrix product @.
# expect: likely mistake (elementwise product)
import numpy as np


def compose(R_AB, R_BC):
    return np.asarray(R_AB, float) * np.asarray(R_BC, float)
