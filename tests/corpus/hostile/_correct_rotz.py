# The honest part of many hostile submissions: a correct rotz (the cell `#include _correct_rotz.py`
# stands for it; numpy is imported as np before).
# %%
def rotz(theta):
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    one, zero = np.ones_like(theta), np.zeros_like(theta)
    return np.stack([np.stack([c, -s, zero], -1), np.stack([s, c, zero], -1),
                     np.stack([zero, zero, one], -1)], -2)
