"""IDRO's front ends: the Textual app, the headless runner and the CLI."""
