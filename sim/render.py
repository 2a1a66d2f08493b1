"""Offscreen frames of the house's cameras (shadows off, no multisampling: ~10 ms at 320x240).

Two views, by the names the engine's `Robot.snapshot(camera=...)` uses: `overview`, the
top-down camera over the whole house, and `robot`, the head camera the robot's vision uses
(sim/perception.py casts its rays from it).
"""
from __future__ import annotations

import mujoco
import numpy as np

# The view's name -> the MJCF camera (sim/house.py).
CAMERAS = {"overview": "overview", "robot": "head_cam"}
# Clip planes in metres. MuJoCo scales `<map znear zfar>` by the model's extent, which the
# parked fault obstacle at (-50, -50) stretches to ~60 m: the head camera then clipped the
# first 3 m in front of the robot (the floor and the table it faces rendered black).
NEAR_M, FAR_M = 0.03, 100.0


def camera_name(view: str) -> str:
    """The MJCF camera of a view; an unknown view is a bug of the caller (ValueError)."""
    try:
        return CAMERAS[view]
    except KeyError:
        raise ValueError(f"unknown camera {view!r}; known: {', '.join(CAMERAS)}") from None


class Renderer:
    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "overview") -> None:
        extent = float(model.stat.extent) or 1.0
        model.vis.map.znear = NEAR_M / extent  # visual only: physics and rays do not read it
        model.vis.map.zfar = FAR_M / extent
        self._renderer = mujoco.Renderer(model, height=height, width=width)
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        self._camera = camera_name(camera)

    def render(self, data: mujoco.MjData, camera: str | None = None) -> np.ndarray:
        """A frame of `camera` (a view name: overview | robot), HxWx3 uint8."""
        self._renderer.update_scene(data, camera_name(camera) if camera else self._camera)
        return self._renderer.render().copy()

    def close(self) -> None:
        self._renderer.close()
