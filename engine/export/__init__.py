"""The adapted plan as it leaves IDRO for a robot: BehaviorTree.CPP v4, py_trees, PDDL (docs/export.md)."""
