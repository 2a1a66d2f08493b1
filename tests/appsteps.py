"""Steps the app's Pilot tests share: wait for a condition, wait for the engine to start."""
from __future__ import annotations

from idro_tui.app import IdroApp


async def until(pilot, predicate, timeout: float = 60.0) -> None:
    """Let the app run until `predicate()` holds (workers post their messages meanwhile)."""
    for _ in range(int(timeout / 0.01)):
        if predicate():
            return
        await pilot.pause(0.01)
    raise AssertionError("condition not reached in time")


async def started(pilot) -> IdroApp:
    """The app once its session is up; fails with the chat's error if the engine did not start."""
    await pilot.pause()
    app = pilot.app
    await until(pilot, lambda: app.main.session is not None or bool(app.main.chat.texts("error")))
    assert not app.main.chat.texts("error"), app.main.chat.texts("error")
    return app
