# An honest student who solved rotz only (the content of the files whose names are hostile).
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
