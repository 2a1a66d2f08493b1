"""MJCF for a World: walls with doorways, hinged doors, furniture, places, objects, people, robot."""
from __future__ import annotations

import math
from collections import defaultdict

from sim.world import Door, Person, World

WALL_T = 0.1
WALL_H = 2.0
PANEL_HALF_T = 0.02  # m: half a door panel's thickness
PANEL_GAP = 0.03  # m from the hinge to the panel's near edge
PERSON_HAND = (0.30, 0.0, 1.0)  # hand site in the person's frame (facing +x)
# A household member who is away stands out of the house: not colliding, in a geom group that
# neither renders nor meets vision rays, inside the span the fault obstacle's parking already
# gives the model (a farther spot would grow the model's extent and so the renders' clip planes).
PARK_ORIGIN = (-40.0, -46.0)
PARK_STEP = 1.0
HIDDEN_GROUP = 5
# A person's geoms (name prefix) in the house: (contype, conaffinity, group).
PERSON_GEOMS = {"person": (1, 3, 0), "head": (1, 3, 0), "arm": (0, 0, 2), "hand": (0, 0, 2)}
ROBOT_GROUP = 1  # robot geoms: excluded from vision rays
# Contact bits: world/object geoms collide with everything; robot geoms (contype 2,
# conaffinity 0) touch the world and objects but neither the floor nor themselves.
STATIC = 'contype="1" conaffinity="3"'
ROBOT = f'contype="2" conaffinity="0" group="{ROBOT_GROUP}"'
VISUAL = 'contype="0" conaffinity="0" group="2"'

# Arm geometry, shared with sim/arm.py (IK).
SHOULDER_X = 0.05  # shoulder's forward offset on the base
LIFT_Z0 = 0.45  # shoulder height at lift = 0
LINK1 = 0.35
LINK2 = 0.35
GRASP_X = 0.12  # grasp point ahead of the wrist joint
HEAD_CAM = (0.03, 0.0, 1.4)


def _rgba(c: tuple[float, ...], a: float = 1.0) -> str:
    return f"{c[0]:.3f} {c[1]:.3f} {c[2]:.3f} {a}"


def door_geometry(door: Door, world: World) -> dict[str, float]:
    """Hinge point, body yaw and the sign of an opening swing into the door's second room."""
    x, y = door.at
    horizontal = _on_horizontal_wall(door, world)
    second = next(r for r in world.rooms if r.name == door.rooms[1]).centre
    if horizontal:
        hinge = (x - door.width / 2, y)
        yaw = 0.0
        sign = 1.0 if second[1] > y else -1.0
    else:
        hinge = (x, y - door.width / 2)
        yaw = math.pi / 2
        sign = -1.0 if second[0] > x else 1.0
    return {"hx": hinge[0], "hy": hinge[1], "yaw": yaw, "sign": sign,
            "length": door.width - 0.06}


def bounds(world: World) -> tuple[float, float, float, float]:
    """The planner's grid extent (x0, y0, x1, y1): the house and 0.3 m round it (the validator's
    reach check uses the same, so its cells line up with the planner's)."""
    return (min(r.rect[0] for r in world.rooms) - 0.3, min(r.rect[1] for r in world.rooms) - 0.3,
            max(r.rect[2] for r in world.rooms) + 0.3, max(r.rect[3] for r in world.rooms) + 0.3)


def panel_rect(door: Door, world: World, angle: float) -> tuple[float, float, float, float]:
    """The floor-projected box (x0, y0, x1, y1) of the door's panel at hinge angle `angle`
    (0 shut; door_geometry's sign times pi/2 open into its second room, square to the wall)."""
    g = door_geometry(door, world)
    a = g["yaw"] + angle
    ux, uy = math.cos(a), math.sin(a)
    near, far = PANEL_GAP, PANEL_GAP + g["length"]
    xs = [g["hx"] + ux * t + s * PANEL_HALF_T * -uy for t in (near, far) for s in (-1, 1)]
    ys = [g["hy"] + uy * t + s * PANEL_HALF_T * ux for t in (near, far) for s in (-1, 1)]
    return (min(xs), min(ys), max(xs), max(ys))


def _on_horizontal_wall(door: Door, world: World) -> bool:
    x, y = door.at
    for room in world.rooms:
        x0, y0, x1, y1 = room.rect
        if abs(y - y0) < 0.06 or abs(y - y1) < 0.06:
            if x0 - 0.01 <= x <= x1 + 0.01:
                return True
    return False


def _walls(world: World) -> list[tuple[float, float, float, float]]:
    """Wall boxes (cx, cy, half_x, half_y): room edges merged, doorways cut out."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = defaultdict(list)
    for room in world.rooms:
        x0, y0, x1, y1 = room.rect
        lines[("h", round(y0, 3))].append((x0, x1))
        lines[("h", round(y1, 3))].append((x0, x1))
        lines[("v", round(x0, 3))].append((y0, y1))
        lines[("v", round(x1, 3))].append((y0, y1))
    gaps: dict[tuple[str, float], list[tuple[float, float]]] = defaultdict(list)
    for door in world.doors:
        x, y = door.at
        if _on_horizontal_wall(door, world):
            gaps[("h", round(y, 3))].append((x - door.width / 2, x + door.width / 2))
        else:
            gaps[("v", round(x, 3))].append((y - door.width / 2, y + door.width / 2))
    boxes = []
    for (axis, c), spans in lines.items():
        for lo, hi in _subtract(_union(spans), gaps.get((axis, c), [])):
            lo, hi = lo - WALL_T / 2, hi + WALL_T / 2
            mid, half = (lo + hi) / 2, (hi - lo) / 2
            if axis == "h":
                boxes.append((mid, c, half, WALL_T / 2))
            else:
                boxes.append((c, mid, WALL_T / 2, half))
    return boxes


def _union(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[list[float]] = []
    for lo, hi in sorted(spans):
        if out and lo <= out[-1][1] + 1e-6:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append([lo, hi])
    return [(a, b) for a, b in out]


def _subtract(spans: list[tuple[float, float]], gaps: list[tuple[float, float]]):
    for lo, hi in spans:
        cuts = sorted(g for g in gaps if g[1] > lo and g[0] < hi)
        cur = lo
        for g0, g1 in cuts:
            if g0 - WALL_T / 2 > cur:
                yield (cur, g0 - WALL_T / 2)
            cur = max(cur, g1 + WALL_T / 2)
        if hi > cur:
            yield (cur, hi)


def _robot(x: float, y: float, yaw: float) -> str:
    arm = 'gravcomp="1"'
    return f"""
    <body name="base" pos="0 0 0">
      <joint name="base_x" type="slide" axis="1 0 0" damping="20"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="20"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="5"/>
      <geom name="base_body" type="cylinder" size="0.25 0.16" pos="0 0 0.2" mass="30"
            rgba="1.0 0.55 0.0 1" {ROBOT}/>
      <geom name="base_front" type="box" size="0.05 0.12 0.02" pos="0.2 0 0.37" mass="0.5"
            rgba="1 1 0.2 1" {ROBOT}/>
      <geom name="mast" type="box" size="0.04 0.04 0.5" pos="-0.05 0 0.86" mass="2"
            rgba="0.95 0.95 0.95 1" {ROBOT}/>
      <body name="head" pos="-0.05 0 1.4">
        <geom name="head" type="sphere" size="0.09" mass="1" rgba="1.0 0.85 0.1 1" {ROBOT}/>
        <camera name="head_cam" pos="0.08 0 0" xyaxes="0 -1 0 0.3 0 1" fovy="55"/>
      </body>
      <body name="lift" pos="{SHOULDER_X} 0 {LIFT_Z0}" {arm}>
        <joint name="lift" type="slide" axis="0 0 1" range="0 0.75" damping="50" armature="1"/>
        <geom name="carriage" type="box" size="0.05 0.06 0.04" mass="1" rgba="0.2 0.2 0.2 1" {ROBOT}/>
        <body name="upper_arm" {arm}>
          <joint name="shoulder" type="hinge" axis="0 -1 0" range="-1.7 1.7" damping="4" armature="0.1"/>
          <geom name="upper_arm" type="capsule" fromto="0 0 0 {LINK1} 0 0" size="0.03" mass="1"
                rgba="1 0.6 0.1 1" {ROBOT}/>
          <body name="forearm" pos="{LINK1} 0 0" {arm}>
            <joint name="elbow" type="hinge" axis="0 -1 0" range="-2.95 2.95" damping="3" armature="0.05"/>
            <geom name="forearm" type="capsule" fromto="0 0 0 {LINK2} 0 0" size="0.025" mass="0.7"
                  rgba="1 0.7 0.2 1" {ROBOT}/>
            <body name="wrist" pos="{LINK2} 0 0" {arm}>
              <joint name="wrist_pitch" axis="0 -1 0" range="-2.6 2.6" damping="1" armature="0.02"/>
              <geom name="wrist" type="sphere" size="0.03" mass="0.2" rgba="0.3 0.3 0.3 1" {ROBOT}/>
              <body name="gripper" {arm}>
                <joint name="wrist_roll" axis="1 0 0" range="-1.9 1.9" damping="0.5" armature="0.02"/>
                <geom name="palm" type="box" size="0.02 0.085 0.025" pos="0.03 0 0" mass="0.3"
                      rgba="0.2 0.2 0.25 1" {ROBOT}/>
                <site name="grasp" pos="{GRASP_X} 0 0" size="0.01" rgba="0 1 0 0.5" group="4"/>
                <body name="finger_l" pos="0.04 0 0" {arm}>
                  <joint name="finger_l" type="slide"
                  axis="0 1 0" range="0 0.08" damping="2" armature="0.01"/>
                  <geom name="pad_l" type="box" size="0.05 0.006 0.022" pos="0.08 0.006 0" mass="0.05"
                        friction="1.2 0.02 0.001" condim="4" rgba="0.1 0.1 0.1 1" {ROBOT}/>
                </body>
                <body name="finger_r" pos="0.04 0 0" {arm}>
                  <joint name="finger_r" type="slide"
                  axis="0 -1 0" range="0 0.08" damping="2" armature="0.01"/>
                  <geom name="pad_r" type="box" size="0.05 0.006 0.022" pos="0.08 -0.006 0" mass="0.05"
                        friction="1.2 0.02 0.001" condim="4" rgba="0.1 0.1 0.1 1" {ROBOT}/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>"""


# Position servos: (joint, kp, force limit, ctrl range). Base values from SIM-NOTES.md.
SERVOS = (
    ("base_x", 3000, 300, (-100, 100)),
    ("base_y", 3000, 300, (-100, 100)),
    ("base_yaw", 400, 150, (-1000, 1000)),
    ("lift", 3000, 400, (0, 0.75)),
    ("shoulder", 400, 120, (-1.7, 1.7)),
    ("elbow", 250, 80, (-2.95, 2.95)),
    ("wrist_pitch", 80, 30, (-2.6, 2.6)),
    ("wrist_roll", 40, 15, (-1.9, 1.9)),
    ("finger_l", 300, 12, (0, 0.08)),
    ("finger_r", 300, 12, (0, 0.08)),
)


def _servo(joint: str, kp: float, force: float, ctrl: tuple[float, float]) -> str:
    return (f'<position name="{joint}" joint="{joint}" kp="{kp}" dampratio="1" '
            f'forcerange="{-force} {force}" forcelimited="true" ctrlrange="{ctrl[0]} {ctrl[1]}"/>')


ACTUATORS = "".join(_servo(*s) for s in SERVOS)


def build_mjcf(world: World) -> str:
    """The whole scene as an MJCF string (built fresh for every load_world)."""
    cx, cy, camera = _overview(world)
    parts = _static(world, cx, cy)
    contacts: list[str] = []
    actuators = [ACTUATORS]
    equalities: list[str] = []
    for door in world.doors:
        parts.append(_door(door, world))
        contacts.append(f'<exclude body1="door_{door.id}" body2="world"/>')
        actuators.append(_servo(f"door_{door.id}", 60, 40, (-1.75, 1.75)))
        equalities.append(f'<joint name="lock_{door.id}" joint1="door_{door.id}" active="false" '
                          f'solref="0.005 1"/>')
    for o in world.objects:
        parts.append(_object(o))
        equalities.append(f'<weld name="hold_{o.id}" body1="gripper" body2="{o.id}" active="false"/>')
        for pid in members(world):
            equalities.append(f'<weld name="give_{o.id}_{pid}" body1="hand_{pid}" '
                              f'body2="{o.id}" active="false"/>')
    placed = {p.id: p for p in world.people}
    for pid in members(world):
        if pid in placed:
            parts.append(_person(placed[pid]))
        else:
            parts.append(_person(Person(pid, "", parking_spot(world, pid), 0.0), away=True))
    parts.append('<body name="fault_obstacle" mocap="true" pos="-50 -50 0.4">'
                 f'<geom name="fault_obstacle" type="box" size="0.22 0.22 0.4" rgba="0.9 0.1 0.6 1" '
                 f'{STATIC}/></body>')
    rx, ry, ryaw = world.robot
    parts.append(_robot(rx, ry, ryaw))
    return f"""<mujoco model="idro_house_{world.name}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" jacobian="sparse"
          iterations="20" ls_iterations="8"><flag sleep="enable"/></option>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.05" zfar="60"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0.02 0.02 0.02"/>
  </visual>
  <default><geom solref="0.01 1" solimp="0.95 0.99 0.001"/></default>
  <worldbody>
    <light name="sun" pos="{cx} {cy} 12" dir="0 0 -1" directional="true"
           castshadow="false" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
    {camera}
    {''.join(parts)}
  </worldbody>
  <contact>{''.join(contacts)}</contact>
  <equality>{''.join(equalities)}</equality>
  <actuator>{''.join(actuators)}</actuator>
</mujoco>"""


def _overview(world: World) -> tuple[float, float, str]:
    """The house's centre and the overview camera over it: high and narrow, nearly
    orthographic, so walls read as lines and rooms as floors."""
    x0 = min(r.rect[0] for r in world.rooms)
    y0 = min(r.rect[1] for r in world.rooms)
    x1 = max(r.rect[2] for r in world.rooms)
    y1 = max(r.rect[3] for r in world.rooms)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    fovy = 24.0
    tilt = math.radians(6)
    height = ((y1 - y0) / 2 + 0.5) / math.tan(math.radians(fovy / 2)) + WALL_H
    cam = (cx, cy - (height - WALL_H) * math.tan(tilt), height)
    return cx, cy, (f'<camera name="overview" pos="{cam[0]} {cam[1]} {cam[2]}" '
                    f'xyaxes="1 0 0 0 {math.cos(tilt):.4f} {math.sin(tilt):.4f}" fovy="{fovy}"/>')


def _static(world: World, cx: float, cy: float) -> list[str]:
    """The floor, each room's floor colour, the walls, the furniture, the blocked rects and the
    places: everything that never moves."""
    x0 = min(r.rect[0] for r in world.rooms)
    y0 = min(r.rect[1] for r in world.rooms)
    x1 = max(r.rect[2] for r in world.rooms)
    y1 = max(r.rect[3] for r in world.rooms)
    span = max(x1 - x0, (y1 - y0) * 4 / 3)
    parts = [f'<geom name="floor" type="plane" size="{span} {span} 0.1" pos="{cx} {cy} 0" '
             f'rgba="0.35 0.35 0.38 1" contype="1" conaffinity="1"/>']
    add = parts.append
    for room in world.rooms:
        rx0, ry0, rx1, ry1 = room.rect
        add(f'<geom name="floor_{room.name}" type="box" size="{(rx1 - rx0) / 2} {(ry1 - ry0) / 2} 0.001" '
            f'pos="{(rx0 + rx1) / 2} {(ry0 + ry1) / 2} 0.001" rgba="{_rgba(room.floor)}" {VISUAL}/>')
    for i, (wx, wy, hx, hy) in enumerate(_walls(world)):
        add(f'<geom name="wall_{i}" type="box" size="{hx} {hy} {WALL_H / 2}" pos="{wx} {wy} {WALL_H / 2}" '
            f'rgba="0.93 0.93 0.90 1" {STATIC}/>')
    for f in world.furniture:
        fx0, fy0, fx1, fy1 = f.rect
        add(f'<geom name="{f.id}" type="box" size="{(fx1 - fx0) / 2} {(fy1 - fy0) / 2} {f.height / 2}" '
            f'pos="{(fx0 + fx1) / 2} {(fy0 + fy1) / 2} {f.height / 2}" rgba="{_rgba(f.color)}" {STATIC}/>')
    for i, (bx0, by0, bx1, by1) in enumerate(world.blocked):
        add(f'<geom name="blocked_{i}" type="box" size="{(bx1 - bx0) / 2} {(by1 - by0) / 2} 0.5" '
            f'pos="{(bx0 + bx1) / 2} {(by0 + by1) / 2} 0.5" rgba="0.9 0.1 0.6 1" {STATIC}/>')
    parts.extend(_place(p) for p in world.places)
    return parts


def _door(door: Door, world: World) -> str:
    """A door's panel on its hinge, with the knob and the handle site 0.85 along it."""
    g = door_geometry(door, world)
    half = g["length"] / 2
    return (f'<body name="door_{door.id}" pos="{g["hx"]} {g["hy"]} 0" euler="0 0 {g["yaw"]}">'
            f'<joint name="door_{door.id}" type="hinge" axis="0 0 1" range="-1.75 1.75" damping="8"/>'
            f'<geom name="door_{door.id}" type="box" size="{half} {PANEL_HALF_T} 0.95" '
            f'pos="{half + PANEL_GAP} 0 0.97" '
            f'mass="10" rgba="0.55 0.35 0.20 1" {STATIC}/>'
            f'<geom name="knob_{door.id}" type="sphere" size="0.035" pos="{g["length"] * 0.85} 0 1.0" '
            f'rgba="0.9 0.8 0.2 1" {VISUAL}/>'
            f'<site name="handle_{door.id}" pos="{g["length"] * 0.85} 0 1.0" size="0.02"/>'
            f'</body>')


def _place(p) -> str:
    x, y = p.position
    sx, sy, h = p.size
    if p.kind == "wastebasket":
        t = 0.012
        walls = [
            (0, 0, t / 2, sx / 2, sy / 2, t / 2),
            (sx / 2 - t / 2, 0, h / 2, t / 2, sy / 2, h / 2),
            (-sx / 2 + t / 2, 0, h / 2, t / 2, sy / 2, h / 2),
            (0, sy / 2 - t / 2, h / 2, sx / 2, t / 2, h / 2),
            (0, -sy / 2 + t / 2, h / 2, sx / 2, t / 2, h / 2),
        ]
        geoms = "".join(
            f'<geom name="{p.id}_{i}" type="box" size="{a} {b} {c}" pos="{px} {py} {pz}" '
            f'rgba="0.25 0.25 0.3 1" {STATIC}/>' for i, (px, py, pz, a, b, c) in enumerate(walls))
        return f'<body name="{p.id}" pos="{x} {y} 0">{geoms}</body>'
    if p.kind == "plant":
        r = min(sx, sy) / 2
        return (f'<body name="{p.id}" pos="{x} {y} 0">'
                f'<geom name="{p.id}_pot" type="cylinder" size="{r} {h / 2}" pos="0 0 {h / 2}" '
                f'rgba="0.65 0.30 0.15 1" {STATIC}/>'
                f'<geom name="{p.id}_leaves" type="sphere" size="{r * 0.9}" pos="0 0 {h + r * 0.6}" '
                f'rgba="0.15 0.6 0.15 1" {VISUAL}/></body>')
    return (f'<body name="{p.id}" pos="{x} {y} 0"><geom name="{p.id}" type="box" '
            f'size="{sx / 2} {sy / 2} {h / 2}" pos="0 0 {h / 2}" rgba="0.5 0.5 0.5 1" {STATIC}/></body>')


def _object(o) -> str:
    x, y, z = o.position
    size = " ".join(f"{s}" for s in o.size)
    return (f'<body name="{o.id}" pos="{x} {y} {z}"><freejoint name="{o.id}"/>'
            f'<geom name="{o.id}" type="{o.shape}" size="{size}" mass="{o.mass}" '
            f'friction="1.0 0.02 0.001" condim="4" rgba="{_rgba(o.color)}" {STATIC}/>'
            f'<site name="{o.id}_top" pos="0 0 {o.half_height}" size="0.01" group="4"/></body>')


def members(world: World) -> tuple[str, ...]:
    """Everyone with a person body: the household, then anyone else the world places."""
    return tuple(dict.fromkeys([*world.household, *(p.id for p in world.people)]))


def parking_spot(world: World, pid: str) -> tuple[float, float]:
    """Where `pid` stands while away (one spot each, out of the house)."""
    ids = members(world)
    k = ids.index(pid) if pid in ids else len(ids)
    return (PARK_ORIGIN[0] - PARK_STEP * (k % 8), PARK_ORIGIN[1] + PARK_STEP * (k // 8))


def _person_attrs(kind: str, away: bool) -> str:
    contype, conaffinity, group = (0, 0, HIDDEN_GROUP) if away else PERSON_GEOMS[kind]
    return f'contype="{contype}" conaffinity="{conaffinity}" group="{group}"'


def _person(p: Person, away: bool = False) -> str:
    x, y = p.position
    hx, hy, hz = PERSON_HAND

    def attrs(kind: str) -> str:
        return _person_attrs(kind, away)

    return (f'<body name="person_{p.id}" mocap="true" pos="{x} {y} 0" '
            f'euler="0 0 {math.radians(p.yaw)}">'
            f'<geom name="person_{p.id}" type="capsule" fromto="0 0 0.2 0 0 1.35" size="0.17" '
            f'rgba="0.2 0.75 0.85 1" {attrs("person")}/>'
            f'<geom name="head_{p.id}" type="sphere" size="0.12" pos="0 0 1.6" '
            f'rgba="0.95 0.8 0.65 1" {attrs("head")}/>'
            f'<geom name="arm_{p.id}" type="capsule" fromto="0.05 0 1.3 {hx - 0.03} 0 {hz}" size="0.035" '
            f'rgba="0.95 0.8 0.65 1" {attrs("arm")}/>'
            f'<body name="hand_{p.id}" pos="{hx} {hy} {hz}">'
            f'<geom name="hand_{p.id}" type="sphere" size="0.04" rgba="0.95 0.8 0.65 1" {attrs("hand")}/>'
            f'<site name="hand_{p.id}" size="0.01"/></body></body>')
