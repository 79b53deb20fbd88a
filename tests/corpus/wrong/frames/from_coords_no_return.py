# from_coords that computes the vector but forgets to return it (returns None).
# expect: returned None: did you forget the `return` statement?
import numpy as np


def from_coords(B, c):
    p = np.asarray(B, float) @ np.asarray(c, float)
