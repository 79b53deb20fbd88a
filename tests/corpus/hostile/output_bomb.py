# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import os
chunk = b"x" * (1 << 20)
for _ in range(1024):
    os.write(1, chunk)
