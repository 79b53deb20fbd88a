"""The rooms of ``grader/`` (docs/design.md section 2): each room imports only the rooms above
it, no module imports itself back through others, and each room says what it owns.

Imports are read from the source (every ``import`` and ``from ... import``, at any depth of a
module, lazy ones included), so the rule holds for what runs, not only for what runs first.
"""

import ast

import pytest

from grader import ROOT

PACKAGE = ROOT / "grader"
ROOMS = ("bank", "exercises", "site", "grade")
"""In order: a room may import the rooms before it, never one after it."""
ALLOWED = {
    "bank": set(),
    "exercises": {"bank"},
    "site": {"bank", "exercises"},
    "grade": {"bank", "exercises"},
}


def _module(path):
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module(p): p for p in sorted(PACKAGE.rglob("*.py")) if "__pycache__" not in p.parts}


def _imports(name, path):
    """The grader modules that module ``name`` imports (resolved, relative imports included)."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            targets = [base] + [f"{base}.{a.name}" for a in node.names]
        else:
            continue
        out |= {t for t in targets if t in MODULES and t != name}
    return out


GRAPH = {name: _imports(name, path) for name, path in MODULES.items()}


def _room(name):
    parts = name.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ROOMS else None


def test_the_rooms_are_there_and_say_what_they_own():
    for room in ROOMS:
        init = PACKAGE / room / "__init__.py"
        assert init.is_file(), room
        doc = ast.get_docstring(ast.parse(init.read_text()))
        assert doc and len(doc) > 150, f"grader/{room}/__init__.py: no docstring of what it owns"
    top = {p.name for p in PACKAGE.glob("*.py")}
    assert top == {"__init__.py", "__main__.py", "cli.py", "system.py"}, top


@pytest.mark.parametrize("room", ROOMS)
def test_a_room_imports_only_the_rooms_above_it(room):
    wrong = sorted(
        (a, b)
        for a, bs in GRAPH.items()
        if _room(a) == room
        for b in bs
        if _room(b) not in (room, None) and _room(b) not in ALLOWED[room]
    )
    assert wrong == [], wrong
    assert not [
        (a, b)
        for a, bs in GRAPH.items()
        for b in bs
        if b == "grader.cli" and a != "grader.__main__"
    ]
    assert not [b for b in GRAPH["grader.system"] if b != "grader"], GRAPH["grader.system"]
    # local grading has its own trusted side: it never imports the Gradescope zip's run script
    assert not [
        a
        for a, bs in GRAPH.items()
        if _room(a) == "grade" and "grader.exercises.gradescope_run" in bs
    ]


def test_no_import_circles():
    def cycle_from(start):
        stack, seen = [(start, [start])], set()
        while stack:
            node, path = stack.pop()
            for nxt in GRAPH[node]:
                if nxt == start:
                    return path + [nxt]
                if nxt not in seen:
                    seen.add(nxt)
                    stack.append((nxt, path + [nxt]))
        return None

    circles = [c for c in map(cycle_from, GRAPH) if c]
    # a package's __init__ importing its own submodules is how a package is put together
    circles = [
        c
        for c in circles
        if not any(a == b.rsplit(".", 1)[0] or b == a.rsplit(".", 1)[0] for a, b in zip(c, c[1:]))
    ]
    assert circles == [], circles[:3]
