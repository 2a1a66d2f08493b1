"""The world model's objects by kind, for the reuse phase's look-ups (role binding, routes,
the facts the cognitive models get): one pass over a house of 1,000 objects instead of one
per look-up. Kept for the last WorldFacts seen, by identity (as routes.room_graph is): a
WorldFacts holds a dict, so it is unhashable, and it is never changed once made.
"""
from __future__ import annotations

from collections.abc import Iterable

from engine.robot import ObjectFact, WorldFacts


class Things:
    def __init__(self, world: WorldFacts) -> None:
        self.world = world
        self._at: dict[str, list[int]] = {}  # kind -> positions in world.objects
        self._held: list[int] = []
        for i, o in enumerate(world.objects):
            self._at.setdefault(o.kind, []).append(i)
            if o.held:
                self._held.append(i)

    def of(self, kinds: Iterable[str], *, held: bool = False) -> list[ObjectFact]:
        """The objects of `kinds` (and, with `held`, every held object), in the world's order."""
        at: set[int] = set(self._held) if held else set()
        for kind in kinds:
            at.update(self._at.get(kind, ()))
        objects = self.world.objects
        return [objects[i] for i in sorted(at)]


_last: Things | None = None


def things(world: WorldFacts) -> Things:
    """The cached Things of `world` (rebuilt when a different WorldFacts object comes)."""
    global _last
    index = _last
    if index is None or index.world is not world:
        index = _last = Things(world)
    return index
