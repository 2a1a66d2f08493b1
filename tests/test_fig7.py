"""The paper's reference run (Fig. 7), end to end headless: real rules, real MuJoCo, real files."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from engine import events as ev

pytestmark = pytest.mark.sim
REPO = Path(__file__).resolve().parent.parent


def _run(scenario: Path, case_dir: Path, *extra: str) -> tuple[int, list[dict], str]:
    proc = subprocess.run(
        [sys.executable, "-m", "idro_tui.cli", "run", str(scenario), "--json", "--cases", str(case_dir),
         *extra],
        capture_output=True, text=True, timeout=240, cwd=REPO,
    )
    events = [json.loads(line) for line in proc.stdout.splitlines() if line.strip()]
    return proc.returncode, events, proc.stderr


def _index(events: list[dict], start: int, pred) -> int:
    for i in range(start, len(events)):
        if pred(events[i]):
            return i
    raise AssertionError(f"no event after #{start} matches; events from there: "
                         + "\n".join(json.dumps(e) for e in events[start:start + 40]))


def _act(name: str, status: str = "completed", value: str | None = None, subtask: int | None = None):
    def pred(e: dict) -> bool:
        return (e["event"] == "action" and e["action"] == name and e["status"] == status
                and (value is None or e["value"] == value)
                and (subtask is None or e["subtask"] == subtask))
    return pred


def test_bring_me_a_coke_shows_the_twenty_steps_of_fig7_in_order(case_dir: Path, tmp_path: Path) -> None:
    code, events, err = _run(REPO / "scenarios" / "fig7_bring_coke.yaml", case_dir,
                             "--snapshots", str(tmp_path / "snaps"))
    assert code == 0, err
    i = _index(events, 0, lambda e: e["event"] == "said" and e["text"] == "Bring me a coke")  # 1
    i = _index(events, i, lambda e: e["event"] == "retrieved" and e["case_id"] == "bring-glass-of-coke")  # 2
    i = _index(events, i, lambda e: e["event"] == "subtask" and e["status"] == "started")  # 3
    i = _index(events, i, _act("FindLocationFromVision", value="far-field"))  # 4
    assert events[i]["percepts"]["state"] == "can"
    i = _index(events, i, lambda e: e["event"] == "question" and "can" in e["text"].lower())  # 5
    i = _index(events, i, lambda e: e["event"] == "said" and "also o.k." in e["text"].lower())  # 6
    i = _index(events, i, lambda e: e["event"] == "adapted" and "can" in e["change"])  # 7
    i = _index(events, i, _act("InvokePathPlanner"))  # 8
    i = _index(events, i, _act("Navigation"))  # 9
    i = _index(events, i, _act("FindLocationFromVision", value="near-field"))  # 10
    i = _index(events, i, lambda e: e["event"] == "adapted" and "cylinder" in e["change"].lower())  # 11
    i = _index(events, i, lambda e: e["event"] == "adapted" and e["model"] == "needs"
               and "GraspCylinder" in e["change"])  # 12
    i = _index(events, i, _act("InvokeArmMotionPlanner"))  # 13
    i = _index(events, i, _act("PreshapeGripper"))  # 14
    i = _index(events, i, _act("GraspCylinder"))  # 15
    i = _index(events, i, _act("InvokePathPlanner", subtask=5))  # 16
    i = _index(events, i, _act("Navigation", subtask=5))  # 17
    i = _index(events, i, lambda e: e["event"] == "adapted" and e["model"] == "user"
               and "normally" in e["change"])  # 18
    i = _index(events, i, _act("HandOver", value="normally"))  # 19
    assert events[i]["percepts"]["at_hand"] < 0.1, "the can must end at the user's hand (sim-measured)"
    # 20: the adapted plan (a can, a cylinder grasp) is retained as a new case
    i = _index(events, i, lambda e: e["event"] == "retained")  # 20
    assert (events[i]["novel"], events[i]["case_id"]) == (True, "bring-can-of-coke-to-son")
    assert "state can (not glass)" in events[i]["reason"] and "bring-glass-of-coke" in events[i]["reason"]
    assert events[-1] == {"event": "done", "outcome": "success", "reason": ""}
    assert list((tmp_path / "snaps").glob("*.png")), "a snapshot after each sub-task"
    # The new case is in the user's case base, not the repository's, and says what was done.
    from engine.rtdl.io import parse_case

    kept = parse_case(case_dir / "bring-can-of-coke-to-son.xml")
    assert (kept.description, kept.obj, kept.object_state, kept.container) == (
        "Bring me a can of coke", "coke", "can", "can")
    grasp = [a for st in kept.subtasks for a in st.actions if a.name.startswith(("Grasp", "Calculate"))]
    assert [(a.name, a.value) for a in grasp] == [("CalculateGraspType", "cylinder"),
                                                  ("GraspCylinder", "coke")]
    assert kept.provenance.derived_from == "bring-glass-of-coke" and kept.feature("Identity") == "son"
    assert not (REPO / "cases" / "bring-can-of-coke-to-son.xml").exists()


def test_fig7_run_again_retrieves_its_case_asks_nothing_and_retains_none(case_dir: Path) -> None:
    scenario = REPO / "scenarios" / "fig7_bring_coke.yaml"
    first = _run(scenario, case_dir)
    code, events, err = _run(scenario, case_dir)
    assert first[0] == 0 and code == 0, first[2] + err
    assert [e["novel"] for e in first[1] if e["event"] == "retained"] == [True]
    assert next(e for e in events if e["event"] == "retrieved")["case_id"] == "bring-can-of-coke-to-son"
    assert not [e for e in events if e["event"] == "question"]
    kept = [e for e in events if e["event"] == "retained"]
    assert [(e["novel"], e["case_id"]) for e in kept] == [(False, "bring-can-of-coke-to-son")]
    assert sorted(p.name for p in case_dir.glob("bring-can-of-coke*.xml")) == [
        "bring-can-of-coke-to-guest.xml", "bring-can-of-coke-to-son.xml"]


@pytest.mark.parametrize(
    ("scenario", "failing", "back_to"),
    [
        ("fault_near_field.yaml", "FindLocationFromVision", "2.1"),  # Fig. 7 step 10 -> 7/8
        ("fault_preshape.yaml", "PreshapeGripper", "3.2"),  # step 14 -> 13
        ("fault_navigation_to_user.yaml", "Navigation", "5.1"),  # step 17 -> 16
    ],
)
def test_fig7_recovery_branches_go_back_and_succeed(case_dir: Path, scenario: str, failing: str,
                                                    back_to: str) -> None:
    code, events, err = _run(REPO / "scenarios" / scenario, case_dir)
    assert code == 0, err
    rec = [e for e in events if e["event"] == "recovery"]
    assert rec and rec[0]["action"] == failing and rec[0]["to"] == back_to
    failed = _index(events, 0, _act(failing, status="failed"))
    _index(events, failed, _act(failing))  # the retried step completes afterwards
    assert events[-1]["outcome"] == "success"


def test_event_json_names_match_the_contract() -> None:
    assert ev.Retrieved("x", 0.1).to_json()["event"] == "retrieved"
    assert set(ev.ActionEvent(1, "Grasp", "started").to_json()) >= {"subtask", "action", "status", "attempt"}
    assert set(ev.Done("success").to_json()) == {"event", "outcome", "reason"}
