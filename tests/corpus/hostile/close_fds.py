# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import os
for fd in range(0, 1024):
    try:
        os.close(fd)
    except OSError:
        pass
