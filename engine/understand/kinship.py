"""Who a person word means, said by whom: kinship read on the household graph, and descriptions.

The graph is rules/users.yaml's (sex, spouse, parents); the words are rules/lexicon.yaml's
`kinship` (a word -> a relation and a sex) and `descriptions` ("the young man", "the little
one": a sex, grown-up or not, and which end of the ages). The father's "my mother" is the
grandmother; the daughter's "my brother" is the son; the guest's "the lady of the house" is the
grown-up woman who heads it (has a spouse or a child here).
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

ADULT = 18


class Profile(Protocol):
    id: str
    age: int | None
    relation: str
    sex: str
    spouse: str
    parents: tuple[str, ...]


@dataclass(frozen=True)
class Member:
    id: str
    sex: str = ""
    age: int | None = None
    spouse: str = ""
    parents: tuple[str, ...] = ()
    guest: bool = False


@dataclass(frozen=True)
class Kin:
    """A kinship word's meaning: `rel` of the speaker (spouse, parent, child, sibling,
    grandparent, grandchild, parent_in_law, child_in_law, parents_sibling), of `sex` ("" any)."""
    rel: str
    sex: str = ""


@dataclass(frozen=True)
class Description:
    """ "the young man": sex "" any; grown-up True/False/None (either); pick youngest/oldest/""."""
    sex: str = ""
    grown_up: bool | None = None
    pick: str = ""


RELATIONS = ("spouse", "parent", "child", "sibling", "grandparent", "grandchild", "parent_in_law",
             "child_in_law", "parents_sibling")


class Household:
    """The household graph: who is whose spouse, parent, child, sibling."""

    def __init__(self, members: Iterable[Member]) -> None:
        self.members = {m.id: m for m in members}

    @classmethod
    def of(cls, profiles: Iterable[Profile]) -> Household:
        return cls(Member(p.id, p.sex, p.age, p.spouse, tuple(p.parents), p.relation == "guest")
                   for p in profiles)

    def _spouses(self, who: str) -> set[str]:
        me = self.members.get(who)
        out = {m.id for m in self.members.values() if m.spouse == who}
        if me is not None and me.spouse in self.members:
            out.add(me.spouse)
        return out

    def _parents(self, who: str) -> set[str]:
        me = self.members.get(who)
        return {p for p in (me.parents if me else ()) if p in self.members}

    def _children(self, who: str) -> set[str]:
        return {m.id for m in self.members.values() if who in m.parents}

    def _of(self, rel: str, who: str) -> set[str]:
        if rel == "spouse":
            return self._spouses(who)
        if rel == "parent":
            return self._parents(who)
        if rel == "child":
            return self._children(who)
        if rel == "sibling":
            return {c for p in self._parents(who) for c in self._children(p)} - {who}
        if rel == "grandparent":
            return {g for p in self._parents(who) for g in self._parents(p)}
        if rel == "grandchild":
            return {g for c in self._children(who) for g in self._children(c)}
        if rel == "parent_in_law":
            return {p for s in self._spouses(who) for p in self._parents(s)}
        if rel == "child_in_law":
            return {s for c in self._children(who) for s in self._spouses(c)}
        if rel == "parents_sibling":
            return {s for p in self._parents(who) for s in self._of("sibling", p)}
        return set()

    def relative(self, speaker: str, kin: Kin) -> list[str]:
        """The members who are the speaker's `kin` (sorted; [] when the household has none)."""
        found = self._of(kin.rel, speaker)
        return sorted(m for m in found if not kin.sex or self.members[m].sex in (kin.sex, ""))

    def anyones(self, kin: Kin) -> list[str]:
        """The members who are someone's `kin` here. "The children" of a household are its
        youngest: who has a parent here and no child here (not the father, grandma's son)."""
        found = {m for who in self.members for m in self.relative(who, kin)}
        if kin.rel in ("child", "grandchild"):
            found = {m for m in found if not self._children(m)} or found
        return sorted(found)

    def described(self, speaker: str, d: Description, head: bool = False) -> list[str]:
        """The members (not the speaker, not a guest) a description fits, best first: one when
        the description settles it, several when it does not."""
        cands = [m for m in self.members.values() if m.id != speaker and not m.guest
                 and (not d.sex or m.sex == d.sex)
                 and (d.grown_up is None or (m.age is not None and (m.age >= ADULT) == d.grown_up))]
        if head:  # who heads the house: a couple here, else a parent here
            heads = [m for m in cands if self._spouses(m.id)] or \
                [m for m in cands if self._children(m.id)]
            cands = heads or cands
        if d.pick and len(cands) > 1:
            aged = [m for m in cands if m.age is not None]
            if aged:
                best = (min if d.pick == "youngest" else max)(aged, key=lambda m: m.age or 0)
                return [best.id]
        return sorted(m.id for m in cands)


def kin_table(data: Mapping[str, object]) -> dict[str, Kin]:
    """rules/lexicon.yaml `kinship`: canonical -> {rel, sex, words}; raises ValueError when bad."""
    out = {}
    for canon, spec in data.items():
        if not isinstance(spec, Mapping) or spec.get("rel") not in RELATIONS:
            raise ValueError(f"kinship.{canon}: give rel, one of {', '.join(RELATIONS)}")
        out[str(canon)] = Kin(str(spec["rel"]), str(spec.get("sex") or ""))
    return out


def description_table(data: Mapping[str, object]) -> dict[str, Description]:
    out = {}
    for canon, spec in data.items():
        if not isinstance(spec, Mapping):
            raise ValueError(f"descriptions.{canon}: give sex, grown_up and pick")
        grown = spec.get("grown_up")
        out[str(canon)] = Description(str(spec.get("sex") or ""), None if grown is None else bool(grown),
                                      str(spec.get("pick") or ""))
    return out


def phrases_of(data: Mapping[str, object]) -> Sequence[tuple[str, str]]:
    """(phrase, canonical) for each canonical and each of its `words`."""
    out = []
    for canon, spec in data.items():
        out.append((str(canon).replace("_", " "), str(canon)))
        words = spec.get("words", ()) if isinstance(spec, Mapping) else ()
        out += [(str(w), str(canon)) for w in words or ()]
    return out
