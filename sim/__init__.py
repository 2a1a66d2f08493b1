"""The MuJoCo house and mobile manipulator behind engine.robot.Robot.

`SimRobot` is imported on first use (PEP 562), so reading a world file (`sim.world`,
`sim.worldcheck`) does not load MuJoCo and OpenGL: `idro retrieve`, `idro cases` and
`idro worlds validate` start without them.
"""
from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

os.environ.setdefault("MUJOCO_GL", "osmesa")  # before mujoco is imported anywhere below

if TYPE_CHECKING:
    from sim.simrobot import SimRobot

__all__ = ["SimRobot"]


def __getattr__(name: str) -> Any:
    if name == "SimRobot":
        from sim.simrobot import SimRobot

        return SimRobot
    raise AttributeError(f"module 'sim' has no attribute {name!r}")
