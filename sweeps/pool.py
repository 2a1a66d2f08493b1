"""What the campaigns share besides the sweep runner (runner.py, which places the runs).

- `run_bounded`: one `session.command` under a wall-time bound; a run not over in time is
  cancelled through `session.cancel()` and given a grace period to wind down.
- `replace_section`: a campaign's own section of docs/benchmarks.md, other sections kept.
- `Cli`, `run_campaign`, `exit_status`: the skeleton of a bench/ command line (the common
  options, progress lines as runs end, the wall time, the exit status).

Worker processes, their SimRobots and the retries are Dask's and runner.py's now; the name
stays for the code that imports it. Importing this module loads no MuJoCo.
"""
from __future__ import annotations

import argparse
import os
import threading
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from engine import events as ev

GRACE_S = 20.0  # after a cancel, how long a run may take to wind down before the robot is stuck
NOTES = "<!-- notes: kept by --write-docs -->"

R = TypeVar("R")


# ---- one bounded run -------------------------------------------------------------------------


@dataclass
class Bounded:
    """How a bounded `session.command` went."""
    done: ev.Done | None = None  # the Done event, when the command returned
    error: str = ""  # the traceback, when it raised
    hung: bool = False  # not over within the bound: session.cancel() was needed
    stuck: bool = False  # still running GRACE_S after the cancel


def run_bounded(session: Any, text: str, timeout_s: float, *, name: str,
                grace_s: float = GRACE_S) -> Bounded:
    """`session.command(text)` on a daemon thread; cancelled after `timeout_s` wall seconds."""
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["done"] = session.command(text)
        except BaseException:
            box["error"] = traceback.format_exc()

    worker = threading.Thread(target=work, name=name, daemon=True)
    worker.start()
    worker.join(timeout_s)
    hung = worker.is_alive()
    if hung:
        session.cancel()
        worker.join(grace_s)
    return Bounded(box.get("done"), box.get("error", ""), hung, worker.is_alive())


# ---- the docs section --------------------------------------------------------------------------


def loadavg() -> float:
    return os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")


def replace_section(path: Path, section: str, body: list[str]) -> None:
    """Replace (or append) `section` of `path` with `body`; hand-written notes below the
    NOTES marker in the old section survive, and the other sections are left as they are."""
    path = Path(path)
    text = path.read_text(encoding="utf-8") if path.is_file() else "# Benchmarks\n"
    start = text.find(section)
    if start < 0:
        text = text.rstrip("\n") + "\n\n" + "\n".join(body) + "\n"
    else:
        end = text.find("\n## ", start + len(section))
        old = text[start:end if end >= 0 else len(text)]
        notes = old.find(NOTES)
        if notes >= 0:
            body = [*body, "", old[notes:].rstrip("\n")]
        rest = text[end + 1:] if end >= 0 else ""
        text = text[:start] + "\n".join(body) + "\n" + ("\n" + rest if rest else "")
    path.write_text(text, encoding="utf-8")


# ---- a bench/ command line -------------------------------------------------------------------


@dataclass(frozen=True)
class Cli:
    """The options every campaign's command line has, and the command a docs section cites."""
    script: str  # "bench/faults.py"
    section: str  # "## Fault campaign"
    runs: int
    seed: int
    timeout_s: float

    def parser(self, doc: str) -> argparse.ArgumentParser:
        p = argparse.ArgumentParser(description=doc.splitlines()[0])
        p.add_argument("--runs", type=int, default=self.runs)
        p.add_argument("--seed", type=int, default=self.seed)
        p.add_argument("--timeout", type=float, default=self.timeout_s,
                       help="wall seconds per run before a cancel")
        p.add_argument("--workers", type=int, default=None, metavar="N",
                       help="local Dask worker processes, one SimRobot each (default: the CPU count; "
                            "0 = in this process, one run after another)")
        p.add_argument("--scheduler", metavar="ADDRESS",
                       help="run on an existing Dask cluster (tcp://HOST:8786) instead of local workers")
        p.add_argument("--verbose", action="store_true", help="one line per run as it ends")
        p.add_argument("--write-docs", action="store_true",
                       help=f"replace the '{self.section}' section of docs/benchmarks.md with this summary")
        return p

    def command(self, args: argparse.Namespace, extra: str = "") -> str:
        """`python SCRIPT --runs N --seed S` plus what differs from the defaults."""
        return f"python {self.script} --runs {args.runs} --seed {args.seed}" + (
            f" --timeout {args.timeout:g}" if args.timeout != self.timeout_s else "") + extra


def run_campaign(campaign: Callable[[Callable[[R], None]], Sequence[R]], verbose: bool,
                 line: Callable[[R], str]) -> tuple[list[R], float]:
    """Run `campaign(progress)`; with `verbose`, `line(record)` is printed as each run ends.
    Returns the records and the wall seconds."""
    t0 = time.perf_counter()

    def progress(r: R) -> None:
        if verbose:
            print(line(r), flush=True)

    records = list(campaign(progress))
    return records, time.perf_counter() - t0


def exit_status(records: Sequence[Any], runs: int, met: bool) -> int:
    """0 when every drawn run ran and the campaign's target is met, else 1."""
    return 0 if len(records) == runs and met else 1
