"""Retain's rules (issue 25) over grids of tasks, objects and speakers, on real files in a
temporary case base: a plan that differs is a new case, the same plan is one case whatever was
retrieved, ids say the roles, and `idro cases stats` counts near-copies."""
from __future__ import annotations

import itertools
import re
from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.stats import case_stats
from engine.casebase.store import CaseBase
from engine.retain import ids
from engine.retain.novelty import novelty, performed_case, retain, signature
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.reuse.roles import SPEAKER, bind, case_roles
from engine.reuse.users import UserStore
from engine.robot import ObjectFact, WorldFacts
from engine.rtdl.model import AtomicAction, SubTask
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query

HOUSEHOLD = tuple(UserStore().ids())
SPEAKERS = ("father", "son", "grandmother", "guest")
CONTEXTS = [Context(u, room, t, "calm") for u, room, t in
            itertools.product(SPEAKERS, ("bedroom", "kitchen"), ("01:00", "13:30"))]
LEXICON = Lexicon.load().data
ID = re.compile(r"^[a-z0-9]+(-[a-z0-9]+)*$")


@pytest.fixture
def casebase(case_dir: Path) -> CaseBase:
    return CaseBase(case_dir)


@pytest.fixture
def retriever(casebase: CaseBase) -> Retriever:
    return Retriever().attach(casebase)


def _as_query(case, ctx: Context, **roles) -> Query:
    return Query(case.description or "x", case.task_category, obj=roles.get("obj", case.obj),
                 state=roles.get("state", case.object_state), container=roles.get("state", case.container),
                 target=case.feature("Target") or "", context=ctx)


def _typed(case, grasp: str):
    """The case's sub-tasks as the models run them: the grasp typed (GraspCylinder ...)."""
    def act(a: AtomicAction) -> AtomicAction:
        if a.name.startswith("Grasp"):
            return replace(a, name=f"Grasp{grasp.capitalize()}")
        return replace(a, value=grasp) if a.name == "CalculateGraspType" else a
    return [replace(st, actions=tuple(act(a) for a in st.actions)) for st in case.subtasks]


# ---- 1. the same plan is no new case; another plan is ------------------------------------------


def test_every_shipped_case_performed_as_it_is_adds_nothing_whoever_says_it_where_and_when(
        casebase: CaseBase, retriever: Retriever) -> None:
    model = FeatureModel.load()
    for case, ctx in itertools.product(list(casebase), CONTEXTS):
        performed = performed_case(case, case.subtasks, _as_query(case, ctx), [], "p")
        if case_roles(case, HOUSEHOLD)["person"] == SPEAKER:
            # the person served is the speaker: their own plan only when they said the case
            said = case.feature("Identity")
            performed = replace(performed, context=tuple(
                f if f.name != "Identity" else replace(f, value=said) for f in performed.context))
        v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=case.id)
        assert not v.novel, (case.id, ctx, v.reason)
        assert signature(casebase.get(v.nearest), HOUSEHOLD)[2] == signature(case, HOUSEHOLD)[2]
        assert v.nearest == case.id and "the case reused" in v.reason, (case.id, v.reason)


@pytest.mark.parametrize("grasp", ["cylinder", "box"])
def test_a_grasp_the_case_left_open_is_filled_in_not_a_new_case(
        casebase: CaseBase, retriever: Retriever, grasp: str) -> None:
    model = FeatureModel.load()
    case = casebase.get("bring-glass-of-coke")  # its Grasp is untyped: the models type it each run
    for room, time in itertools.product(("bedroom", "kitchen"), ("01:00", "13:30")):
        ctx = Context(case.feature("Identity"), room, time, "calm")
        performed = performed_case(case, _typed(case, grasp), _as_query(case, ctx), [], "p")
        v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=case.id)
        assert not v.novel and v.nearest == case.id, v.reason


def test_another_grasp_is_a_new_case(casebase: CaseBase, retriever: Retriever) -> None:
    model = FeatureModel.load()
    typed = [c for c in casebase if ids.grasp_of(c)]
    assert len(typed) >= 10
    for case in typed:
        other = "box" if ids.grasp_of(case) != "box" else "cylinder"
        steps = [replace(st, actions=tuple(replace(a, name=f"Grasp{other.capitalize()}")
                                           if a.name.startswith("Grasp") else a for a in st.actions))
                 for st in case.subtasks]
        ctx = Context(case.feature("Identity"), case.feature("Location"), case.feature("Time"), "calm")
        v = novelty(performed_case(case, steps, _as_query(case, ctx), [], "p"), retriever, casebase.cases,
                    model, HOUSEHOLD, reused=case.id)
        assert v.novel and f"grasp {other} (not {ids.grasp_of(case)})" in v.reason, (case.id, v.reason)


@pytest.mark.parametrize("speaker", SPEAKERS)
def test_another_state_even_one_a_preference_supplied_is_a_new_case(
        casebase: CaseBase, retriever: Retriever, speaker: str) -> None:
    """Fig. 7 generalised: every carried drink in a state no case of it holds, for each speaker;
    the user model's preference for the state does not make the run a copy of the case reused."""
    model = FeatureModel.load()
    drinks = [c for c in casebase if c.task_category == "Carrying" and c.object_state]
    assert len(drinks) >= 4
    for case in drinks:
        for state in ("can", "glass", "bottle", "cup"):
            held = {(c.obj, c.object_state) for c in casebase if c.task_category == "Carrying"}
            if (case.obj, state) in held:
                continue
            ctx = Context(speaker, "bedroom", "01:00", "calm")
            pref = [("user", "apply-known-state-preference", f"{case.obj}/{case.object_state} -> {state}")]
            performed = performed_case(case, case.subtasks, _as_query(case, ctx, state=state), pref, "p")
            v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=case.id)
            assert v.novel and v.nearest == case.id, (case.id, state, v.reason)
            assert f"state {state} (not {case.object_state})" in v.reason


def test_a_step_added_or_removed_is_a_new_case(casebase: CaseBase, retriever: Retriever) -> None:
    model = FeatureModel.load()
    door = SubTask(99, "Open_door", "door:kitchen", actions=(AtomicAction(1, "SwingDoor", "open"),))
    for case in list(casebase)[::3]:
        ctx = Context(case.feature("Identity"), case.feature("Location"), case.feature("Time"), "calm")
        for steps in ([door, *case.subtasks], case.subtasks[1:]):
            performed = performed_case(case, steps, _as_query(case, ctx), [], "p")
            v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=case.id)
            assert v.novel and "another structure" in v.reason, (case.id, v.reason)


def test_a_plan_another_case_holds_is_recorded_there_whatever_case_was_retrieved(
        casebase: CaseBase, retriever: Retriever) -> None:
    """Every pair of cases of one task: case A bound to case B's roles, when it then does what B
    does, is B's use (the near-copy of issue 25 came from judging against A alone)."""
    model = FeatureModel.load()
    kinds = sorted({o for c in casebase for o in (c.obj,) if o})
    world = WorldFacts(rooms=("kitchen", "bedroom", "living_room"),
                       objects=tuple(ObjectFact(k, k, "", "box", "kitchen") for k in kinds),
                       doors=(), people={}, robot_room="kitchen")
    matched = 0
    for a, b in itertools.permutations(list(casebase), 2):
        if a.task_category != b.task_category:
            continue
        rb = case_roles(b, HOUSEHOLD)
        ctx = Context(b.feature("Identity"), b.feature("Location"), b.feature("Time"), "calm")
        q = Query("x", b.task_category, obj=b.obj, state=b.object_state, container=b.container,
                  target=rb["place"], destination=rb["destination"],
                  person="" if rb["person"] in ("", SPEAKER) else rb["person"], context=ctx)
        bound, _ = bind(a, q, world, HOUSEHOLD)
        performed = performed_case(bound, bound.subtasks, q, [], "p")
        if signature(performed, HOUSEHOLD) != signature(b, HOUSEHOLD):
            continue
        v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=a.id)
        if signature(a, HOUSEHOLD) == signature(b, HOUSEHOLD):  # two shipped cases, one plan
            assert not v.novel and v.nearest == a.id, (a.id, b.id, v.reason)  # the one reused
            continue
        assert not v.novel and v.nearest == b.id, (a.id, b.id, v.reason)
        assert f"though {a.id} was retrieved" in v.reason
        matched += 1
    assert matched >= 5  # the grid reaches the rule


def test_retaining_a_grid_of_runs_leaves_no_two_cases_with_one_plan(
        casebase: CaseBase, retriever: Retriever) -> None:
    """Drinks x states x speakers, each run from the nearest case of its context and kept by
    the rules: no plan is stored twice, and each run's plan is in the case base afterwards."""
    model = FeatureModel.load()
    shipped = [signature(c, HOUSEHOLD) for c in casebase]
    shipped_twice = len(shipped) - len(set(shipped))  # close-bedroom-door and -at-night ...
    glass = casebase.get("bring-glass-of-coke")
    for obj, state, speaker in itertools.product(("coke", "water", "juice"), ("can", "bottle"), SPEAKERS):
        ctx = Context(speaker, "bedroom", "01:00", "calm")
        q = Query("x", "Carrying", obj=obj, state=state, container=state, target="kitchen", context=ctx)
        bound = replace(glass, obj=obj, object_state=state, container=state)
        performed = performed_case(bound, _typed(glass, "cylinder"), q, [], "p")
        v = novelty(performed, retriever, casebase.cases, model, HOUSEHOLD, reused=glass.id)
        if v.novel:
            new = ids.readable_id(performed, speaker, HOUSEHOLD, LEXICON)
            retain(casebase, retriever, replace(performed, id=casebase.new_id(new)), v)
    after = CaseBase(casebase.directory)
    sigs = [signature(c, HOUSEHOLD) for c in after]
    assert len(after) > len(shipped) + 10  # the grid did add cases
    assert len(sigs) - len(set(sigs)) == shipped_twice


# ---- 2. ids a person can read -----------------------------------------------------------------


def test_ids_follow_the_task_template_for_a_grid_of_tasks_objects_and_speakers(
        casebase: CaseBase) -> None:
    templates = ids.templates(LEXICON)
    joiners = {w for t in templates.values() for w in re.findall(r"[a-z]+", t)}  # "of", "to"
    stop = {p[0] for p in ids.stop_words(LEXICON) if len(p) == 1} - joiners
    assert set(templates) >= {"Carrying", "Throwing", "Vacuuming", "OpeningDoor", "ClosingDoor",
                              "Guiding", "Pushing", "Pulling", "PuttingAway", "Searching"}
    for case, speaker, obj in itertools.product(list(casebase), SPEAKERS, ("", "watering_can", "book")):
        state = "can" if obj == "watering_can" else case.object_state
        c = replace(case, obj=obj or case.obj, object_state=state)
        new = ids.readable_id(c, speaker, HOUSEHOLD, LEXICON)
        words = new.split("-")
        assert ID.match(new), new
        assert words[0] == templates[case.task_category].split()[0], new
        assert not set(words) & stop, new  # no "please", "the", "by"
        assert all(x != y for x, y in zip(words, words[1:], strict=False)), new  # no can-can
        if "{object}" in templates[case.task_category]:
            assert c.obj.replace("_", "-") in new


@pytest.mark.parametrize(("speaker", "want"), [("son", "bring-can-of-coke-to-son"),
                                               ("grandmother", "bring-can-of-coke-to-grandmother")])
def test_the_fig7_case_is_named_for_what_was_done(casebase: CaseBase, speaker: str, want: str) -> None:
    glass = casebase.get("bring-glass-of-coke")
    q = Query("x", "Carrying", obj="coke", state="can", container="can", target="kitchen",
              context=Context(speaker, "bedroom", "01:00", "calm"))
    performed = performed_case(glass, glass.subtasks, q, [], "p")
    assert ids.readable_id(performed, speaker, HOUSEHOLD, LEXICON) == want


@pytest.mark.parametrize(("text", "want"), [
    ("please water the plant by the window", "water-plant-window"),
    ("Could you recycle the bottle, please", "recycle-bottle"),
    ("set the table for dinner", "set-table-for-dinner"),
    ("water the the plants", "water-plants"),
    ("can you fill the watering can", "fill-watering-can"),
])
def test_taught_ids_leave_out_politeness_fillers_and_doubled_words(text: str, want: str) -> None:
    assert ids.taught_id(text, LEXICON) == want


def test_a_taken_id_gets_a_suffix_saying_what_differs_never_a_counter(casebase: CaseBase) -> None:
    base = casebase.get("bring-cup-to-grandmother")
    taken = set(casebase.cases)
    cases = []
    for speaker, room, time in itertools.product(("son", "father"), ("kitchen", "bedroom"),
                                                 ("02:00", "15:00")):
        said = {"Identity": speaker, "Location": room, "Time": time}
        ctx = tuple(replace(f, value=said.get(f.name, f.value)) for f in base.context)
        cases.append(replace(base, context=ctx, subtasks=tuple(_typed(base, "box"))))
    named = []
    for c in cases:
        new = ids.unique_id(c, base.id, taken.__contains__, casebase.cases.get, c.feature("Identity"),
                            HOUSEHOLD)
        assert new.startswith(base.id + "-") and not new.rsplit("-", 1)[1].isdigit(), new
        taken.add(new)
        named.append(new)
    assert "bring-cup-to-grandmother-box-grasp" in named
    assert any(n.endswith("-for-son") or "-for-son-" in n for n in named)
    assert len(set(named)) == len(named)
    assert ids.unique_id(cases[0], "bring-cup-to-nobody", taken.__contains__, casebase.cases.get,
                         "son", HOUSEHOLD) == "bring-cup-to-nobody"


def test_periods_name_the_part_of_the_day() -> None:
    assert [ids.period(t) for t in ("01:00", "06:00", "11:59", "12:00", "19:30", "22:00", "23:59")] == [
        "at night", "in the morning", "in the morning", "in the afternoon", "in the evening", "at night",
        "at night"]


# ---- 3. near-copies -------------------------------------------------------------------------


def test_stats_count_near_copies_of_a_task_and_the_shipped_cases_have_none(casebase: CaseBase) -> None:
    model = FeatureModel.load()
    near = float(ids.retain_rules()["near_copy"])
    stats = case_stats(casebase.cases, Retriever.from_cases(casebase.cases.values(), model), model, near)
    assert stats.near_copies == () and stats.to_json()["near_copies"]["count"] == 0
    # each shipped case said again 20 minutes later by the same person: a near-copy each
    copies = {}
    for case in list(casebase)[::4]:
        ctx = tuple(replace(f, value=_later(f.value)) if f.name == "Time" else f for f in case.context)
        copy = replace(case, id=f"{case.id}-again", context=ctx)
        casebase.add(copy)
        copies[copy.id] = case.id
    cb = CaseBase(casebase.directory)
    stats = case_stats(cb.cases, Retriever.from_cases(cb.cases.values(), model), model, near)
    pairs = {(p.a, p.b) for p in stats.near_copies}
    assert pairs == {tuple(sorted((a, b))) for a, b in copies.items()}
    assert all(p.distance < stats.near_copy for p in stats.near_copies)
    # a threshold of 0 counts none
    assert case_stats(cb.cases, Retriever.from_cases(cb.cases.values(), model), model).near_copies == ()


def _later(hhmm: str) -> str:
    h, m = (int(x) for x in hhmm.split(":"))
    t = (h * 60 + m + 20) % (24 * 60)
    return f"{t // 60:02d}:{t % 60:02d}"


def test_cli_stats_prints_the_near_copies(casebase: CaseBase, capsys: pytest.CaptureFixture[str]) -> None:
    from idro_tui.cli import main

    case = casebase.get("vacuum-kitchen")
    casebase.add(replace(case, id="vacuum-kitchen-again"))
    assert main(["cases", "stats", "--cases", str(casebase.directory)]) == 0
    out = capsys.readouterr().out
    assert "near-copies: 1 pairs" in out and "vacuum-kitchen-again" in out
