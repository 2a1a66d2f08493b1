"""RTDL reader and writer: canonical round trips, the paper's Fig. 2 case, refused attacks."""

from __future__ import annotations

import string
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.errors import IdroError
from engine.rtdl.io import MAX_CASE_BYTES, MAX_DEPTH, parse_case, write_case
from engine.rtdl.model import (
    AdaptationRecord,
    AtomicAction,
    Case,
    ContextFeature,
    Provenance,
    Recovery,
    SubTask,
)

REPO = Path(__file__).resolve().parent.parent
SHIPPED = sorted((REPO / "cases").glob("*.xml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_case_round_trips_and_is_canonical(path: Path) -> None:
    case = parse_case(path)
    written = write_case(case)
    assert parse_case(written) == case
    assert written == path.read_bytes(), "shipped files are in canonical form (cases/*.xml: the seed library)"


def test_fig2_case_is_the_papers_bring_me_a_coke() -> None:
    case = parse_case(REPO / "cases" / "bring-glass-of-coke.xml")
    assert (case.task_category, case.obj, case.object_state, case.container) == (
        "Carrying",
        "coke",
        "glass",
        "glass",
    )
    assert {f.name: f.value for f in case.context} == {
        "Location": "bedroom",
        "Identity": "father",
        "Time": "01:00",
        "Target": "kitchen",
        "Noise": "calm",
    }
    steps = [
        (st.name, st.target, st.obj, [(a.name, a.value, a.on_failure) for a in st.actions])
        for st in case.subtasks
    ]
    r = Recovery
    assert steps == [
        (
            "Find_object",
            "kitchen",
            "coke",
            [("FindLocationFromKB", "coke", None), ("FindLocationFromVision", "far-field", None)],
        ),
        (
            "Move_to_location",
            "coke",
            "",
            [
                ("InvokePathPlanner", "coke", None),
                ("Navigation", "coke", None),
                ("FindLocationFromVision", "near-field", r("2.1", 2)),
            ],
        ),
        (
            "Grasp_object",
            "",
            "coke",
            [
                ("CalculateGraspType", "", None),
                ("InvokeArmMotionPlanner", "coke", None),
                ("MoveArm", "coke", None),
                ("PreshapeGripper", "", r("3.2", 2)),
                ("Grasp", "coke", None),
                ("StowArm", "", None),
            ],
        ),
        ("Find_object", "user", "", [("FindLocationFromKB", "user", None)]),
        (
            "Move_to_location",
            "user",
            "",
            [("InvokePathPlanner", "user", None), ("Navigation", "user", r("5.1", 2))],
        ),
        (
            "Handover_object",
            "user",
            "coke",
            [("IdentifyUser", "user", None), ("HandOver", "", None), ("StowArm", "", None)],
        ),
    ]


def test_writer_emits_counts_from_the_data_and_two_space_indentation() -> None:
    case = Case("c1", "Searching", subtasks=(SubTask(1, "Wait", actions=(AtomicAction(1, "Wait", "1"),)),))
    text = write_case(case).decode()
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n<CASE ID="c1">\n  <CTASKCATEGORY>')
    assert "<NUMST>1</NUMST>" in text and "<NUMAT>1</NUMAT>" in text
    assert '\n    <ATOMICACTION ID="1" NAME="Wait" VALUE="1"/>' in text


def test_caseref_subtask_needs_no_children() -> None:
    case = Case("parent", "Searching", subtasks=(SubTask(1, "Find_object", case_ref="child"),))
    text = write_case(case).decode()
    assert '<SUBTASK ID="1" NAME="Find_object" CASEREF="child"/>' in text
    assert parse_case(text) == case


def test_declared_count_that_differs_names_file_and_line() -> None:
    xml = '<CASE ID="x">\n<CTASKCATEGORY>Searching</CTASKCATEGORY>\n<NUMST>3</NUMST>\n</CASE>'
    with pytest.raises(IdroError, match=r"^x\.xml:3: NUMST says 3 but there are 0; set NUMST to 0$"):
        parse_case(xml, source="x.xml")


def test_malformed_xml_names_file_and_line() -> None:
    with pytest.raises(IdroError, match=r"^bad\.xml:2: .*fix the XML"):
        parse_case('<CASE ID="x">\n<CTASKCATEGORY>Oops</CASE>', source="bad.xml")


def test_unreadable_path_is_one_line_error(tmp_path: Path) -> None:
    with pytest.raises(IdroError, match="cannot read the case file"):
        parse_case(tmp_path / "missing.xml")


# ---- attacks ---------------------------------------------------------------------------------
SECRET = "top-secret-passwd-line"


def test_external_entity_is_refused(tmp_path: Path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text(SECRET)
    xml = (
        f'<?xml version="1.0"?>\n<!DOCTYPE CASE [<!ENTITY xxe SYSTEM "file://{secret}">]>\n'
        '<CASE ID="x"><CTASKCATEGORY>&xxe;</CTASKCATEGORY><NUMST>0</NUMST></CASE>'
    )
    with pytest.raises(IdroError, match=r"<string>:2: DOCTYPE declarations are refused") as info:
        parse_case(xml)
    assert SECRET not in str(info.value)


def test_billion_laughs_is_refused() -> None:
    lol = "".join(f'<!ENTITY lol{i} "{f"&lol{i - 1};" * 10}">' for i in range(1, 10))
    xml = (
        f'<?xml version="1.0"?>\n<!DOCTYPE CASE [<!ENTITY lol0 "lol">{lol}]>\n'
        '<CASE ID="x"><CTASKCATEGORY>&lol9;</CTASKCATEGORY><NUMST>0</NUMST></CASE>'
    )
    with pytest.raises(IdroError, match="entity-expansion"):
        parse_case(xml)


def test_external_dtd_is_refused() -> None:
    xml = (
        '<?xml version="1.0"?>\n<!DOCTYPE CASE SYSTEM "http://attacker.example/rtdl.dtd">\n'
        '<CASE ID="x"><CTASKCATEGORY>Searching</CTASKCATEGORY><NUMST>0</NUMST></CASE>'
    )
    with pytest.raises(IdroError, match="DOCTYPE declarations are refused"):
        parse_case(xml)


def test_doctype_hidden_by_utf16_encoding_is_refused() -> None:
    xml = '<?xml version="1.0" encoding="UTF-16"?>\n<!DOCTYPE CASE [<!ENTITY e "x">]>\n<CASE ID="x"/>'
    with pytest.raises(IdroError, match="refused"):
        parse_case(xml.encode("utf-16"))


def test_file_over_the_size_bound_is_refused_before_parsing(tmp_path: Path) -> None:
    big = tmp_path / "big.xml"
    pad = "<!-- " + "x" * MAX_CASE_BYTES + " -->"
    big.write_text(f'<CASE ID="x">{pad}<CTASKCATEGORY>Searching</CTASKCATEGORY><NUMST>0</NUMST></CASE>')
    with pytest.raises(
        IdroError, match=rf"^{big}:1: case file is \d+ bytes, over the {MAX_CASE_BYTES}-byte bound"
    ):
        parse_case(big)
    with pytest.raises(IdroError, match="byte bound"):
        parse_case(big.read_bytes())


def test_deep_nesting_is_refused() -> None:
    depth = MAX_DEPTH + 5
    xml = (
        '<CASE ID="x"><CTASKCATEGORY>Searching</CTASKCATEGORY><NUMST>0</NUMST>'
        + "<a>" * depth
        + "</a>" * depth
    )
    with pytest.raises(IdroError, match=f"nested deeper than {MAX_DEPTH} levels"):
        parse_case(xml + "</CASE>")


def test_very_deep_nesting_is_refused_by_the_parser_itself() -> None:
    xml = '<CASE ID="x">' + "<a>" * 100_000 + "</a>" * 100_000 + "</CASE>"
    with pytest.raises(IdroError):
        parse_case(xml)


# ---- generated cases round-trip ----------------------------------------------------------------
_word = st.text(string.ascii_lowercase + "_:-", min_size=1, max_size=12).filter(lambda s: s.strip() == s)
_text = st.text(
    st.characters(blacklist_categories=("Cs", "Cc"), blacklist_characters="\x00"), max_size=20
).map(str.strip)
_name = st.from_regex(r"[A-Z][A-Za-z_]{0,14}", fullmatch=True)
_value = st.text(st.characters(blacklist_categories=("Cs", "Cc")), max_size=15)


@st.composite
def cases(draw: st.DrawFn) -> Case:
    subtasks = []
    n_sub = draw(st.integers(0, 5))
    for sid in range(1, n_sub + 1):
        if draw(st.booleans()) and sid > 1:
            subtasks.append(
                SubTask(
                    sid, draw(_name), case_ref=draw(st.from_regex(r"[a-z][a-z0-9-]{0,10}", fullmatch=True))
                )
            )
            continue
        actions = []
        for aid in range(1, draw(st.integers(0, 5)) + 1):
            rec = None
            if draw(st.booleans()):
                rec = Recovery(
                    f"{draw(st.integers(1, sid))}.{draw(st.integers(1, 9))}", draw(st.integers(0, 5))
                )
            actions.append(AtomicAction(aid, draw(_name), draw(_value), rec))
        subtasks.append(SubTask(sid, draw(_name), draw(_text), draw(_text), tuple(actions)))
    context = tuple(
        ContextFeature(
            draw(_name), draw(st.sampled_from(["string", "float", "integer", "boolean", "time"])), draw(_text)
        )
        for _ in range(draw(st.integers(0, 6)))
    )
    provenance = Provenance(
        source=draw(st.sampled_from(["hand-written", "taught", "derived"])),
        derived_from=draw(st.none() | st.from_regex(r"[a-z][a-z0-9-]{0,10}", fullmatch=True)),
        created=draw(st.none() | st.just("2026-12-13T20:30:00+00:00")),
        adaptations=tuple(
            AdaptationRecord(draw(_word), draw(_word), draw(_text)) for _ in range(draw(st.integers(0, 3)))
        ),
    )
    return Case(
        id=draw(st.from_regex(r"[a-z0-9][a-z0-9._-]{0,30}", fullmatch=True)),
        task_category=draw(_name),
        obj=draw(_text),
        object_state=draw(_text),
        container=draw(_text),
        context=context,
        subtasks=tuple(subtasks),
        provenance=provenance,
        description=draw(_text),
    )


@settings(max_examples=150, deadline=None)
@given(cases())
def test_generated_cases_round_trip(case: Case) -> None:
    written = write_case(case)
    again = parse_case(written)
    assert again == case
    assert write_case(again) == written
