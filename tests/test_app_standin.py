"""A stand-in for engine.session.Session with the same surface, for the app's pane tests.

It emits the event stream of Fig. 7's run (and a teach flow) from scripted data; the tests
that need the real engine and simulation live in test_app_real.py. Importable by the other
test_app_* files; it holds no tests itself.
"""
from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from engine import events as ev
from engine.model import AtomicAction, Case, ContextFeature, Provenance, Recovery, SubTask
from engine.query import Context

FIG7_PLAN = (
    (1, "Find_object", "coke", (("FindLocationFromVision", "far-field", None),)),
    (2, "Move_to_location", "kitchen", (("InvokePathPlanner", "shortest", None),
                                        ("Navigation", "", None),
                                        ("FindLocationFromVision", "near-field", Recovery("2.1", 2)))),
    (3, "Grasp_object", "coke", (("CalculateGraspType", "cylinder", None),
                                 ("InvokeArmMotionPlanner", "", None),
                                 ("PreshapeGripper", "cylinder", Recovery("3.2", 2)),
                                 ("GraspCylinder", "", None))),
    (4, "Find_object", "user", (("FindLocationFromKB", "father", None),)),
    (5, "Move_to_location", "user", (("InvokePathPlanner", "shortest", None),
                                     ("Navigation", "", Recovery("5.1", 2)))),
    (6, "Handover_object", "user", (("HandOver", "normally", None),)),
)


def coke_case(case_id: str = "bring-coke-glass", state: str = "glass",
              source: str = "hand-written") -> Case:
    subs = tuple(
        SubTask(sid, name, target=target, obj="coke" if sid < 4 else "",
                actions=tuple(AtomicAction(i + 1, a, v, rec) for i, (a, v, rec) in enumerate(acts)))
        for sid, name, target, acts in FIG7_PLAN
    )
    ctx = (ContextFeature("Location", "string", "bedroom"), ContextFeature("Identity", "string", "father"),
           ContextFeature("Time", "time", "01:00"), ContextFeature("Noise", "string", "calm"))
    return Case(case_id, "Carrying", "coke", state, state, ctx, subs, Provenance(source),
                description="bring the user a coke")


def other_cases() -> list[Case]:
    where = (ContextFeature("Location", "string", "living_room"),)
    find = SubTask(1, "Find_object", "can", "can", (AtomicAction(1, "FindLocationFromVision", "far-field"),))
    throw = SubTask(2, "Throw_object", "wastebasket", "can", (AtomicAction(1, "ThrowObject", ""),))
    throw = Case("throw-can", "Throwing", "can", "empty", "", where, (find, throw),
                 description="throw the can into the wastebasket")
    return [throw]


class StandInCaseBase:
    def __init__(self) -> None:
        self._cases = {c.id: c for c in [coke_case(), *other_cases()]}
        self.problems = ["broken.xml:3: CASE has no ID attribute; add ID=\"...\""]
        self._subs: list[Callable[[Case], None]] = []

    @property
    def cases(self) -> dict[str, Case]:
        return dict(self._cases)

    def subscribe(self, cb: Callable[[Case], None]) -> None:
        self._subs.append(cb)

    def add(self, case: Case) -> None:
        self._cases[case.id] = case
        for cb in self._subs:
            cb(case)


class StandInUsers:
    def ids(self) -> list[str]:
        return ["father", "son", "daughter", "grandmother", "guest"]


class StandInSession:
    """Emits Fig. 7's events from the calling (worker) thread, blocking on the interaction."""

    def __init__(self, interaction: Any, context: Context, *, hold: bool = False) -> None:
        self.interaction = interaction
        self.context = context
        self.casebase = StandInCaseBase()
        self.users = StandInUsers()
        self.last_events: list[ev.Event] = []
        self.cancelled = threading.Event()
        self.hold = hold  # the run waits at the navigation until cancelled (stop tests)
        self.commands: list[str] = []
        self.safe = True
        self._subs: list[Callable[[ev.Event], None]] = []

    def subscribe(self, cb: Callable[[ev.Event], None]) -> None:
        self._subs.append(cb)

    def emit(self, event: ev.Event) -> None:
        self.last_events.append(event)
        for cb in self._subs:
            cb(event)

    def set_context(self, **changes: str) -> None:
        self.context = replace(self.context, **changes)

    def reset_world(self, world: str | None = None, faults: tuple = ()) -> None:
        self.safe = True

    def cancel(self) -> None:
        self.cancelled.set()

    def snapshot(self, label: str = "on demand") -> ev.Snapshot:
        frame = np.zeros((48, 64, 3), dtype=np.uint8)
        frame[:, :32] = (200, 40, 40)
        frame[:, 32:] = (40, 40, 200)
        snap = ev.Snapshot(label, None, frame)
        self.emit(snap)
        return snap

    def command(self, text: str) -> ev.Done:
        self.commands.append(text)
        self.last_events = []
        self.cancelled.clear()
        self.emit(ev.Said(text, self.context.user))
        done = self._teach(text) if text.lower().startswith("teach:") else self._coke()
        self.emit(done)
        return done

    def _coke(self) -> ev.Done:
        self.emit(ev.Understood({"TaskCategory": "Carrying", "Object": "coke", "Target": "kitchen"}))
        feats = {"Location": ("bedroom", "bedroom", 3, 0.0), "Identity": ("father", "father", 3, 0.0),
                 "Time": (self.context.time, "01:00", 3, 0.04),
                 "TaskCategory": ("Carrying", "Carrying", 5, 0.0),
                 "Object": ("coke", "coke", 5, 0.0), "State": ("", "glass", 3, 0.5)}
        self.emit(ev.Retrieved("bring-coke-glass", 0.129, {
            n: {"query": q, "case": c, "weight": w, "distance": d, "contribution": round(w * d * d, 3)}
            for n, (q, c, w, d) in feats.items()}, (("throw-can", 0.81),)))
        self.emit(ev.Adapted("needs", "grippers-substitute-typed-grasp", "Grasp → GraspCylinder"))
        self.safe = False
        for sid, name, _target, acts in FIG7_PLAN:
            self.emit(ev.SubtaskEvent(sid, name, "started", total=len(FIG7_PLAN)))
            for i, (action, value, _rec) in enumerate(acts, 1):
                self.emit(ev.ActionEvent(sid, action, "started", 1, i, value))
                if sid == 1:
                    q = ev.Question("object-state", "I found a can of coke, not a glass. Is a can O.K.?",
                                    options=("can", "glass"))
                    self.emit(q)
                    answer = self.interaction.ask(q)
                    if answer is None:
                        return self._abort("no answer")
                    self.emit(ev.Said(answer, self.context.user))
                    self.emit(ev.Adapted("interaction", "ask-when-object-state-differs",
                                         "coke/glass → coke/can"))
                if sid == 2 and action == "Navigation" and self.hold:
                    self.cancelled.wait(10)
                if self.cancelled.is_set():
                    self.emit(ev.ActionEvent(sid, action, "failed", 1, i, value, "cancelled"))
                    return self._abort("cancelled by the user")
                self.emit(ev.ActionEvent(sid, action, "completed", 1, i, value, elapsed=0.2))
                if action == "PreshapeGripper":
                    self.emit(ev.ActionEvent(sid, "GraspCylinder", "failed", 1, 4, "", "slipped"))
                    self.emit(ev.RecoveryEvent(sid, "GraspCylinder", "3.2", 2, "slipped"))
                    self.emit(ev.ActionEvent(sid, "PreshapeGripper", "started", 2, 3, value))
                    self.emit(ev.ActionEvent(sid, "PreshapeGripper", "completed", 2, 3, value, elapsed=0.3))
            self.emit(ev.SubtaskEvent(sid, name, "completed", total=len(FIG7_PLAN)))
        self.snapshot("handed over")
        new = coke_case("bring-coke-glass-derived", "can", "derived")
        self.casebase.add(new)
        self.emit(ev.Retained(new.id, True, 0.3, "novel"))
        self.safe = True
        return ev.Done("success")

    def _abort(self, reason: str) -> ev.Done:
        self.safe = True  # the real session makes the robot safe before Done
        return ev.Done("aborted", reason)

    def _teach(self, text: str) -> ev.Done:
        task = text.split(":", 1)[1].strip()
        prompt = f"I don't know how to {task!r}. Please teach me, one step per line."
        self.emit(ev.Question("teach", prompt, "interaction", "ask-for-demonstration"))
        steps = self.interaction.demonstrate(prompt)
        if not steps:
            return ev.Done("aborted", "no steps")
        tree = "\n".join(f"{i} {s}" for i, s in enumerate(steps, 1))
        q = ev.Question("teach-confirm", f"I understood:\n{tree}\nShall I do it this way?",
                        options=("yes", "no"))
        self.emit(q)
        answer = self.interaction.ask(q)
        if answer is None or answer.lower().startswith("n"):
            return ev.Done("aborted", "not confirmed")
        self.emit(ev.Said(answer, self.context.user))
        for i, s in enumerate(steps, 1):
            self.emit(ev.SubtaskEvent(i, s, "started", total=len(steps)))
            self.emit(ev.ActionEvent(i, "Navigation", "started", 1, 1))
            self.emit(ev.ActionEvent(i, "Navigation", "completed", 1, 1, elapsed=0.1))
            self.emit(ev.SubtaskEvent(i, s, "completed", total=len(steps)))
        case = Case("water-the-plant", "WateringPlant", "water", "", "", (),
                    tuple(SubTask(i, "Move_to_location", s, "", (AtomicAction(1, "Navigation"),))
                          for i, s in enumerate(steps, 1)), Provenance("taught"), description=task)
        self.casebase.add(case)
        self.emit(ev.Taught(case.id, tuple(steps)))
        self.emit(ev.Retained(case.id, True, 1.0, "taught by demonstration"))
        return ev.Done("success")


def standin_factory(hold: bool = False) -> Callable[[Any, Context], StandInSession]:
    return lambda interaction, context: StandInSession(interaction, context, hold=hold)


def fig7_midrun_events() -> list[ev.Event]:
    """Fig. 7's run up to navigating to the coke, with fixed timings (for SVG snapshots)."""
    feats = {"Location": ("bedroom", "bedroom", 3, 0.0), "Identity": ("father", "father", 3, 0.0),
             "Time": ("12:00", "01:00", 3, 0.04), "TaskCategory": ("Carrying", "Carrying", 5, 0.0),
             "Target": ("kitchen", "kitchen", 3, 0.0), "Object": ("coke", "coke", 5, 0.0),
             "State": ("", "glass", 3, 0.5), "Noise": ("calm", "calm", 2, 0.0)}
    frame = np.zeros((120, 160, 3), dtype=np.uint8)
    frame[:60] = (150, 190, 230)  # a wall
    frame[60:] = (120, 90, 60)  # the floor
    frame[40:90, 70:90] = (200, 20, 30)  # the can
    out: list[ev.Event] = [
        ev.Said("Bring me a coke", "father"),
        ev.Understood({"TaskCategory": "Carrying", "Object": "coke", "State": "", "Target": "kitchen"}),
        ev.Retrieved("bring-glass-of-coke", 0.1291, {
            n: {"query": q, "case": c, "weight": w, "distance": d, "contribution": round(w * d * d, 3)}
            for n, (q, c, w, d) in feats.items()}, (("bring-can-of-coke-to-guest", 0.2113),)),
        ev.Adapted("needs", "grippers-substitute-typed-grasp", "3.5 Grasp → GraspCylinder"),
        ev.Adapted("user", "no-polite-manner-for-adults", "6.1 HandOver := normally"),
        ev.SubtaskEvent(1, "Find_object", "started", total=6),
        ev.ActionEvent(1, "FindLocationFromVision", "started", 1, 1, "far-field"),
        ev.ActionEvent(1, "FindLocationFromVision", "completed", 1, 1, "far-field", elapsed=0.4),
        ev.Question("object-state", "I found a can of coke, not a glass. Is a can O.K.?",
                    options=("can", "glass")),
        ev.Said("A can of coke is also O.K.", "father"),
        ev.Adapted("interaction", "ask-when-object-state-differs", "coke/glass → coke/can"),
        ev.SubtaskEvent(1, "Find_object", "completed", total=6),
        ev.SubtaskEvent(2, "Move_to_location", "started", total=6),
        ev.ActionEvent(2, "InvokePathPlanner", "started", 1, 1, "shortest"),
        ev.ActionEvent(2, "InvokePathPlanner", "completed", 1, 1, "shortest", elapsed=0.1),
        ev.ActionEvent(2, "Navigation", "started", 1, 2),
        ev.ActionEvent(2, "Navigation", "failed", 1, 2, reason="blocked", elapsed=2.1),
        ev.RecoveryEvent(2, "Navigation", "2.1", 2, "blocked"),
        ev.ActionEvent(2, "InvokePathPlanner", "started", 2, 1, "shortest"),
        ev.ActionEvent(2, "InvokePathPlanner", "completed", 2, 1, "shortest", elapsed=0.1),
        ev.ActionEvent(2, "Navigation", "started", 2, 2),
        ev.Snapshot("navigating to the coke", None, frame),
    ]
    return out
