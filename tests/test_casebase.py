"""The RTCD on disk: bad files skipped and reported, atomic and concurrent adds, seeding the
user's case base from the shipped library; `idro cases list|show`."""

from __future__ import annotations

import multiprocessing
import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.store import CaseBase, open_user_casebase
from engine.errors import IdroError
from engine.paths import default_user_cases_dir
from engine.rtdl.io import parse_case
from engine.rtdl.model import Case, SubTask
from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent
BAD = REPO / "tests" / "data" / "bad_cases"
N_SHIPPED = len(list((REPO / "cases").glob("*.xml")))


def test_loads_every_shipped_case_in_id_order(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    assert len(cb) == N_SHIPPED and cb.problems == []
    assert list(cb.cases) == sorted(cb.cases)
    assert cb.get("bring-glass-of-coke").task_category == "Carrying"
    assert cb.path_of("bring-glass-of-coke") == case_dir / "bring-glass-of-coke.xml"
    assert [c.id for c in cb] == list(cb.cases)


def test_bad_file_is_reported_and_skipped_the_rest_loads(case_dir: Path) -> None:
    shutil.copy(BAD / "unknown_action.xml", case_dir / "zz-broken.xml")
    (case_dir / "truncated.xml").write_text('<CASE ID="t"><CTASKCATEGORY>')
    cb = CaseBase(case_dir)
    assert len(cb) == N_SHIPPED
    assert {Path(p.file).name for p in cb.problems} == {"zz-broken.xml", "truncated.xml"}
    assert "unknown-action" not in cb.cases


def test_case_referring_to_a_skipped_case_is_skipped_too() -> None:
    cb = CaseBase(BAD / "casebase")
    # Both files of the duplicated id are skipped: neither is preferred by its name's sort order.
    assert set(cb.cases) == {"good-child", "good-parent"}
    assert len(cb.problems) == 6


def test_unknown_id_names_it_and_the_list_command(case_dir: Path) -> None:
    with pytest.raises(IdroError, match=r"no case with id 'nope'; see `idro cases list`"):
        CaseBase(case_dir).get("nope")


def test_missing_directory_is_a_user_error(tmp_path: Path) -> None:
    with pytest.raises(IdroError, match="does not exist"):
        CaseBase(tmp_path / "absent")


def _derived(cb: CaseBase, new_id: str) -> Case:
    return replace(cb.get("bring-glass-of-coke"), id=new_id, object_state="can")


def test_add_writes_atomically_and_notifies_subscribers(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    view = cb.cases
    seen: list[str] = []
    cb.subscribe(lambda c: seen.append(c.id))
    case = _derived(cb, cb.new_id("bring-can-of-coke"))
    path = cb.add(case)
    assert path == case_dir / "bring-can-of-coke.xml"
    assert parse_case(path) == case and cb.get(case.id) == case
    assert seen == ["bring-can-of-coke"]
    assert view[case.id] == case and list(view) == sorted(view)  # an earlier view stays current
    assert not [p for p in case_dir.iterdir() if p.name.endswith(".tmp")]  # the temp file was renamed
    assert CaseBase(case_dir).get(case.id) == case  # and another reader sees it


def test_duplicate_id_is_refused_and_nothing_is_written(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    before = (case_dir / "bring-glass-of-coke.xml").read_bytes()
    with pytest.raises(IdroError, match="already exists"):
        cb.add(_derived(cb, "bring-glass-of-coke"))
    assert (case_dir / "bring-glass-of-coke.xml").read_bytes() == before


def test_invalid_case_is_refused_listing_its_problems(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    bad = Case("bad", "Carrying", subtasks=(SubTask(1, "Find_object", case_ref="missing-case"),))
    with pytest.raises(IdroError, match="not in the case base"):
        cb.add(bad)
    bad = replace(cb.get("bring-glass-of-coke"), id="../escape")
    with pytest.raises(IdroError, match="not valid"):
        cb.add(bad)
    assert not (case_dir / "bad.xml").exists() and not (case_dir.parent / "escape.xml").exists()


def test_new_id_slugs_and_skips_used_ids(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    assert cb.new_id("Bring me a Coke!") == "bring-me-a-coke"
    assert cb.new_id("bring-glass-of-coke") == "bring-glass-of-coke-2"
    cb.add(_derived(cb, "bring-glass-of-coke-2"))
    assert cb.new_id("bring-glass-of-coke") == "bring-glass-of-coke-3"
    assert cb.new_id("!!!") == "case"


def test_temp_and_hidden_files_are_never_loaded(case_dir: Path) -> None:
    (case_dir / ".bring-x.xml.tmp").write_text("partial")
    (case_dir / ".hidden.xml").write_text("partial")
    cb = CaseBase(case_dir)
    assert len(cb) == N_SHIPPED and cb.problems == []


def _add_many(directory: str, prefix: str, n: int) -> None:
    cb = CaseBase(Path(directory))
    base = cb.get("bring-glass-of-coke")
    for i in range(n):
        cb.add(replace(base, id=f"{prefix}-{i}"))


def test_two_processes_adding_at_once_both_land(case_dir: Path) -> None:
    ctx = multiprocessing.get_context("fork")
    procs = [ctx.Process(target=_add_many, args=(str(case_dir), name, 5)) for name in ("a", "b")]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
        assert p.exitcode == 0
    cb = CaseBase(case_dir)
    assert cb.problems == []
    assert {f"{n}-{i}" for n in "ab" for i in range(5)} <= set(cb.cases)


def test_add_notices_cases_another_process_added(case_dir: Path) -> None:
    mine, other = CaseBase(case_dir), CaseBase(case_dir)
    seen: list[str] = []
    mine.subscribe(lambda c: seen.append(c.id))
    other.add(_derived(other, "from-other"))
    mine.add(_derived(mine, "from-mine"))
    assert seen == ["from-other", "from-mine"]
    assert "from-other" in mine.cases


def test_user_casebase_is_seeded_from_the_shipped_library() -> None:
    shipped = sorted(p.name for p in (REPO / "cases").iterdir() if p.suffix == ".xml")
    before = {p.name: p.stat().st_mtime_ns for p in (REPO / "cases").iterdir()}
    cb = open_user_casebase()
    assert cb.directory == default_user_cases_dir()
    assert sorted(p.name for p in cb.directory.iterdir() if not p.name.startswith(".")) == shipped
    assert len(cb) == N_SHIPPED
    cb.add(_derived(cb, "mine"))
    assert not (REPO / "cases" / "mine.xml").exists()
    assert {p.name: p.stat().st_mtime_ns for p in (REPO / "cases").iterdir()} == before
    assert not [p for p in cb.directory.parent.iterdir() if p.name.startswith(".cases.seed")]


def test_seeding_leaves_a_non_empty_casebase_alone(tmp_path: Path) -> None:
    d = tmp_path / "mine"
    d.mkdir()
    shutil.copy(REPO / "cases" / "find-cup.xml", d / "find-cup.xml")
    assert list(open_user_casebase(d).cases) == ["find-cup"]


def test_seeding_fills_an_existing_empty_directory(tmp_path: Path) -> None:
    d = tmp_path / "empty"
    d.mkdir()
    (d / ".lock").touch()
    assert len(open_user_casebase(d)) == N_SHIPPED


# ---- idro cases list / show --------------------------------------------------------------------
def test_cli_list_shows_every_case_as_a_row(case_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--cases", str(case_dir), "cases", "list"]) == 0
    out = capsys.readouterr().out
    assert f"{N_SHIPPED} cases" in out
    row = next(line for line in out.splitlines() if "bring-glass-of-coke" in line)
    for cell in ("Carrying", "coke", "glass", "6", "bedroom, father, 01:00, kitchen, calm"):
        assert cell in row


def test_cli_show_draws_subtasks_actions_and_recovery_routes(
    case_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["cases", "show", "bring-glass-of-coke", "--cases", str(case_dir)]) == 0
    out = capsys.readouterr().out
    assert "2 Move_to_location (target coke)" in out
    assert '2.3 FindLocationFromVision "near-field"  ↩ on failure → 2.1 (≤2)' in out
    assert "3.4 PreshapeGripper  ↩ on failure → 3.2 (≤2)" in out


def test_cli_show_unknown_id_is_one_line_exit_2(case_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cases", "--cases", str(case_dir), "show", "nope"]) == 2
    err = capsys.readouterr().err
    assert err == "idro: no case with id 'nope'; see `idro cases list` for the ids\n"


def test_cli_without_cases_uses_the_seeded_user_casebase(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cases", "list"]) == 0
    assert str(default_user_cases_dir()) in capsys.readouterr().out
