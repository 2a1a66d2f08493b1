"""Issue 27 items 2 and 6: the sweep's results file and options. A torn last line is mended on
--resume (the next record no longer glued onto it), a non-UTF-8 line is skipped, a FIFO or a
directory as --out is refused at once, a full disk names the file, bad numbers are refused,
and a run cancelled past its bound is a `timeout`."""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from test_hardening_support import idro, one_line_error, tmpfs

from engine.errors import IdroError, StorageError
from sweeps.results import Ran, Result, ResultsFile, ending_of, read_results


def _result(key: str, ending: str = "success") -> Result:
    return Result(key, "scenarios", key, "g", 0, 0, ending)


def _lines(n: int) -> bytes:
    return b"".join(json.dumps(_result(f"k{i}").to_json()).encode() + b"\n" for i in range(n))


@given(st.integers(1, 200))
@example(37)
@settings(max_examples=30, deadline=None)
def test_resume_on_a_torn_last_line_keeps_the_next_result(cut: int) -> None:
    path = Path(os.environ.get("TMPDIR", "/tmp")) / f"idro-torn-{os.getpid()}.jsonl"
    whole = _lines(2)
    torn = json.dumps(_result("k2").to_json()).encode()[: cut % 150 + 1]  # killed mid-line
    path.write_bytes(whole + torn)
    try:
        results = ResultsFile(path, resume=True)
        assert sorted(results.done) == ["k0", "k1"]
        results.add(_result("k3"))
        assert sorted(read_results(path)) == ["k0", "k1", "k3"]  # k3 was glued onto k2's fragment
        assert sorted(ResultsFile(path, resume=True).done) == ["k0", "k1", "k3"]
    finally:
        path.unlink()


def test_a_whole_last_line_without_its_newline_is_kept(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    path.write_bytes(_lines(2).rstrip(b"\n"))
    results = ResultsFile(path, resume=True)
    results.add(_result("k2"))
    assert sorted(read_results(path)) == ["k0", "k1", "k2"]


def test_a_line_that_is_not_utf8_is_skipped(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    path.write_bytes(_lines(1) + b'{"key": "\xff\xfe"}\n' + _lines(2)[len(_lines(1)):])
    assert sorted(ResultsFile(path, resume=True).done) == ["k0", "k1"]


@pytest.mark.parametrize("plant", ["fifo", "directory"])
def test_out_that_is_no_regular_file_is_refused_at_once(tmp_path: Path, plant: str) -> None:
    out = tmp_path / "out"
    os.mkfifo(out) if plant == "fifo" else out.mkdir()
    kind = "FIFO" if plant == "fifo" else "directory"
    with pytest.raises(IdroError, match=f"the results file is a {kind}"):
        ResultsFile(out)
    result = idro(tmp_path, "sweep", str(tmp_path), "--workers", "0", "--out", str(out), timeout=60)
    assert result.returncode == 2 and str(out) in one_line_error(result)


@pytest.mark.parametrize("option,value", [("--timeout", "nan"), ("--timeout", "inf"), ("--timeout", "-1"),
                                          ("--workers", "-3"), ("--runs", "1000000"), ("--runs", "0")])
def test_bad_sweep_numbers_are_refused_before_anything_runs(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], option: str, value: str) -> None:
    from idro_tui.cli import main

    assert main(["sweep", "generality", option, value, "--out", str(tmp_path / "r.jsonl")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"idro: {option} ")
    assert not (tmp_path / "r.jsonl").exists()


def test_a_full_disk_names_the_results_file(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "full", "64k") as mnt:
        path = mnt / "r.jsonl"
        results = ResultsFile(path)
        big = _result("k0")
        big.reason = "x" * 200_000
        with pytest.raises(StorageError) as err:
            results.add(big)
        message = str(err.value)
        assert message.startswith(f"{path}: ") and "No space left" in message and "--resume" in message


@pytest.mark.parametrize("ran,ending", [
    (Ran("hang", timed_out=True), "timeout"),  # cancelled past its bound, and it stopped
    (Ran("hang", timed_out=True, stuck=True), "hang"),  # still running after the cancel
    (Ran("success"), "success"),
])
def test_a_run_cancelled_past_its_bound_is_a_timeout(ran: Ran, ending: str) -> None:
    assert ending_of(ran) == ending
