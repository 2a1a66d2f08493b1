"""Regenerate the shipped seed case library (cases/*.xml) from the skeletons below.

Run: .venv/bin/python bench/make_seed_cases.py [OUTDIR]   (default: cases/)
Kept out of the package on purpose: the XML files are the product, this only writes them.
Shipped cases use only the atomic actions the simulation implements.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from engine.rtdl.io import write_case  # noqa: E402
from engine.rtdl.model import AtomicAction, Case, ContextFeature, Recovery, SubTask  # noqa: E402

A = tuple[str, str] | tuple[str, str, str, int]  # (name, value[, recovery target, retries])


def ctx(location: str, identity: str, time: str, target: str, noise: str) -> tuple[ContextFeature, ...]:
    return (
        ContextFeature("Location", "string", location),
        ContextFeature("Identity", "string", identity),
        ContextFeature("Time", "time", time),
        ContextFeature("Target", "string", target),
        ContextFeature("Noise", "string", noise),
    )


def build(steps: list[tuple[str, str, str, list[A]]]) -> tuple[SubTask, ...]:
    """(sub-task name, target, object, actions) in order -> numbered SubTasks."""
    out = []
    for sid, (name, target, obj, actions) in enumerate(steps, 1):
        acts = []
        for aid, a in enumerate(actions, 1):
            rec = Recovery(a[2], a[3]) if len(a) == 4 else None
            acts.append(AtomicAction(aid, a[0], a[1], rec))
        out.append(SubTask(sid, name, target, obj, tuple(acts)))
    return tuple(out)


def grasp_type(state: str) -> tuple[str, str]:
    return ("box", "GraspBox") if state == "box" else ("cylinder", "GraspCylinder")


def fetch(obj: str, state: str, where: str, *, generic: bool = False) -> list:
    """Find, approach and grasp an object: sub-tasks 1-3 of Fig. 2 (always the first three)."""
    shape, grasp = grasp_type(state)
    return [
        ("Find_object", where, obj, [("FindLocationFromKB", obj), ("FindLocationFromVision", "far-field")]),
        (
            "Move_to_location",
            obj,
            "",
            [
                ("InvokePathPlanner", obj),
                ("Navigation", obj),
                ("FindLocationFromVision", "near-field", "2.1", 2),
            ],
        ),
        (
            "Grasp_object",
            "",
            obj,
            [
                ("CalculateGraspType", "" if generic else shape),
                ("InvokeArmMotionPlanner", obj),
                ("MoveArm", obj),
                ("PreshapeGripper", "" if generic else shape, "3.2", 2),
                ("Grasp", obj) if generic else (grasp, obj),
                ("StowArm", ""),
            ],
        ),
    ]


def go(target: str, first: int, *, find: bool = True) -> list:
    """Find a target and move there; `first` is the number of the Find_object sub-task."""
    steps = []
    if find:
        steps.append(("Find_object", target, "", [("FindLocationFromKB", target)]))
    n = first + (1 if find else 0)
    steps.append(
        ("Move_to_location", target, "", [("InvokePathPlanner", target), ("Navigation", target, f"{n}.1", 2)])
    )
    return steps


def carrying(cid, desc, obj, state, container, c, manner="", generic=False) -> Case:
    steps = fetch(obj, state, c[3], generic=generic) + go("user", 4)
    steps.append(
        ("Handover_object", "user", obj, [("IdentifyUser", "user"), ("HandOver", manner), ("StowArm", "")])
    )
    return Case(cid, "Carrying", obj, state, container, ctx(*c), build(steps), description=desc)


def throwing(cid, desc, obj, state, c) -> Case:
    steps = fetch(obj, state, c[3]) + go("wastebasket", 4)
    steps.append(
        (
            "Throw_object",
            "wastebasket",
            obj,
            [
                ("InvokeArmMotionPlanner", "wastebasket"),
                ("ThrowObject", "wastebasket", "6.1", 1),
                ("StowArm", ""),
            ],
        )
    )
    return Case(cid, "Throwing", obj, state, "", ctx(*c), build(steps), description=desc)


def vacuuming(cid, desc, room, c, coverage="0.9") -> Case:
    steps = go(room, 1, find=False) + [
        (
            "Clean_area",
            room,
            "",
            [
                ("DetectObstacle", ""),
                ("Vacuum", room),
                ("CheckCoverage", coverage, "2.2", 2),
                ("StowArm", ""),
            ],
        )
    ]
    return Case(cid, "Vacuuming", "", "", "", ctx(*c), build(steps), description=desc)


def door(cid, desc, room, action, c) -> Case:
    category = "OpeningDoor" if action == "open" else "ClosingDoor"
    target = f"door:{room}"
    steps = go(target, 1) + [
        (
            "Open_door",
            target,
            "door",
            [
                ("CheckDoorState", ""),
                ("InvokeArmMotionPlanner", target),
                ("SwingDoor", action, "3.2", 2),
                ("CheckDoorState", ""),
                ("StowArm", ""),
            ],
        )
    ]
    state = "closed" if action == "open" else "open"
    return Case(cid, category, "door", state, "", ctx(*c), build(steps), description=desc)


def guiding(cid, desc, person, destination, c, prompt="PromptToUserVoice") -> Case:
    steps = [
        # identified on arrival: from another room the person is not in view yet
        ("Find_object", person, "", [("FindLocationFromKB", person)]),
        ("Move_to_location", person, "", [("InvokePathPlanner", person), ("Navigation", person, "2.1", 2),
                                          ("IdentifyUser", person)]),
        (
            "Get_command",
            person,
            "",
            [
                (prompt, f"please follow me to the {destination.replace('_', ' ')}"),
                ("AskUserConfirmation", "ready?"),
            ],
        ),
        (
            "Move_to_location",
            destination,
            "",
            [("InvokePathPlanner", destination), ("Navigation", destination, "4.1", 2), ("Wait", "2")],
        ),
        (
            "Find_object",
            person,
            "",
            [("IdentifyUser", person, "5.1", 2), (prompt, f"here is the {destination.replace('_', ' ')}")],
        ),
    ]
    return Case(cid, "Guiding", "", "", "", ctx(*c), build(steps), description=desc)


def pushing(cid, desc, obj, state, c, metres="0.2", pull=False) -> Case:
    if pull:  # IDRO's two-finger gripper pulls only what it holds: grasp, pull, put it down
        steps = fetch(obj, state, c[3]) + [
            (
                "Pull_object",
                "",
                obj,
                [(PULL, metres), ("Release", ""), ("CheckStability", ""), ("StowArm", "")],
            ),
        ]
        return Case(cid, "Pulling", obj, state, "", ctx(*c), build(steps), description=desc)
    steps = [
        ("Find_object", c[3], obj, [("FindLocationFromKB", obj), ("FindLocationFromVision", "far-field")]),
        (
            "Move_to_location",
            obj,
            "",
            [
                ("InvokePathPlanner", obj),
                ("Navigation", obj),
                ("FindLocationFromVision", "near-field", "2.1", 2),
            ],
        ),
        (
            "Push_object",
            "",
            obj,
            [
                ("InvokeArmMotionPlanner", obj),
                ("MoveArm", obj),
                ("PushWithArm", metres, "3.1", 2),
                ("CheckStability", ""),
                ("StowArm", ""),
            ],
        ),
    ]
    return Case(cid, "Pushing", obj, state, "", ctx(*c), build(steps), description=desc)


PULL = "PullWithArm"


def putting_away(cid, desc, obj, state, place, c) -> Case:
    steps = fetch(obj, state, c[3]) + go(place, 4)
    steps.append(
        (
            "Place_object",
            place,
            obj,
            [
                ("InvokeArmMotionPlanner", place),
                ("MoveArm", place),
                ("Release", place),
                ("CheckStability", "", "6.1", 1),
                ("StowArm", ""),
            ],
        )
    )
    return Case(cid, "PuttingAway", obj, state, "", ctx(*c), build(steps), description=desc)


def searching(cid, desc, obj, state, c, prompt="PromptToUserVoice") -> Case:
    steps = [
        ("Find_object", c[3], obj, [("FindLocationFromKB", obj), ("FindLocationFromVision", "far-field")]),
        (
            "Move_to_location",
            obj,
            "",
            [
                ("InvokePathPlanner", obj),
                ("Navigation", obj),
                ("FindLocationFromVision", "near-field", "2.1", 2),
            ],
        ),
        ("Find_object", "user", "", [("FindLocationFromKB", "user")]),
        ("Move_to_location", "user", "", [("InvokePathPlanner", "user"), ("Navigation", "user", "4.1", 2)]),
        ("Get_command", "user", "", [(prompt, f"the {obj} is in the {c[3].replace('_', ' ')}")]),
    ]
    return Case(cid, "Searching", obj, state, "", ctx(*c), build(steps), description=desc)


def library() -> list[Case]:
    B, K, L = "bedroom", "kitchen", "living_room"
    return [
        # ---- Carrying: the paper's Fig. 2 case first, exactly as drawn -------------------
        carrying(
            "bring-glass-of-coke",
            "Bring me a glass of coke",
            "coke",
            "glass",
            "glass",
            (B, "father", "01:00", K, "calm"),
            generic=True,
        ),
        carrying(
            "bring-cup-to-grandmother",
            "Bring grandmother a cup",
            "cup",
            "cup",
            "cup",
            (L, "grandmother", "08:00", K, "calm"),
            manner="politely",
        ),
        carrying(
            "bring-bottle-of-water",
            "Bring me a bottle of water",
            "water",
            "bottle",
            "bottle",
            (B, "son", "07:30", K, "normal"),
            manner="normally",
        ),
        carrying(
            "bring-water-to-daughter",
            "Bring the daughter some water",
            "water",
            "bottle",
            "bottle",
            (L, "daughter", "16:00", K, "noisy"),
            manner="carefully",
        ),
        carrying(
            "bring-book-to-father",
            "Bring me the book",
            "book",
            "box",
            "",
            (B, "father", "21:30", L, "calm"),
            manner="normally",
        ),
        carrying(
            "bring-book-to-grandmother",
            "Bring grandmother her book",
            "book",
            "box",
            "",
            (B, "grandmother", "10:00", L, "calm"),
            manner="politely",
        ),
        carrying(
            "bring-can-of-coke-to-guest",
            "Bring the guest a can of coke",
            "coke",
            "can",
            "can",
            (L, "guest", "19:00", K, "noisy"),
            manner="politely",
        ),
        carrying(
            "bring-cup-to-son",
            "Bring me a cup",
            "cup",
            "cup",
            "cup",
            (L, "son", "12:00", K, "normal"),
            manner="normally",
        ),
        carrying(
            "bring-water-to-grandmother-at-night",
            "Bring grandmother water at night",
            "water",
            "bottle",
            "bottle",
            (B, "grandmother", "02:00", K, "calm"),
            manner="carefully",
        ),
        # ---- Throwing ----------------------------------------------------------------------
        throwing(
            "throw-can-into-wastebasket",
            "Throw the can into the wastebasket",
            "coke",
            "can",
            (K, "father", "21:00", K, "calm"),
        ),
        throwing(
            "throw-cup-into-wastebasket",
            "Throw the paper cup away",
            "cup",
            "cup",
            (L, "son", "15:00", K, "normal"),
        ),
        throwing(
            "throw-bottle-into-wastebasket",
            "Throw the empty bottle away",
            "water",
            "bottle",
            (K, "daughter", "18:00", K, "noisy"),
        ),
        throwing(
            "throw-can-for-guest",
            "Throw this can away, please",
            "coke",
            "can",
            (L, "guest", "20:30", L, "noisy"),
        ),
        # ---- Vacuuming ---------------------------------------------------------------------
        vacuuming("vacuum-living-room", "Vacuum the living room", L, (L, "father", "10:00", L, "normal")),
        vacuuming("vacuum-kitchen", "Vacuum the kitchen", K, (K, "grandmother", "09:00", K, "calm")),
        vacuuming(
            "vacuum-bedroom", "Vacuum the bedroom", B, (L, "son", "14:00", B, "normal"), coverage="0.85"
        ),
        vacuuming(
            "vacuum-living-room-evening",
            "Clean the living room floor",
            L,
            (K, "daughter", "17:30", L, "noisy"),
            coverage="0.8",
        ),
        vacuuming(
            "vacuum-living-room-for-father",
            "Vacuum the living room tonight",
            L,
            (B, "father", "22:00", L, "calm"),
        ),
        # ---- OpeningDoor / ClosingDoor --------------------------------------------------------
        door(
            "open-bedroom-door",
            "Open the bedroom door",
            "bedroom",
            "open",
            (L, "grandmother", "11:00", B, "calm"),
        ),
        door(
            "open-kitchen-door", "Open the kitchen door", "kitchen", "open", (L, "father", "07:00", K, "calm")
        ),
        door(
            "open-bedroom-door-for-daughter",
            "Open my door",
            "bedroom",
            "open",
            (B, "daughter", "20:00", B, "normal"),
        ),
        door(
            "open-kitchen-door-for-guest",
            "Could you open the kitchen door",
            "kitchen",
            "open",
            (L, "guest", "18:00", K, "noisy"),
        ),
        door(
            "close-bedroom-door",
            "Close the bedroom door",
            "bedroom",
            "close",
            (B, "father", "23:00", B, "calm"),
        ),
        door(
            "close-kitchen-door",
            "Close the kitchen door",
            "kitchen",
            "close",
            (L, "son", "13:00", K, "noisy"),
        ),
        door(
            "close-bedroom-door-at-night",
            "Shut the bedroom door",
            "bedroom",
            "close",
            (L, "grandmother", "01:00", B, "calm"),
        ),
        # ---- Guiding -----------------------------------------------------------------------
        guiding(
            "guide-guest-to-kitchen",
            "Guide the guest to the kitchen",
            "guest",
            K,
            (L, "guest", "18:30", K, "normal"),
        ),
        guiding(
            "guide-guest-to-living-room",
            "Show the guest to the living room",
            "guest",
            L,
            (K, "guest", "19:30", L, "noisy"),
            prompt="PromptToUserText",
        ),
        guiding(
            "guide-grandmother-to-bedroom",
            "Take grandmother to her bedroom",
            "grandmother",
            B,
            (L, "grandmother", "21:00", B, "calm"),
        ),
        guiding(
            "guide-daughter-to-kitchen",
            "Take me to the kitchen",
            "daughter",
            K,
            (B, "daughter", "07:30", K, "normal"),
        ),
        # ---- Pushing / Pulling -------------------------------------------------------------
        pushing("push-book-away", "Push the book away", "book", "box", (L, "father", "16:00", L, "calm")),
        pushing(
            "push-cup-aside",
            "Push the cup aside",
            "cup",
            "cup",
            (K, "son", "12:30", K, "normal"),
            metres="0.15",
        ),
        pushing(
            "push-water-bottle-back",
            "Push the bottle back",
            "water",
            "bottle",
            (K, "grandmother", "09:30", K, "calm"),
            metres="0.1",
        ),
        pushing(
            "push-coke-can-away", "Push the can away", "coke", "can", (K, "daughter", "17:00", K, "noisy")
        ),
        pushing(
            "pull-book-closer",
            "Pull the book closer",
            "book",
            "box",
            (L, "grandmother", "15:30", L, "calm"),
            pull=True,
        ),
        pushing(
            "pull-cup-closer",
            "Pull the cup toward you",
            "cup",
            "cup",
            (K, "father", "08:30", K, "normal"),
            pull=True,
            metres="0.15",
        ),
        pushing(
            "pull-water-bottle-forward",
            "Pull the bottle forward",
            "water",
            "bottle",
            (K, "son", "19:00", K, "noisy"),
            pull=True,
            metres="0.1",
        ),
        # ---- PuttingAway -------------------------------------------------------------------
        putting_away(
            "put-book-on-shelf",
            "Put the book back on the shelf",
            "book",
            "box",
            "shelf",
            (L, "father", "22:00", L, "calm"),
        ),
        putting_away(
            "put-cup-away",
            "Put the cup away on the shelf",
            "cup",
            "cup",
            "shelf",
            (L, "grandmother", "13:30", K, "normal"),
        ),
        putting_away(
            "put-water-bottle-away",
            "Put the water bottle away on the shelf",
            "water",
            "bottle",
            "shelf",
            (B, "son", "23:30", B, "calm"),
        ),
        putting_away(
            "put-book-away-for-daughter",
            "Tidy up my book",
            "book",
            "box",
            "shelf",
            (B, "daughter", "19:30", B, "noisy"),
        ),
        # ---- Searching ---------------------------------------------------------------------
        searching("find-book", "Where is my book?", "book", "box", (B, "father", "20:00", L, "calm")),
        searching("find-cup", "Find the cup", "cup", "cup", (L, "grandmother", "10:30", K, "calm")),
        searching(
            "find-coke",
            "Is there any coke?",
            "coke",
            "can",
            (L, "son", "22:30", K, "noisy"),
            prompt="PromptToUserText",
        ),
        searching(
            "find-water-bottle",
            "Find my water bottle",
            "water",
            "bottle",
            (K, "daughter", "12:00", K, "normal"),
        ),
    ]


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else ROOT / "cases"
    out.mkdir(parents=True, exist_ok=True)
    cases = library()
    for case in cases:
        (out / f"{case.id}.xml").write_bytes(write_case(case))
    print(f"wrote {len(cases)} cases to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
