"""`idro`: the app with no arguments; `run`, `retrieve`, `cases`, `users`, `sweep`, `export`,
`worlds` sub-commands.

Each sub-command lives in its own module exposing `add_parser(subparsers)`, which sets
`func` (args -> exit code). Errors a user caused (IdroError) print one line, exit 2.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys

from engine.errors import IdroError
from idro_tui.terminal import plain, reader_left

_SUBCOMMANDS = ("idro_tui.cmd_run", "idro_tui.cmd_retrieve", "idro_tui.cmd_cases", "idro_tui.cmd_users",
                "idro_tui.cmd_sweep", "idro_tui.cmd_export", "idro_tui.cmd_worlds")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # exit 2 with one line, no usage dump
        self.exit(2, f"idro: {message} (see `idro --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="idro",
                     description="IDRO: a home-service robot's task planner that learns from experience.")
    parser.add_argument("--cases", metavar="DIR",
                        help="the case base to use (default: $IDRO_CASES or ~/.local/share/idro/cases)")
    parser.add_argument("--user", default=None, help="the current user's profile id (default: father)")
    parser.add_argument("--world", default=None, metavar="WORLD",
                        help="the house: a shipped name (see `idro worlds list`) or a world file's "
                             "path (docs/houses.md); default: default")
    parser.add_argument("--check-world", action="store_true",
                        help="check after every action that each object is in exactly one place "
                             "and each person in one room (sim/invariants.py), and say when not")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in _SUBCOMMANDS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue  # a sub-command not built yet
        module.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.check_world:
        os.environ["IDRO_CHECK_WORLD"] = "1"
    try:
        if args.command is None:
            from idro_tui.app import run_app

            return run_app(args)
        return int(args.func(args) or 0)
    except IdroError as exc:
        print(f"idro: {plain(exc)}", file=sys.stderr)  # one line: no control character of the input
        return 2
    except BrokenPipeError:  # the reader of stdout left (`| head -1`): their choice, not an error
        reader_left()
        return 0
    except OSError as exc:  # a disk or file problem no command turned into an IdroError
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"idro: {plain(where)}{exc.strerror or exc}; check the file and its directory",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("idro: interrupted", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
