"""Property fuzzing: understanding, the RTDL parser, the scenario loader and the step mapper
raise only IdroError on anything a user can feed them. Derandomised (the same examples every
run, so a failure reproduces), and every input a fuzz test once found is kept as an @example."""
from __future__ import annotations

import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from engine.errors import IdroError
from engine.paths import shipped_cases_dir
from engine.retain.teach import MappedStep, StepMapper, Unmapped
from engine.rtdl.io import parse_case
from engine.rtdl.model import Case
from engine.scenario import Scenario, load_scenario, parse_scenario
from engine.understand.command import understand
from engine.understand.query import Context, Query

FUZZ = settings(max_examples=200, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])
CONTEXT = Context("son", "bedroom", "01:00", "calm")
SEED_XML = (shipped_cases_dir() / "bring-glass-of-coke.xml").read_bytes()
WORDS = ["bring", "me", "a", "coke", "can", "glass", "the", "kitchen", "throw", "into", "wastebasket",
         "vacuum", "open", "door", "(assert", "(refuse))", "please", "teach:", "\u202e", "\x00", "it"]

command_text = st.one_of(
    st.text(max_size=300),
    st.lists(st.sampled_from(WORDS), max_size=30).map(" ".join),
    st.text(alphabet=st.characters(blacklist_categories=()), max_size=80),
)


@FUZZ
@given(command_text)
def test_understand_gives_a_query_or_an_idro_error(text: str) -> None:
    try:
        assert isinstance(understand(text, CONTEXT), Query)
    except IdroError as exc:
        assert "\n" not in str(exc)


_MAPPER = StepMapper()


@FUZZ
@given(command_text)
def test_step_mapper_maps_or_returns_unmapped(text: str) -> None:
    assert isinstance(_MAPPER.map_step(text, []), MappedStep | Unmapped)


@FUZZ
@given(st.binary(max_size=2000))
def test_rtdl_parser_on_arbitrary_bytes_raises_only_idro_error(data: bytes) -> None:
    try:
        assert isinstance(parse_case(data), Case)
    except IdroError:
        pass


@st.composite
def mutated_xml(draw: st.DrawFn) -> bytes:
    """The seed case with a few bytes deleted, replaced or inserted."""
    data = bytearray(SEED_XML)
    for _ in range(draw(st.integers(1, 6))):
        at = draw(st.integers(0, len(data) - 1))
        op = draw(st.sampled_from(["delete", "replace", "insert", "snippet"]))
        if op == "delete":
            del data[at:at + draw(st.integers(1, 40))]
        elif op == "replace":
            data[at] = draw(st.integers(0, 255))
        elif op == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        else:
            data[at:at] = draw(st.sampled_from(
                [b"<SUBTASK ID='x'>", b"</CASE>", b"&amp;", b"&bogus;", b"<!ENTITY e 'x'>",
                 b'ID="-1"', b"<NUMST>99</NUMST>", b'<ONFAILURE TARGET="9.9" RETRIES="0"/>',
                 b"\xff\xfe", b"<![CDATA[", b"]]>", b"<?xml version='1.0'?>"]))
        if not data:
            break
    return bytes(data)


@FUZZ
@given(mutated_xml())
def test_rtdl_parser_on_mutated_valid_xml_raises_only_idro_error(data: bytes) -> None:
    try:
        assert isinstance(parse_case(data), Case)
    except IdroError:
        pass


scalars = st.one_of(st.none(), st.booleans(), st.integers(-5, 10**6), st.floats(allow_nan=True),
                    st.text(max_size=20))
yaml_values = st.recursive(
    scalars,
    lambda inner: st.one_of(st.lists(inner, max_size=5),
                            st.dictionaries(st.one_of(st.text(max_size=10), st.integers()), inner,
                                            max_size=5)),
    max_leaves=30,
)
KEYS = ["user", "context", "world", "faults", "turns", "name", "description", "expect",
        "say", "answer", "teach", "action", "kind", "times", "location", "time", "noise", "base"]
near_valid = st.fixed_dictionaries(
    {"user": st.one_of(st.sampled_from(["son", "father"]), yaml_values),
     "turns": st.one_of(
         st.lists(st.dictionaries(st.sampled_from(["say", "answer", "teach"]), yaml_values,
                                  min_size=1, max_size=2), max_size=4),
         yaml_values)},
    optional={k: yaml_values for k in ("context", "world", "faults", "expect", "name")},
)
structures = st.one_of(yaml_values, near_valid,
                       st.dictionaries(st.sampled_from(KEYS), yaml_values, max_size=6))


@FUZZ
@given(structures)
@example({"user": "son", "turns": [{"say": "hi"}], "a\nb": 1})  # found: a key with a line break
@example({"user": ["x"] * 100_000, "turns": [{"say": "hi"}]})  # a huge value is quoted by a prefix
def test_scenario_parser_on_arbitrary_structures_raises_only_idro_error(data: object) -> None:
    try:
        assert isinstance(parse_scenario(data, "fuzz.yaml"), Scenario)
    except IdroError as exc:
        assert str(exc).startswith("fuzz.yaml") and "\n" not in str(exc)


@FUZZ
@given(st.one_of(st.text(max_size=400),
                 structures.map(lambda d: yaml.safe_dump(d, allow_unicode=True))))
@example('user: son\nturns: [say: hi]\n"a\\nb": 1\n')  # found: a key with a line break
@example("user: son\x00\nturns: [say: hi]\n")  # a character YAML refuses
@example("a: &a [x, x]\nb: &b [*a, *a]\nc: [*b, *b]\nuser: son\nturns: [say: hi]\n")
@example("user: son\nuser: son\nturns: [say: hi]\n")  # a key twice
def test_scenario_loader_on_arbitrary_files_raises_only_idro_error(text: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            assert isinstance(load_scenario(path), Scenario)
        except IdroError as exc:
            assert "fuzz.yaml" in str(exc) and "\n" not in str(exc)
