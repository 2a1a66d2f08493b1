"""The planning-time study: one problem family, one validator, one domain per planner."""
