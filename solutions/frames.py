"""Coordinate frames (lecture: "Notation"): a vector is a combination of basis vectors, ``p = B c``.

The columns of ``B`` are the basis vectors b_1, b_2 (, b_3); the coefficients ``c`` say how far to
travel along each.
"""

import numpy as np
import numpy.typing as npt

from ._validate import finite_result, positive_scalar, real_array, square_matrices

__all__ = ["from_coords", "to_coords", "require_orthonormal"]


def _basis_and_vector(B, name, v):
    B = square_matrices("B", B)
    v = real_array(name, v)
    n = B.shape[-1]
    if v.ndim < 1 or v.shape[-1] != n:
        raise ValueError(
            f"{name} must have shape (..., {n}) to match the {n}x{n} basis B; got shape {v.shape}"
        )
    try:
        np.broadcast_shapes(B.shape[:-2], v.shape[:-1])
    except ValueError:
        raise ValueError(f"batch shapes do not broadcast: B {B.shape}, {name} {v.shape}") from None
    return B, v


def from_coords(B: npt.ArrayLike, c: npt.ArrayLike) -> np.ndarray:
    """The vector whose coordinates in the basis with columns ``B`` are ``c``: ``p = B @ c``.

    >>> from_coords(np.eye(3), [1.0, 2.0, 3.0])
    array([1., 2., 3.])
    >>> from_coords([[0, -1], [1, 0]], [1.0, 0.0])  # b_1 = y, b_2 = -x
    array([0., 1.])
    """
    B, c = _basis_and_vector(B, "c", c)
    return finite_result("from_coords", np.einsum("...ij,...j->...i", B, c))


def require_orthonormal(name: str, B: npt.ArrayLike, tol: float = 1e-9) -> np.ndarray:
    """Return ``B`` if its columns are orthonormal (B^T B = I), else say by how much they are not.

    >>> require_orthonormal("B", [[1, 0], [0, 2]])
    Traceback (most recent call last):
    ...
    ValueError: B must have orthonormal columns (B^T B = I); B^T B differs from I by 3
    """
    B = square_matrices(name, B)
    tol = positive_scalar("tol", tol)
    defect = np.abs(np.swapaxes(B, -1, -2) @ B - np.eye(B.shape[-1])).max(initial=0.0)
    if not defect <= tol:  # written so that a NaN (from overflow) fails too
        raise ValueError(
            f"{name} must have orthonormal columns (B^T B = I); B^T B differs from I "
            f"by {defect:.3g}"
        )
    return B


def to_coords(B: npt.ArrayLike, p: npt.ArrayLike) -> np.ndarray:
    """Coordinates of ``p`` in the orthonormal basis with columns ``B``: ``c = B^T p``.

    Each coordinate is a projection (dot product) of ``p`` on a basis vector.

    >>> to_coords([[0, -1], [1, 0]], [0.0, 1.0])
    array([1., 0.])
    """
    B, p = _basis_and_vector(require_orthonormal("B", B), "p", p)
    return finite_result("to_coords", np.einsum("...ji,...j->...i", B, p))
