"""Report every problem of RTDL case files: the XSD, counts, taxonomy names, recovery routes,
context feature types, and across a case base: duplicate ids, dangling or cyclic CASEREFs.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from lxml import etree

from engine.clock import is_hhmm
from engine.errors import IdroError
from engine.files import read_regular
from engine.rtdl.io import MAX_CASE_BYTES, case_from_tree, parse_tree, read_bytes, write_case
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy

SCHEMA_PATH = Path(__file__).resolve().parent / "schema" / "rtdl.xsd"
_BOOLEAN = frozenset({"true", "false"})
#: The most a recovery route (ONFAILURE RETRIES) may retry (docs/architecture.md, Recovery routes).
MAX_RETRIES = 10


@dataclass(frozen=True, order=True)
class Problem:
    file: str
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.message}"


@cache
def schema() -> etree.XMLSchema:
    """The compiled RTDL schema (compiled once per process)."""
    return etree.XMLSchema(etree.parse(str(SCHEMA_PATH)))


def problem_from_error(exc: IdroError, fallback: str) -> Problem:
    where = exc.where or fallback
    message = str(exc).removeprefix(f"{where}: ")
    file, _, line = where.rpartition(":")
    if file and line.isdigit():
        return Problem(file, int(line), message)
    return Problem(where, 0, message)


def _int(text: str | None) -> int | None:
    try:
        return int((text or "").strip())
    except ValueError:
        return None


def _line(el: etree._Element) -> int:
    return el.sourceline or 1


def validate_tree(tree: etree._ElementTree, source: str, taxonomy: Taxonomy | None = None) -> list[Problem]:
    """Every problem in one parsed case; [] when it is valid."""
    taxonomy = taxonomy or Taxonomy.load()
    problems: list[Problem] = []

    def report(el: etree._Element, message: str) -> None:
        problems.append(Problem(source, _line(el), message))

    xsd = schema()
    if not xsd.validate(tree):
        for err in xsd.error_log:
            problems.append(
                Problem(source, err.line or 1, f"{err.message} (RTDL schema: engine/rtdl/schema/rtdl.xsd)")
            )
    root = tree.getroot()
    if root.tag != "CASE":
        return problems

    for f in root.iterfind("CONTEXTINFORMATION/FEATURE"):
        _check_feature(f, report)

    subtasks = root.findall("SUBTASK")
    _check_count(root, "NUMST", len(subtasks), report)
    order = _check_steps(subtasks, taxonomy, report)
    _check_routes(subtasks, order, report)
    return problems


def _check_steps(subtasks: list[etree._Element], taxonomy: Taxonomy, report) -> dict[tuple[int, int], int]:
    """Sub-task and atomic-action ids, names and counts; (sub-task id, action id) -> position."""
    order: dict[tuple[int, int], int] = {}  # (sub-task id, action id) -> position in the plan
    seen_st: set[int] = set()
    for st in subtasks:
        sid = _int(st.get("ID"))
        name = st.get("NAME") or ""
        if sid is not None:
            if sid in seen_st:
                report(st, f"sub-task ID {sid} is used twice; number sub-tasks 1, 2, 3, ...")
            seen_st.add(sid)
        if name and not taxonomy.is_subtask(name):
            report(st, f"sub-task {name!r} is not in the taxonomy; use one of {', '.join(taxonomy.subtasks)}")
        actions = st.findall("ATOMICACTION")
        if st.get("CASEREF") is None and st.find("NUMAT") is None:
            report(st, f"sub-task {sid} has no NUMAT; add <NUMAT>{len(actions)}</NUMAT>")
        _check_count(st, "NUMAT", len(actions), report)
        seen_aa: set[int] = set()
        for aa in actions:
            aid = _int(aa.get("ID"))
            aname = aa.get("NAME") or ""
            if aid is not None:
                if aid in seen_aa:
                    report(
                        aa,
                        f"atomic action ID {aid} is used twice in sub-task {sid}; number them 1, 2, 3, ...",
                    )
                seen_aa.add(aid)
                if sid is not None:
                    order.setdefault((sid, aid), len(order))
            if aname and not taxonomy.is_action(aname):
                report(
                    aa,
                    f"atomic action {aname!r} is not in the taxonomy (rules/taxonomy.yaml); "
                    "fix the NAME or add it there",
                )

    return order


def _check_routes(subtasks: list[etree._Element], order: dict[tuple[int, int], int], report) -> None:
    """Each recovery route goes back to an action of this case, within the retry bound."""
    for st in subtasks:
        sid = _int(st.get("ID"))
        for aa in st.findall("ATOMICACTION"):
            of = aa.find("ONFAILURE")
            if of is None or sid is None:
                continue
            here = order.get((sid, _int(aa.get("ID")) or 0))
            retries = _int(of.get("RETRIES"))
            if retries is not None and retries > MAX_RETRIES:
                report(of, f"RETRIES {retries} is over the bound of {MAX_RETRIES}; a route retried more "
                           "often than that is a loop, not a recovery: lower it")
            target = of.get("TARGET") or ""
            s, _, a = target.partition(".")
            key = (_int(s), _int(a))
            there = order.get(key) if None not in key else None  # type: ignore[arg-type]
            if there is None:
                report(
                    of,
                    f"recovery target {target!r} is not an atomic action of this case; "
                    "use SUBTASK.ACTION of an earlier step",
                )
            elif here is not None and there > here:
                report(
                    of,
                    f"recovery target {target!r} points forward; "
                    "a route must go back to this or an earlier action",
                )


def _check_count(parent: etree._Element, tag: str, real: int, report) -> None:
    el = parent.find(tag)
    if el is None:
        return
    declared = _int(el.text)
    if declared is not None and declared != real:
        report(el, f"{tag} says {declared} but there are {real}; set {tag} to {real}")


def _check_feature(f: etree._Element, report) -> None:
    kind, value, name = f.get("TYPE"), (f.text or "").strip(), f.get("NAME")
    ok = True
    if kind == "time":
        ok = is_hhmm(value, two_digit_hour=True)
    elif kind == "integer":
        ok = _int(value) is not None
    elif kind == "float":
        try:
            float(value)
        except ValueError:
            ok = False
    elif kind == "boolean":
        ok = value.lower() in _BOOLEAN
    if not ok:
        hint = {"time": "HH:MM, 24 h", "boolean": "true or false"}.get(kind or "", f"a valid {kind}")
        report(f, f"feature {name} has TYPE {kind} but value {value!r}; write {hint}")


def check_file(
    path: Path, taxonomy: Taxonomy | None = None, *, follow: bool = True
) -> tuple[Case | None, list[Problem]]:
    """Parse and validate one file: (the case, []) when valid, else (None, every problem).
    Only a regular file is read; `follow=False` refuses a symbolic link too."""
    source = str(path)
    try:
        raw, source = read_bytes(path, source, follow=follow)
        tree = parse_tree(raw, source)
    except IdroError as exc:
        return None, [problem_from_error(exc, source)]
    problems = validate_tree(tree, source, taxonomy)
    if problems:
        return None, problems
    try:
        return case_from_tree(tree, source), []
    except IdroError as exc:  # the schema should catch all of these; kept so nothing slips through
        return None, [problem_from_error(exc, source)]


def validate_file(path: Path | str, taxonomy: Taxonomy | None = None) -> list[Problem]:
    """Every problem in one case file (CASEREFs are checked by validate_casebase)."""
    return check_file(Path(path), taxonomy)[1]


def validate_case(
    case: Case,
    cases: Mapping[str, Case] | None = None,
    taxonomy: Taxonomy | None = None,
    *,
    source: str | None = None,
) -> list[Problem]:
    """Every problem of an in-memory case, as it would be written to disk; with `cases`
    (a case base's cases) its CASEREFs must resolve there without forming a cycle."""
    source = source or f"{case.id}.xml"
    try:
        tree = parse_tree(write_case(case), source)
    except IdroError as exc:
        return [problem_from_error(exc, source)]
    problems = validate_tree(tree, source, taxonomy)
    if cases is not None:
        others = {cid: c for cid, c in cases.items() if cid != case.id}
        problems += validate_casebase([(case, source)], also_known=others)
    return problems


def _line_of(path: str, needle: str) -> int:
    try:
        text = read_regular(path, limit=MAX_CASE_BYTES, what="the case file").decode("utf-8")
    except (IdroError, UnicodeDecodeError):
        return 1
    for n, line in enumerate(text.splitlines(), 1):
        if needle in line:
            return n
    return 1


def validate_casebase(
    cases_with_paths: Iterable[tuple[Case, Path | str]], *, also_known: Mapping[str, Case] | None = None
) -> list[Problem]:
    """Problems between cases: duplicate ids (every file with the id: none keeps it), CASEREFs that do not
    resolve (to these cases or `also_known`) or that form a cycle. A case that refers to an
    invalid case is invalid too, so this repeats until no new problem appears."""
    remaining = [(case, str(path)) for case, path in cases_with_paths]
    problems: list[Problem] = []
    invalid: set[str] = set()
    while True:
        found = _casebase_pass(remaining, also_known=also_known, invalid=invalid)
        if not found:
            return problems
        problems.extend(found)
        bad = {p.file for p in found}
        invalid |= {c.id for c, p in remaining if p in bad}
        remaining = [(c, p) for c, p in remaining if p not in bad]


def _casebase_pass(
    cases_with_paths: Iterable[tuple[Case, Path | str]],
    *,
    also_known: Mapping[str, Case] | None,
    invalid: set[str],
) -> list[Problem]:
    problems: list[Problem] = []
    by_id: dict[str, list[tuple[Case, str]]] = {}
    for case, path in cases_with_paths:
        by_id.setdefault(case.id, []).append((case, str(path)))
    first: dict[str, tuple[Case, str]] = {}
    for cid, group in by_id.items():
        if len(group) == 1:
            first[cid] = group[0]
            continue
        # Neither file wins: which one would depends on the order of file names, so a planted
        # file could shadow a shipped case.
        invalid = invalid | {cid}
        for _, path in group:
            others = ", ".join(p for _, p in group if p != path)
            problems.append(
                Problem(
                    path,
                    _line_of(path, "<CASE"),
                    f"duplicate case ID {cid!r} (also in {others}); rename one: neither is used until then",
                )
            )

    known: dict[str, Case] = dict(also_known or {})
    known.update((cid, c) for cid, (c, _) in first.items())
    for case, path in first.values():
        for st in case.subtasks:
            if st.case_ref and st.case_ref not in known:
                why = (
                    "which is invalid (see its problems)"
                    if st.case_ref in invalid
                    else "which is not in the case base; add it or fix CASEREF"
                )
                problems.append(
                    Problem(
                        path,
                        _line_of(path, f'CASEREF="{st.case_ref}"'),
                        f"sub-task {st.id} refers to case {st.case_ref!r}, {why}",
                    )
                )

    for cycle in _cycles(known):
        for cid in cycle:
            if cid in first:
                _, path = first[cid]
                chain = " -> ".join([*cycle[cycle.index(cid) :], *cycle[: cycle.index(cid)], cid])
                problems.append(Problem(path, _line_of(path, "CASEREF="), f"CASEREF cycle {chain}; break it"))
    return problems


def _cycles(cases: Mapping[str, Case]) -> list[list[str]]:
    """Each CASEREF cycle once, as the list of case ids on it."""
    edges = {cid: [st.case_ref for st in c.subtasks if st.case_ref in cases] for cid, c in cases.items()}
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    found: list[list[str]] = []
    for start in sorted(edges):
        if state.get(start):
            continue
        stack: list[tuple[str, int]] = [(start, 0)]
        path: list[str] = []
        while stack:
            node, i = stack.pop()
            if i == 0:
                state[node] = 1
                path.append(node)
            nexts = edges[node]
            if i < len(nexts):
                stack.append((node, i + 1))
                nxt = nexts[i]
                if state.get(nxt) == 1:
                    found.append(path[path.index(nxt) :])
                elif not state.get(nxt):
                    stack.append((nxt, 0))
            else:
                state[node] = 2
                path.pop()
    return found
