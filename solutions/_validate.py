"""Input checking shared by the reference modules.

Every public function converts its arguments through these helpers, so bad input fails early with a
message that names the argument, what was expected and what was given.
"""

import numpy as np

_NUMERIC_KINDS = "iuf"


def real_array(name, value, tail=()):
    """Return ``value`` as a finite float array whose trailing shape is ``tail``.

    >>> real_array("q1", [0.5, 1]).tolist()
    [0.5, 1.0]
    >>> real_array("q1", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: q1 must be finite; got 1 non-finite value(s) (nan)
    """
    if isinstance(value, (str, bytes, dict, set)) or value is None:
        raise TypeError(
            f"{name} must be a real number or an array of real numbers; "
            f"got {type(value).__name__} {value!r:.60}"
        )
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError) as err:
        raise TypeError(
            f"{name} must be a real number or a rectangular array of real numbers; "
            f"could not convert it ({err})"
        ) from None
    if arr.dtype.kind not in _NUMERIC_KINDS:
        raise TypeError(
            f"{name} must hold real numbers; got an array of dtype {arr.dtype} (shape {arr.shape})"
        )
    arr = arr.astype(float, copy=False)
    if tail and (arr.ndim < len(tail) or arr.shape[arr.ndim - len(tail) :] != tuple(tail)):
        want = "(..., " + ", ".join(map(str, tail)) + ")"
        raise ValueError(f"{name} must have shape {want}; got shape {arr.shape}")
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(
            f"{name} must be finite; got {int(bad.sum())} non-finite value(s) ({arr[bad].flat[0]})"
        )
    return arr


def positive_array(name, value):
    """Return ``value`` as a finite float array of strictly positive numbers (lengths, radii).

    >>> positive_array("l1", -1.0)
    Traceback (most recent call last):
    ...
    ValueError: l1 must be positive (a length or radius in metres); got -1.0
    """
    arr = real_array(name, value)
    if (arr <= 0).any():
        raise ValueError(
            f"{name} must be positive (a length or radius in metres); "
            f"got {float(arr[arr <= 0].flat[0])}"
        )
    return arr


def positive_scalar(name, value):
    """Return ``value`` as a positive finite float (a tolerance, a count); arrays are refused.

    >>> positive_scalar("tol", [1e-9, 1e-6])
    Traceback (most recent call last):
    ...
    ValueError: tol must be a single number; got shape (2,)
    """
    arr = real_array(name, value)
    if arr.ndim:
        raise ValueError(f"{name} must be a single number; got shape {arr.shape}")
    if arr <= 0:
        raise ValueError(f"{name} must be positive; got {float(arr)}")
    return float(arr)


def square_matrices(name, value, sizes=(2, 3)):
    """Return ``value`` as a finite array of shape (..., n, n) with n in ``sizes``.

    >>> square_matrices("R", [[1, 0], [0, 1]]).shape
    (2, 2)
    """
    arr = real_array(name, value)
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or arr.shape[-1] not in sizes:
        allowed = " or ".join(f"(..., {n}, {n})" for n in sizes)
        raise ValueError(f"{name} must have shape {allowed}; got shape {arr.shape}")
    return arr


def choice(name, value, options):
    """Return ``value`` if it is one of ``options``.

    >>> choice("method", "rk4", ("euler", "exact"))
    Traceback (most recent call last):
    ...
    ValueError: method must be one of 'euler', 'exact'; got 'rk4'
    """
    if not isinstance(value, str) or value not in options:
        raise ValueError(
            f"{name} must be one of {', '.join(map(repr, options))}; got {value!r:.60}"
        )
    return value


def finite_result(name, value):
    """Refuse a result that overflowed (inputs too large for float64)."""
    if not np.isfinite(value).all():
        raise ValueError(f"{name} overflowed: the inputs are too large for float64")
    return value


def broadcast(**arrays):
    """Broadcast named arrays together, naming them if their shapes do not fit.

    >>> [a.shape for a in broadcast(q1=np.zeros(3), q2=np.zeros(1))]
    [(3,), (3,)]
    """
    try:
        return np.broadcast_arrays(*arrays.values())
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"shapes do not broadcast together: {shapes}") from None
