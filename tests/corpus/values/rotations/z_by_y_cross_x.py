# R_AB_practice whose third axis came from y × x.
# expect: likely mistake (z = y × x)
import numpy as np

x_B, y_B = np.array([0, 1, 0]), np.array([0, 0, -1])
R_AB_practice = np.column_stack([x_B, y_B, np.cross(y_B, x_B)])
