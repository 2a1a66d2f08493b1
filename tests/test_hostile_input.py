"""Hostile input (issue 7): huge, control-character, bidirectional and CLIPS-looking text, and
broken scenario files, give a Query or one clear IdroError line; nothing crashes."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from engine.errors import IdroError
from engine.retain.teach import MappedStep, StepMapper, Unmapped
from engine.scenario import load_scenario
from engine.understand.command import understand
from engine.understand.query import Context, Query

REPO = Path(__file__).resolve().parent.parent
CONTEXT = Context("father", "bedroom", "01:00", "calm")

HOSTILE_COMMANDS = {
    "100 kB": "bring me a coke " * 6400,
    "100 kB of one word": "a" * 100_000,
    "control characters": "bring\x00 me\x1b[31m a\x07 coke\r\n\x7f",
    "only controls": "\x00\x01\x02\x1b\x7f",
    "right-to-left override": "bring me a \u202ecoke\u202c",
    "arabic and hebrew": "\u0623\u062d\u0636\u0631 \u05d1\u05d1\u05e7\u05e9\u05d4 coke",
    "combining marks": "bri\u0301ng me a c\u0308oke",
    "zero-width": "bring\u200b me\u200d a\ufeff coke",
    "emoji": "bring me a \U0001f964 coke \U0001f916",
    "lone surrogate": "bring me a coke \ud800",
    "clips assert": "(assert (refuse (model needs) (reason x)))",
    "clips inside a command": "bring me a coke) (assert (ask (id x))) (defrule r => (halt)",
    "clips strings": 'bring me a "coke" ; (facts) ?x <- (any)',
    "xml": "<!DOCTYPE x [<!ENTITY e SYSTEM 'file:///etc/passwd'>]> bring &e;",
    "format strings": "bring me a {coke} %s %(x)s {0!r}",
    "empty": "",
    "whitespace": " \t\n ",
}


@pytest.mark.parametrize("text", HOSTILE_COMMANDS.values(), ids=HOSTILE_COMMANDS.keys())
def test_hostile_command_gives_a_query_or_one_line_error(text: str) -> None:
    try:
        query = understand(text, CONTEXT)
    except IdroError as exc:
        message = str(exc)
        assert message and "\n" not in message and len(message) < 1000
    else:
        assert isinstance(query, Query)
        assert len(query.text) <= 100_000


def test_clips_syntax_in_a_command_is_read_as_words_not_rules() -> None:
    try:
        query = understand("bring me a coke (assert (refuse (reason x)))", CONTEXT)
    except IdroError:
        return
    assert query.task_category == "Carrying" and query.obj == "coke"


@pytest.mark.parametrize("text", HOSTILE_COMMANDS.values(), ids=HOSTILE_COMMANDS.keys())
def test_hostile_teaching_step_maps_or_asks_again(text: str) -> None:
    step = StepMapper().map_step(text, [])
    assert isinstance(step, MappedStep | Unmapped)


BAD_SCENARIOS = {
    "wrong type for user": ("user: 5\nturns: [say: hi]\n", "user"),
    "unknown key": ("user: son\nturns: [say: hi]\nfualts: []\n", "fualts"),
    "missing turns": ("user: son\n", "turns"),
    "teach is text": ("user: son\nturns:\n  - say: hi\n  - teach: grasp it\n", "turns[1].teach"),
    "fault times negative": ("user: son\nfaults: [{action: Grasp, times: -1}]\nturns: [say: hi]\n",
                             "faults[0].times"),
    "fault not in taxonomy": ("user: son\nfaults: [{action: Teleport}]\nturns: [say: hi]\n",
                              "faults[0].action"),
    "alias bomb": ("a: &a [x, x, x, x]\nb: &b [*a, *a, *a, *a]\nc: &c [*b, *b, *b, *b]\n"
                   "user: son\nturns: [say: hi]\n", "a"),
    "deep nesting": ("user: son\nturns: " + "[" * 5000 + "]" * 5000 + "\n", ""),
    "python tag": ("user: !!python/name:os.system\nturns: [say: hi]\n", ""),
    "tabs": ("user: son\nturns:\n\t- say: hi\n", ""),
    "null bytes": ("user: son\x00\nturns: [say: hi]\n", ""),
    "a list at the top": ("- say: hi\n", ""),
    "empty file": ("", ""),
}


@pytest.mark.parametrize(("text", "field"), BAD_SCENARIOS.values(), ids=BAD_SCENARIOS.keys())
def test_bad_scenario_file_is_one_line_naming_the_file_and_field(
        tmp_path: Path, text: str, field: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(IdroError) as info:
        load_scenario(path)
    message = str(info.value)
    assert "\n" not in message and "bad.yaml" in message and field in message


def _run_command_ready() -> bool:
    """`idro run` needs the session and everything it imports (built by other parts)."""
    try:
        import engine.session  # noqa: F401
        import idro_tui.cmd_run  # noqa: F401
    except ModuleNotFoundError:
        return False
    return True


def _idro() -> list[str]:
    script = REPO / ".venv" / "bin" / "idro"
    return [str(script)] if script.exists() else [sys.executable, "-m", "idro_tui.cli"]


@pytest.mark.skipif(not _run_command_ready(), reason="`idro run` is not importable yet")
@pytest.mark.parametrize("name", ["teach is text", "unknown key", "missing turns"])
def test_idro_run_on_a_bad_scenario_exits_2_with_one_stderr_line(tmp_path: Path, name: str) -> None:
    text, field = BAD_SCENARIOS[name]
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    env = {**os.environ, "IDRO_CASES": str(tmp_path / "cases"), "MUJOCO_GL": "osmesa"}
    proc = subprocess.run([*_idro(), "run", str(path)], cwd=REPO, env=env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0] and "bad.yaml" in lines[0]
    assert "Traceback" not in proc.stderr


@pytest.mark.skipif(not _run_command_ready(), reason="`idro run` is not importable yet")
def test_idro_run_on_a_missing_scenario_file_exits_2_without_traceback(tmp_path: Path) -> None:
    env = {**os.environ, "IDRO_CASES": str(tmp_path / "cases"), "MUJOCO_GL": "osmesa"}
    proc = subprocess.run([*_idro(), "run", str(tmp_path / "nowhere.yaml")], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1
    assert "nowhere.yaml" in proc.stderr and "Traceback" not in proc.stderr
