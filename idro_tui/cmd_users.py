"""`idro users`: the household, and what the robot has learned about each member.

    idro users list                 every profile (rules/users.yaml) and how much was learned
    idro users show NAME            a profile and its learned preferences, with where each came from
    idro users forget NAME [KEY]    forget one learned preference, or all of NAME's

Learned preferences live beside the user's case base (`--cases DIR`/preferences.yaml).
"""
from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from engine.casebase.store import open_user_casebase
from engine.reuse.users import UserStore
from idro_tui.terminal import plain


def add_parser(sub: Any) -> None:
    p = sub.add_parser("users", help="the household and what the robot learned about them",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("--cases", dest="sub_cases", metavar="DIR", help="the case base (its preferences)")
    inner = p.add_subparsers(dest="users_cmd", metavar="list|show|forget", required=True)
    inner.add_parser("list", help="every profile and how many preferences were learned")
    show = inner.add_parser("show", help="a profile and its learned preferences")
    show.add_argument("name", metavar="NAME")
    forget = inner.add_parser("forget", help="forget a learned preference (or all of NAME's)")
    forget.add_argument("name", metavar="NAME")
    forget.add_argument("key", metavar="KEY", nargs="?", help="e.g. accept-state:coke:glass")
    p.set_defaults(func=run)


def store(args: argparse.Namespace) -> UserStore:
    directory = getattr(args, "sub_cases", None) or getattr(args, "cases", None)
    casebase = open_user_casebase(Path(directory) if directory else None)
    return UserStore(learned_path=Path(casebase.directory) / "preferences.yaml")


def _say(line: str) -> None:
    print(plain(line))  # a profile or preferences file's text: no control characters


def run(args: argparse.Namespace) -> int:
    users = store(args)
    if args.users_cmd == "list":
        for uid in users.ids():
            p = users.get(uid)
            age = "age unknown" if p.age is None else f"{p.age}"
            _say(f"{uid:<12} {p.name:<12} {age:<12} {p.relation:<12} {len(users.learned(uid))} learned")
        return 0
    if args.users_cmd == "show":
        p = users.get(args.name)
        _say(f"{p.id}: {p.name}, {'age unknown' if p.age is None else f'{p.age} years'}, {p.relation}"
              + (f", hand-over manner {p.manner}" if p.manner else ""))
        learned = users.learned(p.id)
        learned_keys = {k for k, _, _ in learned}
        shipped = {k: v for k, v in p.preferences.items() if k not in learned_keys}
        for k, v in sorted(shipped.items()):
            _say(f"  {k} = {v}   (written in {users.path_shipped})")
        if not learned:
            _say("  nothing learned yet")
        for k, v, source in learned:
            _say(f"  {k} = {v}   (learned: {source or 'no record of where'})")
        return 0
    forgotten = users.forget(args.name, args.key)  # a write the disk refuses raises: exit 2
    _say(f"forgot {', '.join(forgotten)} for {args.name} ({users.learned_path})" if forgotten
          else f"nothing learned about {args.name}")
    return 0
