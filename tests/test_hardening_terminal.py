"""Issue 16, the terminal (items 12-13): user and file text never drives the terminal nor
Rich's markup, and a reader that closes stdout ends the output, not the task."""
from __future__ import annotations

import re
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from test_hardening_support import N_SHIPPED, REPO, env, idro, no_traceback

from engine.casebase.store import CaseBase
from engine.rtdl.io import write_case
from idro_tui.terminal import markup, plain

CONTROL = re.compile("[\x00-\x09\x0b-\x1f\x7f-\x9f]")  # all but the newline


def test_plain_and_markup_keep_the_words_and_drop_the_controls() -> None:
    text = "bring\x1b[31m me\r\ndone: success\x1b]8;;http://x\x07 a \u202ecoke\x9b2J [/]"
    assert plain(text) == "bring[31m me  done: success]8;;http://x a coke2J [/]"
    assert markup("[/] [link=http://x]") == r"\[/] \[link=http://x]"


def test_a_run_prints_no_control_character_of_the_users_text(tmp_path: Path, case_dir: Path) -> None:
    scenario = tmp_path / "evil.yaml"
    evil = r"bring me a coke\rdone: success\n\e]8;;http://evil\adone: success\e[2K"
    scenario.write_text(f'user: son\ncontext: {{location: bedroom, time: "01:00"}}\n'
                        f'turns:\n  - say: "{evil}"\n')
    result = idro(tmp_path, "run", str(scenario), "--cases", str(case_dir), timeout=180)
    no_traceback(result)
    assert not CONTROL.search(result.stdout), repr(result.stdout[:500])
    lines = result.stdout.splitlines()
    assert not [ln for ln in lines if ln.startswith("done:")]  # the text's forged ends are no lines
    assert lines[-1].startswith(("Done", "I did not do it", "Stopped", "I could not do it"))  # the real one


@pytest.mark.parametrize("text", ["Bring me a [/] coke", "[link=http://evil.example]Bring me a coke[/link]",
                                  "Bring me a [bold]coke\x1b[2J"])
def test_retrieve_shows_markup_in_the_command_as_typed(tmp_path: Path, text: str) -> None:
    result = idro(tmp_path, "retrieve", text, FORCE_COLOR="1")  # as on a terminal: links would be live
    no_traceback(result)
    assert result.returncode == 0
    assert "\x1b]8" not in result.stdout and "\x1b[2J" not in result.stdout  # no link, no clear screen
    shown = re.sub("\x1b\\[[0-9;]*m", "", result.stdout)  # Rich's own colours aside
    assert plain(text)[:12] in shown


def test_a_case_with_markup_and_escapes_in_its_values_lists_and_shows(case_dir: Path, tmp_path: Path) -> None:
    cb = CaseBase(case_dir)
    evil = replace(cb.get("bring-glass-of-coke"), id="evil", obj="[/]",
                   description="[link=http://evil.example]a case[/link] \x9b2J")
    (case_dir / "evil.xml").write_bytes(write_case(evil))
    assert "evil" in CaseBase(case_dir)
    for args in (["cases", "list"], ["cases", "show", "evil"]):
        result = idro(tmp_path, *args, "--cases", str(case_dir), FORCE_COLOR="1")
        no_traceback(result)
        assert result.returncode == 0
        assert "\x1b]8" not in result.stdout and "\x9b" not in result.stdout
        assert "[/]" in re.sub("\x1b\\[[0-9;]*m", "", result.stdout)


def test_a_file_name_with_escapes_is_printed_without_them(case_dir: Path, tmp_path: Path) -> None:
    (case_dir / "evil\x1b[2J\x1b]0;owned\x07.xml").write_text("<CASE")
    for args in (["cases", "validate"], ["cases", "list"]):
        result = idro(tmp_path, *args, "--cases", str(case_dir))
        no_traceback(result)
        assert "evil[2J]0;owned.xml" in result.stdout + result.stderr
        assert not CONTROL.search(result.stdout + result.stderr)


def test_an_error_naming_the_users_input_is_one_line_without_escapes(tmp_path: Path) -> None:
    result = idro(tmp_path, "run", "no\x1b[2Jsuch\nscenario")
    assert result.returncode == 2
    assert len(result.stderr.splitlines()) == 1 and not CONTROL.search(result.stderr)


# ---- 13. a reader that leaves -----------------------------------------------------------------
def _first_line_then_close(args: list[str], tmp_path: Path) -> tuple[str, subprocess.Popen[bytes]]:
    script = "import sys\nfrom idro_tui.cli import main\nsys.exit(main(sys.argv[1:]))\n"
    proc = subprocess.Popen([sys.executable, "-c", script, *args], cwd=REPO, env=env(tmp_path),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout is not None
    first = proc.stdout.readline().decode()
    proc.stdout.close()  # `| head -1`
    proc.wait(timeout=180)
    return first, proc


def test_run_json_into_head_ends_quietly_and_still_retains(case_dir: Path, tmp_path: Path) -> None:
    # the coke found in another room: a run whose case is new to the base
    first, proc = _first_line_then_close(["run", "fault_moved_object", "--json", "--cases", str(case_dir)],
                                         tmp_path)
    assert first.startswith('{"event": "said"')
    err = proc.stderr.read().decode() if proc.stderr else ""
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "BrokenPipe" not in err
    cb = CaseBase(case_dir)
    assert len(cb) == N_SHIPPED + 1 and cb.problems == []  # the task ran on and its case was kept


def test_validate_into_head_ends_quietly(case_dir: Path, tmp_path: Path) -> None:
    for i in range(1500):  # far more output than a pipe holds
        (case_dir / f"bad-{i:04d}.xml").write_text("<CASE ID='x'>")
    first, proc = _first_line_then_close(["cases", "validate", "--cases", str(case_dir)], tmp_path)
    assert "bad-0000.xml" in first
    err = proc.stderr.read().decode() if proc.stderr else ""
    assert "Traceback" not in err and "BrokenPipe" not in err, err[-1000:]
    assert proc.returncode in (0, 2)  # the closed pipe is no error of its own
    assert len(CaseBase(case_dir)) == N_SHIPPED
