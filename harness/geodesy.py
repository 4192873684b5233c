"""WGS-84 conversions for one point in plain floats: geodetic ↔ ECEF, local ENU ↔ ECEF.

These are pymap3d's formulas (``geodetic2ecef``, ``ecef2geodetic``, ``enu2uvw``) written for
scalars: the general array versions spend most of a call in numpy set-up for a single point,
which the per-tick state read and the ADS-B sensor pay thousands of times a run. The tests
compare each against pymap3d (tests/test_geodesy.py): positions agree to well under 1 mm.
"""

import math

WGS84_A_M = 6378137.0  # [m] semi-major axis
WGS84_F = 1.0 / 298.257223563  # flattening
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)  # first eccentricity squared
WGS84_B_M = WGS84_A_M * (1.0 - WGS84_F)  # [m] semi-minor axis
_E_LINEAR_M = math.sqrt(WGS84_A_M**2 - WGS84_B_M**2)  # [m] linear eccentricity
_POLE_EPS = 1e-9  # relative closeness to 0 below which You's β formula is undefined


def geodetic_to_ecef_m(lat_deg: float, lon_deg: float, alt_m: float) -> tuple[float, float, float]:
    """WGS-84 geodetic to ECEF [m] — pymap3d's ``geodetic2ecef`` for one point.

    Parameters
    ----------
    lat_deg, lon_deg : float
        Geodetic latitude and longitude [deg].
    alt_m : float
        Height above the ellipsoid [m].

    Returns
    -------
    tuple of float
        ECEF x, y, z [m].
    """
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    s, c = math.sin(lat), math.cos(lat)
    n = WGS84_A_M / math.sqrt(1.0 - WGS84_E2 * s * s)
    return (
        (n + alt_m) * c * math.cos(lon),
        (n + alt_m) * c * math.sin(lon),
        (n * (1.0 - WGS84_E2) + alt_m) * s,
    )


def ecef_to_geodetic_deg(x_m: float, y_m: float, z_m: float) -> tuple[float, float, float]:
    """ECEF [m] to WGS-84 geodetic, without iterations — pymap3d's ``ecef2geodetic`` (You,
    2000, eqs. 4a–4c, 7 and 13) for one point.

    Parameters
    ----------
    x_m, y_m, z_m : float
        ECEF position [m].

    Returns
    -------
    tuple of float
        (lat [deg], lon [deg], height above the ellipsoid [m]).
    """
    a, b, e = WGS84_A_M, WGS84_B_M, _E_LINEAR_M
    r2 = x_m * x_m + y_m * y_m + z_m * z_m
    q = r2 - e * e
    u = math.sqrt(0.5 * q + 0.5 * math.hypot(q, 2.0 * e * z_m))  # eq. 4a
    hxy = math.hypot(x_m, y_m)
    hue = math.hypot(u, e)
    if u <= _POLE_EPS * a or hxy <= _POLE_EPS * a:
        # On the polar axis (or at the centre): β is ±π/2 or 0, as pymap3d sets it.
        beta = 0.0 if abs(z_m) <= _POLE_EPS * a else math.copysign(0.5 * math.pi, z_m)
    else:
        beta = math.atan(hue / u * z_m / hxy)  # eq. 4b
        cb, sb = math.cos(beta), math.sin(beta)
        beta += ((b * u - a * hue + e * e) * sb) / (a * hue / cb - e * e * cb)  # eq. 13
    lat = math.atan(a / b * math.tan(beta))  # eq. 4c
    lim = 0.5 * math.pi - 2.220446049250313e-16
    cos_beta = math.cos(beta)
    if beta >= lim:
        lat, cos_beta = 0.5 * math.pi, 0.0
    elif beta <= -lim:
        lat, cos_beta = -0.5 * math.pi, 0.0
    alt = math.hypot(z_m - b * math.sin(beta), hxy - a * cos_beta)  # eq. 7
    if (x_m * x_m + y_m * y_m) / (a * a) + z_m * z_m / (b * b) < 1.0:
        alt = -alt  # inside the ellipsoid
    return math.degrees(lat), math.degrees(math.atan2(y_m, x_m)), alt


def local_enu_to_ecef(
    e: float, n: float, u: float, lat_deg: float, lon_deg: float
) -> tuple[float, float, float]:
    """A vector in the local ENU frame at (lat, lon) rotated into ECEF (pymap3d's ``enu2uvw``).

    Parameters
    ----------
    e, n, u : float
        Vector components east, north, up (any unit).
    lat_deg, lon_deg : float
        Where the local frame is [deg].

    Returns
    -------
    tuple of float
        The vector's ECEF components (same unit).
    """
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    slat, clat, slon, clon = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    t = clat * u - slat * n
    return clon * t - slon * e, slon * t + clon * e, slat * u + clat * n


def offset_geodetic_deg(
    lat_deg: float, lon_deg: float, alt_m: float, e_m: float, n_m: float, u_m: float
) -> tuple[float, float, float]:
    """Move a geodetic point by an offset in its own local ENU frame (pymap3d's
    ``enu2geodetic``); a zero offset returns the point itself, exactly.

    Parameters
    ----------
    lat_deg, lon_deg, alt_m : float
        Starting point [deg, deg, m].
    e_m, n_m, u_m : float
        Offset east, north, up [m].

    Returns
    -------
    tuple of float
        The moved point (lat [deg], lon [deg], alt [m]).
    """
    if e_m == 0.0 and n_m == 0.0 and u_m == 0.0:
        return lat_deg, lon_deg, alt_m
    x0, y0, z0 = geodetic_to_ecef_m(lat_deg, lon_deg, alt_m)
    dx, dy, dz = local_enu_to_ecef(e_m, n_m, u_m, lat_deg, lon_deg)
    return ecef_to_geodetic_deg(x0 + dx, y0 + dy, z0 + dz)
