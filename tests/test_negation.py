"""A negated command is not carried out: the robot says so and does not move (real SimRobot)."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine import events as ev
from tests.simsteps import run_scenario

REPO = Path(__file__).resolve().parent.parent


def _run(robot, tmp_path: Path, turns):
    """`turns` in the Fig. 7 setting (the son in the bedroom at 01:00)."""
    return run_scenario(robot, tmp_path, "fig7_bring_coke", turns)


@pytest.mark.sim
@pytest.mark.parametrize(("text", "reply"), [
    ("please do not vacuum the kitchen", "All right, I will not vacuum the kitchen."),
    ("don't bring me the coke", "All right, I will not bring you the coke."),
])
def test_a_negated_command_is_not_carried_out(robot, tmp_path, text, reply) -> None:
    from engine.scenario import Say

    robot.load_world("default", ())
    before = robot.status()
    [done], events = _run(robot, tmp_path, [Say(text)])
    assert done.outcome == "success" and done.reason.startswith("not done, as asked"), done
    assert [e.text for e in events if isinstance(e, ev.Reply)] == [reply]
    assert not any(isinstance(e, ev.ActionEvent | ev.SubtaskEvent | ev.Question | ev.Retained)
                   for e in events)
    after = robot.status()
    assert (after.room, after.holding, after.pose) == (before.room, before.holding, before.pose)


@pytest.mark.sim
def test_dont_forget_to_bring_the_coke_still_brings_it(robot, tmp_path) -> None:
    from engine.scenario import Answer, Say

    text = "don't forget to bring me a coke"
    [done], events = _run(robot, tmp_path, [Say(text), Answer("no, a can is fine")])
    assert done.outcome == "success", done
    assert any(isinstance(e, ev.ActionEvent) and e.action == "HandOver" and e.status == "completed"
               for e in events)


@pytest.mark.sim
@pytest.mark.parametrize(("answers", "outcome", "asked"), [
    (["not sure", "yes"], "success", 2),  # unclear: asked again, then the yes goes ahead
    (["what?", "hmm, I don't know", "pardon?"], "stopped", 3),  # never a clear answer: not led
])
def test_an_unclear_answer_to_ready_is_asked_again_never_taken_as_a_yes(robot, tmp_path, answers,
                                                                         outcome, asked) -> None:
    from engine.scenario import Answer, ScriptedInteraction, load_scenario
    from engine.session import Session

    scenario = load_scenario(REPO / "scenarios" / "guide_guest.yaml")
    interaction = ScriptedInteraction([*scenario.turns[:1], *(Answer(a) for a in answers)])
    session = Session(robot, cases_dir=tmp_path / "cases", context=scenario.context,
                      interaction=interaction, world=scenario.world, repairs=False)
    events: list[ev.Event] = []
    session.subscribe(events.append)
    done = session.command(interaction.next_command() or "")
    ready = [e for e in events if isinstance(e, ev.Question) and e.text.endswith("ready?")]
    assert len(ready) == asked, [e.text for e in ready]
    led = [e for e in events if isinstance(e, ev.ActionEvent) and e.action == "Navigation"
           and e.status == "completed" and e.value == "kitchen"]
    assert (done.outcome == "success") == (outcome == "success"), done
    assert bool(led) == (outcome == "success")  # the guest is led to the kitchen only on a yes
