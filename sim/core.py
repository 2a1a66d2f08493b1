"""The physics state one sim thread owns: MjModel/MjData, servos, welds, motion primitives."""
from __future__ import annotations

import math
import threading
from collections.abc import Callable

import mujoco
import numpy as np

from sim import arm, state
from sim.faults import Faults
from sim.house import bounds as house_bounds
from sim.house import build_mjcf, door_geometry
from sim.planning import CELL, INFLATE, Grid, build_grid
from sim.world import World

CONTROL_DT = 0.02  # 50 Hz control loop
STEPS_PER_TICK = 10  # 10 x 0.002 s
LINEAR_SPEED = 0.6  # m/s
YAW_RATE = 1.0  # rad/s
BLOCKED_ERR = 0.15  # m of set-point lag that counts as "not following"
BLOCKED_TIME = 2.0  # s
REST_SPEED = 0.01  # m/s: a base slower than this is at rest (RobotStatus.moving is > 0.02)
ARM_JOINTS = ("lift", "shoulder", "elbow", "wrist_pitch", "wrist_roll")


class Cancelled(Exception):
    """The running action was interrupted through SimRobot.cancel()."""


class ActionFailed(Exception):
    """An action's FAILURE: `failure` is its kind (engine/robot.py FAILURE_KINDS) or ""."""

    def __init__(self, reason: str, failure: str = "", **percepts: object) -> None:
        super().__init__(reason)
        self.reason = reason
        self.failure = failure
        self.percepts = percepts


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, q)
    return m.reshape(3, 3)


class Sim:
    """Everything the sim thread touches; methods block in simulated time and may raise.

    Slotted: a handler keeps what it learns in one of the declared state parts (sim/state.py),
    never in an attribute of its own.
    """

    __slots__ = ("world", "faults", "cancel_flag", "model", "data", "robot_bodies", "obj_ids",
                 "objects", "pad_l", "pad_r", "belief", "route", "arm", "vacuum", "pour", "people",
                 "missing", "on_tick", "bounds")

    def __init__(self, world: World, faults: Faults, cancel: threading.Event) -> None:
        self.world = world
        self.faults = faults
        self.cancel_flag = cancel
        self.model = mujoco.MjModel.from_xml_string(build_mjcf(world))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.robot_bodies = {b for b in range(m.nbody) if self._is_robot_body(b)}
        self.obj_ids = {o.id: m.body(o.id).id for o in world.objects}
        self.objects = {o.id: o for o in world.objects}
        self.pad_l = m.geom("pad_l").id
        self.pad_r = m.geom("pad_r").id
        # the task state, in named parts (sim/state.py); a new world builds a new Sim
        self.belief = state.Belief.of(world)
        self.route = state.Route()
        self.arm = state.Arm()
        self.vacuum = state.Vacuum()
        self.pour = state.Pour.of(world)
        self.people = state.People()
        self.missing: set[str] = set()  # objects a missing_object fault took out of the house
        self.on_tick: Callable[[], None] | None = None
        self.bounds = house_bounds(world)
        self._reset()

    def _is_robot_body(self, b: int) -> bool:
        m = self.model
        root = m.body_rootid[b]
        return mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, root) == "base"

    # ---- joints, actuators, poses --------------------------------------------------------
    def q(self, joint: str) -> float:
        return float(self.data.qpos[self.model.jnt_qposadr[self.model.joint(joint).id]])

    def set_q(self, joint: str, value: float) -> None:
        self.data.qpos[self.model.jnt_qposadr[self.model.joint(joint).id]] = value

    def ctrl(self, actuator: str, value: float) -> None:
        self.data.ctrl[self.model.actuator(actuator).id] = value

    def ctrl_of(self, actuator: str) -> float:
        return float(self.data.ctrl[self.model.actuator(actuator).id])

    def base_pose(self) -> tuple[float, float, float]:
        return (self.q("base_x"), self.q("base_y"), self.q("base_yaw"))

    def body_pos(self, name: str) -> np.ndarray:
        return self.data.body(name).xpos.copy()

    def site_pos(self, name: str) -> np.ndarray:
        return self.data.site(name).xpos.copy()

    def obj_pos(self, obj: str) -> np.ndarray:
        return self.data.xpos[self.obj_ids[obj]].copy()

    def person_xy(self, pid: str) -> tuple[float, float]:
        pos = self.data.mocap_pos[self.model.body(f"person_{pid}").mocapid[0]]
        return (float(pos[0]), float(pos[1]))

    def person_room(self, pid: str) -> str:
        return self.world.room_at(*self.person_xy(pid))

    def robot_room(self) -> str:
        x, y, _ = self.base_pose()
        return self.world.room_at(x, y)

    # read-only views of the state parts, for tests and benchmarks
    @property
    def seen_at(self) -> dict[str, np.ndarray]:
        return self.belief.seen_at

    @property
    def path(self) -> list[tuple[float, float]] | None:
        return self.route.waypoints

    @property
    def handed(self) -> dict[str, str]:
        return self.people.handed

    @property
    def sim_time(self) -> float:
        return float(self.data.time)

    def _reset(self) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        rx, ry, ryaw = self.world.robot
        for joint, value in (("base_x", rx), ("base_y", ry), ("base_yaw", math.radians(ryaw))):
            self.set_q(joint, value)
            self.ctrl(joint, value)
        for joint, value in arm.STOW.items():
            self.set_q(joint, value)
            self.ctrl(joint, value)
        for finger in ("finger_l", "finger_r"):
            self.set_q(finger, 0.03)
            self.ctrl(finger, 0.03)
        for door in self.world.doors:
            angle = door_geometry(door, self.world)["sign"] * math.pi / 2 if door.open else 0.0
            self.set_q(f"door_{door.id}", angle)
            self.ctrl(f"door_{door.id}", angle)
            if door.stuck:
                self.lock_door(door.id)
        for f in self.faults.of("stuck_door"):
            self.lock_door(f.door)
        for f in self.faults.of("missing_object"):
            self.remove_object(f.obj)
        mujoco.mj_forward(m, d)
        self.settle(0.3)
        d.time = 0.0

    def lock_door(self, door: str) -> None:
        eq = self.model.equality(f"lock_{door}").id
        self.model.eq_data[eq, 0] = self.q(f"door_{door}")
        self.model.eq_data[eq, 1:5] = 0.0
        self.data.eq_active[eq] = 1

    def remove_object(self, obj: str) -> None:
        """Take an object out of the world (a `missing_object` fault); the belief keeps it."""
        if obj not in self.obj_ids:
            return
        self.missing.add(obj)
        self.teleport(obj, (-30.0 - 2 * len(self.missing), -30.0, 1.0))
        b = self.obj_ids[obj]
        self.model.body_gravcomp[b] = 1.0
        for g in range(self.model.ngeom):
            if self.model.geom_bodyid[g] == b:
                self.model.geom_contype[g] = 0
                self.model.geom_conaffinity[g] = 0
                self.model.geom_rgba[g, 3] = 0.0

    def teleport(self, obj: str, pos: tuple[float, float, float]) -> None:
        j = self.model.joint(obj).id
        a = self.model.jnt_qposadr[j]
        self.data.qpos[a:a + 3] = pos
        self.data.qpos[a + 3:a + 7] = (1, 0, 0, 0)
        v = self.model.jnt_dofadr[j]
        self.data.qvel[v:v + 6] = 0
        mujoco.mj_forward(self.model, self.data)

    # ---- stepping --------------------------------------------------------------------------
    def tick(self) -> None:
        if self.cancel_flag.is_set():
            raise Cancelled()
        for _ in range(STEPS_PER_TICK):
            mujoco.mj_step(self.model, self.data)
        if self.vacuum.grid is not None:
            self._mark_covered()
        if self.pour.active is not None:
            self._pour_tick()
        if self.people.follower is not None:
            self._follow_tick()
        if self.on_tick is not None:
            self.on_tick()

    def settle(self, seconds: float) -> None:
        for _ in range(max(1, int(round(seconds / CONTROL_DT)))):
            self.tick()

    # ---- grid ------------------------------------------------------------------------------
    def grid(self, skip: tuple[str, ...] = (), inflate: float = INFLATE, cell: float = CELL,
             above: float = 0.01) -> Grid:
        """The planner's grid without the robot, what it holds and `skip`'s bodies; people keep
        the comfortable margin on a tighter grid (the robot squeezes past furniture, not them)."""
        skip_ids = set(self.robot_bodies)
        if self.arm.holding:
            skip_ids.add(self.obj_ids[self.arm.holding])
        for name in skip:
            skip_ids.add(self.model.body(name).id)
        m = self.model
        people = {b for b in range(m.nbody) if m.body(b).name.startswith(("person_", "hand_"))}
        return build_grid(m, self.data, self.bounds, skip_ids, inflate, cell, people, above)

    # ---- base motion -----------------------------------------------------------------------
    def turn_to(self, yaw: float) -> None:
        """Rotate in place to `yaw`, the set-point rate-limited to YAW_RATE."""
        sp = self.ctrl_of("base_yaw")
        goal = sp + wrap(yaw - sp)
        step = YAW_RATE * CONTROL_DT
        while abs(goal - sp) > 1e-6:
            sp += max(-step, min(step, goal - sp))
            self.ctrl("base_yaw", sp)
            self.tick()
        for _ in range(50):
            if abs(self.q("base_yaw") - goal) < 0.02:
                break
            self.tick()

    def face(self, x: float, y: float) -> None:
        bx, by, _ = self.base_pose()
        self.turn_to(math.atan2(y - by, x - bx))

    def drive(self, path: list[tuple[float, float]], final_yaw: float | None = None,
              speed: float = LINEAR_SPEED, face_travel: bool = True) -> float:
        """Follow waypoints with the base set-point; raise ActionFailed('blocked') when stuck."""
        travelled = 0.0
        for a, b in zip(path, path[1:], strict=False):
            seg = math.hypot(b[0] - a[0], b[1] - a[1])
            if seg < 1e-3:
                continue
            if face_travel:
                self.turn_to(math.atan2(b[1] - a[1], b[0] - a[0]))
            spx, spy = self.ctrl_of("base_x"), self.ctrl_of("base_y")
            ux, uy = (b[0] - spx) / max(seg, 1e-9), (b[1] - spy) / max(seg, 1e-9)
            remaining = math.hypot(b[0] - spx, b[1] - spy)
            lag = 0.0
            while remaining > 1e-6:
                x, y, _ = self.base_pose()
                err = math.hypot(spx - x, spy - y)
                if err > BLOCKED_ERR:
                    lag += CONTROL_DT
                    if lag >= BLOCKED_TIME:
                        self.ctrl("base_x", x)
                        self.ctrl("base_y", y)
                        self.settle(0.2)
                        raise ActionFailed("blocked", "blocked", at=[round(x, 2), round(y, 2)])
                else:
                    lag = 0.0
                    d = min(speed * CONTROL_DT, remaining)
                    spx, spy = spx + ux * d, spy + uy * d
                    remaining -= d
                    travelled += d
                    self.ctrl("base_x", spx)
                    self.ctrl("base_y", spy)
                self.tick()
        self.come_to_rest()
        if final_yaw is not None:
            self.turn_to(final_yaw)
            self.come_to_rest()
        return travelled

    def base_speed(self) -> float:
        """Horizontal speed of the base (m/s), the quantity RobotStatus.moving reads."""
        dof = self.model.jnt_dofadr[self.model.joint("base_x").id]
        return float(np.linalg.norm(self.data.qvel[dof:dof + 2]))

    def come_to_rest(self, seconds: float = 2.0) -> None:
        """Tick until the base is on its set-point (2 cm) and at rest (below REST_SPEED);
        gives up after `seconds` of simulated time."""
        for _ in range(max(1, int(seconds / CONTROL_DT))):
            x, y, _ = self.base_pose()
            on_point = math.hypot(self.ctrl_of("base_x") - x, self.ctrl_of("base_y") - y) < 0.02
            if on_point and self.base_speed() < REST_SPEED:
                return
            self.tick()

    # ---- arm -------------------------------------------------------------------------------
    def arm_q(self) -> dict[str, float]:
        return {j: self.q(j) for j in ARM_JOINTS}

    def move_arm(self, goal: dict[str, float], speed: float = 1.0, tol: float = 0.06,
                 during: Callable[[float], None] | None = None) -> None:
        """Interpolate the arm's set-points to `goal`; fail when the joints do not get there."""
        start = {j: self.ctrl_of(j) for j in ARM_JOINTS}
        goal = {**start, **goal}
        span = max(abs(goal[j] - start[j]) / (0.4 if j == "lift" else 1.0) for j in ARM_JOINTS)
        n = max(1, int(span / speed / CONTROL_DT))
        for k in range(1, n + 1):
            t = k / n
            s = t * t * (3 - 2 * t)
            for j in ARM_JOINTS:
                self.ctrl(j, start[j] + (goal[j] - start[j]) * s)
            self.tick()
            if during is not None:
                during(t)
        for _ in range(75):
            err = max(abs(self.q(j) - goal[j]) for j in ARM_JOINTS)
            if err < tol:
                return
            self.tick()
        worst = max(ARM_JOINTS, key=lambda j: abs(self.q(j) - goal[j]))
        raise ActionFailed(f"arm did not reach the planned pose ({worst} off by "
                           f"{abs(self.q(worst) - goal[worst]):.2f})", "missed")

    def arm_stowed(self) -> bool:
        """Folded over the base: STOW, or STOW_TOP while carrying what a top grasp took."""
        return any(all(abs(self.q(j) - v) < 0.1 for j, v in pose.items())
                   for pose in (arm.STOW, arm.STOW_TOP))

    def set_fingers(self, each: float, seconds: float = 0.4) -> None:
        self.ctrl("finger_l", each)
        self.ctrl("finger_r", each)
        self.settle(seconds)

    def finger_gap(self) -> float:
        return self.q("finger_l") + self.q("finger_r")

    def in_gripper_frame(self, point: np.ndarray) -> np.ndarray:
        g = self.data.body("gripper")
        return g.xmat.reshape(3, 3).T @ (point - g.xpos)

    def grasp_point(self) -> np.ndarray:
        return self.site_pos("grasp")

    # ---- contacts and welds ----------------------------------------------------------------
    def touching(self, geom: int, body: int) -> bool:
        d, m = self.data, self.model
        for i in range(d.ncon):
            c = d.contact[i]
            g1, g2 = c.geom[0], c.geom[1]
            if (g1 == geom and m.geom_bodyid[g2] == body) or (g2 == geom and m.geom_bodyid[g1] == body):
                return True
        return False

    def pads_touch(self, obj: str) -> tuple[bool, bool]:
        b = self.obj_ids[obj]
        return self.touching(self.pad_l, b), self.touching(self.pad_r, b)

    def weld(self, name: str, body1: str, obj: str) -> None:
        """Activate equality `name` holding `obj` at its current pose relative to `body1`."""
        m, d = self.model, self.data
        eq = m.equality(name).id
        b1, b2 = d.body(body1), d.body(obj)
        r1 = b1.xmat.reshape(3, 3)
        rel_pos = r1.T @ (b2.xpos - b1.xpos)
        q1inv = np.zeros(4)
        mujoco.mju_negQuat(q1inv, b1.xquat)
        rel_q = np.zeros(4)
        mujoco.mju_mulQuat(rel_q, q1inv, b2.xquat)
        m.eq_data[eq, 0:3] = 0.0
        m.eq_data[eq, 3:6] = rel_pos
        m.eq_data[eq, 6:10] = rel_q
        m.eq_data[eq, 10] = 1.0
        d.eq_active[eq] = 1

    def unweld(self, name: str) -> None:
        self.data.eq_active[self.model.equality(name).id] = 0

    # ---- a person following the robot -------------------------------------------------------
    FOLLOW_GAP = 1.0  # m behind the robot, along the robot's own (collision-free) track
    WALK_SPEED = 1.0  # m/s

    def _follow_tick(self) -> None:
        people = self.people
        pid = people.follower
        assert pid is not None
        mocap = self.model.body(f"person_{pid}").mocapid[0]
        px, py = self.person_xy(pid)
        x, y, _ = self.base_pose()
        if math.hypot(x - people.trail[-1][0], y - people.trail[-1][1]) > 0.05:
            people.trail.append((x, y))  # the way the robot went, which keeps clear of things
        gap = people.gap if people.gap is not None else self.FOLLOW_GAP
        if math.hypot(x - px, y - py) <= gap + 0.2:
            return  # close enough: stand. Not a straight line to the robot from here, which
            # cut corners round the chair the robot had driven round, and pushed it aside
        seg = [math.hypot(b[0] - a[0], b[1] - a[1])
               for a, b in zip(people.trail, people.trail[1:], strict=False)]
        walk = min(self.WALK_SPEED * CONTROL_DT, sum(seg) - gap)
        if walk <= 0:
            return
        while walk > 1e-9 and len(people.trail) > 1:  # advance along the track, dropping walked parts
            a, b = people.trail[0], people.trail[1]
            d = math.hypot(b[0] - a[0], b[1] - a[1])
            if d <= walk:
                people.trail.pop(0)
                walk -= d
                continue
            t = walk / d
            people.trail[0] = (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
            walk = 0.0
        nx, ny = people.trail[0]
        yaw = math.atan2(y - ny, x - nx)
        self.data.mocap_pos[mocap] = (nx, ny, 0.0)
        self.data.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))

    def follow(self, pid: str | None) -> None:
        self.people.follower = pid
        self.people.led_from = self.person_xy(pid) if pid is not None else None
        if pid is not None:
            self.people.trail = [self.person_xy(pid), self.base_pose()[:2]]

    # ---- vacuum and pour bookkeeping -------------------------------------------------------
    def _mark_covered(self) -> None:
        grid = self.vacuum.grid
        assert grid is not None
        x, y, _ = self.base_pose()
        ci, cj = grid.cell_of(x, y)
        r = int(0.25 / CELL)
        for i in range(ci - r, ci + r + 1):
            for j in range(cj - r, cj + r + 1):
                if (i - ci) ** 2 + (j - cj) ** 2 <= r * r:
                    self.vacuum.covered.add((i, j))

    def _pour_tick(self) -> None:
        pour = self.pour
        assert pour.active is not None
        container, target = pour.active
        level = pour.water.get(container, 0.0)
        if level <= 0:
            return
        axis = quat_to_mat(self.data.body(container).xquat)[:, 2]
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, axis[2]))))
        if tilt < 60:
            return
        mouth = self.site_pos(f"{container}_top")
        place = next((p for p in self.world.places if p.id == target), None)
        if place is not None:
            cx, cy = place.position
            radius = max(place.size[0], place.size[1]) / 2
        else:
            pos = self.obj_pos(target)
            cx, cy, radius = pos[0], pos[1], self.objects[target].size[0]
        if math.hypot(mouth[0] - cx, mouth[1] - cy) <= radius + 0.05:
            flow = min(level, 0.25 * CONTROL_DT)
            pour.water[container] = level - flow
            pour.flow += flow
