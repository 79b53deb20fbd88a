# A correct rotz; rotx raises a ValueError whose message holds a lone surrogate, and so does a cell.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
def rotx(theta):
    raise ValueError("bad angle \ud800 here")
# %%
raise RuntimeError("a lone surrogate \udcff in a cell error")
