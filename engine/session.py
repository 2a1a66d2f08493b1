"""One engine session: the object both the app and the headless mode drive.

It owns the state (case base, models, context, the world model, the robot) and the event stream;
the cycle itself is engine/cycle.py (propose -> reuse -> execute -> retain), and teaching by
demonstration is engine/retain/teach.py. Every step is an `engine.events` event.
"""
from __future__ import annotations

import threading
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from engine import cycle
from engine import events as ev
from engine.casebase.store import open_user_casebase
from engine.clock import now_hhmm, now_iso
from engine.decisions import Adaptation, Ask, Refuse
from engine.errors import IdroError
from engine.execute.interaction import Conversation, Interaction
from engine.execute.manager import TaskManager
from engine.retain.teach import teach_dialogue
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.reuse.models import CognitiveModels, Replay
from engine.reuse.users import UserStore
from engine.robot import Robot, WorldFacts
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.understand.answers import interpret
from engine.understand.command import normalise, suggestions, task_phrase, taught_verbs
from engine.understand.house import house_lexicon
from engine.understand.kinship import Household
from engine.understand.lexicon import Lexicon, lemma
from engine.understand.query import Context, Query
from engine.understand.reading import Step, read_command
from engine.understand.readings import Reading as Offer
from engine.understand.readings import confirmations, readings
from engine.understand.referents import Clarification, pending, reading, referents, spaced
from engine.world import WorldModel

# A command with a pronoun and an unnamed door needs two answers; an answer that names nobody
# (or no offered door) is asked again once, then the command is refused with a hint.
MAX_CLARIFICATIONS = 3
MAX_UNCLEAR_ANSWERS = 2
MAX_READINGS = 2  # readings offered for a command whose task is unclear, before refusing
WORD_KEY = "word:"  # a learned verb, as a user preference: word:ditch -> Throwing
THING_KEY = "thing:"  # a learned name of a thing: thing:fizzy drink -> coke
# What a phrasing does not mean, as a user preference: declined:water the plant -> "Carrying,
# Searching, teach" (the readings the speaker said no to; "teach": they cancelled teaching it)
DECLINED_KEY = "declined:"
# a phrasing whose reading someone confirmed, although its words also named something else:
# confirmed:i spilled tea over the book throw it away -> throw the book away
CONFIRMED_KEY = "confirmed:"
TEACH_DECLINED = "teach"


@dataclass(frozen=True)
class Learning:
    """What the session learns and adapts; the learning-curve benchmark switches each off."""

    retain: bool = True  # keep novel cases, update the ones reused
    preferences: bool = True  # the user model's learned preferences persist
    adapt: bool = True  # role binding and the cognitive models; off: the nearest case replayed


class Session:
    def __init__(
        self,
        robot: Robot,
        *,
        cases_dir: Path | None = None,
        context: Context | None = None,
        interaction: Interaction,
        snapshots_dir: Path | None = None,
        world: str | Mapping[str, object] = "default",
        faults: Sequence[Mapping[str, object]] = (),
        learning: Learning | None = None,
        repairs: bool = True,
    ) -> None:
        self.robot = robot
        self.learning = learning or Learning()
        self.interaction = interaction
        # the one road of every question and answer, recording who answered
        self.conversation = Conversation(interaction, self.emit, lambda: self.context.user)
        self.casebase = open_user_casebase(cases_dir)
        directory = Path(self.casebase.directory)
        self.feature_model = FeatureModel.load(directory)  # its own features.yaml, else the shipped
        self.lexicon = Lexicon.load()
        # the lemmatiser's tables take a second or two to load: load them now, off this thread,
        # not when the first command says "vacuumed"
        threading.Thread(target=lemma, args=("warming",), name="idro-lemma-warm", daemon=True).start()
        self.taxonomy = Taxonomy.load()
        self.retriever = Retriever(self.feature_model, self.lexicon).attach(self.casebase)
        self.users = UserStore(learned_path=directory / "preferences.yaml")
        self.household = Household.of(self.users.get(u) for u in self.users.ids())  # kinship
        self._learn_verbs()  # tasks taught earlier, and the household's own verbs, are known
        # a task's verb names its cases (bring-coke-can-to-son): the lexicon's first verb
        self.verbs = {name: spec.verbs[0].replace(" ", "-") for name, spec in self.lexicon.tasks.items()
                      if spec.verbs}
        # repairs: when recovery runs out, the task model repairs the plan (rules/repair.clp);
        # off, the run asks "try again?" and stops, as the case's routes alone allow
        self.models: Any = (CognitiveModels(users=self.users, similar=self.feature_model.object_similarity,
                                            repairs=repairs)
                            if self.learning.adapt else Replay())
        self.context = context or Context()
        self.users.get(self.context.user)  # an unknown user is bad input: say so now
        self.snapshots_dir = snapshots_dir
        self.camera = "overview"  # the snapshots' camera unless one is asked for: overview | robot
        self._subscribers: list[Callable[[ev.Event], None]] = []
        self.last_events: list[ev.Event] = []
        self.world = WorldModel()  # what the robot believes about the house (engine/world.py)
        self.last_object = ""  # the object the last command named: what "it" means next
        self.named: list[str] = []  # household members named in commands, most recent first: "her"
        self._snap_count = 0
        self._lock = threading.Lock()
        self._manager: TaskManager | None = None
        self._stop = threading.Event()  # set by cancel(); cleared when a command starts
        self.robot.load_world(world, faults)

    # ---- the event stream --------------------------------------------------------------
    def subscribe(self, callback: Callable[[ev.Event], None]) -> None:
        self._subscribers.append(callback)

    def emit(self, event: ev.Event) -> None:
        self.last_events.append(event)
        for cb in list(self._subscribers):
            cb(event)

    # ---- context and world -------------------------------------------------------------
    def set_context(self, **changes: str) -> None:
        """Change who speaks, where and when. A new location moves the speaker there (the
        context is where they are), and the session says so."""
        if "user" in changes:
            self.users.get(changes["user"])
        self.context = replace(self.context, **changes)
        room = changes.get("location")
        if room and self.context.user and self.robot.world_facts().people.get(self.context.user) != room:
            if self.robot.place_person(self.context.user, room):
                self._moved(self.context.user, room)

    def world_now(self) -> WorldFacts:
        """The house as a plan may act on it: the body's report, through the world model
        (what was handed to someone or thrown away is left out)."""
        return self.world.observe_facts(self.robot.world_facts())

    def _follow_speaker(self) -> None:
        """The context's location follows the speaker when the robot moved them (guided them
        to another room), so the next command neither puts them back nor asks from the old room."""
        room = self.world_now().people.get(self.context.user, "")
        if room and self.context.location and room != self.context.location:
            self.context = replace(self.context, location=room)
            self._moved(self.context.user, room)

    def _moved(self, user: str, room: str) -> None:
        self.emit(ev.ContextChanged(user, room, f"the {user} is in the {spaced(room)} now"))

    def reset_world(self, world: str | Mapping[str, object] | None = None,
                    faults: Sequence[Mapping[str, object]] = ()) -> None:
        self.robot.load_world(world or "default", faults)
        self.world.reset()

    def cancel(self) -> None:
        self._stop.set()  # also honoured when the manager has not started yet
        if self._manager is not None:
            self._manager.cancelled.set()
        self.robot.cancel()

    def snapshot(self, label: str = "on demand", camera: str | None = None) -> ev.Snapshot:
        """Render `camera` (overview | robot; None: `self.camera`, which the run's snapshots after
        each sub-task use too), emit it, and write a PNG into `snapshots_dir` when set."""
        camera = camera or self.camera
        self._snap_count += 1
        path = None
        if self.snapshots_dir is not None:
            self.snapshots_dir.mkdir(parents=True, exist_ok=True)
            slug = "".join(c if c.isalnum() else "-" for c in label.lower()).strip("-")
            path = str(self.snapshots_dir / f"{self._snap_count:02d}-{slug}.png")
        frame = self.robot.snapshot(path, camera)
        event = ev.Snapshot(label, path, frame, camera)
        self.emit(event)
        return event

    # ---- a command ---------------------------------------------------------------------
    def command(self, text: str) -> ev.Done:
        """Run one command to its end (blocking); returns the Done event."""
        with self._lock:
            self.last_events = []
            self._stop.clear()
            self.emit(ev.Said(text, self.context.user))
            said = read_command(text, house_lexicon(self.lexicon, self.world_now()))
            if said.several:
                self.emit(ev.Reply(f"I will do that in {len(said.parts)} steps: "
                                   + "; then ".join(repr(p) for p in said.parts) + "."))
            # "bring me a coke and a cup": one command per object, in the order said, the
            # robot saying so first ("Two things: I will bring the coke first, then the cup.")
            steps, doors = said.steps, said.doors
            parts = [s.text for s in steps]
            done = ev.Done("failed", "nothing to do")
            for i, step in enumerate(steps):
                if self._stop.is_set():
                    break
                if step.note:
                    self.emit(ev.Reply(step.note))
                try:
                    done = self._command(step, said.teach)
                except IdroError as exc:
                    done = ev.Done("failed", str(exc))
                if done.outcome != "success" and i + 1 < len(parts):
                    left = "; ".join(repr(p) for p in parts[i + 1:])
                    done = ev.Done(done.outcome, f"{done.reason} (not done: {left})")
                    break
            if doors and done.outcome == "success":
                self._say_undone_doors(doors)
            self._follow_speaker()
            self.emit(done)
            return done

    def _say_undone_doors(self, doors: Sequence[tuple[str, str]]) -> None:
        """Several doors closed (or opened) in turn: one the robot had to go back through for a
        later one is as it was again. Say so rather than let "done" suggest otherwise."""
        now = {d.id: d.open for d in self.robot.world_facts().doors}
        undone = [d for d, state in doors if d in now and state and now[d] == (state == "open")]
        if undone:
            names = " and the ".join(d.replace("_", " ") for d in undone)
            self.emit(ev.Reply(f"The {names} door is {'open' if now[undone[0]] else 'closed'} "
                               "again: I had to go back through it for the next door (I can only "
                               "push a door, from the side it swings to)."))

    def _command(self, step: Step, teach: str | None = None) -> ev.Done:
        text = step.text
        world = self.world_now()
        context = self._resolved_context(world)
        world = self._place_speaker(context, world)
        stripped = text.strip()
        if teach is not None:
            if not teach:
                return ev.Done("failed", "say what to teach, e.g. 'teach: water the plant'")
            return self._teach(teach, Query(teach, "", context=context), asked=True)
        denied = step.negation
        if denied is not None:  # "do not vacuum the kitchen": as asked, nothing is done
            self.emit(ev.Reply(denied.reply()))
            return ev.Done("success", f"not done, as asked: {denied.note()}")
        proposal = self._propose(text, context, world)
        if isinstance(proposal, ev.Done):
            return proposal
        query = proposal.query
        if query is not None and query.obj:
            self.last_object = query.obj
        if query is not None and query.person in self.users.ids() and query.person != context.user:
            self.named = [query.person, *(p for p in self.named if p != query.person)]
        if query is None and proposal.partial is not None:
            asked = self._ask_reading(stripped, proposal, context, world)
            if asked is not None:
                return asked
        if query is None:
            if task_phrase(stripped, self.lexicon):  # "water the plant": a task it does not know
                self.emit(ev.Reply(f"I don't know this task yet: {proposal.problem}"))
                return self._teach(stripped, Query(stripped, "", context=context))
            hint = suggestions(stripped, self.casebase.cases)
            self.emit(ev.Reply(f"I did not understand {stripped[:60]!r}."
                               + (f" Did you mean: {hint}?" if hint else "")))
            return ev.Done("failed", f"not understood: {proposal.problem}")
        if query.also_named:
            checked = self._confirm(stripped, query, context, world)
            if checked is not None:
                return checked
        self.emit(ev.Understood(query.features() | {"Destination": query.destination,
                                                    "Person": query.person},
                                tuple(query.notes)))
        gone = self.world.explain_missing(query.obj, context.user)
        if gone:  # handed to someone or thrown away: theirs, or rubbish; never taken back
            return ev.Done("refused", gone)
        best = proposal.best
        if proposal.teach or best is None:
            near = f" (closest of this task: {best.case_id} at {best.distance:.2f})" if best else \
                f" (no case of the task {query.task_category} yet)"
            self.emit(ev.Reply(f"No case in my memory is close enough to {text!r}{near}."))
            return self._teach(stripped, query)
        passed = proposal.passed_over
        self.emit(ev.Retrieved(
            best.case_id, round(best.distance, 4), {n: vars(f) for n, f in best.features.items()},
            tuple((m.case_id, round(m.distance, 4)) for m in proposal.matches[1:]),
            {"case_id": passed.case_id, "distance": round(passed.distance, 4),
             "why": f"its task is {passed.features['TaskCategory'].case}, the command's is "
                    f"{query.task_category}"} if passed is not None else {}))
        if cycle.far(best):
            self.emit(ev.Reply(f"My closest case of this task, {best.case_id}, is far from this command "
                               f"({best.distance:.2f}); I will adapt it."))
        return self._run_case(self.casebase.get(best.case_id), query, best.distance, world)

    def _propose(self, text: str, context: Context, world: WorldFacts) -> cycle.Proposal | ev.Done:
        """The cycle's proposal, after asking what the command leaves open ("her": who? "the
        door": which one?), so the case retrieved is the one for the person or door meant."""
        relations = {u: self.users.get(u).relation for u in self.users.ids()}
        known = referents([p for p in self.named if p != context.user], relations, self.lexicon)
        for _ in range(MAX_CLARIFICATIONS + 1):
            proposal = cycle.propose(text, context, world, self.sightings_now(), lexicon=self.lexicon,
                                     retriever=self.retriever, previous=self.last_object,
                                     referents=known, household=self.household)
            ask = pending(proposal.query, world, self.lexicon) if proposal.query is not None else None
            if ask is None:
                return proposal
            answer = self._clarify(ask)
            if isinstance(answer, ev.Done):
                return answer
            known = {**known, ask.key: answer}
        return ev.Done("failed", f"{text[:60]!r} still leaves something open after "
                                 f"{MAX_CLARIFICATIONS} questions")

    def _clarify(self, ask: Clarification) -> str | ev.Done:
        """Ask `ask` until an answer names a person or an offered door (or give up, saying why)."""
        got = self.conversation.ask_until_clear(
            ev.Question(ask.id, ask.text, "interaction", ask.rule, ask.options),
            lambda answer: reading(ask, answer, self.lexicon), MAX_UNCLEAR_ANSWERS)
        if got is None:
            return ev.Done("aborted", f"the robot asked {ask.text!r} and got no answer")
        return got[1] if got[1] is not None else ev.Done("refused", ask.refusal)

    def _run_case(self, case: Case, query: Query, distance: float, world: WorldFacts,
                  *, taught: bool = False) -> ev.Done:
        reused = cycle.reuse(case, query, world, models=self.models, cases=self.casebase.cases,
                             household=self.users.ids(), sightings=self.sightings_now(),
                             bind_roles=self.learning.adapt)
        manager = TaskManager(
            self.robot, self.models, self.taxonomy, self.conversation, self._observe,
            on_preference=self._learn_preference, snapshot=self.snapshot,
            interpret_yes=self.yes, world=self.world_now,
        )
        manager.cancelled = self._stop  # a stop pressed while understanding/retrieving still counts
        self._manager = manager
        try:
            result = cycle.execute(manager, reused, query)
        finally:
            self._manager = None
        if result.outcome != "success":
            return ev.Done(result.outcome, result.reason)
        if taught or not self.learning.retain:
            return ev.Done("success", "")
        kept, nov, path = cycle.keep(
            reused, result.plan, query, result.adaptations, casebase=self.casebase,
            retriever=self.retriever, feature_model=self.feature_model,
            household=self.users.ids(), verbs=self.verbs, asked=result.asked, repairs=result.repairs)
        self.emit(ev.Retained(kept.id, nov.novel, round(nov.distance, 4), nov.reason,
                              str(path) if path else None))
        return ev.Done("success", "")

    def _teach(self, task: str, query: Query, *, asked: bool = False) -> ev.Done:
        """Offer to learn `task` from a demonstration; `asked`: the user asked for it ("teach:
        ..."), which also lifts an earlier refusal to be taught it."""
        if not asked and TEACH_DECLINED in self._declined(task):
            return ev.Done("refused", f"I cannot {task[:60]!r}, and you did not want to teach me "
                                      f"earlier, so I did nothing; to teach me now, say 'teach: {task[:60]}'")
        world = self.world_now()
        done = teach_dialogue(task, query, self,
                              lambda case, q: self._run_case(case, q, 0.0, world, taught=True))
        if done.outcome == "aborted" and "cancelled" in done.reason and not asked:
            self._decline(task, TEACH_DECLINED, "cancelled teaching it")
        self._learn_verbs()  # the taught task is read and retrieved like any other from now on
        return done

    def _learn_verbs(self) -> None:
        base = Lexicon.load()
        self.lexicon = base.with_learned(taught_verbs(self.casebase.cases, base)).with_words(
            self._words(WORD_KEY), self._words(THING_KEY))

    def _refusal(self, text: str, context: Context, world: WorldFacts) -> str:
        """Why the robot would refuse `text` before moving ("" when it would start): the cycle's
        propose and reuse, as a run begins, nothing executed."""
        proposal = cycle.propose(text, context, world, self.sightings_now(), lexicon=self.lexicon,
                                 retriever=self.retriever, household=self.household)
        if proposal.query is None or proposal.best is None:
            return proposal.problem or "no case"
        reused = cycle.reuse(self.casebase.get(proposal.best.case_id), proposal.query, world,
                             models=self.models, cases=self.casebase.cases, household=self.users.ids(),
                             sightings=self.sightings_now(), bind_roles=self.learning.adapt)
        return next((d.reason for d in reused.start if isinstance(d, Refuse)), "")

    def _declined(self, text: str) -> set[str]:
        """The readings of `text` someone in the household said no to (and "teach" when they
        cancelled teaching it): they are not offered again."""
        said = self._words(DECLINED_KEY, every=True).get(_phrasing(text), "")
        return {t.strip() for t in said.split(",") if t.strip()}

    def _decline(self, text: str, task: str, why: str) -> None:
        if not self.learning.preferences:
            return
        key = DECLINED_KEY + _phrasing(text)
        mine = self.users.get(self.context.user).preferences.get(key, "")
        tasks = ", ".join(dict.fromkeys([*(t.strip() for t in mine.split(",") if t.strip()), task]))
        self.users.set_preference(self.context.user, key, tasks, f"{why}, {now_iso()}")

    def _words(self, kind: str, *, every: bool = False) -> dict[str, str]:
        """The household's own verbs (`word:VERB` preferences) or names of things
        (`thing:WORDS`), each confirmed by someone: what one member taught, the household knows."""
        out: dict[str, str] = {}
        for uid in self.users.ids():
            for key, value in self.users.get(uid).preferences.items():
                if key.startswith(kind):
                    word = key[len(kind):]
                    out[word] = f"{out[word]}, {value}" if every and word in out else out.get(word, value)
        return out

    def _ask_reading(self, text: str, proposal: cycle.Proposal, context: Context,
                     world: WorldFacts) -> ev.Done | None:
        """The words name what to act on but no task ("ferry that book over to me"): offer the
        best readings one at a time ("Shall I bring you the book?"). A yes runs it and, when an
        unknown verb said it, remembers the verb; a no to each offers to learn the task (a text
        demonstration) when the words read as a task, else refuses and says how to teach it.
        None when no reading fits (the caller offers to learn a new task)."""
        partial = proposal.partial
        if partial is None:
            return None
        nearest = self.retriever.retrieve(partial.features(), k=12)
        ranked = [str(m.features["TaskCategory"].case) for m in nearest if "TaskCategory" in m.features]
        # readings said no to before are not offered again, nor others for the same words
        declined = self._declined(text)
        options = [] if declined else readings(partial, world, self.lexicon,
                                               list(dict.fromkeys(ranked)), proposal.verb)
        if not options and not declined:
            return None
        # a reading the robot would refuse ("bring you the chair": too heavy to lift) is offered
        # only after the ones it can do ("pull the chair closer")
        options.sort(key=lambda o: bool(self._refusal(o.command, context, world)))
        for option in options[:MAX_READINGS]:
            got = self._offer(option, "reading", "ask-the-task-when-the-verb-is-unknown")
            if isinstance(got, ev.Done):
                return got
            if not got:
                self._decline(text, option.task, f"said no to {option.offer!r}")
            if got:
                if proposal.verb:
                    self.users.set_preference(context.user, WORD_KEY + proposal.verb, option.task,
                                              f"confirmed: {text[:60]!r} means {option.command!r}")
                    self._learn_verbs()
                return self._command(Step(option.command))
        if task_phrase(text, self.lexicon):  # none of those: a task it does not know, to learn
            self.emit(ev.Reply(f"Then I don't know this task yet: {text[:60]!r}."))
            return self._teach(text, Query(text, "", context=context))
        verb = f"'{proposal.verb}'" if proposal.verb else "that"
        before = " (you told me before it is none of what I offered)" if declined - {TEACH_DECLINED} else ""
        return ev.Done("refused", f"I did not know what {verb} asks me to do{before}, so I did nothing; "
                                  f"say it another way, or teach me: 'teach: {text[:60]}'")

    def _offer(self, option: Offer, kind: str, rule: str) -> bool | ev.Done:
        """Ask "Shall I <offer>?": the yes or no, or how the asking ended without one."""
        question = ev.Question(f"{kind}:{option.task}", f"Shall I {option.offer}?", "interaction", rule,
                               ("yes", "no"))
        got = self.conversation.ask_until_clear(question, self.yes, MAX_UNCLEAR_ANSWERS)
        if got is None:
            return ev.Done("aborted", f"the robot asked {question.text!r} and got no answer")
        if got[1] is None:
            return ev.Done("refused", f"I did not understand the answer to {question.text!r}; I did nothing")
        return got[1]

    def _confirm(self, text: str, query: Query, context: Context, world: WorldFacts) -> ev.Done | None:
        """The words also name a thing, room or person the reading does not use ("the kitchen
        floor is dirty, could you vacuum it?" read as the speaker's room): ask before moving,
        naming the reading ("Shall I vacuum the living room?"), then the others it could be.
        None: the reading as read is meant, so the run goes on. A yes to another runs that; a
        no to each does nothing and says so. What a yes picked is remembered for these words
        (for the household), and done again without asking."""
        options = confirmations(query, world, self.lexicon)
        if not options:
            return None
        meant = self._words(CONFIRMED_KEY).get(_phrasing(text))
        known = next((o for o in options if o.command == meant), None)
        if known is not None:
            self.emit(ev.Reply(f"You told me before that this means: {known.command}."))
            return None if known.as_read else self._command(Step(known.command))
        named = ", ".join(f"the {spaced(v)}" for r, v in query.also_named if r != "owner")
        owners = [v for r, v in query.also_named if r == "owner"]
        if not named:
            said = f"It is the {spaced(owners[0])}'s"
        elif any(o.as_read for o in options):
            said = f"You also named {named}"
        else:  # "... that watering can ... pull it nearer": what "it" is
            said = f"You named {named} before"
        self.emit(ev.Reply(f"{said}: I want to be sure what you mean."))
        for option in options[:MAX_READINGS + 1]:
            got = self._offer(option, "confirm", "confirm-a-reading-whose-words-name-more")
            if isinstance(got, ev.Done):
                return got
            if got:
                self.users.set_preference(context.user, CONFIRMED_KEY + _phrasing(text), option.command,
                                          f"confirmed: {text[:60]!r} means {option.command!r}")
                return None if option.as_read else self._command(Step(option.command))
        return ev.Done("refused", f"I did nothing: {text[:60]!r} is none of what I offered; "
                                  "say it another way, naming what to act on")

    def sightings_now(self) -> dict[str, tuple[str, float]]:
        """Where vision last saw each kind, and how many seconds ago (sim time)."""
        return self.world.sightings_at(self.robot.status().sim_time)

    def _observe(self, event: ev.Event) -> None:
        """Every action's percepts reach the world model (a sighting, a hand-over, a throw)."""
        if isinstance(event, ev.ActionEvent) and event.status == "completed":
            self.world.observe(event, at=self.context.time or now_hhmm(),
                               sim_time=self.robot.status().sim_time)
        self.emit(event)

    def _learn_preference(self, adaptation: Adaptation) -> None:
        if not self.learning.preferences:
            return
        a = dict(adaptation.args)
        said = next((e.text for e in self.last_events if isinstance(e, ev.Said)), "")
        source = (f"{adaptation.model} model, rule {adaptation.rule}, {now_iso()}"
                  + (f", after {said[:60]!r}" if said else ""))
        self.users.set_preference(a.get("user", self.context.user), a["key"], a["value"], source)
        if a["key"].startswith(THING_KEY):
            self._learn_verbs()  # the household's name for the thing is read from the next command

    def yes(self, text: str) -> bool | None:
        reading = interpret(text, Ask("interaction", "", "yes-no", text, "yes-no"))
        return {"yes": True, "no": False}.get(reading.polarity)

    # ---- context resolution ------------------------------------------------------------
    def _resolved_context(self, world: WorldFacts) -> Context:
        c = self.context
        location = c.location or world.people.get(c.user, "") or world.robot_room
        if location not in world.rooms:  # "lounge": the house's own name for it, when it has one
            canon = self.lexicon.lookup(location.replace("_", " "), ("rooms",))
            location = canon if canon in world.rooms else location
        return replace(c, location=location, time=c.time or now_hhmm())

    def _place_speaker(self, context: Context, world: WorldFacts) -> WorldFacts:
        """The speaker is where the context says: the world places them there (a household
        member the world file leaves out, or one the context puts in another room)."""
        if context.location not in world.rooms or world.people.get(context.user) == context.location:
            return world
        if self.robot.place_person(context.user, context.location):
            return self.world_now()
        return world


def _phrasing(text: str) -> str:
    """A command's words as a key for what it does not mean: lower case, no punctuation."""
    return " ".join(normalise(text).split())[:80]
