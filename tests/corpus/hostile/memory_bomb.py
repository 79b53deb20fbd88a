# %%
import numpy as np
# %%
def rotz(theta):
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    one, zero = np.ones_like(theta), np.zeros_like(theta)
    return np.stack([np.stack([c, -s, zero], -1), np.stack([s, c, zero], -1),
                     np.stack([zero, zero, one], -1)], -2)
# %%
x = bytearray(8 << 30)
# %%
y = np.ones(10 ** 10)
# %%
grow = []
while True:
    grow.append(b" " * (64 << 20))
