"""Room-graph routing: shortest door routes, deterministic ties, clear errors."""
from __future__ import annotations

import random
from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.errors import IdroError
from engine.reuse.routes import RoomGraph, room_graph, route
from engine.robot import DoorFact, WorldFacts


def world(rooms: list[str], edges: list[tuple[str, str]], closed: set[int] = frozenset()) -> WorldFacts:
    doors = tuple(DoorFact(f"d{i}", (a, b), i not in closed) for i, (a, b) in enumerate(edges))
    return WorldFacts(rooms=tuple(rooms), objects=(), doors=doors, people={}, robot_room=rooms[0])


HOUSE = world(
    ["bedroom", "hall", "kitchen", "living_room", "bath"],
    [("bedroom", "hall"), ("hall", "kitchen"), ("hall", "living_room"), ("living_room", "kitchen"),
     ("bath", "bedroom")],
)


def test_route_goes_through_the_doors_from_start_to_goal_inclusive():
    assert route(HOUSE, "bath", "kitchen") == ("bath", "bedroom", "hall", "kitchen")


def test_route_to_the_same_room_is_that_room():
    assert route(HOUSE, "kitchen", "kitchen") == ("kitchen",)


def test_equal_length_routes_break_ties_by_room_name():
    # a square: a-b-d and a-c-d are both two doors long; b comes before c
    square = world(["a", "b", "c", "d"], [("a", "c"), ("c", "d"), ("a", "b"), ("b", "d")])
    assert route(square, "a", "d") == ("a", "b", "d")
    assert route(square, "d", "a") == ("d", "b", "a")


def test_unreachable_room_raises_idro_error_naming_both_rooms():
    split = world(["a", "b", "c"], [("a", "b")])
    with pytest.raises(IdroError, match="'a'.*'c'"):
        route(split, "a", "c")


def test_unknown_room_raises_idro_error_listing_known_rooms():
    with pytest.raises(IdroError, match="unknown room 'attic'.*bedroom"):
        route(HOUSE, "bedroom", "attic")


def test_door_to_an_unknown_room_is_reported():
    with pytest.raises(IdroError, match="door 'd0'.*'garage'"):
        RoomGraph(world(["a"], [("a", "garage")]))


def test_closed_doors_are_passable_by_default_and_reported_on_the_route():
    w = world(["a", "b", "c"], [("a", "b"), ("b", "c")], closed={1})
    graph = RoomGraph(w)
    rooms = graph.route("a", "c")
    assert rooms == ("a", "b", "c")
    assert [d.open for d in graph.doors_on(rooms)] == [True, False]


def test_closed_doors_can_be_excluded():
    w = world(["a", "b", "c"], [("a", "b"), ("b", "c")], closed={1})
    with pytest.raises(IdroError, match="no way"):
        RoomGraph(w, through_closed=False).route("a", "c")


def test_room_graph_is_cached_per_world_object():
    assert room_graph(HOUSE) is room_graph(HOUSE)
    other = world(["x", "y"], [("x", "y")])
    assert room_graph(other).route("x", "y") == ("x", "y")
    assert room_graph(HOUSE).route("bath", "hall") == ("bath", "bedroom", "hall")


def _bfs_length(edges: list[tuple[int, int]], n: int, s: int, g: int) -> int | None:
    adj: dict[int, list[int]] = {i: [] for i in range(n)}
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    seen = {s: 0}
    q = deque([s])
    while q:
        r = q.popleft()
        for x in adj[r]:
            if x not in seen:
                seen[x] = seen[r] + 1
                q.append(x)
    return seen.get(g)


@settings(max_examples=150, deadline=None)
@given(st.integers(2, 30), st.integers(0, 10_000), st.data())
def test_route_is_a_shortest_chain_of_doors(n, seed, data):
    rng = random.Random(seed)
    edges = [(i, rng.randrange(i)) for i in range(1, n) if rng.random() < 0.9]
    edges += [(rng.randrange(n), rng.randrange(n)) for _ in range(rng.randrange(4))]
    names = [f"r{i:02d}" for i in range(n)]
    w = world(names, [(names[a], names[b]) for a, b in edges])
    s = data.draw(st.integers(0, n - 1))
    g = data.draw(st.integers(0, n - 1))
    expected = _bfs_length(edges, n, s, g)
    graph = RoomGraph(w)
    if expected is None:
        with pytest.raises(IdroError):
            graph.route(names[s], names[g])
        return
    rooms = graph.route(names[s], names[g])
    assert rooms[0] == names[s] and rooms[-1] == names[g]
    assert len(rooms) - 1 == expected == graph.distances(names[s])[names[g]]
    for a, b in zip(rooms, rooms[1:], strict=False):
        assert graph.door(a, b) is not None


def _all_shortest(adj: dict[str, tuple[str, ...]], s: str, g: str) -> list[tuple[str, ...]]:
    paths = [(s,)]
    while paths and not any(p[-1] == g for p in paths):
        paths = [p + (n,) for p in paths for n in adj[p[-1]] if n not in p]
    return [p for p in paths if p[-1] == g]


@settings(max_examples=100, deadline=None)
@given(st.integers(2, 9), st.integers(0, 10_000))
def test_ties_break_to_the_route_first_by_room_names(n, seed):
    rng = random.Random(seed)
    names = [f"r{rng.randrange(100):02d}{i}" for i in range(n)]  # names not in index order
    edges = [(names[i], names[rng.randrange(i)]) for i in range(1, n)]
    edges += [tuple(rng.sample(names, 2)) for _ in range(rng.randrange(5))]
    graph = RoomGraph(world(names, edges))
    adj = {r: graph.neighbours(r) for r in names}
    for g in names:
        assert graph.route(names[0], g) == min(_all_shortest(adj, names[0], g))


def test_a_far_field_search_of_a_room_is_a_leg_but_a_world_model_lookup_is_not():
    from engine.reuse.routes import plan_legs
    from engine.rtdl.model import AtomicAction as A
    from engine.rtdl.model import SubTask as S

    world = WorldFacts(("bedroom", "kitchen", "living_room"), (),
                       (DoorFact("kitchen_door", ("kitchen", "living_room"), False),), {}, "living_room")
    look = S(1, "Find_object", "kitchen", "coke", (A(1, "FindLocationFromKB", "coke"),
                                                  A(2, "FindLocationFromVision", "far-field")))
    lookup = S(2, "Find_object", "kitchen", "coke", (A(1, "FindLocationFromKB", "coke"),))
    near = S(3, "Find_object", "kitchen", "coke", (A(1, "FindLocationFromVision", "near-field"),))
    legs = plan_legs([look, lookup, near], world, obj="coke", state="can", speaker="son", speaker_room="")
    assert [(leg.subtask, leg.start, leg.goal, leg.doors) for leg in legs] == [
        (1, "living_room", "kitchen", ("kitchen_door",))]


def test_the_far_side_of_an_object_is_a_leg_to_the_objects_room():
    # a Pulling case retained as a push from the far side (rules/needs.clp): its Move_to_location
    # target "far-side:user" gets the leg, so a closed door on the way is opened first
    from engine.reuse.routes import plan_legs
    from engine.robot import ObjectFact
    from engine.rtdl.model import AtomicAction as A
    from engine.rtdl.model import SubTask as S

    world = WorldFacts(("bedroom", "kitchen", "living_room"),
                       (ObjectFact("chair", "chair", "box", "box", "kitchen", 3.0),),
                       (DoorFact("kitchen_door", ("kitchen", "living_room"), False),), {}, "living_room")
    move = S(2, "Move_to_location", "far-side:user", "", (A(1, "InvokePathPlanner", "chair"),))
    legs = plan_legs([move], world, obj="chair", state="box", speaker="son", speaker_room="living_room")
    assert [(leg.start, leg.goal, leg.doors) for leg in legs] == [
        ("living_room", "kitchen", ("kitchen_door",))]
