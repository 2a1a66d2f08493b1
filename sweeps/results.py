"""A sweep's results: one `Result` per run, one JSON line each in the results file, a summary table.

The results file is append-only and flushed line by line, so a sweep stopped at any point
keeps every run that finished; `ResultsFile(path, resume=True)` reads it back (a torn last
line is dropped; a key written twice counts once, the last line winning) and the runner skips
the keys it holds. Lines of runs the sweep itself could not finish (`ending == "lost"`) are
not kept on resume: those runs are done again.
"""
from __future__ import annotations

import json
import os
import re
import stat
import statistics
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from engine import events as ev
from engine.errors import IdroError, StorageError
from engine.files import kind_of, storage_error

LOST = "lost"  # the sweep could not finish the run (its worker kept dying, or the job raised)
TIMEOUT = "timeout"


@dataclass
class Ran:
    """What a job's `run` hands back: how the run ended, in its campaign's words."""
    ending: str  # the campaign's classification (success, refused, hang, unsafe, ...)
    outcome: str = ""  # the last Done event's outcome
    reason: str = ""
    timed_out: bool = False  # past its time bound: cancelled through session.cancel()
    stuck: bool = False  # still running after the cancel: the worker's robot must be replaced
    detail: dict[str, Any] = field(default_factory=dict)  # the campaign's own record, as JSON


def ending_of(ran: Ran) -> str:
    """A run's ending in the results file: a campaign's `hang` for a run that stopped at the
    cancel past its bound is a `timeout`; `hang` stays for one still running after the cancel."""
    return TIMEOUT if ran.ending == "hang" and ran.timed_out and not ran.stuck else ran.ending


@dataclass
class Result:
    """One run, as one JSON line of the results file."""
    key: str  # unique within the sweep; --resume matches on it
    sweep: str  # "scenarios", "generality", "faults", "faults-probe"
    scenario: str  # the run's name (a scenario file's, or the drawn run's)
    group: str  # the summary table's row (category, task, scenario file)
    seed: int
    index: int
    ending: str
    outcome: str = ""
    reason: str = ""
    questions: list[str] = field(default_factory=list)  # the robot's questions, in order
    timed_out: bool = False
    timings: dict[str, float] = field(default_factory=dict)  # wall_s, cpu_s, sim_s, setup_s
    worker: str = ""  # the Dask worker's address ("local" in this process)
    pid: int = 0
    detail: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Result:
        known = {k: data[k] for k in cls.__dataclass_fields__ if k in data}
        return cls(**known)


class Tally:
    """An event subscriber that keeps what every Result reports: the questions, the sim time."""

    def __init__(self) -> None:
        self.questions: list[str] = []
        self.sim_s = 0.0

    def __call__(self, e: ev.Event) -> None:
        if isinstance(e, ev.Question):
            self.questions.append(e.text)
        elif isinstance(e, ev.ActionEvent) and e.status != "started":
            self.sim_s += e.sim_time


class ResultsFile:
    """The JSON-lines file a sweep writes as runs end (None: results kept in memory only).

    Only a regular file (or a missing one) is used: a FIFO, a device or a directory named by
    `--out` is refused at once, never opened (a FIFO would block the sweep). A write the disk
    refuses is one StorageError line naming the file."""

    def __init__(self, path: Path | str | None, *, resume: bool = False) -> None:
        self.path = Path(path) if path is not None else None
        self.done: dict[str, Result] = {}
        self.added: list[Result] = []  # the runs this sweep did (not those kept from before)
        if self.path is None:
            return
        check_results_path(self.path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            if resume and self.path.is_file():
                self.done = {k: r for k, r in read_results(self.path).items() if r.ending != LOST}
                _mend_torn_tail(self.path)
            elif not resume:
                self.path.write_text("", encoding="utf-8")
        except OSError as exc:
            raise storage_error(self.path, exc, "write the results file") from None

    def add(self, result: Result) -> None:
        self.done[result.key] = result
        self.added.append(result)
        if self.path is None:
            return
        line = json.dumps(result.to_json(), ensure_ascii=False, default=str) + "\n"
        try:
            with open(self.path, "a", encoding="utf-8", errors="backslashreplace") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())
        except OSError as exc:
            error = storage_error(self.path, exc, f"add the result of {result.key} to the results file")
            raise StorageError(f"{str(error).removeprefix(f'{self.path}: ')}; the runs before it are "
                               "kept: run the same command with --resume", where=str(self.path)) from None


def check_results_path(path: Path | str) -> None:
    """A results file must be a regular file or not exist yet; IdroError otherwise."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise storage_error(path, exc, "use the results file") from None
    if not stat.S_ISREG(st.st_mode):
        raise IdroError(f"the results file is {kind_of(st.st_mode)}, not a regular file; give a "
                        "file name to --out", where=str(path))


def _mend_torn_tail(path: Path) -> None:
    """A last line cut short (the sweep killed mid-write, a full disk) is dropped from the file,
    so the next result starts a line of its own instead of being glued onto the fragment; a
    last line that is whole but for its newline gets one."""
    with open(path, "rb+") as f:
        data = f.read()
        if not data or data.endswith(b"\n"):
            return
        last = data[data.rfind(b"\n") + 1:]
        if _parse_line(last) is not None:
            f.write(b"\n")
        else:
            f.truncate(len(data) - len(last))
        f.flush()
        os.fsync(f.fileno())


def _parse_line(raw: bytes) -> Result | None:
    try:
        data = json.loads(raw.decode("utf-8"))
        return Result.from_json(data) if isinstance(data, dict) else None
    except (ValueError, TypeError):  # torn, not UTF-8, or another program's line
        return None


def read_results(path: Path | str) -> dict[str, Result]:
    """The results in a file, by key; a torn, foreign or non-UTF-8 line is skipped."""
    out: dict[str, Result] = {}
    for raw in Path(path).read_bytes().splitlines():
        result = _parse_line(raw)
        if result is not None:
            out[result.key] = result
    return out


# ---- the summary table ---------------------------------------------------------------------


def blank_particulars(text: str) -> str:
    """A reason with its particulars (quoted text, numbers) blanked, so like groups with like."""
    text = re.sub(r"'[^']*'|\"[^\"]*\"", "'…'", text)
    return re.sub(r"\d+(\.\d+)?", "N", text)


def _median(values: Sequence[float]) -> float:
    return float(statistics.median(values)) if values else 0.0


def summary_table(results: Iterable[Result], order: Sequence[str] = ()) -> str:
    """Endings by group, then a total row; columns in `order` first, then as they appear."""
    results = list(results)
    endings = [e for e in order if any(r.ending == e for r in results)]
    endings += [e for e in dict.fromkeys(r.ending for r in results) if e not in endings]
    groups: dict[str, list[Result]] = {}
    for r in results:
        groups.setdefault(r.group, []).append(r)
    cols = ["runs", *endings, "q mean", "wall median"]
    width = max([len("group"), len("total")] + [len(g) for g in groups]) + 1

    def row(name: str, rs: Sequence[Result]) -> str:
        c = Counter(r.ending for r in rs)
        asked = [len(r.questions) for r in rs]
        cells = [f"{len(rs):>4}"] + [f"{c[e]:>{len(e)}}" for e in endings]
        cells += [f"{sum(asked) / max(1, len(asked)):>6.2f}",
                  f"{_median([r.timings.get('wall_s', 0.0) for r in rs]):>10.1f}s"]
        return f"| {name:<{width}}| " + " | ".join(cells) + " |"

    head = f"| {'group':<{width}}| " + " | ".join(cols) + " |"
    sep = "|" + "|".join("-" * n for n in [width + 1] + [len(c) + 2 for c in cols]) + "|"
    lines = [head, sep] + [row(g, groups[g]) for g in sorted(groups)] + [row("total", results)]
    return "\n".join(lines)


def workers_line(results: Iterable[Result], wall_s: float) -> str:
    """How many runs each worker did, and the pace (give the runs done in `wall_s`)."""
    results = list(results)
    by = Counter(r.worker for r in results)
    pace = 60.0 * len(results) / wall_s if wall_s > 0 else 0.0
    workers = ", ".join(f"{w} {n}" for w, n in sorted(by.items()))
    return f"{len(results)} runs in {wall_s:.1f} s ({pace:.1f} runs/min); by worker: {workers or '-'}"
