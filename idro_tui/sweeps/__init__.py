"""IDRO's own sweep and campaign runners: the generality grid, the fault campaign, the planning study.

bench/ scripts and tests drive them; `pool.py` holds what the campaigns share (worker processes
with one SimRobot each, the wall-time bound, the docs section rewrite, the command line).
Nothing here loads Textual, and the planning study's optional planners (GTPyhop, Unified
Planning, matplotlib) load only when a run needs them.
"""
