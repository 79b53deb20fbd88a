"""Mutation testing of the graded checks: single-change mutants of the correct solutions.

Each mutant is the master's solution of one graded function with ONE classic change, generated
from its syntax tree (never picked by hand): a flipped sign, sin for cos, a swapped index or
argument, a transpose dropped, degrees for radians, a dropped term, 2 for 1, ``*`` for ``@``,
atan for atan2, a removed check. :func:`judge_mutant` grades one the way the batch grader does
(the same cases, the same :func:`kinlab.checks.judge`), in this process; :func:`classify` says
whether it was killed and what the feedback named.

>>> ms = mutants("rotations")
>>> operators = {m.operator for m in ms}
>>> len(ms) > 50, {"cos for sin", "degrees for radians", "swapped index"} <= operators
(True, True)
"""

import ast
import copy
from dataclasses import dataclass

import numpy as np

from kinlab.checks import NOT_WRITTEN, evaluate, judge

from ..bank import ASSIGNMENTS, REFERENCE, all_cases, assignment
from ..bank.cases import Cases
from ..exercises.assign import read_master, solution_cells
from .scoring import group_scores

_TRIG = {"sin": "cos", "cos": "sin", "arcsin": "arccos", "arccos": "arcsin"}
_INDEX_SWAP = {0: (1,), 1: (0,), 2: (1,), -1: (-2, 0), -2: (-1,)}  # -1 -> 0: first for last


@dataclass(frozen=True)
class Mutant:
    """One mutant: the function it changes, the operator, where, and the module source."""

    assignment: str
    function: str
    operator: str
    line: int
    source: str

    def load(self):
        """The mutated function (executed in a fresh namespace)."""
        namespace = {}
        exec(compile(self.source, f"<mutant {self.function}>", "exec"), namespace)
        return namespace[self.function]


def _solutions(assignment):
    """{graded function: its module source (``import numpy as np``, the solution cells of the
    functions it calls, as ``ik_3r`` calls ``ik_2r``, then its own solution cell)}."""
    cells = solution_cells(read_master(assignment))
    defines = {
        n.name: cell
        for cell in cells
        for n in ast.parse(cell).body
        if isinstance(n, ast.FunctionDef)
    }
    out = {}
    for cell in cells:
        tree = ast.parse(cell)
        called = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        needed = dict.fromkeys(
            defines[f] for f in sorted(called & set(defines)) if defines[f] != cell
        )
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name in ASSIGNMENTS[assignment].functions:
                prelude = "".join(c + "\n\n" for c in needed)
                out[node.name] = "import numpy as np\n\n" + prelude + cell
    return out


def _is_np(node, names):
    return (
        isinstance(node, ast.Attribute)
        and isinstance(node.value, ast.Name)
        and node.value.id == "np"
        and node.attr in names
    )


def _np(attr):
    return ast.Attribute(ast.Name("np", ast.Load()), attr, ast.Load())


def _edits(node):
    """(operator, replacement-maker) pairs for one node; each maker returns the new node."""
    out = []
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        out.append(("flipped sign", lambda n: n.operand))
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, (ast.Add, ast.Sub)):
            other = ast.Sub() if isinstance(node.op, ast.Add) else ast.Add()
            out.append(("flipped sign", lambda n, o=other: ast.BinOp(n.left, o, n.right)))
            out.append(("dropped term", lambda n: n.left))
            out.append(("dropped term", lambda n: n.right))
        if isinstance(node.op, (ast.Mult, ast.Div)):
            out.append(("dropped term", lambda n: n.left))
        if isinstance(node.op, ast.MatMult):
            out.append(("* for @", lambda n: ast.BinOp(n.left, ast.Mult(), n.right)))
    if isinstance(node, ast.Call):
        f = node.func
        if _is_np(f, _TRIG):
            out.append(
                (
                    f"{_TRIG[f.attr].replace('arc', 'a')} for {f.attr.replace('arc', 'a')}",
                    lambda n: ast.Call(_np(_TRIG[n.func.attr]), n.args, n.keywords),
                )
            )
            out.append(
                (
                    "degrees for radians",
                    lambda n: ast.Call(
                        n.func, [ast.Call(_np("radians"), [n.args[0]], [])], n.keywords
                    ),
                )
            )
        if _is_np(f, {"arctan2"}) and len(node.args) == 2:
            out.append(
                (
                    "atan for atan2",
                    lambda n: ast.Call(
                        _np("arctan"), [ast.BinOp(n.args[0], ast.Div(), n.args[1])], []
                    ),
                )
            )
            out.append(("swapped argument", lambda n: ast.Call(n.func, n.args[::-1], n.keywords)))
        if _is_np(f, {"swapaxes"}) and node.args:
            out.append(("transpose dropped", lambda n: n.args[0]))
        if _is_np(f, {"einsum"}) and node.args and isinstance(node.args[0], ast.Constant):
            spec = node.args[0].value
            if "ij" in spec:
                out.append(
                    (
                        "transpose",
                        lambda n: ast.Call(
                            n.func,
                            [ast.Constant(n.args[0].value.replace("ij", "ji", 1))] + n.args[1:],
                            n.keywords,
                        ),
                    )
                )
        for i in range(len(node.args) - 1):  # swap neighbouring arguments (not a format string)
            if any(
                isinstance(a, ast.Constant) and isinstance(a.value, str)
                for a in node.args[i : i + 2]
            ):
                continue
            out.append(
                (
                    "swapped argument",
                    lambda n, i=i: ast.Call(
                        n.func,
                        [*n.args[:i], n.args[i + 1], n.args[i], *n.args[i + 2 :]],
                        n.keywords,
                    ),
                )
            )
    if (
        isinstance(node, (ast.List, ast.Tuple))
        and isinstance(node.ctx, ast.Load)
        and len(node.elts) >= 2
    ):
        for i in range(len(node.elts) - 1):
            out.append(
                (
                    "swapped argument",
                    lambda n, i=i: type(n)(
                        [*n.elts[:i], n.elts[i + 1], n.elts[i], *n.elts[i + 2 :]], ast.Load()
                    ),
                )
            )
    if isinstance(node, ast.Subscript):
        out += _index_edits(node)
    if (
        isinstance(node, ast.Constant)
        and type(node.value) in (int, float)
        and not isinstance(node.value, bool)
    ):
        v = node.value
        if v in (1, 1.0):
            out.append(("2 for 1", lambda n: ast.Constant(type(n.value)(2))))
        elif v in (2, 2.0):
            out.append(("2 for 1", lambda n: ast.Constant(type(n.value)(1))))
    if isinstance(node, ast.If) and any(isinstance(s, ast.Raise) for s in node.body):
        out.append(("removed check", lambda n: ast.Pass()))
    return out


def _index_edits(node):
    """Swapped index: one integer in a subscript replaced by its neighbour (0<->1, -1<->-2), or
    the last by the first (-1 -> 0)."""
    out = []
    idx = node.slice
    parts = idx.elts if isinstance(idx, ast.Tuple) else [idx]
    for k, part in enumerate(parts):
        v = part.value if isinstance(part, ast.Constant) else None
        if (
            isinstance(part, ast.UnaryOp)
            and isinstance(part.op, ast.USub)
            and isinstance(part.operand, ast.Constant)
        ):
            v = -part.operand.value
        for w in _INDEX_SWAP.get(v, ()) if type(v) is int else ():

            def make(n, k=k, w=w):
                new = copy.deepcopy(n)
                const = ast.Constant(w) if w >= 0 else ast.UnaryOp(ast.USub(), ast.Constant(-w))
                if isinstance(new.slice, ast.Tuple):
                    new.slice.elts[k] = const
                else:
                    new.slice = const
                return new

            out.append(("swapped index", make))
    return out


def _nodes(body):
    """The nodes of a function body that mutations may change (not the text of error messages)."""
    out = []

    def walk(node):
        out.append(node)
        for child in ast.iter_child_nodes(node):
            if isinstance(node, ast.Raise) or isinstance(child, ast.JoinedStr):
                continue
            walk(child)

    for stmt in body:
        walk(stmt)
    return out


class _Replace(ast.NodeTransformer):
    def __init__(self, target, make):
        self.target, self.make, self.done = target, make, False

    def generic_visit(self, node):
        if not self.done and node is self.target:
            self.done = True
            return ast.copy_location(self.make(node), node)
        return super().generic_visit(node)


def mutants(assignment):
    """Every single-change mutant of the graded functions of ``assignment``, in source order.

    Mutants whose source comes out the same as the original (or as an earlier mutant) are left
    out; each mutant keeps the other functions of its cell unchanged.
    """
    out = []
    for function, source in _solutions(assignment).items():
        seen = {ast.unparse(ast.parse(source))}
        tree = ast.parse(source)
        func = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == function)
        body = func.body[1:] if isinstance(func.body[0], ast.Expr) else func.body  # no docstring
        nodes = _nodes(body)
        for k, node in enumerate(nodes):
            for operator, make in _edits(node):
                fresh = ast.parse(source)
                fn = next(
                    n for n in fresh.body if isinstance(n, ast.FunctionDef) and n.name == function
                )
                target = _nodes(fn.body[1:] if isinstance(fn.body[0], ast.Expr) else fn.body)[k]
                new = _Replace(target, make).visit(fresh)
                ast.fix_missing_locations(new)
                text = ast.unparse(new)
                if text in seen:
                    continue
                seen.add(text)
                out.append(Mutant(assignment, function, operator, getattr(node, "lineno", 0), text))
    return out


def judge_mutant(mutant, cases):
    """``[(case, encoded result, Verdict)]`` of a mutant on ``cases``, every case of its function
    (:func:`grader.bank.cases_of`), judged as the batch grader judges (the reference only
    for hidden cases, all cases as the context)."""
    try:
        func = mutant.load()
    except Exception as err:  # noqa: BLE001 - a mutant that does not even define its function
        func = _raiser(err)
    results = [(c, evaluate(func, c)) for c in cases]
    return [
        (c, got, judge(c, got, REFERENCE if c["hidden"] else None, results)) for c, got in results
    ]


def _raiser(err):
    def f(*a, **k):
        raise err

    return f


KINDS = (
    "mistake",
    "relation",
    "located",
    "check",
    "shape",
    "exception explained",
    "exception",
    "numbers",
)
"""What the feedback of a killed mutant said, most specific first: a catalogued mistake, a
relation, which entries are wrong and which right, a missing or wrong check (``should raise``),
a type/shape problem with a hint, an exception with a hint at its likely cause, an exception with
only the line that raised it, or only numbers."""


def classify(judged):
    """``(killed, kind)`` of a judged mutant; kind is the most specific of :data:`KINDS` that
    any failing case's feedback gives (None if not killed)."""
    failed = [(c, got, v) for c, got, v in judged if not v.passed]
    if not failed:
        return False, None
    found = set()
    for _case, got, verdict in failed:
        first = verdict.message.splitlines()[0]
        if verdict.cause and "likely mistake" in verdict.message:
            found.add("mistake")
        elif verdict.cause:
            found.add("relation")
        elif "\n  wrong" in verdict.message:
            found.add("located")
        elif (
            "should raise" in first
            or "expected ValueError" in first
            or "expected TypeError" in first
            or "your own check refused" in first
        ):
            found.add("check")
        elif (
            "(the batch axis is missing" in first
            or "rows and columns swapped" in first
            or "(an extra leading axis" in first
            or "`*`" in first
        ):
            found.add("shape")
        elif got.get("kind") == "error" and got.get("type") != NOT_WRITTEN:
            hinted = any(line.startswith("  (") for line in verdict.message.splitlines()[1:])
            found.add("exception explained" if hinted else "exception")
        else:
            found.add("numbers")
    return True, next(k for k in KINDS if k in found)


def contradictions(judged):
    """Named causes contradicted by another failing case of the same function: a catalogued
    mistake must reproduce every failing value case exactly, and one cause must be named for
    all of them. Returns a list of texts (empty: none)."""
    from kinlab.checks import _matches

    out = []
    value_failures = [(c, got, v) for c, got, v in judged if not v.passed and v.cause]
    causes = {v.cause for _, _, v in value_failures}
    if len(causes) > 1:
        out.append(f"different causes named for one function: {sorted(causes)}")
    for _case, _got, verdict in value_failures:
        name = verdict.cause.split(":", 1)[0]
        if "likely mistake" not in verdict.message:
            continue
        for other, g, v in judged:
            if v.passed or other["expect"].get("kind") == "error" or not _comparable(v):
                continue
            values = [m["value"] for m in other["mistakes"] if m["name"] in name.split(" or ")]
            if not any(_matches(g, val, other["compare"]) for val in values):
                out.append(f"{name!r} named, but case {other['id']} is not that mistake")
    return out


def _comparable(verdict):
    first = verdict.message.splitlines()[0]
    return ": expected " in first or "misses the target" in first


def survivors_equivalent(mutant, seeds=(1, 2, 3)):
    """True if the mutant gives the reference's outcome on the cases built with other seeds
    (fresh random inputs; a mutant that survives the graded cases and this is likely equivalent)."""
    func = mutant.load()
    a = assignment(mutant.assignment)
    q = a.question_of(mutant.function)
    for seed in seeds:
        builder = Cases(q, mutant.function, a.reference(mutant.function))
        builder.rng = np.random.default_rng(seed)
        q.builder(builder)
        for case in builder.cases:
            case["id"] = "extra"
            if not judge(case, evaluate(func, case), REFERENCE).passed:
                return False
    return True


@dataclass(frozen=True)
class Outcome:
    """A judged mutant: killed or not, the kind of feedback, the points of its question with
    the question's other functions correct (scored by groups, as otter and the batch grader
    score), and what contradicts a named cause."""

    mutant: Mutant
    killed: bool
    kind: str | None
    earned: float
    possible: float
    contradictions: tuple
    equivalent: bool | None  # survivors only: the reference's outcome on more cases too?
    causes: frozenset = frozenset()  # the causes named (Verdict.cause) in its feedback


def run(assignments=None):
    """:class:`Outcome` of every mutant of ``assignments`` (default: all five), in order."""
    out = []
    for name in assignments or ASSIGNMENTS:
        questions = all_cases(name)  # once per assignment: all_cases returns a deep copy
        for mutant in mutants(name):
            cases = questions[ASSIGNMENTS[name].question_of(mutant.function).name]
            judged = judge_mutant(mutant, [c for c in cases if c["function"] == mutant.function])
            killed, kind = classify(judged)
            passed = {c["id"]: True for c in cases}  # the question's other functions: correct
            passed.update({c["id"]: v.passed for c, _, v in judged})
            groups = group_scores(cases, passed)
            out.append(
                Outcome(
                    mutant,
                    killed,
                    kind,
                    sum(e for e, _ in groups.values()),
                    sum(p for _, p in groups.values()),
                    tuple(contradictions(judged)),
                    None if killed else survivors_equivalent(mutant),
                    frozenset(v.cause for _, _, v in judged if v.cause),
                )
            )
    return out


NAMED = ("mistake", "relation", "located", "check", "shape", "exception explained")
"""Kinds of feedback that say more than the numbers or the raw exception."""


def summary(outcomes):
    """Counts and shares of a run, as a dict (see benchmarks/README.md for what they mean)."""
    killed = [o for o in outcomes if o.killed]
    kinds = {k: sum(o.kind == k for o in killed) for k in KINDS}
    return {
        "mutants": len(outcomes),
        "killed": len(killed),
        "equivalent": sum(bool(o.equivalent) for o in outcomes),
        "survivors": [o.mutant for o in outcomes if not o.killed and not o.equivalent],
        "kinds": kinds,
        "named": sum(kinds[k] for k in NAMED) / max(len(killed), 1),
        "cause": sum(
            kinds[k] for k in ("mistake", "relation", "check", "shape", "exception explained")
        )
        / max(len(killed), 1),
        "contradicted": [o for o in outcomes if o.contradictions],
    }
