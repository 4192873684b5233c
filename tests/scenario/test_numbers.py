"""Numbers in a scenario are finite, inside a sensible range, and never booleans; a value
of the wrong form names the forms it may take."""

from pathlib import Path

import pytest

from harness.cli import main

SHIPPED = Path(__file__).resolve().parents[2] / "scenarios" / "thesis" / "ch4_s1.yaml"


@pytest.mark.parametrize(
    ("setting", "expected"),
    [
        ("duration_s=true", "duration_s: expected a number, not a boolean"),
        ("duration_s=.nan", "duration_s: Input should be a finite number"),
        ("aircraft.0.initial.airspeed_mps=.inf", "airspeed_mps: Input should be a finite"),
        ("origin.lat_deg=1e309", "origin.lat_deg: Input should be a finite number"),
        ("aircraft.0.initial.position.enu_m=[0, .nan, 1000]", "enu_m[1]: Input should be"),
        ("link.sensor.pos_sigma_m=1e300", "pos_sigma_m: Input should be less than or equal"),
        ("detect.d_safe_m=-.inf", "d_safe_m: Input should be a finite number"),
        ("aircraft.0.initial.position=[0, 0, 1000]", "{enu_m: [east, north, up]}"),
        ("aircraft.0.initial.position.enu_m=[1e308, 0, 3000]", "enu_m[0]: Input should be less"),
        ("aircraft.0.initial.position.enu_m=[0, 0, 1e6]", "enu_m[2]: Input should be less"),
    ],
)
def test_a_number_that_cannot_fly_is_a_located_error(
    setting: str, expected: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "logs"
    assert main(["run", str(SHIPPED), "--out", str(out), "--set", setting]) == 2
    err = capsys.readouterr().err.strip()
    # The value came from --set: the error names that argument, not a line of the file.
    assert len(err.splitlines()) == 1 and err.startswith(f"harness: --set {setting}:"), err
    assert expected in err, err
    assert not out.exists()
