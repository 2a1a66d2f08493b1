"""Retrieve: the feature model and weighted Euclidean k-NN over the case base."""
