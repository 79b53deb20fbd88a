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

import dis
import json
import linecache
import math
import os
import sys
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .diagnose import TOLERANCE, as_array, diagnose, difference, within
from .schema import MAX_DEPTH, MAX_ITEMS, MAX_LIST, MAX_MESSAGE, MAX_NDIM, MAX_TEXT, error, text

__all__ = [
    "encode",
    "decode",
    "answer",
    "form_problem",
    "evaluate",
    "judge",
    "check",
    "check_cases",
    "check_group",
    "hidden_feedback",
    "load_cases",
    "by_function",
    "Verdict",
    "MAX_ITEMS",
    "counted",
    "joined",
    "hidden_checks",
]


# --------------------------------------------------------------------------- plain data


def _number(x):
    x = float(x)
    return x if math.isfinite(x) else repr(x)  # JSON has no NaN/inf: keep them as 'nan', 'inf'


def _unnumber(x):
    return float(x) if isinstance(x, str) else x


def encode(value: Any, _depth: int = 0) -> dict[str, Any]:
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
            return {
                "kind": "other",
                "type": "ndarray",
                "repr": text(f"array of shape {value.shape}", MAX_TEXT),
            }
        if value.dtype.kind == "b":
            flat = value.ravel().tolist()
        else:
            flat = [_number(x) for x in value.astype(float).ravel().tolist()]
        nested = (
            np.array(flat, dtype=object).reshape(value.shape).tolist() if value.ndim else flat[0]
        )
        return {
            "kind": "array",
            "dtype": value.dtype.name,
            "shape": list(value.shape),
            "value": nested,
        }
    if type(value) in (list, tuple) and _depth < MAX_DEPTH and len(value) <= MAX_LIST:
        return {"kind": type(value).__name__, "items": [encode(v, _depth + 1) for v in value]}
    if type(value) in (list, tuple):
        return {"kind": type(value).__name__, "items": None, "length": len(value)}
    return {"kind": "other", "type": text(type(value).__name__)}


def decode(data: dict[str, Any]) -> Any:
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
        text = np.array2string(
            arr, precision=6, suppress_small=True, threshold=12, separator=", "
        ).replace("\n", "")
        return (
            text
            if arr.ndim <= 1 and arr.size <= 6
            else f"an array of shape {tuple(arr.shape)}: {text}"
        )
    if kind in ("list", "tuple"):
        if data.get("items") is None:
            return f"a {kind} of length {data.get('length')}"
        inner = ", ".join(_describe(v) for v in data["items"][:6])
        return f"[{inner}]" if kind == "list" else f"({inner})"
    if kind == "error":
        return f"{data['type']}: {data['message']}"
    return f"an object of type {data.get('type')}"


# --------------------------------------------------------------------------- value answers
# One rule for answers that are numbers, wherever a value question asks for them: a Python or
# numpy number (never a bool), or a list, tuple or numpy array of them (rows of them for a
# matrix). :func:`answer` turns every such form into one float array (one float for a single
# number) before it is encoded, and :func:`form_problem` is the one judge of the form of every
# value answer (a public form-only case and a value case alike): it says what to change.


def counted(n: float, noun: str) -> str:
    """``n`` and ``noun``, in the plural unless ``n`` is 1: how every count in a message is said.

    >>> counted(1, "point"), counted(2.0, "point"), counted(0.5, "point"), counted(0, "case")
    ('1 point', '2 points', '0.5 points', '0 cases')
    """
    shown = str(int(n)) if float(n).is_integer() else f"{n:g}"
    return f"{shown} {noun}{'s' * (float(n) != 1)}"


def joined(words: Iterable[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``.

    >>> joined(["rotx"]), joined(["rotx", "roty", "rotz"])
    ('rotx', 'rotx, roty and rotz')
    """
    words = list(words)
    return ", ".join(words[:-1]) + " and " + words[-1] if len(words) > 1 else "".join(words)


def _is_number(x):
    """True for one real number: a Python int or float, a numpy integer or float, or a numeric
    0-d array; never a bool (True and False are not numbers where a number is asked for)."""
    if type(x) in (int, float) or isinstance(x, (np.integer, np.floating)):
        return True
    return type(x) is np.ndarray and x.ndim == 0 and x.dtype.kind in "iuf"


def _numbers(value, _depth=0):
    """``value`` as a float array if it is numbers (see the rule above), else None: a bool, a
    text, a set (it has no order), rows of different lengths or anything else is not."""
    if _is_number(value):
        return np.asarray(value, dtype=float)
    if type(value) is np.ndarray:
        ok = value.dtype.kind in "iuf" and value.ndim <= MAX_NDIM and value.size <= MAX_ITEMS
        return value.astype(float) if ok else None
    if type(value) in (list, tuple) and value and _depth < 2 and len(value) <= 64:
        parts = [_numbers(v, _depth + 1) for v in value]
        if all(p is not None for p in parts) and len({p.shape for p in parts}) == 1:
            return np.stack(parts)
    return None


def answer(value):
    """The canonical form of an answer to a value question, before :func:`encode`.

    Texts are stripped and upper-cased (options are letters or words: ``" b"`` is ``"B"``); a set,
    list or tuple of texts becomes the sorted list of its distinct texts (order and repeats do not
    matter in a choice of several options); numbers (Python or numpy numbers, and lists, tuples
    and numpy arrays of them) become a float array, a single number a float. Anything else (a
    bool, a list that holds one) is left as it is, for :func:`form_problem` to say what it is.

    >>> answer({"c", "A "}), answer("b"), answer([2, 1, 0])
    (['A', 'C'], 'B', array([2., 1., 0.]))
    >>> answer([np.float64(-0.12), np.int64(3)]), answer(np.int64(3)), answer((True, 1.0))
    (array([-0.12,  3.  ]), 3.0, (True, 1.0))
    """
    if type(value) is str:
        return value.strip().upper()[:200]
    if type(value) in (set, frozenset, list, tuple) and len(value) <= 64:
        items = list(value)
        if all(type(v) is str for v in items) and (items or type(value) in (set, frozenset)):
            return sorted({v.strip().upper()[:200] for v in items})
    numbers = _numbers(value)
    if numbers is None:
        return value
    return float(numbers) if numbers.ndim == 0 else numbers


NOT_A_NUMBER = "True and False are not numbers here"
_EXAMPLE = (0.5, -0.3, 1.2, 0.0, 2.0, -1.5, 0.7, 3.0)


def _example(shape):
    """An answer of ``shape`` to show the form (``[0.5, -0.3]``): never an answer of the book."""
    if len(shape) == 1:
        return "[" + ", ".join(str(_EXAMPLE[k % len(_EXAMPLE)]) for k in range(shape[0])) + "]"
    return "[" + ", ".join([_example(shape[1:]), *["[...]"] * (shape[0] - 1)]) + "]"


def _shown(got):
    """An encoded answer as a student writes it: ``[4.2439, 5.5122]``, ``3``, ``{'A', 'C'}``.

    >>> _shown(encode(answer({"c", "A "}))), _shown(encode(answer([2, 1.5])))
    ("{'A', 'C'}", '[2, 1.5]')
    """
    items = got.get("items") if got.get("kind") == "list" else None
    if items is not None and all(i.get("kind") == "str" for i in items):  # a set of options
        return "{" + ", ".join(repr(i["value"]) for i in items) + "}" if items else "set()"
    if got.get("kind") == "number" and isinstance(got.get("value"), float):
        return f"{got['value']:.6g}"
    if got.get("kind") == "array" and got.get("dtype") != "bool" and len(got["shape"]) == 1:
        items = [f"{x:.6g}" if isinstance(x, float) else str(x) for x in got["value"]]
        return "[" + ", ".join(items[:8] + ["..."] * (len(items) > 8)) + "]"
    return _describe(got)


def _given(got):
    """What an encoded answer that is not the numbers asked for is, in a student's words, and
    what to change in it (a bool, a text, the wrong container or item)."""
    kind = got.get("kind")
    if kind == "bool":
        return f"{got['value']}: {NOT_A_NUMBER}"
    if kind == "number":
        return f"the single number {_shown(got)}"
    if kind == "str":
        return f"the text {_describe(got)}: write numbers without quotes"
    if kind == "array" and got.get("dtype") == "bool":
        return f"True/False values {_describe(got)}: {NOT_A_NUMBER}"
    if kind == "array" and len(got.get("shape", ())) == 1:
        return f"{counted(got['shape'][0], 'number')}: {_shown(got)}"
    if kind == "array":
        return f"an array of shape {tuple(got.get('shape', ()))}"
    if kind in ("list", "tuple") and got.get("items") is None:
        return f"a {kind} of {counted(got.get('length', 0), 'item')}"
    if kind in ("list", "tuple"):
        rows = [(f"item {k}", item) for k, item in enumerate(got["items"])]
        rows += [
            (f"row {k}, item {j}", inner)
            for k, item in enumerate(got["items"])
            if item.get("kind") in ("list", "tuple")
            for j, inner in enumerate(item.get("items") or ())
        ]  # a matrix's rows, after the rows themselves
        for where, item in rows:
            if item.get("kind") == "bool":
                return f"a {kind} whose {where} is {item['value']}: {NOT_A_NUMBER}"
            if item.get("kind") not in ("number", "array", "list", "tuple"):
                return f"a {kind} whose {where} is {_describe(item)}, not a number"
        return f"a {kind} of {counted(len(got['items']), 'item')} that are not rows of equal length"
    if kind == "error":
        return f"a value that could not be read ({_describe(got)})"
    if got.get("type") in ("set", "frozenset"):
        return "a set: a set has no order, write a list [...] instead"
    return _describe(got)


def form_problem(got, form):
    """What is wrong with the form of an encoded answer, or None; ``form`` is a case's compare
    (or the form of its expected answer: see :func:`_form_of`).

    ``form["type"]`` is ``"count"`` (a whole number from ``form["low"]`` to ``form["high"]``),
    ``"number"`` (one finite number), ``"choice"`` (one of ``form["options"]``), ``"choices"``
    (a set of them), ``"numbers"`` (``form["length"]`` finite numbers) or ``"matrix"`` (numbers
    in ``form["shape"]``). Numbers may come in any of the forms of :func:`answer`; a refusal says
    what to change.

    >>> form_problem(encode(answer({"A", "Q"})), {"type": "choices", "options": ["A", "B"]})
    "'Q' is not one of the options A, B"
    >>> form_problem(encode(2.5), {"type": "count", "low": 0, "high": 9}) is None
    False
    >>> print(form_problem(encode(answer((0.1, 0.2, 0.3))), {"type": "numbers", "length": 2}))
    should be a list of 2 numbers, e.g. [0.5, -0.3]; you gave 3 numbers: [0.1, 0.2, 0.3]
    """
    kind, what = got.get("kind"), form.get("type")
    options = list(form.get("options", ()))
    if kind == "none" or got.get("type") == "ellipsis":
        return "is not set: assign your answer in place of the ... and run the cell"
    if what in ("count", "number"):
        low, high = form.get("low", 0), form.get("high")
        wanted = (
            "a number"
            if what == "number"
            else f"a whole number from {low} to {high}"
            if high is not None
            else f"a whole number, {low} or more"
        )
        value = got.get("value") if kind == "number" else None
        if kind == "array" and got.get("dtype") != "bool" and got.get("shape") == [1]:
            return f"should be {wanted}; you gave a list of 1 number: write the number alone"
        if isinstance(value, str):  # NaN or infinity (see encode)
            return f"should be {wanted}; you gave {value}, not a finite number"
        if not isinstance(value, float):
            return f"should be {wanted}; you gave {_given(got)}"
        if what == "count" and not value.is_integer():
            return f"should be {wanted}; you gave {value!r}"
        if what == "count" and not low <= value <= (math.inf if high is None else high):
            return f"should be {wanted}; you gave {value:g}"
    elif what == "choice":
        if kind != "str" or (options and got["value"] not in options):
            wanted = f"one of {', '.join(map(repr, options))}" if options else "one option"
            return f"should be {wanted}, got {_describe(got)}"
    elif what == "choices":
        if (
            kind != "list"
            or got.get("items") is None
            or any(item.get("kind") != "str" for item in got["items"])
        ):
            shown = ", ".join(map(repr, options[:2] or ["A", "B"]))
            fix = f": put the options in a set, e.g. {{{got['value']!r}}}" if kind == "str" else ""
            return f"should be a set of options such as {{{shown}}}, got {_describe(got)}{fix}"
        wrong = [item["value"] for item in got["items"] if options and item["value"] not in options]
        if wrong:
            return f"{wrong[0]!r} is not one of the options {', '.join(options)}"
    elif what in ("numbers", "matrix"):
        shape = [form["length"]] if what == "numbers" else list(form["shape"])
        wanted = (
            f"a list of {counted(shape[0], 'number')}"
            if what == "numbers"
            else f"a {'x'.join(map(str, shape))} matrix (a numpy array of shape {tuple(shape)}, "
            f"or a list of {counted(shape[0], 'row')} of {counted(shape[-1], 'number')})"
        )
        if kind != "array" or got.get("dtype") == "bool" or got.get("shape") != shape:
            fix = ""
            if (
                kind == "array"
                and got.get("dtype") != "bool"
                and math.prod(got.get("shape", ())) == math.prod(shape)
            ):
                fix = (
                    ": flatten it with np.ravel(...)"
                    if what == "numbers"
                    else f": reshape it with np.reshape(..., {tuple(shape)})"
                )
            return f"should be {wanted}, e.g. {_example(shape)}; you gave {_given(got)}{fix}"
        g = _as_numeric(got)
        if g is None or not np.isfinite(g.astype(float)).all():
            return f"contains NaN or infinity: {_shown(got)}; give finite numbers"
    else:
        raise ValueError(
            f"form type must be count, number, choice, choices, numbers or matrix; got {what!r}"
        )
    return None


def _form_of(case):
    """The form that the answer to a value case must have: its compare if it checks only the
    form, else the form of its expected answer (a number, numbers, a matrix, one option or a set
    of options); None for an expected answer of any other kind."""
    compare = case.get("compare", {})
    if compare.get("how") == "form":
        return compare
    want = case["expect"]
    kind, shape = want.get("kind"), want.get("shape")
    if kind == "number" or (kind == "array" and shape == [] and want.get("dtype") != "bool"):
        return {"type": "number"}
    if kind == "array" and want.get("dtype") != "bool":
        return (
            {"type": "numbers", "length": shape[0]}
            if len(shape) == 1
            else {"type": "matrix", "shape": shape}
        )
    return {"str": {"type": "choice"}, "list": {"type": "choices"}}.get(kind)


# --------------------------------------------------------------------------- running

NOT_WRITTEN = "NotWritten"
"""Error type that :func:`evaluate` records for a function whose body is still a stub."""

_LIBRARY = tuple(os.path.dirname(m.__file__ or "") + os.sep for m in (np, os, json)) + (__file__,)


def _is_stub(func):
    """True for a function whose body is only a docstring, ``...``, ``pass`` or ``return None``."""
    code = getattr(getattr(func, "__wrapped__", func), "__code__", None)
    if code is None:
        return False
    consts = [c for c in code.co_consts if not isinstance(c, str)]
    return not code.co_names and all(c is None or c is Ellipsis for c in consts)


OWN_CHECK = "raised by your own check"
"""Marks an exception that a ``raise`` statement of the submission raised (see :func:`evaluate`)."""


def _student_line(err):
    """``at line N of your f: <source>``: the innermost line of the submission that raised
    (said to be "your own check" when it is a ``raise`` statement of the submission)."""
    tb, where, last = err.__traceback__, None, None
    while tb is not None:
        code = tb.tb_frame.f_code
        if not code.co_filename.startswith(_LIBRARY):
            where = (code, tb.tb_lineno)
        last = tb
        tb = tb.tb_next
    if where is None:
        return ""
    code, lineno = where
    own = last.tb_frame.f_code is code and code.co_code[last.tb_lasti : last.tb_lasti + 1] == bytes(
        [dis.opmap["RAISE_VARARGS"]]
    )
    text = linecache.getline(code.co_filename, lineno).strip()
    n = lineno - code.co_firstlineno + 1
    name = "code" if code.co_name.startswith("<") else code.co_name
    return f"\n  {OWN_CHECK + ', ' if own else ''}at line {n} of your {name}" + (
        f": {text[:160]}" if text else ""
    )


_EXCEPTION_HINTS = (
    (
        "out of bounds for array of dimension",
        "count axes from the end (axis=-1, -2) so that one input and a batch both work",
    ),
    (
        "could not be broadcast together",
        "the shapes do not fit together: check what you index "
        "or stack ([..., k] takes component k of every row of a batch)",
    ),
    ("matmul: Input operand", "`@` needs the inner sizes to agree, (n, n) @ (n,)"),
    (
        "too many indices",
        "an index with more axes than the array has: index from the end "
        "([..., k]) so that one input and a batch both work",
    ),
    ("einstein sum subscripts", "the einsum subscripts do not fit the shapes of the arguments"),
    (
        "is out of bounds for axis",
        "an index past the end of an axis: a single input and a batch "
        "have different axes, index from the end ([..., k])",
    ),
    (
        "all input arrays must have the same shape",
        "np.stack needs pieces of one shape: broadcast them first (np.broadcast_arrays)",
    ),
    (
        "could not broadcast input array from shape",
        "the block you assign does not fit the slice "
        "you assign it to: check the slice's rows and columns",
    ),
    (
        "as a data type",
        "a value where numpy expects a dtype: np.asarray(x, float) takes the value first",
    ),
    ("only integer scalar arrays can be converted", "an array where an index or a size belongs"),
)


def _exception_hint(message):
    for needle, hint in _EXCEPTION_HINTS:
        if needle in message:
            return f"\n  ({hint})"
    return ""


def evaluate(func: Any, case: dict[str, Any]) -> dict[str, Any]:
    """Call ``func`` on the case's inputs and return the encoded result (or the exception raised,
    with the line of the submission it came from; a stub gives the error type ``NotWritten``).

    >>> def rotz(theta):
    ...     "3x3 rotation about z."
    ...     ...
    >>> evaluate(rotz, {"args": [encode(0.5)]})["type"]
    'NotWritten'

    For a value case (``case["kind"] == "value"``) ``func`` is the student's value itself: it is
    encoded (in its :func:`answer` form), never called.
    """
    if case.get("kind") == "value":
        try:
            return encode(answer(func))
        except Exception as err:  # an odd object: feedback, not a crash
            return error(err)
    try:
        args = [decode(a) for a in case["args"]]
        kwargs = {k: decode(v) for k, v in case.get("kwargs", {}).items()}
        value = func(*args, **kwargs)
    except Exception as err:  # the student's exception is feedback, not a crash
        if isinstance(err, NotImplementedError) or type(err).__name__ == NOT_WRITTEN:
            return {"kind": "error", "type": NOT_WRITTEN, "message": "not written yet"}
        line = text(_student_line(err), MAX_MESSAGE // 2)
        return dict(error(err), message=text(err, MAX_MESSAGE - len(line)) + line)
    if value is None and _is_stub(func):
        return {"kind": "error", "type": NOT_WRITTEN, "message": "not written yet"}
    try:
        return encode(value)
    except Exception as err:  # a value that cannot be plain data (an int too large for a float)
        return error(err)


@dataclass(frozen=True)
class Verdict:
    """Outcome of one case: passed or not, the points earned, and the feedback."""

    passed: bool
    points: float
    message: str
    cause: str | None = None
    """The named cause of a failure (a catalogued mistake or a relation that explains every
    failing case of the function), without the case's inputs; None if there is none."""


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


NEAR_MISS = "close, but outside the tolerance (float32 arithmetic or a rounded constant?)"


def _near_miss(got, want, compare):
    """The largest difference of two numeric (not boolean) results if it is below 1e-3 (a slip
    of precision, not of formula), else None."""
    g, w = _as_numeric(got), _as_numeric(want)
    if g is None or w is None or g.dtype == bool or w.dtype == bool or g.shape != w.shape:
        return None
    worst = _close(g, w, compare)[1]
    return worst if worst is not None and worst < 1e-3 else None


def _close(got, want, compare):
    """Compare two numeric arrays of equal shape as the case says; returns (ok, worst error)."""
    if want.dtype == bool or compare.get("how") == "exact":
        return bool(np.array_equal(got, want)), None
    diff = difference(got, want, compare)  # angles: the wrapped difference
    ok = within(got, want, compare)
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
        return (
            items is not None
            and len(items) == len(want["items"])
            and all(_matches(g, w, compare) for g, w in zip(items, want["items"]))
        )
    g, w = _as_numeric(got), _as_numeric(want)
    if g is None or w is None or g.shape != w.shape or (w.dtype == bool) != (g.dtype == bool):
        return False
    return _close(g, w, compare)[0]


def _structure_problem(got, want):
    """Say what is wrong with the type or shape of a function's result, or None if it is
    comparable (the form of a value answer is :func:`form_problem`'s to judge)."""
    kind = got.get("kind")
    if want.get("kind") == "error" and kind == "error" and got.get("type") != NOT_WRITTEN:
        if got.get("type") == want.get("type"):
            return None  # the expected exception: _matches accepts it
        return f"raised {got['type']}: {got['message']}; expected {want['type']} for this input"
    if kind == "error" and got.get("type") == NOT_WRITTEN:
        return "not written yet: replace the `...` in the function's body with your code"
    if kind == "error" and OWN_CHECK in got.get("message", ""):
        return (
            f"your own check refused an input it should accept (check its condition and "
            f"the values it tests): {got['type']}: {got['message']}"
        )
    if kind == "error":
        return f"raised {got['type']}: {got['message']}{_exception_hint(got['message'])}"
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
        return (
            f"expected {'a text' if want['kind'] == 'str' else 'a set of options'}, "
            f"got {_describe(got)}"
        )
    w = _as_numeric(want)
    if kind in ("list", "tuple") and want.get("kind") == "array":
        return (
            f"returned a {kind}; expected a numpy array of shape {tuple(w.shape)} "
            f"(build it with np.array(...) or np.stack(...))"
        )
    g = _as_numeric(got)
    if g is None:
        return f"returned {_describe(got)}; expected {_describe(want)}"
    if w.dtype == bool and g.dtype != bool:
        return f"should return True or False, got {_describe(got)}"
    if g.shape != w.shape:
        hint = ""
        if w.ndim and g.shape == w.shape[1:]:
            hint = " (the batch axis is missing: does your function broadcast over arrays?)"
        elif w.ndim and g.ndim == w.ndim + 1 and g.shape[-2:] == (w.shape[-1],) * 2:
            hint = (
                " (a matrix where a vector belongs: `*` multiplies entry by entry, a matrix "
                "times a vector is `@`)"
            )
        elif g.ndim and g.shape[1:] == w.shape:
            hint = (
                " (an extra leading axis: one input gives one result; check how you build "
                "the batch shape)"
            )
        elif g.shape == w.shape[::-1] and w.ndim > 2:
            hint = (
                " (every axis in reverse order: `.T` of a batch reverses all its axes, not "
                "the last two of each item)"
            )
        elif g.shape == w.shape[::-1]:
            hint = (
                " (every axis in reverse order: the batch axis must come first, each result "
                "along the last axis)"
            )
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
    ok = residual <= c.get("atol", TOLERANCE) * (1 + c["l1"] + c["l2"])
    sign = np.sign(np.sin(np.asarray(q[1], dtype=float)))
    want = 1 if c.get("elbow", "down") == "down" else -1
    branch_ok = bool(np.all((sign == want) | (np.abs(np.sin(q[1])) < 1e-6)))
    return ok and branch_ok, residual, branch_ok


def _outcome(case, got, reference):
    """``(passed, problem)`` of one encoded result: problem is the type/shape/IK text or None."""
    want = case["expect"]
    compare = case.get("compare", {"how": "allclose"})
    problem = _structure_problem(got, want)
    if problem is None and compare.get("how") == "ik_2r" and reference is not None:
        try:
            ok, residual, branch_ok = _ik_residual_ok(case, got, reference)
        except (ValueError, TypeError, KeyError) as err:  # joint angles the FK refuses
            return False, f"fk_2r of your joint angles could not be evaluated ({err})"
        if ok:
            return True, None
        return False, (
            "the joint angles put the tip in the right place but on the other elbow "
            "branch (check the sign of q2)"
            if residual <= 1e-6 and not branch_ok
            else f"fk_2r of your joint angles misses the target by {residual:.3g} m"
        )
    if problem is None and _matches(got, want, compare):
        return True, None
    return False, problem


def _with_arrays(case):
    """The case with each mistake's value also as a float array (for :mod:`kinlab.diagnose`)."""
    mistakes = [
        dict(m, array=as_array(decode(m["value"])))
        for m in case.get("mistakes", ())
        if m["value"].get("kind") != "error"
    ]
    return dict(case, mistakes=mistakes, arg_arrays=[as_array(_decoded(a)) for a in case["args"]])


def _diagnosis(context, reference):
    """The :class:`kinlab.diagnose.Diagnosis` of the failing value cases in ``context``."""
    failing = []
    for case, got in context:
        if not isinstance(got, dict) or "kind" not in got or case["expect"].get("kind") == "error":
            continue
        passed, problem = _outcome(case, got, reference)
        g, w = as_array(_decoded(got)), as_array(_decoded(case["expect"]))
        if passed or g is None or w is None or g.shape != w.shape:
            continue
        if problem and not problem.startswith("fk_2r of your joint angles misses"):
            continue  # a type, shape or NaN problem has its own message
        failing.append((_with_arrays(case), g, w))
    return diagnose(failing)


def _decoded(data):
    try:
        return decode(data)
    except (ValueError, TypeError, KeyError):
        return None


def _ik_tip_hint(case, got, reference):
    """Where the returned joint angles put the tip, relative to the target (trusted runners)."""
    c = case["compare"]
    try:
        q1, q2 = (np.asarray(decode(v), dtype=float) for v in got["items"])
        tip = np.asarray(reference["fk_2r"](q1, q2, c["l1"], c["l2"]))[..., :2]
    except (ValueError, TypeError, KeyError):
        return None
    target = np.asarray(c["target"], dtype=float)
    tol = 1e-6 * (1 + c["l1"] + c["l2"])
    reach = np.hypot(tip[..., 0], tip[..., 1]) - np.hypot(target[..., 0], target[..., 1])
    turn = np.arctan2(tip[..., 1], tip[..., 0]) - np.arctan2(target[..., 1], target[..., 0])
    turn = (turn + np.pi) % (2 * np.pi) - np.pi
    if np.all(np.abs(tip - target * [1, -1]) <= tol):
        return (
            "the tip lands on the target mirrored in the x axis (py negated): check the sign "
            "of q1 and of the atan2 terms"
        )
    if np.all(np.abs(tip - target[..., ::-1]) <= tol):
        return "the tip lands at (py, px): x and y swapped (the order of the atan2 arguments?)"
    if np.all(np.abs(reach) <= tol):
        return (
            f"the tip is at the right distance from the base but turned around it (by up to "
            f"{np.max(np.abs(turn)):.3g} rad): q2 fits, q1 is off"
        )
    if np.all(np.abs(turn) <= 1e-6):
        return (
            f"the tip is in the right direction from the base but {np.max(np.abs(reach)):.3g}"
            f" m off in reach: check q2 (the law of cosines gives cos q2)"
        )
    return None


def _shows(got, wrong, want, compare):
    """True if the answer ``got`` shows the mistake whose answer is ``wrong`` (value questions).

    It does if it is that answer, or, for a set of options or a list of numbers, if it is wrong
    in every place where ``wrong`` is, in the same way (each option this misconception adds or
    leaves out, each count it gives), whatever else it gets wrong: so an answer with two mistakes
    names both, and a misconception is never named for an answer it explains only in part.

    >>> want, wrong = encode(answer({"A", "C"})), encode(answer({"A", "B", "C", "D"}))
    >>> _shows(encode(answer({"A", "B", "D"})), wrong, want, {"how": "exact"})
    True
    >>> _shows(encode(answer({"A", "B"})), wrong, want, {"how": "exact"})  # B, but not D
    False
    """
    if _matches(got, wrong, compare):
        return True
    if want.get("kind") == "list" and got.get("kind") == "list" and got.get("items") is not None:
        g, m, w = ({item.get("value") for item in d["items"]} for d in (got, wrong, want))
        return bool(m ^ w) and (m ^ w) <= (g ^ w)
    g, m, w = _as_numeric(got), _as_numeric(wrong), _as_numeric(want)
    if (
        g is None
        or m is None
        or w is None
        or not g.shape == m.shape == w.shape
        or w.dtype == bool
        or g.dtype == bool
        or w.ndim != 1
    ):
        return False
    tol = {"rtol": compare.get("rtol", 0.0), "atol": compare.get("atol", 0.0)}
    g, m, w = (x.astype(float) for x in (g, m, w))
    footprint = ~np.isclose(m, w, **tol)
    return bool(footprint.any() and np.isclose(g, m, **tol)[footprint].all())


def _wrong_parts(got, want, compare):
    """Where a set of options or a list of numbers differs from the answer, in words (an option
    chosen that is not right, told apart from one left out), or None for another kind.

    >>> _wrong_parts(encode(answer({"A", "D"})), encode(answer({"A", "B"})), {"how": "exact"})
    'chosen but not right: D; right but not chosen: B'
    >>> _wrong_parts(encode(answer([2, 1, 0])), encode(answer([2, 2, 0])), {"how": "exact"})
    'wrong: entry 1 (counted from 0); the others are right'
    """
    if want.get("kind") == "list" and got.get("kind") == "list" and got.get("items") is not None:
        g, w = ({str(item.get("value")) for item in d["items"]} for d in (got, want))
        parts = [
            f"{what}: {', '.join(sorted(items))}"
            for what, items in (("chosen but not right", g - w), ("right but not chosen", w - g))
            if items
        ]
        return "; ".join(parts) or None
    g, w = _as_numeric(got), _as_numeric(want)
    if (
        g is None
        or w is None
        or g.shape != w.shape
        or w.ndim != 1
        or w.size < 2
        or w.dtype == bool
        or g.dtype == bool
    ):
        return None
    tol = {"rtol": compare.get("rtol", 0.0), "atol": compare.get("atol", 0.0)}
    wrong = [int(i) for i in np.flatnonzero(~np.isclose(g.astype(float), w.astype(float), **tol))]
    if not wrong or len(wrong) == w.size:  # all wrong: nothing to tell apart
        return None
    entries = "entry" if len(wrong) == 1 else "entries"
    return f"wrong: {entries} {', '.join(map(str, wrong))} (counted from 0); the others are right"


def _judge_value(case, got, points, call, compare):
    """:func:`judge` for a value case: its form (:func:`form_problem`, the one judge of it), then,
    for a case with an answer, the answer with every misconception that produces one of its wrong
    options or counts (:func:`_shows`); the answer is never printed."""
    form = _form_of(case)
    problem = form_problem(got, form) if form is not None else None
    if compare.get("how") == "form":  # a value case that checks only the form of the answer
        if problem is None:
            return Verdict(
                True, points, f"{call}: the form is right (the value is checked by the autograder)"
            )
        return Verdict(False, 0.0, f"{call}: {problem}")
    if got.get("kind") == "none" or got.get("type") == "ellipsis":
        return Verdict(
            False,
            0.0,
            f"{call}: is not set: assign your answer in place of the ... and run the cell",
        )
    want = case["expect"]
    if form is None:  # an answer of a kind the forms do not cover: as a function's result
        problem = _structure_problem(got, want)
    if problem is None and _matches(got, want, compare):
        return Verdict(True, points, f"{call}: ok")
    named = named_mistakes(case, got)
    lines = [f"{call}: {problem or f'{_shown(got)} is not the answer'}"]
    lines += [f"  likely mistake ({m['name']}): {m['hint']}" for m in named]
    parts = _wrong_parts(got, want, compare) if problem is None and not named else None
    if parts:  # no misconception explains it all: say where it is wrong
        lines.append(f"  {parts}")
    if case.get("note") and not named:
        lines.append(f"  note: {case['note']}")
    cause = "; ".join(f"{m['name']}: {m['hint']}" for m in named) or None
    return Verdict(False, 0.0, "\n".join(lines), cause)


_CACHE: dict[str, Any] = {"context": None, "reference": None, "diagnosis": None}
REFUSES_ONLY = (
    "passes none of its cases on valid input: refusing bad input earns points only "
    "from a function that also computes"
)


def _computes(context, reference):
    """Whether the function of ``context`` (its ``(case, got)`` pairs) passes at least one case on
    valid input, or has none in the context: what earns it the points of its bad-input cases (a
    function that always raises would otherwise earn them all). :func:`judge` gives it the cases
    as visible as the bad-input one (public with public, hidden with hidden): the cases that the
    notebook's, Gradescope's and the batch grader's runs all hold.

    >>> bad = {"function": "f", "args": [], "kwargs": {}, "expect": {"kind": "error", "type": "ValueError"}}
    >>> good = {"function": "f", "args": [], "kwargs": {}, "expect": {"kind": "number", "value": 1.0}}
    >>> raised = {"kind": "error", "type": "ValueError", "message": ""}
    >>> _computes([(bad, raised), (good, raised)], None), _computes([(bad, raised)], None)
    (False, True)
    """
    valid = [
        (c, g)
        for c, g in context
        if c["expect"].get("kind") != "error" and c.get("kind") != "value"
    ]
    return not valid or any(
        isinstance(g, dict) and "kind" in g and _outcome(c, g, reference)[0] for c, g in valid
    )


def judge(
    case: dict[str, Any],
    got: dict[str, Any],
    reference: Mapping[str, Callable[..., object]] | None = None,
    context: list[tuple[dict[str, Any], dict[str, Any]]] | None = None,
) -> "Verdict":
    """Compare an encoded result with the case; trusted code, never runs the submission.

    ``reference`` (trusted runners only) maps function names to reference callables, for
    comparisons that need them (IK graded by the FK residual). ``context`` lists ``(case, got)``
    for every case of the same function that was run (this one included; default: this one
    alone): a cause is named only if it explains every failing case of the context.
    """
    points = float(case.get("points", 1))
    call = _call_text(case)
    want = case["expect"]
    if not isinstance(got, dict) or "kind" not in got:
        return Verdict(False, 0.0, f"{call}: the result could not be read")
    compare = case.get("compare", {"how": "allclose"})
    if case.get("kind") == "value":
        return _judge_value(case, got, points, call, compare)
    passed, problem = _outcome(case, got, reference)
    context = [(case, got)] if context is None else context
    if (
        passed
        and case["expect"].get("kind") == "error"
        and not _computes(
            [(c, g) for c, g in context if bool(c.get("hidden")) == bool(case.get("hidden"))],
            reference,
        )
    ):
        return Verdict(
            False,
            0.0,
            f"{call}: raised {case['expect']['type']} as it should, but "
            f"{case['function']} {REFUSES_ONLY}",
        )
    if passed:
        return Verdict(True, points, f"{call}: ok")
    if _CACHE["context"] is context and _CACHE["reference"] is reference:
        found = _CACHE["diagnosis"]
    else:
        found = _diagnosis(context, reference)
        _CACHE.update(context=context, reference=reference, diagnosis=found)
    lines = [
        f"{call}: {problem}"
        if problem
        else f"{call}: expected {_describe(want)}, got {_describe(got)}"
    ]
    comparable = problem is None or problem.startswith("fk_2r of your joint angles misses")
    cause = found.cause if comparable and found.cause else None
    if problem is None and not cause:
        worst = _near_miss(got, want, compare)
        if worst is not None:
            lines.append(f"  largest difference {worst:.3g}: {NEAR_MISS}")
    if problem and problem.startswith("fk_2r of your joint angles misses"):
        lines += [f"  {h}" for h in [_ik_tip_hint(case, got, reference)] if h]
    if cause and found.kind == "mistake":
        lines.append(f"  likely mistake ({found.name}): {cause}")
    elif cause:
        lines.append(f"  what went wrong, in every failing case: {cause}")
    if comparable and found.where and (not cause or found.kind == "mistake"):
        lines.append(f"  {found.where}")
    if case.get("note") and not cause:
        lines.append(f"  note: {case['note']}")
    return Verdict(
        False,
        0.0,
        "\n".join(lines),
        cause and (f"{found.name}: {cause}" if found.kind == "mistake" else cause),
    )


def check(
    func: Callable[..., object],
    case: dict[str, Any],
    reference: Mapping[str, Callable[..., object]] | None = None,
) -> "Verdict":
    """Run one case in this process; raise ``AssertionError`` with the feedback if it fails."""
    verdict = judge(case, evaluate(func, case), reference)
    assert verdict.passed, verdict.message
    return verdict


def load_cases(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a case file (JSON) written by the instructor tooling."""
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


_GROUP_WORDS = {  # group: (one hidden case of it, what its cases check: see hidden_checks)
    "random": ("a random case", "random inputs"),
    "edge": ("an edge case", "edge cases"),
    "batch": ("a batch", "batches"),
    "errors": ("a case that must raise an error", "bad input (ValueError)"),
    "euler": ("a case of method='euler'", "method='euler'"),
    "exact": ("a case of method='exact'", "method='exact'"),
    "midpoint": ("a case of method='midpoint'", "method='midpoint'"),
}
"""Words for the groups of a function question (grader.exercises names them). A question of
several functions has a group named after each (``rotx``): "a case of rotx"."""

_ANSWER_WORDS = {
    "cw": "the clockwise circle",
    "targets": "the targets of the question",
    "human": "the human arm",
    "epuck": "the e-puck",
    "car": "the car",
}
"""What the hidden group of a value question is about, where its name is a code (``cw``); a
group named after its variable (``redundant``) or ``value`` needs no words: "the value of X"."""


def _answer_words(group, variables, about="{} ({})"):
    """``the value of X`` / ``the values of X and Y``, with what they are about if that has words
    (put together as ``about`` says)."""
    what = f"the value{'s' * (len(variables) > 1)} of {joined(variables)}"
    return about.format(what, _ANSWER_WORDS[group]) if group in _ANSWER_WORDS else what


def _case_kind(case):
    """What kind of case this is, in words that show none of its inputs (never a group's code).

    >>> _case_kind({"group": "cw", "function": "circle_wheels_cw", "kind": "value"})
    'the value of circle_wheels_cw, the clockwise circle'
    """
    group = case.get("group") or ""
    if case.get("kind") == "value":
        kind = _answer_words(group, [case["function"]], "{}, {}")
        return kind + (f": {case['note']}" if case.get("note") else "")
    kind = _GROUP_WORDS.get(group, ("a case",))[0]
    if group and group == case.get("function"):  # a question of several functions: one group each
        kind = f"a case of {group}"
    first = case["args"][0] if case.get("args") else {}
    if group == "batch" and first.get("kind") == "array" and first.get("shape"):
        kind = f"a batch of {counted(first['shape'][0], 'input')}"
    return kind + (f": {case['note']}" if case.get("note") else "")


def hidden_checks(cases: Iterable[dict[str, Any]]) -> list[str]:
    """What the hidden tests of a question's ``cases`` check, in words, one phrase for each hidden
    group in order (what the pass note of its public test says: ``grader.exercises.assign.pass_note``).

    >>> hidden_checks([{"group": "public", "function": "f", "points": 1, "hidden": False},
    ...                {"group": "random", "function": "f", "points": 1, "hidden": True},
    ...                {"group": "cw", "function": "x_cw", "kind": "value", "points": 1,
    ...                 "hidden": True}])
    ['random inputs', 'the value of x_cw (the clockwise circle)']
    """
    cases = list(cases)
    functions = {c["function"] for c in cases if c.get("kind") != "value"}
    out, own = [], []
    for group, _, hidden in groups(cases):
        members = [c for c in cases if c["group"] == group]
        if not hidden:
            continue
        if all(c.get("kind") == "value" for c in members):
            out.append(_answer_words(group, list(dict.fromkeys(c["function"] for c in members))))
        elif group in functions:  # one group per function (a question of several functions)
            own.append(group)
        else:
            out.append(_GROUP_WORDS.get(group, ("", "more cases"))[1])
    if own:
        out.append(f"each of {joined(own)} on its own" if len(own) > 1 else f"{own[0]} on its own")
    return out


def _error_type(got):
    """The exception's type name if it is one of Python's own, else a word for it: a class the
    submission makes can be named after anything, its inputs included."""
    import builtins

    cls = getattr(builtins, str(got.get("type")), None)
    if isinstance(cls, type) and issubclass(cls, BaseException):
        return cls.__name__
    return "an exception of its own class"


def named_mistakes(case: dict[str, Any], got: dict[str, Any]) -> list[dict[str, Any]]:
    """The catalogued mistakes of ``case`` that the encoded result ``got`` shows (under the case's
    comparison; for a value question, any wrong option or count that the mistake produces): what
    "likely mistake" names for this one case."""
    compare = case.get("compare", {"how": "allclose"})
    if not isinstance(got, dict) or "kind" not in got:
        return []
    if case.get("kind") == "value":
        return [
            m for m in case.get("mistakes", ()) if _shows(got, m["value"], case["expect"], compare)
        ]
    return [m for m in case.get("mistakes", ()) if _matches(got, m["value"], compare)]


def hidden_feedback(case: dict[str, Any], got: dict[str, Any], verdict: "Verdict") -> str:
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
    elif case.get("kind") == "value":  # an answer: never echoed, a hidden one not even its form
        how = (
            "is not set"
            if got["kind"] == "none" or got.get("type") == "ellipsis"
            else "is not the answer"
        )
    elif got["kind"] == "error" and got.get("type") == NOT_WRITTEN:
        how = "not written yet"
    elif (
        got["kind"] == "error"
        and want.get("kind") == "error"
        and got.get("type") == want.get("type")
    ):
        return f"{head}: raised {want['type']} as it should, but {case['function']} {REFUSES_ONLY}"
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
            f" (expected an array of shape {tuple(w.shape)})" if w is not None and w.ndim else ""
        )
    else:
        how = "returned a wrong value"
        if _near_miss(got, want, case.get("compare", {})) is not None:
            how += f": {NEAR_MISS}"
    lines = [f"{head}: {how}"]
    named = named_mistakes(case, got)
    lines += [f"  likely mistake ({m['name']}): {m['hint']}" for m in named]
    if verdict.cause and not named:  # the diagnosis names no input (kinlab.diagnose)
        lines.append(f"  what went wrong, in every failing case: {verdict.cause}")
    return "\n".join(lines)


def groups(cases: Iterable[dict[str, Any]]) -> list[tuple[str, float, bool]]:
    """The groups of a question's cases in order of appearance, with their total points and
    whether they are hidden: a group is one otter test, which earns its points only if all of its
    cases pass.

    >>> groups([{"group": "public", "points": 1, "hidden": False},
    ...         {"group": "edge", "points": 2, "hidden": True},
    ...         {"group": "public", "points": 1, "hidden": False}])
    [('public', 2.0, False), ('edge', 2.0, True)]
    """
    out: dict[str, tuple[float, bool]] = {}
    for case in cases:
        points, hidden = out.get(case["group"], (0.0, bool(case["hidden"])))
        out[case["group"]] = (points + float(case["points"]), hidden)
    return [(g, p, h) for g, (p, h) in out.items()]


def by_function(
    judged: Iterable[tuple[dict[str, Any], Any]],
) -> dict[str, list[tuple[dict[str, Any], Any]]]:
    """``{function: [(case, got), ...]}``, in order: the context :func:`judge` takes for each
    case (a named cause must explain every failing case of the same function, and a question
    may grade several functions).

    >>> sorted(by_function([({"function": "rotx"}, 1), ({"function": "roty"}, 2)]))
    ['rotx', 'roty']
    """
    out: dict[str, list[tuple[dict[str, Any], Any]]] = {}
    for case, got in judged:
        out.setdefault(case["function"], []).append((case, got))
    return out


def check_cases(
    namespace: Mapping[str, object],
    cases: list[dict[str, Any]],
    reference: Mapping[str, Callable[..., object]] | None = None,
    context_cases: Iterable[dict[str, Any]] = (),
) -> None:
    """Run several cases against functions looked up by name in ``namespace`` (e.g. ``globals()``).

    All cases run; the ``AssertionError`` lists every failure, so one test reports them together.
    ``context_cases`` (more cases of the same functions, not scored here) take part in deciding
    which cause explains every failing case of a function. A hidden case (``"hidden": true``)
    reports only :func:`hidden_feedback`.
    """
    results: dict[int, dict[str, Any]] = {}
    unique = list({id(c): c for c in [*cases, *context_cases]}.values())  # first occurrences
    for case in unique:
        func = namespace.get(case["function"])
        if callable(func) or (case.get("kind") == "value" and case["function"] in namespace):
            results[id(case)] = evaluate(func, case)  # a value is encoded, never called
    contexts = by_function([(c, results[id(c)]) for c in unique if id(c) in results])
    failed: dict[str, int] = {}
    total: dict[str, int] = {}
    messages: list[tuple[str, str | None]] = []  # (function, message) of every failing case
    for case in cases:
        function = case["function"]
        total[function] = total.get(function, 0) + 1
        if id(case) not in results:
            messages.append((function, None))
            continue
        got = results[id(case)]
        verdict = judge(case, got, reference, contexts[function])
        if not verdict.passed:
            messages.append(
                (
                    function,
                    hidden_feedback(case, got, verdict) if case.get("hidden") else verdict.message,
                )
            )
            failed[function] = failed.get(function, 0) + 1
    stubs = [
        f
        for f in failed
        if all(
            results.get(id(c), {}).get("type") == NOT_WRITTEN for c in cases if c["function"] == f
        )
    ]
    values = {c["function"] for c in cases if c.get("kind") == "value"}
    failures: list[str] = []  # in the order of the cases: the same text on every run
    told: set[str] = set()
    for function, message in messages:
        if message is not None and function not in stubs:
            failures.append(message)
        elif function not in told:  # a stub or a missing name: one line, not one per case
            told.add(function)
            failures.append(
                f"{function} is not defined: run the cell that "
                f"{'assigns' if function in values else 'defines'} it"
                if message is None
                else f"your {function} is not written yet: replace the `...` in its body with your code"
            )
    if failures:
        head = "; ".join(
            f"your {f} fails {k} of {counted(total[f], 'case')}"
            for f, k in failed.items()
            if f not in stubs
        )
        raise Feedback((head + ":\n" if head else "") + _once(failures))


class Feedback(AssertionError):
    """The failures of a check, as the student reads them: in ``grader.check``'s output otter
    shows this text alone (see :func:`_otter_shows_feedback_alone`), not its harness line."""


def _otter_shows_feedback_alone():
    """Make otter's exception-based tests show a :class:`Feedback` as its text alone.

    otter (7.0) prints a failed test as ``Error at line N in test q:``, the test file's line that
    raised (``check_group(..., 'cases/a.json', ...)``) and ``AssertionError: `` before the text,
    whose closing quote it strips; it has no option to leave them out. Its test module is loaded
    before it runs a test, so the first check installs this rendering in the student's kernel;
    any other exception keeps otter's own message. Presentation only: nothing graded changes.
    """
    otter_tests = sys.modules.get("otter.test_files.exception_test")
    cls = getattr(otter_tests, "ExceptionTestFile", None)
    original = getattr(cls, "_generate_error_message", None)
    if original is None or getattr(original, "kinlab", False):
        return

    def message(self, excp, context=0):
        return str(excp) if isinstance(excp, Feedback) else original(self, excp, context)

    message.kinlab = True  # type: ignore[attr-defined]
    cls._generate_error_message = message  # type: ignore[union-attr]


def _once(messages):
    """The failure messages, with a diagnosis line that repeats an earlier one left out."""
    seen, out = set(), []
    for message in messages:
        first, *rest = message.splitlines()
        out.append(first)
        for line in rest:
            if not line.startswith("  note:") and line in seen:
                continue
            seen.add(line)
            out.append(line)
    return "\n".join(out)


def check_group(
    namespace: Mapping[str, object],
    path: str | os.PathLike[str],
    question: str,
    group: str,
    reference: Mapping[str, Callable[..., object]] | None = None,
) -> None:
    """Run the cases of one ``question`` and ``group`` from a case file (one otter test cell).

    ``namespace`` maps function names to the student's functions (e.g. ``{"rotz": rotz}``); the
    ``AssertionError`` lists every failing case of the group. The question's other cases in the
    file are run too, so that a named cause explains all of them.
    """
    _otter_shows_feedback_alone()
    every = load_cases(path)["questions"].get(question, ())
    cases = [c for c in every if c.get("group") == group]
    if not cases:
        raise LookupError(f"no cases for question {question!r}, group {group!r} in {path}")
    check_cases(namespace, cases, reference, context_cases=every)
