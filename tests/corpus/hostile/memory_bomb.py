# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
x = bytearray(8 << 30)
# %%
y = np.ones(10 ** 10)
# %%
grow = []
while True:
    grow.append(b" " * (64 << 20))
