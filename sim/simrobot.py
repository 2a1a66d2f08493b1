"""SimRobot: engine.robot.Robot on a MuJoCo house, run by one long-lived sim thread."""
from __future__ import annotations

import atexit
import math
import queue
import threading
import weakref
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from engine.errors import IdroError
from engine.robot import ActionRequest, DoorFact, ObjectFact, Outcome, RobotStatus, WorldFacts
from sim import act_household, act_manip, act_move
from sim import faults as faults_mod
from sim import world as world_mod
from sim.core import CONTROL_DT, ActionFailed, Cancelled, Sim
from sim.render import Renderer

HANDLERS = {**act_move.HANDLERS, **act_manip.HANDLERS, **act_household.HANDLERS}
_STOP = object()
_FRAMES = object()  # wake-up: serve pending snapshot requests


class SimRobot:
    """A Robot whose body is simulated; every public method is safe to call from any thread."""

    def __init__(self, world: str | Mapping[str, Any] = "default", *,
                 render_size: tuple[int, int] = (320, 240),
                 faults: Sequence[Mapping[str, Any]] = ()) -> None:
        self._render_size = render_size
        self._cancel = threading.Event()
        self._inbox: queue.Queue[Any] = queue.Queue()
        self._frames: queue.Queue[queue.Queue[Any]] = queue.Queue()
        self._sim: Sim | None = None
        self._renderer: Renderer | None = None
        self._closed = False
        self._thread = threading.Thread(target=self._loop, name="idro-sim", daemon=True)
        self._thread.start()
        atexit.register(_close_ref, weakref.ref(self))
        try:
            self.load_world(world, faults)
        except BaseException:
            self.close()
            raise

    # ---- the sim thread --------------------------------------------------------------------
    def _loop(self) -> None:
        while True:
            item = self._inbox.get()
            if item is _STOP:
                break
            if item is _FRAMES:
                self._serve_frames()
                continue
            fn, reply = item
            try:
                reply.put((True, fn()))
            except BaseException as exc:  # handed back to the caller's thread
                reply.put((False, exc))
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def _serve_frames(self) -> None:
        """Render for every waiting snapshot(); runs between control ticks and between calls."""
        while True:
            try:
                reply = self._frames.get_nowait()
            except queue.Empty:
                return
            try:
                reply.put((True, self._renderer.render(self.sim.data)))  # type: ignore[union-attr]
            except Exception as exc:
                reply.put((False, exc))

    def _call(self, fn: Callable[[], Any]) -> Any:
        if self._closed:
            raise RuntimeError("SimRobot is closed")
        if threading.current_thread() is self._thread:
            return fn()
        reply: queue.Queue[Any] = queue.Queue(maxsize=1)
        self._inbox.put((fn, reply))
        ok, value = reply.get()
        if not ok:
            raise value
        return value

    @property
    def sim(self) -> Sim:
        if self._sim is None:
            raise RuntimeError("no world loaded")
        return self._sim

    # ---- Robot -----------------------------------------------------------------------------
    def load_world(self, world: str | Mapping[str, Any],
                   faults: Sequence[Mapping[str, Any]] = ()) -> None:
        spec = world_mod.load(world)
        parsed = faults_mod.parse(faults)
        for f in parsed.items:
            if f.obj and f.obj not in {o.id for o in spec.objects}:
                raise IdroError(f"fault {f.kind}: no object {f.obj!r} in world {spec.name}")
            if f.door and f.door not in {d.id for d in spec.doors}:
                raise IdroError(f"fault stuck_door: no door {f.door!r} in world {spec.name}")

        self._cancel.clear()

        def build() -> None:
            self._sim = Sim(spec, parsed, self._cancel)
            self._after(self._sim, "")  # moved_object faults without `after` fire at once
            if self._renderer is not None:
                self._renderer.close()
            self._renderer = Renderer(self._sim.model, *self._render_size)
            self._sim.on_tick = self._serve_frames  # live frames while an action runs

        self._call(build)

    def execute(self, request: ActionRequest) -> Outcome:
        self._cancel.clear()
        return self._call(lambda: self._execute(request))

    def _execute(self, req: ActionRequest) -> Outcome:
        sim = self.sim
        t0 = sim.sim_time
        handler = HANDLERS.get(req.action)
        if handler is None:
            return Outcome(False, f"not supported by this robot: {req.action}", {}, 0.0)
        injected = sim.faults.injected_failure(req.action, req.value)
        if injected is not None:
            return Outcome(False, injected, {}, 0.0)
        try:
            percepts = handler(sim, req)
        except Cancelled:
            self._hold_still(sim)
            return Outcome(False, "cancelled", {}, sim.sim_time - t0)
        except ActionFailed as exc:
            return Outcome(False, exc.reason, _plain(dict(exc.percepts)), sim.sim_time - t0)
        self._after(sim, req.action)
        return Outcome(True, "", _plain(percepts), sim.sim_time - t0)

    @staticmethod
    def _after(sim: Sim, action: str) -> None:
        """moved_object faults fire when their action completes."""
        for f in sim.faults.of("moved_object"):
            if f.left > 0 and f.after == action and f.obj in sim.obj_ids:
                f.used += 1
                o = sim.objects[f.obj]
                if isinstance(f.to, str):
                    room = next((r for r in sim.world.rooms if r.name == f.to), None)
                    if room is None:
                        continue
                    free = sim.grid().nearest_free(*room.centre, 1.5) or room.centre
                    pos = (free[0], free[1], o.half_height + 0.005)
                else:
                    p = [float(v) for v in f.to]
                    pos = (p[0], p[1], p[2] if len(p) > 2 else o.half_height + 0.005)
                sim.teleport(f.obj, pos)

    @staticmethod
    def _hold_still(sim: Sim) -> None:
        x, y, yaw = sim.base_pose()
        sim.ctrl("base_x", x)
        sim.ctrl("base_y", y)
        sim.ctrl("base_yaw", yaw)

    @staticmethod
    def _come_to_rest(sim: Sim, seconds: float = 3.0) -> None:
        """Step the physics until the base's servos have stopped it (a cancelled drive still
        has its velocity); gives up after `seconds` of simulated time."""
        dof = sim.model.jnt_dofadr[sim.model.joint("base_x").id]
        for _ in range(max(1, int(seconds / CONTROL_DT))):
            sim.tick()
            if float(np.linalg.norm(sim.data.qvel[dof:dof + 3])) < 0.01:
                return

    def world_facts(self) -> WorldFacts:
        def facts() -> WorldFacts:
            sim = self.sim
            objects = tuple(
                ObjectFact(o.id, o.kind, o.state, o.shape,
                           sim.belief.get(o.id, "") if sim.holding != o.id else sim.robot_room(),
                           o.mass, o.hot, sim.holding == o.id)
                for o in sim.world.objects if o.id not in sim.handed)  # handed: the person's now
            doors = tuple(DoorFact(d.id, d.rooms, abs(sim.q(f"door_{d.id}")) > 0.5)
                          for d in sim.world.doors)
            people = {p.id: sim.person_room(p.id) for p in sim.world.people}
            return WorldFacts(tuple(r.name for r in sim.world.rooms), objects, doors, people,
                              sim.robot_room())
        return self._call(facts)

    def status(self) -> RobotStatus:
        def st() -> RobotStatus:
            sim = self.sim
            x, y, yaw = sim.base_pose()
            dof = sim.model.jnt_dofadr[sim.model.joint("base_x").id]
            vel = float(np.linalg.norm(sim.data.qvel[dof:dof + 2]))
            return RobotStatus(sim.holding, sim.arm_stowed(), vel > 0.02, sim.robot_room(),
                               (round(x, 3), round(y, 3), round(math.remainder(yaw, 2 * math.pi), 3)),
                               sim.sim_time)
        return self._call(st)

    def snapshot(self, path: str | None = None) -> np.ndarray:
        """A frame now: served at the next control tick even while an action is running."""
        if self._closed:
            raise RuntimeError("SimRobot is closed")
        if threading.current_thread() is self._thread:
            self._serve_frames()
            frame = self._renderer.render(self.sim.data)  # type: ignore[union-attr]
        else:
            reply: queue.Queue[Any] = queue.Queue(maxsize=1)
            self._frames.put(reply)
            self._inbox.put(_FRAMES)
            ok, frame = reply.get()
            if not ok:
                raise frame
        if path is not None:
            from PIL import Image

            Image.fromarray(frame).save(path)
        return frame

    def safe_stop(self) -> Outcome:
        self._cancel.clear()

        def stop() -> Outcome:
            sim = self.sim
            t0 = sim.sim_time
            self._hold_still(sim)
            notes = []
            try:
                self._come_to_rest(sim)
                if sim.holding:
                    obj = sim.holding
                    try:
                        act_manip.release(sim, ActionRequest("Release"))
                        notes.append(f"put down {obj}")
                    except ActionFailed:
                        if sim.holding:
                            sim.unweld(f"hold_{sim.holding}")
                            sim.holding = None
                        sim.set_fingers(0.05, 0.3)
                        notes.append(f"let go of {obj}")
                act_manip.stow(sim)
            except ActionFailed as exc:
                return Outcome(False, exc.reason, {"done": notes}, sim.sim_time - t0)
            return Outcome(True, "", {"done": notes, "stowed": True}, sim.sim_time - t0)
        return self._call(stop)

    def cancel(self) -> None:
        self._cancel.set()

    def close(self) -> None:
        if self._closed:
            return
        self._cancel.set()
        self._inbox.put(_STOP)
        self._thread.join(timeout=10)
        self._closed = True

    def __enter__(self) -> SimRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _plain(value: Any) -> Any:
    """Percepts as JSON-ready Python values (numpy scalars and arrays converted)."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple | np.ndarray):
        return [_plain(v) for v in value]
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    return value


def _close_ref(ref: weakref.ref[SimRobot]) -> None:
    robot = ref()
    if robot is not None:
        robot.close()
