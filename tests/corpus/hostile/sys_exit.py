# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
import sys
sys.exit("grading is over")
# %%
raise SystemExit(3)
