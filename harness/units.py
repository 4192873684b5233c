"""Unit conversions at the edge: JSBSim's and MAVLink's units to SI, and back.

Everything inside the harness is SI (metres, seconds, radians, kilograms, newtons).
Conversions happen here and nowhere else.
"""

import math

FT_TO_M = 0.3048  # [m/ft], exact by definition
IN_TO_M = 0.0254  # [m/in], exact by definition
M_TO_FT = 1.0 / FT_TO_M
KT_TO_MPS = 1852.0 / 3600.0  # [m/s per knot], exact by definition
MPS_TO_KT = 1.0 / KT_TO_MPS
LBF_TO_N = 4.4482216152605  # [N/lbf], exact by definition
SLUG_TO_KG = 14.59390293720636  # [kg/slug]
NMI_TO_M = 1852.0  # [m/nmi]
DEG_TO_RAD = math.pi / 180.0
RAD_TO_DEG = 180.0 / math.pi
# MAVLink's integer wire units.
DEGE7_PER_DEG = 1e7  # [degE7/deg]
CDEG_PER_DEG = 100.0  # [cdeg/deg]
MM_PER_M = 1000.0  # [mm/m]
CM_PER_M = 100.0  # [cm/m]
MS_PER_S = 1000.0  # [ms/s]


def ft_to_m(x_ft: float) -> float:
    """Feet to metres."""
    return x_ft * FT_TO_M


def m_to_ft(x_m: float) -> float:
    """Metres to feet."""
    return x_m * M_TO_FT


def kt_to_mps(x_kt: float) -> float:
    """Knots to metres per second."""
    return x_kt * KT_TO_MPS


def mps_to_kt(x_mps: float) -> float:
    """Metres per second to knots."""
    return x_mps * MPS_TO_KT


def wrap_pi(angle_rad: float) -> float:
    """Wrap an angle to [-π, π) [rad]."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def wrap_2pi(angle_rad: float) -> float:
    """Wrap an angle to [0, 2π) [rad]."""
    return angle_rad % (2.0 * math.pi)
