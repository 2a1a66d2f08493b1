"""A long household session in one app: does it stay fast, idle quietly and never stick?

    .venv/bin/python bench/soak.py [--commands 200] [--idle 10] [--no-headless] [--json OUT]
                                   [--slow] [--why] [--profile OUT]

One IdroApp, headless through Textual's pilot, with the real engine, CLIPS and MuJoCo on a
temporary copy of cases/. The commands go round a cycle of ten (CYCLE: every household member,
every room, carrying, vacuuming, guiding, doors, finding, putting away); each cycle starts with
Ctrl+W (the world as the file has it), so command k of one cycle meets the world command k of
every other cycle met, and the terminal switches between 160x48 and 80x24 every other cycle. A
question is answered with its first option (else "yes"); a request to teach is cancelled (Escape).

Measured:
  latency      Enter -> the run's end is shown, per command; command 10 against command 200
               (the same slot of the cycle), and the first two cycles' median against the last two's
  start        Enter -> the robot's first atomic action starts (the engine's read, retrieval, plan)
  worst gap    the longest interval between ticks of a 60 Hz UI-thread timer (event-loop lag), over
               the whole session, and its 99th percentile; apart, during the commands and at the
               resize + Ctrl+W between cycles. At each tick the UI thread's schedstat (its time
               on a CPU, its wait for one) and the process's CPU time are read: for the worst
               gap, what the UI thread ran, waited and what all our threads ran; and the worst
               "own" gap, what a gap would be with a free CPU whenever one of ours is ready to
               run (`Ticks.own`: the box's other jobs only add to the rest). With the 1-minute
               load average at each command (min, median, max)
  idle CPU     after the last command and a resize to 80x24, `--idle` seconds with no input: the
               process's CPU time and the UI thread's, as a share of one core
  stuck        a command whose run has not ended after STUCK_SECONDS (then Escape), and each
               failure's reason with how often it came
Then the same commands, contexts, answers and resets drive the engine's Session without the app
(the object `idro run` drives), and its outcomes, reasons (clock times aside) and the answers it
was asked for are compared command by command.
`--slow` says what filled each late tick (handlers, layouts and who asked for them, repaints,
restyles, collections); `--why` samples stacks instead (it loads the box itself).
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import re
import shutil
import statistics
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("IDRO_IMAGE", "halfcell")

# (speaker, where they speak from, what they say): every member and every room in ten commands.
CYCLE = (
    ("father", "bedroom", "bring me a coke"),
    ("mother", "living_room", "bring me the book"),
    ("son", "bedroom", "vacuum the bedroom"),
    ("daughter", "kitchen", "take me to the living room"),
    ("grandmother", "living_room", "find the book"),
    ("guest", "kitchen", "open the bedroom door"),
    ("father", "kitchen", "close the bedroom door"),
    ("mother", "bedroom", "bring me the cup"),
    ("son", "living_room", "put the book away"),
    ("daughter", "living_room", "vacuum the living room"),
)
SIZES = ((160, 48), (80, 24))
STUCK_SECONDS = 180.0


@dataclass
class Run:
    n: int
    user: str
    text: str
    outcome: str = ""
    reason: str = ""
    seconds: float = 0.0
    start: float | None = None  # Enter -> the first atomic action started
    engine: float | None = None  # the engine's own time: its Said event -> its Done event
    worst_gap: float = 0.0
    answers: list[str] = field(default_factory=list)


def plan(commands: int) -> list[tuple[int, str, str, str]]:
    """(n, user, location, text) for each command, n from 1."""
    return [(n, *CYCLE[(n - 1) % len(CYCLE)]) for n in range(1, commands + 1)]


def answer_for(options: tuple[str, ...]) -> str:
    return options[0] if options else "yes"


class Ticks:
    """A 60 Hz UI-thread timer's tick times: the gaps between them are the event loop's lag."""

    def __init__(self) -> None:
        self.times: list[float] = []
        self.sched: list[tuple[int, int]] | None = None  # (ran, waited) ns per tick (`--slow`)
        self.process: list[int] = []  # the whole process's CPU ns at each tick (every thread)
        self._stat: Path | None = None

    def track_cpu(self) -> None:
        """Also read, at each tick, the UI thread's time on a CPU and waiting for one (Linux)."""
        import threading

        self._stat = Path(f"/proc/self/task/{threading.main_thread().native_id}/schedstat")
        self.sched = []

    def __call__(self) -> None:
        self.times.append(time.perf_counter())
        if self.sched is not None:
            self.process.append(time.process_time_ns())
            try:
                ran, waited, _ = self._stat.read_text().split()
                self.sched.append((int(ran), int(waited)))
            except (OSError, ValueError):
                self.sched.append(self.sched[-1] if self.sched else (0, 0))

    def spans(self, windows: list[tuple[float, float]] | None = None) -> list[tuple[float, int, int, int]]:
        """(gap s, the UI thread's ns on a CPU in it, its ns waiting for one, the process's CPU
        ns in it) per tick interval that ends inside one of `windows` (all of them by default)."""
        t, cpu, proc = self.times, self.sched or [], self.process
        if not len(cpu) == len(proc) == len(t):
            return []
        inside = (lambda x: any(a < x <= b for a, b in windows)) if windows else (lambda x: True)
        return [(t[i] - t[i - 1], cpu[i][0] - cpu[i - 1][0], cpu[i][1] - cpu[i - 1][1], proc[i] - proc[i - 1])
                for i in range(1, len(t)) if inside(t[i])]

    @staticmethod
    def own(span: tuple[float, int, int, int]) -> float:
        """What a gap would be with a CPU free whenever one of ours is ready to run (seconds): at
        most the gap less the UI thread's wait for a CPU, and at most a tick's period plus the
        CPU all our threads used in it (the GIL lets one run Python at a time, and a thread
        holding it may itself be waiting for a CPU). An upper bound: some of it ran in parallel."""
        gap, _ran, waited, process = span
        return min(gap - waited / 1e9, 1 / 60 + process / 1e9)

    def cpu_in_gaps(self, over: float = 0.1, windows: list[tuple[float, float]] | None = None,
                    prefix: str = "") -> dict[str, float]:
        """The worst gap with the UI thread's own time on a CPU and its wait for one in it; the
        worst gap less that wait (the gap had the thread had a CPU whenever it was ready to run:
        its own work, and its waits on the GIL and on calls); and the most it ran in one gap."""
        spans = self.spans(windows)
        if not spans:
            return {}
        gap, ran, waited, process = max(spans)
        own = max(spans, key=self.own)
        late = [s for s in spans if s[0] > over]
        return {f"{prefix}worst_gap_ms": 1000 * gap,
                f"{prefix}worst_gap_ui_ran_ms": ran / 1e6, f"{prefix}worst_gap_ui_waited_ms": waited / 1e6,
                f"{prefix}worst_gap_process_cpu_ms": process / 1e6,
                f"{prefix}worst_own_gap_ms": 1000 * self.own(own),
                f"{prefix}worst_own_gap_wall_ms": 1000 * own[0],
                f"{prefix}worst_own_gap_ui_ran_ms": own[1] / 1e6,
                f"{prefix}worst_own_gap_process_cpu_ms": own[3] / 1e6,
                f"{prefix}most_ui_cpu_between_ticks_ms": max(s[1] for s in spans) / 1e6,
                f"{prefix}gaps_over_100ms": len(late),
                f"{prefix}gaps_over_100ms_mostly_waiting": sum(1 for s in late if s[2] > s[1]),
                # late on an idle box too: the UI thread itself ran that long between two ticks
                f"{prefix}gaps_ui_ran_over_100ms": sum(1 for s in spans if s[1] > over * 1e9),
                f"{prefix}own_gaps_over_100ms": sum(1 for s in spans if self.own(s) > over)}

    def gaps(self, since: float = 0.0) -> list[float]:
        t = [x for x in self.times if x >= since]
        return [b - a for a, b in zip(t, t[1:], strict=False)]


class Blame:
    """Why the loop was late (`--why`): a sampler thread that, while the UI timer has not
    ticked for LATE seconds, records what the UI thread is running; and, when the sampler
    itself wakes late (a thread held the GIL in C code), what every other thread was running.
    Each late episode is reported with its length and its most frequent stacks."""

    LATE = 0.04

    def __init__(self, ticks: Ticks) -> None:
        import threading

        self.ticks = ticks
        self.main = threading.main_thread().ident
        self.episodes: list[tuple[float, Counter, Counter, tuple[float, float]]] = []
        # (length, UI stacks, GIL holders, (the UI thread's CPU, its wait for a CPU) in it)
        self.stat = Path(f"/proc/self/task/{threading.main_thread().native_id}/schedstat")
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, name="blame", daemon=True)
        self.collections: list[tuple[int, float, str]] = []  # (generation, seconds, thread): > 20 ms
        self._gc_from = 0.0
        import gc

        gc.callbacks.append(self._gc)

    def _gc(self, phase: str, info: dict) -> None:
        """A garbage collection stops every thread: the long ones are listed apart."""
        import threading

        if phase == "start":
            self._gc_from = time.perf_counter()
        elif (took := time.perf_counter() - self._gc_from) > 0.02:
            self.collections.append((info["generation"], took, threading.current_thread().name))

    @staticmethod
    def _stack(frame, depth: int = 6) -> str:
        out = []
        while frame is not None and len(out) < depth:
            code = frame.f_code
            name = Path(code.co_filename)
            out.append(f"{name.parent.name}/{name.name}:{frame.f_lineno} {code.co_name}")
            frame = frame.f_back
        return " < ".join(out)

    def _run(self) -> None:
        import threading

        names = {}
        ui: Counter = Counter()
        gil: Counter = Counter()
        late_from = None
        sched = (0, 0)
        last = time.perf_counter()
        while not self.stop.is_set():
            time.sleep(0.002)
            now = time.perf_counter()
            woke_late = now - last > self.LATE
            last = now
            if not self.ticks.times:
                continue
            frames = sys._current_frames()
            if now - self.ticks.times[-1] > self.LATE:
                if late_from is None:
                    late_from, sched = self.ticks.times[-1], self._sched()
                if self.main in frames:
                    ui[self._stack(frames[self.main])] += 1
                if woke_late:
                    names = {t.ident: t.name for t in threading.enumerate()}
                    for ident, frame in frames.items():
                        if ident not in (self.main, threading.get_ident()):
                            gil[f"[{names.get(ident, ident)}] {self._stack(frame, 4)}"] += 1
            elif late_from is not None:
                ran, waited = (b - a for a, b in zip(sched, self._sched(), strict=True))
                self.episodes.append((self.ticks.times[-1] - late_from, ui, gil, (ran, waited)))
                ui, gil, late_from = Counter(), Counter(), None

    def _sched(self) -> tuple[int, int]:
        """The UI thread's time on a CPU and waiting for one, in ns (Linux schedstat)."""
        try:
            ran, waited, _ = self.stat.read_text().split()
            return int(ran), int(waited)
        except (OSError, ValueError):
            return 0, 0

    def report(self, worst: int = 8) -> None:
        import gc

        if self._gc in gc.callbacks:
            gc.callbacks.remove(self._gc)
        for gen, took, thread in sorted(self.collections, key=lambda c: -c[1])[:worst]:
            print(f"--- gc of generation {gen} took {1000 * took:.0f} ms (in {thread})", file=sys.stderr)
        for length, ui, gil, (ran, waited) in sorted(self.episodes, key=lambda e: -e[0])[:worst]:
            print(f"--- late {1000 * length:.0f} ms: the UI thread ran {ran / 1e6:.0f} ms, waited "
                  f"{waited / 1e6:.0f} ms for a CPU (the rest: blocked, on the GIL or a call)",
                  file=sys.stderr)
            for stack, n in ui.most_common(3):
                print(f"  UI x{n}: {stack}", file=sys.stderr)
            for stack, n in gil.most_common(3):
                print(f"  GIL? x{n}: {stack}", file=sys.stderr)


class Slow:
    """What the UI thread spent a late tick on (`--slow`): each message handler, layout,
    compositor pass and restyle that took over MIN seconds, and each garbage collection,
    timed where it runs (cheap, unlike sampling), to be matched against the late ticks."""

    MIN = 0.015

    def __init__(self) -> None:
        self.spans: list[tuple[float, float, str]] = []  # (start, end, what)
        self.layout_asks: list[tuple[float, str]] = []  # (when, the widget that asked for a layout)
        self._undo: list[tuple[type, str, object]] = []
        self._gc_from = 0.0

    def _timed(self, cls: type, name: str, label) -> None:  # noqa: ANN001 - label(self, *args)
        import inspect

        original = cls.__dict__[name]
        spans, least = self.spans, self.MIN
        if inspect.iscoroutinefunction(original):
            async def wrapper(obj, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003
                t0 = time.perf_counter()
                try:
                    return await original(obj, *args, **kwargs)
                finally:
                    if (t1 := time.perf_counter()) - t0 > least:
                        spans.append((t0, t1, label(obj, *args)))
        else:
            def wrapper(obj, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003
                t0 = time.perf_counter()
                try:
                    return original(obj, *args, **kwargs)
                finally:
                    if (t1 := time.perf_counter()) - t0 > least:
                        spans.append((t0, t1, label(obj, *args)))
        setattr(cls, name, wrapper)
        self._undo.append((cls, name, original))

    def start(self) -> None:
        import gc
        import threading

        from textual.app import App
        from textual.message_pump import MessagePump
        from textual.screen import Screen

        def message(obj, msg, *_):  # noqa: ANN001, ANN002
            return f"{type(obj).__name__}#{getattr(obj, 'id', '')} {type(msg).__name__}"

        self._timed(MessagePump, "_dispatch_message", message)
        self._timed(Screen, "_refresh_layout", lambda obj, *a: "layout")
        self._timed(Screen, "_compositor_refresh", lambda obj, *a: "compositor")
        self._timed(App, "update_styles", lambda obj, node=None, *a: f"restyle {type(node).__name__}")
        from textual.widget import Widget

        original = Widget.refresh
        asks = self.layout_asks

        def refresh(obj, *regions, **kwargs):  # noqa: ANN001, ANN002, ANN003
            if kwargs.get("layout") or kwargs.get("recompose"):
                asks.append((time.perf_counter(), f"{type(obj).__name__}#{obj.id or ''}"))
            return original(obj, *regions, **kwargs)

        Widget.refresh = refresh
        self._undo.append((Widget, "refresh", original))
        main = threading.main_thread()

        def collected(phase: str, info: dict) -> None:
            if phase == "start":
                self._gc_from = time.perf_counter()
            elif (t1 := time.perf_counter()) - self._gc_from > self.MIN:
                where = "UI" if threading.current_thread() is main else threading.current_thread().name
                self.spans.append((self._gc_from, t1, f"gc{info['generation']} in {where}"))

        self._collected = collected
        gc.callbacks.append(collected)

    def stop(self) -> None:
        import gc

        for cls, name, original in self._undo:
            setattr(cls, name, original)
        if self._collected in gc.callbacks:
            gc.callbacks.remove(self._collected)

    def report(self, ticks: Ticks, over: float = 0.08, worst: int = 10) -> None:
        t, cpu = ticks.times, ticks.sched or []
        late = sorted(((t[i] - t[i - 1], i) for i in range(1, len(t)) if t[i] - t[i - 1] > over),
                      reverse=True)
        print(f"--- {len(late)} ticks late over {1000 * over:.0f} ms; the worst {worst}:", file=sys.stderr)
        for gap, i in late[:worst]:
            a, b = t[i - 1], t[i]
            inside = [(e - s, what) for s, e, what in self.spans if s < b and e > a]
            inside.sort(reverse=True)
            said = ", ".join(f"{what} {1000 * d:.0f}" for d, what in inside[:6]) or "nothing timed"
            asked = Counter(who for when, who in self.layout_asks if a - 0.05 < when < b)
            sched = ""
            if len(cpu) > i:
                ran, waited = (cpu[i][k] - cpu[i - 1][k] for k in (0, 1))
                sched = f" [UI thread ran {ran / 1e6:.0f} ms, waited {waited / 1e6:.0f} ms for a CPU]"
            print(f"  {1000 * gap:4.0f} ms{sched}: {said}", file=sys.stderr)
            if asked:
                print(f"      layout asked by {dict(asked.most_common(5))}", file=sys.stderr)


# How often the driver looks at the app. Not pilot.pause(): that posts a callback to every
# widget on the screen and forces a layout and repaint each time, which at 100 polls a second
# loaded the UI loop more than the app did (a real terminal does neither).
POLL = 0.02


async def until(pilot, predicate, timeout: float) -> bool:
    end = time.perf_counter() + timeout
    while time.perf_counter() < end:
        if predicate():
            return True
        await asyncio.sleep(POLL)
    return False


async def one_command(pilot, run: Run, location: str, ticks: Ticks, first_action: list[float],
                      engine: dict[str, float]) -> None:
    from idro_tui.interaction_ui import Asked, DemonstrationWanted
    from idro_tui.modes import BUSY, InputMode

    main = pilot.app.main
    if main.context.user != run.user:
        main.switch_user(run.user)
        await until(pilot, lambda: main.context.user == run.user, 30)
        placing = lambda: [w for w in pilot.app.workers if w.group == "user" and w.is_running]  # noqa: E731
        await until(pilot, lambda: not placing(), 30)
    if main.context.location != location:
        pilot.app.query_one("#ctx-location").value = location
        await until(pilot, lambda: main.context.location == location, 30)
    first_action.clear()
    engine.clear()
    before = main.last_done
    t0 = time.perf_counter()
    main.chat.input.value = run.text
    await main.chat.input.action_submit()
    await until(pilot, lambda: main.mode in BUSY or main.last_done is not before, 30)
    end = t0 + STUCK_SECONDS
    answered = None  # the request answered last: its Submitted may not be handled at the next poll
    while time.perf_counter() < end:
        pending = main.interaction.pending
        if isinstance(pending, Asked) and main.mode is InputMode.ANSWER and pending is not answered:
            answered = pending
            run.answers.append(answer_for(pending.question.options))
            main.chat.input.value = run.answers[-1]
            await main.chat.input.action_submit()
        elif isinstance(pending, DemonstrationWanted):
            main.action_stop()
        elif main.mode not in BUSY:
            break
        await asyncio.sleep(POLL)
    else:
        run.outcome, run.reason = "stuck", f"no end after {STUCK_SECONDS:.0f} s"
        main.action_stop()
        await until(pilot, lambda: main.mode not in BUSY, 60)
    run.seconds = time.perf_counter() - t0
    run.start = first_action[0] - t0 if first_action else None
    if "said" in engine and "done" in engine:
        run.engine = engine["done"] - engine["said"]
    run.worst_gap = max(ticks.gaps(t0), default=0.0)
    if not run.outcome:
        done = main.last_done
        run.outcome, run.reason = (done.outcome, done.reason) if done else ("none", "")


async def soak_app(commands: int, idle: float, cases: Path, why: bool = False,
                   profile: str = "", slow: bool = False) -> tuple[list[Run], dict[str, float]]:
    from engine import events
    from idro_tui.app import IdroApp

    app = IdroApp(cases_dir=cases)
    ticks = Ticks()
    first_action: list[float] = []
    engine: dict[str, float] = {}
    runs: list[Run] = []
    between: list[tuple[float, float]] = []  # each resize + Ctrl+W between cycles: (from, to)
    commanded: list[tuple[float, float]] = []  # each command: Enter -> its end shown
    loads: list[float] = []  # the 1-minute load average at each command: the box's other work

    def seen(ev: events.Event) -> None:  # on the engine's thread
        if isinstance(ev, events.ActionEvent) and ev.status == "started" and not first_action:
            first_action.append(time.perf_counter())
        elif isinstance(ev, events.Said):
            engine.setdefault("said", time.perf_counter())
        elif isinstance(ev, events.Done):
            engine["done"] = time.perf_counter()

    async with app.run_test(size=SIZES[0]) as pilot:
        main = app.main
        await until(pilot, lambda: main.session is not None or bool(main.failed), 120)
        if main.session is None:
            raise SystemExit(f"the engine did not start: {main.failed}")
        main.session.subscribe(seen)
        ticks.track_cpu()
        app.set_interval(1 / 60, ticks)
        blame = Blame(ticks) if why else None
        if blame:
            blame.thread.start()
        tracer = Slow() if slow else None
        if tracer:
            tracer.start()
        if profile:  # the UI thread's own work (cProfile sees the thread that enables it)
            import cProfile

            profiler = cProfile.Profile()
            profiler.enable()
        rss: dict[str, float] = {"rss_mb_start": _rss_mb()}
        for n, user, location, text in plan(commands):
            if n == 11:
                rss["rss_mb_after_cmd10"] = _rss_mb()
            if (n - 1) % len(CYCLE) == 0:
                cycle = (n - 1) // len(CYCLE)
                t_reset = time.perf_counter()
                await pilot.resize_terminal(*SIZES[(cycle // 2) % 2])
                await pilot.press("ctrl+w")
                await until(pilot, lambda: not main.running, 60)
                await asyncio.sleep(0.6)  # the reset's World pane, snapshot, collection
                between.append((t_reset, time.perf_counter()))
            run = Run(n, user, text)
            loads.append(os.getloadavg()[0])
            t_command = time.perf_counter()
            await one_command(pilot, run, location, ticks, first_action, engine)
            commanded.append((t_command, time.perf_counter()))
            runs.append(run)
            print(f"{n:4d} {user:12s} {text:28s} {run.outcome:8s} {run.seconds:6.2f} s "
                  f"(engine {run.engine or 0:6.2f} s, start {run.start or 0:5.2f} s, "
                  f"gap {1000 * run.worst_gap:4.0f} ms)", file=sys.stderr)
        if profile:
            profiler.disable()
            profiler.dump_stats(profile)
        await pilot.resize_terminal(*SIZES[1])
        await pilot.pause(1.0)
        idle_from = time.perf_counter()
        idle_stats = await measure_idle(pilot, idle)
        idle_stats["idle_worst_gap_ms"] = 1000 * max(ticks.gaps(idle_from), default=0.0)
        idle_stats.update(rss, rss_mb_end=_rss_mb())
        idle_stats["load_average_1min_at_idle"] = os.getloadavg()[0]
        idle_stats.update(load_average_1min_min=min(loads), load_average_1min_median=statistics.median(loads),
                          load_average_1min_max=max(loads))
    if blame:
        blame.stop.set()
        blame.thread.join()
        blame.report()
    if tracer:
        tracer.stop()
        tracer.report(ticks)
    gaps = ticks.gaps()
    idle_stats["worst_gap_ms"] = 1000 * max(gaps, default=0.0)
    idle_stats.update(ticks.cpu_in_gaps())
    idle_stats.update(ticks.cpu_in_gaps(windows=commanded, prefix="commands_"))
    idle_stats.update(ticks.cpu_in_gaps(windows=between, prefix="resize_and_reset_"))
    idle_stats["p99_gap_ms"] = 1000 * statistics.quantiles(gaps, n=100)[98] if len(gaps) > 100 else 0.0
    return runs, idle_stats


def _rss_mb() -> float:
    """The process's resident memory now, in MB (Linux)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


async def measure_idle(pilot, seconds: float) -> dict[str, float]:
    """The CPU the app spends doing nothing for `seconds`: the process's and the UI thread's."""
    wall, proc, thread = time.perf_counter(), time.process_time(), time.thread_time()
    await asyncio.sleep(seconds)
    wall = time.perf_counter() - wall
    return {"idle_cpu_process_pct": 100 * (time.process_time() - proc) / wall,
            "idle_cpu_ui_thread_pct": 100 * (time.thread_time() - thread) / wall}


class Answering:
    """The headless session's Interaction: the same answers as the app's (first option, else yes)."""

    def __init__(self) -> None:
        self.answers: list[str] = []  # this command's

    def ask(self, question) -> str:  # noqa: ANN001 - engine.events.Question
        self.answers.append(answer_for(question.options))
        return self.answers[-1]

    def demonstrate(self, prompt: str) -> None:
        return None


def soak_headless(commands: int, cases: Path) -> list[Run]:
    from engine.session import Session
    from engine.understand.query import Context
    from sim import SimRobot

    runs: list[Run] = []
    with SimRobot(world=None) as robot:
        answering = Answering()
        session = Session(robot, cases_dir=cases, context=Context(user="father", location="bedroom"),
                          interaction=answering, snapshots_dir=None, world="default")
        for n, user, location, text in plan(commands):
            if (n - 1) % len(CYCLE) == 0:
                session.reset_world("default")
            session.set_context(user=user, location=location, time=time.strftime("%H:%M"))
            t0 = time.perf_counter()
            answering.answers = []
            done = session.command(text)
            runs.append(Run(n, user, text, done.outcome, done.reason, time.perf_counter() - t0,
                            answers=answering.answers))
    return runs


def _untimed(reason: str) -> str:
    return re.sub(r"\b\d{1,2}:\d{2}\b", "hh:mm", reason)


def summary(runs: list[Run], stats: dict[str, float], headless: list[Run]) -> dict[str, object]:
    k = len(CYCLE)
    cycles = len(runs) // k
    early = [r.seconds for r in runs[: 2 * k]]
    late = [r.seconds for r in runs[(cycles - 2) * k: cycles * k]] if cycles >= 4 else []
    starts = [r.start for r in runs if r.start is not None]
    # what the app adds to the engine's own time (robust to the box's load, which both share)
    over = [r.seconds - r.engine for r in runs if r.engine is not None]
    early_over, late_over = over[: 2 * k], over[-2 * k:] if len(over) >= 4 * k else []
    out: dict[str, object] = {
        "commands": len(runs),
        "latency_cmd10_s": runs[9].seconds if len(runs) >= 10 else None,
        "latency_last_s": runs[-1].seconds if runs else None,
        "latency_first2cycles_median_s": statistics.median(early) if early else None,
        "latency_last2cycles_median_s": statistics.median(late) if late else None,
        "app_overhead_first2cycles_median_s": statistics.median(early_over) if early_over else None,
        "app_overhead_last2cycles_median_s": statistics.median(late_over) if late_over else None,
        "app_overhead_worst_s": max(over, default=None),
        "start_median_s": statistics.median(starts) if starts else None,
        "start_worst_s": max(starts, default=None),
        "outcomes": dict(Counter(r.outcome for r in runs)),
        "failure_reasons": dict(Counter(r.reason for r in runs if r.outcome not in ("success",))),
        "stuck": [r.n for r in runs if r.outcome == "stuck"],
        **{key: round(v, 2) for key, v in stats.items()},
    }
    if headless:
        out["headless_outcomes"] = dict(Counter(r.outcome for r in headless))
        out["headless_differs"] = [(a.n, a.text, a.outcome, b.outcome) for a, b in
                                   zip(runs, headless, strict=False) if a.outcome != b.outcome]
        # the same reasons (clock times aside: the two runs are minutes apart) and questions
        out["headless_reason_differs"] = [(a.n, a.text, a.reason, b.reason) for a, b in
                                          zip(runs, headless, strict=False)
                                          if _untimed(a.reason) != _untimed(b.reason)]
        out["headless_answers_differ"] = [(a.n, a.text, a.answers, b.answers) for a, b in
                                          zip(runs, headless, strict=False) if a.answers != b.answers]
        out["headless_last2cycles_median_s"] = (statistics.median(
            [r.seconds for r in headless[(cycles - 2) * k: cycles * k]]) if cycles >= 4 else None)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--commands", type=int, default=200)
    ap.add_argument("--idle", type=float, default=10.0, help="seconds of idle to measure the CPU over")
    ap.add_argument("--no-headless", action="store_true", help="skip the run without the app")
    ap.add_argument("--why", action="store_true",
                    help="sample the stacks while the UI loop is late, and print the worst episodes")
    ap.add_argument("--slow", action="store_true",
                    help="time the UI thread's handlers, layouts, repaints and collections, and "
                         "say what filled each late tick")
    ap.add_argument("--profile", metavar="OUT", default="",
                    help="cProfile the UI thread over the commands into OUT (pstats)")
    ap.add_argument("--json", metavar="OUT", help="also write the summary and every command there")
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="idro-soak-"))
    os.environ["XDG_DATA_HOME"] = str(tmp / "xdg")  # learned preferences: not the user's
    try:
        shutil.copytree(REPO / "cases", tmp / "app-cases")
        runs, stats = asyncio.run(soak_app(args.commands, args.idle, tmp / "app-cases",
                                                    args.why, args.profile, args.slow))
        headless: list[Run] = []
        if not args.no_headless:
            shutil.copytree(REPO / "cases", tmp / "headless-cases")
            os.environ["XDG_DATA_HOME"] = str(tmp / "xdg-headless")
            headless = soak_headless(args.commands, tmp / "headless-cases")
        out = summary(runs, stats, headless)
        print(json.dumps(out, indent=2))
        if args.json:
            Path(args.json).write_text(json.dumps({"summary": out, "runs": [r.__dict__ for r in runs],
                                                   "headless": [r.__dict__ for r in headless]},
                                                  indent=1), encoding="utf-8")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
