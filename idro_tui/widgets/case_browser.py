"""The case browser: the user's RTCD as a tree (case -> sub-tasks -> atomic actions)."""
from __future__ import annotations

from collections.abc import Iterable, Mapping

from rich.style import Style
from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import Input, Static, Tree
from textual.widgets.tree import TreeNode

from engine.rtdl.model import AtomicAction, Case, SubTask

MARKS = {"in-use": "● ", "retained": "★ ", "taught": "✎ ", "updated": "↻ "}  # the Tree draws ▶ itself
_MARK_STYLE = {"in-use": "bold green", "retained": "bold yellow", "taught": "bold magenta",
               "updated": "bold cyan"}


def case_context(case: Case) -> str:
    """The case's context features, short: 'father·bedroom·01:00·calm'."""
    return "·".join(f.value for f in case.context if f.value)


def case_label(case: Case, mark: str | None) -> Text:
    label = Text()
    if mark:
        label.append(MARKS[mark], style=_MARK_STYLE[mark])
        if mark in ("retained", "taught", "updated"):
            label.append({"retained": "new ", "taught": "taught ", "updated": "used "}[mark],
                         style=_MARK_STYLE[mark])
    label.append(case.id, style="bold")
    what = " ".join(v for v in (case.task_category, case.obj, case.object_state) if v)
    label.append(f"  {what}", style="")
    ctx = case_context(case)
    if ctx:
        label.append(f"  [{ctx}]", style="dim")
    return label


def action_label(sub: SubTask, act: AtomicAction) -> Text:
    label = Text(f"{sub.id}.{act.id} ", style="dim")
    label.append(act.name)
    if act.value:
        label.append(f" = {act.value}", style="cyan")
    if act.on_failure is not None:
        label.append(f"  ↩ {act.on_failure.target} ×{act.on_failure.retries}", style="yellow")
    return label


def subtask_label(sub: SubTask) -> Text:
    label = Text(f"{sub.id} ", style="dim")
    label.append(sub.name, style="bold")
    where = " ".join(v for v in (sub.target and f"→ {sub.target}", sub.obj and f"({sub.obj})") if v)
    if where:
        label.append(f" {where}")
    if sub.case_ref:
        label.append(f"  ⇒ case {sub.case_ref}", style="magenta")
    return label


def case_details(case: Case) -> Text:
    out = Text()
    out.append(f"{case.id}", style="bold")
    if case.description:
        out.append(f" — {case.description}")
    out.append("\n")
    out.append(f"category {case.task_category}  object {case.obj or '-'}  "
               f"state {case.object_state or '-'}  container {case.container or '-'}\n")
    if case.context:
        out.append("context ", style="dim")
        out.append("  ".join(f"{f.name}={f.value}" for f in case.context) + "\n")
    prov = case.provenance
    out.append("source ", style="dim")
    out.append(prov.source)
    if prov.derived_from:
        out.append(f" from {prov.derived_from}")
    if prov.created:
        out.append(f" on {prov.created}")
    for a in prov.adaptations:
        out.append(f"\n  {a.model}·{a.rule}: {a.change}", style="dim")
    return out



def _shown(case: Case) -> tuple[str, ...]:
    """The lines the tree shows for a case (its mark aside): equal, the node can stay."""
    return (str(case_label(case, None)),
            *(str(subtask_label(sub)) for sub in case.subtasks),
            *(str(action_label(sub, act)) for sub in case.subtasks for act in sub.actions))

class CaseTree(Tree[str]):
    """The case tree, each label cut to the tree's width with an ellipsis (not scrolled
    sideways): the case's id first, its task and context as far as they fit."""

    def render_label(self, node: TreeNode[str], base_style: Style, style: Style) -> Text:
        text = super().render_label(node, base_style, style)
        level, up = 0, node.parent
        while up is not None and up is not self.root:
            level, up = level + 1, up.parent
        room = self.scrollable_content_region.width - level * self.guide_depth
        if room > 0 and text.cell_len > room:
            text.truncate(room, overflow="ellipsis")
        return text

    def on_resize(self) -> None:
        self._invalidate()  # the labels' cut follows the width


class CaseBrowser(Vertical):
    """Filter Input, the case tree, the case base's problems and the chosen case's details."""

    class CaseSelected(Message):
        def __init__(self, case_id: str) -> None:
            self.case_id = case_id
            super().__init__()

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "Cases (RTCD)"
        self.cases: dict[str, Case] = {}
        self.marks: dict[str, str] = {}
        self.problems: list[str] = []
        self._case_nodes: dict[str, TreeNode[str]] = {}
        self._labelled: dict[str, str | None] = {}  # the mark each node's label shows

    def compose(self) -> ComposeResult:
        yield Input(placeholder="filter cases (id, task, object, context)", id="case-filter", compact=True)
        tree = CaseTree("cases", id="case-tree")
        tree.show_root = False
        yield tree
        yield Static("", id="case-empty")
        yield Static("", id="case-problems")
        yield Static("", id="case-detail")

    def on_mount(self) -> None:
        self.query_one("#case-problems").display = False
        self.query_one("#case-detail").display = False
        self.query_one("#case-empty").display = False

    @property
    def tree(self) -> Tree[str]:
        return self.query_one("#case-tree", Tree)

    def load(self, cases: Mapping[str, Case], problems: Iterable[object] = ()) -> None:
        self.cases = dict(cases)
        self.problems = [str(p) for p in problems]
        self._rebuild()
        box = self.query_one("#case-problems", Static)
        if self.problems:
            box.update(Text("problems:\n" + "\n".join(f"✗ {p}" for p in self.problems), style="red"))
        box.display = bool(self.problems)

    def add_case(self, case: Case) -> None:
        """Add or replace one case; only its node is built (a full rebuild costs frames)."""
        if self.cases.get(case.id) is case:
            return
        before_case = self.cases.get(case.id)
        self.cases[case.id] = case
        needle = self.query_one("#case-filter", Input).value.strip()
        if (before_case is not None and case.id in self._case_nodes and self._matches(case, needle)
                and _shown(before_case) == _shown(case)):
            return  # a use recorded (retain's update): the same lines, no tree layout per command
        old = self._case_nodes.pop(case.id, None)
        if old is not None:
            old.remove()
        if self._matches(case, needle):
            after = max((cid for cid in self._case_nodes if cid < case.id), default=None)
            before = None if after is not None else min(self._case_nodes, default=None)
            self._case_nodes[case.id] = self._add_node(
                case, after=self._case_nodes[after] if after else None,
                before=self._case_nodes[before] if before else None)
        self.tree.border_subtitle = f"{len(self._case_nodes)}/{len(self.cases)} cases"
        self._say_if_empty(needle)

    def mark(self, case_id: str, mark: str | None) -> None:
        """Mark a case: 'in-use' (one at a time), 'retained', 'taught', 'updated'; None clears."""
        if mark == "in-use":
            for cid, m in list(self.marks.items()):
                if m == "in-use":
                    del self.marks[cid]
        if mark is None:
            self.marks.pop(case_id, None)
        elif mark == "retained" and self.marks.get(case_id) == "taught":
            pass  # a taught case is also retained; "taught" says more
        elif not (mark == "in-use" and self.marks.get(case_id) in ("retained", "taught", "updated")):
            self.marks[case_id] = mark
        self._relabel()

    def clear_in_use(self) -> None:
        for cid, m in list(self.marks.items()):
            if m == "in-use":
                del self.marks[cid]
        self._relabel()

    def _matches(self, case: Case, needle: str) -> bool:
        if not needle:
            return True
        hay = " ".join([case.id, case.task_category, case.obj, case.object_state,
                        case.container, case.description, case_context(case),
                        " ".join(s.name for s in case.subtasks)]).lower()
        return all(word in hay for word in needle.lower().split())

    def _rebuild(self) -> None:
        tree = self.tree
        tree.clear()
        self._case_nodes = {}
        needle = self.query_one("#case-filter", Input).value.strip()
        for cid in sorted(self.cases):
            case = self.cases[cid]
            if not self._matches(case, needle):
                continue
            self._case_nodes[cid] = self._add_node(case)
        tree.border_subtitle = f"{len(self._case_nodes)}/{len(self.cases)} cases"
        self._say_if_empty(needle)

    def _say_if_empty(self, needle: str) -> None:
        """A filter that matches nothing says so, and how to get the cases back."""
        empty = self.query_one("#case-empty", Static)
        if needle and self.cases and not self._case_nodes:
            empty.update(Text.assemble(("no case matches ", "yellow"), (repr(needle), "bold yellow"),
                                       (f"; clear the filter to see all {len(self.cases)}", "yellow")))
            empty.display = True
        else:
            empty.display = False

    def _add_node(self, case: Case, after: TreeNode[str] | None = None,
                  before: TreeNode[str] | None = None) -> TreeNode[str]:
        self._labelled[case.id] = self.marks.get(case.id)
        node = self.tree.root.add(case_label(case, self._labelled[case.id]), data=case.id,
                                  after=after, before=before)
        for sub in case.subtasks:
            sn = node.add(subtask_label(sub), data=case.id)
            for act in sub.actions:
                sn.add_leaf(action_label(sub, act), data=case.id)
        return node

    def _relabel(self) -> None:
        """Relabel the cases whose mark changed (every label set re-renders the whole tree)."""
        for cid, node in self._case_nodes.items():
            mark = self.marks.get(cid)
            if self._labelled.get(cid, "") != mark:
                self._labelled[cid] = mark
                node.set_label(case_label(self.cases[cid], mark))

    def reveal(self, case_id: str) -> None:
        """Scroll a (new) case into view without selecting it."""
        node = self._case_nodes.get(case_id)
        if node is not None:
            self.call_after_refresh(self.tree.scroll_to_node, node, animate=False)

    def show_case(self, case_id: str) -> bool:
        """Expand and select a case, show its details; False when unknown or filtered out."""
        node = self._case_nodes.get(case_id)
        if node is None:
            return False
        node.expand_all()
        self.tree.select_node(node)
        self.tree.scroll_to_node(node, animate=False)
        self._detail(case_id)
        return True

    def _detail(self, case_id: str) -> None:
        case = self.cases.get(case_id)
        if case is not None:
            detail = self.query_one("#case-detail", Static)
            detail.update(case_details(case))
            detail.display = True

    @on(Input.Changed, "#case-filter")
    def _filter(self, event: Input.Changed) -> None:
        event.stop()
        self._rebuild()

    @on(Tree.NodeSelected, "#case-tree")
    def _selected(self, event: Tree.NodeSelected[str]) -> None:
        event.stop()
        case_id = event.node.data
        if case_id is None:
            return
        if event.node.parent is self.tree.root:
            event.node.expand_all()
        self._detail(case_id)
        self.post_message(self.CaseSelected(case_id))
