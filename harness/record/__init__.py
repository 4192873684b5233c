"""Recording: the run's MCAP log, written beside the loop."""
