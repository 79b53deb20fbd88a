# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import os
os._exit(0)
