"""`idro sweep --scheduler` on a real Dask cluster on localhost (`dask scheduler`, two
`dask worker` processes): one worker is killed mid-run, and every run's result still arrives,
exactly once, from the worker that is left."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.sim
distributed = pytest.importorskip("distributed")

REPO = Path(__file__).resolve().parent.parent
DASK = Path(sys.executable).with_name("dask")
RUNS = ("fig7_bring_coke", "learned_preference", "teach_water_plant", "fault_slip")  # 1.5-4 s each


def _wait(what, until: float, step: float = 0.1):
    while time.monotonic() < until:
        got = what()
        if got:
            return got
        time.sleep(step)
    raise AssertionError(f"timed out waiting for {what}")


def _keys(path: Path) -> list[str]:
    if not path.is_file():
        return []
    return [json.loads(line)["key"] for line in path.read_text().splitlines()]


def test_a_worker_killed_mid_run_loses_no_run_and_counts_none_twice(tmp_path):
    folder = tmp_path / "runs"
    folder.mkdir()
    for name in RUNS:
        shutil.copy(REPO / "scenarios" / f"{name}.yaml", folder)
    env = {**os.environ, "MUJOCO_GL": "osmesa", "PYTHONPATH": str(REPO)}
    started: list[subprocess.Popen] = []

    def start(*args: str, log: str) -> subprocess.Popen:
        p = subprocess.Popen([str(DASK), *args], cwd=tmp_path, env=env, stdout=subprocess.DEVNULL,
                             stderr=open(tmp_path / log, "w"))
        started.append(p)
        return p

    deadline = time.monotonic() + 120
    sched_file = tmp_path / "scheduler.json"
    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(sched_file), log="scheduler.log")
        address = _wait(lambda: sched_file.is_file() and json.loads(sched_file.read_text() or "{}")
                        .get("address"), deadline)
        workers = {name: start("worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                               "--name", name, "--local-directory", str(tmp_path / name), log=f"{name}.log")
                   for name in ("w1", "w2")}
        with distributed.Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
            names = {a: w["name"] for a, w in client.scheduler_info()["workers"].items()}
            out = tmp_path / "results.jsonl"
            sweep = subprocess.Popen([sys.executable, "-m", "idro_tui.cli", "sweep", str(folder),
                                      "--scheduler", address, "--out", str(out)], cwd=tmp_path, env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            started.append(sweep)
            victim = _wait(lambda: next((a for a, keys in client.processing().items()
                                         if keys and names.get(a) == "w1"), None), deadline, 0.05)
            time.sleep(0.5)  # well inside its run (each takes 1.5 s or more)
            in_hand = set(client.processing().get(victim, ()))
            workers["w1"].kill()
            stdout, stderr = sweep.communicate(timeout=max(1.0, deadline - time.monotonic()))
        assert sweep.returncode == 0, stdout + stderr
        keys = _keys(out)
        assert sorted(keys) == sorted(f"runs/{n}.yaml" for n in RUNS), keys  # every run, once each
        lines = [json.loads(line) for line in out.read_text().splitlines()]
        assert all(line["ending"] == "success" for line in lines), lines
        assert in_hand, "w1 held no run when it was killed"
        redone = [line for line in lines if any(line["key"] in k for k in in_hand)]
        assert redone and all(line["worker"] != victim for line in redone), (victim, redone)
    finally:
        for p in reversed(started):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(15)
                except subprocess.TimeoutExpired:
                    p.kill()
