"""IDRO's own sweep and campaign runners: scenario folders, the generality grid, the fault
campaign, the planning study.

`idro sweep`, bench/ scripts and tests drive them. `runner.py` places runs (Dask worker
processes via `cluster.py`, or this process), one SimRobot per worker; `results.py` is the
JSON lines and the summary; `pool.py` the bounded run and the docs section. Nothing here loads
Textual or Rich; Dask loads only when a sweep goes to it, and the planning study's optional
planners (GTPyhop, Unified Planning, matplotlib) only when a run needs them.
"""
