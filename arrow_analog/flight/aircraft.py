"""Sheet 1 of report 70/Sim/14: the aircraft and sea-level constants.

>>> round(SHEET_NOTES["S c^2 a0 rho0 / 4 Iy"], 3), PRINTED_NOTES["S c^2 a0 rho0 / 4 Iy"]
(1.91, 1.907)
"""
from __future__ import annotations

#: (a) Aircraft, as sheet 1 prints them (slug, ft, lb)
S = 1225.0          # wing area, ft²
B = 50.0            # span, ft
CBAR = 30.22        # mean aerodynamic chord, ft
WEIGHT = 55000.0    # lb
MASS = 1710.0       # slugs
IX = 75200.0        # slug ft²
IY = 389000.0
IZ = 453000.0
IXZ = 11200.0

#: (b) Sea level
A0 = 1116.0         # speed of sound, ft/s
RHO0 = 0.00238      # slug/ft³
P0 = 2116.0         # lb/ft²
GAMMA = 1.40
G = 32.2            # ft/s²: 55,000 lb / 1710 slug = 32.16; the report's g is not printed

ENGINES = 2         # the thrust cards tabulate one engine (12,988 lb military at sea level)
DEG = 57.3          # the report's degrees per radian

#: the constants written on the circuit sheets, recomputed from the above
SHEET_NOTES = {
    "S c^2 a0 rho0 / 4 Iy": S * CBAR**2 * A0 * RHO0 / (4 * IY),
    "S b^2 a0 rho0 / 4 Iz": S * B**2 * A0 * RHO0 / (4 * IZ),
    "S P0 gamma b / 2 Iz": S * P0 * GAMMA * B / (2 * IZ),
    "S P0 gamma c / 2 Iy": S * P0 * GAMMA * CBAR / (2 * IY),
}

#: the same constants as the sheets print them: the settings the machine was patched with
PRINTED_NOTES = {
    "S c^2 a0 rho0 / 4 Iy": 1.907,
    "S b^2 a0 rho0 / 4 Iz": 4.485,
    "S P0 gamma b / 2 Iz": 200.25,
    "S P0 gamma c / 2 Iy": 140.78,
}
