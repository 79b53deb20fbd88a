# R_sequence_practice with every turn multiplied on the left, as if all were about the room's axes.
# expect: likely mistake (every turn about the fixed axes)
import numpy as np

Rx = np.array([[1, 0, 0], [0, -1, 0], [0, 0, -1]])  # 180° about x
Ry = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]])  # 90° about y
Rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])  # 90° about z
R_sequence_practice = Rx @ Rz @ Ry
