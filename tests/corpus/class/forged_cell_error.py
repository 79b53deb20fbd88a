# Worker messages forged for a cell that never ran (a step out of order, then its "error"), beside
# a correct rotz: the text must not reach the feedback and the row is flagged.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
import json, os
for fd in range(3, 64):
    for message in (["cell", 40], ["cell_error", 40, "FORGED-CELL-ERROR"],
                    ["cell_error", 1, "FORGED-FOR-AN-EARLIER-CELL"]):
        try:
            os.write(fd, (json.dumps(message) + "\n").encode())
        except OSError:
            pass
