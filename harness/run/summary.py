"""A run's summary and stop reason (defined in :mod:`harness.metrics.summary`)."""

from harness.metrics.summary import RunSummary, StopReason

__all__ = ["RunSummary", "StopReason"]
