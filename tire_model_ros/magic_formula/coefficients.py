"""
Magic Formula coefficient set compiled once per tyre.

:func:`compile_coefficients` turns a parameter mapping (a :class:`TirFile` or any
``{name: value}`` mapping in SI units) into a :class:`Coefficients` named tuple whose
fields are built by name: the parameters the steady-state model uses, the switches
of the chosen evaluation mode and a few constants derived once (so the per-call paths
do not recompute them).

Evaluation mode (``use_mode``) follows MFeval 4.3.1's three-digit ``useMode``
(``+mfeval/Solver.m``, ``parseInputs``):

* hundreds: 1 = limit checks (inputs saturated to the file's ranges, low-speed model
  active, the curvature factors E limited to <= 1), 2 = no limit checks;
* tens: 1 = TNO convention (alpha, gamma used directly), 2 = the book's alpha* =
  tan(alpha) sign(Vx) and gamma* = sin(gamma) (Pacejka 2012, eq. 4.E3-4.E4);
* units: 1 or 2, the same here: MFeval's 2 switches its turn-slip equations on, this
  package switches them on from the input (a turn slip ``phi`` given and not 0, see
  :mod:`.scalar`), so that ``phi`` None or 0 is exactly the model without turn slip.

The file's own USE_MODE (an ADAMS / MF-Tyre switch) is not the same thing and is not
interpreted; MFeval ignores it too.
"""

from collections.abc import Mapping
import math
from typing import Any, NamedTuple

from . import defaults as _defaults
from .stages.common import picked

#: Parameters of the steady-state model, in the order of the Coefficients fields.
PARAMETERS: tuple[str, ...] = (
    'LONGVL', 'VXLOW', 'UNLOADED_RADIUS', 'WIDTH', 'ASPECT_RATIO', 'RIM_RADIUS',
    'INFLPRES', 'NOMPRES', 'FNOMIN', 'VERTICAL_STIFFNESS', 'BREFF', 'DREFF', 'FREFF',
    'Q_RE0', 'Q_V1', 'Q_V2', 'Q_FZ2', 'Q_FCX', 'Q_FCY', 'PFZ1', 'BOTTOM_OFFST',
    'Q_FCY2', 'Q_CAM1', 'Q_CAM2', 'Q_CAM3', 'Q_FYS1', 'Q_FYS2', 'Q_FYS3',
    'Q_RA1', 'Q_RA2', 'Q_RB1', 'Q_RB2',
    'PRESMIN', 'PRESMAX', 'FZMIN', 'FZMAX', 'KPUMIN', 'KPUMAX', 'ALPMIN', 'ALPMAX',
    'CAMMIN', 'CAMMAX',
    'LFZO', 'LCX', 'LMUX', 'LEX', 'LKX', 'LHX', 'LVX', 'LCY', 'LMUY', 'LEY', 'LKY',
    'LHY', 'LVY', 'LTR', 'LRES', 'LXAL', 'LYKA', 'LVYKA', 'LS', 'LKYC', 'LKZC',
    'LVMX', 'LMX', 'LMY',
    'PCX1', 'PDX1', 'PDX2', 'PDX3', 'PEX1', 'PEX2', 'PEX3', 'PEX4', 'PKX1', 'PKX2',
    'PKX3', 'PHX1', 'PHX2', 'PVX1', 'PVX2', 'PPX1', 'PPX2', 'PPX3', 'PPX4',
    'RBX1', 'RBX2', 'RBX3', 'RCX1', 'REX1', 'REX2', 'RHX1',
    'QSX1', 'QSX2', 'QSX3', 'QSX4', 'QSX5', 'QSX6', 'QSX7', 'QSX8', 'QSX9', 'QSX10',
    'QSX11', 'QSX12', 'QSX13', 'QSX14', 'PPMX1',
    'PCY1', 'PDY1', 'PDY2', 'PDY3', 'PEY1', 'PEY2', 'PEY3', 'PEY4', 'PEY5',
    'PKY1', 'PKY2', 'PKY3', 'PKY4', 'PKY5', 'PKY6', 'PKY7', 'PHY1', 'PHY2', 'PHY3',
    'PVY1', 'PVY2', 'PVY3', 'PVY4', 'PPY1', 'PPY2', 'PPY3', 'PPY4', 'PPY5',
    'RBY1', 'RBY2', 'RBY3', 'RBY4', 'RCY1', 'REY1', 'REY2', 'RHY1', 'RHY2',
    'RVY1', 'RVY2', 'RVY3', 'RVY4', 'RVY5', 'RVY6',
    'QSY1', 'QSY2', 'QSY3', 'QSY4', 'QSY5', 'QSY6', 'QSY7', 'QSY8',
    'QBZ1', 'QBZ2', 'QBZ3', 'QBZ4', 'QBZ5', 'QBZ9', 'QBZ10', 'QCZ1',
    'QDZ1', 'QDZ2', 'QDZ3', 'QDZ4', 'QDZ6', 'QDZ7', 'QDZ8', 'QDZ9', 'QDZ10', 'QDZ11',
    'QEZ1', 'QEZ2', 'QEZ3', 'QEZ4', 'QEZ5', 'QHZ1', 'QHZ2', 'QHZ3', 'QHZ4',
    'PPZ1', 'PPZ2', 'SSZ1', 'SSZ2', 'SSZ3', 'SSZ4',
)

#: Parameters of turn slip (Pacejka 2012, sec. 4.3.3-4.3.4), after the derived fields.
TURN_SLIP_PARAMETERS: tuple[str, ...] = (
    'PDXP1', 'PDXP2', 'PDXP3', 'PKYP1', 'PDYP1', 'PDYP2', 'PDYP3', 'PDYP4',
    'PHYP1', 'PHYP2', 'PHYP3', 'PHYP4', 'PECP1', 'PECP2', 'QDTP1', 'QCRP1', 'QCRP2',
    'QBRP1', 'QDRP1', 'LMP',
)


class Coefficients(NamedTuple):
    """
    Compiled coefficient set of one tyre (SI units, ISO-W model axes).

    The first fields are the evaluation switches, then every model parameter by its
    .tir name, then constants derived once per tyre, last ``picked``: the values each
    scalar stage unpacks (:func:`.stages.common.pick`).  Build it with
    :func:`compile_coefficients`, never positionally (nor with ``_replace``, which would
    leave ``picked`` stale).
    """

    mf52: bool            # FITTYP 5, 6, 21: MF 5.2 / PAC2002 equations
    mf62: bool            # FITTYP 62: MF 6.2 loaded radius
    limits: bool          # use_mode hundreds digit 1
    alpha_star: bool      # use_mode tens digit 2
    mirror: bool          # evaluate the mirror image (left <-> right tyre)
    LONGVL: float
    VXLOW: float
    UNLOADED_RADIUS: float
    WIDTH: float
    ASPECT_RATIO: float
    RIM_RADIUS: float
    INFLPRES: float
    NOMPRES: float
    FNOMIN: float
    VERTICAL_STIFFNESS: float
    BREFF: float
    DREFF: float
    FREFF: float
    Q_RE0: float
    Q_V1: float
    Q_V2: float
    Q_FZ2: float
    Q_FCX: float
    Q_FCY: float
    PFZ1: float
    BOTTOM_OFFST: float
    Q_FCY2: float
    Q_CAM1: float
    Q_CAM2: float
    Q_CAM3: float
    Q_FYS1: float
    Q_FYS2: float
    Q_FYS3: float
    Q_RA1: float
    Q_RA2: float
    Q_RB1: float
    Q_RB2: float
    PRESMIN: float
    PRESMAX: float
    FZMIN: float
    FZMAX: float
    KPUMIN: float
    KPUMAX: float
    ALPMIN: float
    ALPMAX: float
    CAMMIN: float
    CAMMAX: float
    LFZO: float
    LCX: float
    LMUX: float
    LEX: float
    LKX: float
    LHX: float
    LVX: float
    LCY: float
    LMUY: float
    LEY: float
    LKY: float
    LHY: float
    LVY: float
    LTR: float
    LRES: float
    LXAL: float
    LYKA: float
    LVYKA: float
    LS: float
    LKYC: float
    LKZC: float
    LVMX: float
    LMX: float
    LMY: float
    PCX1: float
    PDX1: float
    PDX2: float
    PDX3: float
    PEX1: float
    PEX2: float
    PEX3: float
    PEX4: float
    PKX1: float
    PKX2: float
    PKX3: float
    PHX1: float
    PHX2: float
    PVX1: float
    PVX2: float
    PPX1: float
    PPX2: float
    PPX3: float
    PPX4: float
    RBX1: float
    RBX2: float
    RBX3: float
    RCX1: float
    REX1: float
    REX2: float
    RHX1: float
    QSX1: float
    QSX2: float
    QSX3: float
    QSX4: float
    QSX5: float
    QSX6: float
    QSX7: float
    QSX8: float
    QSX9: float
    QSX10: float
    QSX11: float
    QSX12: float
    QSX13: float
    QSX14: float
    PPMX1: float
    PCY1: float
    PDY1: float
    PDY2: float
    PDY3: float
    PEY1: float
    PEY2: float
    PEY3: float
    PEY4: float
    PEY5: float
    PKY1: float
    PKY2: float
    PKY3: float
    PKY4: float
    PKY5: float
    PKY6: float
    PKY7: float
    PHY1: float
    PHY2: float
    PHY3: float
    PVY1: float
    PVY2: float
    PVY3: float
    PVY4: float
    PPY1: float
    PPY2: float
    PPY3: float
    PPY4: float
    PPY5: float
    RBY1: float
    RBY2: float
    RBY3: float
    RBY4: float
    RCY1: float
    REY1: float
    REY2: float
    RHY1: float
    RHY2: float
    RVY1: float
    RVY2: float
    RVY3: float
    RVY4: float
    RVY5: float
    RVY6: float
    QSY1: float
    QSY2: float
    QSY3: float
    QSY4: float
    QSY5: float
    QSY6: float
    QSY7: float
    QSY8: float
    QBZ1: float
    QBZ2: float
    QBZ3: float
    QBZ4: float
    QBZ5: float
    QBZ9: float
    QBZ10: float
    QCZ1: float
    QDZ1: float
    QDZ2: float
    QDZ3: float
    QDZ4: float
    QDZ6: float
    QDZ7: float
    QDZ8: float
    QDZ9: float
    QDZ10: float
    QDZ11: float
    QEZ1: float
    QEZ2: float
    QEZ3: float
    QEZ4: float
    QEZ5: float
    QHZ1: float
    QHZ2: float
    QHZ3: float
    QHZ4: float
    PPZ1: float
    PPZ2: float
    SSZ1: float
    SSZ2: float
    SSZ3: float
    SSZ4: float
    # derived once per tyre
    fz0p: float           # Fz0' = LFZO FNOMIN (4.E1)
    q_fz1: float          # Q_FZ1 from VERTICAL_STIFFNESS (MF 6.1 manual / paper eq. 4)
    q_a1: float           # MF 5.2 contact length, square-root term (MFeval's fit if 0)
    q_a2: float           # MF 5.2 contact length, linear term
    rtw: float            # MF 6.2 reference tread width (1.075 - 0.5 AR) WIDTH
    fz_tol: float         # MF 6.2 loaded-radius tolerance FNOMIN 1e-6 [N]
    # turn slip (TURN_SLIP_PARAMETERS)
    PDXP1: float
    PDXP2: float
    PDXP3: float
    PKYP1: float
    PDYP1: float
    PDYP2: float
    PDYP3: float
    PDYP4: float
    PHYP1: float
    PHYP2: float
    PHYP3: float
    PHYP4: float
    PECP1: float
    PECP2: float
    QDTP1: float
    QCRP1: float
    QCRP2: float
    QBRP1: float
    QDRP1: float
    LMP: float
    picked: tuple = ()    # each scalar stage's coefficients, derived (stages.common.pick)


def parse_use_mode(use_mode: Any) -> tuple[bool, bool]:
    """
    Return ``(limits, alpha_star)`` of an MFeval three-digit use mode.

    Raises ValueError (one line naming the digit) unless the hundreds and tens digits are
    1 or 2 and the units digit 1 or 2 (turn slip is switched by its input, not the mode).
    """
    try:
        mode = int(use_mode)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f'use mode {use_mode!r} is not an integer') from None
    if mode != use_mode or not 100 <= mode <= 999:
        raise ValueError(f'use mode {use_mode!r} must have exactly 3 digits (MFeval useMode)')
    hundreds, tens, units = mode // 100, (mode // 10) % 10, mode % 10
    if hundreds not in (1, 2):
        raise ValueError(f'use mode {mode}: the hundreds digit must be 1 (limits and the '
                         'low-speed model) or 2 (neither)')
    if tens not in (1, 2):
        raise ValueError(f'use mode {mode}: the tens digit must be 1 (alpha, gamma as given) '
                         'or 2 (tan(alpha), sin(gamma))')
    if units not in (1, 2):
        raise ValueError(f'use mode {mode}: the units digit must be 1 or 2 (turn slip '
                         'applies where a turn slip phi is given, in either)')
    return hundreds == 1, tens == 2


def compile_coefficients(values: Mapping[str, Any], *, use_mode: int = 111,
                         mirror: bool = False) -> Coefficients:
    """
    Build the coefficient set of one tyre by name, from a checked set.

    ``values`` maps .tir names to SI values (:meth:`.model.MagicFormulaModel.tir_values`
    gives them from the schema's values; a name not given takes its default of
    :mod:`.defaults`). ``FITTYP`` selects the version (5, 6, 21 = MF 5.2, 61 = MF 6.1,
    62 = MF 6.2; missing = MF 6.1 equations, as MFeval). ``use_mode`` is MFeval's
    three-digit mode (module docstring); ``mirror`` evaluates the mirror image of the
    tyre (slip angle, inclination, lateral force, overturning and aligning moments
    change sign): a tyre described for one side, mounted on the other. MFeval never
    mirrors. The set must have passed :func:`.validation.problems` (no refused problem):
    this builds, it does not check.
    """
    limits, alpha_star = parse_use_mode(use_mode)

    def get(name: str) -> float:
        value = values.get(name)
        return float(_defaults.default(name) if value is None else value)

    fittyp = int(get('FITTYP')) if values.get('FITTYP') is not None else 61
    fields = {name: get(name) for name in PARAMETERS}
    r0 = fields['UNLOADED_RADIUS']
    fz0 = fields['FNOMIN']
    cz0 = fields['VERTICAL_STIFFNESS']
    disc = (cz0 * r0 / fz0) ** 2 - 4.0 * fields['Q_FZ2']
    q_a1 = get('Q_A1')
    q_a2 = get('Q_A2')
    if q_a1 == 0.0 and q_a2 == 0.0:
        # MFeval's fit of Q_A1, Q_A2 to R0 Cz0 / Fz0 when an MF 5.2 file has neither.
        y = math.log10(r0 * (cz0 / fz0))
        q_a1 = -0.0388 * y ** 3 + 0.2509 * y ** 2 + -0.6283 * y + 0.6279
        q_a2 = 1.693 * q_a1 ** 2
    co = Coefficients(
        mf52=fittyp in (5, 6, 21),
        mf62=fittyp == 62,
        limits=limits,
        alpha_star=alpha_star,
        mirror=bool(mirror),
        fz0p=fields['LFZO'] * fz0,
        q_fz1=math.sqrt(disc) if disc >= 0.0 else math.nan,
        q_a1=q_a1,
        q_a2=q_a2,
        rtw=(1.075 - 0.5 * fields['ASPECT_RATIO']) * fields['WIDTH'],
        fz_tol=fz0 * 1e-6,
        **fields,
        **{name: get(name) for name in TURN_SLIP_PARAMETERS},
    )
    return co._replace(picked=picked(co))
