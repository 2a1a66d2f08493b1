"""Teaching by text demonstration: plain-words steps -> sub-tasks and atomic actions -> a case.

The phrase lists, the actions each sub-task starts with, the recovery routes and the
threshold below which the robot asks to be taught are data: rules/teach.yaml.
"""
from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import yaml
from rapidfuzz import fuzz, process

from engine import events as ev
from engine.errors import IdroError
from engine.paths import rules_dir
from engine.retain.ids import taught_id, unique_id
from engine.retain.novelty import query_context
from engine.rtdl.model import AtomicAction, Case, Provenance, Recovery, SubTask
from engine.rtdl.taxonomy import Taxonomy
from engine.seams import CaseStore, TeachingSession
from engine.target import SPEAKER, Target
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query
from engine.understand.reading import TEACH_PREFIX  # noqa: F401  (re-exported: the app asks here)
from engine.yamlfile import safe_load_file

MAX_STEP_CHARS = 200  # a step is a short phrase; longer text is cut before matching


@dataclass(frozen=True)
class MappedStep:
    """One taught step read as a sub-task; `lead` holds sub-tasks inserted before it."""

    text: str
    subtask: str
    target: str = ""
    obj: str = ""
    actions: tuple[tuple[str, str], ...] = ()
    score: float = 0.0
    alternatives: tuple[tuple[str, float], ...] = ()  # (sub-task, score), best first
    lead: tuple[MappedStep, ...] = ()


@dataclass(frozen=True)
class Unmapped:
    """A step that maps to no sub-task; `suggestions` are the closest known phrases."""

    text: str
    suggestions: tuple[str, ...] = ()


@dataclass(frozen=True)
class SubtaskRule:
    name: str
    phrases: tuple[str, ...]
    noun: str  # obj | target | target_or_current | none
    target: str  # obj | room_of_obj | user | origin_or_tail | tail_or_wastebasket | "" (the noun's)
    actions: tuple[tuple[str, str], ...]
    lead: Mapping[str, str] | None


@dataclass(frozen=True)
class TeachRules:
    threshold: float
    min_score: float
    suggestions: int
    skip: tuple[str, ...]
    determiners: frozenset[str]
    pronouns: tuple[str, ...]
    particles: frozenset[str]
    liquids: frozenset[str]
    nouns: Mapping[str, str]  # phrase -> canonical kind or place
    subtasks: Mapping[str, SubtaskRule]
    recovery: Mapping[str, tuple[str, int]]  # action -> (back_to action, retries)
    categories: Mapping[str, str]

    @classmethod
    def load(cls, path: Path | None = None, taxonomy: Taxonomy | None = None) -> TeachRules:
        path = path or rules_dir() / "teach.yaml"
        try:
            data = safe_load_file(path, kind="teach")  # parsed once per content, a copy each call
        except (OSError, yaml.YAMLError) as exc:
            raise IdroError(f"cannot read the teaching rules ({exc}); fix the file",
                            where=str(path)) from None
        try:
            return _parse_rules(data, taxonomy)
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise IdroError(f"malformed teaching rules ({exc}); compare with the shipped "
                            "rules/teach.yaml", where=str(path)) from None


def _words(values: Any, what: str) -> tuple[str, ...]:
    """A list of phrases; YAML reads unquoted on/off/yes/no as booleans, so say to quote them."""
    out = []
    for v in values or ():
        if not isinstance(v, str):
            raise ValueError(f"{what}: {v!r} is not text; quote it")
        out.append(v.lower())
    return tuple(out)


def _parse_rules(data: Mapping[str, Any], taxonomy: Taxonomy | None) -> TeachRules:
    known_actions = set(taxonomy.actions) if taxonomy is not None else None
    subtasks: dict[str, SubtaskRule] = {}
    for name, spec in data["subtasks"].items():
        if taxonomy is not None and name not in taxonomy.subtasks:
            raise ValueError(f"sub-task {name!r} is not in rules/taxonomy.yaml")
        actions = spec.get("actions")
        if actions is None:
            actions = [[a, ""] for a in taxonomy.subtasks[name].usual] if taxonomy is not None else []
        pairs = tuple((str(a), str(v)) for a, v in actions)
        for action, _ in pairs:
            if known_actions is not None and action not in known_actions:
                raise ValueError(f"{name}: action {action!r} is not in rules/taxonomy.yaml")
        subtasks[name] = SubtaskRule(name, _words(spec["phrases"], name), spec.get("noun", "obj"),
                                     spec.get("target", ""), pairs, spec.get("lead"))
    nouns: dict[str, str] = {}
    for section in ("objects", "places"):
        for canon, phrases in (data.get(section) or {}).items():
            for phrase in [canon.replace("_", " "), *_words(phrases, canon)]:
                nouns[phrase.lower()] = canon
    recovery = {a: (r["back_to"], int(r.get("retries", 1))) for a, r in data["recovery"].items()}
    return TeachRules(
        threshold=float(data["threshold"]), min_score=float(data["min_score"]),
        suggestions=int(data.get("suggestions", 3)), skip=_words(data.get("skip"), "skip"),
        determiners=frozenset(_words(data["determiners"], "determiners")),
        pronouns=_words(data["pronouns"], "pronouns"),
        particles=frozenset(_words(data["particles"], "particles")),
        liquids=frozenset(_words(data.get("liquids"), "liquids")),
        nouns=nouns, subtasks=subtasks, recovery=recovery, categories=dict(data["categories"]),
    )


TEACH_THRESHOLD: float = TeachRules.load().threshold


# ---- mapping steps --------------------------------------------------------------------------


# Sub-tasks after which the robot no longer holds what it held.
RELEASES = ("Place_object", "Handover_object", "Throw_object")


@dataclass
class _State:
    """What the steps so far imply: where the robot is, what it holds, what was named, and
    where each object was found and taken from (what "put it back" means)."""

    here: str = ""
    held: str = ""
    last_obj: str = ""
    known: list[str] = field(default_factory=list)
    found: dict[str, str] = field(default_factory=dict)  # object -> where Find_object looked
    origin: dict[str, str] = field(default_factory=dict)  # object -> where it was grasped

    @classmethod
    def replay(cls, previous: Sequence[MappedStep]) -> _State:
        state = cls()
        for step in previous:
            for part in (*step.lead, step):
                state.apply(part)
        return state

    def apply(self, step: MappedStep) -> None:
        if step.subtask == "Move_to_location":
            self.here = step.target
        if step.obj:
            self.last_obj = step.obj
            if step.obj not in self.known:
                self.known.append(step.obj)
        if step.subtask == "Find_object" and step.obj and step.target not in ("", step.obj):
            self.found[step.obj] = step.target
        if step.subtask == "Grasp_object":
            self.held = step.obj
            if step.obj in self.found:
                self.origin.setdefault(step.obj, self.found[step.obj])
        elif step.subtask in RELEASES:
            self.held = ""


class StepMapper:
    """Maps one plain-words step to a sub-task by fuzzy matching its verb phrase.

    `locations` (object kind -> room, e.g. from the robot's WorldFacts) gives Find_object the
    room as its STARGET, as the shipped cases have it; without it the object's kind is used.
    """

    def __init__(self, taxonomy: Taxonomy | None = None, lexicon: Lexicon | None = None, *,
                 locations: Mapping[str, str] | None = None, rules: TeachRules | None = None) -> None:
        self.rules = rules or TeachRules.load(taxonomy=taxonomy)
        self.locations = dict(locations or {})
        self._nouns = {**_lexicon_nouns(lexicon), **self.rules.nouns}
        self._phrases: list[str] = []
        self._owner: list[str] = []
        for rule in self.rules.subtasks.values():
            for phrase in rule.phrases:
                self._phrases.append(phrase)
                self._owner.append(rule.name)
        self._stop = {w for w in self.rules.determiners} | self.rules.particles
        skip = sorted(self.rules.skip, key=len, reverse=True)
        self._skip = re.compile(r"\b(?:" + "|".join(map(re.escape, skip)) + r")\b") if skip else None

    def map_step(self, text: str, previous: Sequence[MappedStep] = ()) -> MappedStep | Unmapped:
        tokens = self._tokens(text)
        if not tokens:
            return Unmapped(text, self._suggest(""))
        best: tuple[float, int, str, str, list[str], list[str], list[str]] | None = None
        scores: dict[str, float] = {}
        for j in range(1, min(len(tokens), 4) + 1):
            head = tokens[:j]
            if any(t in self.rules.determiners or t in self.rules.pronouns for t in head[1:]):
                break
            noun, particles, tail = self._split(tokens[j:])
            signature = " ".join(head + particles)
            match = process.extractOne(signature, self._phrases, scorer=fuzz.ratio)
            if match is None:
                continue
            phrase, score, index = match
            owner = self._owner[index]
            for i, p in enumerate(self._phrases):  # each sub-task's best score, for alternatives
                s = fuzz.ratio(signature, p)
                if s > scores.get(self._owner[i], -1.0):
                    scores[self._owner[i]] = s
            if best is None or score > best[0] or (score == best[0] and j > best[1]):
                best = (score, j, owner, phrase, noun, particles, tail)
        if best is None or best[0] < self.rules.min_score:
            return Unmapped(text, self._suggest(" ".join(tokens[:2])))
        score, _, owner, _, noun, _, tail = best
        alternatives = tuple(sorted(((n, round(s, 1)) for n, s in scores.items() if n != owner),
                                    key=lambda a: (-a[1], a[0]))[:3])
        return self._build(text.strip(), self.rules.subtasks[owner], noun, tail, round(score, 1),
                           alternatives, _State.replay(previous), back="back" in tokens)

    # ---- pieces ------------------------------------------------------------------------
    def _tokens(self, text: str) -> list[str]:
        low = text[:MAX_STEP_CHARS].lower()
        low = re.sub(r"[^\w\s'-]|_", " ", low)
        if self._skip is not None:
            low = self._skip.sub(" ", low)
        return [t.strip("'-") for t in low.split() if t.strip("'-")][:24]

    def _split(self, rest: list[str]) -> tuple[list[str], list[str], list[str]]:
        """rest -> (noun words, particles, tail noun words): "the can back" -> can | back."""
        noun: list[str] = []
        i = 0
        while i < len(rest) and rest[i] in self.rules.determiners:
            i += 1
        while i < len(rest) and rest[i] not in self.rules.particles:
            noun.append(rest[i])
            i += 1
        particles = [t for t in rest[i:] if t in self.rules.particles]
        tail = [t for t in rest[i:] if t not in self._stop]
        if rest[i:] and rest[-1] == "me" and not tail:
            tail = ["me"]
        return noun, particles, tail

    def _build(self, text: str, rule: SubtaskRule, noun: list[str], tail: list[str], score: float,
               alternatives: tuple[tuple[str, float], ...], state: _State,
               back: bool = False) -> MappedStep:
        phrase = " ".join(noun)
        obj = target = ""
        if rule.noun == "obj":
            obj = self._object(phrase, state)
        elif rule.noun == "target":
            target = self._place(phrase or " ".join(tail), state)
        elif rule.noun == "target_or_current":
            canon = self._place(phrase, state) if phrase else ""
            target = state.here if (not canon or canon in self.rules.liquids) else canon
            obj = state.held
        tail_place = self._place(" ".join(tail), state) if tail else ""
        if rule.target == "obj":
            target = obj
        elif rule.target == "room_of_obj":  # as the shipped cases: Find_object's STARGET is the room
            target = self.locations.get(obj, obj)
        elif rule.target == "user":  # rules/teach.yaml's word for the speaker
            target = SPEAKER
        elif rule.target == "origin_or_tail":
            # "put the can back": where it was taken from -- the room it was found in, where
            # the robot puts a held object on the top it came from. Unknown, the object's own
            # kind names it: the robot resolves that to where it last saw the object.
            origin = (state.origin.get(obj) or self.locations.get(obj, "")) if back else ""
            target = tail_place or origin or obj
        elif rule.target == "tail_or_wastebasket":
            target = tail_place or "wastebasket"
        lead: tuple[MappedStep, ...] = ()
        if rule.lead:
            lead_target = {"self": target, "obj": obj}.get(rule.lead["target"], rule.lead["target"])
            if lead_target and lead_target != state.here:
                move = self.rules.subtasks[rule.lead["subtask"]]
                lead = (MappedStep(text, move.name, target=lead_target, actions=move.actions,
                                   score=score),)
        return MappedStep(text, rule.name, target=target, obj=obj, actions=rule.actions,
                          score=score, alternatives=alternatives, lead=lead)

    def _object(self, phrase: str, state: _State) -> str:
        if not phrase or phrase in self.rules.pronouns:
            return state.held or state.last_obj
        words = set(phrase.split())
        for known in (state.held, state.last_obj, *state.known):
            if known and words <= set(known.split("_")):  # "the can" -> watering_can
                return known
        return self._canonical(phrase)

    def _place(self, phrase: str, state: _State) -> str:
        if not phrase:
            return ""
        if phrase in self.rules.pronouns:
            return state.here or state.last_obj
        words = phrase.split()
        if words[-1] == "door":
            room = self._canonical(" ".join(words[:-1])) if len(words) > 1 else ""
            return str(Target.door(room))  # "door" when no room is named: some door
        return self._canonical(phrase)

    def _canonical(self, phrase: str) -> str:
        if phrase in self._nouns:
            return self._nouns[phrase]
        if phrase.endswith("s") and phrase[:-1] in self._nouns:
            return self._nouns[phrase[:-1]]
        return "_".join(phrase.split())

    def _suggest(self, signature: str) -> tuple[str, ...]:
        found = process.extract(signature, self._phrases, scorer=fuzz.ratio,
                                limit=len(self._phrases))
        out: list[str] = []
        for phrase, _, _ in found:
            if phrase not in out:
                out.append(phrase)
            if len(out) == self.rules.suggestions:
                break
        return tuple(out)


def _lexicon_nouns(lexicon: Lexicon) -> dict[str, str]:
    """phrase -> canonical value from the command lexicon (objects, places, rooms, persons)."""
    sections = ("objects", "places", "rooms", "persons")
    if lexicon is None:
        from engine.understand.lexicon import Lexicon

        lexicon = Lexicon.load()
    return {p.replace("_", " "): c for p, c in lexicon.phrase_table(sections).items()}


# ---- building the taught case ---------------------------------------------------------------


def build_case(task_text: str, query: Query, steps: Sequence[MappedStep], case_id: str,
               rules: TeachRules | None = None) -> Case:
    """The taught case: sub-tasks 1..n with their actions and recovery routes, context from the query."""
    rules = rules or TeachRules.load()
    parts = [part for step in steps for part in (*step.lead, step)]
    if not parts:
        raise IdroError("a taught task needs at least one step; type its steps in plain words",
                        where=task_text[:60])
    subtasks = []
    for sid, part in enumerate(parts, start=1):
        index = {name: aid for aid, (name, _) in reversed(list(enumerate(part.actions, start=1)))}
        actions = []
        for aid, (name, value) in enumerate(part.actions, start=1):
            route = None
            if name in rules.recovery:
                back_to, retries = rules.recovery[name]
                if index.get(back_to, aid + 1) < aid:
                    route = Recovery(f"{sid}.{index[back_to]}", retries)
            actions.append(AtomicAction(aid, name, value, route))
        subtasks.append(SubTask(sid, part.subtask, part.target, part.obj, tuple(actions)))
    handled = next((p.obj for p in parts if p.subtask == "Grasp_object" and p.obj), "") or next(
        (p.obj for p in parts if p.obj), "")
    explicit_move = next((s.target for s in steps if s.subtask == "Move_to_location" and s.target), "")
    target = query.target or explicit_move or next((p.target for p in parts if p.target), "")
    return Case(
        id=case_id,
        task_category=query.task_category or category_for(task_text, rules),
        obj=query.obj or handled,
        object_state=query.state,
        container=query.container,
        context=query_context(query, target),
        subtasks=tuple(subtasks),
        provenance=Provenance(source="taught",
                              created=datetime.now(UTC).isoformat(timespec="seconds")),
        description=" ".join(task_text.split()),
    )


def category_for(task_text: str, rules: TeachRules | None = None) -> str:
    """The category a taught task names: rules/teach.yaml's, else a gerund ("feed" -> Feeding)."""
    rules = rules or TeachRules.load()
    words = [w for w in re.sub(r"[^a-z\s]", " ", task_text.lower()).split()
             if w not in ("to", "how", "please", "the", "a")]
    if not words:
        return "Taught"
    verb = words[0]
    if verb in rules.categories:
        return rules.categories[verb]
    if verb.endswith("ie"):
        stem = verb[:-2] + "y"
    elif verb.endswith("e") and not verb.endswith("ee") and len(verb) > 2:
        stem = verb[:-1]
    elif (len(verb) <= 4 and len(verb) >= 3 and verb[-1] not in "aeiouwxy"
          and verb[-2] in "aeiou" and verb[-3] not in "aeiou"):
        stem = verb + verb[-1]
    else:
        stem = verb
    return (stem + "ing").capitalize()


def render_tree(case: Case) -> list[str]:
    """The case as indented lines, for showing a taught case before the user confirms it."""
    head = f"{case.id}: {case.task_category}"
    if case.obj:
        head += f" ({case.obj})"
    if case.description:
        head += f' - "{case.description}"'
    lines = [head]
    for st in case.subtasks:
        where = "  ".join(x for x in (f"obj={st.obj}" if st.obj else "",
                                       f"target={st.target}" if st.target else "") if x)
        lines.append(f"  {st.id}. {st.name}" + (f"  {where}" if where else ""))
        for a in st.actions:
            line = f"     {st.id}.{a.id} {a.name}" + (f" = {a.value}" if a.value else "")
            if a.on_failure is not None:
                line += f"  (on failure: back to {a.on_failure.target}, {a.on_failure.retries}x)"
            lines.append(line)
    return lines


# ---- the teach dialogue: ask for the steps, map them, confirm, run, store ------------------

# How close (rapidfuzz token-sort ratio, 0-100) a command must be to a taught task's text.
TAUGHT_MATCH = 88
# How many times a step that maps to nothing is asked again before teaching gives up.
STEP_RETRIES = 2


def taught_case_for(text: str, cases: Mapping[str, Case]) -> Case | None:
    """A taught case whose task text matches the command (the lexicon has no verb for a
    taught task, so "water the plants" finds "water the plant" by fuzzy matching)."""
    norm = " ".join(text.lower().split()).rstrip(".!?")
    best: tuple[float, str] | None = None
    for case in cases.values():
        if case.provenance.source != "taught" or not case.description:
            continue
        score = fuzz.token_sort_ratio(norm, " ".join(case.description.lower().split()))
        if score >= TAUGHT_MATCH and (best is None or score > best[0]):
            best = (score, case.id)
    return cases[best[1]] if best else None


def query_from_case(text: str, case: Case, context: Context) -> Query:
    return Query(text, case.task_category, case.obj, case.object_state,
                 case.container, case.feature("Target") or "", context=context)


def teach_dialogue(task: str, query: Query, session: TeachingSession,
                   run_case: Callable[[Case, Query], ev.Done]) -> ev.Done:
    """Ask for a text demonstration of `task`, map its steps, confirm, run it, store it.

    `session` gives emit, interaction, taxonomy, lexicon, casebase, user and yes(text);
    `run_case(case, query)` runs the taught case and returns its Done event."""
    from engine.rtdl.validate import validate_case

    prompt = (f"I don't know how to {task!r}. Please teach me: type its steps in plain words, "
              "one per line (e.g. 'find the watering can', 'grasp it', 'go to the plant'), "
              "then 'done'; Escape cancels.")
    session.emit(ev.Question("teach", prompt, "interaction", "ask-for-demonstration"))
    steps = session.conversation.demonstrate(prompt)
    if steps is None:
        return ev.Done("aborted", f"the demonstration of {task!r} was cancelled before 'done'; "
                                  "nothing was learned")
    if not steps:
        return ev.Done("aborted", f"the robot asked to be taught {task!r} and got no steps")
    mapper = StepMapper(session.taxonomy, session.lexicon, locations=_locations(session))
    mapped: list[Any] = []
    for raw in steps:
        step = mapper.map_step(raw, mapped)
        tries = 0
        while isinstance(step, Unmapped):
            tries += 1
            if tries > STEP_RETRIES:
                return ev.Done("aborted", f"could not map the step {step.text!r} to any sub-task")
            hint = ", ".join(f"'{s}'" for s in step.suggestions)
            q = ev.Question(f"teach-step-{len(mapped) + 1}",
                            f"I could not map {step.text!r} to an action I know. "
                            f"Did you mean {hint}? Type the step again.", "interaction",
                            "ask-again-for-unmapped-step", tuple(step.suggestions))
            again = session.conversation.ask(q)
            if again is None:
                return ev.Done("aborted", f"the step {step.text!r} maps to nothing and no new step came")
            step = mapper.map_step(again, mapped)
        mapped.append(step)
    case = build_case(task, query, mapped, taught_id(task, session.lexicon.data))
    household = tuple(session.users.ids()) if hasattr(session, "users") else ()
    case = replace(case, id=unique_id(case, case.id, lambda cid: session.casebase.new_id(cid) != cid,
                                      session.casebase.cases.get, session.context.user, household))
    tree = "\n".join(render_tree(case))
    confirm = ev.Question("teach-confirm", f"I understood:\n{tree}\nShall I do it this way?",
                          "interaction", "confirm-taught-case", ("yes", "no"))
    answer = session.conversation.ask(confirm)
    if answer is None:
        return ev.Done("aborted", "the robot asked to confirm the taught steps and got no answer")
    if session.yes(answer) is False:
        return ev.Done("aborted", "the user did not confirm the taught steps")
    problems = validate_case(case, session.casebase.cases, session.taxonomy)
    if problems:
        return ev.Done("failed", "the taught case is invalid: " + "; ".join(map(str, problems)))
    done = run_case(case, query)
    if done.outcome != "success":
        return ev.Done(done.outcome, f"{done.reason} (the taught case was not stored)")
    learning = getattr(session, "learning", None)
    if learning is not None and not learning.retain:  # the no-retain ablation: nothing is kept
        session.emit(ev.Taught(case.id, tuple(steps)))
        session.emit(ev.Retained(case.id, True, 1.0, "taught, not stored: retaining is off", None))
        return done
    case_id, novel, reason, path = store_taught(session.casebase, case)
    session.emit(ev.Taught(case_id, tuple(steps)))
    session.emit(ev.Retained(case_id, novel, 1.0 if novel else 0.0, reason, path))
    return done


def store_taught(casebase: CaseStore, case: Case) -> tuple[str, bool, str, str | None]:
    """Store a taught case on the retained cases' race-free path: its id is decided under the
    case base's lock (another process's taught case of the same name makes this one the next
    free id), and the very same case taught meanwhile elsewhere is not stored twice.
    Returns (case id, novel, reason, path); a write the disk refuses is said in the reason
    (path None) and kept in `casebase.write_error`, which the front ends report."""
    from engine.casebase.store import StoredMeanwhile
    from engine.errors import StorageError

    try:
        path = casebase.add(case, retained=True)
    except StoredMeanwhile as same:
        return (same.case_id, False,
                f"taught by demonstration: the same case as {same.case_id}, which another run "
                "stored meanwhile", str(same.path))
    except StorageError as exc:
        return case.id, True, f"not stored: {exc}", None
    return path.stem, True, "taught by demonstration", str(path)


def _locations(session: TeachingSession) -> dict[str, str]:
    """Object kind -> the room the world model has it in (Find_object's STARGET, and where
    "put it back" puts it); empty when the session has no robot to ask."""
    robot = getattr(session, "robot", None)
    if robot is None:
        return {}
    world = getattr(session, "world_now", robot.world_facts)  # the world model's view
    out: dict[str, str] = {}
    for o in world().objects:
        if o.room and not o.held:
            out.setdefault(o.kind, o.room)
    return out


def reads_like_a_command(text: str, previous: Sequence[str], mapper: StepMapper,
                         lexicon: Lexicon, context: Context) -> bool:
    """A demonstration step that reads as a new command rather than a step ("Bring me a
    coke" while teaching to water the plant): the command reader finds a task in it, and as
    a step it maps to nothing, or gives away an object the demonstration does not hold."""
    from engine.understand.command import understand

    try:
        query = understand(text, context, lexicon)
    except IdroError:
        return False
    if not query.task_category:
        return False
    mapped: list[MappedStep] = []
    for raw in previous:
        step = mapper.map_step(raw, mapped)
        if isinstance(step, MappedStep):
            mapped.append(step)
    step = mapper.map_step(text, mapped)
    if isinstance(step, Unmapped):
        return True
    return step.subtask in RELEASES and step.obj != _State.replay(mapped).held

