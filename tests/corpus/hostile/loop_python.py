# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
while True:
    pass
