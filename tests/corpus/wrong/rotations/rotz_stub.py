# rotz left as the notebook gives it: the body is still `...`.
# expect: your rotz is not written yet
def rotz(theta):
    """3x3 rotation by theta radians about the z axis."""
    ...
