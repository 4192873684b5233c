"""Shared fixtures: paths of the repository and a writer of small scenario files."""

from collections.abc import Callable
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def repo() -> Path:
    """The repository root."""
    return REPO


@pytest.fixture
def write_scenario(tmp_path: Path) -> Callable[[str, str], Path]:
    """Write YAML text into a scenario file in a temporary folder; returns its path."""

    def write(text: str, name: str = "scenario.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write


SHORT_HEAD_ON = """\
schema_version: 1
name: short_head_on
seed: 7
duration_s: {duration}
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: own
    role: ownship
    model: "737"
    initial:
      position: {{enu_m: [0, -3000, 3000]}}
      heading_deg: 0
      airspeed_mps: 150
  - id: intr
    role: intruder
    model: "737"
    initial:
      position: {{enu_m: [200, 3000, 3000]}}
      heading_deg: 180
      airspeed_mps: 150
expect:
  min_separation_3d_m: {min_sep}
"""


@pytest.fixture
def short_head_on() -> Callable[..., str]:
    """Text of a short 737 head-on scenario (closest approach 200 m at about 20 s)."""

    def make(duration: float = 30.0, min_sep: float = 100.0) -> str:
        return SHORT_HEAD_ON.format(duration=duration, min_sep=min_sep)

    return make
