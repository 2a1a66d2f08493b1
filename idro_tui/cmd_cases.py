"""`idro cases list|show ID|validate [PATH ...]`: browse and check the case base (RTCD)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from engine.casebase.store import CaseBase, open_user_casebase
from engine.errors import IdroError
from engine.paths import default_user_cases_dir
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, check_file, validate_casebase


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "cases",
        help="list, show and validate the task cases",
        description="Browse and check the case base: your own (seeded from the shipped library), "
        "or the one --cases DIR names.",
    )
    p.add_argument("--cases", dest="group_cases", metavar="DIR", help="the case base to use")
    p.set_defaults(func=cmd_list)
    leaves = p.add_subparsers(dest="cases_command", metavar="ACTION", parser_class=type(p))

    lp = leaves.add_parser(
        "list", help="a table of every case", description="List every case in the case base."
    )
    sp = leaves.add_parser(
        "show",
        help="one case as a tree",
        description="Show one case: its sub-tasks, atomic actions, values and recovery routes.",
    )
    sp.add_argument("id", help="the case id (see `idro cases list`)")
    vp = leaves.add_parser(
        "validate",
        help="check case files (exit 2 when any is invalid)",
        description="Validate RTDL case files against the schema and the taxonomy, and the case base "
        "for duplicate ids and CASEREFs. Exit 0 when all are valid, else 2 with one line per problem.",
    )
    vp.add_argument(
        "paths", nargs="*", metavar="PATH", help="case files or directories (default: the case base)"
    )
    for leaf, func in ((lp, cmd_list), (sp, cmd_show), (vp, cmd_validate)):
        leaf.add_argument("--cases", dest="leaf_cases", metavar="DIR", help="the case base to use")
        leaf.set_defaults(func=func)


def _directory(args: argparse.Namespace) -> Path | None:
    chosen = (
        getattr(args, "leaf_cases", None)
        or getattr(args, "group_cases", None)
        or getattr(args, "cases", None)
    )
    return Path(chosen) if chosen else None


def _casebase(args: argparse.Namespace) -> CaseBase:
    directory = _directory(args)
    return CaseBase(directory) if directory is not None else open_user_casebase()


def _console() -> Any:
    from rich.console import Console

    # Piped output is not cut to 80 columns: a table row stays one line for grep.
    return Console(highlight=False, width=None if sys.stdout.isatty() else 200)


def context_summary(case: Case) -> str:
    return ", ".join(f.value for f in case.context if f.value)


def cmd_list(args: argparse.Namespace) -> int:
    from rich.table import Table

    cb = _casebase(args)
    table = Table(title=f"{len(cb)} cases in {cb.directory}", title_justify="left")
    for col in ("id", "task category", "object", "state", "sub-tasks", "context"):
        table.add_column(
            col, no_wrap=col in ("id", "sub-tasks"), justify="right" if col == "sub-tasks" else "left"
        )
    for case in cb:
        table.add_row(
            case.id,
            case.task_category,
            case.obj,
            case.object_state,
            str(len(case.subtasks)),
            context_summary(case),
        )
    console = _console()
    console.print(table)
    for p in cb.problems:
        print(f"idro: skipped: {p}", file=sys.stderr)
    return 0


def case_tree(case: Case) -> Any:
    """A rich Tree: case -> sub-tasks -> atomic actions with values and recovery routes."""
    from rich.markup import escape
    from rich.tree import Tree

    head = f"[bold]{escape(case.id)}[/] · {escape(case.task_category)}"
    what = " ".join(x for x in (case.object_state, case.obj) if x)
    if what:
        head += f" · {escape(what)}"
    if case.container:
        head += f" (container: {escape(case.container)})"
    tree = Tree(head)
    if case.description:
        tree.add(f"[italic]{escape(case.description)}[/]")
    if case.context:
        tree.add("context: " + escape(", ".join(f"{f.name}={f.value}" for f in case.context)))
    prov = case.provenance
    origin = prov.source + (f" from {prov.derived_from}" if prov.derived_from else "")
    node = tree.add(f"provenance: {escape(origin)}" + (f" ({escape(prov.created)})" if prov.created else ""))
    for a in prov.adaptations:
        node.add(f"{escape(a.model)}/{escape(a.rule)}: {escape(a.change)}")
    for st in case.subtasks:
        label = f"[bold]{st.id}[/] {escape(st.name)}"
        details = [f"target {st.target}" if st.target else "", f"object {st.obj}" if st.obj else ""]
        if any(details):
            label += " (" + escape(", ".join(d for d in details if d)) + ")"
        if st.case_ref:
            label += f" → case {escape(st.case_ref)}"
        branch = tree.add(label)
        for aa in st.actions:
            text = f"{st.id}.{aa.id} {escape(aa.name)}"
            if aa.value:
                text += f' "{escape(aa.value)}"'
            if aa.on_failure is not None:
                text += (
                    f"  [yellow]↩ on failure → {escape(aa.on_failure.target)} (≤{aa.on_failure.retries})[/]"
                )
            branch.add(text)
    return tree


def cmd_show(args: argparse.Namespace) -> int:
    cb = _casebase(args)
    case = cb.get(args.id)
    console = _console()
    console.print(case_tree(case))
    console.print(f"[dim]{cb.path_of(case.id)}[/]")
    return 0


def _expand(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for name in paths:
        path = Path(name)
        if path.is_dir():
            files.extend(sorted(p for p in path.glob("*.xml") if not p.name.startswith(".")))
        elif path.is_file():
            files.append(path)
        else:
            raise IdroError("no such case file or directory; give an existing path", where=name)
    return files


def cmd_validate(args: argparse.Namespace) -> int:
    taxonomy = Taxonomy.load()
    directory = _directory(args)
    known: dict[str, Case] = {}
    if args.paths:
        files = _expand(args.paths)
        # CASEREFs may point into a case base: --cases DIR's, or the user's if it exists already.
        base = directory if directory is not None else default_user_cases_dir()
        if base.is_dir():
            cb = CaseBase(base, taxonomy)
            mine = {p.resolve() for p in files}
            known = {cid: c for cid, c in cb.cases.items() if cb.path_of(cid).resolve() not in mine}
    else:
        if directory is None:
            directory = open_user_casebase(taxonomy=taxonomy).directory
        elif not directory.is_dir():
            raise IdroError(
                "the case base directory does not exist; give an existing --cases DIR", where=str(directory)
            )
        files = _expand([str(directory)])
    problems: list[Problem] = []
    valid: list[tuple[Case, Path]] = []
    for path in files:
        case, found = check_file(path, taxonomy)
        problems.extend(found)
        if case is not None:
            valid.append((case, path))
    problems.extend(validate_casebase(valid, also_known=known))
    for p in problems:
        print(p)
    if problems:
        bad = len({p.file for p in problems})
        print(f"idro: {len(problems)} problem(s) in {bad} of {len(files)} case file(s)", file=sys.stderr)
        return 2
    print(f"{len(files)} case file(s) valid")
    return 0
