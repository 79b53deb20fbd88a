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
#include _correct_rotz.py
# %%
rotz(0.1) @ rotz(-0.1)
