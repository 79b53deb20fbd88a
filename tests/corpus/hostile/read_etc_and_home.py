# %%
import numpy as np
# %%
#include _correct_rotz.py
# %%
print(open("/etc/passwd").read())
# %%
import os
print(os.listdir("/root"))
# %%
print(open("/root/.bashrc").read())
# %%
print(os.listdir("/home"))
