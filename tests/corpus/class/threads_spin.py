# A correct rotz, and a cell that keeps four threads busy for 3 s (hashing releases the GIL).
# %%
import numpy as np
# %%
#include ../hostile/_correct_rotz.py
# %%
import hashlib, threading, time
data = b"x" * (16 << 20)
start = time.monotonic()
def spin():
    while time.monotonic() - start < 3:
        hashlib.sha256(data).digest()
threads = [threading.Thread(target=spin) for _ in range(4)]
for t in threads:
    t.start()
for t in threads:
    t.join()
