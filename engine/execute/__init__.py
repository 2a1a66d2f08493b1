"""Revise by execution: the Robot Task Manager runs the plan, recovers, asks, stops safely."""
