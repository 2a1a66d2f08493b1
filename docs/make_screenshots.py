"""Regenerate screenshots/: the app mid-run ("Bring me a coke"), the teach flow, a second
coke after the only can was handed over and the snapshot pane's two views, SVG + PNG.

    .venv/bin/python docs/make_screenshots.py [--out screenshots] [--size 160x48]

Runs the real app (engine, CLIPS, MuJoCo) headless in a temporary case base, so the
shipped cases/ are never written. PNGs come from the SVGs through `rsvg-convert`
(Debian: apt-get install -y librsvg2-bin).
"""
from __future__ import annotations

import argparse
import asyncio
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("IDRO_IMAGE", "halfcell")  # SVG export shows half-blocks only
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.interaction_ui import Asked, DemonstrationWanted  # noqa: E402

CELL = re.compile(r'(<text [^>]*?x=")([\d.]+)("[^>]*?textLength=")([\d.]+)("[^>]*>)((?:&#160;)+)')


def fix_leading_spaces(svg: str) -> str:
    """rsvg drops a text run's leading no-break spaces; move them into the run's x instead."""
    cell = re.search(r'textLength="([\d.]+)"[^>]*>.</text>', svg)  # one character's width
    width = float(cell.group(1)) if cell else 12.2

    def shift(m: re.Match[str]) -> str:
        n = m.group(6).count("&#160;")
        return (f"{m.group(1)}{float(m.group(2)) + n * width:.1f}{m.group(3)}"
                f"{max(float(m.group(4)) - n * width, width):.1f}{m.group(5)}")

    return CELL.sub(shift, svg)


def to_png(svg_path: Path) -> Path:
    png = svg_path.with_suffix(".png")
    if shutil.which("rsvg-convert") is None:
        print("rsvg-convert not found (apt-get install -y librsvg2-bin): SVG only", file=sys.stderr)
        return svg_path
    fixed = svg_path.with_suffix(".fixed.svg")
    fixed.write_text(fix_leading_spaces(svg_path.read_text(encoding="utf-8")), encoding="utf-8")
    subprocess.run(["rsvg-convert", str(fixed), "-o", str(png)], check=True)
    fixed.unlink()
    return png


async def until(pilot, predicate, timeout: float = 120.0) -> None:
    for _ in range(int(timeout / 0.05)):
        if predicate():
            return
        await pilot.pause(0.05)
    raise TimeoutError("the app did not get there in time")


async def say(app: IdroApp, text: str) -> None:
    app.main.chat.input.value = text
    await app.main.chat.input.action_submit()


async def ready(app: IdroApp, pilot) -> None:
    """The app with its session up and a still cursor (screenshots without a blink)."""
    await pilot.pause()
    await until(pilot, lambda: app.main.session is not None)
    app.main.chat.input.cursor_blink = False


async def coke_with_a_can(app: IdroApp, pilot) -> None:
    """Fig. 7 to its end: "Bring me a coke", the can accepted for the glass."""
    await say(app, "Bring me a coke")
    await until(pilot, lambda: isinstance(app.main.interaction.pending, Asked))
    await say(app, "A can of coke is also O.K.")
    await until(pilot, lambda: not app.main.running)


async def mid_run(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.main.interaction.pending, Asked))
        await pilot.pause(0.3)
        shots = [Path(app.save_screenshot(f"question-{size[0]}x{size[1]}.svg", str(out)))]
        await say(app, "A can of coke is also O.K.")
        await until(pilot, lambda: any(r[2] == "GraspCylinder" for r in app.main.trace.rows()))
        app.main.action_snapshot()
        await pilot.pause(0.5)
        shots.append(Path(app.save_screenshot(f"mid-run-{size[0]}x{size[1]}.svg", str(out))))
        await until(pilot, lambda: not app.main.running)
        await pilot.pause(0.3)
        shots.append(Path(app.save_screenshot(f"done-{size[0]}x{size[1]}.svg", str(out))))
    return shots


async def second_coke(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    """The house between commands: the only can was handed over, a second coke is refused and
    the robot says where the first went; the World pane shows it."""
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        await coke_with_a_can(app, pilot)
        await app.workers.wait_for_complete()
        await say(app, "Bring me a coke")
        await until(pilot, lambda: not app.main.running)
        await app.workers.wait_for_complete()
        await pilot.pause(0.3)
        return [Path(app.save_screenshot(f"second-coke-{size[0]}x{size[1]}.svg", str(out)))]


async def teach(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        await say(app, "teach: water the plant")
        await until(pilot, lambda: isinstance(app.main.interaction.pending, DemonstrationWanted))
        for step in ("find the watering can", "grasp it", "go to the plant", "pour water",
                     "put the can back", "done"):
            await say(app, step)
            await pilot.pause(0.1)
        await until(pilot, lambda: isinstance(app.main.interaction.pending, Asked)
                    or not app.main.running)
        await pilot.pause(0.3)
        shots = [Path(app.save_screenshot(f"teach-confirm-{size[0]}x{size[1]}.svg", str(out)))]
        if isinstance(app.main.interaction.pending, Asked):
            await say(app, "yes")
        await until(pilot, lambda: not app.main.running)
        await pilot.pause(0.3)
        shots.append(Path(app.save_screenshot(f"teach-done-{size[0]}x{size[1]}.svg", str(out))))
    return shots


async def camera(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    """The snapshot pane's two views: the overview, then (F4) the robot's head camera; at the
    first size also the PNGs the sim renders of both."""
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        pane = app.query_one("SnapshotPane")
        app.main.action_snapshot()
        await until(pilot, lambda: pane.count >= 1)
        await pilot.pause(0.3)
        shots = [Path(app.save_screenshot(f"overview-{size[0]}x{size[1]}.svg", str(out)))]
        await pilot.press("f4")
        await until(pilot, lambda: pane.count >= 2)
        await pilot.pause(0.3)
        shots.append(Path(app.save_screenshot(f"robot-view-{size[0]}x{size[1]}.svg", str(out))))
        if not (out / "robot-view.png").exists() or size == (160, 48):
            app.main.session.robot.snapshot(str(out / "robot-view.png"), camera="robot")
            app.main.session.robot.snapshot(str(out / "overview.png"), camera="overview")
    return shots


async def repair(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    """Recovery ran out and the task model repaired the plan: someone took the coke to the
    bedroom, the robot searched the rooms nearest first and the trace shows each repair."""
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        app.main.session.reset_world("default", faults=({"kind": "moved_object", "object": "coke_can",
                                                     "to": "bedroom"},))
        await coke_with_a_can(app, pilot)
        await app.workers.wait_for_complete()
        rows = app.main.trace.rows()
        first = next(i for i, r in enumerate(rows) if r[0].startswith("⟳ repair"))
        app.main.trace.table.move_cursor(row=first)  # the first repair, shown whole below the table
        await pilot.pause(0.3)
        return [Path(app.save_screenshot(f"repair-{size[0]}x{size[1]}.svg", str(out)))]


async def asked_and_answered(app: IdroApp, pilot, said: str, answer: str, name: str, out: Path,
                             size: tuple[int, int]) -> list[Path]:
    """Say `said`, shoot the question it asks (NAME-COLSxROWS), answer, shoot the end (NAME-done-...)."""
    await say(app, said)
    await until(pilot, lambda: isinstance(app.main.interaction.pending, Asked))
    await pilot.pause(0.3)
    shots = [Path(app.save_screenshot(f"{name}-{size[0]}x{size[1]}.svg", str(out)))]
    await say(app, answer)
    await until(pilot, lambda: not app.main.running)
    await app.workers.wait_for_complete()
    await pilot.pause(0.3)
    shots.append(Path(app.save_screenshot(f"{name}-done-{size[0]}x{size[1]}.svg", str(out))))
    return shots


async def which_door(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    """What the words leave open is asked before a case is retrieved: "close the door" said in
    the living room, which has two doors; "the kitchen one" closes the kitchen door."""
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        app.main.session.reset_world({"base": "default", "people": {
            "mother": {"room": "living_room", "position": [3.5, 1.6], "yaw": 0}}})
        app.main.switch_user("mother")  # as the context bar does: the house says where she is
        await until(pilot, lambda: app.main.context.location == "living_room")
        return await asked_and_answered(app, pilot, "Close the door", "the kitchen one", "which-door", out,
                                        size)


async def confirm(out: Path, size: tuple[int, int], cases: Path) -> list[Path]:
    """A reading whose words name more than it uses is confirmed before the robot moves: "pull
    it nearer" after a remark about the watering can asks "Shall I pull the watering can closer?"."""
    app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
    async with app.run_test(size=size) as pilot:
        await ready(app, pilot)
        return await asked_and_answered(app, pilot, "I'd like to have a look at that watering can, the spout "
                                        "seems bent. Could you pull it nearer?", "yes", "confirm", out, size)


FLOWS = {"mid-run": mid_run, "teach": teach, "second-coke": second_coke, "camera": camera,
         "repair": repair, "which-door": which_door, "confirm": confirm}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(REPO / "screenshots"))
    parser.add_argument("--size", action="append",
                        help="COLSxROWS (default 160x48, 120x40 and 80x24, the compact layout)")
    parser.add_argument("--flow", action="append", choices=sorted(FLOWS),
                        help="only these flows (default: all)")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sizes = [tuple(int(v) for v in s.split("x")) for s in (args.size or ["160x48", "120x40", "80x24"])]
    for size in sizes:
        for flow in (FLOWS[f] for f in (args.flow or FLOWS)):
            with tempfile.TemporaryDirectory() as tmp:
                cases = Path(tmp) / "cases"
                shutil.copytree(REPO / "cases", cases)
                for svg in asyncio.run(flow(out, size, cases)):
                    print(svg, to_png(svg))
    return 0


if __name__ == "__main__":
    sys.exit(main())
