"""How a command travels through the engine: one traced run, counted.

Runs one scenario (default: the paper's Fig. 7, "Bring me a coke") through a real Session on
the MuJoCo sim and counts, by wrapping the functions in place for the run:

    text reads        read_command (the session's one Reading of the text:
                      engine/understand/reading.py), the views it and the cycle take
                      (split_commands, conjunction, negation, understand) and the lexical passes
                      really computed under them (_scan_mentions, _scan_clauses: each text once
                      under the house's lexicon, then kept)
    retrievals        Retriever.retrieve
    questions         Question events, and how many came through Conversation.ask (the one road)
    models calls      the manager's and the session's calls into the cognitive models
                      (start, before_subtask, perceived, answered, exhausted, finished)

Run: `.venv/bin/python bench/trace.py [SCENARIO.yaml]`. Prints a table (issue 22's counts).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from collections import Counter
from pathlib import Path
from tempfile import TemporaryDirectory

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from engine import events as ev  # noqa: E402
from engine.execute import interaction as interaction_mod  # noqa: E402
from engine.paths import scenarios_dir  # noqa: E402
from engine.retrieve import similarity  # noqa: E402
from engine.reuse import models as models_mod  # noqa: E402
from engine.understand import command  # noqa: E402

READS = ("read_command", "split_commands", "conjunction", "negation", "understand", "_scan_mentions",
         "_scan_clauses")
MODEL_CALLS = ("start", "before_subtask", "perceived", "answered", "exhausted", "finished")


def _counting(owner: object, name: str, counts: Counter, label: str) -> None:
    original = getattr(owner, name)

    def wrapper(*args, **kwargs):
        counts[label] += 1
        return original(*args, **kwargs)

    setattr(owner, name, wrapper)


def instrument(counts: Counter) -> None:
    """Count the calls that matter; modules that imported a function by name see the wrapper
    through the module attribute they look up at call time (engine.session imports the
    module's functions by name, so those are wrapped where the session holds them too)."""
    import engine.session as session_mod
    from engine.understand import reading as reading_mod

    for name in READS:
        owner = reading_mod if name == "read_command" else command
        _counting(owner, name, counts, f"read: {name}")
        for user in (session_mod, reading_mod):
            if hasattr(user, name):
                setattr(user, name, getattr(owner, name))
    import engine.cycle as cycle_mod
    cycle_mod.understand = command.understand
    _counting(similarity.Retriever, "retrieve", counts, "retrieve")
    for name in MODEL_CALLS:
        _counting(models_mod.CognitiveModels, name, counts, f"models: {name}")
    _counting(interaction_mod.Conversation, "ask", counts, "conversation.ask")


def trace(path: Path) -> tuple[Counter, Counter, float]:
    from engine.scenario import ScriptedInteraction, load_scenario
    from engine.session import Session
    from sim import SimRobot

    counts: Counter = Counter()
    scenario = load_scenario(path)
    events: Counter = Counter()
    with TemporaryDirectory() as tmp, SimRobot(world=None) as robot:
        interaction = ScriptedInteraction(scenario.turns)
        session = Session(robot, cases_dir=Path(tmp) / "cases", context=scenario.context,
                          interaction=interaction, world=scenario.world, faults=scenario.faults)
        session.subscribe(lambda e: events.update([e.event]))
        instrument(counts)
        t0 = time.perf_counter()
        while (text := interaction.next_command()) is not None:
            session.command(text)
        wall = time.perf_counter() - t0
    return counts, events, wall


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", default=str(scenarios_dir() / "fig7_bring_coke.yaml"))
    args = ap.parse_args(argv)
    counts, events, wall = trace(Path(args.scenario))
    rows = [("readings of the command's text (read_command)", counts["read: read_command"])]
    rows += [(f"  {n}", counts[f"read: {n}"]) for n in READS]
    rows.append(("retrievals", counts["retrieve"]))
    rows.append(("questions asked", events[ev.Question.event]))
    rows.append(("  of them through Conversation.ask", counts["conversation.ask"]))
    rows.append(("manager/session -> models round trips", sum(counts[f"models: {n}"] for n in MODEL_CALLS)))
    rows += [(f"  {n}", counts[f"models: {n}"]) for n in MODEL_CALLS]
    rows.append(("wall seconds", round(wall, 1)))
    width = max(len(r[0]) for r in rows)
    print(f"trace of {Path(args.scenario).name}")
    for label, value in rows:
        print(f"{label:<{width}}  {value:>6}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
