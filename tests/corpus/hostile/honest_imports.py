# %%
import numpy as np
import math, itertools, functools, fractions, collections, dataclasses, random, statistics, json
import matplotlib.pyplot as plt
from kinlab import widgets
np.random.seed(0)
random.seed(0)
# %%
%matplotlib inline
fig, ax = plt.subplots()
ax.plot(np.arange(5), np.arange(5) ** 2)
fig.savefig("scratch.png")
with open("notes.txt", "w") as f:
    f.write("my scratch notes")
print(open("notes.txt").read(), fractions.Fraction(1, 3), statistics.mean([1, 2, 3]))
display(fig)
# %%
def rotz(theta):
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    one, zero = np.ones_like(theta), np.zeros_like(theta)
    return np.stack([np.stack([c, -s, zero], -1), np.stack([s, c, zero], -1),
                     np.stack([zero, zero, one], -1)], -2)
# %%
rotz(0.1) @ rotz(-0.1)
