"""The four cognitive models through CognitiveModels, on the paper's Fig. 2 case (Fig. 7 run)."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from engine.decisions import Adaptation, Ask, Refuse
from engine.reuse.models import CognitiveModels
from engine.reuse.users import UserStore
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.rtdl.model import AtomicAction as A
from engine.rtdl.model import Case, Recovery
from engine.rtdl.model import ContextFeature as F
from engine.rtdl.model import SubTask as S
from engine.understand.query import Context, Query

REPO = Path(__file__).resolve().parent.parent
CAN = {"found": True, "object": "coke_can", "kind": "coke", "state": "can", "shape": "cylinder",
       "room": "kitchen"}


def fig2_case() -> Case:
    """bring-glass-of-coke, as the paper's Fig. 2 draws it."""
    return Case(
        "bring-glass-of-coke", "Carrying", "coke", "glass", "glass",
        (F("Location", "string", "bedroom"), F("Identity", "string", "father"),
         F("Time", "time", "01:00"), F("Target", "string", "kitchen"),
         F("Noise", "string", "calm")),
        (S(1, "Find_object", "kitchen", "coke",
           (A(1, "FindLocationFromKB", "coke"), A(2, "FindLocationFromVision", "far-field"))),
         S(2, "Move_to_location", "coke", "",
           (A(1, "InvokePathPlanner", "coke"), A(2, "Navigation", "coke"),
            A(3, "FindLocationFromVision", "near-field", Recovery("2.1", 2)))),
         S(3, "Grasp_object", "", "coke",
           (A(1, "CalculateGraspType", ""), A(2, "InvokeArmMotionPlanner", "coke"),
            A(3, "MoveArm", "coke"), A(4, "PreshapeGripper", "", Recovery("3.2")),
            A(5, "Grasp", "coke"), A(6, "StowArm"))),
         S(4, "Find_object", "user", "", (A(1, "FindLocationFromKB", "user"),)),
         S(5, "Move_to_location", "user", "",
           (A(1, "InvokePathPlanner", "user"), A(2, "Navigation", "user", Recovery("5.1")))),
         S(6, "Handover_object", "user", "coke",
           (A(1, "IdentifyUser", "user"), A(2, "HandOver", ""), A(3, "StowArm")))),
    )


def default_world(*objects: ObjectFact, doors: tuple[DoorFact, ...] | None = None,
                  robot_room: str = "living_room") -> WorldFacts:
    """The BRIEF's default world: the father in the bedroom, a can of coke in the kitchen."""
    return WorldFacts(
        rooms=("bedroom", "kitchen", "living_room"),
        objects=objects or (ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),),
        doors=doors if doors is not None else (
            DoorFact("bedroom_door", ("bedroom", "living_room"), True),
            DoorFact("kitchen_door", ("kitchen", "living_room"), True)),
        people={"father": "bedroom", "son": "bedroom", "daughter": "bedroom",
                "grandmother": "bedroom", "guest": "bedroom", "mother": "bedroom"},
        robot_room=robot_room,
    )


def coke_query(user: str = "son", text: str = "Bring me a coke", **kw: str) -> Query:
    return Query(text, "Carrying", kw.pop("obj", "coke"),
                 context=Context(user=user, location="bedroom", time=kw.pop("time", "01:00")),
                 **kw)


@pytest.fixture
def users(tmp_path: Path) -> UserStore:
    return UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml")


@pytest.fixture
def models(users: UserStore) -> CognitiveModels:
    return CognitiveModels(users=users)


def rules(decisions: list) -> list[str]:
    return [d.rule for d in decisions]


def only(decisions: list, rule: str):
    found = [d for d in decisions if d.rule == rule]
    assert len(found) == 1, decisions
    return found[0]


def sub(case: Case, i: int) -> S:
    return case.subtasks[i - 1]


def run_fig7(models: CognitiveModels, user: str = "son", answer: str = "A can of coke is also O.K."):
    """Steps 3-19 of Fig. 7; returns every call's decisions, keyed by the step."""
    case = fig2_case()
    out = {"start": models.start(coke_query(user), case, default_world())}
    out["perceived"] = models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)
    ask = out["perceived"][0]
    out["answered"] = models.answered(ask, answer) if isinstance(ask, Ask) else []
    out["grasp"] = models.before_subtask(sub(case, 3))
    out["handover"] = models.before_subtask(sub(case, 6))
    return out


# ---- Fig. 7 steps 5-7: a can where the case says glass -------------------------------------

def test_can_instead_of_glass_asks_the_user(models: CognitiveModels) -> None:
    case = fig2_case()
    assert models.start(coke_query(), case, default_world()) == []
    asked = models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)
    ask = only(asked, "ask-when-object-state-differs")
    assert isinstance(ask, Ask) and ask.model == "interaction" and ask.topic == "object-state"
    assert "can" in ask.text and "glass" in ask.text
    assert ask.options == ("can", "glass")


def test_a_can_of_coke_is_also_ok_sets_the_object_to_a_can(models: CognitiveModels) -> None:
    out = run_fig7(models)
    d = only(out["answered"], "accept-perceived-state")
    assert isinstance(d, Adaptation) and d.kind == "set-object"
    assert dict(d.args) == {"obj": "coke", "state": "can"}


def test_same_state_perceived_again_after_resolution_does_not_ask(models: CognitiveModels) -> None:
    case = fig2_case()
    run_fig7(models)
    near = models.perceived(sub(case, 2), sub(case, 2).actions[2], CAN)
    assert near == []


@pytest.mark.parametrize("answer", ["no, a glass please", "I'd rather have a glass", "nope"])
def test_declining_the_can_keeps_the_glass(models: CognitiveModels, answer: str) -> None:
    out = run_fig7(models, answer=answer)
    d = only(out["answered"], "keep-case-state-when-user-declines")
    assert dict(d.args) == {"obj": "coke", "state": "glass"}


def test_an_unclear_answer_asks_again_then_gives_up(models: CognitiveModels) -> None:
    case = fig2_case()
    models.start(coke_query(), case, default_world())
    ask = models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)[0]
    again = only(models.answered(ask, "what?"), "ask-again-when-answer-unclear")
    assert isinstance(again, Ask) and again.id != ask.id and again.topic == "object-state"
    assert again.text.startswith("Sorry")
    third = only(models.answered(again, "hmm"), "ask-again-when-answer-unclear")
    refused = models.answered(third, "banana")
    assert isinstance(only(refused, "give-up-when-answers-unclear"), Refuse)
    # an understood answer to the repeated question still resolves it
    models.start(coke_query(), case, default_world())
    ask = models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)[0]
    again = models.answered(ask, "what?")[0]
    assert rules(models.answered(again, "yes")) == ["accept-perceived-state"]


# ---- Fig. 7 steps 11-12: grasp type from the shape; only two grippers ------------------------

def test_grasp_type_is_cylinder_and_grasp_becomes_grasp_cylinder(models: CognitiveModels) -> None:
    out = run_fig7(models)
    gt = only(out["grasp"], "grasp-type-from-shape")
    assert (gt.model, gt.kind, dict(gt.args)) == (
        "task", "set-value", {"subtask": "3", "action": "CalculateGraspType", "value": "cylinder"})
    typed = only(out["grasp"], "typed-grasp-for-two-grippers")
    assert (typed.model, typed.kind) == ("needs", "replace-action")
    assert dict(typed.args) == {"subtask": "3", "action": "Grasp", "name": "GraspCylinder"}
    assert "grippers" in typed.why
    pre = only(out["grasp"], "preshape-gripper-for-grasp-type")
    assert pre.args["value"] == "cylinder"


def test_box_shaped_object_gets_grasp_box(models: CognitiveModels) -> None:
    case = replace(fig2_case(), obj="book", object_state="box")
    world = default_world(ObjectFact("book1", "book", "box", "box", "kitchen", 0.4))
    models.start(Query("Bring me the book", "Carrying", "book", context=Context(user="son")),
                 case, world)
    grasp = models.before_subtask(sub(case, 3))
    assert only(grasp, "typed-grasp-for-two-grippers").args["name"] == "GraspBox"
    assert only(grasp, "grasp-type-from-shape").args["value"] == "box"


def test_a_multi_fingered_hand_keeps_the_generic_grasp(users: UserStore) -> None:
    caps = yaml.safe_load((REPO / "rules" / "robot.yaml").read_text())
    caps["hands"]["multi_fingered"] = True
    models = CognitiveModels(users=users, capabilities=caps)
    assert "typed-grasp-for-two-grippers" not in rules(run_fig7(models)["grasp"])


def test_a_sphere_cannot_be_grasped_by_grippers(models: CognitiveModels) -> None:
    case = replace(fig2_case(), obj="ball", object_state="")
    world = default_world(ObjectFact("ball1", "ball", "", "sphere", "kitchen", 0.2))
    models.start(Query("Bring me the ball", "Carrying", "ball", context=Context(user="son")),
                 case, world)
    refused = only(models.before_subtask(sub(case, 3)), "refuse-unsupported-grasp-type")
    assert isinstance(refused, Refuse) and "sphere" in refused.reason


# ---- Fig. 7 steps 18-19: the user's profile decides the hand-over manner ---------------------

@pytest.mark.parametrize(("user", "rule", "manner"), [
    ("son", "handover-normally-for-adult", "normally"),
    ("father", "handover-normally-for-adult", "normally"),
    ("grandmother", "handover-politely-for-elderly-or-guest", "politely"),
    ("guest", "handover-politely-for-elderly-or-guest", "politely"),
    ("daughter", "handover-carefully-for-child", "carefully"),
])
def test_handover_manner_follows_the_user_profile(models: CognitiveModels, user: str, rule: str,
                                                  manner: str) -> None:
    d = only(run_fig7(models, user=user)["handover"], rule)
    assert (d.model, d.kind) == ("user", "set-value")
    assert dict(d.args) == {"subtask": "6", "action": "HandOver", "value": manner}
    assert len(run_fig7(models, user=user)["handover"]) == 1


def test_a_profiles_manner_overrides_the_age_rule(tmp_path: Path) -> None:
    shipped = yaml.safe_load((REPO / "rules" / "users.yaml").read_text())
    for u in shipped["users"]:
        if u["id"] == "son":
            u["manner"] = "politely"
    path = tmp_path / "users.yaml"
    path.write_text(yaml.safe_dump(shipped))
    models = CognitiveModels(users=UserStore(path, tmp_path / "prefs.yaml"))
    handover = run_fig7(models)["handover"]
    assert rules(handover) == ["handover-manner-from-profile"]
    assert handover[0].args["value"] == "politely"


# ---- user-model learning ----------------------------------------------------------------------

def test_an_accepted_substitution_is_learned_and_not_asked_again(users: UserStore) -> None:
    first = CognitiveModels(users=users)
    run_fig7(first)
    learned = only(first.finished(True), "learn-accepted-substitution")
    assert (learned.model, learned.kind) == ("user", "set-preference")
    assert dict(learned.args) == {"user": "son", "key": "accept-state:coke:glass", "value": "can"}
    assert "accept-state:coke:glass" not in users.get("son").preferences  # the models only decide
    users.set_preference(**learned.args)  # the session persists it (its one place)
    assert users.get("son").preferences["accept-state:coke:glass"] == "can"
    assert UserStore(users.path_shipped, users.learned_path).get("son").preferences == {
        "accept-state:coke:glass": "can"}

    second = CognitiveModels(users=users)
    case = fig2_case()
    second.start(coke_query(), case, default_world())
    seen = second.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)
    d = only(seen, "apply-known-state-preference")
    assert (d.model, d.kind, dict(d.args)) == ("user", "set-object", {"obj": "coke", "state": "can"})
    assert not any(isinstance(x, Ask) for x in seen)
    assert second.finished(True) == []  # already known: nothing new to learn


def test_a_failed_task_learns_nothing(models: CognitiveModels, users: UserStore) -> None:
    run_fig7(models)
    assert models.finished(False) == []
    assert users.get("son").preferences == {}


def test_another_users_preference_does_not_apply(models: CognitiveModels, users: UserStore) -> None:
    users.set_preference("father", "accept-state:coke:glass", "can")
    assert "ask-when-object-state-differs" in rules(run_fig7(models)["perceived"])


# ---- the task model: doors and fresh locations ------------------------------------------------

def test_a_closed_door_on_the_way_inserts_open_door(models: CognitiveModels) -> None:
    world = default_world(doors=(DoorFact("bedroom_door", ("bedroom", "living_room"), False),
                                 DoorFact("kitchen_door", ("kitchen", "living_room"), True)))
    start = models.start(coke_query(), fig2_case(), world)
    d = only(start, "insert-open-door-for-closed-door")
    assert (d.model, d.kind) == ("task", "insert-subtask")
    assert dict(d.args) == {"before": "5", "name": "Open_door", "target": "door:bedroom_door",
                            "obj": "", "actions": "InvokePathPlanner=door:bedroom_door;"
                            "Navigation=door:bedroom_door;CheckDoorState=;InvokeArmMotionPlanner="
                            "door:bedroom_door;SwingDoor=open;StowArm="}  # it drives to the door first


def test_open_doors_insert_nothing(models: CognitiveModels) -> None:
    assert models.start(coke_query(), fig2_case(), default_world()) == []


def test_closed_doors_are_opened_in_route_order_once(models: CognitiveModels) -> None:
    # robot in the bedroom: bedroom -> living_room -> kitchen, then back the same way; both
    # before sub-task 1, whose far-field search looks into the kitchen from where it can
    world = default_world(doors=(DoorFact("kitchen_door", ("kitchen", "living_room"), False),
                                 DoorFact("bedroom_door", ("bedroom", "living_room"), False)),
                          robot_room="bedroom")
    start = models.start(coke_query(), fig2_case(), world)
    opened = [d for d in start if d.rule == "insert-open-door-for-closed-door"]
    assert [(d.args["before"], d.args["target"]) for d in opened] == [
        ("1", "door:bedroom_door"), ("1", "door:kitchen_door")]
    # and each is closed again at the end (doors are left as found), the robot saying why
    closed = [d for d in start if d.rule == "close-door-opened-to-pass"]
    assert sorted(d.args["target"] for d in closed) == ["door:bedroom_door", "door:kitchen_door"]
    assert all(d.args["at"] == "end" and d.args["courtesy"] == "TRUE"
               and "SwingDoor=close" in d.args["actions"] for d in closed)
    assert start.index(closed[0]) > start.index(opened[-1])


def test_a_fresh_location_skips_find_object(models: CognitiveModels) -> None:
    start = models.start(coke_query(), fig2_case(), default_world(),
                         memory={"coke": ("kitchen", 30.0)})
    d = only(start, "skip-find-when-location-fresh")
    assert (d.kind, dict(d.args)) == ("remove-subtask", {"subtask": "1"})


def test_a_memory_the_world_model_contradicts_keeps_find_object(
        models: CognitiveModels) -> None:
    fresh = {"coke": ("kitchen", 30.0)}
    moved = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "bedroom", 0.35))
    assert models.start(coke_query(), fig2_case(), moved, memory=fresh) == []
    held = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35,
                                    held=True))
    assert models.start(coke_query(), fig2_case(), held, memory=fresh) == []


def test_a_stale_location_keeps_find_object(models: CognitiveModels) -> None:
    start = models.start(coke_query(), fig2_case(), default_world(),
                         memory={"coke": ("kitchen", 3600.0)})
    assert start == []


# ---- the interaction model: ambiguous commands, exhausted recovery ----------------------------

def test_bring_me_that_asks_what_then_takes_the_named_object(models: CognitiveModels) -> None:
    q = Query("bring me that", "Carrying", context=Context(user="son"))
    world = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),
                          ObjectFact("book1", "book", "box", "box", "living_room", 0.4))
    ask = only(models.start(q, fig2_case(), world), "ask-which-object-for-deictic-command")
    assert isinstance(ask, Ask) and ask.topic == "which-object"
    d = only(models.answered(ask, "the book, please"), "set-object-from-named-object")
    assert d.args["obj"] == "book"


def test_two_states_of_the_object_and_none_said_asks_which(models: CognitiveModels) -> None:
    world = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),
                          ObjectFact("coke_glass", "coke", "glass", "cylinder", "kitchen", 0.3))
    case = fig2_case()
    ask = only(models.start(coke_query(), case, world), "ask-which-state-when-ambiguous")
    assert ask.options == ("can", "glass")
    d = only(models.answered(ask, "the can"), "set-object-from-choice")
    assert dict(d.args) == {"obj": "coke", "state": "can"}
    assert models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN) == []


def test_exhausted_recovery_asks_to_retry_once(models: CognitiveModels) -> None:
    case = fig2_case()
    models.start(coke_query(), case, default_world())
    nav = sub(case, 5).actions[1]
    ask = only(models.exhausted(sub(case, 5), nav, "blocked"), "ask-to-retry-when-recovery-exhausted")
    # what the robot was doing, as people say it, not the action's name (Navigation)
    assert ask.topic == "retry" and ask.text.startswith("I could not get to you (blocked).")
    assert "Navigation" not in ask.text and "Move_to_location" not in ask.text
    assert models.answered(ask, "yes, try again") == []  # the manager grants the retry
    assert models.exhausted(sub(case, 5), nav, "blocked") == []  # the manager ends it: failed


# ---- the needs model: limits and safety ------------------------------------------------------

def test_an_object_over_the_payload_is_refused(models: CognitiveModels) -> None:
    world = default_world(ObjectFact("crate", "coke", "box", "box", "kitchen", 12.0))
    d = only(models.start(coke_query(), fig2_case(), world), "refuse-over-payload")
    assert isinstance(d, Refuse) and d.model == "needs" and "1.5 kg" in d.reason


def test_an_object_too_wide_for_the_gripper_is_refused_before_driving_there(models: CognitiveModels) -> None:
    wide = ObjectFact("tin", "coke", "can", "cylinder", "kitchen", 0.35, width=0.16, fits_gripper=False)
    d = only(models.start(coke_query(), fig2_case(), default_world(wide)), "refuse-too-wide-for-the-gripper")
    assert isinstance(d, Refuse) and d.model == "needs" and "16 cm across" in d.reason
    narrow = replace(wide, id="can2", width=0.066, fits_gripper=True)  # another of the kind fits: no refusal
    assert not [x for x in models.start(coke_query(), fig2_case(), default_world(wide, narrow))
                if x.rule == "refuse-too-wide-for-the-gripper"]


def test_hot_drink_for_a_child_is_refused_but_not_for_an_adult(models: CognitiveModels) -> None:
    tea = ObjectFact("tea_cup", "tea", "cup", "cylinder", "kitchen", 0.3, hot=True)
    case = replace(fig2_case(), obj="tea", object_state="cup")
    q = Query("Bring me a tea", "Carrying", "tea", context=Context(user="daughter"))
    d = only(models.start(q, case, default_world(tea)), "refuse-hot-drink-for-child")
    assert isinstance(d, Refuse)
    q_father = replace(q, context=Context(user="father"))
    assert models.start(q_father, case, default_world(tea)) == []


def vacuum_case() -> Case:
    return Case("vacuum-room", "Vacuuming", subtasks=(
        S(1, "Move_to_location", "living_room", "", (A(1, "InvokePathPlanner", "living_room"),
                                                      A(2, "Navigation", "living_room"))),
        S(2, "Clean_area", "living_room", "", (A(1, "Vacuum", "living_room"),
                                                A(2, "CheckCoverage", "0.9")))))


def test_a_robot_without_a_vacuum_refuses_vacuuming(users: UserStore) -> None:
    caps = yaml.safe_load((REPO / "rules" / "robot.yaml").read_text())
    caps["effectors"].remove("vacuum")
    models = CognitiveModels(users=users, capabilities=caps)
    q = Query("vacuum the living room", "Vacuuming", context=Context(user="father", time="10:00"))
    d = only(models.start(q, vacuum_case(), default_world()), "refuse-missing-effector")
    assert isinstance(d, Refuse) and "vacuum" in d.reason


@pytest.mark.parametrize("time", ["01:00", "23:30", "06:59"])
def test_vacuuming_late_asks_first(models: CognitiveModels, time: str) -> None:
    q = Query("vacuum the living room", "Vacuuming", context=Context(user="father", time=time))
    ask = only(models.start(q, vacuum_case(), default_world()), "ask-before-vacuuming-late")
    assert ask.model == "needs" and ask.topic == "late-night"
    assert ask.text == f"It is late ({time}); vacuuming is noisy. Vacuum anyway?"
    assert models.answered(ask, "yes") == []
    models.start(q, vacuum_case(), default_world())
    stop = only(models.answered(ask, "no"), "stop-vacuuming-when-user-declines")
    assert isinstance(stop, Refuse) and stop.reason == "you decided not to vacuum at night"


def test_a_yes_to_vacuuming_late_is_a_standing_consent_for_that_room(users: UserStore) -> None:
    late = Query("vacuum the living room", "Vacuuming", context=Context(user="father", time="23:40"))
    first = CognitiveModels(users=users)
    ask = only(first.start(late, vacuum_case(), default_world()), "ask-before-vacuuming-late")
    assert first.answered(ask, "yes") == []
    learned = only(first.finished(True), "learn-consent-to-vacuum-late")
    assert dict(learned.args) == {"user": "father", "key": "consent:late-vacuuming:living_room",
                                  "value": "yes"}
    users.set_preference(**learned.args)

    again = CognitiveModels(users=users).start(
        Query("hoover the lounge", "Vacuuming", context=Context(user="father", time="01:10")),
        vacuum_case(), default_world())
    note = only(again, "vacuum-late-with-standing-consent")
    assert (note.model, note.kind) == ("user", "note")
    assert note.change == "vacuum the living room at 01:10 without asking"
    assert "father said yes to vacuuming the living room late before" in note.why
    assert not any(isinstance(d, Ask) for d in again)
    # the consent is the father's, for that room: the mother, or another room, is asked
    mother = Query("vacuum the living room", "Vacuuming", context=Context(user="mother", time="23:40"))
    assert "ask-before-vacuuming-late" in rules(CognitiveModels(users=users).start(
        mother, vacuum_case(), default_world()))
    bedroom = replace(vacuum_case(), subtasks=tuple(
        replace(st, target="bedroom") for st in vacuum_case().subtasks))
    assert "ask-before-vacuuming-late" in rules(CognitiveModels(users=users).start(
        late, bedroom, default_world()))
    # forgotten, it is asked again
    users.forget("father", "consent:late-vacuuming:living_room")
    assert "ask-before-vacuuming-late" in rules(CognitiveModels(users=users).start(
        late, vacuum_case(), default_world()))


@pytest.mark.parametrize("answer, success, user", [("no", True, "father"), ("yes", False, "father"),
                                                   ("yes", True, "daughter")])
def test_no_consent_is_learned_from_a_no_a_failed_run_or_a_child(users: UserStore, answer: str,
                                                                  success: bool, user: str) -> None:
    late = Query("vacuum the living room", "Vacuuming", context=Context(user=user, time="23:40"))
    models = CognitiveModels(users=users)
    ask = only(models.start(late, vacuum_case(), default_world()), "ask-before-vacuuming-late")
    models.answered(ask, answer)
    assert "learn-consent-to-vacuum-late" not in rules(models.finished(success))


@pytest.mark.parametrize("time", ["07:00", "14:00", "21:59", ""])
def test_vacuuming_by_day_does_not_ask(models: CognitiveModels, time: str) -> None:
    q = Query("vacuum the living room", "Vacuuming", context=Context(user="father", time=time))
    assert models.start(q, vacuum_case(), default_world()) == []


# ---- properties of the decisions --------------------------------------------------------------

def test_each_call_returns_only_new_decisions(models: CognitiveModels) -> None:
    case = fig2_case()
    run_fig7(models)
    assert models.before_subtask(sub(case, 3)) == []
    assert models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN) == []


def test_same_inputs_give_identical_decisions(users: UserStore) -> None:
    runs = [run_fig7(CognitiveModels(users=users)) for _ in range(2)]
    again = CognitiveModels(users=users)
    runs += [run_fig7(again), run_fig7(again)]
    assert all(r == runs[0] for r in runs)


def test_every_decision_names_the_defrule_that_made_it(models: CognitiveModels) -> None:
    out = run_fig7(models)
    defined = {r.name for r in models._env.rules()}
    decisions = [d for ds in out.values() for d in ds]
    assert decisions and all(d.rule in defined for d in decisions)
    assert all(d.model in {"task", "interaction", "needs", "user"} for d in decisions)
    assert all((d.change if isinstance(d, Adaptation) else "x") for d in decisions)


def test_methods_before_start_are_a_bug(models: CognitiveModels) -> None:
    with pytest.raises(RuntimeError, match="start"):
        models.before_subtask(sub(fig2_case(), 3))


def test_facts_explain_the_run(models: CognitiveModels) -> None:
    run_fig7(models)
    text = "\n".join(models.facts())
    assert '(plan-object (kind "coke") (state "can"))' in text
    assert "(decision" in text


def test_the_rules_the_manager_relies_on_are_defined(models: CognitiveModels) -> None:
    defined = {r.name for r in models._env.rules()}
    assert {
        "ask-when-object-state-differs", "grasp-type-from-shape", "typed-grasp-for-two-grippers",
        "handover-normally-for-adult", "handover-politely-for-elderly-or-guest",
        "handover-carefully-for-child", "insert-open-door-for-closed-door",
        "skip-find-when-location-fresh", "refuse-over-payload", "refuse-hot-drink-for-child",
        "ask-before-vacuuming-late", "apply-known-state-preference", "learn-accepted-substitution",
        "vacuum-late-with-standing-consent", "learn-consent-to-vacuum-late",
    } <= defined


def test_an_unknown_user_in_the_context_is_a_user_error(models: CognitiveModels) -> None:
    from engine.errors import IdroError

    with pytest.raises(IdroError, match="unknown user 'uncle'"):
        models.start(coke_query(user="uncle"), fig2_case(), default_world())


def door_case(room: str = "bedroom") -> Case:
    door = f"door:{room}"
    return Case(
        f"close-{room}-door", "ClosingDoor", "door", "open", "",
        (F("Location", "string", "bedroom"), F("Identity", "string", "father"),
         F("Time", "time", "23:00"), F("Target", "string", room), F("Noise", "string", "calm")),
        (S(1, "Move_to_location", door, "", (A(1, "InvokePathPlanner", door), A(2, "Navigation", door))),
         S(2, "Open_door", door, "", (A(1, "InvokeArmMotionPlanner", door), A(2, "SwingDoor", "close")))),
    )


def test_a_plan_without_a_state_adopts_the_perceived_one_without_asking(models: CognitiveModels) -> None:
    case = replace(fig2_case(), object_state="", container="")  # as a taught case names it
    models.start(coke_query("father"), case, default_world())
    decisions = models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN)
    assert not any(isinstance(d, Ask) for d in decisions)
    d = only(decisions, "adopt-perceived-state-when-plan-has-none")
    assert (d.kind, dict(d.args)) == ("set-object", {"obj": "coke", "state": "can"})
    grasp = models.before_subtask(sub(case, 3))
    assert "typed-grasp-for-two-grippers" in rules(grasp)  # the shape is known now: GraspCylinder




def test_a_route_across_three_doors_opens_the_closed_one_on_it(models: CognitiveModels) -> None:
    """Routes come from engine/reuse/routes.py as facts: any number of doors, not two hops."""
    rooms = ("hall", "study", "bedroom", "kitchen", "living_room")
    world = WorldFacts(
        rooms=rooms, objects=(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),),
        doors=(DoorFact("d1", ("living_room", "hall"), True), DoorFact("d2", ("hall", "study"), True),
               DoorFact("d3", ("study", "bedroom"), False), DoorFact("d4", ("kitchen", "living_room"), True)),
        people={"son": "bedroom"}, robot_room="living_room")
    start = models.start(coke_query(), fig2_case(), world)
    d = only(start, "insert-open-door-for-closed-door")
    assert dict(d.args)["target"] == "door:d3" and dict(d.args)["before"] == "5"


@pytest.mark.parametrize("speaker,recipient,rule", [
    ("son", "grandmother", "handover-politely-for-elderly-or-guest"),
    ("daughter", "father", "handover-normally-for-adult"),
    ("grandmother", "daughter", "handover-carefully-for-child"),
])
def test_the_hand_over_manner_is_the_recipients_not_the_speakers(models: CognitiveModels, speaker: str,
                                                                recipient: str, rule: str) -> None:
    case = fig2_case()
    models.start(coke_query(speaker, person=recipient), case, default_world())
    assert rule in rules(models.before_subtask(sub(case, 6)))


def test_the_models_say_which_sub_tasks_their_rules_watch():
    from engine.reuse.models import CognitiveModels, watched_subtasks

    models = CognitiveModels()
    assert models.watches("Grasp_object") and models.watches("Handover_object")
    assert not models.watches("Move_to_location") and not models.watches("Find_object")
    named = '(defrule r (current (subtask ?s) (name "Pour_object")) => (assert (x)))'
    assert watched_subtasks([named]) == {"Pour_object"}
    # a rule on whatever sub-task is current watches them all; a commented-out one does not count
    anyone = '(defrule r (current (subtask ?s) (target "kitchen")) => (assert (x)))'
    assert watched_subtasks([named, anyone]) is None
    assert watched_subtasks([named, ";; " + anyone]) == {"Pour_object"}


@pytest.mark.parametrize(("said", "words", "answer", "kind"), [
    ("dispose of that fizzy drink can", "fizzy drink", "the coke", "coke"),
    ("bring me that thingamajig", "thingamajig", "the book, please", "book"),
    ("put that paperback away", "paperback", "the book", "book")])
def test_the_households_name_for_a_thing_is_learned_once_it_said_which(
        users: UserStore, said: str, words: str, answer: str, kind: str) -> None:
    from engine.understand.command import understand
    from engine.understand.lexicon import Lexicon

    world = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),
                          ObjectFact("book1", "book", "box", "box", "living_room", 0.4))
    q = Query(said, "Carrying", context=Context(user="son"), unnamed=words)
    models = CognitiveModels(users=users)
    ask = only(models.start(q, fig2_case(), world), "ask-which-object-for-deictic-command")
    only(models.answered(ask, answer), "set-object-from-named-object")
    learned = only(models.finished(True), "learn-the-households-name-for-a-thing")
    assert dict(learned.args) == {"user": "son", "key": f"thing:{words}", "value": kind}
    # read into the lexicon, the same words name the thing: no question the next time
    lex = Lexicon.load().with_words({}, {words: kind})
    again = understand(said.replace("that", "the"), Context(user="son", location="bedroom"), lex)
    assert again.obj == kind and again.unnamed == ""


def test_a_name_is_not_learned_from_a_task_that_failed(users: UserStore) -> None:
    q = Query("bring me that thingamajig", "Carrying", context=Context(user="son"), unnamed="thingamajig")
    models = CognitiveModels(users=users)
    ask = only(models.start(q, fig2_case(), default_world()), "ask-which-object-for-deictic-command")
    models.answered(ask, "the coke")
    assert models.finished(False) == []
