"""One widget per pane of the app."""
