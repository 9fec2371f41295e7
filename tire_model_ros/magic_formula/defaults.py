"""
Default values of the tyre property file (.tir) parameters.

A Magic Formula property file may omit parameters.  MFeval 4.3.1 (Marco Furlan,
``+mfeval/readTIR.m``) starts every parameter set from a complete default set and then
overwrites what the file defines; its defaults are those of the TNO MF-Tyre 6.1
example tyre (a 205/60R15 passenger tyre, FNOMIN 4000 N, R0 0.3135 m) plus neutral
values (0 for shifts and pressure terms, 1 for every scaling factor).  Because the
conformance reference is MFeval, the same defaults are used here, so that a file
that lacks a parameter evaluates exactly as it does in MFeval.

Every entry of :data:`DEFAULTS` records where its value comes from:

* ``'MFeval 4.3.1 readTIR.m'`` -- the value MFeval's reader starts from (MF 6.1/6.2
  parameters, and the MF 5.2 extras Q_A1, Q_A2, PHY3, PTX*, PTY*, LSGKP, LSGAL).
* ``'neutral'`` -- parameters that MFeval does not define but that appear in real
  files (MF 5.2 camber scaling factors LGAX, LGAY, LGAZ, LGYR, gyroscopic QTZ1,
  MBELT): they are read and kept, the model does not use them, so 1 (scaling) or
  0 (others) is recorded as the value that leaves the model unchanged.

Units: SI (m, N, s, kg, Pa, rad), as MFeval assumes.
"""

from typing import Union

Value = Union[float, str]

_MFEVAL = 'MFeval 4.3.1 readTIR.m'
_NEUTRAL = 'neutral'

# name: (default, source).  Order follows the sections of an MF 6.1 property file.
DEFAULTS: dict[str, tuple[Value, str]] = {
    # [MDI_HEADER] / [UNITS]
    'FILE_TYPE': ('tir', _MFEVAL),
    'FILE_VERSION': (3.0, _MFEVAL),
    'FILE_FORMAT': ('ASCII', _MFEVAL),
    # [MODEL]
    'FITTYP': (0.0, _MFEVAL),
    'TYRESIDE': ('LEFT', _MFEVAL),
    'LONGVL': (16.7, _MFEVAL),
    'VXLOW': (1.0, _MFEVAL),
    'ROAD_INCREMENT': (0.01, _MFEVAL),
    'ROAD_DIRECTION': (1.0, _MFEVAL),
    'PROPERTY_FILE_FORMAT': ('USER', _MFEVAL),
    'USER_SUB_ID': (815.0, _MFEVAL),
    'N_TIRE_STATES': (4.0, _MFEVAL),
    'USE_MODE': (124.0, _MFEVAL),
    'HMAX_LOCAL': (2.5e-4, _MFEVAL),
    'TIME_SWITCH_INTEG': (0.1, _MFEVAL),
    'FUNCTION_NAME': ('default', _MFEVAL),
    'SWITCH_INTEG': (0.0, _MFEVAL),
    # [DIMENSION]
    'UNLOADED_RADIUS': (0.3135, _MFEVAL),
    'WIDTH': (0.205, _MFEVAL),
    'ASPECT_RATIO': (0.6, _MFEVAL),
    'RIM_RADIUS': (0.1905, _MFEVAL),
    'RIM_WIDTH': (0.152, _MFEVAL),
    # [OPERATING_CONDITIONS]
    'INFLPRES': (220000.0, _MFEVAL),
    'NOMPRES': (220000.0, _MFEVAL),
    # [INERTIA] (the tyre mass is called MASS in the file, MASS1 in MFeval)
    'MASS': (9.3, _MFEVAL),
    'IXX': (0.391, _MFEVAL),
    'IYY': (0.736, _MFEVAL),
    'BELT_MASS': (7.0, _MFEVAL),
    'BELT_IXX': (0.34, _MFEVAL),
    'BELT_IYY': (0.6, _MFEVAL),
    'GRAVITY': (-9.81, _MFEVAL),
    # [VERTICAL]
    'FNOMIN': (4000.0, _MFEVAL),
    'VERTICAL_STIFFNESS': (200000.0, _MFEVAL),
    'VERTICAL_DAMPING': (50.0, _MFEVAL),
    'MC_CONTOUR_A': (0.5, _MFEVAL),
    'MC_CONTOUR_B': (0.5, _MFEVAL),
    'BREFF': (8.4, _MFEVAL),
    'DREFF': (0.27, _MFEVAL),
    'FREFF': (0.07, _MFEVAL),
    'Q_RE0': (1.0, _MFEVAL),
    'Q_V1': (0.0, _MFEVAL),
    'Q_V2': (0.0, _MFEVAL),
    'Q_FZ2': (1.0e-4, _MFEVAL),
    'Q_FCX': (0.0, _MFEVAL),
    'Q_FCY': (0.0, _MFEVAL),
    'Q_CAM': (0.0, _MFEVAL),
    'PFZ1': (0.0, _MFEVAL),
    'Q_FCY2': (0.0, _MFEVAL),
    'Q_CAM1': (0.0, _MFEVAL),
    'Q_CAM2': (0.0, _MFEVAL),
    'Q_CAM3': (0.0, _MFEVAL),
    'Q_FYS1': (0.0, _MFEVAL),
    'Q_FYS2': (0.0, _MFEVAL),
    'Q_FYS3': (0.0, _MFEVAL),
    'BOTTOM_OFFST': (0.01, _MFEVAL),
    'BOTTOM_STIFF': (2000000.0, _MFEVAL),
    # [STRUCTURAL]
    'LONGITUDINAL_STIFFNESS': (300000.0, _MFEVAL),
    'LATERAL_STIFFNESS': (100000.0, _MFEVAL),
    'YAW_STIFFNESS': (5000.0, _MFEVAL),
    'FREQ_LONG': (80.0, _MFEVAL),
    'FREQ_LAT': (40.0, _MFEVAL),
    'FREQ_YAW': (50.0, _MFEVAL),
    'FREQ_WINDUP': (70.0, _MFEVAL),
    'DAMP_LONG': (0.04, _MFEVAL),
    'DAMP_LAT': (0.04, _MFEVAL),
    'DAMP_YAW': (0.04, _MFEVAL),
    'DAMP_WINDUP': (0.04, _MFEVAL),
    'DAMP_RESIDUAL': (0.002, _MFEVAL),
    'DAMP_VLOW': (0.001, _MFEVAL),
    'Q_BVX': (0.0, _MFEVAL),
    'Q_BVT': (0.0, _MFEVAL),
    'PCFX1': (0.0, _MFEVAL),
    'PCFX2': (0.0, _MFEVAL),
    'PCFX3': (0.0, _MFEVAL),
    'PCFY1': (0.0, _MFEVAL),
    'PCFY2': (0.0, _MFEVAL),
    'PCFY3': (0.0, _MFEVAL),
    'PCMZ1': (0.0, _MFEVAL),
    # [CONTACT_PATCH]
    'Q_RA1': (0.5, _MFEVAL),
    'Q_RA2': (1.0, _MFEVAL),
    'Q_RB1': (1.0, _MFEVAL),
    'Q_RB2': (-1.0, _MFEVAL),
    'ELLIPS_SHIFT': (0.8, _MFEVAL),
    'ELLIPS_LENGTH': (1.0, _MFEVAL),
    'ELLIPS_HEIGHT': (1.0, _MFEVAL),
    'ELLIPS_ORDER': (1.8, _MFEVAL),
    'ELLIPS_MAX_STEP': (0.025, _MFEVAL),
    'ELLIPS_NWIDTH': (10.0, _MFEVAL),
    'ELLIPS_NLENGTH': (10.0, _MFEVAL),
    'ENV_C1': (0.0, _MFEVAL),
    'ENV_C2': (0.0, _MFEVAL),
    'Q_A1': (0.0, _MFEVAL),
    'Q_A2': (0.0, _MFEVAL),
    # ranges
    'PRESMIN': (10000.0, _MFEVAL),
    'PRESMAX': (1000000.0, _MFEVAL),
    'FZMIN': (100.0, _MFEVAL),
    'FZMAX': (10000.0, _MFEVAL),
    'KPUMIN': (-1.5, _MFEVAL),
    'KPUMAX': (1.5, _MFEVAL),
    'ALPMIN': (-1.5, _MFEVAL),
    'ALPMAX': (1.5, _MFEVAL),
    'CAMMIN': (-0.175, _MFEVAL),
    'CAMMAX': (0.175, _MFEVAL),
    # [SCALING_COEFFICIENTS]
    'LFZO': (1.0, _MFEVAL),
    'LCX': (1.0, _MFEVAL),
    'LMUX': (1.0, _MFEVAL),
    'LEX': (1.0, _MFEVAL),
    'LKX': (1.0, _MFEVAL),
    'LHX': (1.0, _MFEVAL),
    'LVX': (1.0, _MFEVAL),
    'LCY': (1.0, _MFEVAL),
    'LMUY': (1.0, _MFEVAL),
    'LEY': (1.0, _MFEVAL),
    'LKY': (1.0, _MFEVAL),
    'LHY': (1.0, _MFEVAL),
    'LVY': (1.0, _MFEVAL),
    'LTR': (1.0, _MFEVAL),
    'LRES': (1.0, _MFEVAL),
    'LXAL': (1.0, _MFEVAL),
    'LYKA': (1.0, _MFEVAL),
    'LVYKA': (1.0, _MFEVAL),
    'LS': (1.0, _MFEVAL),
    'LKYC': (1.0, _MFEVAL),
    'LKZC': (1.0, _MFEVAL),
    'LVMX': (1.0, _MFEVAL),
    'LMX': (1.0, _MFEVAL),
    'LMY': (1.0, _MFEVAL),
    'LMP': (1.0, _MFEVAL),
    'LSGKP': (1.0, _MFEVAL),
    'LSGAL': (1.0, _MFEVAL),
    'LGAX': (1.0, _NEUTRAL),
    'LGAY': (1.0, _NEUTRAL),
    'LGAZ': (1.0, _NEUTRAL),
    'LGYR': (1.0, _NEUTRAL),
    # [LONGITUDINAL_COEFFICIENTS]
    'PCX1': (1.65, _MFEVAL),
    'PDX1': (1.3, _MFEVAL),
    'PDX2': (-0.15, _MFEVAL),
    'PDX3': (0.0, _MFEVAL),
    'PEX1': (0.0, _MFEVAL),
    'PEX2': (0.0, _MFEVAL),
    'PEX3': (0.0, _MFEVAL),
    'PEX4': (0.0, _MFEVAL),
    'PKX1': (20.0, _MFEVAL),
    'PKX2': (0.0, _MFEVAL),
    'PKX3': (0.0, _MFEVAL),
    'PHX1': (0.0, _MFEVAL),
    'PHX2': (0.0, _MFEVAL),
    'PVX1': (0.0, _MFEVAL),
    'PVX2': (0.0, _MFEVAL),
    'PPX1': (0.0, _MFEVAL),
    'PPX2': (0.0, _MFEVAL),
    'PPX3': (0.0, _MFEVAL),
    'PPX4': (0.0, _MFEVAL),
    'RBX1': (20.0, _MFEVAL),
    'RBX2': (15.0, _MFEVAL),
    'RBX3': (0.0, _MFEVAL),
    'RCX1': (1.0, _MFEVAL),
    'REX1': (0.0, _MFEVAL),
    'REX2': (0.0, _MFEVAL),
    'RHX1': (0.0, _MFEVAL),
    'PTX1': (0.0, _MFEVAL),
    'PTX2': (0.0, _MFEVAL),
    'PTX3': (0.0, _MFEVAL),
    # [OVERTURNING_COEFFICIENTS]
    'QSX1': (0.0, _MFEVAL),
    'QSX2': (0.0, _MFEVAL),
    'QSX3': (0.0, _MFEVAL),
    'QSX4': (5.0, _MFEVAL),
    'QSX5': (1.0, _MFEVAL),
    'QSX6': (10.0, _MFEVAL),
    'QSX7': (0.0, _MFEVAL),
    'QSX8': (0.0, _MFEVAL),
    'QSX9': (0.4, _MFEVAL),
    'QSX10': (0.0, _MFEVAL),
    'QSX11': (5.0, _MFEVAL),
    'QSX12': (0.0, _MFEVAL),
    'QSX13': (0.0, _MFEVAL),
    'QSX14': (0.0, _MFEVAL),
    'PPMX1': (0.0, _MFEVAL),
    # [LATERAL_COEFFICIENTS]
    'PCY1': (1.3, _MFEVAL),
    'PDY1': (1.1, _MFEVAL),
    'PDY2': (-0.15, _MFEVAL),
    'PDY3': (0.0, _MFEVAL),
    'PEY1': (0.0, _MFEVAL),
    'PEY2': (0.0, _MFEVAL),
    'PEY3': (0.0, _MFEVAL),
    'PEY4': (0.0, _MFEVAL),
    'PEY5': (0.0, _MFEVAL),
    'PKY1': (-20.0, _MFEVAL),
    'PKY2': (1.0, _MFEVAL),
    'PKY3': (0.0, _MFEVAL),
    'PKY4': (2.0, _MFEVAL),
    'PKY5': (0.0, _MFEVAL),
    'PKY6': (-1.0, _MFEVAL),
    'PKY7': (0.0, _MFEVAL),
    'PHY1': (0.0, _MFEVAL),
    'PHY2': (0.0, _MFEVAL),
    'PHY3': (0.0, _MFEVAL),
    'PVY1': (0.0, _MFEVAL),
    'PVY2': (0.0, _MFEVAL),
    'PVY3': (0.0, _MFEVAL),
    'PVY4': (0.0, _MFEVAL),
    'PPY1': (0.0, _MFEVAL),
    'PPY2': (0.0, _MFEVAL),
    'PPY3': (0.0, _MFEVAL),
    'PPY4': (0.0, _MFEVAL),
    'PPY5': (0.0, _MFEVAL),
    'RBY1': (10.0, _MFEVAL),
    'RBY2': (10.0, _MFEVAL),
    'RBY3': (0.0, _MFEVAL),
    'RBY4': (0.0, _MFEVAL),
    'RCY1': (1.0, _MFEVAL),
    'REY1': (0.0, _MFEVAL),
    'REY2': (0.0, _MFEVAL),
    'RHY1': (0.0, _MFEVAL),
    'RHY2': (0.0, _MFEVAL),
    'RVY1': (0.0, _MFEVAL),
    'RVY2': (0.0, _MFEVAL),
    'RVY3': (0.0, _MFEVAL),
    'RVY4': (20.0, _MFEVAL),
    'RVY5': (2.0, _MFEVAL),
    'RVY6': (10.0, _MFEVAL),
    'PTY1': (0.0, _MFEVAL),
    'PTY2': (0.0, _MFEVAL),
    # [ROLLING_COEFFICIENTS]
    'QSY1': (0.01, _MFEVAL),
    'QSY2': (0.0, _MFEVAL),
    'QSY3': (4.0e-4, _MFEVAL),
    'QSY4': (4.0e-5, _MFEVAL),
    'QSY5': (0.0, _MFEVAL),
    'QSY6': (0.0, _MFEVAL),
    'QSY7': (0.85, _MFEVAL),
    'QSY8': (-0.4, _MFEVAL),
    # [ALIGNING_COEFFICIENTS]
    'QBZ1': (10.0, _MFEVAL),
    'QBZ2': (0.0, _MFEVAL),
    'QBZ3': (0.0, _MFEVAL),
    'QBZ4': (0.0, _MFEVAL),
    'QBZ5': (0.0, _MFEVAL),
    'QBZ9': (10.0, _MFEVAL),
    'QBZ10': (0.0, _MFEVAL),
    'QCZ1': (1.1, _MFEVAL),
    'QDZ1': (0.12, _MFEVAL),
    'QDZ2': (0.0, _MFEVAL),
    'QDZ3': (0.0, _MFEVAL),
    'QDZ4': (0.0, _MFEVAL),
    'QDZ6': (0.0, _MFEVAL),
    'QDZ7': (0.0, _MFEVAL),
    'QDZ8': (-0.05, _MFEVAL),
    'QDZ9': (0.0, _MFEVAL),
    'QDZ10': (0.0, _MFEVAL),
    'QDZ11': (0.0, _MFEVAL),
    'QEZ1': (0.0, _MFEVAL),
    'QEZ2': (0.0, _MFEVAL),
    'QEZ3': (0.0, _MFEVAL),
    'QEZ4': (0.0, _MFEVAL),
    'QEZ5': (0.0, _MFEVAL),
    'QHZ1': (0.0, _MFEVAL),
    'QHZ2': (0.0, _MFEVAL),
    'QHZ3': (0.0, _MFEVAL),
    'QHZ4': (0.0, _MFEVAL),
    'PPZ1': (0.0, _MFEVAL),
    'PPZ2': (0.0, _MFEVAL),
    'SSZ1': (0.0, _MFEVAL),
    'SSZ2': (0.0, _MFEVAL),
    'SSZ3': (0.0, _MFEVAL),
    'SSZ4': (0.0, _MFEVAL),
    'QTZ1': (0.0, _NEUTRAL),
    'MBELT': (0.0, _NEUTRAL),
    # [TURNSLIP_COEFFICIENTS] (read and kept; turn slip is not evaluated)
    'PDXP1': (0.4, _MFEVAL),
    'PDXP2': (0.0, _MFEVAL),
    'PDXP3': (0.0, _MFEVAL),
    'PKYP1': (1.0, _MFEVAL),
    'PDYP1': (0.4, _MFEVAL),
    'PDYP2': (0.0, _MFEVAL),
    'PDYP3': (0.0, _MFEVAL),
    'PDYP4': (0.0, _MFEVAL),
    'PHYP1': (1.0, _MFEVAL),
    'PHYP2': (0.15, _MFEVAL),
    'PHYP3': (0.0, _MFEVAL),
    'PHYP4': (-4.0, _MFEVAL),
    'PECP1': (0.5, _MFEVAL),
    'PECP2': (0.0, _MFEVAL),
    'QDTP1': (10.0, _MFEVAL),
    'QCRP1': (0.2, _MFEVAL),
    'QCRP2': (0.1, _MFEVAL),
    'QBRP1': (0.1, _MFEVAL),
    'QDRP1': (1.0, _MFEVAL),
}

# Keys of the [UNITS] section (their values are unit names, not parameters).
UNIT_KEYS = ('LENGTH', 'FORCE', 'ANGLE', 'MASS', 'TIME', 'PRESSURE')

# Header and bookkeeping keys that real files carry; kept, not used by the model.
OTHER_KNOWN_KEYS = (
    'FILE_TYPE', 'FILE_VERSION', 'FILE_FORMAT', 'TIRE_VERSION', 'COMMENT',
    'PROPERTY_FILE_FORMAT', 'FUNCTION_NAME', 'USER_SUB_ID', 'N_TIRE_STATES',
    'TYRESIDE', 'USE_MODE', 'FITTYP', 'MC_CONTOUR_A', 'MC_CONTOUR_B',
    # [VERTICAL] Q_FZ1 (MF 6.x) and QFZ1 (Adams): MFeval derives Q_FZ1 from
    # VERTICAL_STIFFNESS and ignores a written one; so does the model
    'Q_FZ1', 'QFZ1',
)

#: Every parameter name the reader knows (for unknown-key reports).
KNOWN_NAMES = frozenset(DEFAULTS) | frozenset(UNIT_KEYS) | frozenset(OTHER_KNOWN_KEYS)

#: Parameters that exist only from MF 6.1 on (used to recognise an MF 6.x file
#: that does not declare FITTYP).
MF6_ONLY = frozenset((
    'PPX1', 'PPX2', 'PPX3', 'PPX4', 'PPY1', 'PPY2', 'PPY3', 'PPY4', 'PPY5',
    'PPZ1', 'PPZ2', 'PPMX1', 'PKY4', 'PKY5', 'PKY6', 'PKY7', 'PEY5', 'QSX12',
    'QSX13', 'QSX14', 'QDZ10', 'QDZ11', 'QSY5', 'QSY6', 'QSY7', 'QSY8', 'PFZ1',
    'Q_RA1', 'Q_RA2', 'Q_RB1', 'Q_RB2', 'NOMPRES', 'INFLPRES',
))

#: Parameters that exist only in MF 6.2.
MF62_ONLY = frozenset((
    'Q_FCY2', 'Q_CAM1', 'Q_CAM2', 'Q_CAM3', 'Q_FYS1', 'Q_FYS2', 'Q_FYS3',
))


def default(name: str) -> Value:
    """Return the default value of parameter ``name`` (SI units); KeyError if unknown."""
    return DEFAULTS[name][0]


def source(name: str) -> str:
    """Return where the default of parameter ``name`` comes from."""
    return DEFAULTS[name][1]
