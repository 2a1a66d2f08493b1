"""Understand: command text and its context -> a Query; plain-words answers -> yes/no/value."""
