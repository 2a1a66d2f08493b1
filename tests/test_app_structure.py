"""The main screen's parts stay apart: one job per module, no import circle, short functions."""
from __future__ import annotations

import ast
from pathlib import Path

PARTS = Path(__file__).resolve().parent.parent / "idro_tui" / "main_screen"
LONGEST = 80  # lines a function of the app may take


def _imported_parts(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("idro_tui.main_screen."):
            found.add(node.module.rsplit(".", 1)[-1])
    return found


def test_each_part_of_the_main_screen_imports_only_the_base_and_only_screen_assembles_them() -> None:
    parts = {p.stem: _imported_parts(p) for p in PARTS.glob("*.py") if p.stem != "__init__"}
    assert parts["base"] == set()
    for name, imported in parts.items():
        if name not in ("base", "screen"):
            assert imported <= {"base"}, (name, imported)
    assert parts["screen"] >= {"layout", "startup", "conversation", "runs", "household", "world_view"}


def test_no_function_of_the_app_is_longer_than_80_lines() -> None:
    app = PARTS.parent
    long = []
    for path in sorted(app.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                lines = node.end_lineno - node.lineno + 1
                if lines > LONGEST:
                    long.append(f"{path.relative_to(app)}:{node.lineno} {node.name} ({lines} lines)")
    assert not long, long
