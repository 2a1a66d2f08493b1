"""Issue 16, the files the product writes and reads (items 1-7): symbolic links and special
files in a case base, seeding, concurrent writers, a full or read-only disk, the cache's
stamp, duplicate ids, and bad files the run and retrieve commands skip."""
from __future__ import annotations

import errno
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest
from test_hardening_support import (
    N_SHIPPED,
    REPO,
    env,
    idro,
    no_traceback,
    one_line_error,
    remount,
    tmpfs,
)

import engine.casebase.store as store
from engine.casebase.cache import CACHE_DIR
from engine.casebase.store import SEEDING, CaseBase, StoredMeanwhile, open_user_casebase
from engine.errors import StorageError
from engine.retain.novelty import Novelty, retain
from engine.reuse.users import UserStore
from engine.rtdl.io import write_case
from engine.rtdl.model import Provenance

BASE = "bring-glass-of-coke"
SHIPPED_USERS = REPO / "rules" / "users.yaml"


def _copy(cb: CaseBase, case_id: str, description: str = ""):
    return replace(cb.get(BASE), id=case_id, description=description or f"copy {case_id}")


def _case_files(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.glob("*.xml"))


# ---- 1. symbolic links are never followed --------------------------------------------------------
def test_a_lock_file_that_is_a_symlink_is_refused_and_its_target_is_untouched(
    case_dir: Path, tmp_path: Path
) -> None:
    victim = tmp_path / "victim"
    victim.write_bytes(b"IMPORTANT\n")
    (case_dir / ".lock").symlink_to(victim)
    cb = CaseBase(case_dir)
    with pytest.raises(StorageError, match=r"lock file \.lock.*symbolic link") as err:
        cb.add(_copy(cb, "mine"))
    assert "\n" not in str(err.value) and str(case_dir) in str(err.value)
    assert victim.read_bytes() == b"IMPORTANT\n"
    assert not (case_dir / "mine.xml").exists()


def test_an_index_that_is_a_symlink_is_not_followed(case_dir: Path, tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / ".precious.tmp").write_text("someone's work in progress")
    (case_dir / CACHE_DIR).symlink_to(elsewhere, target_is_directory=True)
    cb = CaseBase(case_dir, cache=True)
    cb.add(_copy(cb, "mine"))
    assert len(CaseBase(case_dir, cache=True)) == N_SHIPPED + 1
    # Nothing written there, nothing removed.
    assert sorted(p.name for p in elsewhere.iterdir()) == [".precious.tmp"]


def test_a_case_file_that_links_outside_the_case_base_is_skipped_and_reported(
    case_dir: Path, tmp_path: Path
) -> None:
    outside = tmp_path / "outside.xml"
    outside.write_bytes(write_case(_copy(CaseBase(case_dir), "outside")))
    (case_dir / "outside.xml").symlink_to(outside)
    cb = CaseBase(case_dir)
    assert "outside" not in cb
    (problem,) = cb.problems
    assert problem.file == str(case_dir / "outside.xml") and "symbolic link" in problem.message
    result = idro(tmp_path, "cases", "validate", "--cases", str(case_dir))
    assert result.returncode == 2 and "outside.xml:1: is a symbolic link" in result.stdout


# ---- 2. special files are reported, never read ---------------------------------------------------
def _plant_special_files(directory: Path) -> None:
    os.mkfifo(directory / "fifo.xml")
    (directory / "zero.xml").symlink_to("/dev/zero")
    (directory / "loop.xml").symlink_to("loop.xml")


@pytest.mark.parametrize("command", [["cases", "validate"], ["cases", "list"],
                                     ["retrieve", "Bring me a coke"]], ids=["validate", "list", "retrieve"])
def test_a_fifo_dev_zero_and_a_symlink_loop_are_one_line_each_and_skipped(
    case_dir: Path, tmp_path: Path, command: list[str]
) -> None:
    _plant_special_files(case_dir)
    result = idro(tmp_path, *command, "--cases", str(case_dir), timeout=60)
    no_traceback(result)
    text = result.stdout + result.stderr
    for name in ("fifo.xml", "zero.xml", "loop.xml"):
        if command[1:] == ["validate"]:
            assert sum(name in line for line in text.splitlines()) == 1, text
    if command[1] == "validate":
        assert result.returncode == 2 and "fifo.xml:1: is a FIFO" in result.stdout
    else:
        assert result.returncode == 0


def test_a_run_over_a_case_base_with_special_files_skips_them(case_dir: Path, tmp_path: Path) -> None:
    _plant_special_files(case_dir)
    result = idro(tmp_path, "run", "open_door", "--cases", str(case_dir), timeout=180)
    no_traceback(result)
    assert result.returncode == 0
    assert "skipped 3 invalid case files" in result.stderr


def test_a_fifo_named_on_the_command_line_is_one_line(tmp_path: Path) -> None:
    fifo = tmp_path / "s.yaml"
    os.mkfifo(fifo)
    for args in (["run", str(fifo)], ["cases", "validate", str(fifo)]):
        result = idro(tmp_path, *args, timeout=60)
        assert result.returncode == 2, result
        assert "is a FIFO, not a regular file" in (result.stdout + result.stderr)
        no_traceback(result)


# ---- 3. seeding is all or nothing, and resumable -------------------------------------------------
def _slow_seed_and_kill(directory: Path) -> None:
    """Seed `directory` in a child that copies one case every 50 ms; kill it half-way."""
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            real = store.write_atomically

            def slow(path: Path, data: bytes, **kw: object) -> None:
                time.sleep(0.05)
                real(path, data, **kw)  # type: ignore[arg-type]

            store.write_atomically = slow  # type: ignore[assignment]
            open_user_casebase(directory)
        finally:
            os._exit(0)
    time.sleep(0.05 * N_SHIPPED / 2)
    os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)


def test_seeding_killed_half_way_is_seen_by_validation_and_finished_by_the_next_open(tmp_path: Path) -> None:
    d = tmp_path / "mine"
    d.mkdir()
    _slow_seed_and_kill(d)
    assert 0 < len(_case_files(d)) < N_SHIPPED  # the kill landed mid-way
    assert (d / SEEDING).exists()
    assert any(p.file.endswith(SEEDING) for p in CaseBase(d).problems)  # never called valid
    result = idro(tmp_path, "cases", "validate", "--cases", str(d))
    assert result.returncode == 0, result  # it finished the seeding, then checked all of it
    assert f"{N_SHIPPED} case file(s) valid" in result.stdout
    assert not (d / SEEDING).exists()
    assert len(open_user_casebase(d)) == N_SHIPPED


def test_seeding_out_of_space_is_one_line_and_the_next_open_finishes_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    d = tmp_path / "mine"
    d.mkdir()
    real, written = store.write_atomically, []

    def full(path: Path, data: bytes, **kw: object) -> None:
        if len(written) == 3:
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        written.append(path.name)
        real(path, data, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(store, "write_atomically", full)
    with pytest.raises(StorageError, match=r"\(No space left on device\); free some space") as err:
        open_user_casebase(d)
    assert str(err.value).startswith(f"{d}: cannot seed the case base") and "\n" not in str(err.value)
    monkeypatch.setattr(store, "write_atomically", real)
    assert len(open_user_casebase(d)) == N_SHIPPED and not (d / SEEDING).exists()


def test_a_seeder_that_died_leaves_no_orphan_behind(tmp_path: Path) -> None:
    parent = tmp_path / "share"
    parent.mkdir()
    dead = parent / ".cases.seed-999999999-abcd"  # no such process
    legacy = parent / ".cases.seed-k2j3x9"  # an older release's name: removed once old
    for d in (dead, legacy):
        d.mkdir()
        (d / "half.xml").write_text("<CASE")
    os.utime(legacy, (time.time() - 3600, time.time() - 3600))
    cb = open_user_casebase(parent / "cases")
    assert len(cb) == N_SHIPPED
    assert sorted(p.name for p in parent.iterdir()) == ["cases"]


# ---- 4. concurrent writers lose nothing ----------------------------------------------------------
def test_two_stores_learning_preferences_at_once_keep_both(tmp_path: Path) -> None:
    learned = tmp_path / "preferences.yaml"
    a, b = UserStore(SHIPPED_USERS, learned), UserStore(SHIPPED_USERS, learned)
    a.set_preference("son", "accept-state:coke:glass", "can")
    b.set_preference("father", "accept-state:juice:glass", "bottle")
    fresh = UserStore(SHIPPED_USERS, learned)
    assert fresh.get("son").preferences == {"accept-state:coke:glass": "can"}
    assert fresh.get("father").preferences == {"accept-state:juice:glass": "bottle"}


_LEARNER = """
import sys
from pathlib import Path
from engine.reuse.users import UserStore
learned, user, n = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
store = UserStore(None, learned)
for i in range(n):
    store.set_preference(user, f"key-{i}", f"{user}-{i}")
"""


def test_processes_learning_preferences_at_once_lose_none(tmp_path: Path) -> None:
    learned = tmp_path / "preferences.yaml"
    procs = [subprocess.Popen([sys.executable, "-c", _LEARNER, str(learned), user, "25"], cwd=REPO,
                              env=env(tmp_path), stderr=subprocess.PIPE, text=True)
             for user in ("son", "father", "mother")]
    errors = [p.communicate(timeout=120)[1] for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0], errors
    fresh = UserStore(SHIPPED_USERS, learned)
    for user in ("son", "father", "mother"):
        assert fresh.get(user).preferences == {f"key-{i}": f"{user}-{i}" for i in range(25)}
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_an_id_taken_meanwhile_by_another_process_is_replaced_by_the_next_free_one(case_dir: Path) -> None:
    mine, other = CaseBase(case_dir), CaseBase(case_dir)
    proposed = mine.new_id("bring-coke")
    assert other.new_id("bring-coke") == proposed
    other.add(_copy(other, proposed, "the other run's"), retained=True)
    path = retain(mine, mine_retriever := _Ids(), _copy(mine, proposed, "mine"),
                  Novelty(True, 0.5, BASE, "novel"))
    assert path is not None and path.stem == f"{proposed}-2"
    assert mine_retriever.added == [f"{proposed}-2"]
    fresh = CaseBase(case_dir)
    assert fresh.get(proposed).description == "the other run's"
    assert fresh.get(f"{proposed}-2").description == "mine"


class _Ids:
    """A retriever that records what it is given."""

    def __init__(self) -> None:
        self.ids: list[str] = []
        self.added: list[str] = []

    def add(self, case) -> None:  # type: ignore[no-untyped-def]
        self.added.append(case.id)


def test_a_case_the_same_as_one_stored_meanwhile_is_not_stored_again(case_dir: Path) -> None:
    mine, other = CaseBase(case_dir), CaseBase(case_dir)
    made = Provenance(source="derived", derived_from=BASE, created="2026-12-16T01:00:00")
    performed = replace(_copy(mine, "performed", "a run's case"), provenance=made)
    other.add(replace(performed, id=other.new_id("bring-coke")), retained=True)
    later = replace(performed, id=mine.new_id("bring-coke"),
                    provenance=replace(performed.provenance, created="2026-12-16T01:00:02"))
    with pytest.raises(StoredMeanwhile) as same:
        mine.add(later, retained=True)
    assert same.value.case_id == "bring-coke"
    assert len(CaseBase(case_dir)) == N_SHIPPED + 1


def test_a_retain_does_not_remove_another_writers_temp_file(case_dir: Path) -> None:
    pending = case_dir / ".preferences.a1b2c3.tmp"  # a live preference writer's, mid-write
    pending.write_text("preferences: {}\n")
    (case_dir / ".bring-x.xml.k2j3.tmp").write_text("<CASE")  # a killed case writer's: stale
    cb = CaseBase(case_dir)
    cb.add(_copy(cb, "fresh"))
    assert pending.exists()
    assert not (case_dir / ".bring-x.xml.k2j3.tmp").exists()


# A shipped run whose case is new to the base (the coke found in another room: a repair), so the
# retain writes a new case file; Fig. 7 now updates the case it reused instead.
NOVEL_RUN = "fault_moved_object"


def test_four_identical_runs_at_once_store_one_case_and_succeed(case_dir: Path, tmp_path: Path) -> None:
    script = "import sys\nfrom idro_tui.cli import main\nsys.exit(main(sys.argv[1:]))\n"
    procs = [subprocess.Popen([sys.executable, "-c", script, "run", NOVEL_RUN, "--cases",
                               str(case_dir), "--json"], cwd=REPO, env=env(tmp_path),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(4)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0, 0], [err[-800:] for _, err in outs]
    assert len(_case_files(case_dir)) == N_SHIPPED + 1  # one new case; the other runs updated it
    cb = CaseBase(case_dir)
    assert cb.problems == []
    learned = UserStore(SHIPPED_USERS, case_dir / "preferences.yaml").get("son").preferences
    assert learned  # the preference all four learned is there, once


# ---- 5. a full or read-only disk is one line, exit 2 ---------------------------------------------
def test_a_full_disk_at_retain_is_one_line_exit_2_and_the_event_says_not_stored(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "small", "400k") as mnt:
        cases = mnt / "cases"
        shutil.copytree(REPO / "cases", cases)
        result = idro(tmp_path, "run", NOVEL_RUN, "--cases", str(cases), "--json", code=(
            "import errno, os\n"
            "import engine.casebase.store as s\n"
            f"_pad = {str(mnt / 'pad')!r}\n"
            "_real = s.CaseBase.add\n"
            "def add(self, case, **kw):\n"  # fill the disk just before the retain
            "    fd = os.open(_pad, os.O_WRONLY | os.O_CREAT | os.O_APPEND)\n"
            "    for chunk in (b'x' * 4096, b'x'):\n"
            "        try:\n"
            "            while True: os.write(fd, chunk)\n"
            "        except OSError: pass\n"
            "    os.close(fd)\n"
            "    return _real(self, case, **kw)\n"
            "s.CaseBase.add = add\n"), timeout=180)
        line = one_line_error(result)
        assert result.returncode == 2
        assert line.startswith(f"idro: {cases}: cannot store the case") and "No space left on device" in line
        retained = [ln for ln in result.stdout.splitlines() if '"event": "retained"' in ln]
        assert len(retained) == 1 and '"path": null' in retained[0] and "not stored" in retained[0]
        assert len(_case_files(cases)) == N_SHIPPED and CaseBase(cases).problems == []


def test_a_read_only_case_base_is_one_line_exit_2(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "ro", "4m") as mnt:
        cases = mnt / "cases"
        shutil.copytree(REPO / "cases", cases)
        remount(mnt, "ro")
        listed = idro(tmp_path, "cases", "list", "--cases", str(cases))
        assert listed.returncode == 0 and f"{N_SHIPPED} cases" in listed.stdout  # reading needs no write
        result = idro(tmp_path, "run", "fig7_bring_coke", "--cases", str(cases), timeout=180)
        line = one_line_error(result)
        assert result.returncode == 2 and "Read-only file system" in line and str(cases) in line
        assert "not retained" in result.stdout


def test_a_write_that_fails_after_the_rename_still_reports_the_case_stored(
    case_dir: Path, tmp_path: Path
) -> None:
    # One free page: the case file lands, then the lock's count cannot be written.
    result = idro(tmp_path, "run", NOVEL_RUN, "--cases", str(case_dir), "--json", code=(
        "import errno\n"
        "import engine.casebase.store as s\n"
        "def full(fd, generation):\n"
        "    raise OSError(errno.ENOSPC, 'No space left on device')\n"
        "s._bump_generation = full\n"), timeout=180)
    no_traceback(result)
    assert result.returncode == 0
    retained = [ln for ln in result.stdout.splitlines() if '"event": "retained"' in ln]
    assert len(retained) == 1 and '"novel": true' in retained[0] and '"path": null' not in retained[0]
    assert len(_case_files(case_dir)) == N_SHIPPED + 1


def test_a_full_disk_while_seeding_is_one_line_exit_2(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "tiny", "64k") as mnt:
        result = idro(tmp_path, "cases", "list", code="", IDRO_CASES=str(mnt / "cases"))
        line = one_line_error(result)
        assert result.returncode == 2 and "No space left on device" in line
        assert [p.name for p in mnt.iterdir()] == []  # nothing half-seeded, no orphan


# ---- 6. the cache's stamp, and duplicate ids -----------------------------------------------------
def test_an_in_place_edit_with_the_mtime_put_back_is_seen_through_the_cache(case_dir: Path) -> None:
    CaseBase(case_dir, cache=True)
    path = case_dir / f"{BASE}.xml"
    st = path.stat()
    data = path.read_bytes()
    with open(path, "r+b") as f:  # same inode, same size
        f.write(data.replace(b"glass of coke", b"GLASS OF COKE"))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert CaseBase(case_dir, cache=True).get(BASE).description == "Bring me a GLASS OF COKE"


@pytest.mark.parametrize("planted", ["aaa.xml", "zzz.xml"])
def test_a_planted_duplicate_id_shadows_nothing_and_is_reported(case_dir: Path, planted: str) -> None:
    fake = replace(CaseBase(case_dir).get(BASE), description="planted")
    (case_dir / planted).write_bytes(write_case(fake))
    cb = CaseBase(case_dir)
    assert BASE not in cb
    files = sorted(Path(p.file).name for p in cb.problems)
    assert files == sorted([planted, f"{BASE}.xml"])
    assert all("duplicate case ID" in p.message and "neither is used" in p.message for p in cb.problems)


# ---- 7. the commands say what they skipped -------------------------------------------------------
@pytest.mark.parametrize("command", [["retrieve", "Bring me a coke"], ["run", "open_door"]],
                         ids=["retrieve", "run"])
def test_run_and_retrieve_say_how_many_files_they_skipped_and_where_to_see_why(
    case_dir: Path, tmp_path: Path, command: list[str]
) -> None:
    (case_dir / "torn.xml").write_text("<CASE ID='torn'><CTASKCATEGORY>")
    shutil.copy(REPO / "tests" / "data" / "bad_cases" / "unknown_action.xml", case_dir / "bad.xml")
    result = idro(tmp_path, *command, "--cases", str(case_dir), timeout=180)
    assert result.returncode == 0, result.stderr
    notes = [ln for ln in result.stderr.splitlines() if "skipped" in ln]
    assert notes == [f"idro: skipped 2 invalid case files in {case_dir}; "
                     f"`idro cases validate --cases {case_dir}` says why"]
