"""The snapshot pane: the simulation's latest frame, refreshed on every Snapshot event.

Two views (F4 switches): the house from above ("overview") and what the robot's head camera
sees ("robot"); the title says which one the frame is.

In a terminal with a graphics protocol (Sixel, kitty's TGP) textual-image shows the real
image. Elsewhere the frame is drawn in half-block cells (▀: foreground the upper pixel,
background the lower one) by `halfcell_strips`, which may run on any thread: the app calls it
on the engine's worker thread, so the UI thread only swaps finished lines in. textual-image's
own half-block widget builds its cells on the UI thread at render time, which stalled the UI
loop ~30 ms per snapshot while the sim competed for the GIL (worst gap 113 ms -> 69 ms).
textual_image probes the terminal when imported, so this module is imported before
`App.run()`. `IDRO_IMAGE=halfcell|unicode|auto` picks the renderer; tests pin halfcell.
"""
from __future__ import annotations

import os
from typing import Any

from rich.segment import Segment
from rich.style import Style
from textual import on, work
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.geometry import Size
from textual.message import Message
from textual.strip import Strip
from textual.widget import Widget
from textual.widgets import Label
from textual_image.renderable import Image as AutoRenderable
from textual_image.renderable.sixel import Image as SixelRenderable
from textual_image.renderable.tgp import Image as TGPRenderable
from textual_image.widget import Image as GraphicsImage
from textual_image.widget import UnicodeImage


def renderer() -> str:
    """halfcell (ours, prepared off the UI thread) | graphics (textual-image) | unicode."""
    choice = os.environ.get("IDRO_IMAGE", "auto")
    if choice == "auto":
        return "graphics" if AutoRenderable in (SixelRenderable, TGPRenderable) else "halfcell"
    return choice if choice in ("halfcell", "unicode") else "halfcell"


def fit(frame_w: int, frame_h: int, cols: int, rows: int) -> tuple[int, int]:
    """The largest cols x rows of half-block cells showing the frame undistorted."""
    if cols <= 0 or rows <= 0 or frame_w <= 0 or frame_h <= 0:
        return 0, 0
    w = cols
    h = round(cols * frame_h / frame_w / 2)  # a cell is one pixel wide and two high
    if h > rows:
        h = rows
        w = round(rows * 2 * frame_w / frame_h)
    return max(1, min(w, cols)), max(1, h)


def halfcell_strips(frame: Any, cols: int, rows: int) -> list[Strip]:
    """The frame (HxWx3 uint8) as `rows` lines of `cols` half-block cells, centred."""
    import numpy as np  # here, not at start-up: the first frame comes sooner
    from PIL import Image

    array = np.asarray(frame, dtype=np.uint8)[:, :, :3]
    w, h = fit(array.shape[1], array.shape[0], cols, rows)
    if not w or not h:
        return []
    small = np.asarray(Image.fromarray(array).resize((w, 2 * h), Image.BILINEAR))
    pad = (cols - w) // 2
    blank = Segment(" " * pad) if pad else None
    styles: dict[tuple[int, ...], Style] = {}
    strips = []
    for y in range(h):
        top, bottom = small[2 * y], small[2 * y + 1]
        segments = [blank] if blank else []
        for x in range(w):
            key = (*top[x], *bottom[x])
            style = styles.get(key)
            if style is None:
                style = styles[key] = Style.from_color(
                    _color(top[x]), _color(bottom[x]))
            segments.append(Segment("▀", style))
        strips.append(Strip(segments, pad + w))
    return strips


def _color(rgb: Any):
    from rich.color import Color

    return Color.from_rgb(int(rgb[0]), int(rgb[1]), int(rgb[2]))


class FrameView(Widget):
    """Shows prepared half-block lines; `cells` is the size they should be built for."""

    DEFAULT_CSS = "FrameView { width: 1fr; height: 1fr; }"

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.strips: list[Strip] = []

    @property
    def cells(self) -> tuple[int, int]:
        return self.content_size.width, self.content_size.height

    def set_strips(self, strips: list[Strip]) -> None:
        self.strips = strips
        self.refresh()  # same size: a repaint, not a layout

    def render_line(self, y: int) -> Strip:
        top = max(0, (self.content_size.height - len(self.strips)) // 2)
        if top <= y < top + len(self.strips):
            return self.strips[y - top].extend_cell_length(self.content_size.width)
        return Strip.blank(self.content_size.width)

    def get_content_height(self, container: Size, viewport: Size, width: int) -> int:
        return container.height


# A camera's name (engine.robot.Robot.snapshot) as the pane's title says it.
VIEWS = {"overview": "overview", "robot": "robot's view"}


def title(camera: str) -> str:
    return f"Snapshot · {VIEWS.get(camera, camera)}"


class SnapshotPane(Vertical):
    """Shows a HxWx3 uint8 frame; `show()` must be called on the UI thread."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.camera = "overview"  # the camera of the frame shown (or, before one, wanted)
        self.border_title = title(self.camera)
        self.border_subtitle = "F4 switches"
        self.label = ""
        self.count = 0
        self._frame: Any = None

    def compose(self) -> ComposeResult:
        kind = renderer()
        if kind == "halfcell":
            yield FrameView(id="snapshot-image")
        else:
            yield (GraphicsImage if kind == "graphics" else UnicodeImage)(None, id="snapshot-image")
        yield Label("no snapshot yet (ctrl+t takes one)", id="snapshot-label")

    @property
    def cells(self) -> tuple[int, int]:
        """The cell size a frame is drawn at (read by the worker that prepares strips); 0x0
        when textual-image draws it."""
        view = self.query_one("#snapshot-image")
        return view.cells if isinstance(view, FrameView) else (0, 0)

    def set_camera(self, camera: str) -> None:
        """The view asked for; the title says it until a frame of it arrives."""
        self.camera = camera
        self.border_title = title(camera)

    def show(self, frame: Any, label: str, strips: list[Strip] | None = None,
             camera: str = "overview") -> None:
        if frame is None:
            return
        self.set_camera(camera)
        view = self.query_one("#snapshot-image")
        if isinstance(view, FrameView):
            if strips is None or len(strips) > view.cells[1]:
                strips = halfcell_strips(frame, *view.cells)
            view.set_strips(strips)
        else:
            import numpy as np
            from PIL import Image

            view.image = Image.fromarray(np.asarray(frame, dtype=np.uint8)[:, :, :3])
        self._frame = frame
        self.count += 1
        self.label = label
        h, w = frame.shape[:2]
        self.query_one("#snapshot-label", Label).update(f"{label}  ({w}×{h})", layout=False)

    class Redrawn(Message):
        """The shown frame's lines for a new size, made off the UI thread."""

        def __init__(self, frame: Any, strips: list[Strip], cells: tuple[int, int]) -> None:
            self.frame = frame
            self.strips = strips
            self.cells = cells
            super().__init__()

    def on_resize(self) -> None:
        view = self.query_one("#snapshot-image")
        if self._frame is not None and isinstance(view, FrameView):  # redraw at the new size
            self._redraw(self._frame, view.cells)

    @work(thread=True, exclusive=True, exit_on_error=False, group="redraw")
    def _redraw(self, frame: Any, cells: tuple[int, int]) -> None:
        self.post_message(self.Redrawn(frame, halfcell_strips(frame, *cells), cells))

    @on(Redrawn)
    def _redrawn(self, msg: Redrawn) -> None:
        view = self.query_one("#snapshot-image")
        # not resized again, nor a newer frame shown, since
        if isinstance(view, FrameView) and view.cells == msg.cells and msg.frame is self._frame:
            view.set_strips(msg.strips)
