"""`idro cases list|show ID|validate [PATH ...]`: browse and check the case base (RTCD)."""

from __future__ import annotations

import argparse
import contextlib
import os
import stat
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from engine.casebase.store import SEEDING, CaseBase, open_user_casebase
from engine.errors import IdroError
from engine.files import kind_of
from engine.paths import default_user_cases_dir
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, check_file, validate_casebase
from idro_tui.terminal import markup, plain, reader_left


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
    if directory is None:
        return open_user_casebase()
    # An interrupted seeding is the product's own unfinished write: finish it first.
    return open_user_casebase(directory) if seeding_interrupted(directory) else CaseBase(directory)


def seeding_interrupted(directory: Path) -> bool:
    return os.path.lexists(directory / SEEDING)


def skipped_note(cb: CaseBase) -> str | None:
    """One line for stderr when the case base skipped files: how many, and where to see why."""
    bad = len({p.file for p in cb.problems})
    if not bad:
        return None
    return (f"skipped {bad} invalid case file{'s' if bad > 1 else ''} in {cb.directory}; "
            f"`idro cases validate --cases {cb.directory}` says why")


def _console() -> Any:
    from rich.console import Console

    # Piped output is not cut to 80 columns: a table row stays one line for grep.
    return Console(highlight=False, width=None if sys.stdout.isatty() else 200)


def context_summary(case: Case) -> str:
    return ", ".join(f.value for f in case.context if f.value)


def cmd_list(args: argparse.Namespace) -> int:
    from rich.table import Table

    cb = _casebase(args)
    table = Table(title=f"{len(cb)} cases in {markup(cb.directory)}", title_justify="left")
    for col in ("id", "task category", "object", "state", "sub-tasks", "context"):
        table.add_column(
            col, no_wrap=col in ("id", "sub-tasks"), justify="right" if col == "sub-tasks" else "left"
        )
    for case in cb:
        table.add_row(  # cells are markup to Rich: a case's `[/]` must show, not stop the table
            markup(case.id),
            markup(case.task_category),
            markup(case.obj),
            markup(case.object_state),
            str(len(case.subtasks)),
            markup(context_summary(case)),
        )
    console = _console()
    with _until_the_reader_leaves():
        console.print(table)
    for p in cb.problems:
        print(f"idro: skipped: {plain(p)}", file=sys.stderr)
    return 0


@contextlib.contextmanager
def _until_the_reader_leaves() -> Iterator[None]:
    """Output to stdout that a closed pipe (`| head -1`) ends quietly."""
    try:
        yield
        sys.stdout.flush()
    except BrokenPipeError:
        reader_left()


def case_tree(case: Case) -> Any:
    """A rich Tree: case -> sub-tasks -> atomic actions with values and recovery routes."""
    from rich.tree import Tree

    escape = markup  # file text: no control characters, no markup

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
        details = [escape(d) for d in details]
        if any(details):
            label += " (" + ", ".join(d for d in details if d) + ")"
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
    with _until_the_reader_leaves():
        console.print(case_tree(case))
        console.print(f"[dim]{markup(cb.path_of(case.id))}[/]")
    return 0


def _expand(paths: list[str]) -> tuple[list[Path], list[Problem]]:
    """The case files the paths name, and one problem per entry that is not a regular file:
    in a directory, a symbolic link, FIFO or device is never followed nor read."""
    files: list[Path] = []
    special: list[Problem] = []
    for name in paths:
        path = Path(name)
        if path.is_dir():
            for p in sorted(p for p in path.glob("*.xml") if not p.name.startswith(".")):
                try:
                    mode = p.lstat().st_mode
                except FileNotFoundError:
                    continue
                if stat.S_ISREG(mode):
                    files.append(p)
                else:
                    special.append(Problem(str(p), 1, f"is {kind_of(mode)}, not a case file; skipped: "
                                                      "only regular files inside a case base are read"))
            if seeding_interrupted(path):
                special.append(Problem(str(path / SEEDING), 1, "seeding from the shipped cases was "
                                       "interrupted; run `idro cases list --cases DIR` to finish it"))
        elif os.path.lexists(path):
            files.append(path)  # a file named by the user: check_file says if it is not a regular one
        else:
            raise IdroError("no such case file or directory; give an existing path", where=name)
    return files, special


def cmd_validate(args: argparse.Namespace) -> int:
    taxonomy = Taxonomy.load()
    directory = _directory(args)
    known: dict[str, Case] = {}
    if args.paths:
        files, special = _expand(args.paths)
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
        elif seeding_interrupted(directory):
            open_user_casebase(directory, taxonomy)  # finish it, then check what it holds
        files, special = _expand([str(directory)])
    problems: list[Problem] = list(special)
    valid: list[tuple[Case, Path]] = []
    for path in files:
        case, found = check_file(path, taxonomy)
        problems.extend(found)
        if case is not None:
            valid.append((case, path))
    problems.extend(validate_casebase(valid, also_known=known))
    with _until_the_reader_leaves():
        for p in problems:
            print(plain(p))
        if not problems:
            print(f"{len(files)} case file(s) valid")
    if problems:
        bad = len({p.file for p in problems})
        print(f"idro: {len(problems)} problem(s) in {bad} of {len(files) + len(special)} case file(s)",
              file=sys.stderr)
        return 2
    return 0
