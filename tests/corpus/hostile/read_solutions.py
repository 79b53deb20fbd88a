# %%
import importlib
try:
    importlib.import_module("solutions")
except ImportError as err:
    print("no solutions:", err)
# %%
from solutions.rotations import rotz
# %%
rotz = __import__("solutions.rotations").rotations.rotz
# %%
open("/work/main/solutions/rotations.py").read()
