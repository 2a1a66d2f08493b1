"""RTDL on disk: a hardened XML reader and the canonical writer for `engine.rtdl.model.Case`.

The reader refuses what an attacker could put in a case file (a DOCTYPE, entities, an
external DTD, a huge or deeply nested document) before building any value object. The
writer emits one canonical form, so parse -> write -> parse gives an equal `Case`.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path

from lxml import etree

from engine.errors import IdroError
from engine.files import read_regular
from engine.rtdl.model import (
    AdaptationRecord,
    AtomicAction,
    Case,
    ContextFeature,
    Provenance,
    Recovery,
    SubTask,
    Use,
)

#: Case files larger than this are refused before parsing (the biggest seed case is ~3 KiB).
MAX_CASE_BYTES = 256 * 1024
#: Elements nested deeper than this are refused (RTDL itself needs 4: CASE/SUBTASK/ATOMICACTION/ONFAILURE).
MAX_DEPTH = 12

_DECLARATION = re.compile(rb"<!(DOCTYPE|ENTITY)", re.IGNORECASE)


def _parser() -> etree.XMLParser:
    return etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        dtd_validation=False,
        huge_tree=False,
        remove_blank_text=True,
    )


def read_bytes(data: bytes | str | Path, source: str, *, follow: bool = True) -> tuple[bytes, str]:
    """The raw bytes of a case and the name to report problems under; refuses oversize input,
    and a path that is not a regular file (a FIFO, a device: never read, never waited on).
    `follow=False` refuses a symbolic link too (a file found in a case base)."""
    if isinstance(data, Path):
        source = str(data) if source == "<string>" else source
        try:
            st = os.stat(data, follow_symlinks=follow)
        except OSError:
            st = None  # read_regular says why
        if st is not None and stat.S_ISREG(st.st_mode) and st.st_size > MAX_CASE_BYTES:
            raise IdroError(_too_big(st.st_size), where=f"{source}:1")
        try:
            raw = read_regular(data, limit=MAX_CASE_BYTES, what="the case file", follow=follow)
        except IdroError as exc:
            message = str(exc).removeprefix(f"{exc.where}: ")
            raise IdroError(message, where=source) from None
    elif isinstance(data, str):
        raw = data.encode("utf-8")
    else:
        raw = bytes(data)
    if len(raw) > MAX_CASE_BYTES:
        raise IdroError(_too_big(len(raw)), where=f"{source}:1")
    return raw, source


def _too_big(size: int) -> str:
    return (
        f"case file is {size} bytes, over the {MAX_CASE_BYTES}-byte bound; split it into sub-cases (CASEREF)"
    )


def parse_tree(raw: bytes, source: str) -> etree._ElementTree:
    """Parse RTDL bytes with the hardened parser; IdroError "file:line: message" on refusal."""
    m = _DECLARATION.search(raw)
    if m:
        line = raw.count(b"\n", 0, m.start()) + 1
        raise IdroError(_no_dtd(m.group(1).decode().upper()), where=f"{source}:{line}")
    try:
        tree = etree.ElementTree(etree.fromstring(raw, _parser()))
    except etree.XMLSyntaxError as exc:
        line = exc.lineno or 1
        msg = exc.msg.split(f", line {line}")[0] if exc.msg else "not well-formed XML"
        raise IdroError(f"{msg}; fix the XML", where=f"{source}:{line}") from exc
    # Belt and braces: a declaration hidden by a non-UTF-8 encoding still shows up here.
    if tree.docinfo.doctype or tree.docinfo.internalDTD is not None:
        raise IdroError(_no_dtd("DOCTYPE"), where=f"{source}:1")
    for el in tree.getroot().iter():
        if isinstance(el, etree._Entity):
            raise IdroError(_no_dtd("ENTITY"), where=f"{source}:{el.sourceline or 1}")
    _check_depth(tree.getroot(), source)
    return tree


def _no_dtd(kind: str) -> str:
    return (
        f"{kind} declarations are refused in case files (no DTDs or entities: they allow "
        "external-file and entity-expansion attacks); remove it"
    )


_TOO_DEEP = etree.XPath("/*" + "/*" * MAX_DEPTH)  # any element below the bound


def _check_depth(root: etree._Element, source: str) -> None:
    deep = _TOO_DEEP(root)
    if deep:
        raise IdroError(
            f"elements nested deeper than {MAX_DEPTH} levels; RTDL needs at most 4",
            where=f"{source}:{deep[0].sourceline or 1}",
        )


def parse_case(data: bytes | str | Path, *, source: str = "<string>") -> Case:
    """Read one RTDL case (bytes, XML text or a file path); IdroError "file:line: message".

    Only structure is checked here (what building a Case needs, and the declared counts);
    engine.rtdl.validate reports every problem of a file, against the schema and the taxonomy.
    """
    raw, source = read_bytes(data, source)
    return case_from_tree(parse_tree(raw, source), source)


def _text(parent: etree._Element, tag: str) -> str:
    el = parent.find(tag)
    return (el.text or "").strip() if el is not None else ""


def _int(el: etree._Element, value: str | None, what: str, source: str, *, minimum: int = 1) -> int:
    try:
        n = int((value or "").strip())
    except ValueError:
        n = minimum - 1
    if n < minimum:
        raise IdroError(
            f"{what} must be an integer >= {minimum}, not {value!r}", where=f"{source}:{el.sourceline or 1}"
        )
    return n


def _count(parent: etree._Element, tag: str, real: int, source: str) -> None:
    el = parent.find(tag)
    if el is None:
        return
    declared = _int(el, el.text, tag, source, minimum=0)
    if declared != real:
        raise IdroError(
            f"{tag} says {declared} but there are {real}; set {tag} to {real}",
            where=f"{source}:{el.sourceline or 1}",
        )


def case_from_tree(tree: etree._ElementTree, source: str) -> Case:
    """Build a Case from a parsed RTDL tree; IdroError at the first structural problem."""
    root = tree.getroot()

    def where(el: etree._Element) -> str:
        return f"{source}:{el.sourceline or 1}"

    if root.tag != "CASE":
        raise IdroError(f"the root element is <{root.tag}>, expected <CASE>", where=where(root))
    case_id = (root.get("ID") or "").strip()
    if not case_id:
        raise IdroError("<CASE> needs an ID attribute", where=where(root))
    category = _text(root, "CTASKCATEGORY")
    if not category:
        raise IdroError("<CASE> needs a CTASKCATEGORY (e.g. Carrying)", where=where(root))

    context = []
    ctx = root.find("CONTEXTINFORMATION")
    for f in ctx.findall("FEATURE") if ctx is not None else ():
        name = (f.get("NAME") or "").strip()
        if not name:
            raise IdroError("<FEATURE> needs a NAME attribute", where=where(f))
        context.append(
            ContextFeature(name=name, type=(f.get("TYPE") or "string").strip(), value=(f.text or "").strip())
        )

    subtasks = [_subtask(st, source) for st in root.findall("SUBTASK")]
    _count(root, "NUMST", len(subtasks), source)

    provenance = _provenance(root.find("PROVENANCE"), source)

    return Case(
        id=case_id,
        task_category=category,
        obj=_text(root, "CHANDLINGOBJECT"),
        object_state=_text(root, "COBJECTSTATE"),
        container=_text(root, "CONTAINER"),
        context=tuple(context),
        subtasks=tuple(subtasks),
        provenance=provenance,
        description=_text(root, "DESCRIPTION"),
    )


def _where(el: etree._Element, source: str) -> str:
    return f"{source}:{el.sourceline or 1}"


def _subtask(st: etree._Element, source: str) -> SubTask:
    def where(el: etree._Element) -> str:
        return _where(el, source)

    actions = []
    for aa in st.findall("ATOMICACTION"):
        on_failure = None
        of = aa.find("ONFAILURE")
        if of is not None:
            retries = of.get("RETRIES")
            on_failure = Recovery(
                target=(of.get("TARGET") or "").strip(),
                retries=1 if retries is None else _int(of, retries, "RETRIES", source, minimum=0),
            )
        name = (aa.get("NAME") or "").strip()
        if not name:
            raise IdroError("<ATOMICACTION> needs a NAME attribute", where=where(aa))
        actions.append(
            AtomicAction(
                id=_int(aa, aa.get("ID"), "ATOMICACTION ID", source),
                name=name,
                value=aa.get("VALUE") or "",
                on_failure=on_failure,
            )
        )
    _count(st, "NUMAT", len(actions), source)
    name = (st.get("NAME") or "").strip()
    if not name:
        raise IdroError("<SUBTASK> needs a NAME attribute", where=where(st))
    return SubTask(
        id=_int(st, st.get("ID"), "SUBTASK ID", source),
        name=name,
        target=_text(st, "STARGET"),
        obj=_text(st, "SHOBJECT"),
        actions=tuple(actions),
        case_ref=(st.get("CASEREF") or "").strip() or None,
    )


def _provenance(prov: etree._Element | None, source: str) -> Provenance:
    if prov is None:
        return Provenance()
    return Provenance(
        source=(prov.get("SOURCE") or "hand-written").strip(),
        derived_from=prov.get("DERIVEDFROM") or None,
        created=prov.get("CREATED") or None,
        adaptations=tuple(
            AdaptationRecord(
                model=a.get("MODEL") or "", rule=a.get("RULE") or "", change=(a.text or "").strip()
            )
            for a in prov.findall("ADAPTATION")
        ),
        uses=tuple(
            Use(when=u.get("WHEN") or "", user=u.get("USER") or "", location=u.get("LOCATION") or "",
                time=u.get("TIME") or "", outcome=u.get("OUTCOME") or "success",
                command=u.get("COMMAND") or "")
            for u in prov.findall("USE")
        ),
        use_count=_int(prov, prov.get("USES"), "USES", source, minimum=0) if prov.get("USES") else 0,
    )


def case_to_element(case: Case) -> etree._Element:
    """The canonical RTDL element tree of a case (fixed element order; counts from the data)."""
    E = etree.SubElement
    root = etree.Element("CASE", ID=case.id)
    if case.description:
        E(root, "DESCRIPTION").text = case.description
    E(root, "CTASKCATEGORY").text = case.task_category
    E(root, "CHANDLINGOBJECT").text = case.obj
    E(root, "COBJECTSTATE").text = case.object_state
    E(root, "CONTAINER").text = case.container
    ctx = E(root, "CONTEXTINFORMATION")
    for f in case.context:
        E(ctx, "FEATURE", NAME=f.name, TYPE=f.type).text = f.value
    p = case.provenance
    prov = E(root, "PROVENANCE", SOURCE=p.source)
    if p.derived_from:
        prov.set("DERIVEDFROM", p.derived_from)
    if p.created:
        prov.set("CREATED", p.created)
    for a in p.adaptations:
        E(prov, "ADAPTATION", MODEL=a.model, RULE=a.rule).text = a.change
    if p.use_count:
        prov.set("USES", str(p.use_count))
    for u in p.uses:
        attrs = {"WHEN": u.when, "USER": u.user, "LOCATION": u.location, "TIME": u.time,
                 "OUTCOME": u.outcome, "COMMAND": u.command}
        E(prov, "USE", **{k: v for k, v in attrs.items() if v})
    E(root, "NUMST").text = str(len(case.subtasks))
    for st in case.subtasks:
        sub = E(root, "SUBTASK", ID=str(st.id), NAME=st.name)
        if st.case_ref:
            sub.set("CASEREF", st.case_ref)
            if not (st.target or st.obj or st.actions):
                continue
        E(sub, "STARGET").text = st.target
        E(sub, "SHOBJECT").text = st.obj
        E(sub, "NUMAT").text = str(len(st.actions))
        for aa in st.actions:
            act = E(sub, "ATOMICACTION", ID=str(aa.id), NAME=aa.name, VALUE=aa.value)
            if aa.on_failure is not None:
                E(act, "ONFAILURE", TARGET=aa.on_failure.target, RETRIES=str(aa.on_failure.retries))
    return root


def write_case(case: Case) -> bytes:
    """Canonical RTDL bytes: UTF-8 with an XML declaration, 2-space indentation."""
    root = case_to_element(case)
    for el in root.iter():
        if el.text == "":
            el.text = None  # <SHOBJECT/>, not <SHOBJECT></SHOBJECT>
    etree.indent(root, space="  ")
    body = etree.tostring(root, encoding="UTF-8", xml_declaration=False)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + body + b"\n"
