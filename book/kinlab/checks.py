"""Graded checks as data, with feedback that names the mistake ("one check, two runners").

A *case* is plain data (JSON): which function, on which inputs, what is expected, compared how,
worth how many points, and the values that the usual mistakes would produce::

    {"id": "rotz-1", "function": "rotz", "args": [<encoded>], "kwargs": {}, "points": 1,
     "expect": <encoded>, "compare": {"how": "allclose", "rtol": 1e-9, "atol": 1e-9},
     "mistakes": [{"name": "transpose", "hint": "...", "value": <encoded>}], "note": "..."}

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

from .schema import MAX_DEPTH, MAX_ITEMS, MAX_LIST, MAX_NDIM, MAX_TEXT, error, text

__all__ = ["encode", "decode", "evaluate", "judge", "check", "check_cases", "check_group",
           "hidden_feedback", "load_cases", "Verdict", "MAX_ITEMS"]

_DEFAULT_TOL = 1e-9


# --------------------------------------------------------------------------- plain data

def _number(x):
    x = float(x)
    return x if math.isfinite(x) else repr(x)  # JSON has no NaN/inf: keep them as 'nan', 'inf'


def _unnumber(x):
    return float(x) if isinstance(x, str) else x


def encode(value, _depth=0):
    """Plain-data description (JSON-safe) of a value a function returned, in the schema of
    :mod:`kinlab.schema` (which the batch grader checks).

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
        return {"kind": "str", "value": text(value, MAX_TEXT)}
    if type(value) is np.ndarray and value.dtype.kind in "biuf":
        if value.size > MAX_ITEMS or value.ndim > MAX_NDIM:
            return {"kind": "other", "type": "ndarray",
                    "repr": text(f"array of shape {value.shape}", MAX_TEXT)}
        if value.dtype.kind == "b":
            flat = value.ravel().tolist()
        else:
            flat = [_number(x) for x in value.astype(float).ravel().tolist()]
        nested = np.array(flat, dtype=object).reshape(value.shape).tolist() if value.ndim else flat[0]
        return {"kind": "array", "dtype": value.dtype.name, "shape": list(value.shape),
                "value": nested}
    if type(value) in (list, tuple) and _depth < MAX_DEPTH and len(value) <= MAX_LIST:
        return {"kind": type(value).__name__, "items": [encode(v, _depth + 1) for v in value]}
    if type(value) in (list, tuple):
        return {"kind": type(value).__name__, "items": None, "length": len(value)}
    return {"kind": "other", "type": text(type(value).__name__)}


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


# --------------------------------------------------------------------------- running

def evaluate(func, case):
    """Call ``func`` on the case's inputs and return the encoded result (or the exception raised)."""
    try:
        args = [decode(a) for a in case["args"]]
        kwargs = {k: decode(v) for k, v in case.get("kwargs", {}).items()}
        return encode(func(*args, **kwargs))
    except Exception as err:  # the student's exception is feedback, not a crash
        return error(err)


@dataclass(frozen=True)
class Verdict:
    """Outcome of one case: passed or not, the points earned, and the feedback."""

    passed: bool
    points: float
    message: str


def _call_text(case):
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
    """IK graded by the FK residual of the returned joint angles: ``reference["fk_2r"]`` is a
    trusted FK whose first two columns are the tip (the hidden tests bring their own, the batch
    grader passes the reference implementation); ``kinlab`` itself holds no FK."""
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
    named = [m for m in case.get("mistakes", ()) if _matches(got, m["value"], compare)]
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


_GROUP_WORDS = {"random": "a random case", "edge": "an edge case", "batch": "a batch",
                "errors": "a case that must raise an error"}


def _case_kind(case):
    """What kind of case this is, in words that show none of its inputs."""
    group = case.get("group") or ""
    kind = _GROUP_WORDS.get(group, f"a case of the kind {group!r}" if group else "a case")
    first = case["args"][0] if case.get("args") else {}
    if group == "batch" and first.get("kind") == "array" and first.get("shape"):
        kind = f"a batch of {first['shape'][0]} inputs"
    return kind + (f": {case['note']}" if case.get("note") else "")


def _error_type(got):
    """The exception's type name if it is one of Python's own, else a word for it: a class the
    submission makes can be named after anything, its inputs included."""
    import builtins
    cls = getattr(builtins, str(got.get("type")), None)
    if isinstance(cls, type) and issubclass(cls, BaseException):
        return cls.__name__
    return "an exception of its own class"


def hidden_feedback(case, got, verdict):
    """Feedback for a hidden case: what kind of case failed, how (the error type, the wrong
    type/shape or value) and the named mistake, but never its inputs, its expected value or any
    text the submission controls (an exception message, a repr).

    >>> case = {"id": "double-9", "function": "double", "args": [encode(np.ones(6))],
    ...         "kwargs": {}, "group": "batch", "expect": encode(2 * np.ones(6)),
    ...         "mistakes": [{"name": "square", "hint": "you squared", "value": encode(np.ones(6))}]}
    >>> got = evaluate(lambda x: x, case)
    >>> print(hidden_feedback(case, got, judge(case, got)))
    hidden test double-9 (a batch of 6 inputs): returned a wrong value
      likely mistake (square): you squared
    >>> got = evaluate(lambda x: 1 / 0 if x[0] else x, case)
    >>> print(hidden_feedback(case, got, judge(case, got)))
    hidden test double-9 (a batch of 6 inputs): raised ZeroDivisionError
    """
    head = f"hidden test {case['id']} ({_case_kind(case)})"
    if verdict.passed:
        return f"{head}: ok"
    want = case["expect"]
    if not isinstance(got, dict) or "kind" not in got:
        how = "the result could not be read"
    elif got["kind"] == "error":
        how = f"raised {_error_type(got)}"
        if want.get("kind") == "error":
            how += f"; this case expects {want['type']}"
    elif want.get("kind") == "error":
        how = f"returned a value; this case expects it to raise {want['type']}"
    elif got["kind"] == "none":
        how = "returned None: did you forget the `return` statement?"
    elif _structure_problem(got, want) is not None:
        w = _as_numeric(want)
        how = "returned a value of the wrong type or shape" + (
            f" (expected an array of shape {tuple(w.shape)})" if w is not None and w.ndim else "")
    else:
        how = "returned a wrong value"
        g, w = _as_numeric(got), _as_numeric(want)
        if g is not None and w is not None and g.dtype != bool and w.dtype != bool:
            worst = _close(g, w, case.get("compare", {}))[1]
            if worst is not None and worst < 1e-3:
                how += ": close, but outside the tolerance (float32 arithmetic or a rounded constant?)"
    lines = [f"{head}: {how}"]
    compare = case.get("compare", {"how": "allclose"})
    if isinstance(got, dict) and "kind" in got:
        lines += [f"  likely mistake ({m['name']}): {m['hint']}" for m in case.get("mistakes", ())
                  if _matches(got, m["value"], compare)]
    return "\n".join(lines)


def check_cases(namespace, cases, reference=None):
    """Run several cases against functions looked up by name in ``namespace`` (e.g. ``globals()``).

    All cases run; the ``AssertionError`` lists every failure, so one test reports them together.
    A hidden case (``"hidden": true``) reports only :func:`hidden_feedback`.
    """
    failures = []
    for case in cases:
        func = namespace.get(case["function"])
        if not callable(func):
            failures.append(f"{case['function']} is not defined: run the cell that defines it")
            continue
        got = evaluate(func, case)
        verdict = judge(case, got, reference)
        if not verdict.passed:
            failures.append(hidden_feedback(case, got, verdict) if case.get("hidden")
                            else verdict.message)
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
