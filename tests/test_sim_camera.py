"""The robot's own view: its head camera rendered off-screen beside the overview."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from engine import events as ev
from engine.session import Session

pytestmark = pytest.mark.sim


def test_robot_camera_renders_the_house_not_the_overview(robot, tmp_path: Path) -> None:
    robot.load_world("default")
    overview = robot.snapshot(camera="overview")
    view = robot.snapshot(str(tmp_path / "robot.png"), camera="robot")
    assert view.shape == overview.shape == (240, 320, 3) and view.dtype == np.uint8
    assert (tmp_path / "robot.png").stat().st_size > 2000
    assert view.std() > 20  # a floor, furniture and walls, not one flat colour
    assert np.abs(view.astype(int) - overview).mean() > 20  # another picture, not the same


def test_robot_camera_sees_the_floor_just_in_front(robot) -> None:
    """The near clip plane is in metres: the floor a metre ahead is drawn, not left black."""
    robot.load_world("default")
    bottom = robot.snapshot(camera="robot")[-40:]
    assert (bottom.max(axis=2) > 30).mean() > 0.9


def test_robot_camera_turns_with_the_robot(robot) -> None:
    from engine.robot import ActionRequest

    robot.load_world("default")
    before = robot.snapshot(camera="robot")
    out = robot.execute(ActionRequest("GoLeft", value="90"))
    assert out.ok, out.reason
    after = robot.snapshot(camera="robot")
    assert np.abs(after.astype(int) - before).mean() > 10


def test_unknown_camera_is_refused(robot) -> None:
    robot.load_world("default")
    with pytest.raises(ValueError, match="unknown camera 'ceiling'"):
        robot.snapshot(camera="ceiling")


def test_session_snapshot_says_which_camera(robot, case_dir: Path, tmp_path: Path) -> None:
    from engine.scenario import ScriptedInteraction

    session = Session(robot, cases_dir=case_dir, interaction=ScriptedInteraction([]),
                      snapshots_dir=tmp_path / "snaps")
    seen: list[ev.Event] = []
    session.subscribe(seen.append)
    robot_view = session.snapshot("look", camera="robot")
    session.camera = "robot"
    default = session.snapshot("after sub-task")
    overview = session.snapshot("above", camera="overview")
    assert [e.camera for e in seen if isinstance(e, ev.Snapshot)] == ["robot", "robot", "overview"]
    assert robot_view.to_json()["camera"] == "robot" and "frame" not in robot_view.to_json()
    assert np.abs(default.frame.astype(int) - overview.frame).mean() > 20
    assert Path(robot_view.path or "").is_file()
