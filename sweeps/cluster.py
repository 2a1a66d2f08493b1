"""The Dask side of a sweep: a local cluster or an existing scheduler, and a worker plugin that
keeps one `WorkerState` (scratch, seed case base, SimRobot) per worker process.

What Dask does for us: placing runs on free workers, rescheduling the runs of a worker that
died (a killed worker's run starts again elsewhere; after `allowed-failures` deaths the run
is reported `lost`), `retries=` for a run whose robot could not be built, and collecting
results as they end. Each run is one task with its own key, so a result arrives at most once.
"""
from __future__ import annotations

import logging
import os
import signal
import threading
import uuid
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import dask
from distributed import Client, LocalCluster, as_completed, get_worker
from distributed.diagnostics.plugin import WorkerPlugin

from engine.errors import IdroError

from .results import LOST, Result
from .worker import Job, WorkerState

PLUGIN = "idro-sweep"  # + the sweep's token: two sweeps on one cluster keep their own state
RETRIES = 2  # a run whose task raised (not its engine: the worker's own setup) runs again elsewhere
CONNECT_S = 30.0  # how long to wait for an existing scheduler and its first worker
# A local cluster shares the sweep's CPUs, so its housekeeping is kept light: each run is one
# long task, placed by the scheduler's queue, so neither the per-worker statistical profiler
# (a sample every 10 ms) nor work stealing pays its way, and the monitors need not poll 10x a second,
# nor every process's event loop tick 50x a second to time itself (idle, two workers' cluster:
# 0.07 CPUs at Dask's 20 ms, 0.015 at 1 s).
# A saturation of 1 sends a worker its next run only when it is free: with Dask's default (1.1, so
# two runs per single-threaded worker) a run could wait behind a long one while another worker
# sat idle at the end of the sweep, and nothing (no stealing) would move it.
LOCAL_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.scheduler.work-stealing": False,
    "distributed.scheduler.worker-saturation": 1.0,
    "distributed.admin.system-monitor.interval": "2s",
    "distributed.admin.tick.interval": "1s",
    "distributed.worker.memory.monitor-interval": "1s",
}
# One simulation per worker process and one process per CPU: a native thread pool in a worker
# would only fight the other workers for the same CPUs. Dask's nanny already pins OpenBLAS, OpenMP
# and MKL to one thread; Mesa's llvmpipe (the OSMesa snapshots) starts one rasteriser thread per
# CPU in every process unless told otherwise.
WORKER_ENV = {"LP_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
              "MKL_NUM_THREADS": "1"}


class SweepPlugin(WorkerPlugin):
    """Sent to every worker of the cluster (also those that join later): builds its WorkerState."""

    def __init__(self, cases: Mapping[str, bytes] | None, local: bool) -> None:
        self.cases = cases
        self.local = local
        self.state: WorkerState | None = None

    def setup(self, worker: Any) -> None:
        if self.local and threading.current_thread() is threading.main_thread():
            # A local cluster's workers share the terminal's process group: Ctrl+C is the
            # client's to handle (it cancels the sweep and closes the cluster).
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        self.state = WorkerState(Path(worker.local_directory), self.cases, address=worker.address)

    def teardown(self, worker: Any) -> None:
        if self.state is not None:
            self.state.close()
            self.state = None


def execute(job: Job, plugin_name: str) -> Result:
    """The task every run is: the worker's WorkerState (of this sweep's plugin) runs the job."""
    plugin = get_worker().plugins[plugin_name]
    assert isinstance(plugin, SweepPlugin) and plugin.state is not None
    return plugin.state.run(job)


class DaskPool:
    def __init__(self, scheduler: str | None, workers: int, cases: Mapping[str, bytes] | None) -> None:
        self.cluster: LocalCluster | None = None
        if scheduler is None:
            with dask.config.set(LOCAL_CONFIG):  # read as the scheduler and the workers start
                env = {**WORKER_ENV, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "osmesa")}
                self.cluster = LocalCluster(n_workers=max(1, workers), threads_per_worker=1, processes=True,
                                            dashboard_address=":0", silence_logs=logging.ERROR, env=env)
            self.client = Client(self.cluster)
        else:
            logging.getLogger("distributed").setLevel(logging.ERROR)
            try:
                self.client = Client(scheduler, timeout=CONNECT_S)
            except (OSError, TimeoutError) as exc:
                raise IdroError(f"no Dask scheduler answers at {scheduler!r} ({exc}); start one with "
                                "`dask scheduler` and give its address (tcp://HOST:8786)") from exc
            try:
                self.client.wait_for_workers(1, timeout=CONNECT_S)
            except TimeoutError as exc:
                self.client.close()
                raise IdroError(f"the Dask scheduler at {scheduler} has no workers; start some with "
                                f"`dask worker {scheduler} --nthreads 1`") from exc
        self.token = uuid.uuid4().hex[:8]  # two sweeps on one scheduler never share a task key
        self.plugin = f"{PLUGIN}-{self.token}"
        self.client.register_plugin(SweepPlugin(cases, local=scheduler is None), name=self.plugin)

    @property
    def n_workers(self) -> int:
        return len(self.client.scheduler_info().get("workers", {})) or 1

    @property
    def where(self) -> str:
        if self.cluster is not None:
            return f"a local Dask cluster of {self.n_workers} worker processes"
        return f"the Dask scheduler at {self.client.scheduler.address} ({self.n_workers} workers)"

    def results(self, jobs: Sequence[Job]) -> Iterator[Result]:
        """The jobs' results as they end; on an interrupt the unfinished runs are cancelled."""
        # One key prefix (Dask's task group) for every run: a group larger than twice the
        # cluster's threads is queued on the scheduler and handed out as workers free up. Keys
        # named after the runs would each be a group of one, all sent to workers at once, split
        # evenly however long the runs turn out to be.
        futures = {self.client.submit(execute, job, self.plugin, key=f"{PLUGIN}-{self.token}-{job.key}",
                                      pure=False, retries=RETRIES): job for job in jobs}
        try:
            for future in as_completed(list(futures)):
                job = futures.pop(future)
                try:
                    result = future.result()
                except Exception as exc:  # KilledWorker after allowed-failures, or the task kept raising
                    result = Result(job.key, job.sweep, job.scenario, job.group, job.seed, job.index, LOST,
                                    reason=f"{type(exc).__name__}: {exc}")
                future.release()
                yield result
        finally:
            if futures:
                self.client.cancel(list(futures))

    def close(self) -> None:
        if self.cluster is None:  # the workers stay; their SimRobots and scratch go
            try:
                self.client.unregister_worker_plugin(self.plugin)
            except Exception:  # a scheduler gone already: nothing left to tidy
                pass
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

