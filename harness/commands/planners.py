"""``harness check-planner``: a planner flown on the standard encounters and judged."""

import argparse
import json
from typing import Any

from rich.console import Console

from harness.commands import EXIT_FAIL, EXIT_OK
from harness.errors import HarnessError


def parse_params(text: str | None) -> dict[str, Any]:
    """``--params``: a JSON object of the planner's parameters (empty without one).

    Raises
    ------
    HarnessError
        Text that is not a JSON object, with where it fails.
    """
    if text is None:
        return {}
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise HarnessError(
            f"--params: not JSON at column {exc.colno}: {exc.msg}; expected an object such "
            "as '{\"turn_deg\": 30}'"
        ) from None
    if not isinstance(value, dict):
        raise HarnessError(
            f"--params: got {json.dumps(value)}, expected a JSON object of the planner's parameters"
        )
    return value


def cmd_check_planner(args: argparse.Namespace, console: Console) -> int:
    """``harness check-planner ENTRY [--params JSON]``."""
    from harness.campaign.check_planner import check_planner

    params = parse_params(args.params)
    _, ok = check_planner(args.entry, params, console, args.encounters)
    return EXIT_OK if ok else EXIT_FAIL
