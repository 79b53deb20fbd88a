"""What an encoded value may be: the one schema that :func:`kinlab.checks.encode` writes and that
the batch grader's trusted parent checks (:func:`validate`) when a value comes back from the
sandbox. Standard library only: student notebooks import it through ``kinlab.checks``.

An encoded value is a JSON object with a ``kind``:

======  ======================================================================================
none    ``{"kind": "none"}``
bool    ``{"kind": "bool", "value": true}``
number  ``{"kind": "number", "value": 1.5}``: a finite float, or ``"nan"``, ``"inf"``, ``"-inf"``
str     ``{"kind": "str", "value": "..."}``: at most :data:`MAX_TEXT` characters
array   ``{"kind": "array", "dtype": "float64", "shape": [2], "value": [1.0, 2.0]}``: at most
        :data:`MAX_ITEMS` elements and :data:`MAX_NDIM` dimensions, floats (or the three
        names) or, for ``bool``, booleans (bigger arrays are ``other``)
list    ``{"kind": "list", "items": [...]}`` (also ``tuple``): at most :data:`MAX_LIST` items,
        nested at most :data:`MAX_DEPTH` deep; longer or deeper ones are
        ``{"kind": "list", "items": null, "length": n}``
other   ``{"kind": "other", "type": "dict"}``, optionally with a ``"repr"``
error   ``{"kind": "error", "type": "ValueError", "message": "..."}``: at most
        :data:`MAX_MESSAGE` characters
======  ======================================================================================

Every text is valid Unicode (no lone surrogates: :func:`text` replaces them), every number is a
float (never a JSON integer, which could be too large for a float), every key is one of the above.

>>> validate({"kind": "number", "value": 1.5})
{'kind': 'number', 'value': 1.5}
>>> validate({"kind": "number", "value": 10 ** 400})
Traceback (most recent call last):
...
kinlab.schema.Malformed: a number that is not a float
>>> text("bad \\ud800 surrogate")
'bad \\\\ud800 surrogate'
"""

import math
import re
from typing import Any

MAX_ITEMS = 1_000_000
"""Largest array that is recorded element by element."""
MAX_NDIM = 8
"""Most dimensions of an array recorded element by element."""
MAX_LIST = 64
"""Largest list or tuple whose items are recorded."""
MAX_DEPTH = 4
"""Deepest nesting of lists and tuples whose items are recorded."""
MAX_TEXT = 200
"""Longest string value, type name or repr."""
MAX_MESSAGE = 300
"""Longest exception message."""
MAX_LENGTH = 1 << 48
"""Largest length of a list recorded by its length only."""
SPECIAL = ("nan", "inf", "-inf")
"""Non-finite floats, as JSON has no NaN or infinity."""

_DTYPE = re.compile(r"^(bool|u?int(8|16|32|64)|float(16|32|64|96|128))$")


class Malformed(ValueError):
    """A value that is not one of the kinds above; the message says what is wrong."""


def text(value: object, limit: int = MAX_TEXT) -> str:
    """``value`` as a string of at most ``limit`` characters that is valid Unicode (lone surrogates
    become ``\\udxxx`` escapes), whatever it is; never raises.

    >>> text("x" * 500, 5), text(ValueError)
    ('xxxxx', "<class 'ValueError'>")
    """
    try:
        value = value if type(value) is str else str(value)
        if type(value) is not str:
            raise TypeError
    except BaseException:  # noqa: BLE001 - an object whose __str__ fails or lies
        return "<unprintable>"
    value = value[:limit]
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        value = value.encode("utf-8", "backslashreplace").decode("utf-8")[:limit]
    return value


def error(err: BaseException) -> dict[str, str]:
    """The encoded value of an exception: its type name and its message, as :func:`text`.

    >>> error(KeyError("k"))
    {'kind': 'error', 'type': 'KeyError', 'message': "'k'"}
    """
    return {"kind": "error", "type": text(type(err).__name__), "message": text(err, MAX_MESSAGE)}


def check_text(value: object, limit: int = MAX_TEXT, what: str = "a text") -> str:
    """``value`` if it is a string of at most ``limit`` characters with no lone surrogate."""
    if type(value) is not str or len(value) > limit:
        raise Malformed(f"{what} that is not a string of at most {limit} characters")
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise Malformed(f"{what} holding a lone surrogate (not valid Unicode)") from None
    return value


def _is_number(x):
    return (type(x) is float and math.isfinite(x)) or (type(x) is str and x in SPECIAL)


def _check_nested(value, shape, is_bool):
    if not shape:
        if not (type(value) is bool if is_bool else _is_number(value)):
            raise Malformed("an array element is not a " + ("bool" if is_bool else "float"))
        return
    if type(value) is not list or len(value) != shape[0]:
        raise Malformed("an array's values do not match its shape")
    for v in value:
        _check_nested(v, shape[1:], is_bool)


def validate(data: Any, depth: int = 0) -> Any:
    """``data`` if it is a well-formed encoded value (strict schema), else :class:`Malformed`.

    >>> validate({"kind": "pickle", "value": "..."})
    Traceback (most recent call last):
    ...
    kinlab.schema.Malformed: unknown kind 'pickle'
    """
    if type(data) is not dict:
        raise Malformed("not an encoded value")
    kind = data.get("kind")
    keys = set(data)

    def need(*names):
        if keys != {"kind", *names}:
            raise Malformed(f"a {text(kind, 20)} value with keys {text(sorted(keys), 80)}")

    if kind == "none":
        need()
    elif kind == "bool":
        need("value")
        if type(data["value"]) is not bool:
            raise Malformed("a bool that is not true or false")
    elif kind == "number":
        need("value")
        if not _is_number(data["value"]):
            raise Malformed("a number that is not a float")
    elif kind == "str":
        need("value")
        check_text(data["value"], MAX_TEXT, "a str value")
    elif kind == "array":
        need("dtype", "shape", "value")
        shape = data["shape"]
        if type(data["dtype"]) is not str or not _DTYPE.match(data["dtype"]):
            raise Malformed("an array of an unknown dtype")
        if (
            type(shape) is not list
            or len(shape) > MAX_NDIM
            or not all(type(n) is int and 0 <= n <= MAX_ITEMS for n in shape)
            or math.prod(shape) > MAX_ITEMS
        ):
            raise Malformed("an array with a bad shape")
        _check_nested(data["value"], shape, data["dtype"] == "bool")
    elif kind in ("list", "tuple"):
        if data.get("items") is None:
            need("items", "length")
            if type(data["length"]) is not int or not 0 <= data["length"] <= MAX_LENGTH:
                raise Malformed("a list of bad length")
        else:
            need("items")
            if type(data["items"]) is not list or len(data["items"]) > MAX_LIST:
                raise Malformed(f"a list whose items are not a list of at most {MAX_LIST}")
            if depth >= MAX_DEPTH:
                raise Malformed(f"lists nested deeper than {MAX_DEPTH}")
            for item in data["items"]:
                validate(item, depth + 1)
    elif kind == "other":
        need("type", *(["repr"] if "repr" in keys else []))
        for key in keys - {"kind"}:
            check_text(data[key], MAX_TEXT, f"an 'other' value's {key}")
    elif kind == "error":
        need("type", "message")
        check_text(data["type"], MAX_TEXT, "an error type")
        check_text(data["message"], MAX_MESSAGE, "an error message")
    else:
        raise Malformed(f"unknown kind {text(kind, 30)!r}")
    return data
