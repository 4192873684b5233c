"""The harness's error hierarchy: every error a user can cause is a HarnessError.

The command line prints a HarnessError as one line and exits with code 2.
"""


class HarnessError(Exception):
    """Base of every error the harness reports to a user."""


class ScenarioError(HarnessError, ValueError):
    """A scenario file is missing, malformed or invalid."""


class ModelError(HarnessError, ValueError):
    """An aircraft model cannot be found or loaded."""


class TrimError(HarnessError, RuntimeError):
    """An aircraft cannot be trimmed at its initial condition.

    Attributes
    ----------
    aircraft_id : str | None
        The aircraft, so the command line can point at its ``initial:`` in the file.
    """

    def __init__(self, message: str, aircraft_id: str | None = None) -> None:
        super().__init__(message)
        self.aircraft_id = aircraft_id


class LogError(HarnessError, RuntimeError):
    """A log cannot be written or read."""
