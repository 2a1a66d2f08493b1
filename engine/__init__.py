"""IDRO's core: RTDL cases, retrieval, cognitive adaptation and the Robot Task Manager.

This package imports neither Textual, Rich nor MuJoCo (tests/test_import_hygiene.py).
"""
