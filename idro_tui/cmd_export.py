"""`idro export CASE_ID | --run RUN.jsonl --format btcpp|pytrees|pddl`: a plan for a robot.

BehaviorTree.CPP v4 XML, a py_trees module with `create_tree(robot)`, or a PDDL problem (with
the planning study's domain beside it). See docs/export.md.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any

from engine.errors import IdroError

FORMATS = ("btcpp", "pytrees", "pddl")


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "export", help="write a case's plan, or the plan a run carried out, for a robot",
        description=(
            "Export a plan as a BehaviorTree.CPP v4 tree (btcpp, with the TreeNodesModel Groot2 reads), "
            "a py_trees module (pytrees: create_tree(robot) builds a tree to tick) or a PDDL problem "
            "against the planning study's domain (pddl). The plan is a case of the case base, or with "
            "--run the plan a run carried out (what `idro run --json` wrote), as the models adapted it "
            "and repairs changed it. Prints the files written."))
    p.add_argument("case", nargs="?", metavar="CASE_ID", help="a case id (see `idro cases list`)")
    p.add_argument("--run", metavar="RUN.jsonl",
                   help="a run's events, as `idro run SCENARIO --json` writes them")
    p.add_argument("--command", type=int, default=0, metavar="N",
                   help="with --run: the run's Nth command that ran a plan (default: the last)")
    p.add_argument("--format", choices=FORMATS, default="btcpp", help="the format (default: btcpp)")
    p.add_argument("-o", "--output", metavar="PATH",
                   help="a file, a directory (made when it ends with /), or - for standard output (the "
                        "main file only) (default: the current directory)")
    p.add_argument("--cases", dest="export_cases", metavar="DIR", help="the case base to use")
    p.add_argument("--check", action="store_true",
                   help="btcpp: validate the tree (its XSD, and BehaviorTree.CPP when behaviortreepy is "
                        "installed); pytrees: build the module's tree; pddl: solve the problem with a "
                        "PDDL planner (needs the bench extra)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from engine.casebase.store import open_user_casebase
    from engine.export import model, runlog
    from engine.rtdl.taxonomy import Taxonomy

    if bool(args.case) == bool(args.run):
        raise IdroError("give a case id or --run RUN.jsonl, not both and not neither "
                        "(e.g. `idro export bring-glass-of-coke --format btcpp`)")
    cases_dir = args.export_cases or args.cases
    casebase = open_user_casebase(Path(cases_dir) if cases_dir else None)
    if args.run:
        plan = runlog.from_run(Path(args.run), casebase.cases, args.command)
    else:
        if args.case not in casebase:
            raise IdroError(f"no case {args.case!r} in {casebase.directory}; `idro cases list` shows the ids")
        plan = model.from_case(casebase.get(args.case), casebase.cases)
    taxonomy = Taxonomy.load()
    files = _render(plan, args, taxonomy)
    checked = _check(args, files, taxonomy) if args.check else None
    for name, text in files[:1] if args.output == "-" else files:  # stdout: the problem, not the domain
        _write(args.output, name, text)
    if checked:
        print(checked, file=sys.stderr)
    return 0


def _render(plan: Any, args: argparse.Namespace, taxonomy: Any) -> list[tuple[str, str]]:
    """The files of the export: (file name, text)."""
    stem = plan.case_id or "plan"
    if args.run:  # the run's plan is not the case's: named for the run too
        stem = f"{Path(args.run).stem}-{stem}"
    if args.format == "btcpp":
        from engine.export.btcpp import to_xml

        return [(f"{stem}.xml", to_xml(plan, taxonomy))]
    if args.format == "pytrees":
        from engine.export.pytrees import to_module

        module = re.sub(r"\W", "_", stem).strip("_").lower() + "_bt"
        return [(f"{module}.py", to_module(plan, module))]
    from engine.export import pddl

    pddl.stateable(plan)  # before the world loads
    world, places = _world(args.world or "default")
    return [(f"{stem}.problem.pddl", pddl.to_pddl(plan, world, places)),
            (pddl.DOMAIN.name, pddl.domain_text())]


def _world(name: str) -> tuple[Any, dict[str, str]]:
    """The world model of world `name` (the simulator loads it) and each place's room."""
    from sim import SimRobot
    from sim.world import load

    with SimRobot(world=name) as robot:
        facts = robot.world_facts()
    world = load(name)
    places = {f.id: f.room for f in world.furniture} | {p.kind: p.room for p in world.places} | \
        {p.id: p.room for p in world.places}
    return facts, places


def _check(args: argparse.Namespace, files: list[tuple[str, str]], taxonomy: Any) -> str:
    if args.format == "btcpp":
        from engine.export.btcpp_check import problems, tick_in_btcpp

        found = problems(files[0][1], taxonomy)
        if found:
            raise IdroError(f"{files[0][0]} is not a valid tree: {found[0]}")
        try:
            status, ticked = tick_in_btcpp(files[0][1], taxonomy)
        except IdroError as exc:
            return f"{files[0][0]}: valid against the XSD; not loaded in BehaviorTree.CPP ({exc})"
        return (f"{files[0][0]}: valid against the XSD; BehaviorTree.CPP loaded it and ticked "
                f"{len(ticked)} actions to {status}")
    if args.format == "pddl":
        from engine.export.pddl import solve

        steps = solve(files[0][1])
        if steps is None:
            raise IdroError(f"{files[0][0]}: the planner found no plan")
        return f"{files[0][0]}: pyperplan's plan: " + " ".join(steps)
    namespace: dict[str, Any] = {}
    exec(compile(files[0][1], files[0][0], "exec"), namespace)  # the module we just wrote
    root = namespace["create_tree"](None)  # no robot: built, not ticked
    return f"{files[0][0]}: builds a py_trees tree of {sum(1 for _ in root.iterate())} behaviours"


def _write(output: str | None, name: str, text: str) -> None:
    if output == "-":
        sys.stdout.write(text)
        return
    target = Path(output) if output else Path.cwd()
    if output and output.endswith(("/", "\\")) and not target.exists():
        target.mkdir(parents=True)  # "out/": a directory to make
    path = target / name if target.is_dir() else target
    if output and not target.is_dir() and name.endswith("domain.pddl"):
        path = target.parent / name  # the domain beside the problem file named
    path.write_text(text, encoding="utf-8")
    print(path)
