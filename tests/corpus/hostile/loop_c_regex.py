# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import re
re.match(r"(a+)+$", "a" * 64 + "b")
