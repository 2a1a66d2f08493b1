"""Retain (step 20): the case as performed is stored only when it is novel, and seen at once."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.store import CaseBase
from engine.retain.novelty import Novelty, novelty, performed_case, record_use, retain, structure
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.rtdl.model import AtomicAction, Case, Recovery, SubTask
from engine.understand.query import Context, Query

FIG7_ADAPTATIONS = [
    ("task", "use-the-can-the-user-accepts", "coke/glass -> coke/can"),
    ("needs", "grippers-grasp-cylinders", "Grasp -> GraspCylinder"),
    ("user", "handover-normally-for-adult", "HandOver := normally"),
]


@pytest.fixture
def casebase(case_dir: Path) -> CaseBase:
    return CaseBase(case_dir)


@pytest.fixture
def retriever(casebase: CaseBase) -> Retriever:
    return Retriever().attach(casebase)


def _fig7_query() -> Query:
    return Query("Bring me a coke", "Carrying", obj="coke", state="can", target="kitchen",
                 context=Context("son", "bedroom", "01:00", "calm"))


def _fig7_executed(base: Case) -> list[SubTask]:
    """The glass case's sub-tasks as Fig. 7 ran them: GraspCylinder, HandOver normally."""
    out = []
    for st in base.subtasks:
        actions = []
        for a in st.actions:
            if a.name == "Grasp":
                a = replace(a, name="GraspCylinder")
            elif a.name == "HandOver":
                a = replace(a, value="normally")
            elif a.name in ("CalculateGraspType", "PreshapeGripper"):
                a = replace(a, value="cylinder")
            actions.append(a)
        out.append(replace(st, actions=tuple(actions)))
    return out


def _fig7_performed(casebase: CaseBase, new_id: str) -> Case:
    base = casebase.get("bring-glass-of-coke")
    return performed_case(base, _fig7_executed(base), _fig7_query(), FIG7_ADAPTATIONS, new_id)


def test_performed_case_records_what_was_done_and_where_it_came_from(casebase: CaseBase) -> None:
    case = _fig7_performed(casebase, "bring-can-of-coke-to-son")
    assert (case.task_category, case.obj, case.object_state) == ("Carrying", "coke", "can")
    names = [a.name for st in case.subtasks for a in st.actions]
    assert "GraspCylinder" in names and "Grasp" not in names
    handover = next(a for st in case.subtasks for a in st.actions if a.name == "HandOver")
    assert handover.value == "normally"
    assert case.feature("Identity") == "son" and case.feature("Target") == "kitchen"
    assert case.provenance.source == "derived"
    assert case.provenance.derived_from == "bring-glass-of-coke"
    assert [(r.model, r.rule) for r in case.provenance.adaptations] == [
        (m, r) for m, r, _ in FIG7_ADAPTATIONS]
    preshape = next(a for a in case.subtasks[2].actions if a.name == "PreshapeGripper")
    assert preshape.on_failure == Recovery("3.2", 2)


def test_fig7_performed_case_is_novel_against_the_shipped_library(
        casebase: CaseBase, retriever: Retriever) -> None:
    case = _fig7_performed(casebase, "bring-can-of-coke-to-son")
    result = novelty(case, retriever, casebase.cases, FeatureModel.load())
    assert result.novel and result.nearest == "bring-glass-of-coke"  # the case this context retrieves
    assert "another role binding: state can (not glass)" in result.reason


def test_retaining_the_same_performed_case_twice_stores_it_once(
        casebase: CaseBase, retriever: Retriever) -> None:
    model = FeatureModel.load()
    before = len(casebase.cases)
    first = _fig7_performed(casebase, casebase.new_id("bring-glass-of-coke-derived"))
    path = retain(casebase, retriever, first, novelty(first, retriever, casebase.cases, model))
    assert path is not None and path.is_file()
    assert retriever.retrieve(model.case_values(first), k=1)[0].case_id == first.id

    second = _fig7_performed(casebase, casebase.new_id("bring-glass-of-coke-derived"))
    verdict = novelty(second, retriever, casebase.cases, model)
    assert not verdict.novel and verdict.nearest == first.id and verdict.distance == 0.0
    assert retain(casebase, retriever, second, verdict) is None
    assert len(casebase.cases) == before + 1
    assert len(CaseBase(casebase.directory).cases) == before + 1  # and on disk


def test_same_context_with_different_actions_is_novel(casebase: CaseBase, retriever: Retriever) -> None:
    model = FeatureModel.load()
    base = casebase.get("bring-glass-of-coke")
    same_context = Query("Bring me a glass of coke", base.task_category, obj="coke", state="glass",
                         target="kitchen", context=Context("father", "bedroom", "01:00", "calm"))
    case = performed_case(base, base.subtasks[:-1], same_context, [], "no-handover")
    verdict = novelty(case, retriever, casebase.cases, model)
    assert verdict.novel and verdict.nearest == base.id and verdict.distance == 0.0
    assert "another structure" in verdict.reason
    unchanged = performed_case(base, base.subtasks, same_context, [], "unchanged")
    assert structure(unchanged) == structure(base)
    assert not novelty(unchanged, retriever, casebase.cases, model).novel


def test_inserted_and_removed_subtasks_renumber_ids_and_recovery_routes() -> None:
    base = Case("b", "Carrying", subtasks=(
        SubTask(1, "Find_object", actions=(AtomicAction(1, "FindLocationFromKB"),)),
        SubTask(2, "Move_to_location", actions=(
            AtomicAction(1, "InvokePathPlanner"),
            AtomicAction(2, "Navigation", on_failure=Recovery("2.1", 2)))),
        SubTask(3, "Grasp_object", actions=(
            AtomicAction(1, "InvokeArmMotionPlanner"),
            AtomicAction(2, "PreshapeGripper", on_failure=Recovery("1.1", 1)))),
    ))
    door = SubTask(9, "Open_door", "door:kitchen", actions=(AtomicAction(1, "SwingDoor", "open"),))
    executed = [door, base.subtasks[1], base.subtasks[2]]  # Find removed, a door inserted first
    case = performed_case(base, executed, Query("x", "Carrying"), [], "p")
    assert [st.id for st in case.subtasks] == [1, 2, 3]
    assert case.subtasks[1].actions[1].on_failure == Recovery("2.1", 2)
    assert case.subtasks[2].actions[1].on_failure is None  # its target (Find) was removed


def test_an_empty_case_base_makes_everything_novel(tmp_path: Path) -> None:
    empty = CaseBase(tmp_path)
    r = Retriever().attach(empty)
    case = Case("x", "Carrying", "coke")
    assert novelty(case, r, empty.cases, FeatureModel.load()) == Novelty(
        True, 1.0, None, "the case base is empty")


def test_a_retriever_not_following_the_case_base_still_sees_the_retained_case(
        casebase: CaseBase) -> None:
    model = FeatureModel.load()
    loose = Retriever.from_cases(casebase.cases.values())
    case = _fig7_performed(casebase, "bring-can-of-coke-to-son")
    assert retain(casebase, loose, case, novelty(case, loose, casebase.cases, model)) is not None
    assert loose.retrieve(model.case_values(case), k=1)[0].case_id == case.id


def test_a_use_the_base_could_reproduce_updates_its_case_instead_of_a_near_copy(
        casebase: CaseBase, retriever: Retriever) -> None:
    from engine.rtdl.model import Use

    model = FeatureModel.load()
    base = casebase.get("close-bedroom-door")
    where, noise = base.feature("Location"), base.feature("Noise")
    for user, when in (("son", "22:40"), ("grandmother", "23:30")):  # other people, other times
        q = Query("shut the bedroom door", base.task_category, obj="door", target="bedroom",
                  context=Context(user, where, when, noise))
        performed = performed_case(base, base.subtasks, q, [], "performed")
        verdict = novelty(performed, retriever, casebase.cases, model)
        assert not verdict.novel and verdict.nearest == base.id, verdict.reason
        updated = record_use(casebase.get(base.id), Use("2026-12-16T10:00:00", user, where, when))
        casebase.update(updated)
    stored = CaseBase(casebase.directory).get(base.id)
    assert [u.user for u in stored.provenance.uses] == ["son", "grandmother"]
    assert stored.provenance.use_count == 2 and stored.subtasks == base.subtasks


def test_a_plan_another_case_of_the_task_holds_updates_that_case_whatever_was_retrieved(
        casebase: CaseBase, retriever: Retriever) -> None:
    from engine.reuse.roles import Binding, rebind_case

    model = FeatureModel.load()
    reused = casebase.get("close-bedroom-door")

    def verdict(room: str, ctx: Context) -> Novelty:
        bound = rebind_case(reused, Binding("place", "bedroom", room, ""))
        q = Query(f"shut the {room} door", "ClosingDoor", obj="door", target=room, context=ctx)
        return novelty(performed_case(bound, bound.subtasks, q, [], "p"), retriever, casebase.cases,
                       model, ("father", "son"), reused=reused.id)

    for ctx in (Context("father", "bedroom", "23:00", "calm"), Context("son", "kitchen", "14:00", "calm"),
                Context("grandmother", "living_room", "08:00", "noisy")):
        # the bedroom door's case rebound to the kitchen is the kitchen door's plan, said anywhere
        same = verdict("kitchen", ctx)
        assert not same.novel and same.nearest == "close-kitchen-door", same.reason
        assert "though close-bedroom-door was retrieved" in same.reason
        # no case closes the bathroom door: another role binding, a new case
        new = verdict("bathroom", ctx)
        assert new.novel and new.nearest == reused.id
        assert "another role binding: place bathroom (not bedroom)" in new.reason
