"""Replay: read a run's MCAP log back, summarise and plot it without re-simulating."""
