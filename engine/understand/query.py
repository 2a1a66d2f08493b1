"""A new problem for retrieval: what the command asks, in its context."""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Context:
    """Where and when the command is given (the session's or the CLI's)."""

    user: str = "father"  # a profile id from rules/users.yaml
    location: str = ""  # the user's room
    time: str = ""  # HH:MM, 24 h
    noise: str = "calm"  # calm | normal | noisy

    def __post_init__(self) -> None:
        # a place name is normalised once, where it enters: "living room" and "Living-Room" are
        # living_room, as world files and cases name rooms (a synonym, "lounge", is mapped to the
        # house's own room by the session, which knows the house)
        if self.location:
            object.__setattr__(self, "location", place_name(self.location))


def place_name(value: str) -> str:
    """A room's id as people write it: lower case, spaces and hyphens as "_"."""
    return "_".join(value.replace("-", " ").replace("_", " ").lower().split())


@dataclass(frozen=True)
class Query:
    """Canonical values (lexicon/synonym-resolved); "" means unknown or not said."""

    text: str
    task_category: str
    obj: str = ""  # object kind, e.g. "coke"
    state: str = ""  # object state / container named in the command, e.g. "glass"
    container: str = ""
    target: str = ""  # where the task happens (a room or place), e.g. "kitchen"
    destination: str = ""  # where to bring/put/guide to, when said
    person: str = ""  # a person the command names ("guide the guest")
    pronoun: str = ""  # a pronoun where the person goes ("bring her the book"); engine/cycle.py
    # resolves it to a person named before, else the session asks who
    context: Context = field(default_factory=Context)
    notes: tuple[str, ...] = ()  # how the text was read, e.g. "'brnig' read as 'bring'"
    rooms: tuple[str, ...] = ()  # every room named, in order ("the door between the kitchen and ...")
    # the words the lexicon did not know where the thing goes, when no thing was named ("dispose
    # of that fizzy drink can": "fizzy drink"): learned as its name once the user says which
    unnamed: str = ""
    # a task done to a person ("push my brother off the chair", "throw the can at my son"): the
    # person, and the cycle refuses before the robot moves (rules/lexicon.yaml never_at_people)
    at_person: str = ""
    # what the words name that the reading does not use, as (role, value): ("room", "kitchen")
    # of "the kitchen floor is dirty, could you vacuum it?" read as the speaker's room. The
    # session confirms such a reading before the robot moves (a wrong action is worse than a
    # question), and offers these instead on a no
    also_named: tuple[tuple[str, str], ...] = ()

    def features(self) -> dict[str, str]:
        """The query's values for the feature model (cases/features.yaml)."""
        c = self.context
        return {
            "Location": c.location,
            "Identity": c.user,
            "Time": c.time,
            "TaskCategory": self.task_category,
            "Target": self.target,
            "Object": self.obj,
            "State": self.state,
            "Noise": c.noise,
        }
