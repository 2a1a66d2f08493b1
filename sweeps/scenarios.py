"""A sweep over scenario files: each file is one run, as `idro run FILE` plays it.

The job carries the file's text, not its path, so workers on other machines need no shared
file system. The files are validated before anything is sent (a bad file is bad input, one
line). A run is bounded in wall time as a whole; an ending is the last command's outcome
(`success` only when every command succeeded), `timeout` when the bound cut it short, or
`exception`. A scenario's `expect:` is checked and reported in the run's detail.
"""
from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from engine import events as ev
from engine.errors import IdroError
from engine.scenario import ScriptedInteraction, load_scenario, parse_scenario
from engine.session import Session
from engine.understand.query import Context

from .pool import GRACE_S, run_bounded
from .results import TIMEOUT, Ran, Tally

SWEEP = "scenarios"
ENDINGS = ("success", "refused", "failed", "aborted", TIMEOUT, "exception")


@dataclass(frozen=True)
class ScenarioJob:
    key: str  # the file's path under the swept folder
    scenario: str  # the scenario's name
    text: str  # the file's YAML
    seed: int
    index: int
    timeout_s: float
    fresh_cases: bool = True
    sweep: str = SWEEP
    source: str = ""  # the file's real path: a `world:` file is found relative to it

    @property
    def group(self) -> str:
        return self.scenario

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        scenario = parse_scenario(yaml.safe_load(self.text), self.source or self.key)
        interaction = ScriptedInteraction(scenario.turns)
        ctx = scenario.context
        session = Session(robot, cases_dir=cases_dir, interaction=interaction,
                          context=Context(user=scenario.user, location=ctx.location, time=ctx.time,
                                          noise=ctx.noise),
                          world=scenario.world, faults=scenario.faults)
        events: list[ev.Event] = []
        session.subscribe(tally)
        session.subscribe(events.append)
        deadline = time.monotonic() + self.timeout_s
        done: ev.Done | None = None
        outcomes: list[str] = []
        note = ""
        while (text := interaction.next_command()) is not None:
            run = run_bounded(session, text, max(0.0, deadline - time.monotonic()),
                              name=f"sweep-{self.key}")
            if run.stuck:
                return Ran(TIMEOUT, reason=f"still running {GRACE_S:.0f} s after session.cancel(); "
                           "the robot is stuck", timed_out=True, stuck=True)
            if run.error or run.done is None:
                return Ran("exception", reason=(run.error.strip().splitlines() or ["?"])[-1],
                           detail={"error": run.error})
            done = run.done
            outcomes.append(done.outcome)
            if run.hung:
                return Ran(TIMEOUT, done.outcome, f"not over after {self.timeout_s:g} s wall; cancelled "
                           f"({done.outcome}: {done.reason})", timed_out=True)
            if interaction.unanswered is not None:
                note = (f"the robot asked {interaction.unanswered.text!r} and the scenario has no "
                        "answer for it")
                break
        if done is None:
            return Ran("failed", reason="the scenario says nothing")
        ending = "success" if all(o == "success" for o in outcomes) and not note else done.outcome
        reason = "; ".join(r for r in (done.reason.strip(), note) if r)
        detail: dict[str, Any] = {"outcomes": outcomes}
        if scenario.expect:
            misses = expectation_misses(scenario.expect, done, events)
            detail["expect"] = {"met": not misses, "misses": misses}
        return Ran(ending, done.outcome, reason, detail=detail)


def expectation_misses(expect: Any, done: ev.Done, events: Sequence[ev.Event]) -> list[str]:
    """How a run differs from its scenario's `expect:` (outcome, asks, retained)."""
    misses = []
    if "outcome" in expect and done.outcome != expect["outcome"]:
        misses.append(f"outcome {done.outcome}, expected {expect['outcome']}")
    asked = sum(isinstance(e, ev.Question) for e in events)
    if "asks" in expect and asked != int(expect["asks"]):
        misses.append(f"asked {asked} questions, expected {expect['asks']}")
    retained = any(isinstance(e, ev.Retained) and e.novel and e.path for e in events)
    if "retained" in expect and retained != bool(expect["retained"]):
        misses.append(f"retained {retained}, expected {expect['retained']}")
    return misses


def scenario_files(paths: Sequence[Path | str]) -> list[tuple[str, Path]]:
    """(key, file) for each scenario file named or found in a named folder (sorted, recursive)."""
    out: list[tuple[str, Path]] = []
    for given in paths:
        path = Path(given)
        if path.is_dir():
            files = sorted(p for p in path.rglob("*") if p.suffix in (".yaml", ".yml") and p.is_file())
            if not files:
                raise IdroError(f"no scenario files (*.yaml) in {str(path)!r}")
            out += [(f"{path.name}/{p.relative_to(path).as_posix()}", p) for p in files]
        elif path.is_file():
            out.append((path.name, path))
        else:
            raise IdroError(f"no scenario file or folder {str(path)!r}")
    keys = [k for k, _ in out]
    if len(set(keys)) != len(keys):
        raise IdroError("two scenario files have the same name; give each folder once")
    return out


def jobs(paths: Sequence[Path | str], *, seed: int = 0, timeout_s: float = 120.0,
         fresh_cases: bool = True) -> list[ScenarioJob]:
    """One job per scenario file; every file is validated here (IdroError on the first bad one)."""
    from engine.reuse.users import UserStore
    from sim.worldcheck import load_checked  # a bad world is refused here, not in a worker

    users = UserStore()
    out = []
    for i, (key, path) in enumerate(scenario_files(paths)):
        scenario = load_scenario(path)
        try:
            users.get(scenario.user)
        except IdroError as exc:
            raise IdroError(f"{path}: {exc}") from exc
        load_checked(scenario.world, str(path))
        out.append(ScenarioJob(key, scenario.name or path.stem, path.read_text(encoding="utf-8"),
                               seed, i, timeout_s, fresh_cases, source=str(path)))
    return out
