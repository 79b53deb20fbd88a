# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
def rotx(theta):
    while True:
        pass
# %%
def roty(theta):
    import re
    return re.match(r"(x+x+)+y", "x" * 60)
