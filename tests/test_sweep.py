"""`idro sweep` (sweeps/runner.py, cluster.py, cmd_sweep.py) on a tiny scenario folder:
a local Dask cluster gives the same results, run by run, as the same runs one after another;
an interrupted sweep keeps what finished and --resume does the rest, each run once; a run past
its bound is cancelled and reported."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from idro_tui import cmd_sweep
from idro_tui.cli import main
from sweeps import scenarios
from sweeps.results import ResultsFile
from sweeps.runner import Runner

pytestmark = pytest.mark.sim

REPO = Path(__file__).resolve().parent.parent
QUICK = ("fig7_bring_coke", "guide_guest", "refuse_hot_drink_child", "throw_can")  # ~4 s in all
LINE_FIELDS = {"scenario", "seed", "outcome", "reason", "questions", "timings", "worker"}


def _folder(tmp_path: Path, names: tuple[str, ...] = QUICK) -> Path:
    folder = tmp_path / "runs"
    folder.mkdir()
    for name in names:
        shutil.copy(REPO / "scenarios" / f"{name}.yaml", folder)
    return folder


def _lines(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def _what_happened(line: dict) -> tuple:
    return line["ending"], line["outcome"], line["reason"], line["questions"], line["detail"]


def test_a_local_cluster_sweep_equals_the_runs_one_after_another_even_interrupted_and_resumed(
        tmp_path, monkeypatch, capsys):
    folder = _folder(tmp_path)
    seq, par = tmp_path / "seq.jsonl", tmp_path / "par.jsonl"
    assert main(["sweep", str(folder), "--workers", "0", "--out", str(seq)]) == 0
    one_by_one = {line["key"]: line for line in _lines(seq)}
    assert len(one_by_one) == len(QUICK)
    for line in one_by_one.values():
        assert LINE_FIELDS <= set(line), line
        assert line["worker"] == "local" and line["timings"]["wall_s"] > 0
        assert "met" in line["detail"]["expect"], line  # the scenario's expect: is checked
    assert "| total" in capsys.readouterr().out

    ran = 0
    real = cmd_sweep.PlainProgress.ran

    def interrupt_after_two(self, job, result):  # Ctrl+C while the cluster has runs in hand
        nonlocal ran
        real(self, job, result)
        ran += 1
        if ran == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(cmd_sweep.PlainProgress, "ran", interrupt_after_two)
    assert main(["sweep", str(folder), "--workers", "2", "--out", str(par)]) == 1
    assert "--resume" in capsys.readouterr().err
    assert len(_lines(par)) == 2  # what finished is kept, nothing else
    monkeypatch.setattr(cmd_sweep.PlainProgress, "ran", real)

    assert main(["sweep", str(folder), "--workers", "2", "--out", str(par), "--resume"]) == 0
    out = capsys.readouterr().out
    assert "2 already done" in out
    lines = _lines(par)
    assert sorted(line["key"] for line in lines) == sorted(one_by_one)  # each run once
    for line in lines:
        assert line["worker"].startswith("tcp://"), line
        assert _what_happened(line) == _what_happened(one_by_one[line["key"]]), line["key"]


def test_a_run_past_its_bound_is_cancelled_and_reported_and_the_worker_goes_on(tmp_path):
    folder = tmp_path / "runs"
    folder.mkdir()
    (folder / "a_long.yaml").write_text(  # ~5 s of driving and vacuuming
        "user: father\ncontext: {location: living_room, time: '14:00'}\n"
        "turns: [{say: Vacuum the living room}, {answer: 'yes'}, {answer: 'yes'}]\n")
    shutil.copy(REPO / "scenarios" / "open_door.yaml", folder / "b_quick.yaml")
    jobs = scenarios.jobs([folder], timeout_s=1.0)
    with Runner(workers=0, scratch=tmp_path) as runner:
        long_run, quick = runner.run(jobs[:1], ResultsFile(None)) + runner.run(
            [scenarios.ScenarioJob(**{**jobs[1].__dict__, "timeout_s": 60.0})], ResultsFile(None))
    assert (long_run.ending, long_run.timed_out, long_run.outcome) == ("timeout", True, "aborted"), long_run
    assert "not over after 1 s" in long_run.reason
    assert quick.ending == "success", quick  # the same robot runs the next one


def test_a_bad_source_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["sweep", str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nowhere" in err
    (tmp_path / "bad.yaml").write_text("user: nobody_like_this\nturns: [{say: hi}]\n")
    assert main(["sweep", str(tmp_path), "--workers", "0", "--out", str(tmp_path / "r.jsonl")]) == 2
    assert "bad.yaml" in capsys.readouterr().err
    assert not (tmp_path / "r.jsonl").exists()  # nothing ran


def test_the_learning_curve_is_a_sweep_one_run_per_variant_with_its_report(tmp_path, capsys):
    out = tmp_path / "learning.jsonl"
    assert main(["sweep", "learning", "--variants", "full,replay", "--commands", "2", "--workers", "0",
                 "--out", str(out)]) == 0
    lines = {line["key"]: line for line in _lines(out)}
    assert sorted(lines) == ["learning-1/full", "learning-1/replay"]
    assert all(len(line["detail"]["steps"]) == 2 for line in lines.values()), lines
    printed = capsys.readouterr().out
    assert "Learning curve: seed 1" in printed and "| replay" in printed  # learning.py's report
    assert main(["sweep", "learning", "--runs", "3"]) == 2  # one run per variant: --runs is bad input


def test_the_eta_is_the_pace_since_the_sweep_began_not_between_the_last_finishes():
    assert cmd_sweep.eta_s(began=0.0, now=12.0, ran=3, left=13) == 52.0  # two workers finishing together
    assert cmd_sweep.eta_s(began=0.0, now=5.0, ran=0, left=10) is None  # nothing to go on yet
