"""Why a wrong answer is wrong: the relation between what came back and what was expected.

Trusted feedback code (it compares, never computes kinematics). A *cause* is a transformation of
the expected value (and of values precomputed instructor-side into the case, such as the value a
named mistake gives or the value at another argument) that reproduces the student's result. A
cause is named only if it reproduces *every* failing case of the function that returned a value
of the right type and shape: a coincidence at one special input (theta = pi/2, an angle of 0)
cannot name it, because a second case contradicts it.

The causes tried, most specific first: the named mistakes of the case (catalogue and "value at
another argument"), then whole-result relations (negated, scaled by 2, 1/2, pi/180, ..., the
transpose, rows/columns/components permuted, a batch element repeated), then entry by entry
(an entry with the wrong sign, an entry holding the value of another entry, a zero where a value
belongs, a scaled entry). If none explains every failing case, :func:`diagnose` says only which
entries are wrong and which are right, which is true of every case by construction.

>>> import numpy as np
>>> case = {"function": "rot2d", "compare": {"item_ndim": 2}, "mistakes": []}
>>> want = np.array([[0.8, -0.6], [0.6, 0.8]])
>>> got = np.array([[0.8, 0.6], [0.6, 0.8]])
>>> d = diagnose([(case, got, want)])
>>> print(d.cause)
entry [0, 1] has the wrong sign (the other entries are right)
"""

import itertools
import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Diagnosis",
    "diagnose",
    "as_array",
    "component_names",
    "within",
    "difference",
    "TOLERANCE",
]

TOLERANCE = 1e-9
"""The relative and absolute tolerance of a comparison that names none: the one home of it (the
question bank's default comparison, ``grader.bank.question.TOLERANCE``, is made of it)."""

_SCALES = [
    (2.0, "twice the expected value (an extra factor 2, or a missing 1/2)"),
    (0.5, "half the expected value (a missing factor 2, or an extra 1/2)"),
    (
        math.pi / 180,
        "the expected value times pi/180 (a degree/radian conversion where none belongs)",
    ),
    (180 / math.pi, "the expected value times 180/pi (converted to degrees)"),
    (-2.0, "minus twice the expected value"),
    (-0.5, "minus half the expected value"),
]

_MAX_COMBOS = 16


def component_names(names, n):
    """Names of the ``n`` components of a result: ``names`` (the case's ``compare["components"]``,
    e.g. ``px, py, theta`` for fk_2r) if it has ``n`` of them, else ``entry 0``, ``entry 1``...

    >>> component_names(["px", "py", "theta"], 3), component_names(None, 2)
    (('px', 'py', 'theta'), ('entry 0', 'entry 1'))
    """
    names = tuple(names or ())
    return names[:n] if len(names) >= n else tuple(f"entry {i}" for i in range(n))


def within(got, want, compare):
    """Elementwise: is ``got`` within the case's tolerance of ``want`` (same shape, floats)?

    Angles (``compare["angles"]``, or the last-axis columns in ``compare["angle_index"]``) are
    compared by their wrapped difference.

    >>> within(np.array([1.0, np.pi]), np.array([1.0 + 1e-12, -np.pi]), {"angles": True})
    array([ True,  True])
    """
    rtol = compare.get("rtol", TOLERANCE)
    atol = compare.get("atol", TOLERANCE)
    with np.errstate(invalid="ignore"):
        return np.abs(difference(got, want, compare)) <= atol + rtol * np.abs(
            np.asarray(want, dtype=float)
        )


def difference(got, want, compare):
    """``got - want``, with the angles among them (see :func:`within`) wrapped to [-pi, pi)."""
    diff = np.asarray(got, dtype=float) - np.asarray(want, dtype=float)
    if compare.get("angles"):
        diff = (diff + np.pi) % (2 * np.pi) - np.pi
    for i in compare.get("angle_index", ()):
        if diff.ndim:
            diff[..., i] = (diff[..., i] + np.pi) % (2 * np.pi) - np.pi
    return diff


def _close(got, want, case):
    return bool(np.all(within(got, want, case.get("compare", {}))))


def as_array(value):
    """A float array from a decoded result: numbers, arrays, or a tuple of equal-shaped ones
    (stacked along a last axis, so ``(q1, q2)`` of shape (N,) becomes (N, 2)); else None.

    >>> as_array((np.zeros(3), np.ones(3))).shape
    (3, 2)
    """
    try:
        if isinstance(value, (tuple, list)):
            parts = [np.asarray(v, dtype=float) for v in value]
            if not parts or any(p.shape != parts[0].shape for p in parts):
                return None
            return np.stack(parts, axis=-1)
        arr = np.asarray(value)
        return arr.astype(float) if arr.dtype.kind in "biuf" else None
    except (TypeError, ValueError):
        return None


@dataclass(frozen=True)
class Diagnosis:
    """What the failing cases of one function have in common.

    ``cause``: a named cause that explains every failing case (None if there is none);
    ``kind``: ``"mistake"`` (a catalogued mistake, text is its hint), ``"relation"`` (a relation
    between result and expected value) or None; ``where``: which entries are wrong and which are
    right (always true, None if every entry is wrong)."""

    cause: str | None = None
    kind: str | None = None
    name: str | None = None
    where: str | None = None


@dataclass(frozen=True)
class _Cause:
    key: tuple
    kind: str
    name: str
    text: str
    apply: object  # (want, case) -> array or None


class _Shape:
    """Item shape and entry names of one result (batch axes first, item axes last)."""

    def __init__(self, case, want):
        k = case.get("compare", {}).get("item_ndim")
        if k is None:
            k = min(want.ndim, 2 if want.ndim >= 2 and want.shape[-1] == want.shape[-2] else 1)
        k = min(k, want.ndim)
        self.item = want.shape[want.ndim - k :] if k else ()
        compare = case.get("compare", {})
        self.components, self.rows = compare.get("components"), compare.get("rows")

    def entry(self, index):
        if len(self.item) == 1:
            return component_names(self.components, self.item[0])[index[0]]
        rows = self.rows
        if rows and len(self.item) == 2 and len(rows) == self.item[0]:
            comp = component_names(self.components, self.item[1])
            return f"the {rows[index[0]]}'s {comp[index[1]]}"
        return f"entry {list(index)}"

    def entries(self, indexes):
        return ", ".join(self.entry(i) for i in indexes)


def _mistake_value(case, name):
    for m in case.get("mistakes", ()):
        if m["name"] == name:
            return m.get("array")
    return None


def _flat_items(a, item):
    """View of ``a`` as (batch, item entries)."""
    n = int(np.prod(item)) if item else 1
    return a.reshape(-1, n)


def _whole_causes(case, shape, want):
    out = []
    for m in case.get("mistakes", ()):
        name = m["name"]
        out.append(
            _Cause(
                ("mistake", name),
                "mistake",
                name,
                m["hint"],
                lambda w, c, name=name: _mistake_value(c, name),
            )
        )
    if case.get("compare", {}).get("how") == "exact":  # True/False: only named mistakes
        return out
    if np.any(np.abs(want) > 1e-12):
        out.append(
            _Cause(
                ("scale", -1.0),
                "relation",
                "negated",
                "the result is the negative of the expected value (a sign flipped "
                "where the whole expression is built)",
                lambda w, c: -w,
            )
        )
        for k, text in _SCALES:
            out.append(
                _Cause(
                    ("scale", k),
                    "relation",
                    f"scaled by {k:.6g}",
                    f"the result is {text}",
                    lambda w, c, k=k: k * w,
                )
            )
    item = shape.item
    if len(item) == 2 and item[0] == item[1]:
        out.append(
            _Cause(
                ("transpose",),
                "relation",
                "transpose",
                "the result is the transpose of the expected matrix (rows and columns swapped)",
                lambda w, c: np.swapaxes(w, -1, -2),
            )
        )
    for axis in range(len(item)):
        n = item[axis]
        if n > 4:
            continue
        for perm in itertools.permutations(range(n)):
            moved = tuple((i, perm[i]) for i in range(n) if perm[i] != i)
            if not moved:
                continue
            out.append(_permutation(shape, axis, moved))
    for k, arg in enumerate(case.get("arg_arrays", ())):
        if arg is not None and arg.shape == want.shape:
            out.append(
                _Cause(
                    ("input", k),
                    "relation",
                    "an input returned",
                    f"the result is input number {k + 1} unchanged (the computation "
                    f"that changes it is missing, or its result is not returned)",
                    lambda w, c, k=k: (
                        c.get("arg_arrays", ())[k] if len(c.get("arg_arrays", ())) > k else None
                    ),
                )
            )
    batch = want.ndim - len(item)
    if batch >= 1 and want.shape[0] > 1:
        out.append(
            _Cause(
                ("batch-first",),
                "relation",
                "batch repeats the first element",
                "every element of the batch got the result of the first one (an "
                "index [0] where the whole batch belongs?)",
                lambda w, c: np.broadcast_to(w[:1], w.shape),
            )
        )
        out.append(
            _Cause(
                ("batch-reversed",),
                "relation",
                "batch reversed",
                "the batch comes back in reverse order",
                lambda w, c: w[::-1],
            )
        )
    return out


def _permutation(shape, axis, moved):
    """A cause: along item axis ``axis``, entry i holds what belongs in j for (i, j) in moved.
    The same cause for items of any size (2-vectors and 3-vectors alike)."""
    item = shape.item
    pos = [i for i, _ in moved]
    if len(item) == 1:
        what = component_names(shape.components, item[0])
        label = ", ".join(what[i] for i in pos)
    else:
        rows = shape.rows if axis == 0 else None
        label = ", ".join(rows[i] if rows else str(i) for i in pos)
    part = "" if len(item) == 1 else ("rows " if axis == 0 else "columns ")
    text = (
        f"{part}{label.replace(', ', ' and ')} are swapped (they hold each other's values)"
        if len(moved) == 2 and moved[0] == moved[1][::-1]
        else f"{part}{label} are in the wrong order"
    )

    def apply(w, case):
        ax = np.ndim(w) - len(item) + axis
        order = list(range(np.shape(w)[ax]))
        if max(max(i, j) for i, j in moved) >= len(order):
            return None
        for i, j in moved:
            order[i] = j
        return np.take(w, order, axis=ax)

    return _Cause(("perm", axis, moved), "relation", text, text, apply)


def _entry_options(case, shape, want, got):
    """The wrong item entries, and per wrong entry the relations that reproduce it in every
    batch element (None if some wrong entry has none)."""
    item = shape.item
    compare = case.get("compare", {})
    W = _flat_items(want, item)
    ok = _flat_items(within(got, want, compare), item).all(axis=0)
    wrong = [e for e in range(W.shape[1]) if not ok[e]]
    if not wrong:
        return wrong, None
    mistakes = [
        (m["name"], _flat_items(m["array"], item))
        for m in case.get("mistakes", ())
        if m.get("array") is not None and m["array"].shape == want.shape
    ]

    inputs = [
        (k, np.broadcast_to(a, want.shape[:-1] + a.shape[-1:]).reshape(-1, a.shape[-1]))
        for k, a in enumerate(case.get("arg_arrays", ()))
        if a is not None
        and len(item) == 1
        and a.ndim >= 1
        and a.shape[-1] <= 4
        and _broadcasts(a.shape[:-1], want.shape[:-1])
    ]

    def reproduces(e, column):
        trial = W.copy()
        trial[:, e] = column
        return bool(_flat_items(within(got, trial.reshape(want.shape), compare), item)[:, e].all())

    options = {}
    for e in wrong:
        opts = []
        if reproduces(e, -W[:, e]):
            opts.append(("neg", None))
        for f in range(W.shape[1]):
            if f != e and reproduces(e, W[:, f]):
                opts.append(("copy", f))
            elif f != e and reproduces(e, -W[:, f]):
                opts.append(("negcopy", f))
        if reproduces(e, 0.0):
            opts.append(("zero", None))
        for k, _ in _SCALES[:4]:
            if reproduces(e, k * W[:, e]):
                opts.append(("scale", k))
        for name, arr in mistakes:
            if reproduces(e, arr[:, e]):
                opts.append(("mistake", name))
        for k, arg in inputs:
            for f in range(arg.shape[1]):
                if reproduces(e, arg[:, f]):
                    opts.append(("input", (k, f)))
        if not opts:
            return wrong, None
        options[e] = opts[:2]
    return wrong, options


def _broadcasts(a, b):
    try:
        return np.broadcast_shapes(a, b) == tuple(b)
    except ValueError:
        return False


def _entry_cause(shape, combo, n_entries):
    """A cause that changes the entries of ``combo`` ({entry: (relation, arg)}) only."""
    idx = list(np.ndindex(*shape.item)) if shape.item else [()]
    parts = []
    for e, (rel, arg) in combo.items():
        name = shape.entry(idx[e])
        if rel == "neg":
            parts.append(f"{name} has the wrong sign")
        elif rel == "copy":
            parts.append(f"{name} holds the value that belongs in {shape.entry(idx[arg])}")
        elif rel == "negcopy":
            parts.append(f"{name} holds minus the value that belongs in {shape.entry(idx[arg])}")
        elif rel == "zero":
            parts.append(f"{name} is 0 (a term left out?)")
        elif rel == "scale":
            parts.append(f"{name} is {arg:.6g} times its expected value")
        elif rel == "input":
            parts.append(
                f"{name} holds entry {arg[1]} of input number {arg[0] + 1} (an index slip?)"
            )
        else:
            parts.append(f"{name} is what the mistake '{arg}' gives")
    rest = " (the other entries are right)" if len(combo) < n_entries else ""
    text = "; ".join(parts) + rest

    def apply(w, case):
        item = shape.item
        out = _flat_items(np.array(w, dtype=float), item).copy()
        src = _flat_items(np.asarray(w, dtype=float), item)
        for e, (rel, arg) in combo.items():
            if rel == "neg":
                out[:, e] = -src[:, e]
            elif rel == "copy":
                out[:, e] = src[:, arg]
            elif rel == "negcopy":
                out[:, e] = -src[:, arg]
            elif rel == "zero":
                out[:, e] = 0.0
            elif rel == "scale":
                out[:, e] = arg * src[:, e]
            elif rel == "input":
                args = case.get("arg_arrays", ())
                a = args[arg[0]] if len(args) > arg[0] else None
                if a is None or not _broadcasts(a.shape[:-1], np.shape(w)[:-1]):
                    return None
                full = np.broadcast_to(a, np.shape(w)[:-1] + a.shape[-1:])
                if full.shape[-1] <= arg[1]:
                    return None
                out[:, e] = full.reshape(-1, full.shape[-1])[:, arg[1]]
            else:
                m = _mistake_value(case, arg)
                if m is None or m.shape != np.shape(w):
                    return None
                out[:, e] = _flat_items(m, item)[:, e]
        return out.reshape(np.shape(w))

    return _Cause(("entries", tuple(sorted(combo.items()))), "relation", text, text, apply)


def _candidates(case, shape, want, got):
    """(wrong entries, causes) that one failing case suggests, most specific first."""
    found = _whole_causes(case, shape, want)
    wrong, options = _entry_options(case, shape, want, got)
    if case.get("compare", {}).get("how") == "exact":
        options = None
    n = int(np.prod(shape.item)) if shape.item else 1
    if options:
        keys = list(options)
        for combo in itertools.islice(itertools.product(*(options[k] for k in keys)), _MAX_COMBOS):
            found.append(_entry_cause(shape, dict(zip(keys, combo)), n))
    return wrong, found


def _steps(a, case, mode):
    """The changes that make up a result: result - first input ("pose + step"), or the
    differences of consecutive rows ("cumulative")."""
    if mode == "pose + step":
        return np.asarray(a, dtype=float) - case["arg_arrays"][0]
    return np.diff(np.asarray(a, dtype=float), axis=0)


def _step_view(case, got, want):
    """(got, want) as steps if the case says how its result is built from steps, else None."""
    mode = case.get("compare", {}).get("steps")
    args = case.get("arg_arrays") or [None]
    if mode == "pose + step" and args[0] is not None and args[0].shape[-1:] == want.shape[-1:]:
        try:
            return _steps(got, case, mode), _steps(want, case, mode)
        except ValueError:
            return None
    if (
        mode == "cumulative"
        and want.ndim == 2
        and want.shape[0] > 1
        and _close(got[:1], want[:1], case)
    ):
        return _steps(got, case, mode), _steps(want, case, mode)
    return None


def _on_steps(cause, mode):
    """A cause found on the steps, as a cause on the result."""
    what = "the step (the change of the pose)" if mode == "pose + step" else "each step"

    def apply(w, case):
        bare = dict(case, mistakes=[], arg_arrays=[])
        d = cause.apply(_steps(w, case, mode), bare)
        if d is None:
            return None
        if mode == "pose + step":
            return case["arg_arrays"][0] + d
        return np.concatenate([w[:1], w[:1] + np.cumsum(d, axis=0)])

    return _Cause(
        ("steps", cause.key), "relation", f"{what}: {cause.name}", f"{what}: {cause.text}", apply
    )


def _explains(cause, case, got, want):
    try:
        value = cause.apply(want, case)
    except (ValueError, IndexError):
        return False
    return value is not None and np.shape(value) == got.shape and _close(got, value, case)


def diagnose(failing):
    """The :class:`Diagnosis` of one function's failing cases.

    ``failing`` lists ``(case, got, want)`` for every failing case whose result has the expected
    type and shape (``got``, ``want`` float arrays as :func:`as_array` gives; each of the case's
    mistakes carries its value as such an array under ``"array"``). Only causes that explain
    every one of them are named.
    """
    if not failing:
        return Diagnosis()
    candidates, seen, located, always = [], set(), set(), None
    for case, got, want in failing:
        shape = _Shape(case, want)
        wrong, found = _candidates(case, shape, want, got)
        located.update(wrong)
        always = set(wrong) if always is None else always & set(wrong)
        steps = _step_view(case, got, want)
        if steps is not None:
            bare = dict(case, mistakes=[], arg_arrays=[])
            found += [
                _on_steps(c, case.get("compare", {}).get("steps"))
                for c in _candidates(bare, shape, steps[1], steps[0])[1]
            ]
        for cause in found:
            if cause.key not in seen:
                seen.add(cause.key)
                candidates.append(cause)
    good = [
        c for c in candidates if all(_explains(c, case, got, want) for case, got, want in failing)
    ]
    shape = _Shape(failing[0][0], failing[0][2])
    n = int(np.prod(shape.item)) if shape.item else 1
    where = None
    idx = list(np.ndindex(*shape.item)) if shape.item else [()]
    if 0 < len(located) < n:
        right = [idx[e] for e in range(n) if e not in located]
        wrong = shape.entries([idx[e] for e in sorted(located)])
        where = (
            f"wrong: {wrong}; right: {shape.entries(right)}"
            if len(right) <= 3
            else f"wrong: {wrong}; the other entries are right"
        ) + " (in every failing case)"
    elif always and len(always) < n and len(failing) > 1:
        where = (
            f"wrong in every failing case: {shape.entries([idx[e] for e in sorted(always)])}"
            f" (the others in some cases only)"
        )
    if not good:
        return Diagnosis(where=where)
    best = good[0]
    same = [c for c in good if c.kind == best.kind == "mistake"]
    if len(same) > 1:  # several catalogued mistakes explain everything: name them all
        names = " or ".join(c.name for c in same)
        text = " Or: ".join(c.text for c in same)
        return Diagnosis(text, "mistake", names, where)
    return Diagnosis(best.text, best.kind, best.name, where)
