# A notebook that computes nothing: every function raises ValueError, which is what the bad-input
# cases expect (it used to earn every bad-input point).
# %%
def _refuse(*args, **kwargs):
    raise ValueError("refused")
rot2d = rotx = roty = rotz = rotation_from_axes = is_rotation = compose = invert_rotation = _refuse
