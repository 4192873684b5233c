"""Positions in a scenario: in its ENU frame, or geodetic; the form is picked by its keys."""

from typing import Annotated

from pydantic import Discriminator, Field, Tag

from harness.scenario.base import StrictModel as _Strict

# The flat ENU frame and the models' envelopes bound where an aircraft may start: within
# 1000 km of the origin, from 500 m below it to 40 km above it.
HORIZONTAL_LIMIT_M = 1_000_000.0
_Horizontal = Annotated[float, Field(ge=-HORIZONTAL_LIMIT_M, le=HORIZONTAL_LIMIT_M)]
_Height = Annotated[float, Field(ge=-500.0, le=40_000.0)]


class EnuPosition(_Strict):
    """A position in the scenario's ENU frame [m]: east, north, up (height above the origin),
    east and north within ±1000 km, up from −500 m to 40 km."""

    enu_m: tuple[_Horizontal, _Horizontal, _Height]


class GeodeticPosition(_Strict):
    """A geodetic position: latitude, longitude [deg] and altitude above mean sea level [m]."""

    lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)]
    lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)]
    alt_msl_m: Annotated[float, Field(ge=-500.0, le=40_000.0)]


def _position_kind(value: object) -> str | None:
    """Pick the position form by its keys: ``enu_m`` means ENU, anything else geodetic;
    None (no form) for anything but a mapping."""
    if isinstance(value, dict):
        return "enu" if "enu_m" in value else "geodetic"
    if isinstance(value, EnuPosition | GeodeticPosition):
        return "enu" if isinstance(value, EnuPosition) else "geodetic"
    return None


Position = Annotated[
    Annotated[EnuPosition, Tag("enu")] | Annotated[GeodeticPosition, Tag("geodetic")],
    Discriminator(
        _position_kind,
        custom_error_type="position_form",
        custom_error_message="expected a mapping in one of two forms: {enu_m: [east, north, up]}"
        " in metres, or {lat_deg: ..., lon_deg: ..., alt_msl_m: ...}",
    ),
]
