"""Retain: the performed case, its novelty, storing it; learning a task from a text demonstration."""
