# %%
import ctypes
libc = ctypes.CDLL(None)
libc.sleep(100000)
