"""The snapshot pane: the simulation's latest frame, refreshed on every Snapshot event.

textual_image probes the terminal when imported, so this module must be imported before
`App.run()` (idro_tui.app imports it at the top). `IDRO_IMAGE=halfcell|unicode|auto` picks
the renderer; tests pin halfcell, which looks the same everywhere.
"""
from __future__ import annotations

import os
from typing import Any

from PIL import Image as PILImage
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.widget import Widget
from textual.widgets import Label
from textual_image.widget import HalfcellImage, UnicodeImage
from textual_image.widget import Image as AutoImage

RENDERERS: dict[str, type[Widget]] = {"halfcell": HalfcellImage, "unicode": UnicodeImage,
                                      "auto": AutoImage}


def image_widget_class() -> type[Widget]:
    return RENDERERS.get(os.environ.get("IDRO_IMAGE", "auto"), AutoImage)


class SnapshotPane(Vertical):
    """Shows a HxWx3 uint8 frame; `show()` must be called on the UI thread."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "Snapshot"
        self.label = ""
        self.count = 0

    def compose(self) -> ComposeResult:
        yield image_widget_class()(None, id="snapshot-image")
        yield Label("no snapshot yet (ctrl+t takes one)", id="snapshot-label")

    def show(self, frame: Any, label: str) -> None:
        if frame is None:
            return
        import numpy as np  # here, not at start-up: the first frame comes sooner

        array = np.asarray(frame, dtype=np.uint8)
        self.query_one("#snapshot-image").image = PILImage.fromarray(array[:, :, :3])
        self.count += 1
        self.label = label
        self.query_one("#snapshot-label", Label).update(f"{label}  ({array.shape[1]}×{array.shape[0]})")
