"""SimRobot: engine.robot.Robot on a MuJoCo house, run by one long-lived sim thread."""
from __future__ import annotations

import atexit
import math
import queue
import threading
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from typing import Any

import mujoco
import numpy as np

from engine.errors import IdroError
from engine.robot import ActionRequest, DoorFact, ObjectFact, Outcome, RobotStatus, WorldFacts
from sim import faults as faults_mod
from sim import invariants
from sim import world as world_mod
from sim.act_manip import fits_the_gripper, grip_width, release
from sim.core import CONTROL_DT, ActionFailed, Cancelled, Sim
from sim.house import HIDDEN_GROUP, PERSON_GEOMS, PERSON_HAND, members, parking_spot
from sim.planning import Grid, build_grid, reachable
from sim.reach import stow
from sim.registry import handlers
from sim.render import Renderer, camera_name
from sim.targets import PERSON_STANDOFF

_STOP = object()
_FRAMES = object()  # wake-up: serve pending snapshot requests


class SimRobot:
    """A Robot whose body is simulated; every public method is safe to call from any thread."""

    def __init__(self, world: str | Mapping[str, Any] | None = "default", *,
                 render_size: tuple[int, int] = (320, 240),
                 faults: Sequence[Mapping[str, Any]] = ()) -> None:
        self._render_size = render_size
        self.world_problems: list[str] = []  # what broke the world invariant (IDRO_CHECK_WORLD=1)
        self._cancel = threading.Event()
        self._inbox: queue.Queue[Any] = queue.Queue()
        self._frames: queue.Queue[tuple[queue.Queue[Any], str]] = queue.Queue()  # (reply, camera)
        self._sim: Sim | None = None
        self._renderer: Renderer | None = None
        self._closed = False
        self._thread = threading.Thread(target=self._loop, name="idro-sim", daemon=True)
        self._thread.start()
        atexit.register(_close_ref, weakref.ref(self))
        try:
            if world is not None:  # None: the session loads the world (once)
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
                reply, camera = self._frames.get_nowait()
            except queue.Empty:
                return
            try:
                reply.put((True, self._renderer.render(self.sim.data, camera)))  # type: ignore[union-attr]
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

    def inspect(self, fn: Callable[[Sim], Any]) -> Any:
        """`fn(sim)` on the sim thread, between actions: how benchmarks read the ground truth."""
        return self._call(lambda: fn(self.sim))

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
            if self._renderer is None:
                self._renderer = Renderer(self._sim.model, *self._render_size)
            else:  # keeps the GL context, and the rest when the model renders alike (sim/render.py)
                self._renderer.rebind(self._sim.model)
            self._sim.on_tick = self._serve_frames  # live frames while an action runs

        self._call(build)

    def execute(self, request: ActionRequest) -> Outcome:
        self._cancel.clear()
        return self._call(lambda: self._execute(request))

    def _execute(self, req: ActionRequest) -> Outcome:
        sim = self.sim
        t0 = sim.sim_time
        handler = handlers().get(req.action)
        if handler is None:
            return Outcome(False, f"not supported by this robot: {req.action}", {}, 0.0, "unsupported")
        injected = sim.faults.injected_failure(req.action, req.value)
        if injected is not None:
            return Outcome(False, injected, {}, 0.0, "transient")
        try:
            percepts = handler(sim, req)
        except Cancelled:
            self._hold_still(sim)
            return Outcome(False, "cancelled", {}, sim.sim_time - t0)
        except ActionFailed as exc:
            self._check(sim, req.action)
            return Outcome(False, exc.reason, _plain(dict(exc.percepts)), sim.sim_time - t0, exc.failure)
        self._after(sim, req.action)
        self._check(sim, req.action)
        return Outcome(True, "", _plain(percepts), sim.sim_time - t0)

    def _check(self, sim: Sim, action: str) -> None:
        """With IDRO_CHECK_WORLD=1: the world invariant (sim/invariants.py) after the action."""
        if invariants.enabled():
            found = invariants.problems(sim)
            if found:
                line = f"after {action}: " + "; ".join(found)
                self.world_problems.append(line)
                invariants.FOUND.append(line)

    @staticmethod
    def _after(sim: Sim, action: str) -> None:
        """moved_object faults fire when their action completes."""
        for f in sim.faults.of("moved_object"):
            if f.left > 0 and f.after == action and f.obj in sim.obj_ids:
                f.used += 1
                o = sim.objects[f.obj]
                if sim.arm.holding == f.obj:  # someone takes it out of the gripper
                    sim.unweld(f"hold_{f.obj}")
                    sim.arm.holding = None
                    sim.arm.grip = "side"
                    sim.belief.room[f.obj] = sim.robot_room()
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
                sim.settle(0.3)  # it comes to rest where it was put (not left in mid-air)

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
            objects = tuple(_object_fact(sim, o) for o in sim.world.objects)
            doors = tuple(DoorFact(d.id, d.rooms, abs(sim.q(f"door_{d.id}")) > 0.5)
                          for d in sim.world.doors)
            people = {p.id: sim.person_room(p.id) for p in sim.world.people}
            w = sim.world
            return WorldFacts(tuple(r.name for r in w.rooms), objects, doors, people, sim.robot_room(),
                              {f.id: f.room for f in w.furniture}, w.place_rooms(), dict(w.synonyms))
        return self._call(facts)

    def place_person(self, person: str, room: str) -> bool:
        """Put household member `person` in `room` (left where they are when already there):
        a free standing spot, facing into the room, that the robot's planner reaches without
        cutting a part of the house off. `room` "" sends them away (out of the house). False,
        with nothing changed, for an unknown person or room (or a room with no such spot)."""
        return self._call(lambda: _place_person(self.sim, person, room))

    def status(self) -> RobotStatus:
        def st() -> RobotStatus:
            sim = self.sim
            x, y, yaw = sim.base_pose()
            dof = sim.model.jnt_dofadr[sim.model.joint("base_x").id]
            vel = float(np.linalg.norm(sim.data.qvel[dof:dof + 2]))
            return RobotStatus(sim.arm.holding, sim.arm_stowed(), vel > 0.02, sim.robot_room(),
                               (round(x, 3), round(y, 3), round(math.remainder(yaw, 2 * math.pi), 3)),
                               sim.sim_time)
        return self._call(st)

    def snapshot(self, path: str | None = None, camera: str = "overview") -> np.ndarray:
        """A frame of `camera` (overview | robot, the head camera) now: served at the next
        control tick even while an action is running."""
        if self._closed:
            raise RuntimeError("SimRobot is closed")
        camera_name(camera)  # an unknown camera fails here, on the caller's thread
        if threading.current_thread() is self._thread:
            self._serve_frames()
            frame = self._renderer.render(self.sim.data, camera)  # type: ignore[union-attr]
        else:
            reply: queue.Queue[Any] = queue.Queue(maxsize=1)
            self._frames.put((reply, camera))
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
            # Stop pressed again while the robot makes itself safe must not cut that short:
            # the physics steps on a flag no cancel reaches until the robot is safe.
            pressed, sim.cancel_flag = sim.cancel_flag, threading.Event()
            try:
                return making_safe(sim)
            finally:
                sim.cancel_flag = pressed
                pressed.clear()

        def making_safe(sim: Sim) -> Outcome:
            t0 = sim.sim_time
            self._hold_still(sim)
            notes = []
            try:
                self._come_to_rest(sim)
                if sim.arm.holding:
                    obj = sim.arm.holding
                    try:
                        release(sim, ActionRequest("Release"))
                        notes.append(f"put down {obj}")
                    except ActionFailed:
                        if sim.arm.holding:
                            sim.unweld(f"hold_{sim.arm.holding}")
                            sim.arm.holding = None
                        sim.set_fingers(0.05, 0.3)
                        notes.append(f"let go of {obj}")
                stow(sim)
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


# ---- household members: place_person ------------------------------------------------------
PERSON_CLEARANCE = (0.25, 0.45, 0.65)  # person centre to obstacles: needed, better, best
DOOR_CLEARANCE = 1.3  # m from a doorway's centre: nobody stands in or just by a doorway
ROBOT_CLEARANCE = 0.75  # m from the robot's centre
SPOT_STEP = 0.1
SPOT_TRIES = 40
FRONT = PERSON_HAND[0] + PERSON_STANDOFF  # where the robot stands to reach the hand, ahead
LOST_CELLS = 25  # free grid cells a placement may cut off from the robot (a pocket, no more)


def _place_person(sim: Sim, pid: str, room: str) -> bool:
    world = sim.world
    if pid not in members(world):
        return False
    placed = {p.id: p for p in world.people}
    if room == "":
        if pid in placed:
            carried = _carried(sim, pid)
            _pose(sim, pid, parking_spot(world, pid), 0.0, visible=False)
            _carry(sim, pid, carried)
            if sim.people.follower == pid:
                sim.follow(None)
            sim.world = replace(world, people=tuple(p for p in world.people if p.id != pid))
        return True
    target = next((r for r in world.rooms if r.name == room), None)
    if target is None:
        return False
    if pid in placed and sim.person_room(pid) == room:
        return True
    carried = _carried(sim, pid)
    spot = _free_spot(sim, pid, target, pid in placed)
    if spot is None:
        return False
    _carry(sim, pid, carried)
    if sim.people.follower == pid:
        sim.follow(None)
    (x, y), yaw = spot
    person = world_mod.Person(pid, room, (x, y), math.degrees(math.remainder(yaw, 2 * math.pi)))
    people = [p for p in world.people if p.id != pid]
    sim.world = replace(world, people=(*people, person))
    return True


def _pose(sim: Sim, pid: str, xy: tuple[float, float], yaw: float, *, visible: bool) -> None:
    """Stand `pid`'s mocap body at (x, y) facing `yaw` (rad); hidden and not colliding when away."""
    m, d = sim.model, sim.data
    mocap = m.body(f"person_{pid}").mocapid[0]
    d.mocap_pos[mocap] = (xy[0], xy[1], 0.0)
    d.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    for kind, (contype, conaffinity, group) in PERSON_GEOMS.items():
        g = m.geom(f"{kind}_{pid}").id
        m.geom_contype[g], m.geom_conaffinity[g] = (contype, conaffinity) if visible else (0, 0)
        m.geom_group[g] = group if visible else HIDDEN_GROUP
    mujoco.mj_forward(m, d)


def _carried(sim: Sim, pid: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Objects handed to `pid` (welded to their hand), with their pose in the hand's frame."""
    hand = sim.data.body(f"hand_{pid}")
    out = []
    for obj, to in sim.people.handed.items():
        if to != pid or obj not in sim.obj_ids:
            continue
        b = sim.data.body(obj)
        rel_pos = hand.xmat.reshape(3, 3).T @ (b.xpos - hand.xpos)
        inv, rel_q = np.zeros(4), np.zeros(4)
        mujoco.mju_negQuat(inv, hand.xquat)
        mujoco.mju_mulQuat(rel_q, inv, b.xquat)
        out.append((obj, rel_pos, rel_q))
    return out


def _carry(sim: Sim, pid: str, carried: list[tuple[str, np.ndarray, np.ndarray]]) -> None:
    """Put what `pid` holds back in their (moved) hand, so the welds do not yank it across."""
    if not carried:
        return
    m, d = sim.model, sim.data
    hand = d.body(f"hand_{pid}")
    for obj, rel_pos, rel_q in carried:
        j = m.joint(obj).id
        a, v = m.jnt_qposadr[j], m.jnt_dofadr[j]
        d.qpos[a:a + 3] = hand.xpos + hand.xmat.reshape(3, 3) @ rel_pos
        q = np.zeros(4)
        mujoco.mju_mulQuat(q, hand.xquat, rel_q)
        d.qpos[a + 3:a + 7] = q
        d.qvel[v:v + 6] = 0
    mujoco.mj_forward(m, d)


def _facing(grid: Grid, x: float, y: float, centre: tuple[float, float]) -> float | None:
    """A yaw with room for the robot in front of the person: open floor ahead, into the room."""
    inward = math.atan2(centre[1] - y, centre[0] - x)
    best, best_score = None, -math.inf
    for k in range(16):
        a = inward + k * math.pi / 8
        c, s = math.cos(a), math.sin(a)
        if not grid.free(x + FRONT * c, y + FRONT * s):
            continue
        run = 0.0
        while run < 1.5 and grid.free(x + (FRONT + run + 0.1) * c, y + (FRONT + run + 0.1) * s):
            run += 0.1
        score = run + 0.6 * math.cos(a - inward)
        if score > best_score + 1e-9:
            best, best_score = a, score
    return best


def _free_spot(sim: Sim, pid: str, room: world_mod.Room,
               present: bool) -> tuple[tuple[float, float], float] | None:
    """Find and take a standing spot for `pid` in `room`; None (pose restored) when there is none."""
    m, d = sim.model, sim.data
    mocap = m.body(f"person_{pid}").mocapid[0]
    saved = (d.mocap_pos[mocap].copy(), d.mocap_quat[mocap].copy())
    _pose(sim, pid, parking_spot(sim.world, pid), 0.0, visible=False)  # judge the house without them
    closed = tuple(f"door_{dr.id}" for dr in sim.world.doors if abs(sim.q(f"door_{dr.id}")) < 0.5)
    before = sim.grid(closed)  # a closed door is a way through: the robot opens it
    bx, by, _ = sim.base_pose()
    start = (bx, by) if before.free(bx, by) else before.nearest_free(bx, by, 0.5)
    reach0 = reachable(before, start) if start is not None else None
    skip = set(sim.robot_bodies) | {m.body(f"person_{pid}").id}
    feet = [build_grid(m, d, sim.bounds, skip, inflate) for inflate in PERSON_CLEARANCE]
    x0, y0, x1, y1 = room.rect
    inset = 0.05 + PERSON_CLEARANCE[0]  # half a wall and the person
    cands = []
    for x in np.arange(x0 + inset, x1 - inset + 1e-9, SPOT_STEP):
        for y in np.arange(y0 + inset, y1 - inset + 1e-9, SPOT_STEP):
            x, y = round(float(x), 3), round(float(y), 3)
            if not feet[0].free(x, y) or math.hypot(x - bx, y - by) < ROBOT_CLEARANCE:
                continue
            if any(math.hypot(x - dr.at[0], y - dr.at[1]) < DOOR_CLEARANCE for dr in sim.world.doors):
                continue
            tier = sum(g.free(x, y) for g in feet)
            cands.append((-tier, round(math.hypot(x - room.centre[0], y - room.centre[1]), 3), x, y))
    cands.sort()
    if reach0 is not None:
        for _, _, x, y in cands[:SPOT_TRIES]:
            yaw = _facing(before, x, y, room.centre)
            if yaw is None:
                continue
            _pose(sim, pid, (x, y), yaw, visible=True)
            after = sim.grid(closed)
            reach1 = reachable(after, start)  # type: ignore[arg-type]
            if int((reach0 & ~reach1 & ~after.blocked).sum()) > LOST_CELLS:
                continue  # they would close a passage
            hand = sim.site_pos(f"hand_{pid}")
            ring = sorted((g for g in ((hand[0] + PERSON_STANDOFF * math.cos(a),
                                        hand[1] + PERSON_STANDOFF * math.sin(a))
                                       for a in np.linspace(0, 2 * math.pi, 32, endpoint=False))
                           if after.free(*g)),
                          key=lambda g: math.hypot(g[0] - start[0], g[1] - start[1]))  # type: ignore[index]
            if any(reach1[after.cell_of(*g)] for g in ring[:12]):  # as approach.plan_to tries
                return (x, y), yaw
    d.mocap_pos[mocap], d.mocap_quat[mocap] = saved
    _pose(sim, pid, (float(saved[0][0]), float(saved[0][1])), _yaw_of(saved[1]), visible=present)
    return None


def _yaw_of(quat: np.ndarray) -> float:
    return 2.0 * math.atan2(float(quat[3]), float(quat[0]))


def _object_fact(sim: Sim, o: Any) -> ObjectFact:
    """One object as the body knows it: in the gripper, in a person's hand, given and set down,
    inside a wastebasket, or in the room where it was last seen."""
    holder = sim.people.handed.get(o.id, "")
    if sim.arm.holding == o.id:
        room = sim.robot_room()
    elif holder:
        room = sim.person_room(holder)
    else:
        room = sim.belief.room.get(o.id, "")
    return ObjectFact(o.id, o.kind, o.state, o.shape, room, o.mass, o.hot, sim.arm.holding == o.id,
                      owner=sim.people.owned.get(o.id, holder), with_person=bool(holder),
                      container=_inside_basket(sim, o.id), width=round(grip_width(o), 3),
                      fits_gripper=fits_the_gripper(o))


def _inside_basket(sim: Sim, obj: str) -> str:
    """The wastebasket `obj` lies inside, or ""."""
    x, y, z = (float(v) for v in sim.obj_pos(obj))
    for p in sim.world.places:
        if p.kind == "wastebasket":
            (cx, cy), (sx, sy, h) = p.position, p.size
            if abs(x - cx) < sx / 2 and abs(y - cy) < sy / 2 and z < h:
                return p.id
    return ""
