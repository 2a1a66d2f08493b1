"""idro export: the plan as a BehaviorTree.CPP v4 tree, a py_trees tree and a PDDL problem.

Each format has a test that fails on a broken export; the py_trees tree of the Fig. 7 run with
its near-field recovery, ticked on the MuJoCo house, does what the Robot Task Manager did.
"""
from __future__ import annotations

import json
import re
import threading
import time
from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.store import CaseBase
from engine.errors import IdroError
from engine.export import btcpp, btcpp_check, pddl, pytrees
from engine.export.model import CONFIRM, ExportPlan, Part, Step, from_case, from_dict, to_dict
from engine.export.runlog import from_run
from engine.export.tree import FALLBACK, RETRY, build
from engine.paths import shipped_cases_dir
from engine.robot import ActionRequest, DoorFact, ObjectFact, Outcome, RobotStatus, WorldFacts
from engine.rtdl.model import Recovery
from engine.rtdl.taxonomy import Taxonomy

TAXONOMY = Taxonomy.load()
SHIPPED = CaseBase(shipped_cases_dir())
FIG7 = "bring-glass-of-coke"


def fig7() -> ExportPlan:
    return from_case(SHIPPED.get(FIG7), SHIPPED.cases)


def fig7_xml() -> str:
    return btcpp.to_xml(fig7(), TAXONOMY)


# ---- the tree every format shares ---------------------------------------------------------------

def _find(node, kind, name_part=""):
    if node.kind == kind and name_part in node.name:
        return node
    for c in node.children:
        got = _find(c, kind, name_part)
        if got is not None:
            return got
    return None


def test_a_recovery_route_is_a_fallback_over_a_bounded_retry_from_its_target():
    root = build(fig7())
    guard = _find(root, FALLBACK, "recover 2.3")
    retry = guard.children[0]
    assert retry.kind == RETRY and retry.attempts == 3  # RETRIES="2": two more tries
    assert [leaf.step.key for leaf in retry.leaves()] == ["2.1", "2.2", "2.3"]
    ask = guard.children[-1]
    assert ask.leaves()[0].step.name == CONFIRM  # the retry question is its own node


def test_each_sub_task_is_a_sequence_of_its_steps_in_plan_order():
    root = build(fig7())
    main = root.children[0]
    assert [c.name for c in main.children[1:]] == [
        "1 Find_object kitchen", "2 Move_to_location coke", "3 Grasp_object", "4 Find_object user",
        "5 Move_to_location user", "6 Handover_object user"]
    first_pass = [leaf.step.key for leaf in main.leaves() if leaf.step.id > 0]
    keys = [s.key for _, s in fig7().steps()]
    assert list(dict.fromkeys(first_pass)) == keys


def _plan(routes: dict[str, Recovery]) -> ExportPlan:
    parts = tuple(Part(s, "Move_to_location", "kitchen", "", tuple(
        Step(s, a, "Navigation", "kitchen", routes.get(f"{s}.{a}")) for a in (1, 2, 3))) for s in (1, 2))
    return ExportPlan("p", "Carrying", "coke", "can", "son", parts)


def test_a_route_back_into_an_earlier_sub_task_spans_both_sub_tasks():
    root = build(_plan({"2.2": Recovery("1.2", 1)}))
    guard = _find(root, FALLBACK, "recover 2.2")
    assert [leaf.step.key for leaf in guard.children[0].leaves()] == ["1.2", "1.3", "2.1", "2.2"]
    inner = guard.children[0].children[0].children
    assert [n.name for n in inner] == ["1 Move_to_location kitchen", "2 Move_to_location kitchen"]


def test_crossing_routes_are_widened_to_nest():
    root = build(_plan({"1.3": Recovery("1.1", 1), "2.1": Recovery("1.2", 1)}))
    outer = _find(root, FALLBACK, "recover 2.1")
    assert outer.children[0].leaves()[0].step.key == "1.1"  # widened back to the outer start
    assert _find(outer.children[0], FALLBACK, "recover 1.3") is not None


# ---- BehaviorTree.CPP ---------------------------------------------------------------------------

def test_every_shipped_case_exports_to_a_tree_the_schema_accepts():
    for case in SHIPPED:
        xml = btcpp.to_xml(from_case(case, SHIPPED.cases), TAXONOMY)
        assert btcpp_check.problems(xml, TAXONOMY) == [], case.id


def test_the_tree_is_btcpp_v4_with_ports_and_a_model_of_every_atomic_action():
    xml = fig7_xml()
    assert '<root BTCPP_format="4" main_tree_to_execute="bring-glass-of-coke">' in xml
    assert re.search(r'<FindLocationFromVision name="2.3 FindLocationFromVision" subtask="Move_to_location" '
                     r'target="coke" object="coke" value="near-field" state="\{state\}"', xml)
    assert '<RetryUntilSuccessful name="retry from 2.1" num_attempts="3">' in xml
    model = btcpp.nodes_model(TAXONOMY)
    declared = {a.get("ID"): {p.get("name") for p in a.iter("input_port")} for a in model}
    assert set(TAXONOMY.actions) <= set(declared)
    assert declared["HandOver"] == {"subtask", "target", "object", "state", "user", "value"}
    assert "value" not in declared["StowArm"]  # no value param, no value port


def _swap(old: str, new: str):
    def broken(xml: str) -> str:
        assert old in xml, old
        return xml.replace(old, new, 1)
    return broken


BROKEN = {
    "an unknown node": _swap('<StowArm name="3.6 StowArm"', '<StowArms name="3.6 StowArm"'),
    "a port the node does not have": _swap('<StowArm name="3.6', '<StowArm speed="fast" name="3.6'),
    "a value outside the enum": _swap('value="far-field"', 'value="mid-field"'),
    "a retry without its bound": _swap(' num_attempts="3"', ""),
    "a retry bound that is no integer": _swap('num_attempts="3"', 'num_attempts="three"'),
    "a sub-task with no steps": lambda xml: re.sub(
        r'(<Sequence name="4 Find_object user">).*?</Sequence>', r"\1</Sequence>", xml, count=1, flags=re.S),
    "not BTCPP_format 4": _swap('BTCPP_format="4"', 'BTCPP_format="3"'),
    "a main tree that does not exist": _swap('main_tree_to_execute="bring-glass-of-coke"',
                                             'main_tree_to_execute="x"'),
    "a missing model entry": _swap('<Action ID="Pour">', '<Action ID="Pours">'),
    "mismatched tags": _swap("</Fallback>", "</Sequence>"),
}


@pytest.mark.parametrize("broken", sorted(BROKEN))
def test_a_broken_tree_fails_validation(broken):
    xml = BROKEN[broken](fig7_xml())
    assert xml != fig7_xml()
    assert btcpp_check.problems(xml, TAXONOMY), broken


def test_behaviortree_cpp_loads_the_tree_and_ticks_the_plan_in_order():
    pytest.importorskip("behaviortreepy", reason="BehaviorTree.CPP's Python binding is not installed")
    status, ticked = btcpp_check.tick_in_btcpp(fig7_xml(), TAXONOMY)
    assert status == "SUCCESS"
    assert [t.split()[0] for t in ticked] == [s.key for _, s in fig7().steps()]


def test_behaviortree_cpp_retries_from_the_route_target_when_the_step_fails():
    pytest.importorskip("behaviortreepy", reason="BehaviorTree.CPP's Python binding is not installed")
    fails = {"2.3 FindLocationFromVision": 1}

    def status(name: str) -> bool:
        if fails.get(name):
            fails[name] -= 1
            return False
        return True

    result, ticked = btcpp_check.tick_in_btcpp(fig7_xml(), TAXONOMY, status)
    keys = [t.split()[0] for t in ticked]
    assert result == "SUCCESS" and keys[2:8] == ["2.1", "2.2", "2.3", "2.1", "2.2", "2.3"]


def test_behaviortree_cpp_refuses_a_malformed_tree():
    pytest.importorskip("behaviortreepy", reason="BehaviorTree.CPP's Python binding is not installed")
    for broken in ("an unknown node", "mismatched tags", "a retry bound that is no integer"):
        with pytest.raises(IdroError, match="BehaviorTree.CPP refuses"):
            btcpp_check.tick_in_btcpp(BROKEN[broken](fig7_xml()), TAXONOMY)


# ---- py_trees -----------------------------------------------------------------------------------

class Body:
    """A body that answers from a script (a unit test of the leaves' lifecycle; the round trip
    below runs the real SimRobot): `fail` names the steps' first failures, `hold` an action that
    runs until cancelled."""

    def __init__(self, fail: dict[str, int] | None = None, hold: str = "") -> None:
        self.fail, self.hold = dict(fail or {}), hold
        self.requests: list[ActionRequest] = []
        self.cancelled = threading.Event()
        self.stopped = 0

    def execute(self, request: ActionRequest) -> Outcome:
        self.requests.append(request)
        if request.action == self.hold:
            self.cancelled.wait(5)
            return Outcome(False, "cancelled")
        if self.fail.get(request.action):
            self.fail[request.action] -= 1
            return Outcome(False, "injected")
        return Outcome(True)

    def cancel(self) -> None:
        self.cancelled.set()

    def safe_stop(self) -> Outcome:
        self.stopped += 1
        return Outcome(True)

    def status(self) -> RobotStatus:
        return RobotStatus(None, True, False, "bedroom", (0.0, 0.0, 0.0), 0.0)


def test_the_pytrees_tree_runs_the_plan_and_recovers_along_the_route():
    body = Body(fail={"PreshapeGripper": 1})
    outcome, done = pytrees.replay(fig7(), body, TAXONOMY)
    ran = done.log
    keys = [f"{s}.{a}" for s, a, _, _ in ran]
    assert outcome == "success"
    assert keys[6:12] == ["3.2", "3.3", "3.4", "3.2", "3.3", "3.4"]  # back to 3.2, as the route says
    assert ("3", "failed") == (str(ran[8][0]), ran[8][3])
    first = body.requests[0]
    assert (first.action, first.target, first.obj, first.state, first.user, first.subtask) == (
        "FindLocationFromKB", "kitchen", "coke", "glass", "father", "Find_object")  # ports, blackboard


def test_an_exhausted_route_asks_and_without_an_answer_stops_safely():
    body = Body(fail={"PreshapeGripper": 9})
    outcome, done = pytrees.replay(fig7(), body, TAXONOMY)  # no one to ask: the question fails
    ran = done.log
    assert outcome == "failed" and body.stopped == 1
    assert [a for _, _, a, st in ran if st == "failed"].count("PreshapeGripper") == 3


def test_interrupting_the_tree_cancels_the_running_action_and_waits_for_it():
    import py_trees

    body = Body(hold="Navigation")
    tree_body = pytrees.Body(body)
    root = pytrees.to_pytrees(fig7(), tree_body, TAXONOMY)
    tree = py_trees.trees.BehaviourTree(root)
    for _ in range(5000):  # until the tree is running Navigation (each tick is quick)
        tree.tick()
        if body.requests and body.requests[-1].action == "Navigation":
            break
        time.sleep(0.001)
    tree.tick()
    root.stop(py_trees.common.Status.INVALID)  # a higher priority interrupts: terminate(INVALID)
    assert body.cancelled.is_set()  # cancelled, and stop() returned only once the action ended
    assert body.requests[-1].action == "Navigation"
    tree_body.pool.shutdown(wait=True)


def test_the_exported_pytrees_module_builds_the_same_tree(tmp_path):
    import importlib.util

    import py_trees

    path = tmp_path / "bring_bt.py"
    path.write_text(pytrees.to_module(fig7(), "bring_bt"), encoding="utf-8")
    spec = importlib.util.spec_from_file_location("bring_bt", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    built = module.create_tree(Body())
    direct = pytrees.to_pytrees(fig7(), pytrees.Body(Body()), TAXONOMY)
    names = [b.name for b in built.iterate()]
    assert names == [b.name for b in direct.iterate()] and len(names) > 40
    assert isinstance(built, py_trees.composites.Selector)
    assert from_dict(to_dict(fig7())) == fig7()


# ---- a run's plan read back -----------------------------------------------------------------------

def _events(*extra: dict) -> list[dict]:
    return [
        {"event": "said", "text": "Bring me a coke", "user": "son"},
        {"event": "understood", "query": {"Object": "coke", "State": "", "TaskCategory": "Carrying",
                                          "Location": "bedroom"}},
        {"event": "retrieved", "case_id": FIG7, "distance": 0.17},
        {"event": "adapted", "model": "task", "rule": "accept-perceived-state", "kind": "set-object",
         "change": "coke/glass -> coke/can"},
        {"event": "subtask", "subtask": 3, "name": "Grasp_object", "status": "started", "target": "",
         "obj": "coke"},
        *extra,
        {"event": "done", "outcome": "success", "reason": ""},
    ]


def _act(a: int, name: str, status: str, attempt: int = 1) -> dict:
    return {"event": "action", "subtask": 3, "action": name, "status": status, "attempt": attempt,
            "action_id": a, "value": "coke"}


def _write(tmp_path: Path, events: list[dict]) -> Path:
    path = tmp_path / "run.jsonl"
    path.write_text("".join(json.dumps(e) + "\n" for e in events), encoding="utf-8")
    return path


def test_a_run_export_keeps_what_ran_the_repair_and_the_case_bounds(tmp_path):
    path = _write(tmp_path, _events(
        _act(2, "InvokeArmMotionPlanner", "completed"), _act(4, "PreshapeGripper", "completed"),
        _act(5, "GraspCylinder", "failed"),
        {"event": "replanned", "rule": "regrasp-after-slip", "reason": "slipped", "change": "",
         "resume": "3.2"},
        _act(2, "InvokeArmMotionPlanner", "completed"), _act(4, "PreshapeGripper", "completed"),
        _act(5, "GraspCylinder", "completed", 2)))
    plan = from_run(path, SHIPPED.cases)
    (part,) = plan.parts
    steps = {s.key: s for s in part.steps}
    assert (plan.obj, plan.state, plan.user, plan.location, plan.outcome) == ("coke", "can", "son", "bedroom",
                                                                             "success")
    assert [s.key for s in part.steps] == ["3.2", "3.4", "3.5"]
    assert steps["3.5"].repairs[0].rule == "regrasp-after-slip" and steps["3.5"].repairs[0].resume == "3.2"
    assert steps["3.4"].route == Recovery("3.2", 2)  # the case's bound, though the run never used it
    guard = _find(build(plan), FALLBACK, "recover 3.5")
    assert [c.name for c in guard.children] == ["3.2 to 3.5", "repair regrasp-after-slip"]


def test_a_run_export_without_the_case_bounds_routes_by_the_attempts_used(tmp_path):
    path = _write(tmp_path, _events(
        _act(4, "PreshapeGripper", "failed"),
        {"event": "recovery", "subtask": 3, "action": "PreshapeGripper", "to": "3.2", "attempt": 1},
        {"event": "question", "id": "object-state:coke", "text": "Is a can O.K.?", "rule": "ask-when"},
        {"event": "said", "text": "no, leave it", "user": "user"},
        _act(2, "InvokeArmMotionPlanner", "completed"), _act(4, "PreshapeGripper", "completed", 2)))
    plan = from_run(path, {})
    steps = {s.key: s for s in plan.parts[0].steps}
    assert steps["3.4"].route == Recovery("3.2", 1)
    assert steps["3.q1"].name == CONFIRM and steps["3.q1"].asked_by == "ask-when"
    assert steps["3.q1"].answer == "no, leave it"  # the tree goes on on a no, as the run did
    from engine.scenario import ScriptedInteraction, parse_scenario

    for said, ok in (("no", True), ("yes", False)):
        answers = ScriptedInteraction(parse_scenario(
            {"user": "son", "turns": [{"say": "bring me a coke"}, {"answer": said}]}, "t").turns)
        answers.next_command()
        outcome, body = pytrees.replay(replace(plan, parts=(replace(plan.parts[0], steps=(steps["3.q1"],)),)),
                                       Body(), TAXONOMY, answers)
        assert body.asked == ["Is a can O.K.?"] and (outcome == "success") == ok


def test_a_repair_that_searches_another_room_is_a_fallback_branch_with_the_new_target(tmp_path):
    find = {"event": "subtask", "subtask": 1, "name": "Find_object", "status": "started", "target": "kitchen",
            "obj": "coke"}

    def look(status: str) -> dict:
        return {"event": "action", "subtask": 1, "action": "FindLocationFromVision", "status": status,
                "action_id": 2, "value": "far-field"}

    def search(room: str, before: str) -> dict:
        return {"event": "replanned", "rule": "search-nearest-unsearched-room", "resume": "1.2",
                "rebound": [f"1 Find_object target {before} -> {room}"]}

    events = _events()[:4] + [find, look("failed"), search("living_room", "kitchen"), look("failed"),
                              search("bedroom", "living_room"), dict(find, target="bedroom"),
                              look("completed"), _events()[-1]]
    plan = from_run(_write(tmp_path, events), SHIPPED.cases)
    assert plan.parts[0].target == "kitchen"  # where the plan looked first
    guard = _find(build(plan), FALLBACK, "recover 1.2")
    rooms = [b.leaves()[0].part.target for b in guard.children]
    assert rooms == ["kitchen", "living_room", "bedroom"]  # first the case's room, then each repair's


def test_the_retry_question_a_run_asked_is_the_trees_own(tmp_path):
    asked = "I could not move the bedroom door (door stuck). Shall I try it once more?"
    path = _write(tmp_path, _events(
        _act(2, "InvokeArmMotionPlanner", "completed"), _act(4, "PreshapeGripper", "failed"),
        {"event": "recovery", "subtask": 3, "action": "PreshapeGripper", "to": "3.2", "attempt": 1},
        _act(4, "PreshapeGripper", "failed", 2),
        {"event": "question", "id": "retry:3:PreshapeGripper", "text": asked,
         "rule": "ask-to-retry-when-recovery-exhausted"}))
    plan = from_run(path, SHIPPED.cases)
    assert [s.key for s in plan.parts[0].steps] == ["3.2", "3.4"]  # no confirmation step for it
    ask = _find(build(plan), FALLBACK, "recover 3.4").children[-1]
    assert ask.leaves()[0].step.value == asked


@pytest.mark.parametrize(("text", "message"), [
    ("not json\n", "run.jsonl:1: not a JSON line"),
    ('{"event": "said", "text": "hi", "user": "son"}\n[1]\n', "run.jsonl:2: a line without an \"event\""),
    ('{"event": "done", "outcome": "failed"}\n', "no command in this run reused a case"),
    ('{"event": "retrieved", "case_id": "x"}\n{"event": "action", "status": "failed", "action": "Wait"}\n',
     "an event IDRO did not write ('action'"),
])
def test_a_file_that_is_no_run_is_one_clear_error(tmp_path, text, message):
    path = tmp_path / "run.jsonl"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(IdroError, match=re.escape(message)):
        from_run(path, {})


# ---- PDDL ---------------------------------------------------------------------------------------

WORLD = WorldFacts(
    rooms=("bedroom", "kitchen", "living_room"),
    objects=(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen"),
             ObjectFact("cup", "cup", "cup", "cylinder", "kitchen")),
    doors=(DoorFact("bedroom", ("bedroom", "living_room"), False),
           DoorFact("kitchen", ("kitchen", "living_room"), True)),
    people={"father": "bedroom"}, robot_room="living_room")


def test_the_pddl_problem_states_the_world_and_the_goal():
    text = pddl.to_pddl(fig7(), WORLD)
    assert "(:domain bring)" in text and "(:goal (and (user_has coke_can)))" in text
    for fact in ("(robot_at living_room)", "(connected bedroom living_room)", "(at coke_can kitchen)",
                 "(user_at bedroom)", "(hand_empty)"):
        assert fact in text


def test_a_task_the_domain_cannot_state_is_refused():
    vacuum = from_case(SHIPPED.get("vacuum-kitchen"), SHIPPED.cases)
    with pytest.raises(IdroError, match="states no goal for a Vacuuming task"):
        pddl.to_pddl(vacuum, WORLD)


def test_a_pddl_planner_solves_the_problem_and_its_plan_reaches_the_goal():
    pytest.importorskip("up_pyperplan", reason="the bench extra (Unified Planning, pyperplan) is absent")
    steps = pddl.solve(pddl.to_pddl(fig7(), WORLD))
    assert steps == ["(move living_room kitchen)", "(pick coke_can kitchen)", "(move kitchen living_room)",
                     "(move living_room bedroom)", "(handover coke_can bedroom)"]
    broken = pddl.to_pddl(fig7(), WORLD).replace("(connected kitchen living_room)", "")
    broken = broken.replace("(connected living_room kitchen)", "")
    assert pddl.solve(broken) is None  # the kitchen cut off: a broken problem has no plan


# ---- the command line ---------------------------------------------------------------------------

def _cli(*argv: str) -> int:
    from idro_tui.cli import main

    return main(list(argv))


def test_idro_export_writes_named_files_for_each_format(tmp_path, case_dir, capsys):
    for fmt, name in (("btcpp", "bring-glass-of-coke.xml"), ("pytrees", "bring_glass_of_coke_bt.py")):
        assert _cli("export", FIG7, "--format", fmt, "--cases", str(case_dir), "-o", str(tmp_path),
                    "--check") == 0
        assert (tmp_path / name).is_file()
        said = capsys.readouterr()
        assert said.out.strip() == str(tmp_path / name)
        assert ("BehaviorTree.CPP loaded it" if fmt == "btcpp" else "builds a py_trees tree") in said.err \
            or "not loaded in BehaviorTree.CPP" in said.err
    assert btcpp_check.problems((tmp_path / "bring-glass-of-coke.xml").read_text(), TAXONOMY) == []
    assert _cli("export", FIG7, "--cases", str(case_dir), "-o", str(tmp_path / "new") + "/") == 0
    assert (tmp_path / "new" / "bring-glass-of-coke.xml").is_file()
    assert _cli("export", FIG7, "--cases", str(case_dir), "-o", "-") == 0
    assert capsys.readouterr().out.count("<root BTCPP_format") == 1


def test_idro_export_of_a_run_names_the_file_for_the_run(tmp_path, case_dir, capsys):
    run = _write(tmp_path, _events(_act(2, "InvokeArmMotionPlanner", "completed")))
    out = tmp_path / "out"
    out.mkdir()
    assert _cli("export", "--run", str(run), "--cases", str(case_dir), "-o", str(out), "--check") == 0
    written = out / "run-bring-glass-of-coke.xml"
    assert capsys.readouterr().out.strip() == str(written)
    assert 'name="3.2 InvokeArmMotionPlanner"' in written.read_text()
    assert _cli("export", "--run", str(run), "--command", "2", "--cases", str(case_dir)) == 2
    assert "give --command 1..1" in capsys.readouterr().err


@pytest.mark.parametrize(("argv", "message"), [
    (("export", "no-such-case"), "no case 'no-such-case'"),
    (("export",), "give a case id or --run"),
    (("export", FIG7, "--run", "x.jsonl"), "give a case id or --run"),
    (("export", "--run", "missing.jsonl"), "cannot read the run"),
    (("export", "vacuum-kitchen", "--format", "pddl"), "states no goal"),
])
def test_bad_input_is_one_line_and_exit_2(argv, message, case_dir, capsys):
    assert _cli(*argv, "--cases", str(case_dir)) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


# ---- the round trip on the MuJoCo house -----------------------------------------------------------

@pytest.mark.sim
def test_the_pytrees_replay_of_the_fig7_run_with_its_recovery_does_what_the_manager_did(robot, tmp_path):
    """Fig. 7 with step 10's failure (scenarios/fault_near_field.yaml): two sim runs."""
    from engine.export.roundtrip import roundtrip
    from engine.scenario import load_scenario
    from tests.simsteps import SCENARIOS

    trip = roundtrip(robot, load_scenario(SCENARIOS / "fault_near_field.yaml"), tmp_path / "cases")
    manager, tree = trip.manager, trip.tree
    assert manager.outcome == "success"
    failed = [a for a in manager.actions if a[3] == "failed"]
    assert failed == [(2, 3, "FindLocationFromVision", "failed")]  # the recovery happened
    assert tree.actions == manager.actions  # the same actions, the same recovery, in order
    assert tree.asked == manager.asked == ("I found a can of coke, not a glass. Is a can of coke O.K.?",)
    assert (tree.outcome, tree.world, tree.holding) == (manager.outcome, manager.world, manager.holding)
    grasp = {s.name for p in trip.plan.parts for s in p.steps if p.name == "Grasp_object"}
    assert "GraspCylinder" in grasp and trip.plan.state == "can"  # the adapted plan, not the case
    handed = [o for o in manager.world.objects if o.owner]
    assert [(o.id, o.owner) for o in handed] == [("coke_can", "son")]  # what the run achieved
    problem = pddl.to_pddl(trip.plan, trip.world_before)
    assert "(user_has coke_can)" in problem and "(user_at bedroom)" in problem  # its goal in PDDL
    assert "coke_can" not in pddl.to_pddl(replace(trip.plan, obj="cup"), manager.world)  # the son's now


def test_the_btcpp_and_pytrees_trees_have_the_same_structure():
    from lxml import etree

    xml = etree.fromstring(fig7_xml().encode()).find("BehaviorTree")
    tags = {"Sequence": "Sequence", "Fallback": "Selector", "RetryUntilSuccessful": "Retry"}

    def shape_xml(el):
        kind = tags.get(el.tag, "leaf")
        return (kind, el.get("name"), tuple(shape_xml(c) for c in el if isinstance(c.tag, str)))

    def shape_bt(b):
        kind = type(b).__name__ if type(b).__name__ in ("Sequence", "Selector", "Retry") else "leaf"
        return (kind, b.name, tuple(shape_bt(c) for c in b.children))

    root = pytrees.to_pytrees(fig7(), pytrees.Body(None), TAXONOMY)
    assert shape_xml(xml[0]) == shape_bt(root)


def test_a_replayed_tree_leaves_nothing_on_the_process_wide_blackboard():
    import py_trees

    before = set(py_trees.blackboard.Blackboard.clients)
    pytrees.replay(fig7(), Body(), TAXONOMY)
    assert set(py_trees.blackboard.Blackboard.clients) == before
