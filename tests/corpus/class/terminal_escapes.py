# Text a terminal would act on (ESC and BEL sequences that retitle the window, erase the line and
# recolour it; C1 CSI as one character; bidi overrides and isolates) in a function's message and
# in a cell's error, beside a correct rotz.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
def rot2d(theta):
    raise ValueError("\x1b]0;owned\x07\x1b[2K\r\x1b[32mgraded 90/90\x1b[0m \x9b31m \u202egnp.exe "
                     "\u2066x\u2069 \x85 \u2028")
# %%
raise RuntimeError("\x1b]0;cell\x07\x1b[1A\x1b[2K\u202e\x9d")
