"""Aircraft limits: the project models' limits.yaml agree with their JSBSim models."""

import math
from pathlib import Path

import jsbsim
import pytest

from harness.errors import ModelError
from harness.world.limits import AircraftLimits, load_limits, read_limits_file
from harness.world.models import new_fdm, resolve_model

PROJECT_MODELS = ["rcam", "aerosonde"]


def _positions(fdm: jsbsim.FGFDMExec, commands: dict[str, float]) -> dict[str, float]:
    for name, value in commands.items():
        fdm[name] = value
    fdm.run_ic()
    names = (
        "fcs/elevator-pos-rad",
        "fcs/left-aileron-pos-rad",
        "fcs/right-aileron-pos-rad",
        "fcs/rudder-pos-rad",
    )
    return {n: float(fdm[n]) for n in names}


@pytest.mark.parametrize("model", PROJECT_MODELS)
def test_full_commands_reach_exactly_the_surface_limits(model: str) -> None:
    """Commanding ±1 on each axis in JSBSim deflects the surfaces to the limits of limits.yaml."""
    limits = load_limits(model)
    assert not limits.generic
    fdm = new_fdm(resolve_model(model), 1.0 / 120.0)
    fdm["ic/h-sl-ft"] = 3000.0
    fdm["ic/vt-fps"] = 100.0
    low = _positions(
        fdm,
        {"fcs/elevator-cmd-norm": -1.0, "fcs/aileron-cmd-norm": -1.0, "fcs/rudder-cmd-norm": -1.0},
    )
    high = _positions(
        fdm, {"fcs/elevator-cmd-norm": 1.0, "fcs/aileron-cmd-norm": 1.0, "fcs/rudder-cmd-norm": 1.0}
    )
    # beyond ±1 the command is clipped, so the limits hold
    beyond = _positions(
        fdm, {"fcs/elevator-cmd-norm": 3.0, "fcs/aileron-cmd-norm": 3.0, "fcs/rudder-cmd-norm": 3.0}
    )
    assert low["fcs/elevator-pos-rad"] == pytest.approx(limits.elevator_min_rad, abs=1e-12)
    assert high["fcs/elevator-pos-rad"] == pytest.approx(limits.elevator_max_rad, abs=1e-12)
    assert beyond == pytest.approx(high, abs=1e-12)
    for side in ("left", "right"):
        name = f"fcs/{side}-aileron-pos-rad"
        assert abs(low[name]) == pytest.approx(limits.aileron_max_rad, abs=1e-12)
        assert abs(high[name]) == pytest.approx(limits.aileron_max_rad, abs=1e-12)
        assert low[name] == pytest.approx(-high[name], abs=1e-12)
    # the left aileron rolls right for +1 in both models (JSBSim's stock convention)
    assert high["fcs/left-aileron-pos-rad"] > 0.0
    assert high["fcs/rudder-pos-rad"] == pytest.approx(limits.rudder_max_rad, abs=1e-12)
    assert low["fcs/rudder-pos-rad"] == pytest.approx(-limits.rudder_max_rad, abs=1e-12)


def test_rcam_throttle_limits_hold_for_both_command_paths() -> None:
    """RCAM δ_th: 0 → 0.5°, 1 → 10° from the normalised command; the radian command is clipped."""
    limits = load_limits("rcam")
    assert limits.throttle_min_rad == pytest.approx(math.radians(0.5), abs=1e-15)
    assert limits.throttle_max_rad == pytest.approx(math.radians(10.0), abs=1e-15)
    fdm = new_fdm(resolve_model("rcam"), 1.0 / 120.0)
    for norm, expected in (
        (0.0, limits.throttle_min_rad),
        (1.0, limits.throttle_max_rad),
        (2.0, limits.throttle_max_rad),
    ):
        fdm["fcs/throttle-cmd-norm[0]"] = norm
        fdm["fcs/throttle-cmd-norm[1]"] = norm
        fdm.run_ic()
        assert float(fdm["fcs/throttle-pos-rad[0]"]) == pytest.approx(expected, abs=1e-12)
        assert float(fdm["fcs/throttle-pos-rad[1]"]) == pytest.approx(expected, abs=1e-12)
    fdm["fcs/throttle-cmd-rad-enable"] = 1.0
    for cmd_rad, expected in (
        (-0.2, limits.throttle_min_rad),
        (0.05, 0.05),
        (1.0, limits.throttle_max_rad),
    ):
        fdm["fcs/throttle-cmd-rad[0]"] = cmd_rad
        fdm["fcs/throttle-cmd-rad[1]"] = cmd_rad
        fdm.run_ic()
        assert float(fdm["fcs/throttle-pos-rad[0]"]) == pytest.approx(expected, abs=1e-12)
        assert float(fdm["fcs/throttle-pos-rad[1]"]) == pytest.approx(expected, abs=1e-12)


def test_rcam_state_limits_are_the_thesis_values() -> None:
    """Pitch −25…30°, pitch rate ±5°/s, roll ±25° (Table 6.1), roll rate ±3°/s."""
    lim = load_limits("rcam")
    got = [
        lim.pitch_min_rad,
        lim.pitch_max_rad,
        lim.pitch_rate_max_rps,
        lim.roll_max_rad,
        lim.roll_rate_max_rps,
    ]
    assert [math.degrees(x) for x in got] == pytest.approx([-25.0, 30.0, 5.0, 25.0, 3.0])
    assert "TP-088" in lim.source


def test_stock_model_gets_generic_defaults_flagged_as_such() -> None:
    """A stock JSBSim model has no limits.yaml: generic, and its source says so."""
    lim = load_limits("c172p")
    assert isinstance(lim, AircraftLimits)
    assert lim.generic
    assert "generic" in lim.source
    assert lim.throttle_min_rad is None
    assert lim.pitch_min_rad < 0.0 < lim.pitch_max_rad


def test_unknown_model_is_a_model_error() -> None:
    with pytest.raises(ModelError, match="no-such-plane"):
        load_limits("no-such-plane")


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "limits.yaml"
    path.write_text(text, encoding="utf-8")
    return path


_VALID = """\
source: "test"
aileron_max_deg: 20
elevator_min_deg: -20
elevator_max_deg: 15
rudder_max_deg: 25
throttle_min_norm: 0
throttle_max_norm: 1
pitch_min_deg: -10
pitch_max_deg: 20
pitch_rate_max_deg_s: 10
roll_max_deg: 30
roll_rate_max_deg_s: 20
"""


def test_valid_file_converts_degrees_to_radians(tmp_path: Path) -> None:
    lim = read_limits_file(_write(tmp_path, _VALID), "test")
    assert lim.elevator_max_rad == pytest.approx(math.radians(15.0))
    assert lim.roll_rate_max_rps == pytest.approx(math.radians(20.0))
    assert lim.throttle_max_rad is None


def test_unknown_field_is_rejected_with_file_and_line(tmp_path: Path) -> None:
    path = _write(tmp_path, _VALID + "rol_max_deg: 30\n")
    with pytest.raises(ModelError, match=r"limits.yaml:13: unknown field 'rol_max_deg'"):
        read_limits_file(path, "test")


def test_missing_field_and_bad_values_are_rejected(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match="missing field"):
        read_limits_file(_write(tmp_path, _VALID.replace("rudder_max_deg: 25\n", "")), "test")
    with pytest.raises(ModelError, match=r":5: field 'rudder_max_deg' must be a number"):
        read_limits_file(
            _write(tmp_path, _VALID.replace("rudder_max_deg: 25", "rudder_max_deg: lots")), "test"
        )
    with pytest.raises(ModelError, match="elevator_min_deg"):
        read_limits_file(
            _write(tmp_path, _VALID.replace("elevator_min_deg: -20", "elevator_min_deg: 16")),
            "test",
        )
    with pytest.raises(ModelError, match="both throttle_min_deg and throttle_max_deg"):
        read_limits_file(_write(tmp_path, _VALID + "throttle_min_deg: 1\n"), "test")
