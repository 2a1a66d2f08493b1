"""The held-out harness sets each run up where its expected effect does not hold yet
(sweeps/heldout.py scenario_of): a command to open a door starts with it closed, a person to be
led to a room waits in another. Without it a corpus that does not say so (corpus C did not)
judges a correct "it is already open" as a refusal of a doable command."""
from __future__ import annotations

import pytest

from engine import events as ev
from sweeps.heldout import Command, household, judge, scenario_of


@pytest.mark.parametrize("door", ["bedroom", "kitchen"])
def test_a_door_to_be_opened_starts_closed(door):
    world = scenario_of(Command("t", "father", "kitchen", "10:00", "open it", {"effect": "door_open",
                                                                          "door": door}))["world"]
    assert world["doors"] == [{"id": door, "open": False}]


def test_the_doors_a_corpus_names_closed_are_the_ones_closed():
    cmd = Command("t", "father", "kitchen", "10:00", "open it", {"effect": "door_open", "door": "bedroom"},
                  closed_doors=("kitchen", "bedroom"))
    assert [d["id"] for d in scenario_of(cmd)["world"]["doors"]] == ["kitchen", "bedroom"]


@pytest.mark.parametrize("person", sorted(household()["usual_rooms"]))
def test_a_person_to_be_led_somewhere_waits_elsewhere(person):
    room = household()["usual_rooms"][person]
    speaker = "guest" if person != "guest" else "father"
    cmd = Command("t", speaker, "kitchen", "10:00", "take them there",
                  {"effect": "guided", "person": person, "room": room})
    assert scenario_of(cmd)["world"]["people"][person]["room"] != room


def _house(chair: list[float]) -> dict:
    return {"objects": {"chair": {"kind": "chair", "pos": chair, "handed": "", "held": False}},
            "doors": {}, "people": {"father": "living_room"}, "standing": {"father": [2.0, 1.0]},
            "baskets": [], "furniture": {}}


@pytest.mark.parametrize(("after", "verdict"), [([3.4, 2.8, 0.23], "success"),   # 0.28 m nearer
                                                ([3.8, 3.2, 0.23], "wrong")])   # pushed away
def test_a_pull_is_judged_by_the_thing_ending_nearer_the_speaker(after, verdict):
    # what the gripper cannot hold is pulled by a push from its far side (rules/needs.clp): the
    # effect, the chair nearer the speaker, decides; a push away from them is still wrong
    cmd = Command("t", "father", "living_room", "10:00", "pull the chair over to me",
                  {"effect": "pulled", "object": "chair"})
    pushed = [ev.ActionEvent(4, "PushWithArm", "completed", value="0.2")]
    v = judge(cmd, _house([3.6, 3.0, 0.23]), _house(after), pushed, "success", "", 0)
    assert v.verdict == verdict
