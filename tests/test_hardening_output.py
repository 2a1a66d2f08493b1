"""Issue 27 items 3, 5 and 10: what the commands print. A reader that leaves (`| head -1`)
ends the output, not the run; a lone surrogate in a command is shown, never a crash; the
`cases` commands seed an empty case base as the README says."""
from __future__ import annotations

import io
import os
import sys
from pathlib import Path

import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from test_hardening_support import N_SHIPPED, idro, no_traceback

from engine import events as ev
from idro_tui.cmd_run import LinePrinter
from idro_tui.terminal import console, plain


def _reader_leaves(monkeypatch: pytest.MonkeyPatch) -> None:
    """stdout is a pipe whose reader has left (set in the test itself: pytest's capture puts
    its own stdout back between a fixture and the test)."""
    read, write = os.pipe()
    os.close(read)
    monkeypatch.setattr(sys, "stdout", os.fdopen(write, "w", encoding="utf-8"))


def test_a_line_printer_whose_reader_left_goes_on_quietly(monkeypatch: pytest.MonkeyPatch) -> None:
    _reader_leaves(monkeypatch)
    printer = LinePrinter()
    for n in range(3):  # Rich's own answer to the broken pipe was SystemExit(1): the run ended
        printer(ev.Said(f"command {n}", "father"))
    printer(ev.Done("success", ""))
    assert printer.console.quiet


def test_a_console_whose_reader_left_does_not_exit(monkeypatch: pytest.MonkeyPatch) -> None:
    _reader_leaves(monkeypatch)
    c = console()
    c.print("a table row")
    c.print("another")
    assert c.quiet


@given(st.text())
@example("Bring me a coke \ud800")
@example("\udfff\x1b]8;;http://x\x07link\n")
def test_plain_text_can_always_be_written_as_utf8_on_one_line(text: str) -> None:
    shown = plain(text)
    shown.encode("utf-8")  # strict: a lone surrogate would raise
    assert "\n" not in shown and "\x1b" not in shown


def test_a_line_printer_writes_a_command_with_a_lone_surrogate(monkeypatch: pytest.MonkeyPatch) -> None:
    raw = io.BytesIO()
    monkeypatch.setattr(sys, "stdout", io.TextIOWrapper(raw, encoding="utf-8", errors="strict"))
    printer = LinePrinter()
    printer(ev.Said("Bring me a coke \ud800", "son"))
    sys.stdout.flush()
    assert raw.getvalue().decode("utf-8").startswith("son> Bring me a coke \ufffd")


def test_idro_run_with_a_lone_surrogate_in_a_command_prints_it(tmp_path: Path, case_dir: Path) -> None:
    scenario = tmp_path / "s.yaml"
    scenario.write_text('user: father\ncontext: {location: bedroom, time: "10:00"}\n'
                        'turns:\n  - say: "frobnicate \\ud800"\n', encoding="utf-8")
    done = idro(tmp_path, "run", str(scenario), "--cases", str(case_dir))
    no_traceback(done)
    assert "father> frobnicate \ufffd" in done.stdout and "I could not do it" in done.stdout


@pytest.mark.parametrize("command", [["cases", "list"], ["cases", "validate"], ["cases", "stats"]])
def test_the_cases_commands_seed_an_empty_case_base_as_the_readme_says(
        tmp_path: Path, command: list[str]) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    result = idro(tmp_path, *command, "--cases", str(empty))
    assert result.returncode == 0, result.stderr
    assert len(list(empty.glob("*.xml"))) == N_SHIPPED  # it printed "0 cases" on an empty directory
    assert f"{N_SHIPPED} case" in result.stdout
