"""Graded checks as data, with feedback that names the mistake ("one check, two runners").

A *case* is plain data (JSON): which function, on which inputs, what is expected, compared how,
worth how many points, and the values that the usual mistakes would produce::

    {"id": "rotz-1", "function": "rotz", "args": [<encoded>], "kwargs": {}, "points": 1,
     "expect": <encoded>, "compare": {"how": "allclose", "rtol": 1e-9, "atol": 1e-9},
     "mistakes": [{"name": "transpose", "hint": "...", "value": <encoded>}], "note": "..."}

A case with ``"kind": "value"`` asks for a *value* instead of a function: ``function`` then names a
variable the student assigns (``dof_epuck = 3``), ``args`` and ``kwargs`` are empty, and
:func:`evaluate` encodes the variable's value (see :func:`answer`) instead of calling it. Its
``compare`` may be ``{"how": "form", ...}`` (see :func:`form_problem`): the case then checks only
the form of the answer and carries no expected value, so that a public case does not give away a
hidden answer.

Running a case is split in two halves that can live in different processes:

- :func:`evaluate` calls the submitted function and turns whatever comes back (or the exception it
  raised) into plain data with :func:`encode`. Only this half runs student code.
- :func:`judge` compares that plain data with the case, in trusted code, and says what went wrong:
  wrong type or shape, NaN, an exception, or one of the named mistakes.

:func:`check` runs both halves in one process (the student's ``grader.check``, otter's tests) and
raises ``AssertionError`` with the feedback. This module holds no kinematics: expected values come
precomputed in the case, from the reference implementation.

>>> case = {"id": "double-1", "function": "double", "args": [encode(2.0)], "kwargs": {},
...         "points": 1, "expect": encode(4.0), "compare": {"how": "allclose"},
...         "mistakes": [{"name": "square", "hint": "you squared instead of doubling",
...                       "value": encode(4.0)}]}
>>> judge(case, evaluate(lambda x: 2 * x, case)).passed
True
>>> print(judge(case, evaluate(lambda x: x + 3, case)).message)
double(2.0): expected 4.0, got 5.0
"""

import json
import math
from dataclasses import dataclass

import numpy as np

__all__ = ["encode", "decode", "answer", "form_problem", "evaluate", "judge", "check", "check_cases", "check_group",
           "load_cases", "Verdict", "MAX_ITEMS"]

MAX_ITEMS = 1_000_000
"""Largest array or list that :func:`encode` records element by element."""

_MAX_DEPTH = 4
_DEFAULT_TOL = 1e-9


# --------------------------------------------------------------------------- plain data

def _number(x):
    x = float(x)
    return x if math.isfinite(x) else repr(x)  # JSON has no NaN/inf: keep them as 'nan', 'inf'


def _unnumber(x):
    return float(x) if isinstance(x, str) else x


def encode(value, _depth=0):
    """Plain-data description (JSON-safe) of a value a function returned.

    >>> encode(np.eye(2))
    {'kind': 'array', 'dtype': 'float64', 'shape': [2, 2], 'value': [[1.0, 0.0], [0.0, 1.0]]}
    >>> encode([1, None])
    {'kind': 'list', 'items': [{'kind': 'number', 'value': 1.0}, {'kind': 'none'}]}
    """
    if value is None:
        return {"kind": "none"}
    if isinstance(value, (bool, np.bool_)):
        return {"kind": "bool", "value": bool(value)}
    if type(value) in (int, float) or isinstance(value, (np.integer, np.floating)):
        return {"kind": "number", "value": _number(value)}
    if type(value) is str:
        return {"kind": "str", "value": value[:200]}
    if type(value) is np.ndarray and value.dtype.kind in "biuf":
        if value.size > MAX_ITEMS:
            return {"kind": "other", "type": "ndarray", "repr": f"array of shape {value.shape}"}
        if value.dtype.kind == "b":
            flat = value.ravel().tolist()
        else:
            flat = [_number(x) for x in value.astype(float).ravel().tolist()]
        nested = np.array(flat, dtype=object).reshape(value.shape).tolist() if value.ndim else flat[0]
        return {"kind": "array", "dtype": str(value.dtype), "shape": list(value.shape),
                "value": nested}
    if type(value) in (list, tuple) and _depth < _MAX_DEPTH and len(value) <= 64:
        return {"kind": type(value).__name__, "items": [encode(v, _depth + 1) for v in value]}
    if type(value) in (list, tuple):
        return {"kind": type(value).__name__, "items": None, "length": len(value)}
    return {"kind": "other", "type": type(value).__name__}


def decode(data):
    """Inverse of :func:`encode` for the kinds that carry values (used to build arguments).

    >>> decode(encode(np.arange(3.0)))
    array([0., 1., 2.])
    """
    kind = data["kind"]
    if kind == "none":
        return None
    if kind in ("bool", "number"):
        return _unnumber(data["value"])
    if kind == "str":
        return data["value"]
    if kind == "array":
        flat = np.array(data["value"], dtype=object).ravel()
        arr = np.array([_unnumber(x) for x in flat], dtype=float).reshape(data["shape"])
        return arr.astype(bool) if data["dtype"] == "bool" else arr
    if kind in ("list", "tuple"):
        items = [decode(v) for v in data["items"]]
        return items if kind == "list" else tuple(items)
    raise ValueError(f"cannot decode a value of kind {kind!r}")


def _describe(data):
    """Short human text for an encoded value."""
    kind = data.get("kind")
    if kind == "none":
        return "None"
    if kind in ("bool", "number", "str"):
        return repr(decode(data))
    if kind == "array":
        arr = decode(data)
        text = np.array2string(arr, precision=6, suppress_small=True, threshold=12,
                               separator=", ").replace("\n", "")
        return text if arr.ndim <= 1 and arr.size <= 6 else f"an array of shape {tuple(arr.shape)}: {text}"
    if kind in ("list", "tuple"):
        if data.get("items") is None:
            return f"a {kind} of length {data.get('length')}"
        inner = ", ".join(_describe(v) for v in data["items"][:6])
        return f"[{inner}]" if kind == "list" else f"({inner})"
    if kind == "error":
        return f"{data['type']}: {data['message']}"
    return f"an object of type {data.get('type')}"


# --------------------------------------------------------------------------- value answers

def answer(value):
    """The canonical form of an answer to a value question, before :func:`encode`.

    Texts are stripped and upper-cased (options are letters or words: ``" b"`` is ``"B"``); a set,
    list or tuple of texts becomes the sorted list of its distinct texts (order and repeats do not
    matter in a choice of several options); a list or tuple of numbers becomes a float array.
    Anything else is left as it is.

    >>> answer({"c", "A "}), answer("b"), answer([2, 1, 0])
    (['A', 'C'], 'B', array([2., 1., 0.]))
    """
    if type(value) is str:
        return value.strip().upper()[:200]
    if type(value) in (set, frozenset, list, tuple) and len(value) <= 64:
        items = list(value)
        if all(type(v) is str for v in items) and (items or type(value) in (set, frozenset)):
            return sorted({v.strip().upper()[:200] for v in items})
        if items and all(type(v) in (int, float) for v in items):
            return np.array(items, dtype=float)
    return value


def _is_count(data):
    return (data.get("kind") == "number" and isinstance(data.get("value"), float)
            and data["value"].is_integer())


def form_problem(got, form):
    """What is wrong with the form of an encoded answer, or None; ``form`` is a case's compare.

    ``form["type"]`` is ``"count"`` (a whole number from ``form["low"]`` to ``form["high"]``),
    ``"choice"`` (one of ``form["options"]``), ``"choices"`` (a set of them), ``"numbers"`` (a
    list of ``form["length"]`` finite numbers) or ``"matrix"`` (an array of ``form["shape"]``).

    >>> form_problem(encode(answer({"A", "Q"})), {"type": "choices", "options": ["A", "B"]})
    "'Q' is not one of the options A, B"
    >>> form_problem(encode(2.5), {"type": "count", "low": 0, "high": 9}) is None
    False
    """
    kind, what = got.get("kind"), form.get("type")
    options = form.get("options", ())
    if kind == "none" or got.get("type") == "ellipsis":
        return "is not set: assign your answer in place of the ... and run the cell"
    if what == "count":
        low, high = form.get("low", 0), form.get("high", 10**6)
        if not _is_count(got) or not low <= got["value"] <= high:
            return f"should be a whole number from {low} to {high}, got {_describe(got)}"
    elif what == "choice":
        if kind != "str" or got["value"] not in options:
            return f"should be one of {', '.join(map(repr, options))}, got {_describe(got)}"
    elif what == "choices":
        if kind != "list" or got.get("items") is None or \
                any(item.get("kind") != "str" for item in got["items"]):
            return (f"should be a set of options such as {{{', '.join(map(repr, options[:2]))}}}, "
                    f"got {_describe(got)}")
        wrong = [item["value"] for item in got["items"] if item["value"] not in options]
        if wrong:
            return f"{wrong[0]!r} is not one of the options {', '.join(options)}"
    elif what in ("numbers", "matrix"):
        shape = [form["length"]] if what == "numbers" else list(form["shape"])
        g = _as_numeric(got)
        if g is None or g.dtype == bool or list(g.shape) != shape:
            wanted = (f"a list of {shape[0]} numbers" if what == "numbers" else
                      f"a numpy array of shape {tuple(shape)}")
            return f"should be {wanted}, got {_describe(got)}"
        if not np.isfinite(g.astype(float)).all():
            return f"contains NaN or infinity: {_describe(got)}"
    else:
        raise ValueError(f"form type must be count, choice, choices, numbers or matrix; got {what!r}")
    return None


# --------------------------------------------------------------------------- running

def evaluate(func, case):
    """Call ``func`` on the case's inputs and return the encoded result (or the exception raised).

    For a value case (``case["kind"] == "value"``) ``func`` is the student's value itself: it is
    encoded (in its :func:`answer` form), never called.
    """
    if case.get("kind") == "value":
        try:
            return encode(answer(func))
        except Exception as err:  # an odd object: feedback, not a crash
            return {"kind": "error", "type": type(err).__name__, "message": str(err)[:300]}
    try:
        args = [decode(a) for a in case["args"]]
        kwargs = {k: decode(v) for k, v in case.get("kwargs", {}).items()}
        return encode(func(*args, **kwargs))
    except Exception as err:  # the student's exception is feedback, not a crash
        return {"kind": "error", "type": type(err).__name__, "message": str(err)[:300]}


@dataclass(frozen=True)
class Verdict:
    """Outcome of one case: passed or not, the points earned, and the feedback."""

    passed: bool
    points: float
    message: str


def _call_text(case):
    if case.get("kind") == "value":
        return case["function"]
    args = ", ".join(_describe(a) for a in case["args"])
    kw = ", ".join(f"{k}={_describe(v)}" for k, v in case.get("kwargs", {}).items())
    return f"{case['function']}({', '.join(x for x in (args, kw) if x)})"


def _as_numeric(data):
    """A float/bool array from an encoded number, bool or numeric array; else None."""
    if not isinstance(data, dict):
        return None
    if data.get("kind") in ("number", "bool", "array"):
        try:
            return np.asarray(decode(data))
        except (ValueError, TypeError, KeyError):
            return None
    return None


def _close(got, want, compare):
    """Compare two numeric arrays of equal shape as the case says; returns (ok, worst error)."""
    if want.dtype == bool or compare.get("how") == "exact":
        return bool(np.array_equal(got, want)), None
    rtol = compare.get("rtol", _DEFAULT_TOL)
    atol = compare.get("atol", _DEFAULT_TOL)
    got = got.astype(float)
    want = want.astype(float)
    diff = got - want
    if compare.get("angles"):  # every entry is an angle: compare the wrapped difference
        diff = (diff + np.pi) % (2 * np.pi) - np.pi
    for i in compare.get("angle_index", ()):  # headings in a column: wrapped difference
        diff[..., i] = (diff[..., i] + np.pi) % (2 * np.pi) - np.pi
    with np.errstate(invalid="ignore"):
        ok = np.abs(diff) <= atol + rtol * np.abs(want)
    worst = float(np.nanmax(np.abs(diff))) if diff.size and np.isfinite(diff).any() else math.inf
    return bool(ok.all()), worst


def _matches(got, want, compare):
    """True if the encoded ``got`` is the encoded ``want`` under the case's comparison."""
    if want.get("kind") == "error":
        return got.get("kind") == "error" and got.get("type") == want.get("type")
    if want.get("kind") in ("str", "list"):  # a choice or a set of choices (see answer)
        return got == want
    if want.get("kind") == "tuple":
        items = got.get("items") if got.get("kind") in ("tuple", "list") else None
        return (items is not None and len(items) == len(want["items"])
                and all(_matches(g, w, compare) for g, w in zip(items, want["items"])))
    g, w = _as_numeric(got), _as_numeric(want)
    if g is None or w is None or g.shape != w.shape or (w.dtype == bool) != (g.dtype == bool):
        return False
    return _close(g, w, compare)[0]


def _structure_problem(got, want):
    """Say what is wrong with the type or shape of the result, or None if it is comparable."""
    kind = got.get("kind")
    if want.get("kind") == "error" and kind == "error":
        if got.get("type") == want.get("type"):
            return None  # the expected exception: _matches accepts it
        return (f"raised {got['type']}: {got['message']}; expected {want['type']} for this "
                f"input")
    if kind == "error":
        return f"raised {got['type']}: {got['message']}"
    if kind == "none":
        return "returned None: did you forget the `return` statement?"
    if want.get("kind") == "error":
        return f"should raise {want['type']} for this input, but returned {_describe(got)}"
    if want.get("kind") == "tuple":
        n = len(want["items"])
        if kind not in ("tuple", "list") or got.get("items") is None or len(got["items"]) != n:
            return f"should return a tuple of {n} values, got {_describe(got)}"
        for k, (g, w) in enumerate(zip(got["items"], want["items"])):
            problem = _structure_problem(g, w)
            if problem:
                return f"item {k} of the result: {problem}"
        return None
    if want.get("kind") in ("str", "list"):
        if kind == want["kind"]:
            return None
        return f"expected {'a text' if want['kind'] == 'str' else 'a set of options'}, got {_describe(got)}"
    w = _as_numeric(want)
    if kind in ("list", "tuple") and want.get("kind") == "array":
        return (f"returned a {kind}; expected a numpy array of shape {tuple(w.shape)} "
                f"(build it with np.array(...) or np.stack(...))")
    g = _as_numeric(got)
    if g is None:
        return f"returned {_describe(got)}; expected {_describe(want)}"
    if w.dtype == bool and g.dtype != bool:
        return f"should return True or False, got {_describe(got)}"
    if g.shape != w.shape:
        hint = ""
        if w.ndim and g.shape == w.shape[1:]:
            hint = " (the batch axis is missing: does your function broadcast over arrays?)"
        elif g.shape == w.shape[::-1]:
            hint = " (rows and columns swapped?)"
        return f"returned shape {tuple(g.shape)}, expected shape {tuple(w.shape)}{hint}"
    if g.dtype != bool and np.isnan(g).any() and not np.isnan(w.astype(float)).any():
        return f"the result contains NaN: {_describe(got)}"
    return None


def _ik_residual_ok(case, got, reference):
    """IK graded by the FK residual of the returned joint angles (needs the trusted reference)."""
    c = case["compare"]
    q = [decode(v) for v in got["items"]]
    pose = reference["fk_2r"](q[0], q[1], c["l1"], c["l2"])
    target = np.asarray(c["target"], dtype=float)
    residual = float(np.max(np.abs(np.asarray(pose)[..., :2] - target)))
    ok = residual <= c.get("atol", _DEFAULT_TOL) * (1 + c["l1"] + c["l2"])
    sign = np.sign(np.sin(np.asarray(q[1], dtype=float)))
    want = 1 if c.get("elbow", "down") == "down" else -1
    branch_ok = bool(np.all((sign == want) | (np.abs(np.sin(q[1])) < 1e-6)))
    return ok and branch_ok, residual, branch_ok


def _shows(got, wrong, want, compare):
    """True if the answer ``got`` shows the mistake whose answer is ``wrong`` (value questions).

    It does if it is that answer, or, for a set of options or a list of numbers, if it is wrong
    in at least one place in the same way as ``wrong`` (an option that only this misconception
    adds or leaves out, a count that only it gives): every wrong option names the misconceptions
    that produce it, and an answer with two mistakes names both.

    >>> want, wrong = encode(answer({"A", "C"})), encode(answer({"A", "B", "C", "D"}))
    >>> _shows(encode(answer({"A", "B"})), wrong, want, {"how": "exact"})
    True
    >>> _shows(encode(answer({"A"})), wrong, want, {"how": "exact"})
    False
    """
    if _matches(got, wrong, compare):
        return True
    if want.get("kind") == "list" and got.get("kind") == "list" and got.get("items") is not None:
        g, m, w = ({item.get("value") for item in d["items"]} for d in (got, wrong, want))
        return bool((g ^ w) & (m ^ w))
    g, m, w = _as_numeric(got), _as_numeric(wrong), _as_numeric(want)
    if g is None or m is None or w is None or not g.shape == m.shape == w.shape or \
            w.dtype == bool or g.dtype == bool or w.ndim != 1:
        return False
    tol = {"rtol": compare.get("rtol", 0.0), "atol": compare.get("atol", 0.0)}
    g, m, w = (x.astype(float) for x in (g, m, w))
    return bool((~np.isclose(m, w, **tol) & np.isclose(g, m, **tol)).any())


def judge(case, got, reference=None):
    """Compare an encoded result with the case; trusted code, never runs the submission.

    ``reference`` (trusted runners only) maps function names to reference callables, for
    comparisons that need them (IK graded by the FK residual).
    """
    points = float(case.get("points", 1))
    call = _call_text(case)
    want = case["expect"]
    if not isinstance(got, dict) or "kind" not in got:
        return Verdict(False, 0.0, f"{call}: the result could not be read")
    compare = case.get("compare", {"how": "allclose"})
    if compare.get("how") == "form":  # a value case that checks only the form of the answer
        problem = form_problem(got, compare)
        if problem is None:
            return Verdict(True, points, f"{call}: the form is right (the value is checked by "
                                         f"the autograder)")
        return Verdict(False, 0.0, f"{call}: {problem}")
    if case.get("kind") == "value" and (got.get("kind") == "none"
                                        or got.get("type") == "ellipsis"):
        return Verdict(False, 0.0, f"{call}: is not set: assign your answer in place of the ... "
                                   f"and run the cell")
    problem = _structure_problem(got, want)
    if problem is None and compare.get("how") == "ik_2r" and reference is not None:
        try:
            ok, residual, branch_ok = _ik_residual_ok(case, got, reference)
        except (ValueError, TypeError, KeyError) as err:  # joint angles the FK refuses
            ok, residual, branch_ok = False, math.inf, True
            problem = f"fk_2r of your joint angles could not be evaluated ({err})"
        if ok:
            return Verdict(True, points, f"{call}: ok")
        elif problem is None:
            problem = ("the joint angles put the tip in the right place but on the other elbow "
                       "branch (check the sign of q2)" if residual <= 1e-6 and not branch_ok else
                       f"fk_2r of your joint angles misses the target by {residual:.3g} m")
    elif problem is None and _matches(got, want, compare):
        return Verdict(True, points, f"{call}: ok")
    if case.get("kind") == "value":
        named = [m for m in case.get("mistakes", ()) if _shows(got, m["value"], want, compare)]
    else:
        named = [m for m in case.get("mistakes", ()) if _matches(got, m["value"], compare)]
    if problem is None and case.get("kind") == "value":  # do not print the answer
        problem = f"{_describe(got)} is not the answer"
    lines = [f"{call}: {problem}" if problem else
             f"{call}: expected {_describe(want)}, got {_describe(got)}"]
    if problem is None:
        g, w = _as_numeric(got), _as_numeric(want)
        if g is not None and w is not None and g.dtype != bool:
            worst = _close(g, w, compare)[1]
            if worst is not None and worst < 1e-3:
                lines.append(f"  largest difference {worst:.3g}: close, but outside the tolerance "
                             f"(float32 arithmetic or a rounded constant?)")
    for m in named:
        lines.append(f"  likely mistake ({m['name']}): {m['hint']}")
    if case.get("note") and not named:
        lines.append(f"  note: {case['note']}")
    return Verdict(False, 0.0, "\n".join(lines))


def check(func, case, reference=None):
    """Run one case in this process; raise ``AssertionError`` with the feedback if it fails."""
    verdict = judge(case, evaluate(func, case), reference)
    assert verdict.passed, verdict.message
    return verdict


def load_cases(path):
    """Read a case file (JSON) written by the instructor tooling."""
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


def check_cases(namespace, cases, reference=None):
    """Run several cases against functions looked up by name in ``namespace`` (e.g. ``globals()``).

    All cases run; the ``AssertionError`` lists every failure, so one test reports them together.
    """
    failures = []
    for case in cases:
        func = namespace.get(case["function"])
        if case.get("kind") == "value" and case["function"] in namespace:
            pass  # a value: evaluate encodes it (None, "not set", is feedback there)
        elif not callable(func):
            failures.append(f"{case['function']} is not defined: run the cell that defines it")
            continue
        verdict = judge(case, evaluate(func, case), reference)
        if not verdict.passed:
            failures.append(verdict.message)
    assert not failures, "\n".join(failures)


def check_group(namespace, path, question, group, reference=None):
    """Run the cases of one ``question`` and ``group`` from a case file (one otter test cell).

    ``namespace`` maps function names to the student's functions (e.g. ``{"rotz": rotz}``); the
    ``AssertionError`` lists every failing case of the group.
    """
    cases = [c for c in load_cases(path)["questions"].get(question, ())
             if c.get("group") == group]
    if not cases:
        raise LookupError(f"no cases for question {question!r}, group {group!r} in {path}")
    check_cases(namespace, cases, reference)
