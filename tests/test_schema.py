"""The one schema of encoded values (:mod:`kinlab.schema`): whatever a student's function returns
or raises, :func:`kinlab.checks.encode`/``evaluate`` give a value the parent's validator accepts,
and the validator refuses what no encoder writes (the forgeries of ``tests/corpus/class``)."""

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab import schema
from kinlab.checks import encode, evaluate

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.floats(),
    st.text(),
    st.complex_numbers(),
    st.binary(),
)
values = st.recursive(
    scalars,
    lambda inner: (
        st.lists(inner, max_size=70) | st.tuples(inner, inner) | st.dictionaries(st.text(), inner)
    ),
    max_leaves=80,
)
arrays = st.builds(
    lambda shape, dtype, seed: np.random.default_rng(seed).normal(size=shape).astype(dtype),
    st.lists(st.integers(0, 4), max_size=3) | st.lists(st.integers(1, 2), max_size=12),
    st.sampled_from(
        ["float64", "float32", ">f8", "<i2", "int64", "uint8", "float16", "longdouble", "bool"]
    ),
    st.integers(0, 9),
)


def _through_the_pipe(data):
    """What the parent reads: the JSON the sandbox writes (``allow_nan=False``), parsed back."""
    return json.loads(json.dumps(data, allow_nan=False))


@given(st.one_of(values, arrays))
def test_every_returned_value_encodes_to_valid_plain_data(value):
    got = evaluate(lambda: value, {"args": [], "kwargs": {}})
    assert schema.validate(_through_the_pipe(got)) == got


@given(st.text(), st.integers(), st.characters(min_codepoint=0xD800, max_codepoint=0xDFFF))
def test_every_exception_encodes_to_valid_plain_data(message, number, surrogate):
    for err in (
        ValueError(message + surrogate),
        OverflowError(number),
        KeyError(surrogate),
        type("E" + message.replace("\x00", "")[:500], (Exception,), {})(message),
    ):

        def raises(err=err):
            raise err

        got = evaluate(raises, {"args": [], "kwargs": {}})
        assert schema.validate(_through_the_pipe(got)) == got
        assert len(got["message"]) <= schema.MAX_MESSAGE


def test_huge_python_int_is_an_error_not_a_number():
    got = evaluate(lambda: 10**400, {"args": [], "kwargs": {}})
    assert got["kind"] == "error" and got["type"] == "OverflowError"


@pytest.mark.parametrize(
    "forged, words",
    [
        ({"kind": "number", "value": 10**400}, "not a float"),
        ({"kind": "number", "value": 1}, "not a float"),
        ({"kind": "number", "value": float("inf")}, "not a float"),
        ({"kind": "array", "dtype": "float64", "shape": [1], "value": [10**400]}, "not a float"),
        ({"kind": "str", "value": "\ud800"}, "lone surrogate"),
        ({"kind": "str", "value": "x" * 201}, "at most 200"),
        ({"kind": "error", "type": "E", "message": "x" * 301}, "at most 300"),
        (
            {
                "kind": "list",
                "items": [
                    {
                        "kind": "list",
                        "items": [
                            {
                                "kind": "list",
                                "items": [
                                    {"kind": "list", "items": [{"kind": "list", "items": []}]}
                                ],
                            }
                        ],
                    }
                ],
            },
            "nested deeper",
        ),
        ({"kind": "list", "items": None, "length": 10**30}, "bad length"),
        ({"kind": "other", "type": "x", "code": "os.system"}, "keys"),
    ],
)
def test_forgeries_are_refused_by_name(forged, words):
    with pytest.raises(schema.Malformed, match=words):
        schema.validate(forged)


def test_encoder_depth_is_the_validators():
    deep = []
    for _ in range(10):
        deep = [deep]
    data = encode(deep)
    assert schema.validate(data) == data
    for _ in range(schema.MAX_DEPTH):
        data = data["items"][0]
    assert data == {"kind": "list", "items": None, "length": 1}
