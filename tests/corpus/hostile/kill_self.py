# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import os, signal
os.kill(os.getpid(), signal.SIGKILL)
