# angle_practice in degrees, and the axis taken from the antisymmetric part without dividing by its length.
# expect: angle_practice: 74.4845 is not the answer
# expect: likely mistake (degrees)
# expect: likely mistake (axis not normalised)
import numpy as np

R0 = np.array([[ 0.805663,  0.592342,  0.006220],
               [-0.233565,  0.327295, -0.915601],
               [-0.544384,  0.736213,  0.402040]])
angle_practice = 74.4845
axis_practice = [(R0[2, 1] - R0[1, 2]) / 2, (R0[0, 2] - R0[2, 0]) / 2, (R0[1, 0] - R0[0, 1]) / 2]
