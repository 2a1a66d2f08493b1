"""The app's main Screen, assembled from its parts (base.py says which part does what)."""
from idro_tui.main_screen.screen import MainScreen, SessionFactory

__all__ = ["MainScreen", "SessionFactory"]
