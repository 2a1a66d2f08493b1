"""Where a sweep's runs go: Dask distributed (a local cluster, or `scheduler=` an existing one),
or this process, one after another (`workers=0`). The same `WorkerState.run` does every run.

A job is a small picklable value (`Job`): its key, seed and bound, and `run(robot, cases_dir,
tally)`. A worker process keeps one `WorkerState`: a scratch directory, the seed case base, and
one SimRobot reused across its runs (replaced when a run left it stuck). Each run gets a fresh
copy of the case base unless the job says `fresh_cases=False` (the worker's one shared copy),
and Python's and numpy's random generators seeded from the run's seed and key, so a run's
result does not depend on where, or after what, it ran.

Dask is imported only when a sweep goes to it (`idro[sweep]`); see `cluster.py`.
"""
from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any, Protocol

from engine.errors import IdroError

from .results import Result, ResultsFile
from .worker import Job, WorkerState


class DrawnRun:
    """What a job that is one drawn run (`spec.index`) of a seeded sweep derives: its key and index."""

    sweep: str
    seed: int
    spec: Any

    @property
    def key(self) -> str:
        return f"{self.sweep}-{self.seed}/{self.spec.index:04d}"

    @property
    def index(self) -> int:
        return self.spec.index


class Progress(Protocol):
    def begin(self, label: str, total: int, done: int) -> None: ...

    def ran(self, job: Any, result: Result) -> None: ...


class _Quiet:
    def begin(self, label: str, total: int, done: int) -> None:
        pass

    def ran(self, job: Any, result: Result) -> None:
        pass


class EachRecord:
    """A Progress that hands each finished run's campaign record (`record_of(job, result)`) to
    a campaign's callback; jobs that are not a `kind` (a probe run) are passed over."""

    def __init__(self, progress: Callable[[Any], None] | None, record_of: Callable[[Any, Result], Any],
                 kind: type = object) -> None:
        self.progress, self.record_of, self.kind = progress, record_of, kind

    def begin(self, label: str, total: int, done: int) -> None:
        pass

    def ran(self, job: Any, result: Result) -> None:
        if self.progress is not None and isinstance(job, self.kind):
            self.progress(self.record_of(job, result))


def local_workers() -> int:
    """The machine's size: one worker process per CPU this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def pack_cases(directory: Path | str | None) -> dict[str, bytes] | None:
    """A case base directory's files (cases, features.yaml, preferences.yaml), to ship to workers."""
    if directory is None:
        return None
    directory = Path(directory)
    if not directory.is_dir():
        raise IdroError(f"no case base directory {str(directory)!r}; give an existing directory to --cases")
    return {p.name: p.read_bytes() for p in sorted(directory.iterdir())
            if p.is_file() and not p.name.startswith(".")}


# ---- the runner ----------------------------------------------------------------------------


class Runner:
    """Runs jobs and records their results: `with Runner(...) as r: r.run(jobs, results)`.

    `scheduler`: an existing Dask scheduler's address; else `workers` local worker processes
    (default: the CPU count; 0 = in this process, one after another). `cases`: the case base
    each run gets a copy of (default: the shipped cases).
    """

    def __init__(self, *, scheduler: str | None = None, workers: int | None = None,
                 cases: Path | str | None = None, scratch: Path | str | None = None) -> None:
        self.scheduler = scheduler
        self.workers = local_workers() if workers is None else max(0, workers)
        self.cases = pack_cases(cases)
        self.scratch = scratch
        self._state: WorkerState | None = None
        self._pool: Any = None

    def __enter__(self) -> Runner:
        if self.scheduler is None and self.workers == 0:
            self._state = WorkerState(self.scratch, self.cases)
        else:
            try:
                from .cluster import DaskPool
            except ImportError as exc:
                raise IdroError(f"sweeps on Dask need the sweep extra ({exc.name} is missing): "
                                "pip install 'idro[sweep]'") from exc
            self._pool = DaskPool(self.scheduler, self.workers, self.cases)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._state is not None:
            self._state.close()
        if self._pool is not None:
            self._pool.close()

    @property
    def where(self) -> str:
        """Where the runs go, for a report line."""
        if self._pool is not None:
            return self._pool.where
        return "this process, one after another"

    @property
    def n_workers(self) -> int:
        return self._pool.n_workers if self._pool is not None else 1

    def run(self, jobs: Sequence[Job], results: ResultsFile, progress: Progress | None = None,
            label: str = "runs") -> list[Result]:
        """Every job's result, in the jobs' order: those `results` already holds are not run
        again; the others are added to it as they end (in the order they end)."""
        keys = [j.key for j in jobs]
        if len(set(keys)) != len(keys):
            raise ValueError("a sweep's job keys must be unique")
        progress = progress or _Quiet()
        todo = [j for j in jobs if j.key not in results.done]
        by_key = {j.key: j for j in todo}
        progress.begin(label, len(jobs), len(jobs) - len(todo))
        with contextlib.closing(self._results(todo)) as ending:  # an interrupt cancels the rest now
            for result in ending:
                results.add(result)
                progress.ran(by_key[result.key], result)
        return [results.done[k] for k in keys if k in results.done]

    def _results(self, todo: Sequence[Job]) -> Iterator[Result]:
        if self._state is not None:
            for job in todo:
                yield self._state.run(job)
        elif todo:
            yield from self._pool.results(todo)
