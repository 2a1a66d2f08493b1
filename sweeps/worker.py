"""One sweep worker's side: a `Job` (a small picklable value) and the `WorkerState` that runs
jobs in a worker process (or in this one). `runner.py` (the local road) and `cluster.py` (Dask)
both import it; neither imports the other's module at import time."""
from __future__ import annotations

import os
import random
import shutil
import tempfile
import time
import traceback
import zlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol

from .results import Ran, Result, Tally, ending_of


class Job(Protocol):
    key: str
    sweep: str
    scenario: str
    group: str
    seed: int
    index: int
    timeout_s: float
    fresh_cases: bool

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran: ...


class WorkerState:
    """A worker's scratch directory, seed case base and SimRobot (built at its first run)."""

    def __init__(self, root: Path | str | None, cases: Mapping[str, bytes] | None = None,
                 address: str = "local") -> None:
        os.environ.setdefault("MUJOCO_GL", "osmesa")
        self.root = Path(tempfile.mkdtemp(prefix="idro-sweep-", dir=root))
        self.address = address
        self.seed_dir: Path | None = None  # None: a run's case base is seeded from the shipped cases
        if cases is not None:
            self.seed_dir = self.root / "seed-cases"
            self.seed_dir.mkdir()
            for name, data in cases.items():
                (self.seed_dir / name).write_bytes(data)
        self.shared_dir = self.root / "cases-shared"
        self.robot: Any = None
        self.count = 0

    def _cases_for(self, job: Job, workdir: Path) -> Path:
        if not job.fresh_cases:
            target = self.shared_dir
            if self.seed_dir is not None and not target.exists():
                shutil.copytree(self.seed_dir, target)
            return target
        target = workdir / "cases"
        if self.seed_dir is not None:
            shutil.copytree(self.seed_dir, target)
        return target

    def run(self, job: Job) -> Result:
        """One run; raises only when the robot cannot be built (Dask then retries elsewhere)."""
        random.seed(f"{job.seed}:{job.key}")
        import numpy as np

        np.random.seed(zlib.crc32(f"{job.seed}:{job.key}".encode()))
        setup_s = 0.0
        if self.robot is None:
            t = time.perf_counter()
            self.robot = _new_robot()
            setup_s = time.perf_counter() - t
        self.count += 1
        workdir = self.root / f"run-{self.count:05d}"
        workdir.mkdir()
        tally = Tally()
        t0, cpu0 = time.perf_counter(), time.process_time()
        try:
            ran = job.run(self.robot, self._cases_for(job, workdir), tally)
        except Exception:  # a campaign's own bug: reported as the run's result, not retried
            tb = traceback.format_exc()
            ran = Ran("exception", reason=tb.strip().splitlines()[-1], detail={"error": tb})
        finally:
            wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
            shutil.rmtree(workdir, ignore_errors=True)
        if ran.stuck:  # its sim thread is busy for good: leave it behind
            self.robot = _new_robot()
        return Result(job.key, job.sweep, job.scenario, job.group, job.seed, job.index, ending_of(ran),
                      ran.outcome, ran.reason, tally.questions, ran.timed_out,
                      {"wall_s": round(wall, 3), "cpu_s": round(cpu, 3), "sim_s": round(tally.sim_s, 3),
                       "setup_s": round(setup_s, 3)},
                      self.address, os.getpid(), ran.detail)

    def close(self) -> None:
        if self.robot is not None:
            self.robot.close()
            self.robot = None
        shutil.rmtree(self.root, ignore_errors=True)


def _new_robot() -> Any:
    from sim.simrobot import SimRobot

    return SimRobot(world=None)  # each run's Session loads its own world


