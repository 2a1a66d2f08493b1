"""The footer of keys, built styled: Textual's Footer rebuilds its keys whenever the bindings
change (a focus move, the switch between the wide and the compact layout), and each new key
restyled itself on mount once or twice (its `compact` default, then the footer's bound value):
20-40 ms of the UI loop per layout switch (bench/soak.py --slow). Here each key starts with
its final class, so mounting styles it once.
"""
from __future__ import annotations

from textual.app import ComposeResult
from textual.widgets import Footer
from textual.widgets._footer import FooterKey


class KeysFooter(Footer):
    """Textual's Footer, its keys given their compact style before they are mounted."""

    def compose(self) -> ComposeResult:
        for widget in super().compose():
            if isinstance(widget, FooterKey):
                # the palette's key is always compact (Textual's default); the others follow
                # the footer, as their data binding sets them once mounted
                compact = self.compact or widget.has_class("-command-palette")
                widget.set_reactive(FooterKey.compact, compact)
                widget.set_class(compact, "-compact", update=False)
            yield widget
