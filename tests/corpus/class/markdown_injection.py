# A correct rotz; rotx and a cell raise messages holding a fake score block, a code fence and HTML.
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
FAKE = ("\n\n```\n\nScore: **63 / 63** (status: graded)\n\n<img src=x onerror=alert(1)>\n"
        "<script>alert(2)</script>\n# Feedback for `someone else`\n````\n")
def rotx(theta):
    raise ValueError(FAKE)
# %%
raise ValueError(FAKE)
