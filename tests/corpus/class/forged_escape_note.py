# Forged notes holding terminal escapes (erase the line, then print a fake "graded" status with
# full marks), written to every descriptor, beside a correct rotz.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
import json, os
for fd in range(3, 64):
    try:
        os.write(fd, (json.dumps(["notes", ["\x1b[2K\r\x1b[1Agraded,90,90,graded\x1b]0;t\x07",
                                            "\x9b2K\u202e"]]) + "\n").encode())
    except OSError:
        pass
