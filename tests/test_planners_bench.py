"""The planning-time study at small sizes: same problems, one validator, every plan checked."""
from __future__ import annotations

from collections import deque

import pytest

from sweeps.planning import study
from sweeps.planning.houses import make_house
from sweeps.planning.validate import validate


def _bfs(adj, start):
    dist = {start: 0}
    q = deque([start])
    while q:
        r = q.popleft()
        for n in adj[r]:
            if n not in dist:
                dist[n] = dist[r] + 1
                q.append(n)
    return dist


@pytest.fixture(scope="module")
def house():
    return make_house(5, 10)


def _good_plan(problem):
    adj = problem.adjacency()
    def path(a, b):
        dist = _bfs(adj, b)
        out, here = [], a
        while here != b:
            nxt = min((n for n in adj[here]), key=lambda n: (dist[n], n))
            out.append(("move", here, nxt))
            here = nxt
        return out
    return (path(problem.robot_room, problem.object_room) + [("pick", problem.target)]
            + path(problem.object_room, problem.user_room) + [("handover", problem.target)])


def test_houses_are_seeded_and_put_the_coke_and_user_a_diameter_apart():
    a, b = make_house(20, 100, seed=3), make_house(20, 100, seed=3)
    assert a == b
    adj = a.adjacency()
    longest = max(max(_bfs(adj, r).values()) for r in a.rooms)
    assert _bfs(adj, a.object_room)[a.user_room] == longest
    assert [o.id for o in a.objects if o.kind == "coke"] == [a.target]
    assert {o.room for o in a.objects if o.id == a.target} == {a.object_room}
    assert len(a.rooms) == 20 and len(a.objects) == 100


def test_validator_accepts_a_plan_that_hands_the_coke_over(house):
    verdict = validate(house, _good_plan(house))
    assert verdict.ok, verdict.reason
    assert verdict.length == len(_good_plan(house))


def test_validator_rejects_a_move_through_a_wall(house):
    doors = {frozenset(d) for d in house.doors}
    wall = next(r for r in house.rooms
                if r != house.robot_room and frozenset((house.robot_room, r)) not in doors)
    verdict = validate(house, [("move", house.robot_room, wall)] + _good_plan(house))
    assert not verdict.ok and "no door" in verdict.reason


def test_validator_rejects_the_wrong_object(house):
    other = next(o for o in house.objects if o.id != house.target)
    plan = [(s[0], other.id) if s[0] in ("pick", "handover") else s for s in _good_plan(house)]
    assert not validate(house, plan).ok


def test_validator_rejects_a_handover_away_from_the_user(house):
    plan = _good_plan(house)
    pick = plan.index(("pick", house.target))
    verdict = validate(house, plan[: pick + 1] + [("handover", house.target)])
    assert not verdict.ok and "user is in" in verdict.reason


def test_every_system_plans_the_same_valid_shortest_route(house):
    for extra in ("gtpyhop", "unified_planning", "up_fast_downward", "up_pyperplan"):
        pytest.importorskip(extra, reason="the bench extra is not installed")
    cells, runners = study.run_study([(5, 10)], timeout=30, reps=1, log=lambda _: None)
    assert {c.system for c in cells} == set(study.SYSTEMS)
    shortest = len(_good_plan(house))
    for cell in cells:
        assert cell.solved == cell.runs >= 1, (cell.system, cell.failure)
        assert cell.length == shortest, cell.system
    assert runners["idro"].cold_ms and runners["idro"].drift is not None


def test_a_timeout_counts_as_unsolved_in_the_table():
    problem = make_house(5, 10)
    cell = study.Cell("pyperplan", problem.size)
    cell.record(0.0, None, problem, "timeout")
    row = study.table([cell], ["pyperplan"], 60).splitlines()[-1]
    assert "0/1 (timeout 60 s)" in row and "> 60000" in row


def test_an_invalid_plan_does_not_count_as_solved():
    problem = make_house(5, 10)
    cell = study.Cell("gtpyhop", problem.size)
    cell.record(1.0, [("handover", problem.target)], problem)
    assert cell.solved == 0 and cell.median_ms is None and cell.failure.startswith("invalid")


def test_writing_the_section_leaves_other_sections_alone(tmp_path):
    doc = tmp_path / "benchmarks.md"
    doc.write_text("# Benchmarks\n\n## Retrieval\n\nfast.\n")
    study.write_section(doc, "first")
    study.write_section(doc, "second")
    text = doc.read_text()
    assert "## Retrieval\n\nfast." in text
    assert text.count(study.SECTION) == 1 and "second" in text and "first" not in text
    doc.write_text(text + "\n## Later\n\nkept.\n")
    study.write_section(doc, "third")
    assert "## Later\n\nkept." in doc.read_text() and "third" in doc.read_text()


def test_report_from_saved_results_names_the_targets(tmp_path):
    problem = make_house(5, 10)
    cells = []
    for system, ms in (("idro", 2.0), ("gtpyhop", 9.0), ("fast-downward", None)):
        cell = study.Cell(system, problem.size)
        if ms is None:
            cell.record(0.0, None, problem, "timeout")
        else:
            cell.record(ms, _good_plan(problem), problem)
        cells.append(cell)
    body = study.report(cells, ["a note"], ["idro", "gtpyhop", "fast-downward"], 60, "cmd", 1.0)
    assert "- a note" in body
    assert "≤ 5 ms at every size: yes" in body
    assert "GTPyhop (HTN) 9.0 ms (4.5× IDRO's time)" in body
    assert "Fast Downward lama-first unsolved within 60 s" in body


@pytest.fixture
def bench_cli(tmp_path, monkeypatch):
    """bench.planners' command line over a stubbed study: what it writes, where."""
    from bench import planners

    problem = make_house(5, 10)

    def fake_study(sizes, *, timeout, reps, systems, **_):
        cells = []
        for system in systems:
            cell = study.Cell(system, problem.size)
            cell.record(1.0, _good_plan(problem), problem)
            cells.append(cell)
        return cells, {}

    plotted: list[str] = []
    monkeypatch.setattr(planners, "run_study", fake_study)
    monkeypatch.setattr(planners, "runner_notes", lambda runners: [])
    monkeypatch.setattr(planners, "plot", lambda cells, systems, timeout, path: plotted.append(path.name))
    monkeypatch.setattr(planners, "DOCS", tmp_path / "docs")
    monkeypatch.setattr(planners, "RAW", tmp_path / "last_run.json")
    (tmp_path / "docs").mkdir()

    def run(*argv: str) -> list[str]:
        plotted.clear()
        assert planners.main(list(argv)) == 0
        return sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) + plotted

    return run


def test_a_subset_of_systems_leaves_the_docs_alone(bench_cli):
    assert bench_cli("--systems", "idro,gtpyhop") == []


def test_quick_and_another_bound_leave_the_docs_alone(bench_cli):
    assert bench_cli("--quick") == []
    assert bench_cli("--timeout", "5") == []


def test_a_full_run_writes_the_docs_and_the_raw_results(bench_cli):
    assert bench_cli() == ["benchmarks.md", "last_run.json", "planning_time.png"]


def test_write_writes_the_docs_of_a_subset_too(bench_cli):
    assert bench_cli("--systems", "idro,gtpyhop", "--write") == [
        "benchmarks.md", "last_run.json", "planning_time.png"]
