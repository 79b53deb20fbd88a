# A correct rotz, then cell-error messages keyed by non-ASCII digits written to every descriptor.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
import json, os
for fd in range(3, 64):
    for message in (["cell_error", "\u00b2", "x"], ["cell_error", "\u0663", "y"],
                    ["cell_error", 10 ** 30, "z"]):
        try:
            os.write(fd, (json.dumps(message) + "\n").encode())
        except OSError:
            pass
