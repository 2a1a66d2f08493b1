"""`idro cases list|show ID|validate [PATH ...]|stats`: browse, check and measure the case base (RTCD)."""

from __future__ import annotations

import argparse
import contextlib
import os
import stat
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from engine.casebase.store import SEEDING, CaseBase, needs_seeding, open_user_casebase
from engine.casebase.summary import CaseSummary, ref_view
from engine.errors import IdroError
from engine.files import kind_of
from engine.paths import default_user_cases_dir
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, check_file, validate_casebase
from idro_tui.terminal import console, markup, plain, reader_left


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
    tp = leaves.add_parser(
        "stats",
        help="what the case base holds and how it grew",
        description="Cases per task category and provenance (hand-written, retained, taught, updated), "
        "cases added per day, each case's retrieval distance to its nearest other case of the same "
        "task, and uses per case.",
    )
    tp.add_argument("--json", action="store_true", help="print one JSON object instead of tables")
    for leaf, func in ((lp, cmd_list), (sp, cmd_show), (vp, cmd_validate), (tp, cmd_stats)):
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
    # An empty case base is seeded, as by every command (README), and an interrupted seeding,
    # the product's own unfinished write, is finished first; a missing one is refused (CaseBase):
    # a mistyped --cases DIR of a command that only looks is not made a case base.
    return open_user_casebase(directory) if to_seed(directory) else CaseBase(directory)


def seeding_interrupted(directory: Path) -> bool:
    return os.path.lexists(directory / SEEDING)


def to_seed(directory: Path) -> bool:
    """An existing directory that holds no case yet, or whose seeding was cut short."""
    return directory.is_dir() and needs_seeding(directory)


def skipped_note(cb: CaseBase) -> str | None:
    """One line for stderr when the case base skipped files: how many, and where to see why."""
    bad = len({p.file for p in cb.problems})
    if not bad:
        return None
    return (f"skipped {bad} invalid case file{'s' if bad > 1 else ''} in {cb.directory}; "
            f"`idro cases validate --cases {cb.directory}` says why")


def _console() -> Any:
    # Piped output is not cut to 80 columns: a table row stays one line for grep.
    return console(highlight=False, width=None if sys.stdout.isatty() else 200)


def context_summary(case: Case | CaseSummary) -> str:
    return ", ".join(f.value for f in case.context if f.value)


def cmd_list(args: argparse.Namespace) -> int:
    from rich.table import Table

    cb = _casebase(args)
    table = Table(title=f"{len(cb)} cases in {markup(cb.directory)}", title_justify="left")
    for col in ("id", "task category", "object", "state", "sub-tasks", "context"):
        table.add_column(
            col, no_wrap=col in ("id", "sub-tasks"), justify="right" if col == "sub-tasks" else "left"
        )
    for case in cb.summaries.values():  # what a row shows: no case is built
        table.add_row(  # cells are markup to Rich: a case's `[/]` must show, not stop the table
            markup(case.id),
            markup(case.task_category),
            markup(case.obj),
            markup(case.object_state),
            str(case.subtasks),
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
    known: dict[str, Any] = {}
    if args.paths:
        files, special = _expand(args.paths)
        # CASEREFs may point into a case base: --cases DIR's, or the user's if it exists already.
        base = directory if directory is not None else default_user_cases_dir()
        if base.is_dir():
            cb = CaseBase(base, taxonomy)
            mine = {p.resolve() for p in files}
            # What a CASEREF check reads of them (ids and CASEREFs): their summaries suffice.
            known = {cid: ref_view(s) for cid, s in cb.summaries.items()
                     if cb.path_of(cid).resolve() not in mine}
    else:
        if directory is None:
            directory = open_user_casebase(taxonomy=taxonomy).directory
        elif not directory.is_dir():
            raise IdroError(
                "the case base directory does not exist; give an existing --cases DIR", where=str(directory)
            )
        elif to_seed(directory):
            open_user_casebase(directory, taxonomy)  # seed or finish it, then check what it holds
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


def cmd_stats(args: argparse.Namespace) -> int:
    import json

    from engine.casebase.stats import case_stats, setting
    from engine.paths import rules_dir
    from engine.retain.ids import retain_rules
    from engine.retrieve import features, similarity
    from engine.retrieve.features import FeatureModel
    from engine.retrieve.similarity import Retriever
    from engine.understand.lexicon import Lexicon

    cb = _casebase(args)
    lexicon = Lexicon.load()
    model = FeatureModel.load(cb.directory, lexicon=lexicon)  # the base's own features.yaml, if any
    near_copy = float(retain_rules()["near_copy"])
    # Each task category's rows come from the index while none of its files changed.
    memo = cb.stats_memo(setting(model, near_copy, (similarity.__file__, features.__file__,
                                                    rules_dir() / "lexicon.yaml")))
    stats = case_stats(cb.summaries, lambda cases: Retriever.from_cases(cases, model, lexicon), model,
                       near_copy, memo)
    cb.save_stats()
    with _until_the_reader_leaves():
        if args.json:
            print(json.dumps(stats.to_json() | {"directory": str(cb.directory)}, ensure_ascii=False))
        else:
            _print_stats(stats, cb)
    for p in cb.problems:
        print(f"idro: skipped: {plain(p)}", file=sys.stderr)
    return 0


def _print_stats(stats: Any, cb: CaseBase) -> None:
    from rich.table import Table

    console = _console()
    origins = stats.by_origin()
    kinds = [o for o in origins if o != "updated"]
    t = Table(title=f"{len(stats.cases)} cases in {markup(cb.directory)}", title_justify="left")
    for col in ("task category", "cases", *kinds, "updated", "uses"):
        t.add_column(col, justify="left" if col == "task category" else "right")
    for cat, row in stats.by_category().items():
        t.add_row(markup(cat), *(str(row[k]) for k in ("cases", *kinds, "updated", "uses")))
    t.add_row("[bold]all[/]", str(len(stats.cases)), *(str(origins[k]) for k in (*kinds, "updated")),
              str(sum(c.uses for c in stats.cases)))
    console.print(t)

    if stats.growth:
        g = Table(title="growth: cases added and uses recorded (shipped and hand-written cases "
                  f"without a date: {len(stats.cases) - stats.dated})", title_justify="left")
        for col in ("when", "retained", "taught", "uses", "cases after"):
            g.add_column(col, justify="left" if col == "when" else "right")
        for d in stats.growth:
            g.add_row(d.date, str(d.retained), str(d.taught), str(d.uses), str(d.total))
        console.print(g)
    else:
        console.print("growth: no case added or used since the case base was seeded")

    summary = stats.distance_summary()
    if summary is None:
        console.print("nearest-neighbour distance: no task category has two cases")
    else:
        console.print("nearest-neighbour distance (each case to its nearest other case of the same task, "
                      "the retrieval's distance): " + ", ".join(f"{k} {v:.3f}" for k, v in summary.items()))
        h = Table(show_header=True, title_justify="left")
        h.add_column("distance")
        h.add_column("cases", justify="right")
        h.add_column("")
        top = max(n for _, _, n in stats.histogram()) or 1
        for a, b, n in stats.histogram():
            h.add_row(f"{a:.1f}–{b:.1f}", str(n), "█" * round(20 * n / top))
        console.print(h)
        close = Table(title="the closest pairs", title_justify="left")
        for col in ("case", "nearest of its task", "distance"):
            close.add_column(col, justify="right" if col == "distance" else "left")
        for c in stats.closest():
            close.add_row(markup(c.id), markup(c.nearest or ""), f"{c.distance:.3f}")
        console.print(close)
    if stats.near_copies:
        nc = Table(title=f"near-copies: {len(stats.near_copies)} pairs of a task closer than "
                   f"{stats.near_copy:g}", title_justify="left")
        for col in ("case", "near-copy", "distance"):
            nc.add_column(col, justify="right" if col == "distance" else "left")
        for p in stats.near_copies:
            nc.add_row(markup(p.a), markup(p.b), f"{p.distance:.3f}")
        console.print(nc)
    else:
        console.print(f"near-copies: none (no two cases of a task closer than {stats.near_copy:g})")
    alone = stats.alone()
    if alone:
        console.print("alone in their task category: " + markup(", ".join(alone)))

    used = stats.most_used()
    bands = ", ".join(f"{k}: {v}" for k, v in stats.uses_histogram().items())
    console.print(f"uses per case ({bands} cases)")
    if used:
        u = Table(title="the most used cases", title_justify="left")
        for col in ("case", "task category", "origin", "uses"):
            u.add_column(col, justify="right" if col == "uses" else "left")
        for c in used:
            u.add_row(markup(c.id), markup(c.category), c.origin, str(c.uses))
        console.print(u)
