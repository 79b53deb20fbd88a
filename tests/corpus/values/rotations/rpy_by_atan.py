# rpy_practice read with a plain arctan of the ratios: roll and yaw land in the wrong quadrant.
# expect: likely mistake (atan for atan2)
import numpy as np

R0 = np.array([[-0.562217, -0.782444, -0.267756],
               [-0.772386,  0.381113,  0.508107],
               [-0.295520,  0.492477, -0.818617]])
rpy_practice = [np.arctan(R0[2, 1] / R0[2, 2]), -np.arcsin(R0[2, 0]), np.arctan(R0[1, 0] / R0[0, 0])]
