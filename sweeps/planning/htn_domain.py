"""The bring task as an HTN for GTPyhop, with a path-finding method for travelling.

bring(obj, user) -> travel(obj's room), pick(obj), travel(user's room), handover(obj, user).
travel(dest) is recursive: done when there, else one move to the neighbour nearest `dest`
(BFS distances over the doors, ties by room name) and travel on. Doors are rigid relations
kept outside the state, as in GTPyhop's own examples, so the planner does not copy them.
"""
from __future__ import annotations

import contextlib
import io
from collections import deque

from sweeps.planning.houses import USER, Problem
from sweeps.planning.validate import Step

with contextlib.redirect_stdout(io.StringIO()):  # GTPyhop prints a banner on import
    import gtpyhop

_rigid: dict[str, dict] = {"adj": {}, "dist": {}}


def _dist_to(dest: str) -> dict[str, int]:
    cached = _rigid["dist"].get(dest)
    if cached is None:
        adj = _rigid["adj"]
        cached = {dest: 0}
        queue = deque((dest,))
        while queue:
            room = queue.popleft()
            for nxt in adj[room]:
                if nxt not in cached:
                    cached[nxt] = cached[room] + 1
                    queue.append(nxt)
        _rigid["dist"][dest] = cached
    return cached


def move(state, src, dst):
    if state.loc["robot"] == src and dst in _rigid["adj"][src]:
        state.loc["robot"] = dst
        return state
    return False


def pick(state, obj):
    if state.holding["robot"] is None and state.at[obj] == state.loc["robot"]:
        state.holding["robot"] = obj
        state.at[obj] = "robot"
        return state
    return False


def handover(state, obj, user):
    if state.holding["robot"] == obj and state.loc[user] == state.loc["robot"]:
        state.holding["robot"] = None
        state.at[obj] = user
        return state
    return False


def m_bring(state, obj, user):
    return [("travel", state.at[obj]), ("pick", obj), ("travel", state.loc[user]),
            ("handover", obj, user)]


def m_travel_arrived(state, dest):
    return [] if state.loc["robot"] == dest else False


def m_travel_step(state, dest):
    here = state.loc["robot"]
    if here == dest:
        return False
    dist = _dist_to(dest)
    options = [n for n in _rigid["adj"][here] if n in dist]
    if not options:
        return False
    nxt = min(options, key=lambda n: (dist[n], n))
    return [("move", here, nxt), ("travel", dest)]


_domain = None


def _ensure_domain() -> None:
    global _domain
    if _domain is None:
        with contextlib.redirect_stdout(io.StringIO()):
            _domain = gtpyhop.Domain("idro_bring")
            gtpyhop.declare_actions(move, pick, handover)
            gtpyhop.declare_task_methods("bring", m_bring)
            gtpyhop.declare_task_methods("travel", m_travel_arrived, m_travel_step)
            gtpyhop.set_verbose_level(0)
            gtpyhop.set_recursive_planning(False)
    gtpyhop.set_current_domain(_domain)


def load(problem: Problem):
    """Set the rigid relations and return (initial state, todo list); not timed."""
    _ensure_domain()
    _rigid["adj"] = {r: frozenset(n) for r, n in problem.adjacency().items()}
    _rigid["dist"] = {}
    state = gtpyhop.State("house")
    state.loc = {"robot": problem.robot_room, USER: problem.user_room}
    state.at = {o.id: o.room for o in problem.objects}
    state.holding = {"robot": None}
    return state, [("bring", problem.target, USER)]


def solve(state, todo) -> list[Step] | None:
    with contextlib.redirect_stdout(io.StringIO()):
        plan = gtpyhop.find_plan(state, todo)
    if not plan:
        return None
    return [_normal(a) for a in plan]


def _normal(action: tuple) -> Step:
    name, *args = action
    if name == "handover":
        return ("handover", args[0])
    return (name, *args)
