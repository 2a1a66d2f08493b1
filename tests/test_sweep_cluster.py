"""`idro sweep --scheduler` on a real Dask cluster on localhost (`dask scheduler`, two
`dask worker` processes): one worker is killed mid-run, and every run's result still arrives,
exactly once, from the worker that is left; a run past its bound on that cluster is cancelled on
its worker and reported as `timeout`."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

pytestmark = pytest.mark.sim
distributed = pytest.importorskip("distributed")

REPO = Path(__file__).resolve().parent.parent
DASK = Path(sys.executable).with_name("dask")
RUNS = ("fig7_bring_coke", "learned_preference", "teach_water_plant", "fault_slip")  # 1.5-4 s each
LONG_RUN = ("user: father\ncontext: {location: living_room, time: '14:00'}\n"  # ~5 s of vacuuming
            "turns: [{say: Vacuum the living room}, {answer: 'yes'}, {answer: 'yes'}]\n")


def _wait(what, until: float, step: float = 0.1):
    while time.monotonic() < until:
        got = what()
        if got:
            return got
        time.sleep(step)
    raise AssertionError(f"timed out waiting for {what}")


def _lines(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()] if path.is_file() else []


@dataclass
class Cluster:
    address: str
    workers: dict[str, subprocess.Popen]
    root: Path
    env: dict[str, str]

    def sweep(self, *args: str) -> subprocess.Popen:
        command = [sys.executable, "-m", "idro_tui.cli", "sweep", *args, "--scheduler", self.address]
        return subprocess.Popen(command, cwd=self.root, env=self.env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory) -> Iterator[Cluster]:
    """A scheduler and workers w1, w2 as processes, shared by this file's tests (w1 is killed)."""
    root = tmp_path_factory.mktemp("cluster")
    env = {**os.environ, "MUJOCO_GL": "osmesa", "PYTHONPATH": str(REPO)}
    started: list[subprocess.Popen] = []

    def start(*args: str, log: str) -> subprocess.Popen:
        p = subprocess.Popen([str(DASK), *args], cwd=root, env=env, stdout=subprocess.DEVNULL,
                             stderr=open(root / log, "w"))
        started.append(p)
        return p

    sched_file = root / "scheduler.json"
    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(sched_file), log="scheduler.log")
        address = _wait(lambda: sched_file.is_file() and json.loads(sched_file.read_text() or "{}")
                        .get("address"), time.monotonic() + 60)
        workers = {name: start("worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                               "--name", name, "--local-directory", str(root / name), log=f"{name}.log")
                   for name in ("w1", "w2")}
        yield Cluster(address, workers, root, env)
    finally:
        for p in reversed(started):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(15)
                except subprocess.TimeoutExpired:
                    p.kill()


def test_a_worker_killed_mid_run_loses_no_run_and_counts_none_twice(cluster, tmp_path):
    folder = tmp_path / "runs"
    folder.mkdir()
    for name in RUNS:
        shutil.copy(REPO / "scenarios" / f"{name}.yaml", folder)
    deadline = time.monotonic() + 120
    with distributed.Client(cluster.address, timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
        names = {a: w["name"] for a, w in client.scheduler_info()["workers"].items()}
        out = tmp_path / "results.jsonl"
        sweep = cluster.sweep(str(folder), "--out", str(out))
        try:
            victim = _wait(lambda: next((a for a, keys in client.processing().items()
                                         if keys and names.get(a) == "w1"), None), deadline, 0.05)
            time.sleep(0.5)  # well inside its run (each takes 1.5 s or more)
            in_hand = set(client.processing().get(victim, ()))
            cluster.workers["w1"].kill()
            stdout, stderr = sweep.communicate(timeout=max(1.0, deadline - time.monotonic()))
        finally:
            if sweep.poll() is None:
                sweep.kill()
    assert sweep.returncode == 0, stdout + stderr
    lines = _lines(out)
    keys = [line["key"] for line in lines]
    assert sorted(keys) == sorted(f"runs/{n}.yaml" for n in RUNS), keys  # every run, once each
    assert all(line["ending"] == "success" for line in lines), lines
    assert in_hand, "w1 held no run when it was killed"
    redone = [line for line in lines if any(str(k).endswith(line["key"]) for k in in_hand)]
    assert redone and all(line["worker"] != victim for line in redone), (victim, redone)


def test_a_run_past_its_bound_on_the_cluster_is_cancelled_and_reported_as_timeout(cluster, tmp_path):
    folder = tmp_path / "runs"
    folder.mkdir()
    (folder / "a_long.yaml").write_text(LONG_RUN)
    shutil.copy(REPO / "scenarios" / "open_door.yaml", folder / "b_quick.yaml")
    out = tmp_path / "results.jsonl"
    sweep = cluster.sweep(str(folder), "--out", str(out), "--timeout", "1")
    try:
        stdout, stderr = sweep.communicate(timeout=120)
    finally:
        if sweep.poll() is None:
            sweep.kill()
    assert sweep.returncode == 1, stdout + stderr  # a timeout is a sweep fault
    by_key = {line["key"]: line for line in _lines(out)}
    assert sorted(by_key) == ["runs/a_long.yaml", "runs/b_quick.yaml"]  # the worker went on to the next
    long_run = by_key["runs/a_long.yaml"]
    assert (long_run["ending"], long_run["timed_out"], long_run["outcome"]) == ("timeout", True, "aborted")
    assert "not over after 1 s" in long_run["reason"] and long_run["worker"].startswith("tcp://")
    assert long_run["timings"]["wall_s"] < 30  # cancelled on its worker, not left to finish
    assert "timeout" in stdout  # the summary table has the column
