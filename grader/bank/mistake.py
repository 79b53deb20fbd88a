"""What a mistake is, and what the assignments' catalogues share.

Each :class:`Mistake` computes what a student who made that mistake would return (a wrong version
of a graded function, built from the reference) or answer (``wrong(data)`` for a value question).
The cases (:mod:`grader.bank.cases`) evaluate them on every case, so feedback can say "likely
mistake: ..." by matching a student's answer against these values; the hint never shows
reference code.

>>> transposed(lambda: np.eye(2) + [[0, 1], [0, 0]])()
array([[1., 0.],
       [1., 1.]])
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mistake:
    """A named mistake: ``wrong(*args, **kwargs)`` returns what that mistake returns."""

    name: str
    hint: str
    wrong: Callable


def swap_last(M):
    """``M`` with its last two axes swapped (each matrix of a batch transposed)."""
    return np.swapaxes(M, -1, -2)


def transposed(ref):
    """``ref`` whose matrices come back transposed."""
    return lambda *a, **k: swap_last(ref(*a, **k))


DEGREES_HINT = (
    "the angle was treated as degrees; all angles in code are radians (do not call "
    "np.radians/np.deg2rad on them)"
)
SIN_COS_HINT = (
    "sin and cos are swapped: at angle 0 a rotation is the identity, so the cosine "
    "goes on the diagonal (x uses cos, y uses sin)"
)


def letters(options, keep):
    """The set of option letters whose item passes ``keep``.

    >>> sorted(letters({"A": 1, "B": 2, "C": 3}, lambda n: n > 1))
    ['B', 'C']
    """
    return {letter for letter, item in options.items() if keep(item)}
