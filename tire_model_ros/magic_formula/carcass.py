"""
The ``.tir`` file's own carcass: MF 6.x overall stiffnesses, MF 5.2 relaxation lengths.

An extension of the steady-state model: what the transient-slip stage
(:mod:`tire_model_ros.transient.relaxation`) needs from a Magic Formula file, computed as MFeval
4.3.1 computes its ``Cx``, ``Cy``, ``sigmax``, ``sigmay`` outputs (checked against them,
``test/magic_formula/test_mf_carcass.py``). With ``dfz = (Fz - Fz0')/Fz0'``, ``Fz0' =
FNOMIN LFZO`` and ``dpi = (p - NOMPRES)/NOMPRES``:

* MF 6.1 / 6.2 (Besselink, Schmeitz and Pacejka, VSD 48 suppl., 2010, eq 17-19; the
  MF-Tyre 6.1 ``[STRUCTURAL]`` section)::

      Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2) (1 + PCFX3 dpi)
      Cy = LATERAL_STIFFNESS      (1 + PCFY1 dfz + PCFY2 dfz^2) (1 + PCFY3 dpi)
      sigmax = |K_xk| / Cx          sigmay = |K_ya| / Cy

* MF 5.2 (Pacejka, *Tire and Vehicle Dynamics*, 2nd ed., 2006, the PAC2002 relaxation
  lengths; the file's ``PTX1-3``, ``PTY1-2``)::

      sigmax = (PTX1 + PTX2 dfz) exp(-PTX3 dfz) LSGKP R0 Fz / Fz0'
      sigmay = PTY1 sin(2 atan(Fz / (PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 LFZO LSGAL

  and the carcass stiffnesses the transient stage uses are ``|K_xk|/sigmax``,
  ``|K_ya|/sigmay`` (at gamma = 0: the stage's carcass has no inclination).

``K_xk`` and ``K_ya`` are the model's own (its ``longitudinal_stiffness`` and
``cornering_stiffness`` results at zero slip), which the Magic Formula's
``slip_properties`` gives the stage, so that its relaxation lengths are MFeval's.
"""

from __future__ import annotations

from collections.abc import Mapping
import math
from typing import Any, NamedTuple

from .coefficients import parse_use_mode

#: The .tir parameters of the carcass (fields of the model's schema).
CARCASS = ('LONGITUDINAL_STIFFNESS', 'LATERAL_STIFFNESS', 'PCFX1', 'PCFX2', 'PCFX3',
           'PCFY1', 'PCFY2', 'PCFY3', 'PTX1', 'PTX2', 'PTX3', 'PTY1', 'PTY2', 'LSGKP',
           'LSGAL')
#: Their bounds (low, high, strict) in the schema: stiffnesses [N/m], the rest [-].
BOUNDS = {'LONGITUDINAL_STIFFNESS': (0.0, 1e9, False),
          'LATERAL_STIFFNESS': (0.0, 1e9, False)}


class Carcass(NamedTuple):
    """MFeval's carcass outputs at one operating point (SI)."""

    cx: float      #: overall longitudinal stiffness [N/m] (MF 5.2: the file's, unused)
    cy: float      #: overall lateral stiffness [N/m]
    sigmax: float  #: longitudinal relaxation length [m]
    sigmay: float  #: lateral relaxation length [m]


def _mf52(values: Mapping[str, Any]) -> bool:
    return int(values['FITTYP']) in (5, 6, 21)


def carcass(values: Mapping[str, Any], fz: float, pressure: float | None, gamma: float,
            kxk: float, kya: float) -> Carcass:
    """
    Return MFeval's ``Cx, Cy, sigmax, sigmay`` at load ``fz`` [N] and ``pressure`` [Pa].

    ``values`` are the model's schema values (a TireParameters works); ``pressure`` None
    or <= 0 is the file's INFLPRES; ``gamma`` [rad] enters MF 5.2's sigmay only; ``kxk``,
    ``kya`` the model's slip stiffnesses at this point [N], [N/rad]. With the limit checks
    on (use mode 1xx) the load is limited to FZMAX, the pressure to [PRESMIN, PRESMAX] and
    gamma to [CAMMIN, CAMMAX], as for the forces (MFeval's outputs at 5 FNOMIN are those
    at FZMAX; without it Cx was negative there).
    """
    fz0 = values['FNOMIN'] * values['LFZO']
    p = values['INFLPRES'] if pressure is None or not pressure > 0.0 else pressure
    if parse_use_mode(values['evaluation_mode'])[0]:
        # the limit checks of the forces (use mode 1xx), as MFeval applies them to its
        # carcass outputs too: Fz to FZMAX, pressure and inclination to their ranges
        fz = min(fz, values['FZMAX'])
        p = min(max(p, values['PRESMIN']), values['PRESMAX'])
        gamma = min(max(gamma, values['CAMMIN']), values['CAMMAX'])
    dfz = (fz - fz0) / fz0
    dpi = (p - values['NOMPRES']) / values['NOMPRES']
    cx = values['LONGITUDINAL_STIFFNESS'] * (
        1.0 + values['PCFX1'] * dfz + values['PCFX2'] * dfz * dfz) * (
        1.0 + values['PCFX3'] * dpi)
    cy = values['LATERAL_STIFFNESS'] * (
        1.0 + values['PCFY1'] * dfz + values['PCFY2'] * dfz * dfz) * (
        1.0 + values['PCFY3'] * dpi)
    if _mf52(values):
        r0 = values['geometry.unloaded_radius']
        sx = ((values['PTX1'] + values['PTX2'] * dfz) * math.exp(-values['PTX3'] * dfz)
              * values['LSGKP'] * r0 * fz / fz0)
        sy = (values['PTY1'] * math.sin(2.0 * math.atan(fz / (values['PTY2'] * fz0)))
              * (1.0 - values['PKY3'] * abs(gamma)) * r0 * values['LFZO'] * values['LSGAL'])
    else:
        sx = abs(kxk) / cx if cx else math.inf
        sy = abs(kya) / cy if cy else math.inf
    return Carcass(cx, cy, sx, sy)


def stiffnesses(values: Mapping[str, Any], fz: float, pressure: float | None, kxk: float,
                kya: float) -> tuple[float, float]:
    """
    Return the carcass stiffnesses ``(k_x, k_y)`` [N/m] the transient stage uses.

    MF 6.x: ``Cx``, ``Cy``; MF 5.2: ``|K_xk|/sigmax``, ``|K_ya|/sigmay`` at gamma = 0. A
    value that is not finite and > 0 (a relaxation length of 0 in the file, a load of 0)
    is 0: steady state in that direction.
    """
    c = carcass(values, fz, pressure, 0.0, kxk, kya)
    if _mf52(values):
        kx = abs(kxk) / c.sigmax if c.sigmax else 0.0
        ky = abs(kya) / c.sigmay if c.sigmay else 0.0
    else:
        kx, ky = c.cx, c.cy
    return (kx if 0.0 < kx < math.inf else 0.0, ky if 0.0 < ky < math.inf else 0.0)


def describe(values: Mapping[str, Any]) -> str:
    """Return one line: where the transient stage's carcass comes from."""
    if values['transient.longitudinal_stiffness'] > 0.0 or \
            values['transient.lateral_stiffness'] > 0.0:
        return ("tire.transient.* (set: they override the file's "
                + ('PTX/PTY relaxation lengths)' if _mf52(values) else
                   'LONGITUDINAL_STIFFNESS, LATERAL_STIFFNESS)'))
    if _mf52(values):
        return (f"the file's relaxation lengths PTX1-3 = {values['PTX1']:g}, "
                f"{values['PTX2']:g}, {values['PTX3']:g}, PTY1-2 = {values['PTY1']:g}, "
                f"{values['PTY2']:g} (MF 5.2; tire.transient.* override)")
    return (f"the file's LONGITUDINAL_STIFFNESS = {values['LONGITUDINAL_STIFFNESS']:g} "
            f"N/m, LATERAL_STIFFNESS = {values['LATERAL_STIFFNESS']:g} N/m, with PCFX1-3, "
            'PCFY1-3 (tire.transient.* override)')


__all__ = ['BOUNDS', 'CARCASS', 'Carcass', 'carcass', 'describe', 'stiffnesses']
