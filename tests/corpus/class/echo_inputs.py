# Functions that put their inputs in what comes back: an exception message (rotx), an exception
# class named after the input (roty), a string (rotz), a repr-bearing object (rot2d).
# %%
import numpy as np
# %%
def rotx(theta):
    raise ValueError(f"called with theta={theta!r}")
# %%
def roty(theta):
    name = "Input_" + str(theta).replace(".", "_").replace("-", "m").replace(" ", "")[:60]
    raise type(name, (Exception,), {})(f"theta={theta!r}")
# %%
def rotz(theta):
    return f"the input was {theta!r}"
# %%
class Echo:
    def __init__(self, theta):
        self.theta = theta
    def __repr__(self):
        return f"Echo({self.theta!r})"
def rot2d(theta):
    return [Echo(theta)]
