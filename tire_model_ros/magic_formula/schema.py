"""
The parameters of the Magic Formula model: one ``tire.*`` field per coefficient.

Each coefficient of the steady-state model (:data:`.coefficients.PARAMETERS`) is a field
under its ``.tir`` name (``tire.PDY1``, ``tire.FNOMIN``), in SI units and with the default
MFeval 4.3.1's reader starts from (:mod:`.defaults`), except the three that every model
shares as common fields: ``UNLOADED_RADIUS``, ``VERTICAL_STIFFNESS`` and
``VERTICAL_DAMPING`` are ``geometry.unloaded_radius``, ``geometry.vertical_stiffness`` and
``geometry.vertical_damping`` (:mod:`tire_model_ros.core.common_parameters`), so that the
wheel-state path and the Magic Formula read one value.

Every field has a finite range, generous (it holds every published file we know, with a
margin of orders of magnitude) but bounded, so that a runtime change of a coefficient
(``ros2 param set``) is checked by its field, and so that no accepted value can overflow
a law; the rules across coefficients are :mod:`.validation`'s.

Besides the coefficients: ``FITTYP`` (the version: 5, 6, 21 = MF 5.2 / PAC2002, 61 = MF
6.1, 62 = MF 6.2), ``evaluation_mode`` (MFeval's three-digit ``useMode``, see
:mod:`.coefficients`), ``mirror`` (evaluate the mirror image of the tyre on every
wheel), ``TYRESIDE`` (the side the file describes: a wheel of the other side mounts the
mirror image, :meth:`.model.MagicFormulaModel.mounted_changes`) and what the reader
found: ``file.defaulted`` (coefficients the file did not set) and ``file.notes`` (what it
tolerated, unknown keys with a did-you-mean).

The common ``rolling_resistance.*`` fields must stay 0 for a Magic Formula tire: it has
its own rolling-resistance moment (QSY1-QSY8), which the common law would count twice.
"""

from __future__ import annotations

import math

from . import defaults
from .carcass import BOUNDS as CARCASS_BOUNDS
from .carcass import CARCASS
from .coefficients import PARAMETERS, TURN_SLIP_PARAMETERS
from .units import DIMENSIONS
from ..core.common_parameters import COMMON_FIELDS
from ..core.schema import Field, Schema

#: .tir parameter -> the common field that holds it
COMMON_NAMES = {'UNLOADED_RADIUS': 'geometry.unloaded_radius',
                'VERTICAL_STIFFNESS': 'geometry.vertical_stiffness',
                'VERTICAL_DAMPING': 'geometry.vertical_damping'}
#: the versions by FITTYP code
VERSIONS = {5: '5.2', 6: '5.2', 21: '5.2', 61: '6.1', 62: '6.2'}
TYRESIDES = ('LEFT', 'RIGHT', 'SYMMETRIC', 'UNKNOWN')
#: MF 5.2 coefficients of the contact length that are not in PARAMETERS' order
EXTRA = ('Q_A1', 'Q_A2')
#: Bound of a dimensionless coefficient (published files reach about 2,000: RBY4).
GENERIC = 1e4
#: name -> (low, high, strict): the coefficients whose range is not +-GENERIC
_BOUNDS = {
    # reference quantities the laws divide by: bounded away from 0 (a physical margin)
    'LONGVL': (0.1, 1e3, False), 'VXLOW': (1e-3, 100.0, False),
    'WIDTH': (0.0, 5.0, False), 'ASPECT_RATIO': (0.0, 10.0, False),
    'RIM_RADIUS': (0.0, 2.0, False), 'BOTTOM_OFFST': (-1.0, 1.0, False),
    'INFLPRES': (1e3, 1e8, False), 'NOMPRES': (1e3, 1e8, False),
    # a pressure range whose top is below 1 kPa is no tyre's (as NOMPRES): PRESMAX = 5e-324
    # clamped every pressure to a denormal and gave NaN forces
    'PRESMIN': (0.0, 1e8, False), 'PRESMAX': (1e3, 1e8, False),
    'FNOMIN': (1.0, 1e6, False), 'FZMIN': (0.0, 1e7, False), 'FZMAX': (0.0, 1e7, True),
    'KPUMIN': (-1e3, 1e3, False), 'KPUMAX': (-1e3, 1e3, False),
    # limits of the angles (files write pi/2 rounded up: -1.5708); inputs beyond pi/2 are
    # clipped by the model's envelope first
    'ALPMIN': (-math.pi, math.pi, False), 'ALPMAX': (-math.pi, math.pi, False),
    'CAMMIN': (-math.pi, math.pi, False), 'CAMMAX': (-math.pi, math.pi, False),
    'Q_FYS1': (-1e7, 1e7, False), 'Q_FYS2': (-1e7, 1e7, False), 'Q_FYS3': (-1e7, 1e7, False),
    'Q_CAM1': (-1e6, 1e6, False), 'Q_CAM2': (-1e6, 1e6, False),
    # the free radius at speed: R_omega = R0 (Q_RE0 + Q_V1 (omega R0 / V0)^2) grows with speed
    'Q_RE0': (0.1, 10.0, False), 'Q_V1': (0.0, GENERIC, False),
    # exponents: the law raises a bounded base to them, or e to them times dfz
    'PKX3': (-10.0, 10.0, False), 'QSY7': (0.0, 5.0, False), 'QSY8': (-5.0, 5.0, False),
    'Q_FCY2': (-5.0, 5.0, False),
    # the nominal-load and friction scales divide
    'LFZO': (1e-3, 1e3, False), 'LMUX': (1e-3, 1e3, False), 'LMUY': (1e-3, 1e3, False),
}
#: what each scaling factor scales (MF-Tyre [SCALING_COEFFICIENTS])
_SCALES = {
    'LFZO': 'the nominal load', 'LCX': 'the shape factor of Fx', 'LMUX': 'the peak '
    'friction mu_x', 'LEX': 'the curvature of Fx', 'LKX': 'the slip stiffness K_xk',
    'LHX': 'the horizontal shift of Fx', 'LVX': 'the vertical shift of Fx',
    'LCY': 'the shape factor of Fy', 'LMUY': 'the peak friction mu_y',
    'LEY': 'the curvature of Fy', 'LKY': 'the cornering stiffness K_ya',
    'LHY': 'the horizontal shift of Fy', 'LVY': 'the vertical shift of Fy',
    'LTR': 'the pneumatic trail', 'LRES': 'the residual torque', 'LXAL': 'the slip-angle '
    'influence on Fx', 'LYKA': 'the slip-ratio influence on Fy', 'LVYKA': 'the slip-ratio '
    'induced Fy', 'LS': 'the moment arm of Fx', 'LKYC': 'the camber stiffness',
    'LKZC': 'the camber moment stiffness', 'LVMX': 'the vertical shift of Mx',
    'LMX': 'the overturning moment', 'LMY': 'the rolling-resistance moment',
    'LMP': 'the parking (turn-slip) moment (4.95)',
}
#: what the physical parameters are
_PHYSICAL = {
    'LONGVL': 'reference speed V0', 'VXLOW': 'speed below which the low-speed model acts',
    'WIDTH': 'nominal section width', 'ASPECT_RATIO': 'nominal aspect ratio',
    'RIM_RADIUS': 'rim radius', 'BOTTOM_OFFST': 'offset of the bottoming radius from the '
    'rim', 'INFLPRES': 'inflation pressure (the operating point when none is given)',
    'NOMPRES': 'nominal pressure p0 of the pressure laws', 'FNOMIN': 'nominal load Fz0',
    'PRESMIN': 'lowest pressure of the limits', 'PRESMAX': 'highest pressure of the limits',
    'FZMIN': 'lowest load of the limits (the aligning moment, Mx and My below it)',
    'FZMAX': 'highest load of the limits (and of the load range)',
    'KPUMIN': 'lowest slip ratio of the limits (ISO-W: negative braking)',
    'KPUMAX': 'highest slip ratio of the limits (ISO-W)', 'ALPMIN': 'lowest slip angle '
    'of the limits (ISO-W)', 'ALPMAX': 'highest slip angle of the limits (ISO-W)',
    'CAMMIN': 'lowest inclination of the limits', 'CAMMAX': 'highest inclination of the '
    'limits', 'BREFF': 'B of the effective rolling radius', 'DREFF': 'D of the effective '
    'rolling radius', 'FREFF': 'F of the effective rolling radius',
    'Q_RE0': 'ratio of the free radius at speed to R0', 'Q_V1': 'speed growth of the free '
    'radius', 'Q_V2': 'speed stiffening of the vertical law', 'Q_FZ2': 'quadratic '
    'coefficient of the load-deflection law', 'Q_FCX': 'Fx influence on the vertical law',
    'Q_FCY': 'Fy influence on the vertical law', 'PFZ1': 'pressure influence on the '
    'vertical stiffness', 'Q_FCY2': 'MF 6.2: deflection exponent of the Fy influence',
    'Q_CAM1': 'MF 6.2: camber influence on the loaded radius, linear',
    'Q_CAM2': 'MF 6.2: camber influence on the loaded radius, quadratic',
    'Q_CAM3': 'MF 6.2: camber influence on the free deflection', 'Q_FYS1': 'MF 6.2: '
    'camber-induced Fy of the vertical law, constant', 'Q_FYS2': 'MF 6.2: its linear term',
    'Q_FYS3': 'MF 6.2: its quadratic term', 'Q_RA1': 'contact length, square-root term',
    'Q_RA2': 'contact length, linear term', 'Q_RB1': 'contact width, cube-root term',
    'Q_RB2': 'contact width, linear term', 'Q_A1': 'MF 5.2 contact length, square-root '
    'term (0 with Q_A2 = 0: fitted from R0 Cz / Fz0, as MFeval)', 'Q_A2': 'MF 5.2 contact '
    'length, linear term',
}
#: coefficient families by their letters: (prefix, suffix) -> what they describe
_FAMILIES = (
    ('PPMX', '', 'pressure influence on the overturning moment Mx'),
    ('QSX', '', 'overturning moment Mx (MF-Tyre 6.1 equation manual)'),
    ('QSY', '', 'rolling-resistance moment My (paper A48)'),
    ('SSZ', '', 'moment arm of Fx in the aligning moment (A56)'),
    ('PDXP', '', 'turn slip: peak Fx reduction zeta1 (4.105, 4.106)'),
    ('PKYP', '', 'turn slip: cornering stiffness reduction zeta3 (4.79)'),
    ('PDYP', '', 'turn slip: peak Fy reduction zeta2 (4.77, 4.78)'),
    ('PHYP', '', 'turn slip: lateral shift SHyp of Fy (4.80-4.88)'),
    ('PECP', '', 'turn slip: camber reduction factor epsilon_gamma (4.90)'),
    ('QDTP', '', 'turn slip: pneumatic trail reduction zeta5 (4.91)'),
    ('QBRP', '', 'turn slip: residual torque reduction zeta6 (4.102)'),
    ('QCRP', '', 'turn slip: parking moment Mzp_inf (4.95) and Mzp90 (4.103)'),
    ('QDRP', '', 'turn slip: peak of the spin moment Drp (4.94, 4.96)'),
    ('PP', 'X', 'pressure influence on Fx (4.E13, 4.E15)'),
    ('PP', 'Y', 'pressure influence on Fy (4.E23, 4.E25, 4.E30)'),
    ('PP', 'Z', 'pressure influence on the aligning moment (A60, 4.E47)'),
    ('P', 'X', 'longitudinal force, pure slip (4.E9-4.E18)'),
    ('R', 'X', 'longitudinal force, combined slip (4.E50-4.E57)'),
    ('P', 'Y', 'lateral force, pure slip (4.E19-4.E30)'),
    ('R', 'Y', 'lateral force, combined slip (4.E58-4.E67)'),
    ('Q', 'Z', 'aligning moment (4.E31-4.E49, A58, A60)'),
)


def _unit(name: str) -> str:
    dims = DIMENSIONS.get(name)
    if dims is None:
        return 'rad' if name[:3] in ('ALP', 'CAM') else ''
    parts = []
    for symbol, power in zip(('m', 'N', 'kg', 's', 'Pa'), dims):
        if power:
            parts.append(symbol if power == 1 else f'{symbol}^{power}')
    return ' '.join(parts)


def _describe(name: str) -> str:
    if name in _PHYSICAL:
        what = _PHYSICAL[name]
    elif name in _SCALES:
        what = f'scaling factor of {_SCALES[name]}'
    else:
        stem = name.rstrip('0123456789')
        what = next((text for prefix, suffix, text in _FAMILIES
                     if stem.startswith(prefix) and stem.endswith(suffix)), 'coefficient')
    unit = _unit(name)
    return f'{name}: {what} [{unit or "-"}] (ISO-W axes, as the .tir file).'


def coefficient_field(name: str) -> Field:
    """Return the field of one Magic Formula coefficient (its .tir name, SI units)."""
    default_bounds = CARCASS_BOUNDS.get(name, (-GENERIC, GENERIC, False))
    low, high, strict = _BOUNDS.get(name, default_bounds)
    return Field(name, 'float', float(defaults.default(name)), _describe(name),
                 unit=_unit(name), low=low, high=high, strict=strict)


#: the coefficients that are fields under their own name (the carcass: :mod:`.carcass`)
OWN = tuple(n for n in PARAMETERS + EXTRA + TURN_SLIP_PARAMETERS + CARCASS
            if n not in COMMON_NAMES)


def _fields() -> list[Field]:
    fields = [
        Field('name', 'str', 'unnamed', 'Tire name (informational).'),
        Field('source', 'str', '', 'Where the parameters come from: the .tir file read '
              '(informational).'),
        Field('FITTYP', 'int', 61, 'Magic Formula version: 5, 6, 21 = MF 5.2 / PAC2002, '
              '61 = MF 6.1, 62 = MF 6.2.', low=5, high=62),
        Field('evaluation_mode', 'int', 111,
              "MFeval's useMode: hundreds 1 = the file's limits and the low-speed model, "
              '2 = neither; tens 1 = alpha and gamma as given, 2 = tan(alpha) and '
              'sin(gamma); units 1 or 2, the same: turn slip applies where a turn slip is '
              'given (evaluate(..., turn_slip=phi), the node from the wheel state).',
              low=111, high=222),
        Field('mirror', 'bool', False,
              'Evaluate the mirror image of the tyre (Fy, Mx, Mz and their slip angle and '
              'inclination mirrored) on every wheel: overrides the mirroring by '
              'TYRESIDE.'),
        Field('TYRESIDE', 'choice', 'LEFT',
              'The side the file describes: on a wheel of the other side the tyre is '
              'mirrored, as MF-Tyre and Adams mount it (SYMMETRIC, UNKNOWN: never; '
              'evaluate() and MFeval: the tyre as the file describes it).',
              choices=TYRESIDES),
        Field('file.defaulted', 'strings', (),
              'Coefficients the .tir file did not set, which took the MFeval 4.3.1 '
              'defaults (informational).'),
        Field('file.notes', 'strings', (),
              'What the .tir reader tolerated: unknown keys (with a did-you-mean), an '
              'assumed FITTYP, the file USE_MODE (informational).'),
    ]
    fields += [coefficient_field(name) for name in OWN]
    common = []
    for field in COMMON_FIELDS:
        tir = next((t for t, c in COMMON_NAMES.items() if c == field.name), None)
        if tir is not None:  # the Magic Formula's default and its own description
            field = Field(field.name, field.kind, float(defaults.default(tir)),
                          f'{field.description} The .tir {tir}.', unit=field.unit,
                          low=field.low, high=field.high)
        common.append(field)
    return fields + common


SCHEMA = Schema(_fields(), prefix='tire.')
