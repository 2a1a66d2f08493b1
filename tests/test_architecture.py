"""The seams stay typed and the wire forms stay in one place (shared/STYLE.md, issue 22): no
function of a phase takes or returns `Any` but the data-file readers listed here, and the
"door:" form of a target is built and split by engine/target.py alone."""
from __future__ import annotations

import ast
import re
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PHASE_FILES = sorted({*REPO.glob("engine/reuse/*.py"), *REPO.glob("engine/execute/*.py"),
                      *REPO.glob("engine/retain/*.py"), *REPO.glob("engine/retrieve/*.py"),
                      REPO / "engine" / "cycle.py", REPO / "engine" / "session.py",
                      REPO / "engine" / "seams.py"})
# Readers of YAML data files, whose values are whatever the file holds until checked.
DATA_READERS = {
    ("engine/reuse/models.py", "load_capabilities"),  # rules/robot.yaml
    ("engine/reuse/models.py", "capability_facts"),
    ("engine/reuse/models.py", "number"),
    ("engine/retain/ids.py", "retain_rules"),  # rules/retain.yaml
    ("engine/retain/ids.py", "templates"),  # rules/lexicon.yaml's task entries
    ("engine/retain/ids.py", "stop_words"),
    ("engine/retain/teach.py", "_words"),  # rules/teach.yaml
    ("engine/retain/teach.py", "_parse_rules"),
    ("engine/retrieve/features.py", "_known_keys"),  # cases/features.yaml
    ("engine/retrieve/features.py", "_shown"),
    ("engine/retrieve/features.py", "_spec"),
    ("engine/retrieve/features.py", "_number"),
    ("engine/retrieve/features.py", "_range"),
}


def _any_typed_in(source: str, rel: str) -> set[tuple[str, str, str]]:
    """(file, function, what) for each parameter or return of `source` annotated with Any."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        a = node.args
        params = [*a.posonlyargs, *a.args, *a.kwonlyargs, *filter(None, (a.vararg, a.kwarg))]
        typed = [(p.arg, p.annotation) for p in params] + [("return", node.returns)]
        for what, annotation in typed:
            if annotation is not None and any(isinstance(n, ast.Name) and n.id == "Any"
                                              for n in ast.walk(annotation)):
                found.add((rel, node.name, what))
    return found


def _any_typed() -> set[tuple[str, str, str]]:
    return set().union(*(_any_typed_in(path.read_text(encoding="utf-8"), path.relative_to(REPO).as_posix())
                         for path in PHASE_FILES))


def test_no_phase_function_takes_or_returns_any_but_the_data_file_readers() -> None:
    found = _any_typed()
    assert {(f, fn, w) for f, fn, w in found if (f, fn) not in DATA_READERS} == set()
    # the list stays short: a reader that no longer needs Any leaves it
    assert DATA_READERS - {(f, fn) for f, fn, _ in found} == set()


def test_the_scan_sees_an_any_typed_parameter_or_return() -> None:
    source = ("from typing import Any\n\nclass Replay:\n"
              "    def perceived(self, *args: Any) -> list[Any]: ...\n")
    assert _any_typed_in(source, "x.py") == {("x.py", "perceived", "args"), ("x.py", "perceived", "return")}
    assert len(PHASE_FILES) >= 15  # the phase packages were found


# building ("door:" + ..., f"door:{...}") or splitting ("door:" prefix tests and strips) the form,
# and the same of the far-side form ("far-side:user")
DOOR_FORM = re.compile(r"""["'](?:door|far-side):["'{]|startswith\(["'](?:door|far-side)"""
                       r"""|removeprefix\(["'](?:door|far-side)|\[len\(["'](?:door|far-side)""")


def test_the_door_form_of_a_target_is_built_and_split_by_target_alone() -> None:
    offenders = []
    for path in sorted(REPO.glob("engine/**/*.py")):
        if path == REPO / "engine" / "target.py":
            continue
        for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if DOOR_FORM.search(line):
                offenders.append(f"{path.relative_to(REPO)}:{i}: {line.strip()}")
    assert offenders == []
    assert DOOR_FORM.search('if st.target.startswith("door:"):')  # the scan sees the old way
    assert DOOR_FORM.search('return f"door:{room}" if room else "door"')
    assert DOOR_FORM.search('target = obj if st.target.startswith("far-side:") else st.target')


MAX_FUNCTION_LINES = 80  # issue 22: no function outside data tables is longer
CODE_DIRS = ("engine", "sim", "idro_tui", "sweeps")


def _long_functions_in(source: str, rel: str) -> set[tuple[str, str, int]]:
    return {(rel, node.name, node.end_lineno - node.lineno + 1) for node in ast.walk(ast.parse(source))
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
            and node.end_lineno - node.lineno + 1 > MAX_FUNCTION_LINES}


def test_no_function_is_longer_than_80_lines() -> None:
    long = set().union(*(_long_functions_in(p.read_text(encoding="utf-8"), p.relative_to(REPO).as_posix())
                         for d in CODE_DIRS for p in (REPO / d).rglob("*.py")))
    assert not long, f"split these (file, function, lines): {sorted(long)}"


def test_the_length_scan_sees_a_long_function() -> None:
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES))
    assert _long_functions_in(f"def f():\n{body}\n", "m.py") == {("m.py", "f", MAX_FUNCTION_LINES + 1)}
