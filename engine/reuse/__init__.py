"""Reuse: the case as a working plan, adapted by the four cognitive models (CLIPS), routes, users."""
