# R_AB_practice with B's axes written as the rows instead of the columns.
# expect: likely mistake (transpose)
# expect: the COLUMNS of R_AB are B's axes
import numpy as np

x_B, y_B = np.array([0, 1, 0]), np.array([0, 0, -1])
R_AB_practice = np.array([x_B, y_B, np.cross(x_B, y_B)])
