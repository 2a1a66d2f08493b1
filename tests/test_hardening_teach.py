"""Issue 27 item 1: two or three people teaching at once on one case base lose nothing. A
taught case takes the retained cases' race-free path: its id is decided under the case base's
lock, and the very same demonstration taught twice is stored once."""
from __future__ import annotations

import json
import multiprocessing
import subprocess
import sys
from pathlib import Path

import pytest
from test_hardening_support import REPO, env

from engine.casebase.store import CaseBase
from engine.retain.teach import MappedStep, StepMapper, build_case, store_taught
from engine.rtdl.io import parse_case
from engine.understand.query import Context, Query

WATERING = ["find the watering can", "grasp it", "go to the plant", "pour water", "put the can back"]


def _taught(steps: list[str]):
    mapper = StepMapper()
    mapped: list[MappedStep] = []
    for raw in steps:
        step = mapper.map_step(raw, mapped)
        assert isinstance(step, MappedStep), step
        mapped.append(step)
    query = Query("water the plant", "", context=Context(user="father", location="bedroom", time="10:00"))
    return build_case("water the plant", query, mapped, "water-plant")


def _teacher(directory: str, case, barrier, results) -> None:  # pragma: no cover - a child
    cb = CaseBase(Path(directory))  # each looks before any has stored: all propose one id
    barrier.wait()
    results.put(store_taught(cb, case))


def test_three_processes_teaching_at_once_keep_every_different_demonstration(case_dir: Path) -> None:
    same, other = _taught(WATERING), _taught(WATERING[:-1])
    ctx = multiprocessing.get_context("fork")
    barrier, results = ctx.Barrier(3), ctx.Queue()
    children = [ctx.Process(target=_teacher, args=(str(case_dir), case, barrier, results))
                for case in (same, same, other)]
    for c in children:
        c.start()
    got = [results.get(timeout=60) for _ in children]
    for c in children:
        c.join(timeout=60)
        assert c.exitcode == 0
    stored = sorted(p.stem for p in case_dir.glob("water-plant*.xml"))
    assert len(stored) == 2, stored  # the two identical demonstrations are one case
    assert all(path is not None and Path(path).is_file() for _, _, _, path in got), got
    assert sum(novel for _, novel, _, _ in got) == 2
    by_steps = {len(parse_case(case_dir / f"{cid}.xml").subtasks) for cid in stored}
    assert by_steps == {len(same.subtasks), len(other.subtasks)}
    assert not CaseBase(case_dir).problems


def test_a_taught_case_the_disk_refuses_is_said_in_the_reason(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    (case_dir / ".lock").mkdir()  # the lock cannot be opened: nothing can be stored
    case_id, novel, reason, path = store_taught(cb, _taught(WATERING))
    assert path is None and reason.startswith("not stored: ") and ".lock" in reason
    assert cb.write_error is not None and not list(case_dir.glob("water-plant*.xml"))


@pytest.mark.sim
def test_concurrent_teach_runs_all_succeed_and_store_each_demonstration(tmp_path: Path,
                                                                       case_dir: Path) -> None:
    shorter = tmp_path / "shorter.yaml"
    text = (REPO / "scenarios" / "teach_water_plant.yaml").read_text(encoding="utf-8")
    shorter.write_text(text.replace("      - put the can back\n", ""), encoding="utf-8")
    scenarios = [REPO / "scenarios" / "teach_water_plant.yaml"] * 2 + [shorter]
    procs = [subprocess.Popen([sys.executable, "-m", "idro_tui.cli", "run", str(s), "--json",
                               "--cases", str(case_dir)], cwd=REPO, env=env(tmp_path),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for s in scenarios]
    outs = [p.communicate(timeout=300) for p in procs]
    for p, (out, err) in zip(procs, outs, strict=True):
        assert p.returncode == 0, (err, out[-600:])
    retained = [next(e for e in map(json.loads, out.splitlines()) if e["event"] == "retained")
                for out, _ in outs]
    assert all(Path(e["path"]).is_file() for e in retained), retained
    assert len(list(case_dir.glob("water-plant*.xml"))) == 2
