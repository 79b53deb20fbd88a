# rates_practice as J p_dot: the Jacobian applied instead of solved.
# expect: likely mistake (J instead of its inverse)
import numpy as np

q1, q2, l1, l2 = 0.5, 1.0, 1.0, 0.6
J = np.array([[-l1 * np.sin(q1) - l2 * np.sin(q1 + q2), -l2 * np.sin(q1 + q2)],
              [l1 * np.cos(q1) + l2 * np.cos(q1 + q2), l2 * np.cos(q1 + q2)]])
rates_practice = J @ [0.1, 0.0]
