"""Fuzzing every public function of solutions/ with malformed input.

Every callable in each module's ``__all__`` is called a few hundred times with a mix of valid and
malformed arguments (NaN, inf, None, strings, dicts, complex numbers, ragged lists, wrong shapes,
empty arrays, zero and negative lengths, bools, objects, and huge values such as 1e308 that
overflow). Each call must either raise ``ValueError``/``TypeError`` with a message that names an
argument (or the function), or return a result that holds only finite real numbers. Seeded per
function, so a failure reproduces; the whole file runs in a few seconds. A second pass scales
valid arguments to just below the largest float64, so that every overflow guard is reached.

``ik_2r(..., unreachable="nan")`` returns NaN by design (for workspace plots); the fuzzer keeps
``unreachable="raise"`` among the valid values and throws only malformed ones at it.
"""

import dataclasses
import inspect
import re
import warnings
import zlib
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import solutions
from solutions.diffdrive import METHODS
from solutions.rotations import rot2d, rpy
from solutions.transforms import homogeneous

CALLS_PER_FUNCTION = 400
MODULES = [getattr(solutions, name) for name in solutions.__all__]
PUBLIC = [
    (module.__name__.rsplit(".", 1)[-1], name, getattr(module, name))
    for module in MODULES
    for name in module.__all__
    if callable(getattr(module, name))
]


# ----------------------------------------------------------------------------------- valid values


def _real(rng):
    """A scalar, or a small 1-D or 2-D array, of moderate real numbers."""
    shape = [(), (), (3,), (1,), (2, 3)][rng.integers(5)]
    return rng.uniform(-4, 4, shape) if shape else float(rng.uniform(-4, 4))


def _positive(rng):
    return float(rng.uniform(0.01, 2.0)) if rng.random() < 0.8 else rng.uniform(0.01, 2.0, 3)


def _rotation(rng):
    if rng.random() < 0.3:
        return rot2d(rng.uniform(-4, 4))
    return rpy(*rng.uniform(-4, 4, 3)) if rng.random() < 0.8 else rpy(*rng.uniform(-4, 4, (3, 4)))


def _transform(rng):
    R = _rotation(rng)
    return homogeneous(R, rng.uniform(-5, 5, R.shape[-1]))


def _vector(rng):
    n = rng.choice([2, 3])
    return rng.uniform(-5, 5, n) if rng.random() < 0.7 else rng.uniform(-5, 5, (4, n))


def _increments(rng):
    return rng.uniform(-2, 2, rng.integers(0, 6))


VALID = {
    **dict.fromkeys(
        [
            "theta",
            "q1",
            "q2",
            "roll",
            "pitch",
            "yaw",
            "phi",
            "phi_dot_l",
            "phi_dot_r",
            "px",
            "py",
            "ticks",
        ],
        _real,
    ),
    **dict.fromkeys(
        ["l1", "l2", "r", "d", "steps_per_rev", "wheel_radius", "axle_length", "max_wheel_speed"],
        _positive,
    ),
    "tol": lambda rng: float(10.0 ** rng.uniform(-12, -3)),
    **dict.fromkeys(["R", "B", "axes_A", "axes_B", "Rs"], _rotation),
    **dict.fromkeys(["T", "Ts"], _transform),
    **dict.fromkeys(["c", "p", "q"], _vector),
    **dict.fromkeys(["pose", "pose0", "xi_R"], lambda rng: rng.uniform(-3, 3, 3)),
    **dict.fromkeys(
        ["dphi_l", "dphi_r"],
        lambda rng: _increments(rng) if rng.random() < 0.5 else float(rng.uniform(-2, 2)),
    ),
    "name": lambda rng: "M",
    "method": lambda rng: METHODS[rng.integers(3)],
    "elbow": lambda rng: ["down", "up"][rng.integers(2)],
    "unreachable": lambda rng: "raise",
    "rotation": lambda rng: bool(rng.integers(2)),
    **dict.fromkeys(
        ["axis", "w"],
        lambda rng: rng.uniform(-3, 3, 3) if rng.random() < 0.7 else rng.uniform(-3, 3, (2, 3)),
    ),
    **dict.fromkeys(["angle", "v", "omega", "radius"], _real),
    "p_dot": lambda rng: rng.uniform(-2, 2, 2),
    "samples": lambda rng: int(rng.integers(3, 40)),
    "runs": lambda rng: int(rng.integers(1, 5)),
    "noise": lambda rng: float(rng.uniform(0, 0.2)),
    "slip": lambda rng: float(rng.uniform(0, 0.3)),
    "seed": lambda rng: int(rng.integers(0, 100)),
    **dict.fromkeys(
        ["T_WR", "T_RC"],
        lambda rng: homogeneous(rpy(*rng.uniform(-4, 4, 3)), rng.uniform(-5, 5, 3)),
    ),
    **dict.fromkeys(
        ["p_C", "p_W"], lambda rng: rng.uniform(-5, 5, [(3,), (4, 3)][rng.integers(2)])
    ),
    **dict.fromkeys(["ticks_l", "ticks_r"], lambda rng: np.cumsum(rng.integers(-50, 50, 6))),
    "straight_ticks": lambda rng: rng.integers(1, 4000, 2),
    "spin_ticks": lambda rng: np.array([-1, 1]) * rng.integers(1, 4000),
    "distance": lambda rng: float(rng.uniform(0.01, 20.0)),
    **dict.fromkeys(["q3", "q4", "d3", "h", "v_rear", "v_front"], _real),
    **dict.fromkeys(["l3", "a1", "a2", "L"], _positive),
    "alpha": lambda rng: rng.uniform(-1.5, 1.5, [(), (3,)][rng.integers(2)]),
    "lock_tol": lambda rng: float(10.0 ** rng.uniform(-12, -3)),
    "space": lambda rng: ["planar", "spatial"][rng.integers(2)],
    "bodies": lambda rng: int(rng.integers(1, 20)),
    "joints": lambda rng: "".join(rng.choice(list("RPUCS"), rng.integers(0, 12))),
    "twists": lambda rng: rng.uniform(-2, 2, (int(rng.integers(1, 5)), 2)),
    "durations": lambda rng: rng.uniform(0, 2, int(rng.integers(1, 5))),
    "steps": lambda rng: [
        (["fixed", "moving"][rng.integers(2)], "xyz"[rng.integers(3)], float(rng.uniform(-4, 4)))
        for _ in range(rng.integers(0, 5))
    ],
    "segments": lambda rng: rng.uniform([-1, -1.5, 0], [1, 1.5, 2], (int(rng.integers(1, 5)), 3)),
}
# The radius and the centre of a turn have no finite value when the wheels turn alike (straight
# ahead: +-inf, standing still: NaN): documented, and allowed there only.
NO_FINITE_CENTRE = {("diffdrive", "turning_radius"), ("diffdrive", "icc")}


# ------------------------------------------------------------------------------- malformed values


def _huge_transform(rng):
    return homogeneous(np.eye(3), rng.choice([1.0, -1.0], 3) * 1.7e308)


MALFORMED = [
    lambda rng: np.nan,
    lambda rng: np.inf,
    lambda rng: -np.inf,
    lambda rng: None,
    lambda rng: "abc",
    lambda rng: "",
    lambda rng: b"\x00",
    lambda rng: {"a": 1},
    lambda rng: {1, 2},
    lambda rng: (),
    lambda rng: [],
    lambda rng: 1 + 2j,
    lambda rng: np.array([1 + 1j, 2]),
    lambda rng: [[1.0, 2.0], [3.0]],
    lambda rng: [1.0, [2.0, 3.0]],
    lambda rng: [None, 1.0],
    lambda rng: np.zeros((2, 5)),
    lambda rng: np.zeros(0),
    lambda rng: np.zeros((0, 3)),
    lambda rng: np.zeros((0, 3, 3)),
    lambda rng: np.zeros((0, 4, 4)),
    lambda rng: np.empty((3, 0)),
    lambda rng: np.zeros((1, 1, 1, 3)),
    lambda rng: np.ones(7),
    lambda rng: 0,
    lambda rng: -1,
    lambda rng: 0.0,
    lambda rng: -0.0,
    lambda rng: -1e-3,
    lambda rng: 1e308,
    lambda rng: -1e308,
    lambda rng: np.full(3, 1.7e308),
    lambda rng: 1e-308,
    lambda rng: 5e-324,
    lambda rng: True,
    lambda rng: False,
    lambda rng: np.array([True, False]),
    lambda rng: object(),
    lambda rng: np.array(["a", "b"]),
    lambda rng: np.datetime64("2020-01-01"),
    lambda rng: 10**400,
    lambda rng: np.float32("nan"),
    lambda rng: np.longdouble("1e4000"),
    lambda rng: Decimal("1.5"),
    lambda rng: Fraction(1, 3),
    lambda rng: slice(1),
    lambda rng: Ellipsis,
    lambda rng: lambda: 0,
    lambda rng: (x for x in [1.0]),
    lambda rng: np.array([1.0, np.nan, 2.0]),
    lambda rng: [0.5, float("inf")],
    lambda rng: np.full((3, 3), 1e308),
    lambda rng: np.full((4, 4), 1e308),
    _huge_transform,
    lambda rng: 1e154 * np.eye(3),
    lambda rng: np.eye(3) * (1 + 1e-6),
    lambda rng: np.ones((3, 3)),
    lambda rng: np.diag([1.0, 1.0, -1.0]),
    lambda rng: np.zeros((4, 4)),
    lambda rng: np.eye(2)[::-1],
    lambda rng: rng.uniform(-1, 1, 3) * 1.7e308,
    lambda rng: rng.uniform(-1, 1, (3, 3)) * 1.7e308,
    lambda rng: np.array([[1.0, 0.0], [0.0, 1.0]], dtype=object),
]


# --------------------------------------------------------------------------------------- checking


def _assert_clean(result, label):
    """The result holds finite real numbers (or booleans) only, at any nesting depth.

    ``label()`` describes the call; it is evaluated only when the check fails.
    """
    if dataclasses.is_dataclass(result):
        for field in dataclasses.fields(result):
            _assert_clean(getattr(result, field.name), lambda f=field.name: f"{label()}.{f}")
        return
    if isinstance(result, (tuple, list)):
        for k, item in enumerate(result):
            _assert_clean(item, lambda k=k: f"{label()}[{k}]")
        return
    arr = np.asarray(result)
    if arr.dtype.kind not in "biuf":
        pytest.fail(f"{label()}: returned non-numeric {type(result).__name__} {arr.dtype}")
    if not np.isfinite(arr).all():
        pytest.fail(f"{label()}: returned non-finite values {arr!r:.200}")


def _arguments(func, rng):
    """Positional arguments for ``func`` as (parameter name, value) pairs: each valid or, with some
    probability, malformed."""
    args = []
    params = list(inspect.signature(func).parameters.values())
    p_bad = rng.choice([0.0, 0.2, 0.5, 1.0])
    for param in params:
        if param.kind is param.VAR_POSITIONAL:
            count = rng.integers(0, 4)
        elif param.default is not param.empty and rng.random() < 0.3:
            break  # leave this and the remaining optional arguments at their defaults
        else:
            count = 1
        for _ in range(count):
            if rng.random() < p_bad or param.name not in VALID:
                args.append((param.name, MALFORMED[rng.integers(len(MALFORMED))](rng)))
            else:
                args.append((param.name, VALID[param.name](rng)))
    return args


def _label(module, name, args, call):
    """The failing call, for the message (built only on failure: repr of arrays is slow)."""
    shown = ", ".join(f"{value!r:.60}" for _, value in args)
    return f"{module}.{name}({shown}) [call {call}]"


@pytest.mark.parametrize("module, name, func", PUBLIC, ids=[f"{m}.{n}" for m, n, _ in PUBLIC])
def test_malformed_input_raises_or_gives_finite_numbers(module, name, func):
    rng = np.random.default_rng(zlib.crc32(f"{module}.{name}".encode()))
    params = inspect.signature(func).parameters
    words = set(params) | {name, "shapes", "target"}  # a message must mention one, as a word
    outcomes = {"raised": 0, "returned": 0}
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        for call in range(CALLS_PER_FUNCTION):
            args = _arguments(func, rng)
            # require_*(name, ...) put the caller's name of the checked value in the message
            named = words | {f"{value}" for param, value in args if param == "name"}
            try:
                result = func(*(value for _, value in args))
            except (ValueError, TypeError) as err:
                message = str(err)
                if not any(re.search(rf"(?<!\w){re.escape(w)}(?!\w)", message) for w in named):
                    pytest.fail(
                        f"{_label(module, name, args, call)}: message names no argument: "
                        f"{message!r}"
                    )
                outcomes["raised"] += 1
            except Exception as err:  # noqa: BLE001 - anything else is a bug
                pytest.fail(
                    f"{_label(module, name, args, call)}: raised {type(err).__name__}: {err}"
                )
            else:
                if (module, name) in NO_FINITE_CENTRE:
                    result = _where_turning(result, dict(args), name)
                _assert_clean(result, lambda: _label(module, name, args, call))
                outcomes["returned"] += 1
    # The mix must exercise both paths, or the fuzzer is not testing anything.
    assert outcomes["raised"] > 0 and outcomes["returned"] > 0, outcomes


def _where_turning(result, args, name):
    """The entries of a turning radius or centre where the two wheel speeds differ."""
    result = np.asarray(result)
    batch = result.shape[:-1] if name == "icc" else result.shape
    differ = np.asarray(args["phi_dot_l"], dtype=float) != np.asarray(
        args["phi_dot_r"], dtype=float
    )
    return result[np.broadcast_to(differ, batch)]


def _scaled(param, value, rng):
    """A valid value blown up so that its largest entry is 0.5 to 1 times the largest float64
    (for a transform: its translation only, so that it stays a valid transform)."""
    if isinstance(value, (bool, str)):
        return value
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):  # not numbers (the steps of turn_sequence): left as they are
        return value
    part = arr[..., :-1, -1] if param in ("T", "Ts", "T_WR", "T_RC") else arr
    top = np.abs(part).max(initial=0.0)
    if top:
        part *= rng.uniform(0.5, 1.0) * np.finfo(float).max / top
    return arr


@pytest.mark.parametrize("module, name, func", PUBLIC, ids=[f"{m}.{n}" for m, n, _ in PUBLIC])
def test_huge_values_overflow_cleanly(module, name, func):
    """Valid arguments scaled towards the top of float64: an error or a finite result, never inf."""
    rng = np.random.default_rng(zlib.crc32(f"huge {module}.{name}".encode()))
    params = [
        p for p in inspect.signature(func).parameters.values() if p.kind is not p.VAR_POSITIONAL
    ]
    variadic = len(params) < len(inspect.signature(func).parameters)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        for call in range(60):
            names = [p.name for p in params]
            if variadic:
                names = names + [next(iter(inspect.signature(func).parameters))] * int(
                    rng.integers(1, 4)
                )
            args = [(n, VALID[n](rng)) for n in names]
            args = [(n, _scaled(n, v, rng) if rng.random() < 0.7 else v) for n, v in args]
            try:
                result = func(*(value for _, value in args))
            except (ValueError, TypeError):
                continue
            if (module, name) in NO_FINITE_CENTRE:
                result = _where_turning(result, dict(args), name)
            _assert_clean(result, lambda: _label(module, name, args, call))


def test_every_module_is_fuzzed():
    fuzzed = {(m, n) for m, n, _ in PUBLIC}
    for module in MODULES:
        short = module.__name__.rsplit(".", 1)[-1]
        for name in module.__all__:
            obj = getattr(module, name)
            assert callable(obj) == ((short, name) in fuzzed)
            if not callable(obj):  # constants: EPUCK, METHODS
                _assert_clean(obj if name != "METHODS" else [len(obj)], lambda: f"{short}.{name}")
    assert {m for m, _ in fuzzed} == {
        "frames",
        "rotations",
        "transforms",
        "arm2r",
        "diffdrive",
        "mobility",
        "scara",
        "steered",
    }
    assert len(fuzzed) >= 30


def test_each_parameter_has_a_valid_generator():
    for module, name, func in PUBLIC:
        for param in inspect.signature(func).parameters:
            assert param in VALID, f"{module}.{name}: no valid values for {param!r}"
