"""
Combined slip (Pacejka 2012, eqs. 4.E50-4.E67).

The weighting functions G_xa of Fx (:func:`fx`, :func:`fx_array`) and G_yk of Fy with
the kappa-induced side force SVyk (:func:`fy`, :func:`fy_array`).
"""

from math import atan, cos, sin, sqrt
from typing import NamedTuple

import numpy as np

from . import common as k
from .common import pick
from .inputs import Basic, Operating


class CombinedY(NamedTuple):
    """Combined-slip lateral force and what the aligning moment reuses."""

    Fy: float           # (4.E58) [N]
    Gyk: float          # (4.E59) [-]
    SVyk: object        # (4.E66), low speed and zeta2 applied [N]; array: None if 0
    SVyk_mz: object     # SVyk without zeta2 (MFeval's MF 5.2 Mz) [N]


_FX = pick('limits LXAL RBX1 RBX2 RBX3 RCX1 REX1 REX2 RHX1')


def fx(co, kappa: float, dfz: float, a_s: float, g_s2: float, Fx0: float) -> float:
    """Return the combined-slip Fx (float)."""
    limits, LXAL, RBX1, RBX2, RBX3, RCX1, REX1, REX2, RHX1 = co.picked[_FX]
    Exa = REX1 + REX2 * dfz                                      # (4.E56)
    if limits and Exa > 1.0:
        Exa = 1.0
    u = RBX2 * kappa
    Bxa = (RBX1 + RBX3 * g_s2) * (1.0 / sqrt(1.0 + u * u)) * LXAL   # (4.E54), cos(atan)
    u = Bxa * RHX1
    Gxa0 = cos(RCX1 * atan(u - Exa * (u - atan(u))))               # (4.E52)
    u = Bxa * (a_s + RHX1)                                       # (4.E53)
    Gxa = cos(RCX1 * atan(u - Exa * (u - atan(u)))) / Gxa0         # (4.E51)
    return Gxa * Fx0                                               # (4.E50)


_FY = pick('limits LYKA LVYKA RBY1 RBY2 RBY3 RBY4 RCY1 REY1 REY2 RHY1 RHY2 RVY1 RVY2 RVY3 '
           'RVY4 RVY5 RVY6')


def fy(co, kappa: float, Fz: float, red, dfz: float, a_s: float, g_s: float, g_s2: float,
       Fy0: float, muy: float, zeta2: float, turn: bool) -> tuple:
    """
    Return the combined-slip Fy and its parts (floats); ``turn``: turn slip given.

    ``kappa`` .. ``g_s2``: the fields of :class:`.inputs.Operating` and
    :class:`.inputs.Basic` of the same names.
    """
    (limits, LYKA, LVYKA, RBY1, RBY2, RBY3, RBY4, RCY1, REY1, REY2, RHY1, RHY2, RVY1, RVY2,
     RVY3, RVY4, RVY5, RVY6) = co.picked[_FY]
    u = RVY4 * a_s
    DVyk = muy * Fz * (RVY1 + RVY2 * dfz + RVY3 * g_s) * (1.0 / sqrt(1.0 + u * u))  # (4.E67)
    SVyk = DVyk * sin(RVY5 * atan(RVY6 * kappa)) * LVYKA           # (4.E66)
    SHyk = RHY1 + RHY2 * dfz                                       # (4.E65)
    Eyk = REY1 + REY2 * dfz                                        # (4.E64)
    if limits and Eyk > 1.0:
        Eyk = 1.0
    u = RBY2 * (a_s - RBY3)
    Byk = (RBY1 + RBY4 * g_s2) * (1.0 / sqrt(1.0 + u * u)) * LYKA   # (4.E62)
    u = Byk * SHyk
    Gyk0 = cos(RCY1 * atan(u - Eyk * (u - atan(u))))               # (4.E60)
    u = Byk * (kappa + SHyk)                                       # (4.E61)
    Gyk = cos(RCY1 * atan(u - Eyk * (u - atan(u)))) / Gyk0         # (4.E59)
    if red is not None:
        SVyk = SVyk * red
    SVyk_mz = SVyk                      # MFeval's Mz (MF 5.2) takes it without zeta2
    if turn:
        SVyk = SVyk * zeta2                                        # (4.E67) zeta2
    return Gyk * Fy0 + SVyk, Gyk, SVyk, SVyk_mz                    # CombinedY, (4.E58)


def fx_array(co, kappa, dfz, a_s, g_s2, Fx0, out):
    """Return the combined-slip Fx per element, written to ``out``."""
    Exa = co.REX1 + co.REX2 * dfz                               # (4.E56)
    if co.limits:
        Exa = np.minimum(Exa, 1.0)
    Bxa = k.inv_hypot1(co.RBX2 * kappa)                         # cos(atan(.)), (4.E54)
    Bxa *= (co.RBX1 + co.RBX3 * g_s2) * co.LXAL
    Gxa = k.mf_shape(Bxa, Exa, co.RCX1, a_s + co.RHX1, k.cos_of_double)   # (4.E53), (4.E51)
    if co.RHX1 != 0.0:
        Gxa /= k.mf_shape(Bxa, Exa, co.RCX1, co.RHX1, k.cos_of_double)      # (4.E52)
    return np.multiply(Gxa, Fx0, out=out)                       # (4.E50)


def fy_array(co, x: Operating, b: Basic, Fy0, muy, zeta2, turn) -> CombinedY:
    """
    Return the combined-slip Fy and its parts per element (see :func:`fy`).

    SVyk is None where RVY1 = RVY2 = RVY3 = 0 (DVyk = 0): Fy is then Gyk Fy0.
    """
    dfz = b.dfz
    a_s = b.a_s
    if co.RVY1 == 0.0 and co.RVY2 == 0.0 and co.RVY3 == 0.0:
        SVyk = None                                             # DVyk = 0
    else:
        DVyk = (muy * x.Fz * (co.RVY1 + co.RVY2 * dfz + co.RVY3 * b.g_s)
                * k.inv_hypot1(co.RVY4 * a_s))                  # (4.E67)
        SVyk = np.arctan(co.RVY6 * x.kappa)                     # (4.E66)
        SVyk *= 0.5 * co.RVY5
        k.sin_of_double(SVyk)
        SVyk *= DVyk
        SVyk *= co.LVYKA
    SHyk = co.RHY1 + co.RHY2 * dfz                              # (4.E65)
    Eyk = co.REY1 + co.REY2 * dfz                               # (4.E64)
    if co.limits:
        Eyk = np.minimum(Eyk, 1.0)
    Byk = k.inv_hypot1(co.RBY2 * (a_s - co.RBY3))               # (4.E62)
    Byk *= (co.RBY1 + co.RBY4 * b.g_s2) * co.LYKA
    Gyk = k.mf_shape(Byk, Eyk, co.RCY1, x.kappa + SHyk, k.cos_of_double)   # (4.E61), (4.E59)
    if co.RHY1 != 0.0 or co.RHY2 != 0.0:
        Gyk /= k.mf_shape(Byk, Eyk, co.RCY1, SHyk, k.cos_of_double)        # (4.E60)
    Fy = Gyk * Fy0                                              # (4.E58)
    SVyk_mz = SVyk                      # MFeval's Mz (MF 5.2) takes it without zeta2
    if SVyk is not None:
        if x.red is not None:
            SVyk = SVyk * x.red
        SVyk_mz = SVyk
        if turn:
            SVyk = SVyk * zeta2                                 # (4.E67) zeta2
        Fy += SVyk
    return CombinedY(Fy, Gyk, SVyk, SVyk_mz)
