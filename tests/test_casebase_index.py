"""Issue 27 item 9: the case base's index (`.index/cases.sqlite`) carries what listing,
statistics and retrieval read, so a command parses no case file that did not change; a file
added, edited, deleted or replaced behind the index's back is read again, a damaged index is
rebuilt, and what comes from the index equals what a full parse gives."""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
from dataclasses import replace
from pathlib import Path

import pytest

import engine.casebase.store as store
from engine.casebase.cache import CACHE_DIR, cache_path, decode_case, encode_case, fingerprint, read_cache
from engine.casebase.stats import case_stats
from engine.casebase.store import CaseBase
from engine.casebase.summary import CaseSummary, Decoder, from_columns, summarise, to_columns
from engine.errors import IdroError
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.rtdl.io import parse_case, write_case
from engine.rtdl.model import Case, ContextFeature
from engine.rtdl.taxonomy import Taxonomy
from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent
BASE = "bring-glass-of-coke"
N_SHIPPED = len(list((REPO / "cases").glob("*.xml")))


@pytest.fixture
def indexed(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every case base is indexed, as one of CACHE_MIN_FILES files is (the CLI's included)."""
    monkeypatch.setattr(store, "CACHE_MIN_FILES", 1)


def _same_as_a_full_parse(cb: CaseBase) -> None:
    fresh = CaseBase(cb.directory, cache=False)
    assert dict(cb.summaries) == {cid: summarise(c) for cid, c in fresh.cases.items()}
    assert dict(cb.cases) == dict(fresh.cases)
    assert cb.problems == fresh.problems


def _varied(cb: CaseBase, n: int) -> list[Case]:
    """n copies of the shipped cases with other ids and times: a base with near-copies."""
    seeds = [cb.cases[cid] for cid in cb.cases]
    out = []
    for i in range(n):
        seed = seeds[i % len(seeds)]
        context = tuple(ContextFeature(f.name, f.type, f"0{i % 10}:1{i % 6}") if f.name == "Time" else f
                        for f in seed.context)
        out.append(replace(seed, id=f"{seed.id}-v{i}", context=context))
    return out


# ---- nothing parsed that did not change -------------------------------------------------------
def test_a_second_load_parses_no_file_and_serves_every_case_from_the_index(
    case_dir: Path, parses: list[str]
) -> None:
    CaseBase(case_dir, cache=True)
    assert cache_path(case_dir).is_file() and len(parses) == N_SHIPPED
    parses.clear()
    cb = CaseBase(case_dir, cache=True)
    assert len(cb) == N_SHIPPED and parses == []
    served = dict(cb.cases)
    assert parses == []  # the cases themselves came from the index too, not from their files
    assert served == dict(CaseBase(case_dir, cache=False).cases)


def test_listing_and_retrieval_read_summaries_and_agree_with_a_full_parse(
    case_dir: Path, parses: list[str], capsys: pytest.CaptureFixture[str], indexed: None
) -> None:
    CaseBase(case_dir, cache=True)
    fresh = CaseBase(case_dir, cache=False)
    parses.clear()
    assert main(["--cases", str(case_dir), "cases", "list"]) == 0
    listed = capsys.readouterr().out
    assert parses == []
    for case in fresh.cases.values():
        assert case.id in listed
    model = FeatureModel.load(case_dir)
    from_index = Retriever(model).attach(CaseBase(case_dir, cache=True))
    from_cases = Retriever(model)
    for case in fresh.cases.values():
        from_cases.add(case)
    assert parses == []
    for case in list(fresh.cases.values())[::5]:
        query = model.case_values(case)
        assert from_index.retrieve(query, k=7) == from_cases.retrieve(query, k=7)


def test_add_many_indexes_as_add_does_one_by_one(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    cases = [*cb.cases.values(), *_varied(cb, 60)]
    cases.append(replace(cases[0], id="a-new-room", context=(ContextFeature("Location", "string", "attic"),)))
    model = FeatureModel.load(case_dir)
    bulk = Retriever.from_cases(cases[:30], model)
    bulk.add_many(cases[30:])  # new values past the first bits: the columns are re-packed
    one = Retriever(model)
    for case in cases:
        one.add(case)
    assert bulk.ids == one.ids
    for case in cases[::7]:
        query = model.case_values(case)
        same = ("TaskCategory",)
        assert bulk.retrieve(query, k=9, same=same) == one.retrieve(query, k=9, same=same)


# ---- stale: a file changed behind the index's back -------------------------------------------
def test_a_file_copied_in_behind_the_index_is_read(case_dir: Path, parses: list[str]) -> None:
    cb = CaseBase(case_dir, cache=True)
    other = tmp = case_dir.parent / "elsewhere.xml"
    tmp.write_bytes(write_case(replace(cb.cases[BASE], id="copied-in", description="copied in")))
    shutil.copy(other, case_dir / "copied-in.xml")  # as `cp` does
    parses.clear()
    again = CaseBase(case_dir, cache=True)
    assert parses == ["copied-in.xml"]
    assert again.summaries["copied-in"].description == "copied in"
    _same_as_a_full_parse(again)


def test_a_file_edited_in_place_is_read_again_even_with_its_size_and_mtime_kept(
    case_dir: Path, parses: list[str]
) -> None:
    CaseBase(case_dir, cache=True)
    path = case_dir / f"{BASE}.xml"
    st = path.stat()
    data = path.read_bytes()
    with open(path, "r+b") as f:  # same inode, same size, the mtime put back: only ctime moved
        f.write(data.replace(b"glass of coke", b"GLASS OF COKE"))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    parses.clear()
    cb = CaseBase(case_dir, cache=True)
    assert parses == [path.name]
    assert cb.summaries[BASE].description == cb.cases[BASE].description == "Bring me a GLASS OF COKE"
    _same_as_a_full_parse(cb)


def test_a_file_replaced_by_an_editor_is_read_again(case_dir: Path, parses: list[str]) -> None:
    cb = CaseBase(case_dir, cache=True)
    path = case_dir / f"{BASE}.xml"
    st = path.stat()
    swap = case_dir / ".bring.swp"  # an editor writes aside, then renames over: a new inode
    swap.write_bytes(path.read_bytes().replace(b"glass of coke", b"glass of COLA"))
    os.utime(swap, ns=(st.st_atime_ns, st.st_mtime_ns))
    os.replace(swap, path)
    parses.clear()
    again = CaseBase(case_dir, cache=True)
    assert parses == [path.name]
    assert again.cases[BASE].description == "Bring me a glass of COLA" != cb.cases[BASE].description
    _same_as_a_full_parse(again)


def test_a_file_deleted_behind_the_index_is_gone_from_it(case_dir: Path, parses: list[str]) -> None:
    CaseBase(case_dir, cache=True)
    (case_dir / "find-cup.xml").unlink()
    parses.clear()
    cb = CaseBase(case_dir, cache=True)
    assert parses == [] and "find-cup" not in cb.summaries and "find-cup" not in cb.cases
    cached = read_cache(case_dir, fingerprint(Taxonomy.load()))
    assert cached is not None and "find-cup.xml" not in cached.entries  # the index was rewritten
    _same_as_a_full_parse(cb)


def test_a_file_that_turns_invalid_is_reported_and_skipped_through_the_index(case_dir: Path) -> None:
    CaseBase(case_dir, cache=True)
    (case_dir / f"{BASE}.xml").write_text('<CASE ID="bring-glass-of-coke">\n  <CTASKCATEGORY>')
    for _ in range(2):  # parsed, then the problem read back from the index
        cb = CaseBase(case_dir, cache=True)
        assert BASE not in cb.summaries and BASE not in cb.cases
        assert [Path(p.file).name for p in cb.problems] == [f"{BASE}.xml"]
        _same_as_a_full_parse(cb)


def test_get_parses_the_file_and_names_it_when_it_changed_since(case_dir: Path, parses: list[str]) -> None:
    CaseBase(case_dir, cache=True)
    parses.clear()
    cb = CaseBase(case_dir, cache=True)
    assert cb.get(BASE) == cb.cases[BASE] and parses == [f"{BASE}.xml"]  # run or shown: parsed
    path = case_dir / "find-cup.xml"
    path.write_text("<CASE")  # after the scan
    with pytest.raises(IdroError, match=r"find-cup\.xml.*changed since the case base was read") as err:
        cb.get("find-cup")
    assert "\n" not in str(err.value)


# ---- a damaged index is rebuilt, never trusted ----------------------------------------------
def _flip_in_columns(path: Path) -> None:
    db = sqlite3.connect(path)
    value = db.execute("SELECT value FROM meta WHERE key = 'columns'").fetchone()[0]
    db.execute("UPDATE meta SET value = ? WHERE key = 'columns'", (value[:-1] + bytes([value[-1] ^ 1]),))
    db.commit()
    db.close()


def _lie_in_columns(path: Path) -> None:
    """Columns that are whole JSON but say another case is there (the digest no longer fits)."""
    import zlib

    db = sqlite3.connect(path)
    value = db.execute("SELECT value FROM meta WHERE key = 'columns'").fetchone()[0]
    doc = json.loads(zlib.decompress(value))
    doc["id"][0] = "planted"
    db.execute("UPDATE meta SET value = ? WHERE key = 'columns'", (zlib.compress(json.dumps(doc).encode()),))
    db.commit()
    db.close()


def _damage_bodies(path: Path) -> None:
    db = sqlite3.connect(path)
    db.execute("UPDATE bodies SET body = X'00FF00'")
    db.commit()
    db.close()


def _drop_tables(path: Path) -> None:
    db = sqlite3.connect(path)
    db.executescript("DROP TABLE meta; CREATE VIEW meta AS SELECT 'format' AS key, 'x' AS value;")
    db.close()


DAMAGE = {
    "empty": lambda p: p.write_bytes(b""),
    "garbage": lambda p: p.write_bytes(b"not an index at all" * 100),
    "truncated": lambda p: p.write_bytes(p.read_bytes()[: p.stat().st_size // 3]),
    "truncated-to-a-page": lambda p: p.write_bytes(p.read_bytes()[:4096]),
    "bit-flip-in-columns": _flip_in_columns,
    "columns-that-lie": _lie_in_columns,
    "bodies-damaged": _damage_bodies,
    "tables-replaced": _drop_tables,
    "a-directory": lambda p: (p.unlink(), p.mkdir()),
    "a-fifo": lambda p: (p.unlink(), os.mkfifo(p)),
}


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_a_damaged_index_is_never_trusted_and_is_rebuilt(case_dir: Path, damage: str) -> None:
    CaseBase(case_dir, cache=True)
    DAMAGE[damage](cache_path(case_dir))
    cb = CaseBase(case_dir, cache=True)
    assert len(cb) == N_SHIPPED and cb.problems == [] and "planted" not in cb.summaries
    _same_as_a_full_parse(cb)
    if damage not in ("a-directory", "a-fifo", "bodies-damaged"):  # those are left as they are
        cached = read_cache(case_dir, fingerprint(Taxonomy.load()))
        assert cached is not None and len(cached.entries) == N_SHIPPED


def test_an_index_of_another_directory_or_version_is_rebuilt(case_dir: Path, tmp_path: Path) -> None:
    (case_dir / "torn.xml").write_text("<CASE")
    CaseBase(case_dir, cache=True)
    moved = tmp_path / "moved"
    shutil.copytree(case_dir, moved)
    cb = CaseBase(moved, cache=True)
    assert [p.file for p in cb.problems] == [str(moved / "torn.xml")]
    assert read_cache(moved, "another fingerprint") is None


def test_the_old_pickled_cache_is_never_read_and_goes(case_dir: Path) -> None:
    (case_dir / CACHE_DIR).mkdir()
    (case_dir / CACHE_DIR / "cases.pickle").write_bytes(b"\x80\x04planted")
    CaseBase(case_dir, cache=True)
    assert sorted(p.name for p in (case_dir / CACHE_DIR).iterdir()) == ["cases.sqlite"]


# ---- what the index stores round-trips ---------------------------------------------------------
def test_every_case_and_summary_round_trips_through_the_index_form() -> None:
    files = [*sorted((REPO / "cases").glob("*.xml")), *sorted((REPO / "tests" / "data").rglob("*.xml"))]
    cases = []
    for path in files:
        try:
            cases.append(parse_case(path))
        except IdroError:
            continue
    assert len(cases) > N_SHIPPED
    decoder = Decoder()
    for case in cases:
        assert decode_case(encode_case(case), decoder) == case
    summaries: list[CaseSummary | None] = [summarise(c) for c in cases]
    summaries[3] = None  # an invalid file's row
    assert from_columns(json.loads(json.dumps(to_columns(summaries)))) == summaries


# ---- statistics ----------------------------------------------------------------------------------
def _stats_json(case_dir: Path, capsys: pytest.CaptureFixture[str]) -> dict:
    assert main(["--cases", str(case_dir), "cases", "stats", "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_stats_from_the_index_agree_with_a_full_parse_through_changes(
    case_dir: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, indexed: None
) -> None:
    from engine.retain.ids import retain_rules

    cb = CaseBase(case_dir, cache=True)
    for case in _varied(cb, 30):
        cb.add(case)
    model = FeatureModel.load(case_dir)
    near = float(retain_rules()["near_copy"])

    def full() -> dict:
        cases = CaseBase(case_dir, cache=False).cases
        stats = case_stats(dict(cases), lambda cs: Retriever.from_cases(cs, model), model, near)
        return stats.to_json() | {"directory": str(case_dir)}

    first = _stats_json(case_dir, capsys)  # computed, and kept in the index
    assert first == full() and first["near_copies"]["count"]
    retrievals: list[int] = []
    real = Retriever.retrieve
    monkeypatch.setattr(Retriever, "retrieve",
                        lambda self, *a, **k: retrievals.append(1) or real(self, *a, **k))
    assert _stats_json(case_dir, capsys) == first and retrievals == []  # from the index
    # A case of one category edited behind the index: that category is computed again.
    path = case_dir / "find-cup.xml"
    path.write_bytes(path.read_bytes().replace(b"kitchen", b"bedroom", 1))
    again = _stats_json(case_dir, capsys)
    computed = len(retrievals)  # one per case of find-cup's category only
    assert 0 < computed < len(again["per_case"]) and again == full()


def test_the_statistics_setting_is_the_same_in_every_process() -> None:
    """A frozenset's repr follows the process's string hashing: the key must not."""
    import subprocess
    import sys

    code = ("from engine.casebase.stats import setting; from engine.retrieve.features import FeatureModel; "
            "print(setting(FeatureModel.load(), 0.1, ()))")
    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=REPO,
                           env={**os.environ, "PYTHONPATH": str(REPO), "PYTHONHASHSEED": seed}).stdout
            for seed in ("1", "2", "3")}
    assert len(outs) == 1


def test_without_proc_the_index_is_read_into_memory(case_dir: Path, monkeypatch: pytest.MonkeyPatch,
                                                   parses: list[str]) -> None:
    import engine.casebase.cache as cache

    CaseBase(case_dir, cache=True)
    monkeypatch.setattr(cache, "_FDS", str(case_dir / "no-proc-here"))
    parses.clear()
    cb = CaseBase(case_dir, cache=True)
    assert parses == [] and len(cb) == N_SHIPPED
    assert cb.cases[BASE] == CaseBase(case_dir, cache=False).cases[BASE]


def test_a_writer_killed_mid_index_leaves_a_temp_that_is_ignored_then_removed(case_dir: Path) -> None:
    CaseBase(case_dir, cache=True)
    stale = case_dir / CACHE_DIR / ".cases.sqlite.4242.deadbeef.tmp"
    stale.write_bytes(cache_path(case_dir).read_bytes()[:1000])  # as a kill -9 mid-write leaves it
    cb = CaseBase(case_dir, cache=True)
    assert len(cb) == N_SHIPPED and cb.problems == [] and stale.exists()
    (case_dir / "find-cup.xml").unlink()  # a removed file: the index is rewritten, under the lock
    CaseBase(case_dir, cache=True)
    assert not stale.exists()
    assert sorted(p.name for p in (case_dir / CACHE_DIR).iterdir()) == ["cases.sqlite"]
