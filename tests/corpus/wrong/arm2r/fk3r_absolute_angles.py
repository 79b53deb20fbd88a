# fk_3r that points each link along its own joint angle, as if the joints did not add up.
# expect: likely mistake (joint angles as link directions)
# expect: a joint turns everything after it
import numpy as np


def fk_3r(q1, q2, q3, l1, l2, l3):
    px = l1 * np.cos(q1) + l2 * np.cos(q2) + l3 * np.cos(q3)
    py = l1 * np.sin(q1) + l2 * np.sin(q2) + l3 * np.sin(q3)
    return np.stack(np.broadcast_arrays(px, py, q3), axis=-1)
