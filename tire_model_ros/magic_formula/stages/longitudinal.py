"""
Pure longitudinal slip (Pacejka 2012, eqs. 4.E9-4.E18).

The float form :func:`fx0` beside the array form :func:`fx0_array`: Fx0 (reversed
with Vx < 0, as MFeval), the peak friction mu_x and the slip stiffness K_xk.
"""

from math import atan, exp, sin
from typing import NamedTuple

import numpy as np

from . import common as k
from . import turn_slip
from .common import EPSILON, pick
from .inputs import Basic, Operating

EXP_LIMIT = 100.0       # largest exponent PKX3 dfz of K_xk (4.E15)


class Longitudinal(NamedTuple):
    """Pure longitudinal slip."""

    Fx0: float          # (4.E9) [N]
    mux: float          # (4.E13) [-]
    Kxk: float          # (4.E15) [N]


_FX0 = pick('limits LCX LEX LKX LHX LVX PCX1 PDX1 PDX2 PDX3 PEX1 PEX2 PEX3 PEX4 PKX1 PKX2 '
            'PKX3 PHX1 PHX2 PVX1 PVX2 PPX1 PPX2 PPX3 PPX4')


def fx0(co, kappa: float, Fz: float, red, dpi: float, dfz: float, dpi2: float,
        dfz2: float, LMUX_s: float, reverse: bool, gamma2: float, spin) -> tuple:
    """
    Return Fx0, mu_x and K_xk (floats); ``spin`` None without turn slip.

    ``kappa`` .. ``gamma2``: the fields of :class:`.inputs.Operating` and
    :class:`.inputs.Basic` of the same names.
    """
    (limits, LCX, LEX, LKX, LHX, LVX, PCX1, PDX1, PDX2, PDX3, PEX1, PEX2, PEX3, PEX4, PKX1,
     PKX2, PKX3, PHX1, PHX2, PVX1, PVX2, PPX1, PPX2, PPX3, PPX4) = co.picked[_FX0]
    Cx = PCX1 * LCX                                                # (4.E11)
    mux = ((PDX1 + PDX2 * dfz) * (1.0 + PPX3 * dpi + PPX4 * dpi2)
           * (1.0 - PDX3 * gamma2) * LMUX_s)                       # (4.E13)
    if Fz == 0.0:
        mux = 0.0
    Dx = mux * Fz                                                  # (4.E12)
    if spin is not None:
        zeta1 = turn_slip.zeta1(co, kappa, dfz, spin.phi)       # (4.105), (4.106)
        Dx = Dx * zeta1
    Kxk = (Fz * (PKX1 + PKX2 * dfz)                                # (4.E15), envelope:
           * exp(PKX3 * dfz if PKX3 * dfz < EXP_LIMIT else EXP_LIMIT)  # e^100 at most
           * (1.0 + PPX1 * dpi + PPX2 * dpi2) * LKX)
    Bx = Kxk / (Cx * Dx + (EPSILON if Dx >= 0.0 else -EPSILON))    # (4.E16)
    SHx = (PHX1 + PHX2 * dfz) * LHX                                # (4.E17)
    SVx = Fz * (PVX1 + PVX2 * dfz) * LVX * LMUX_s                  # (4.E18)
    if spin is not None:
        SVx = SVx * zeta1
    if red is not None:
        SVx = SVx * red
        SHx = SHx * red
    kx = kappa + SHx                                             # (4.E10)
    Ex = ((PEX1 + PEX2 * dfz + PEX3 * dfz2)
          * (1.0 - PEX4 * (1.0 if kx > 0.0 else (-1.0 if kx < 0.0 else 0.0))) * LEX)
    if limits and Ex > 1.0:                                        # (4.E14)
        Ex = 1.0
    u = Bx * kx
    Fx0 = Dx * sin(Cx * atan(u - Ex * (u - atan(u)))) + SVx        # (4.E9)
    return -Fx0 if reverse else Fx0, mux, Kxk                      # Longitudinal


def fx0_array(co, x: Operating, b: Basic, spin, fz_zero, out) -> Longitudinal:
    """
    Return Fx0, mu_x and K_xk per element; Fx0 is written to ``out``.

    ``spin`` None without turn slip; ``fz_zero`` None, or the mask of zero loads.
    """
    dfz = b.dfz
    dpi = b.dpi
    Fz = x.Fz
    Cx = co.PCX1 * co.LCX                                       # (4.E11)
    mux = ((co.PDX1 + co.PDX2 * dfz) * ((1.0 + co.PPX3 * dpi + co.PPX4 * b.dpi2) * b.LMUX_s)
           * (1.0 - co.PDX3 * b.gamma2))                        # (4.E13)
    if fz_zero is not None:
        mux = np.where(fz_zero, 0.0, mux)
    Dx = mux * Fz                                               # (4.E12)
    if spin is not None:
        zeta1 = turn_slip.zeta1_array(co, x.kappa, dfz, spin.phi)   # (4.105), (4.106)
        Dx = Dx * zeta1
    e_kx = co.PKX3 * dfz                                        # envelope: e^100 at most
    if e_kx.max() > EXP_LIMIT:
        e_kx = np.minimum(e_kx, EXP_LIMIT)
    Kxk = (Fz * (co.PKX1 + co.PKX2 * dfz) * np.exp(e_kx)
           * ((1.0 + co.PPX1 * dpi + co.PPX2 * b.dpi2) * co.LKX))   # (4.E15)
    Bx = Kxk / k.plus_eps(Cx * Dx)                              # (4.E16)
    SHx = (co.PHX1 + co.PHX2 * dfz) * co.LHX                    # (4.E17)
    SVx = Fz * (co.PVX1 + co.PVX2 * dfz) * (co.LVX * b.LMUX_s)  # (4.E18)
    if spin is not None:
        SVx = SVx * zeta1
    if x.red is not None:
        SVx = SVx * x.red
        SHx = SHx * x.red
    kx = x.kappa + SHx                                          # (4.E10)
    Ex = (co.PEX1 + co.PEX2 * dfz + co.PEX3 * b.dfz2) * co.LEX  # (4.E14)
    if co.PEX4 != 0.0:
        Ex = Ex * (1.0 - co.PEX4 * np.sign(kx))
    if co.limits:
        Ex = np.minimum(Ex, 1.0)
    Fx0 = np.multiply(k.mf_shape(Bx, Ex, Cx, kx, k.sin_of_double), Dx, out=out)   # (4.E9)
    Fx0 += SVx
    if k.any_true(b.reverse):
        np.copyto(Fx0, -Fx0, where=b.reverse)
    return Longitudinal(Fx0, mux, Kxk)
