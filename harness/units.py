"""Unit conversions at the edge: JSBSim's and MAVLink's units to SI, and back.

Everything inside the harness is SI (metres, seconds, radians, kilograms, newtons).
Conversions happen here and nowhere else.
"""

import math

# Angle wrapping lives in harness.geometry; these names stay importable from here.

FT_TO_M = 0.3048  # [m/ft], exact by definition
IN_TO_M = 0.0254  # [m/in], exact by definition
M_TO_FT = 1.0 / FT_TO_M
KT_TO_MPS = 1852.0 / 3600.0  # [m/s per knot], exact by definition
MPS_TO_KT = 1.0 / KT_TO_MPS
LBF_TO_N = 4.4482216152605  # [N/lbf], exact by definition
SLUG_TO_KG = 14.59390293720636  # [kg/slug]
SLUG_FT3_TO_KG_M3 = SLUG_TO_KG / FT_TO_M**3  # [kg/m³ per slug/ft³]
NMI_TO_M = 1852.0  # [m/nmi]
DEG_TO_RAD = math.pi / 180.0
RAD_TO_DEG = 180.0 / math.pi
# MAVLink's integer wire units.
DEGE7_PER_DEG = 1e7  # [degE7/deg]
CDEG_PER_DEG = 100.0  # [cdeg/deg]
MM_PER_M = 1000.0  # [mm/m]
CM_PER_M = 100.0  # [cm/m]
MS_PER_S = 1000.0  # [ms/s]
G_MPS2 = 9.80665  # [m/s²] standard gravity (ISO 80000-3), the one g of the harness
