"""IDRO's own sweep and campaign runners (the fault campaign, the planning study).

bench/ scripts and tests drive them; nothing here loads Textual, and the planning study's
optional planners (GTPyhop, Unified Planning, matplotlib) load only when a run needs them.
"""
