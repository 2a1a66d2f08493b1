"""The RTCD survives what happens to it: two app instances retaining at once, a writer
killed mid-retain, stale temp files, corrupt case files and a corrupt or stale cache."""

from __future__ import annotations

import os
import pickle
import random
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.cache import CACHE_DIR, CACHE_FILE, cache_path, fingerprint, read_cache
from engine.casebase.store import CACHE_MIN_FILES, CaseBase
from engine.rtdl.io import parse_case, write_case
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent
N_SHIPPED = len(list((REPO / "cases").glob("*.xml")))
BASE = "bring-glass-of-coke"


def _case(cb: CaseBase, case_id: str) -> Case:
    return replace(cb.get(BASE), id=case_id, description=f"copy {case_id}")


def _visible_files(directory: Path) -> list[Path]:
    return sorted(p for p in directory.glob("*.xml"))


def _temps(directory: Path) -> list[str]:
    found = [p.name for p in directory.iterdir() if p.name.endswith(".tmp")]
    index = directory / CACHE_DIR
    if index.is_dir():
        found += [p.name for p in index.iterdir() if p.name.endswith(".tmp")]
    return found


# ---- two app instances on one case base -------------------------------------------------------
_ADDER = """
import sys, time
from dataclasses import replace
from pathlib import Path
sys.path.insert(0, {repo!r})
from engine.casebase.store import CaseBase
directory, prefix, n, go = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), Path(sys.argv[4])
cb = CaseBase(directory, cache=True)
base = cb.get({base!r})
while not go.exists():
    time.sleep(0.001)
for i in range(n):
    cb.add(replace(base, id=f"{{prefix}}-{{i}}", description=f"copy {{prefix}}-{{i}}"))
print(len(cb))
"""


def test_two_processes_retaining_at_once_both_land_and_nothing_is_corrupt(
    case_dir: Path, tmp_path: Path
) -> None:
    go = tmp_path / "go"
    script = _ADDER.format(repo=str(REPO), base=BASE)
    n = 40
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", script, str(case_dir), prefix, str(n), str(go)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for prefix in ("a", "b")
    ]
    time.sleep(0.5)  # both have loaded the case base before either starts adding
    go.touch()
    outs = [p.communicate(timeout=60) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], [err for _, err in outs]
    # The one that finished last saw every case: its own and the other's.
    assert max(int(out) for out, _ in outs) == N_SHIPPED + 2 * n
    for cache in (True, False):
        cb = CaseBase(case_dir, cache=cache)
        assert cb.problems == []
        assert len(cb) == N_SHIPPED + 2 * n
        for prefix in "ab":
            for i in range(n):
                assert cb.get(f"{prefix}-{i}") == _case(cb, f"{prefix}-{i}")
    assert _temps(case_dir) == []


# ---- a writer killed mid-retain ---------------------------------------------------------------
def _retain_until_killed(directory: Path, prefix: str, report: int) -> None:
    """In a forked child: add cases forever, writing each id to `report` once add returned."""
    try:
        cb = CaseBase(directory, cache=True)
        base = cb.get(BASE)
        for i in range(10_000):
            case_id = f"{prefix}-{i}"
            cb.add(replace(base, id=case_id, description=f"copy {case_id}"))
            os.write(report, f"{case_id}\n".encode())
    finally:
        os._exit(0)


def test_sigkill_during_retain_never_loses_a_committed_case_nor_shows_a_partial_one(case_dir: Path) -> None:
    rng = random.Random(20261213)
    committed: list[str] = []
    for kill in range(30):
        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child
            os.close(read)
            _retain_until_killed(case_dir, f"k{kill}", write)
        os.close(write)
        time.sleep(rng.uniform(0.0, 0.25))  # anywhere in load, validate, write, fsync, rename
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        with os.fdopen(read, "rb") as f:
            committed += f.read().decode().split()
        cb = CaseBase(case_dir, cache=kill % 2 == 0)  # with and without the cache
        assert cb.problems == [], f"after kill {kill}: {cb.problems[:3]}"
        missing = [cid for cid in committed if cid not in cb]
        assert missing == [], f"after kill {kill}"
        # Every visible file is a whole case: it loaded (no problems) and none is left over.
        assert len(_visible_files(case_dir)) == len(cb)
    assert len(committed) >= 10  # the kills did not all land before the first add
    cb = CaseBase(case_dir)
    for cid in committed:
        assert parse_case(cb.path_of(cid)) == _case(cb, cid)
    cb.add(_case(cb, "after-the-kills"))  # the next retain, under the lock, clears stale temp files
    assert _temps(case_dir) == []


def test_stale_temp_file_is_ignored_then_removed_by_the_next_retain(case_dir: Path) -> None:
    stale = case_dir / ".bring-x.xml.k2j3.tmp"
    stale.write_bytes(write_case(replace(CaseBase(case_dir).get(BASE), id="bring-x"))[:200])
    cb = CaseBase(case_dir)
    assert "bring-x" not in cb and cb.problems == [] and stale.exists()
    cb.add(_case(cb, "fresh"))
    assert not stale.exists()
    assert len(CaseBase(case_dir)) == N_SHIPPED + 1


# ---- corrupt case files --------------------------------------------------------------------------
def test_corrupt_file_is_reported_by_name_and_line_and_the_rest_loads(case_dir: Path) -> None:
    (case_dir / "torn.xml").write_text('<CASE ID="torn">\n  <CTASKCATEGORY>Carrying\n  <SUBTASK')
    (case_dir / "binary.xml").write_bytes(b"\x00\xff\xfe garbage")
    for cache in (False, True, True):  # the second cached load reads the problems from the cache
        cb = CaseBase(case_dir, cache=cache)
        assert len(cb) == N_SHIPPED
        by_file = {Path(p.file).name: p for p in cb.problems}
        assert set(by_file) == {"torn.xml", "binary.xml"}
        assert by_file["torn.xml"].line == 3
        assert by_file["torn.xml"].file == str(case_dir / "torn.xml")


def test_cli_list_and_validate_name_the_skipped_files(
    case_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (case_dir / "torn.xml").write_text('<CASE ID="torn">\n  <CTASKCATEGORY>Carrying\n  <SUBTASK')
    assert main(["--cases", str(case_dir), "cases", "list"]) == 0
    out, err = capsys.readouterr()
    assert f"{N_SHIPPED} cases" in out
    assert f"idro: skipped: {case_dir / 'torn.xml'}:3:" in err
    assert main(["--cases", str(case_dir), "cases", "validate"]) == 2
    out, err = capsys.readouterr()
    assert f"{case_dir / 'torn.xml'}:3:" in out
    assert f"1 problem(s) in 1 of {N_SHIPPED + 1} case file(s)" in err


# ---- the cache of parsed cases -------------------------------------------------------------------
def test_small_case_base_gets_no_cache_unless_asked(case_dir: Path) -> None:
    assert N_SHIPPED < CACHE_MIN_FILES
    CaseBase(case_dir)
    assert not (case_dir / CACHE_DIR).exists()
    CaseBase(case_dir, cache=True)
    assert cache_path(case_dir).is_file()


def _rewrite_in_place_keeping_the_stamp(path: Path, old: bytes, new: bytes) -> None:
    st = path.stat()
    data = path.read_bytes()
    assert len(old) == len(new) and old in data
    with open(path, "r+b") as f:  # same inode, same size
        f.write(data.replace(old, new))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_cached_load_serves_unchanged_files_and_reparses_changed_ones(
    case_dir: Path, parses: list[str]
) -> None:
    CaseBase(case_dir, cache=True)
    parses.clear()
    parsed = parses
    assert CaseBase(case_dir, cache=True).cases[BASE].description == "Bring me a glass of coke"
    assert parsed == []  # every file came from the cache
    # An in-place edit of the same size with the mtime put back still shows: the ctime moved.
    _rewrite_in_place_keeping_the_stamp(path := case_dir / f"{BASE}.xml", b"glass of coke", b"GLASS OF COKE")
    assert CaseBase(case_dir, cache=True).cases[BASE].description == "Bring me a GLASS OF COKE"
    assert parsed == [path.name]


def test_cache_follows_added_changed_and_removed_files(case_dir: Path) -> None:
    cb = CaseBase(case_dir, cache=True)
    cb.add(_case(cb, "added"))
    (case_dir / "find-cup.xml").unlink()
    shutil.copy(REPO / "tests" / "data" / "bad_cases" / "unknown_action.xml", case_dir / "bad.xml")
    fresh = CaseBase(case_dir, cache=True)
    assert "added" in fresh and "find-cup" not in fresh
    assert [Path(p.file).name for p in fresh.problems] == ["bad.xml"]
    cached = read_cache(case_dir, fingerprint(Taxonomy.load()))
    assert cached is not None and cached.between == []
    assert set(cached.entries) == {p.name for p in _visible_files(case_dir)}
    _, case, problems = cached.entries["bad.xml"]
    assert case is None and problems
    uncached = CaseBase(case_dir, cache=False)
    assert dict(fresh.cases) == dict(uncached.cases) and fresh.problems == uncached.problems


@pytest.mark.parametrize(
    "damage",
    [b"", b"not a pickle", pickle.dumps({"a": 1}), pickle.dumps(((99, "key", "dir"), {}))],
    ids=["empty", "garbage", "wrong-shape", "old-format"],
)
def test_corrupt_cache_is_ignored_and_rebuilt(case_dir: Path, damage: bytes) -> None:
    CaseBase(case_dir, cache=True)
    good = cache_path(case_dir).read_bytes()
    cache_path(case_dir).write_bytes(damage or good[: len(good) // 2])
    cb = CaseBase(case_dir, cache=True)
    assert len(cb) == N_SHIPPED and cb.problems == []
    cached = read_cache(case_dir, fingerprint(Taxonomy.load()))
    assert cached is not None and len(cached.entries) == N_SHIPPED


class _Planted:
    def __reduce__(self):  # noqa: ANN204 - the pickle payload
        return (os.system, ("touch planted-by-pickle",))


def test_planted_cache_cannot_run_code(case_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(case_dir)
    (case_dir / CACHE_DIR).mkdir()
    (case_dir / CACHE_DIR / CACHE_FILE).write_bytes(pickle.dumps(_Planted()))
    assert len(CaseBase(case_dir, cache=True)) == N_SHIPPED
    assert not (case_dir / "planted-by-pickle").exists()


def test_cache_copied_with_its_case_base_is_rebuilt_for_the_new_place(case_dir: Path, tmp_path: Path) -> None:
    (case_dir / "torn.xml").write_text("<CASE")
    CaseBase(case_dir, cache=True)
    moved = tmp_path / "moved"
    shutil.copytree(case_dir, moved)
    cb = CaseBase(moved, cache=True)
    assert [p.file for p in cb.problems] == [str(moved / "torn.xml")]


def test_many_cases_load_alike_cold_and_warm_and_retain_sees_the_new_one(tmp_path: Path) -> None:
    """Above the cache threshold: the cached load equals the parsed one, and add lands."""
    shipped = CaseBase(REPO / "cases", cache=False)
    seeds = list(shipped)
    big = tmp_path / "big"
    big.mkdir()
    n = CACHE_MIN_FILES + 10
    for i in range(n):
        seed = seeds[i % len(seeds)]
        (big / f"c{i:05d}.xml").write_bytes(write_case(replace(seed, id=f"{seed.id}-{i:05d}")))
    cold = CaseBase(big)
    assert cache_path(big).is_file() and len(cold) == n
    warm = CaseBase(big)
    assert dict(warm.cases) == dict(cold.cases) and warm.problems == cold.problems == []
    added = replace(seeds[0], id="one-more")
    cold.add(added)
    assert warm.reload() == [added]
    assert CaseBase(big).get("one-more") == added


def _same(a: CaseBase, b: CaseBase) -> None:
    assert dict(a.cases) == dict(b.cases)
    assert a.problems == b.problems
    assert {cid: a.path_of(cid) for cid in a.cases} == {cid: b.path_of(cid) for cid in b.cases}


def test_cached_and_long_lived_case_bases_agree_with_a_fresh_parse_through_changes(case_dir: Path) -> None:
    """Problems between files (ids, CASEREFs) are cached and updated for new files only;
    whatever changes, the result equals parsing every file again."""
    bad = REPO / "tests" / "data" / "bad_cases" / "casebase"
    # Each step adds (source, name) files and removes names; the incremental checks run from a
    # state with no problem between files, so the first two steps start from one.
    steps: list[tuple[list[tuple[Path, str]], list[str]]] = [
        ([(case_dir / f"{BASE}.xml", "aaa-copy.xml")], []),  # a new file, sorted first, reuses an old id
        ([], ["aaa-copy.xml"]),
        ([(bad / "cycle_a.xml", "cycle_a.xml"), (bad / "cycle_b.xml", "cycle_b.xml")], []),  # a new cycle
        ([(bad / "good_parent.xml", "good_parent.xml")], []),  # refers to a missing case
        ([(bad / "good_child.xml", "good_child.xml")], []),  # which now appears
        ([(bad / "caseref_dangling.xml", "dangling.xml"), (bad / "refers_to_invalid.xml", "r.xml")], []),
    ]
    live = CaseBase(case_dir, cache=True)
    for n, (added, removed) in enumerate(steps):
        for src, name in added:
            shutil.copy(src, case_dir / name)
        for name in removed:
            (case_dir / name).unlink()
        live.reload()
        fresh = CaseBase(case_dir, cache=False)
        _same(CaseBase(case_dir, cache=True), fresh)
        _same(live, fresh)
        if n == 0:  # neither file keeps the id: both are reported
            assert BASE not in live
            assert {Path(p.file).name for p in live.problems} == {"aaa-copy.xml", f"{BASE}.xml"}
    assert "good-parent" in live and "cycle-a" not in live and "refers-to-invalid" not in live
    # Retaining the missing case mends the two files that referred to it.
    live.add(replace(live.get("find-cup"), id="no-such-case"))
    live.reload()
    fresh = CaseBase(case_dir, cache=False)
    assert {"caseref-dangling", "refers-to-invalid"} <= set(fresh.cases)
    _same(live, fresh)
    _same(CaseBase(case_dir, cache=True), fresh)
