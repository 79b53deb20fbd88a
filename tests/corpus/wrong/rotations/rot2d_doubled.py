# rot2d scaled by 2 (no catalogue entry: named by the relation that holds in every case).
# expect: the result is twice the expected value
import numpy as np


def rot2d(theta):
    c, s = np.cos(theta), np.sin(theta)
    return 2 * np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
