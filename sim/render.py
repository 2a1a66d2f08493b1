"""Offscreen frames of the house's cameras (shadows off, no multisampling: ~10 ms at 320x240).

Two views, by the names the engine's `Robot.snapshot(camera=...)` uses: `overview`, the
top-down camera over the whole house, and `robot`, the head camera the robot's vision uses
(sim/perception.py casts its rays from it).
"""
from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
from mujoco.gl_context import GLContext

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
    """Offscreen frames of one model at a time; `rebind` moves it to the next world's model.

    Built on MuJoCo's own parts (a GL context, an MjrContext, an MjvScene) rather than
    `mujoco.Renderer`, which binds them to one MjModel for good: a world reload used to build a
    new renderer, ~30 ms of a sweep run's fixed cost (most of it the scene's 10,000 geoms)."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "overview") -> None:
        if width > model.vis.global_.offwidth or height > model.vis.global_.offheight:
            raise ValueError(f"a {width}x{height} frame exceeds the model's offscreen buffer "
                             f"({model.vis.global_.offwidth}x{model.vis.global_.offheight})")
        self._width, self._height = width, height
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._option = mujoco.MjvOption()
        self._camera = camera_name(camera)
        self._gl: Any = GLContext(width, height)
        self._context: mujoco.MjrContext | None = None
        self._scene: mujoco.MjvScene | None = None
        self._model = model
        self._key: tuple[Any, ...] = ()
        try:
            self._bind(model)
        except BaseException:
            self.close()
            raise

    @property
    def model(self) -> mujoco.MjModel:
        return self._model

    def rebind(self, model: mujoco.MjModel) -> bool:
        """Render `model` from now on; True when the GL state built for the last one is kept.

        What an MjrContext copies from its model (visual settings, extent-scaled fog and shadow
        distances, materials, planes, meshes, textures) must be equal, and the model must have no
        meshes, textures, height fields, skins or flexes (uploaded data we do not compare);
        otherwise the context (and scene) are built anew, in the same GL context."""
        _set_clip(model)
        if _plain(model) and _context_key(model) == self._key:
            self._model = model
            return True
        self._bind(model)
        return False

    def _bind(self, model: mujoco.MjModel) -> None:
        if model.vis.global_.offwidth < self._width or model.vis.global_.offheight < self._height:
            raise ValueError("the new model's offscreen buffer is smaller than the frame")
        _set_clip(model)
        key = _context_key(model)
        self._gl.make_current()
        if self._context is not None:
            self._context.free()
            self._context = None
        if self._scene is None or not (_plain(model) and _plain(self._model)):
            self._scene = mujoco.MjvScene(model, maxgeom=10000)
            self._scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            self._scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._context)
        self._model, self._key = model, key

    def render(self, data: mujoco.MjData, camera: str | None = None) -> np.ndarray:
        """A frame of `camera` (a view name: overview | robot), HxWx3 uint8."""
        if self._context is None or self._scene is None:
            raise RuntimeError("render after close")
        name = camera_name(camera) if camera else self._camera
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        cam.fixedcamid = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_CAMERA, name)
        if cam.fixedcamid < 0:
            raise ValueError(f"the model has no camera {name!r}")
        mujoco.mjv_updateScene(self._model, data, self._option, None, cam,
                               mujoco.mjtCatBit.mjCAT_ALL.value, self._scene)
        self._gl.make_current()
        mujoco.mjr_render(self._rect, self._scene, self._context)
        frame = np.empty((self._height, self._width, 3), dtype=np.uint8)
        mujoco.mjr_readPixels(frame, None, self._rect, self._context)
        return np.flipud(frame).copy()  # GL's rows run bottom-up

    def close(self) -> None:
        if self._gl is None:
            return
        if self._context is not None:
            self._gl.make_current()
            self._context.free()
            self._context = None
        self._gl.free()
        self._gl = None


def _set_clip(model: mujoco.MjModel) -> None:
    extent = float(model.stat.extent) or 1.0
    model.vis.map.znear = NEAR_M / extent  # visual only: physics and rays do not read it
    model.vis.map.zfar = FAR_M / extent


_ASSETS = ("nmesh", "ntex", "nhfield", "nskin", "nflex")
_VISUAL = ("global_", "quality", "headlight", "map", "scale", "rgba")


def _plain(model: mujoco.MjModel) -> bool:
    """No uploaded assets: the GL state depends on the model only through `_context_key`."""
    return not any(getattr(model, n, 0) for n in _ASSETS)


def _context_key(model: mujoco.MjModel) -> tuple[Any, ...]:
    """What mjr_makeContext reads from a model, for a model without uploaded assets: every
    visual setting, the extent (fog and shadow distances scale by it), the materials' texture
    use and the geoms' types, sizes and materials (planes become display lists)."""
    visual = tuple((part, name, np.asarray(getattr(getattr(model.vis, part), name)).tobytes())
                   for part in _VISUAL for name in dir(getattr(model.vis, part))
                   if not name.startswith("_"))
    arrays = tuple(np.asarray(getattr(model, n)).tobytes() for n in
                   ("geom_type", "geom_size", "geom_matid", "geom_dataid", "mat_texid",
                    "mat_texrepeat", "mat_texuniform"))
    return (float(model.stat.extent), model.ngeom, model.nmat,
            tuple(getattr(model, n, 0) for n in _ASSETS), visual, arrays)
