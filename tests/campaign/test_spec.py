"""Campaign files validate like scenarios: FILE:LINE:COL errors, exit 2, no traceback."""

import subprocess
import sys
from pathlib import Path

import pytest

from harness.campaign.spec import Grid, Uniform, load_campaign
from harness.campaign.values import expand
from harness.errors import ScenarioError

REPO = Path(__file__).resolve().parents[2]
GOOD = """\
schema_version: 1
name: c
methods: [none, dgg]
encounters:
  - type: generator
    horizontal_miss_m: {grid: [0, 500, 1000]}
    relative_heading_deg: {uniform: [150, 210]}
    samples: 2
"""


def test_every_shipped_campaign_loads() -> None:
    for path in sorted((REPO / "scenarios" / "campaigns").glob("*.yaml")):
        spec = load_campaign(path)
        assert spec.methods[0] == "none"


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [
        (GOOD.replace("samples: 2", "sample: 2"), "8:5", "unknown key 'sample'"),
        (GOOD.replace("[none, dgg]", "[none, dgx]"), "3:17", "unknown method 'dgx'"),
        (GOOD.replace("type: generator", "type: nonsense"), "5:5", "encounters[0]"),
        (
            GOOD.replace("{uniform: [150, 210]}", "{uniform: [150]}"),
            "7:28",
            "relative_heading_deg[1]: required",
        ),
    ],
)
def test_errors_name_file_line_and_column(tmp_path, text, where, message) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioError) as err:
        load_campaign(path)
    first = str(err.value).splitlines()[0]
    assert first.startswith(f"{path}:{where}:"), str(err.value)
    assert message in str(err.value)


def test_the_cli_exits_2_on_a_bad_campaign_without_a_traceback(tmp_path) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.replace("[none, dgg]", "[none, dgx]"), encoding="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "campaign", "run", str(path), "--out",
         str(tmp_path / "out")],
        capture_output=True, text=True, cwd=REPO, check=False,
        env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert f"{path}:3:17:" in proc.stderr


def test_grids_multiply_and_draws_repeat_with_their_seed() -> None:
    values = {"a": Grid(grid=[1.0, 2.0]), "b": Grid(grid=["x", "y", "z"]), "c": 5.0}
    got = expand(values, samples=4, seed=0)
    assert len(got) == 6 and {p["c"] for p in got} == {5.0}  # no distribution: no draws
    drawn = {**values, "d": Uniform(uniform=(0.0, 1.0))}
    one, two = expand(drawn, 4, 9), expand(drawn, 4, 9)
    assert len(one) == 24 and one == two
    assert one != expand(drawn, 4, 10)
    assert all(0.0 <= p["d"] <= 1.0 for p in one)
