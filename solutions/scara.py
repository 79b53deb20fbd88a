"""The SCARA arm (RRPR): two revolute joints about vertical axes, a prismatic quill that moves
the tool down, and a revolute joint that turns the tool about the quill.

The base frame {0} has z up. With the shoulder a height ``h`` above the base frame's origin, links
``a1`` and ``a2`` in the horizontal plane, the quill's travel ``d3`` downwards and the tool's turn
``q4``, the tool frame is ``Tz(h) Rz(q1) Tx(a1) Rz(q2) Tx(a2) Tz(-d3) Rz(q4)``.
"""

import numpy as np
import numpy.typing as npt

from ._validate import broadcast, finite_result, positive_array, real_array
from .rotations import rotz
from .transforms import compose_transforms, homogeneous

__all__ = ["fk_scara"]


def fk_scara(
    q1: npt.ArrayLike,
    q2: npt.ArrayLike,
    d3: npt.ArrayLike,
    q4: npt.ArrayLike,
    a1: npt.ArrayLike,
    a2: npt.ArrayLike,
    h: npt.ArrayLike,
) -> np.ndarray:
    """The 4x4 pose ``T_0E`` of the tool of a SCARA arm; a batch gives (N, 4, 4).

    >>> fk_scara(0.0, np.pi / 2, 0.1, 0.0, 0.4, 0.3, 0.5)[:3, 3].round(12)
    array([0.4, 0.3, 0.4])
    """
    q1, q2, d3, q4, a1, a2, h = broadcast(
        q1=real_array("q1", q1),
        q2=real_array("q2", q2),
        d3=real_array("d3", d3),
        q4=real_array("q4", q4),
        a1=positive_array("a1", a1),
        a2=positive_array("a2", a2),
        h=real_array("h", h),
    )
    zero = np.zeros(q1.shape + (3,))

    def shift(axis, length):
        p = zero.copy()
        p[..., axis] = length
        return homogeneous(np.broadcast_to(np.eye(3), q1.shape + (3, 3)), p)

    def turn(angle):
        return homogeneous(rotz(angle), zero)

    return finite_result(
        "fk_scara",
        compose_transforms(
            shift(2, h), turn(q1), shift(0, a1), turn(q2), shift(0, a2), shift(2, -d3), turn(q4)
        ),
    )
