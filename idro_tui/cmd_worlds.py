"""`idro worlds list|validate PATH...`: the shipped houses, and checking a house file (docs/houses.md)."""
from __future__ import annotations

import argparse
import sys
from typing import Any

from idro_tui.terminal import plain


def add_parser(sub: Any) -> None:
    p = sub.add_parser("worlds", help="list the shipped houses, validate a house file",
                       description="The houses the robot can work in: the shipped ones, and your own "
                                   "world files (docs/houses.md describes the format).")
    leaves = p.add_subparsers(dest="worlds_command", metavar="ACTION", parser_class=type(p))
    lp = leaves.add_parser("list", help="each shipped house with its rooms and people",
                           description="List the shipped houses (sim/worlds/*.yaml): rooms, people.")
    lp.set_defaults(func=cmd_list)
    vp = leaves.add_parser(
        "validate", help="check house files: every value, the layout, that the robot reaches each room",
        description="Check world files: each problem is one `file:line: key: what is wrong; what to "
                    "change` line. Exit 0 and a summary when every file is valid, 2 otherwise.")
    vp.add_argument("paths", nargs="+", metavar="PATH", help="a world YAML file (or a shipped name)")
    vp.set_defaults(func=cmd_validate)
    p.set_defaults(func=cmd_list)


def cmd_list(args: argparse.Namespace) -> int:
    from sim import world as world_mod

    for name in world_mod.shipped():
        w = world_mod.load(name)
        people = ", ".join(f"{p.id} ({p.room.replace('_', ' ')})" for p in w.people) or "nobody"
        rooms = ", ".join(r.name.replace("_", " ") for r in w.rooms)
        about = f" — {w.description}" if w.description else ""
        print(f"{name}: {len(w.rooms)} rooms ({rooms}); people: {people}{about}")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from sim.worldcheck import validate

    bad = 0
    for path in args.paths:
        report = validate(path)
        if report.ok:
            print(plain(report.summary()))
            continue
        bad += 1
        for line in report.lines:
            print(f"idro: {plain(line)}", file=sys.stderr)
    if bad:
        print(f"idro: {bad} of {len(args.paths)} world file(s) not valid", file=sys.stderr)
        return 2
    return 0
