"""Cross-field scenario rules: rates that must divide, default ICAO addresses, expect ids.

Each rule that the run would otherwise assume (or fail on) is checked here, when the file is
validated, so that ``harness validate`` rejects everything ``harness run`` would. Rules raise
:class:`FieldError`, which names the field the loader points the ``FILE:LINE:COL`` at.
"""

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from harness.errors import ScenarioError

if TYPE_CHECKING:  # the models import this module
    from harness.scenario.model import AircraftSpec, Scenario

Loc = tuple[int | str, ...]

DEFAULT_ICAO_BASE = 0xC00000
"""Intruder k (from 1, in file order) without an ``icao`` gets 0xC00000 + k, or the next
address up that no aircraft has."""

_RATIO_TOL = 1e-6  # relative slack on a rate ratio read from decimal text


class FieldError(ScenarioError):
    """A rule broken by one field, at ``loc`` (keys and list indices below the model that
    raised it), e.g. ``("aircraft", 1, "pilot", "control_hz")``."""

    def __init__(self, loc: Loc, message: str) -> None:
        super().__init__(message)
        self.loc = loc


def whole_ratio(fast_hz: float, slow_hz: float) -> int | None:
    """``fast_hz / slow_hz`` when it is a whole number (at least 1), else None."""
    ratio = fast_hz / slow_hz
    n = round(ratio)
    if n >= 1 and abs(ratio - n) <= _RATIO_TOL * ratio:
        return n
    return None


def divisors_near(fast_hz: float, slow_hz: float) -> list[float]:
    """The rates just below and just above ``slow_hz`` that divide ``fast_hz`` whole, whole
    numbers preferred (at most two, none above ``fast_hz``)."""
    ratio = fast_hz / slow_hz
    exact = {fast_hz / n for n in {max(1, math.floor(ratio)), max(1, math.ceil(ratio))}}
    whole = [float(d) for d in range(1, math.floor(fast_hz) + 1) if whole_ratio(fast_hz, d)]
    below = [d for d in whole if d < slow_hz] or [d for d in exact if d < slow_hz]
    above = [d for d in whole if d > slow_hz] or [d for d in exact if d > slow_hz]
    return ([max(below)] if below else []) + ([min(above)] if above else [])


def _either(values: list[float]) -> str:
    return " or ".join(f"{v:g}" for v in values)


def check_divides(
    loc: Loc, name: str, rate_hz: float, base_name: str, base_hz: float, why: str
) -> None:
    """Raise unless ``rate_hz`` divides ``base_hz`` into a whole number of ticks.

    Parameters
    ----------
    loc : tuple
        Where the rate is, for the error's position.
    name, base_name : str
        The two fields' names as a user writes them (``rates.pilot_hz``).
    rate_hz, base_hz : float
        The slower and the faster rate [Hz].
    why : str
        What ticks on what, for the message.
    """
    if rate_hz > base_hz * (1.0 + _RATIO_TOL):
        raise FieldError(
            loc,
            f"{name} = {rate_hz:g} exceeds {base_name} = {base_hz:g} ({why}); "
            f"expected at most {base_hz:g}",
        )
    if whole_ratio(base_hz, rate_hz) is None:
        raise FieldError(
            loc,
            f"{name} = {rate_hz:g} must divide {base_name} = {base_hz:g} into a whole number "
            f"of ticks ({why}; {base_hz:g} / {rate_hz:g} = {base_hz / rate_hz:.4g}); "
            f"expected e.g. {_either(divisors_near(base_hz, rate_hz))}",
        )


def assign_icaos(aircraft: Sequence["AircraftSpec"]) -> list["AircraftSpec"]:
    """Every intruder with an ICAO address: the written one, or a default that no other
    aircraft has (see ``DEFAULT_ICAO_BASE``).

    Raises
    ------
    FieldError
        When two aircraft are written with the same address.
    """
    written: dict[int, str] = {}
    for i, a in enumerate(aircraft):
        if a.icao is None:
            continue
        if a.icao in written:
            raise FieldError(
                ("aircraft", i, "icao"),
                f"aircraft {a.id!r} has icao {a.icao:#08x}, which aircraft {written[a.icao]!r} "
                "has too; expected a unique address",
            )
        written[a.icao] = a.id
    used = set(written)
    out = []
    k = 0
    for a in aircraft:
        if a.role != "intruder":
            out.append(a)
            continue
        k += 1
        if a.icao is not None:
            out.append(a)
            continue
        icao = DEFAULT_ICAO_BASE + k
        while icao in used:
            icao += 1
        used.add(icao)
        out.append(a.model_copy(update={"icao": icao}))
    return out


def _controller_hz(spec: "AircraftSpec") -> tuple[float, Loc, str, str] | None:
    """The flight controller's rate [Hz], where it is set, how to name it and how to change
    it, for pilots that have one."""
    pilot = spec.pilot
    if pilot.type == "energy":
        return pilot.control_hz, ("pilot", "control_hz"), "control_hz", "control_hz: {}"
    if pilot.type == "sense_and_avoid" and pilot.controller == "energy":
        if pilot.energy is not None:
            loc: Loc = ("pilot", "energy", "control_hz")
            return pilot.energy.control_hz, loc, "energy.control_hz", "energy.control_hz: {}"
        from harness.scenario.energy import EnergyPilotSpec

        default = EnergyPilotSpec.model_fields["control_hz"].default
        return (
            default,
            ("pilot", "controller"),
            "controller: energy, at the default control_hz",
            "energy: {{type: energy, control_hz: {}}}",
        )
    return None


def keeps_control_statistics(spec: "AircraftSpec") -> bool:
    """Whether the aircraft's pilot has a flight controller that keeps run statistics."""
    return _controller_hz(spec) is not None


def check_rates(scenario: "Scenario") -> None:
    """The rate rules across sections (``rates:`` checks its own fields).

    With a ``link:`` section the sensing stage ticks at ``detect.rate_hz`` on FDM steps, and
    the sensor's reports and the ground station's telemetry go out on sensing ticks; an energy
    flight controller ticks on pilot ticks.
    """
    rates = scenario.rates
    link = scenario.link
    if link is not None:
        detect_hz = scenario.detect.rate_hz
        check_divides(
            ("detect", "rate_hz"), "detect.rate_hz", detect_hz, "rates.fdm_hz", rates.fdm_hz,
            "sensing ticks on FDM steps",
        )  # fmt: skip
        check_divides(
            ("link", "sensor", "rate_hz"), "link.sensor.rate_hz", link.sensor.rate_hz,
            "detect.rate_hz", detect_hz, "the feed sends reports on sensing ticks",
        )  # fmt: skip
        if link.ground_station is not None:
            check_divides(
                ("link", "telemetry_hz"), "link.telemetry_hz", link.telemetry_hz,
                "detect.rate_hz", detect_hz, "the station sends telemetry on sensing ticks",
            )  # fmt: skip
            if detect_hz < 1.0:
                raise FieldError(
                    ("detect", "rate_hz"),
                    f"detect.rate_hz = {detect_hz:g} is below the ground station's 1 Hz "
                    "heartbeat (sent on sensing ticks); expected at least 1, or "
                    "link.ground_station: null",
                )
    for i, a in enumerate(scenario.aircraft):
        found = _controller_hz(a)
        if found is None:
            continue
        control_hz, where, what, setting = found
        if whole_ratio(rates.pilot_hz, control_hz) is None:
            multiples = (
                control_hz * m for m in range(1, math.floor(rates.fdm_hz / control_hz) + 1)
            )
            pilot_hz = [f for f in multiples if whole_ratio(rates.fdm_hz, f)][:1]
            fixes = [setting.format(_either(divisors_near(rates.pilot_hz, control_hz)))]
            if pilot_hz:
                fixes.insert(0, f"rates.pilot_hz: {pilot_hz[0]:g}")
            raise FieldError(
                ("aircraft", i, *where),
                f"aircraft {a.id!r}: {what} = {control_hz:g}{',' if ',' in what else ''} needs "
                "rates.pilot_hz to be a whole multiple of it (the controller ticks on pilot "
                f"ticks), got rates.pilot_hz = {rates.pilot_hz:g}; expected {', or '.join(fixes)}",
            )


def check_expect_ids(scenario: "Scenario") -> None:
    """``expect.tracking`` and ``expect.control`` name aircraft of the scenario, and every
    aircraft ``expect.control`` names has a flight controller that keeps statistics."""
    expect = scenario.expect
    if expect is None:
        return
    by_id = {a.id: a for a in scenario.aircraft}
    ids = ", ".join(by_id)
    for section in ("tracking", "control"):
        for key in getattr(expect, section):
            if key not in by_id:
                raise FieldError(
                    ("expect", section, key),
                    f"expect.{section} names unknown aircraft {key!r}, expected one of {ids}",
                )
    controlled = [a.id for a in scenario.aircraft if keeps_control_statistics(a)]
    for key in expect.control:
        if key not in controlled:
            kind = by_id[key].pilot.type
            raise FieldError(
                ("expect", "control", key),
                f"expect.control names aircraft {key!r}, whose {kind} pilot keeps no control "
                "statistics; expected an aircraft flown by pilot type energy or "
                "sense_and_avoid with controller: energy"
                + (f" ({', '.join(controlled)})" if controlled else " (this scenario has none)"),
            )
