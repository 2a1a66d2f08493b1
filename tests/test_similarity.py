"""Retrieval: the feature model, local/global distances and the column index (Fig. 4)."""
from __future__ import annotations

import dataclasses
import math
import random
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.errors import IdroError
from engine.retrieve.features import FeatureModel, local_distance, parse_time, time_distance
from engine.retrieve.similarity import Retriever, global_distance
from engine.rtdl.model import Case, ContextFeature
from engine.understand.lexicon import Lexicon

REPO = Path(__file__).resolve().parent.parent
FIG4_QUERY = {
    "Location": "bedroom", "Identity": "father", "Time": "12:00 AM", "TaskCategory": "Carrying",
    "Target": "kitchen", "Object": "coke", "State": "can", "Noise": "calm",
}


def make_case(case_id: str, category: str = "Carrying", obj: str = "coke", state: str = "glass",
              **context: str) -> Case:
    ctx = {"Location": "bedroom", "Identity": "father", "Time": "01:00", "Target": "kitchen",
           "Noise": "calm"} | context
    return Case(case_id, category, obj, state, context=tuple(
        ContextFeature(k, "time" if k == "Time" else "string", v) for k, v in ctx.items() if v))


def fig4_hand_distance() -> float:
    """Fig. 4 by hand from cases/features.yaml: only Time (1 h of 12) and State (can~glass) differ."""
    data = yaml.safe_load((REPO / "cases" / "features.yaml").read_text())
    feats = {f["name"]: f for f in data["features"]}
    w = {name: float(f["weight"]) for name, f in feats.items()}
    can_glass = next(d for a, b, d in feats["State"]["similar"] if {a, b} == {"can", "glass"})
    hours = parse_time(feats["Time"]["range"]) / 60
    d_time = 1 / hours
    return math.sqrt((w["Time"] * d_time**2 + w["State"] * can_glass**2) / sum(w.values()))


def test_fig4_query_retrieves_the_glass_of_coke_case_first_from_the_shipped_library(case_dir):
    from engine.casebase.store import CaseBase

    retriever = Retriever().attach(CaseBase(case_dir))
    assert len(retriever) >= 40
    best = retriever.retrieve(FIG4_QUERY, k=3)
    assert best[0].case_id == "bring-glass-of-coke"
    assert best[0].distance == pytest.approx(fig4_hand_distance(), abs=1e-12)
    assert best[0].distance < best[1].distance
    assert best[0].features["State"].case == "glass" and best[0].features["Time"].query == "00:00"


def test_fig4_distance_on_a_case_built_in_the_test():
    retriever = Retriever.from_cases([make_case("bring-glass-of-coke"),
                                      make_case("bring-cup", obj="cup", state="", Location="kitchen")])
    m = retriever.retrieve(FIG4_QUERY, k=1)[0]
    assert m.case_id == "bring-glass-of-coke"
    assert m.distance == pytest.approx(fig4_hand_distance(), abs=1e-12)
    e = m.features["State"]
    assert (e.query, e.case, e.contribution) == ("can", "glass", pytest.approx(e.weight * e.distance**2))


def test_time_of_day_is_cyclic_and_normalised_by_twelve_hours():
    assert time_distance(parse_time("23:30"), parse_time("00:30"), 720) == pytest.approx(1 / 12)
    assert parse_time("12:00 AM") == 0 and parse_time("1:00 am") == 60 and parse_time("12:30 PM") == 750
    assert time_distance(parse_time("06:00"), parse_time("18:00"), 720) == 1.0


def test_strings_are_canonicalised_before_comparison():
    model, lex = FeatureModel.load(), Lexicon.load()
    loc = next(f for f in model.features if f.name == "Location")
    obj = next(f for f in model.features if f.name == "Object")
    assert local_distance(loc, "Living Room", "lounge", lex) == 0.0
    assert local_distance(loc, "living_room", "LIVING-ROOM", lex) == 0.0
    assert local_distance(obj, "Coca-Cola", "cokes", lex) == 0.0
    assert local_distance(loc, "kitchen", "dining room", lex) == pytest.approx(0.3)
    assert local_distance(loc, "kitchen", "bedroom", lex) == 1.0


def test_misspelt_query_value_maps_to_the_nearest_known_value_and_is_noted():
    retriever = Retriever.from_cases([make_case("a"), make_case("b", obj="water")])
    best = retriever.retrieve(FIG4_QUERY | {"Object": "cokee"}, k=1)[0]
    assert best.case_id == "a" and best.features["Object"].distance == 0.0
    assert any("'cokee' read as 'coke'" in n for n in retriever.notes)
    retriever.retrieve(FIG4_QUERY | {"Object": "zqxwv"}, k=1)
    assert any("'zqxwv' is not a known value" in n for n in retriever.notes)


def test_ties_break_by_case_id_ascending():
    cases = [make_case(i) for i in ("c-3", "c-1", "c-2")]
    assert [m.case_id for m in Retriever.from_cases(cases).retrieve(FIG4_QUERY, k=3)] == ["c-1", "c-2", "c-3"]
    assert [m.case_id for m in Retriever.from_cases(cases).retrieve(FIG4_QUERY, k=2)] == ["c-1", "c-2"]


def test_missing_max_costs_full_distance_and_ignore_drops_the_weight():
    model = FeatureModel.load()
    w = model.weights
    retriever = Retriever.from_cases([make_case("x")])
    m = retriever.retrieve(FIG4_QUERY | {"Target": "", "State": "", "Noise": ""}, k=1)[0]
    assert m.features["Target"].weight == 0.0 and m.features["State"].weight == 0.0  # ignore
    assert m.features["Noise"].distance == 1.0  # max
    expected = math.sqrt((w["Time"] / 144 + w["Noise"]) / (sum(w.values()) - w["Target"] - w["State"]))
    assert m.distance == pytest.approx(expected, abs=1e-12)


def test_incremental_add_follows_the_case_base(case_dir):
    from engine.casebase.store import CaseBase

    casebase = CaseBase(case_dir)
    retriever = Retriever().attach(casebase)
    before = len(retriever)
    # the same query before the add: the scores it keeps for a repeated query must not hide
    # the new case, nor a `same` filter's column
    assert retriever.retrieve(FIG4_QUERY, k=1, same=("TaskCategory",))[0].distance > 0.0
    base = casebase.get("bring-glass-of-coke")
    twin = dataclasses.replace(base, id="bring-can-of-coke-at-midnight", object_state="can", context=tuple(
        dataclasses.replace(f, value="00:00") if f.name == "Time" else f for f in base.context))
    casebase.add(twin)
    assert len(retriever) == before + 1
    best = retriever.retrieve(FIG4_QUERY, k=1)[0]
    assert (best.case_id, best.distance) == ("bring-can-of-coke-at-midnight", 0.0)
    same = retriever.retrieve(FIG4_QUERY, k=1, same=("TaskCategory",))[0]
    assert (same.case_id, same.distance) == ("bring-can-of-coke-at-midnight", 0.0)


def test_re_adding_an_id_replaces_its_row():
    retriever = Retriever.from_cases([make_case("a", obj="water"), make_case("b", obj="book")])
    assert retriever.retrieve(FIG4_QUERY, k=1)[0].features["Object"].case != "coke"
    retriever.add(make_case("a"))
    assert len(retriever) == 2
    assert retriever.retrieve(FIG4_QUERY, k=1)[0].features["Object"].case == "coke"


def brute_force(cases: list[Case], query: dict[str, str], k: int) -> list[tuple[float, str]]:
    model, lex = FeatureModel.load(), Lexicon.load()
    out = []
    for case in cases:
        values = model.case_values(case)
        pairs = []
        for f in model.features:
            d = local_distance(f, query.get(f.name, ""), values[f.name], lex)
            pairs.append((0.0, 0.0) if d is None else (f.weight, d))
        out.append((global_distance(pairs), case.id))
    return sorted(out)[:k]


def test_index_agrees_with_brute_force_through_vocabulary_growth():
    rng = random.Random(3)
    objects = ["coke", "water", "cup", "book", ""] + [f"thing{i}" for i in range(300)]  # forces re-packing
    rooms = ["bedroom", "kitchen", "living room", "dining_room", "", "attic", "garage"]
    cases = [make_case(f"case-{i:04d}", category=rng.choice(["Carrying", "Throwing", "Vacuuming"]),
                       obj=rng.choice(objects), state=rng.choice(["can", "glass", "", "bottle"]),
                       Location=rng.choice(rooms), Target=rng.choice(rooms),
                       Identity=rng.choice(["father", "son"]), Noise=rng.choice(["calm", "noisy"]),
                       Time=f"{rng.randrange(24):02d}:{rng.randrange(60):02d}")
             for i in range(600)]
    retriever = Retriever.from_cases(cases)
    for q in (FIG4_QUERY, FIG4_QUERY | {"Object": "thing7", "Target": "", "Location": "attic"},
              {"TaskCategory": "Vacuuming", "Time": "23:59"}):
        got = [(m.distance, m.case_id) for m in retriever.retrieve(q, k=7)]
        want = brute_force(cases, q, 7)
        assert [i for _, i in got] == [i for _, i in want]
        assert [d for d, _ in got] == pytest.approx([d for d, _ in want], abs=1e-6)


values = st.sampled_from(["bedroom", "kitchen", "lounge", "dining room", "", "attic"])
objs = st.sampled_from(["coke", "cola", "water", "cup", "glass", "", "book"])
times = st.builds(lambda h, m: f"{h:02d}:{m:02d}", st.integers(0, 23), st.integers(0, 59)) | st.just("")
queries = st.fixed_dictionaries({
    "Location": values, "Target": values, "Object": objs,
    "State": st.sampled_from(["can", "glass", "", "cup"]),
    "Time": times, "TaskCategory": st.sampled_from(["Carrying", "Throwing", "Pushing", "Pulling"]),
    "Identity": st.sampled_from(["father", "dad", "son", "guest", ""]),
    "Noise": st.sampled_from(["calm", "noisy", "quiet", ""]),
})


def case_of(case_id: str, q: dict[str, str]) -> Case:
    return make_case(case_id, category=q["TaskCategory"], obj=q["Object"], state=q["State"],
                     **{k: q[k] for k in ("Location", "Identity", "Time", "Target", "Noise")})


@settings(max_examples=60, deadline=None)
@given(queries, queries)
def test_distance_is_in_unit_interval_zero_to_itself_and_symmetric(a, b):
    r = Retriever.from_cases([case_of("a", a), case_of("b", b)])
    ab = r.explain("b", a).distance
    ba = r.explain("a", b).distance
    assert 0.0 <= ab <= 1.0
    assert ab == pytest.approx(ba, abs=1e-12)
    assert r.explain("a", a).distance == pytest.approx(0.0, abs=1e-12) or any(
        not v for k, v in a.items() if k not in ("Target", "State"))  # a missing `max` value costs 1


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.floats(0.1, 10), st.floats(0, 1)), min_size=1, max_size=8),
       st.integers(0, 7), st.floats(0, 1))
def test_global_distance_is_monotone_in_each_local_distance(pairs, i, bump):
    i %= len(pairs)
    w, d = pairs[i]
    raised = [*pairs[:i], (w, max(d, bump)), *pairs[i + 1:]]
    assert 0.0 <= global_distance(pairs) <= global_distance(raised) <= 1.0


def test_a_bad_feature_model_names_the_file_and_the_feature(tmp_path):
    path = tmp_path / "features.yaml"
    path.write_text("features:\n  - {name: Location, type: colour, weight: 3}\n")
    with pytest.raises(IdroError, match=r"features\.yaml \(feature Location\).*colour"):
        FeatureModel.load(path)
    path.write_text("features:\n  - {name: State, type: string, weight: 3, similar: [[can, glass, 7]]}\n")
    with pytest.raises(IdroError, match=r"must be in \[0, 1\]"):
        FeatureModel.load(path)


def test_a_case_base_directory_may_hold_its_own_feature_model(tmp_path):
    text = (REPO / "cases" / "features.yaml").read_text().replace("weight: 5\n    source: handling_object",
                                                                  "weight: 50\n    source: handling_object")
    (tmp_path / "features.yaml").write_text(text)
    assert FeatureModel.load(tmp_path).weights["Object"] == 50
    assert FeatureModel.load().weights["Object"] == 5


def test_number_and_boolean_features_rank_like_brute_force(tmp_path):
    (tmp_path / "features.yaml").write_text(
        "features:\n"
        "  - {name: TaskCategory, type: string, weight: 5, source: task_category, vocabulary: [tasks]}\n"
        "  - {name: Battery, type: float, weight: 2, range: 100, source: context, missing: ignore}\n"
        "  - {name: Floors, type: integer, weight: 1, range: 4, source: context}\n"
        "  - {name: Door, type: boolean, weight: 1, source: context}\n")
    model, lex = FeatureModel.load(tmp_path, paper=False), Lexicon.load()
    rng = random.Random(5)

    def case(i: int) -> Case:
        ctx = {"Battery": rng.choice(["", "5", "50.5", "99", "120"]),
               "Floors": rng.choice(["1", "2", "", "3"]), "Door": rng.choice(["yes", "no", "true", ""])}
        return Case(f"n-{i:03d}", rng.choice(["Carrying", "Pushing"]), context=tuple(
            ContextFeature(k, "string", v) for k, v in ctx.items() if v))

    cases = [case(i) for i in range(200)]
    retriever = Retriever.from_cases(cases, model, lex)
    for q in ({"TaskCategory": "Carrying", "Battery": "40", "Floors": "2", "Door": "on"},
              {"TaskCategory": "Pushing", "Battery": "", "Floors": "x", "Door": "false"}):
        got = [(m.distance, m.case_id) for m in retriever.retrieve(q, k=6)]
        want = []
        for c in cases:
            values = model.case_values(c)
            pairs = []
            for f in model.features:
                d = local_distance(f, q.get(f.name, ""), values[f.name], lex)
                pairs.append((0.0, 0.0) if d is None else (f.weight, d))
            want.append((global_distance(pairs), c.id))
        want = sorted(want)[:6]
        assert [i for _, i in got] == [i for _, i in want]
        assert [d for d, _ in got] == pytest.approx([d for d, _ in want], abs=1e-6)
    assert any("'x' is not a number" in n for n in retriever.notes)


def test_k_beyond_the_case_base_returns_every_case_and_an_empty_index_returns_none():
    retriever = Retriever.from_cases([make_case("b", obj="water"), make_case("a")])
    assert [m.case_id for m in retriever.retrieve(FIG4_QUERY, k=10)] == ["a", "b"]
    assert Retriever().retrieve(FIG4_QUERY) == []


def test_a_model_of_numbers_only_scores_from_zero(tmp_path):
    (tmp_path / "features.yaml").write_text(
        "features:\n  - {name: Battery, type: float, weight: 1, range: 100, source: context}\n")
    model = FeatureModel.load(tmp_path, paper=False)
    cases = [Case(f"b{i:02d}", "Carrying", context=(ContextFeature("Battery", "float", str(i * 10)),))
             for i in range(40)]
    got = Retriever.from_cases(cases, model).retrieve({"Battery": "72"}, k=2)
    assert [(m.case_id, round(m.distance, 6)) for m in got] == [("b07", 0.02), ("b08", 0.08)]


def test_a_feature_both_sides_lack_is_alike_under_missing_max() -> None:
    """Guiding names no object and nor do guiding cases: that is agreement, not a mismatch."""
    from engine.retrieve.features import FeatureModel, local_distance
    from engine.understand.lexicon import Lexicon

    model = FeatureModel.load()
    spec = next(f for f in model.features if f.name == "Object")
    assert spec.missing == "max"
    lex = Lexicon.load()
    assert local_distance(spec, "", "", lex) == 0.0
    assert local_distance(spec, "coke", "", lex) == 1.0
