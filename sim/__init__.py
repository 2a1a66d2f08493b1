"""The MuJoCo house and mobile manipulator behind engine.robot.Robot."""
from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "osmesa")  # before mujoco is imported anywhere below

from sim.simrobot import SimRobot  # noqa: E402

__all__ = ["SimRobot"]
