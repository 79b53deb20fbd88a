"""Reference kinematics for the course-book: the one implementation that backs every figure,
widget and expected grade. Instructor-only: never shipped to students.

Conventions (see the package modules, one per lecture part):

- SI units; radians everywhere.
- Active rotations on column vectors, right-handed frames. ``R_AB`` (the lecture's ^A_B R) maps
  coordinates in {B} to coordinates in {A}: ``p_A = R_AB @ p_B``; ``R_AB[i, j] = A_i . B_j``.
  ``T_AB`` likewise for homogeneous transforms. Compose as ``R_AC = R_AB @ R_BC``.
- Every function accepts scalars and broadcasts over arrays; a batch of N inputs gives a leading
  axis N. Bad input raises ``ValueError``/``TypeError`` naming the argument.
"""

from . import arm2r, diffdrive, frames, mobility, rotations, scara, steered, transforms

__all__ = [
    "mobility",
    "frames",
    "rotations",
    "transforms",
    "arm2r",
    "scara",
    "diffdrive",
    "steered",
]
