"""`idro run SCENARIO.yaml`: the scripted headless mode, driving the same Session as the app."""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

from engine import events as ev
from engine.errors import IdroError
from engine.paths import is_world_path, scenarios_dir
from engine.understand.query import Context
from idro_tui import wording
from idro_tui.cmd_cases import skipped_note
from idro_tui.terminal import console, markup, plain, reader_left


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "run", help="run a scenario headless (see scenarios/)",
        description="Run a scripted scenario headless: the same session as the app, with live "
                    "progress on a terminal, plain lines when piped, or JSON lines with --json. "
                    "Exit 0 when every command succeeded, 1 when a task failed, was refused or "
                    "aborted (e.g. a question with no scripted answer), 2 for bad input or a write the "
                    "disk refused (the run goes on; its events say what was not stored).")
    p.add_argument("scenario",
                   help="a scenario YAML file, or the name of a shipped one (e.g. fig7_bring_coke)")
    p.add_argument("--json", action="store_true", help="print one JSON object per event, one per line")
    p.add_argument("--cases", dest="run_cases", metavar="DIR", help="the case base to use (default: yours)")
    p.add_argument("--snapshots", metavar="DIR", help="write a PNG snapshot after each sub-task into DIR")
    p.add_argument("--world", dest="run_world", metavar="WORLD",
                   help="run in this house instead of the scenario's: a shipped name or a world "
                        "file's path (docs/houses.md)")
    p.add_argument("--camera", choices=("overview", "robot"), default="overview",
                   help="the snapshots' camera: the house from above, or the robot's head camera")
    p.set_defaults(func=run)


def resolve_scenario(name: str) -> Path:
    path = Path(name)
    if path.is_file() or (os.path.lexists(path) and not path.is_dir()):
        return path  # a FIFO, a device, a dangling link: load_scenario says what it is
    shipped = scenarios_dir() / (name if name.endswith(".yaml") else f"{name}.yaml")
    if shipped.is_file():
        return shipped
    known = ", ".join(sorted(p.stem for p in scenarios_dir().glob("*.yaml")))
    raise IdroError(f"no scenario file {name!r}; give a path or one of: {known}")


def world_option(args: argparse.Namespace) -> str:
    """`--world` (after `run`, or before it): a shipped name, or a path made absolute."""
    world = getattr(args, "run_world", None) or getattr(args, "world", None) or ""
    return str(Path(world).expanduser().resolve()) if world and is_world_path(world) else world


def run(args: argparse.Namespace) -> int:
    from engine.scenario import ScriptedInteraction, load_scenario
    from engine.session import Session

    scenario = load_scenario(resolve_scenario(args.scenario))
    cases = args.run_cases or args.cases
    from sim import SimRobot  # after the scenario validated: bad input fails fast
    from sim.worldcheck import load_checked

    world = world_option(args) or scenario.world
    house = load_checked(world, scenario.source)  # a wrong value: one line at its line, never MuJoCo's
    _check_location(scenario.context.location, [r.name for r in house.rooms], scenario.source)
    printer = JsonPrinter() if args.json else LinePrinter()

    interaction = ScriptedInteraction(scenario.turns)
    ctx = scenario.context
    with SimRobot(world=None) as robot:  # the session loads the scenario's world and faults
        session = Session(
            robot, cases_dir=Path(cases) if cases else None,
            context=Context(user=scenario.user, location=ctx.location, time=ctx.time, noise=ctx.noise),
            interaction=interaction, snapshots_dir=Path(args.snapshots) if args.snapshots else None,
            world=world, faults=scenario.faults,
        )
        session.camera = args.camera
        skipped = skipped_note(session.casebase)
        if skipped:
            printer.note(skipped)
        session.subscribe(printer)
        outcomes: list[str] = []
        broke: list[str] = []
        while (text := interaction.next_command()) is not None:
            done = session.command(text)
            outcomes.append(done.outcome)
            for problem in robot.world_problems[len(broke):]:  # --check-world
                broke.append(problem)
                printer.note(f"the world invariant broke {problem}")
            if interaction.unanswered is not None:
                printer.note(f"the robot asked {interaction.unanswered.text!r} and the scenario "
                             "has no answer for it")
                break
    printer.close()
    refused = [e for e in (getattr(session.casebase, "write_error", None),
                           getattr(session.users, "write_error", None)) if e is not None]
    if refused:  # the run went on; what the disk refused is said once, at the end, on one line
        also = "; the learned preferences were not saved either" if len(refused) > 1 else ""
        printer.note(f"{refused[0]}{also}")
        return 2
    return 0 if outcomes and all(o == "success" for o in outcomes) else 1


class JsonPrinter:
    """One JSON object per event. A reader that leaves (`| head -1`) ends the output, not the run."""

    def __init__(self) -> None:
        self.closed = False

    def __call__(self, event: ev.Event) -> None:
        if self.closed:
            return
        try:
            sys.stdout.write(json.dumps(event.to_json(), default=str) + "\n")
            sys.stdout.flush()
        except BrokenPipeError:
            self.closed = True
            reader_left()

    def note(self, text: str) -> None:
        sys.stderr.write(f"idro: {plain(text)}\n")

    def close(self) -> None:
        pass


class LinePrinter:
    """Plain lines when piped; on a terminal, colour and a live line for the running action."""

    def __init__(self) -> None:
        self.console = console(highlight=False)
        self.live = self.console.is_terminal
        self.status: Any = None
        self.total = 0
        self.closed = False

    def _line(self, text: str, style: str = "") -> None:
        # Events carry user and file text: shown without its control characters (no fake
        # lines, no terminal escapes), never as markup. A reader that leaves ends the output.
        if self.closed:
            return
        try:
            self.console.print(plain(text), style=style or None, markup=False, soft_wrap=True)
        except BrokenPipeError:
            self.closed = True
            reader_left()

    def __call__(self, e: ev.Event) -> None:  # noqa: C901 - one branch per event type
        if isinstance(e, ev.Said):
            self._line(f"{e.user}> {e.text}", "bold")
        elif isinstance(e, ev.Understood):
            self._line(f"  {wording.understood(e, {str(e.query.get('Identity', '')): 'you'})}")
        elif isinstance(e, ev.Retrieved):
            self._line(f"  {wording.retrieved(e)}", "cyan")
            if e.passed_over:
                p = e.passed_over
                self._line(f"  passed over {p['case_id']} (distance {p['distance']:.3f}): {p['why']}", "dim")
        elif isinstance(e, ev.Adapted):
            self._line(f"  adapted by the {e.model} model [{e.rule}]: {e.change}", "magenta")
        elif isinstance(e, ev.Question):
            self._line(f"robot? {e.text}", "bold yellow")
        elif isinstance(e, ev.Reply):
            self._line(f"robot: {e.text}", "yellow")
        elif isinstance(e, ev.ContextChanged):
            self._line(f"  context: {e.why}", "dim")
        elif isinstance(e, ev.SubtaskEvent):
            self.total = e.total or self.total
            if e.status in ("started", "skipped"):
                self._line(f"  sub-task {e.subtask}/{self.total} {e.name}"
                           + (f" → {e.target}" if e.target else "")
                           + (" (skipped)" if e.status == "skipped" else ""),
                           "bold blue")
        elif isinstance(e, ev.ActionEvent):
            self._action(e)
        elif isinstance(e, ev.RecoveryEvent):
            self._line(f"    ↩ recovery: {e.action} failed ({e.reason}); "
                       f"back to {e.to} (attempt {e.attempt})",
                       "red")
        elif isinstance(e, ev.Replanned):
            self._line(f"  ⟳ replanned [{e.rule}]: {e.change}; go on at {e.resume}", "bold magenta")
            self._line(f"    why: {e.reason}", "dim")
            for label, items in (("removed", e.removed), ("added", e.added), ("changed", e.rebound)):
                if items:
                    self._line(f"    {label}: {'; '.join(items)}", "dim")
        elif isinstance(e, ev.Snapshot):
            if e.path:
                self._line(f"    snapshot {e.path}", "dim")
        elif isinstance(e, ev.Retained | ev.Taught):
            self._line(f"  {wording.stored(e)}", "green")
        elif isinstance(e, ev.Done):
            style = "bold green" if e.outcome == "success" else "bold red"
            self._stop_status()
            self._line(wording.done(e), style)

    def _action(self, e: ev.ActionEvent) -> None:
        label = f"{e.action}" + (f"({e.value})" if e.value else "")
        if e.status == "started":
            if self.live:
                self._stop_status()
                self.status = self.console.status(f"    {markup(label)} (attempt {e.attempt}) …")
                self.status.start()
            return
        self._stop_status()
        mark = "✓" if e.status == "completed" else "✗"
        detail = f" — {e.reason}" if e.reason else ""
        attempt = f" attempt {e.attempt}" if e.attempt > 1 else ""
        self._line(f"    {mark} {label}{attempt} [{e.sim_time:.1f} s sim]{detail}",
                   "green" if e.status == "completed" else "red")

    def _stop_status(self) -> None:
        if self.status is not None:
            self.status.stop()
            self.status = None

    def note(self, text: str) -> None:
        self._stop_status()
        sys.stderr.write(f"idro: {plain(text)}\n")  # one unwrapped line, like every other error

    def close(self) -> None:
        self._stop_status()


def _check_location(location: str, rooms: list[str], source: str) -> None:
    """The scenario's `context.location` is a room of the house it runs in (as people write it:
    "living room", or a synonym the lexicon knows: "lounge"), else one line naming the rooms."""
    if not location:
        return
    from engine.understand.lexicon import Lexicon, normalise

    said = normalise(location).replace(" ", "_")
    canon = Lexicon.load().lookup(location, ("rooms",)) or said
    if said in rooms or canon in rooms:
        return
    raise IdroError(f"context.location: {location!r} is not a room of this house; use one of "
                    f"{', '.join(rooms)}", where=source)
