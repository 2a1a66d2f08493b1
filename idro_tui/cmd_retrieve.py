"""`idro retrieve "TEXT"`: understand a command and show the closest cases, Fig. 4's way.

Context defaults: the user is `father`; the location is the user's room in the world file
(`--world`, default `default`: the father is in the bedroom, as in Fig. 4), else `bedroom`;
the time is now; the noise `calm`. The query is the one a run computes (engine/cycle.py
propose): Target filled from the world file's beliefs, cases of the command's task only, so
`idro retrieve` explains the choice a run in the same context makes.
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from engine import cycle
from engine.clock import now_hhmm, parse_time
from engine.errors import IdroError
from engine.retrieve.features import FeatureModel, Match
from engine.retrieve.similarity import Retriever
from engine.robot import WorldFacts
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query
from idro_tui.cmd_cases import skipped_note
from idro_tui.terminal import console as quiet_console
from idro_tui.terminal import markup, plain

DEFAULT_USER = "father"
DEFAULT_LOCATION = "bedroom"


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "retrieve",
        help="understand a command and show the closest cases",
        description="Understand a command in its context and list the closest cases in the case base, "
        "with each feature's weight, values, local distance and contribution (the paper's Fig. 4).",
    )
    p.add_argument("text", metavar="TEXT", help='the command, e.g. "Bring me a coke"')
    p.add_argument("--user", dest="sub_user", metavar="ID", help="the user's profile id (default: father)")
    p.add_argument("--location", metavar="L", help=f"the user's room (default: {DEFAULT_LOCATION})")
    p.add_argument("--time", metavar="HH:MM", help="the time of day (default: now)")
    p.add_argument("--noise", metavar="N", default="calm", help="calm | normal | noisy (default: calm)")
    p.add_argument("--k", type=int, default=5, metavar="N", help="how many cases to show (default: 5)")
    p.add_argument("--json", action="store_true", help="print one JSON object: query and results")
    p.add_argument("--cases", dest="sub_cases", metavar="DIR", help="the case base to use")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.k < 1:
        raise IdroError(f"--k {args.k}: give a positive number of cases, e.g. --k 5")
    time = args.time if args.time is not None else now_hhmm()
    minute = parse_time(time)
    if minute is None or time.strip().isdigit():  # "7": seven in the morning or the evening?
        raise IdroError(f"--time {time!r} is not a time of day; use HH:MM, e.g. --time 01:00")
    lexicon = Lexicon.load()
    user = getattr(args, "sub_user", None) or getattr(args, "user", None) or DEFAULT_USER
    location = args.location or _user_room(user, getattr(args, "world", None) or "default")
    context = Context(
        user=lexicon.lookup(user, ("persons",)) or user,
        location=lexicon.lookup(location, ("rooms", "places")) or location,
        time=f"{minute // 60:02d}:{minute % 60:02d}",
        noise=lexicon.lookup(args.noise, ("noise",)) or args.noise,
    )
    _check_context(context, args, lexicon)
    directory = getattr(args, "sub_cases", None) or getattr(args, "cases", None)
    retriever = _retriever(Path(directory) if directory else None, lexicon)
    world = world_beliefs(getattr(args, "world", None) or "default", context)
    if context.location not in world.rooms and context.location not in lexicon.canonicals("places"):
        raise IdroError(f"--location {plain(context.location)!r}: this house has no such room; its "
                        f"rooms: {', '.join(world.rooms)}")
    proposal = cycle.propose(args.text, context, world, {}, lexicon=lexicon, retriever=retriever, k=args.k)
    if proposal.query is None:
        raise IdroError(proposal.problem)
    query, matches = proposal.query, list(proposal.matches)
    notes = [*query.notes, *retriever.notes]
    if proposal.passed_over is not None:
        p = proposal.passed_over
        notes.append(f"{p.case_id} ({p.distance:.4f}) is nearer but its task is "
                     f"{p.features['TaskCategory'].case}, not {query.task_category}: not reused")
    if args.json:
        print(json.dumps(to_json(retriever.query_values, matches, notes), ensure_ascii=False))
    else:
        _print_tables(query, retriever.query_values, matches, notes)
    return 0


def _check_context(context: Context, args: argparse.Namespace, lexicon: Lexicon) -> None:
    """The speaker is one of the household, the noise one of the levels: said, not compared as typed."""
    from engine.reuse.users import read_profiles
    from engine.scenario import NOISE_LEVELS

    household = read_profiles()
    if context.user not in household:
        raise IdroError(f"--user {plain(context.user)!r} is no one in the household; use one of "
                        f"{', '.join(household)}")
    if context.noise not in NOISE_LEVELS:
        raise IdroError(f"--noise {plain(args.noise)!r} is not one of {', '.join(NOISE_LEVELS)}")


def world_beliefs(name: str, context: Context) -> WorldFacts:
    """What a run's robot believes at the start, from the world file alone (no physics):
    the speaker placed where the context says, as a run places them."""
    from sim.world import facts, load

    try:
        w = load(name)
    except IdroError:
        raise
    except Exception as exc:  # noqa: BLE001 - any unreadable world file is bad input
        raise IdroError(f"cannot read the world {name!r} ({exc}); use --world default") from exc
    beliefs = facts(w)
    people = dict(beliefs.people)
    if context.location in beliefs.rooms:
        people[context.user] = context.location
    return replace(beliefs, people=people)


def _user_room(user: str, world: str) -> str:
    """The user's room in the world (a shipped name or a file), else DEFAULT_LOCATION."""
    from sim.world import load

    try:
        return next((p.room for p in load(world).people if p.id == user), DEFAULT_LOCATION)
    except IdroError:
        return DEFAULT_LOCATION  # world_beliefs says what is wrong with it


def _retriever(directory: Path | None, lexicon: Lexicon) -> Retriever:
    from engine.casebase.store import open_user_casebase

    casebase = open_user_casebase(directory)
    skipped = skipped_note(casebase)
    if skipped:
        print(f"idro: {plain(skipped)}", file=sys.stderr)
    model = FeatureModel.load(casebase.directory, lexicon=lexicon)
    retriever = Retriever(model, lexicon)
    retriever.add_many(casebase.summaries.values())  # what retrieval reads: no case is built
    return retriever


def to_json(query: dict[str, str], matches: list[Match], notes: list[str]) -> dict[str, Any]:
    """The contract's one object: the understood (canonical) features, results best first."""
    return {
        "query": query,
        "results": [
            {
                "case_id": m.case_id,
                "distance": round(m.distance, 6),
                "features": {
                    name: {"query": e.query, "case": e.case, "weight": e.weight,
                           "distance": round(e.distance, 6), "contribution": round(e.contribution, 6)}
                    for name, e in m.features.items()
                },
            }
            for m in matches
        ],
        "notes": notes,
    }


def _print_tables(query: Query, values: dict[str, str], matches: list[Match], notes: list[str]) -> None:
    from rich.table import Table

    # The command and the case base's values are user and file text: escaped for Rich (a `[/]`
    # or `[link=...]` is shown as typed) and stripped of control characters.
    console = quiet_console(file=sys.stdout, highlight=False)
    said = ", ".join(f"{k}={v}" for k, v in values.items() if v)
    console.print(f"[bold]Understood[/bold] {markup(repr(query.text))}: {markup(said)}")
    for note in notes:
        console.print(f"  [dim]note:[/dim] {markup(note)}")
    if not matches:
        console.print("No cases in the case base.")
        return
    for rank, m in enumerate(matches, 1):
        table = Table(title=f"{rank}. {markup(m.case_id)}   distance {m.distance:.4f}", title_justify="left")
        for col, justify in (("feature", "left"), ("weight", "right"), ("query", "left"), ("case", "left"),
                             ("local distance", "right"), ("contribution", "right")):
            table.add_column(col, justify=justify)  # type: ignore[arg-type]
        for name, e in m.features.items():
            table.add_row(markup(name), f"{e.weight:g}", markup(e.query) or "—", markup(e.case) or "—",
                          f"{e.distance:.3f}", f"{e.contribution:.3f}")
        console.print(table)
