"""Offscreen frames of the overview camera (shadows off, no multisampling: ~10 ms at 320x240)."""
from __future__ import annotations

import mujoco
import numpy as np


class Renderer:
    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "overview") -> None:
        self._renderer = mujoco.Renderer(model, height=height, width=width)
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        self._camera = camera

    def render(self, data: mujoco.MjData, camera: str | None = None) -> np.ndarray:
        self._renderer.update_scene(data, camera or self._camera)
        return self._renderer.render().copy()

    def close(self) -> None:
        self._renderer.close()
