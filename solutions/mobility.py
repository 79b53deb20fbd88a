"""Degrees of freedom of a mechanism (Grübler's formula), open chains and closed chains alike.

A mechanism of ``N`` bodies (the ground counts as one) joined by ``J`` joints, joint ``i`` leaving
``f_i`` freedoms, moves in a space whose free rigid body has ``m`` DoF (3 in the plane, 6 in space):

    dof = m (N - 1 - J) + sum(f_i)

Every body but the ground brings ``m`` freedoms, every joint removes the ``m - f_i`` it forbids.
The count holds when the joints' constraints are independent (not for special geometry such as a
parallelogram's).
"""

import numpy as np

__all__ = ["grubler"]

FREEDOMS = {"R": 1, "P": 1, "U": 2, "C": 2, "S": 3}
"""Freedoms of a joint: revolute, prismatic, universal, cylindrical, spherical."""

SPACE = {"planar": 3, "spatial": 6}


def grubler(space, bodies, joints):
    """DoF of a mechanism in ``space`` ("planar" or "spatial") of ``bodies`` bodies, the ground
    included, and ``joints`` (a string of joint letters, one per joint: "RRRR").

    >>> grubler("planar", 4, "RRRR")  # a four-bar linkage
    1
    >>> grubler("planar", 3, "RRR")   # a triangle: a structure
    0
    """
    if not isinstance(space, str) or space not in SPACE:
        raise ValueError(f"space must be 'planar' or 'spatial'; got {space!r}")
    if isinstance(bodies, bool) or not isinstance(bodies, (int, np.integer)) or bodies < 1:
        raise ValueError(
            f"bodies must be a whole number >= 1 (the ground included); got {bodies!r}"
        )
    if not isinstance(joints, str) or set(joints) - set(FREEDOMS):
        raise ValueError(
            f"joints must be a string of joint letters {', '.join(FREEDOMS)}; got {joints!r}"
        )
    m = SPACE[space]
    return int(m * (bodies - 1 - len(joints)) + sum(FREEDOMS[j] for j in joints))
