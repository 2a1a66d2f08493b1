"""Every household member has a body: away ones are parked out of the house, and
`place_person` stands one in a room at a free spot the robot reaches for a hand-over."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from engine.reuse.users import UserStore
from engine.robot import ActionRequest
from engine.scenario import ScriptedInteraction
from engine.session import Session
from engine.understand.query import Context
from sim.house import HIDDEN_GROUP, PERSON_HAND
from sim.planning import build_grid

pytestmark = pytest.mark.sim
HOUSEHOLD = UserStore().ids()


def plan_to(robot, pid: str):
    return robot.execute(ActionRequest("InvokePathPlanner", subtask="Move_to_location",
                                       target=pid, user=pid))


def test_every_member_has_a_body_and_the_unplaced_are_away(robot):
    robot.load_world("default")
    sim = robot.sim
    assert set(HOUSEHOLD) >= {"father", "mother", "son", "daughter", "grandmother", "guest"}
    assert robot.world_facts().people == {"father": "bedroom", "son": "bedroom"}
    for pid in HOUSEHOLD:
        body = sim.model.body(f"person_{pid}")
        assert body.mocapid[0] >= 0
        assert sim.model.equality(f"give_cup_{pid}").id >= 0  # a hand-over weld for everyone
        geom = sim.model.geom(f"person_{pid}")
        if pid in ("father", "son"):
            assert sim.person_room(pid) == "bedroom" and geom.contype[0] == 1
        else:  # away: outside the walls, not colliding, neither rendered nor seen
            assert sim.person_room(pid) == "outside"
            assert (geom.contype[0], geom.conaffinity[0], geom.group[0]) == (0, 0, HIDDEN_GROUP)
    out = robot.execute(ActionRequest("FindLocationFromKB", subtask="Find_object", target="user",
                                      user="grandmother"))
    assert not out.ok and "not in the house" in out.reason


@pytest.mark.parametrize(("pid", "room"), [("grandmother", "living_room"), ("daughter", "kitchen"),
                                           ("mother", "bedroom")])
def test_a_placed_member_stands_free_facing_the_room_and_is_reachable(robot, pid, room):
    robot.load_world("default")
    assert robot.place_person(pid, room)
    facts = robot.world_facts()
    assert facts.people == {"father": "bedroom", "son": "bedroom", pid: room}
    sim = robot.sim
    x, y = sim.person_xy(pid)
    # Free: the body clears walls, furniture, places, objects and the others (their bounding boxes).
    skip = set(sim.robot_bodies) | {sim.model.body(f"person_{pid}").id}
    assert build_grid(sim.model, sim.data, sim.bounds, skip, inflate=0.2).free(x, y)
    # Facing into the room: the hand is on the room's side and the robot has room in front of it.
    hand = sim.site_pos(f"hand_{pid}")
    assert sim.world.room_at(hand[0], hand[1]) == room
    ahead = (x + (hand[0] - x) / PERSON_HAND[0] * 0.9, y + (hand[1] - y) / PERSON_HAND[0] * 0.9)
    assert sim.grid().free(*ahead)
    out = plan_to(robot, pid)
    assert out.ok, out.reason
    end = out.percepts["goal"]  # where the robot will stand: the hand-over ring
    assert math.hypot(end[0] - hand[0], end[1] - hand[1]) == pytest.approx(0.6, abs=0.06)
    # Already there: left alone. Unknown ids and rooms: False, nothing changes.
    assert robot.place_person(pid, room) and sim.person_xy(pid) == (x, y)
    assert not robot.place_person("stranger", room)
    assert not robot.place_person(pid, "attic")
    assert robot.world_facts().people == facts.people and sim.person_xy(pid) == (x, y)
    # Sent away: out of the facts and of the house; the robot no longer finds them.
    assert robot.place_person(pid, "")
    assert pid not in robot.world_facts().people and sim.person_room(pid) == "outside"
    assert not plan_to(robot, pid).ok


def test_moving_a_member_to_another_room(robot):
    robot.load_world("default")
    assert robot.place_person("father", "kitchen")
    assert robot.world_facts().people == {"father": "kitchen", "son": "bedroom"}
    assert plan_to(robot, "father").ok


def test_grandmother_in_the_living_room_is_brought_the_cup(robot, case_dir: Path):
    interaction = ScriptedInteraction(())  # the robot is not expected to ask anything
    session = Session(robot, cases_dir=case_dir, interaction=interaction, world="default",
                      context=Context(user="grandmother", location="living_room", time="11:00"))
    assert robot.place_person("grandmother", "living_room")  # the engine does this too
    done = session.command("bring me the cup")
    assert done.outcome == "success", (done.reason, interaction.unanswered, session.last_events[-6:])
    sim = robot.sim
    assert sim.people.handed.get("cup") == "grandmother"
    assert sim.person_room("grandmother") == "living_room"
    dist = sim.obj_pos("cup") - sim.site_pos("hand_grandmother")
    assert float((dist ** 2).sum()) ** 0.5 < 0.1


def test_a_closed_door_to_the_room_searched_is_opened_before_the_search(robot, tmp_path):
    from engine import events as ev
    from engine.scenario import Answer, Say

    world = {"base": "default", "doors": [{"id": "kitchen", "between": ["living_room", "kitchen"],
                                           "at": [5.0, 2.35], "width": 1.1, "open": False}],
             "people": {"son": {"room": "bedroom", "position": [2.9, 6.5], "yaw": -90}}}
    session = Session(robot, cases_dir=tmp_path / "cases",
                      interaction=ScriptedInteraction([Say("Bring me a coke"), Answer("yes")]),
                      context=Context(user="son", location="bedroom", time="13:00"), world=world)
    done = session.command("Bring me a coke")
    assert done.outcome == "success", done.reason
    started = [e.name for e in session.last_events
               if isinstance(e, ev.SubtaskEvent) and e.status == "started"]
    assert started[:2] == ["Open_door", "Find_object"]
    assert not any(isinstance(e, ev.Replanned) for e in session.last_events)  # found where believed


def test_a_person_guided_somewhere_stays_there_through_the_next_task(robot, tmp_path):
    # identified again at the destination (guiding's last check), they have arrived: the next
    # task's drives do not take them along
    from engine.scenario import Answer, Say

    world = {"base": "default", "people": {
        "mother": {"room": "kitchen", "position": [6.3, 1.0], "yaw": 90},
        "grandmother": {"room": "living_room", "position": [3.5, 1.6], "yaw": 0}}}
    interaction = ScriptedInteraction([Say("take grandma to the bedroom"), Answer("yes"),
                                       Say("vacuum the kitchen")])
    session = Session(robot, cases_dir=tmp_path / "cases", world=world, interaction=interaction,
                      context=Context(user="mother", location="kitchen", time="10:00"))
    done = session.command(interaction.next_command() or "")
    assert done.outcome == "success", done.reason
    assert robot.sim.people.follower is None
    assert session.command(interaction.next_command() or "").outcome == "success"
    assert robot.world_facts().people["grandmother"] == "bedroom"


def test_a_room_is_reached_even_when_the_spot_nearest_its_centre_is_walled_off(robot, tmp_path):
    # the living room's centre is under the coffee table; the free spot nearest it is a pocket
    # between the table, the chair and grandma: the goal is the nearest spot the robot can reach
    from engine.scenario import Answer, Say

    world = {"base": "default", "people": {
        "grandmother": {"room": "living_room", "position": [3.5, 1.6], "yaw": 0},
        "son": {"room": "bedroom", "position": [2.9, 6.5], "yaw": -90}}}
    interaction = ScriptedInteraction([Say("Lead the boy to the living room"), Answer("yes")])
    session = Session(robot, cases_dir=tmp_path / "cases", world=world, interaction=interaction,
                      context=Context(user="grandmother", location="living_room", time="19:30"))
    done = session.command(interaction.next_command() or "")
    assert done.outcome == "success", done.reason
    assert robot.world_facts().people["son"] == "living_room"
    assert robot.sim.people.follower is None  # arrived: he stays


@pytest.mark.parametrize(("speaker", "where", "text", "guided"), [
    ("daughter", "kitchen", "take grandma to the kitchen", "grandmother"),
    ("father", "bedroom", "show the guest the way to the kitchen", "guest"),
    ("guest", "kitchen", "lead me to the living room", "guest")])
def test_a_person_led_past_the_chair_walks_round_it(robot, tmp_path, speaker, where, text, guided):
    """The one led walks the robot's way, which keeps clear of things, not a straight line to it
    (found by the held-out corpus: grandma, led to the kitchen, pushed the chair 0.85 m)."""
    from engine.scenario import Answer, ScriptedInteraction
    from engine.session import Session
    from engine.understand.query import Context

    spots = {"mother": [3.5, 1.6], "grandmother": [1.3, 1.6], "guest": [3.0, 1.2]}
    world = {"base": "default", "people": {p: {"room": "living_room", "position": xy, "yaw": 90}
                                           for p, xy in spots.items() if p != speaker}}
    session = Session(robot, cases_dir=tmp_path / "cases", context=Context(user=speaker, location=where,
                                                                           time="10:00"),
                      interaction=ScriptedInteraction([Answer("yes")] * 3), world=world)
    chair = robot.sim.obj_pos("chair").copy()
    done = session.command(text)
    assert done.outcome == "success", done.reason
    assert robot.world_facts().people[guided] == ("living_room" if "living" in text else "kitchen")
    assert float(((robot.sim.obj_pos("chair") - chair) ** 2).sum() ** 0.5) < 0.05


@pytest.mark.parametrize(("speaker", "where", "text", "guided"), [
    ("daughter", "living_room", "bring me back to my bedroom", "daughter"),
    ("father", "kitchen", "show the guest to the bedroom", "guest"),
    ("father", "living_room", "walk me to the bedroom", "father")])
def test_the_one_led_is_known_on_arrival_right_behind_the_robot(robot, tmp_path, speaker, where, text,
                                                                guided):
    """Arrived, the robot turns to the one it led: walking right behind it, through the door
    they are sensed close by (ultrasonic ring) even when the door frame hides their head from the
    camera (found by the held-out corpora: 'I could not find you' after guiding them there).
    Run as the held-out harness runs a command: its household placed, judged from the sim."""
    from sweeps.heldout import Command, run_one

    cmd = Command("t", speaker, where, "21:00", text, {"effect": "guided", "person": guided,
                                                       "room": "bedroom"})
    rec = run_one(robot, cmd, tmp_path / "cases")
    assert (rec.verdict, rec.outcome, rec.questions) == ("success", "success", []), rec.reason
