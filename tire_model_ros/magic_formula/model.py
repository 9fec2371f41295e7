"""The Magic Formula as a :class:`tire_model_ros.core.model.TireModel` of the registry."""

from __future__ import annotations

from collections.abc import Mapping
import math
from typing import Any

from . import carcass, validation
from .coefficients import Coefficients, compile_coefficients, parse_use_mode, TURN_SLIP_PARAMETERS
from .results import MagicFormulaForces
from .scalar import point
from .schema import COMMON_NAMES, OWN, SCHEMA, VERSIONS
from .vectorised import array
from ..core.errors import ParameterError
from ..core.model import SEE_DESCRIBE, TireModel
from ..core.slip_properties import numerical_slip_properties, SlipProperties

#: the common rolling-resistance coefficients that must stay 0 (the MF has its own My)
ROLLING_RESISTANCE = ('rolling_resistance.c0', 'rolling_resistance.c1',
                      'rolling_resistance.c2')
#: defaulted coefficients named in the warning line (the rest: --describe)
SHOWN_DEFAULTED = 8


def tir_values(values: Mapping[str, Any]) -> dict[str, Any]:
    """Return the coefficients of a schema value set by their .tir names (SI units)."""
    out = {name: values[name] for name in OWN}
    for tir, common in COMMON_NAMES.items():
        out[tir] = values[common]
    out['FITTYP'] = values['FITTYP']
    return out


class MagicFormulaModel(TireModel):
    """
    The steady-state Magic Formula 5.2 / 6.1 / 6.2, as MFeval 4.3.1 evaluates it.

    Beyond Salaani's paper: a second model of the registry, served by the same layers.
    Equations and axes: :mod:`.scalar`; parameters: :mod:`.schema`; rules:
    :mod:`.validation`. ``handles_low_speed``: with the limits on (evaluation mode 1xx)
    the model applies MFeval's low-speed reductions itself from the ``speed`` it is given.
    """

    name = 'magic_formula'
    title = ('Magic Formula 5.2 / 6.1 / 6.2, steady state (Pacejka 2012; Besselink, '
             'Schmeitz and Pacejka 2010), as MFeval 4.3.1 evaluates it')
    schema = SCHEMA
    result = MagicFormulaForces
    point = staticmethod(point)
    array = staticmethod(array)
    handles_low_speed = True
    has_turn_slip = True
    #: the peak frictions (4.E13, 4.E23); K_xk, K_ya and t are the slopes of the shifted
    #: curves, not quite the zero-slip slopes, and the overturning arm is not a quantity of
    #: the Magic Formula: the plots derive those
    laws = {'peak_friction_x': 'mu_x', 'peak_friction_y': 'mu_y'}

    def check(self, values: Mapping[str, Any]) -> None:
        """Refuse an unknown version or mode, rolling resistance, or a degenerate set."""
        if values['FITTYP'] not in VERSIONS:
            raise ParameterError('tire.FITTYP', values['FITTYP'],
                                 'must be one of 5, 6, 21 (MF 5.2 / PAC2002), 61 (MF 6.1) '
                                 'or 62 (MF 6.2)')
        try:
            parse_use_mode(values['evaluation_mode'])
        except ValueError as exc:
            raise ParameterError('tire.evaluation_mode', values['evaluation_mode'],
                                 str(exc)) from None
        for name in ROLLING_RESISTANCE:
            if values[name] != 0.0:
                raise ParameterError(f'tire.{name}', values[name],
                                     'must be 0 for a Magic Formula tire: its rolling '
                                     'resistance is its own My (tire.QSY1 ... tire.QSY8), '
                                     'which the common law would count twice')
        refused = [p for p in validation.problems(tir_values(values)) if p.refused]
        if refused:
            first, rest = refused[0], refused[1:]
            more = (f' (and {len(rest)} more: ' + '; '.join(map(str, rest)) + ')'
                    if rest else '')
            raise ParameterError(first.name, first.value, first.rule + more)

    def warnings(self, values: Mapping[str, Any]) -> list[str]:
        """Return what the reader tolerated, what was defaulted and the unusual laws."""
        out = list(values['file.notes'])
        defaulted = values['file.defaulted']
        if defaulted:
            shown = ', '.join(defaulted[:SHOWN_DEFAULTED])
            if len(defaulted) > SHOWN_DEFAULTED:
                shown += f' and {len(defaulted) - SHOWN_DEFAULTED} more'
            out.append(f'{len(defaulted)} coefficients are not in the file and take the '
                       f'MFeval 4.3.1 defaults: {shown} {SEE_DESCRIBE}')
        out += [str(p) for p in validation.problems(tir_values(values)) if not p.refused]
        return out

    def coefficients(self, values: Mapping[str, Any]) -> Coefficients:
        """Return the named coefficients of a checked set (evaluation mode, mirror)."""
        return compile_coefficients(tir_values(values), use_mode=values['evaluation_mode'],
                                    mirror=values['mirror'])

    def backward_coefficients(self, values: Mapping[str, Any]) -> Coefficients:
        """
        Return the coefficients rolling backwards: the mirror image of the tyre.

        The Magic Formula's zero-slip offsets (SHy, SVy, SHf, the residual torque) hold
        ply steer and conicity together; the file cannot tell them apart. They are taken
        as ply steer (a radial tyre's pull is mostly ply steer), which turns round with the
        direction of rolling (:meth:`.core.model.TireModel.backward_coefficients`): the
        tyre reflected front to back is then its mirror image left to right, the
        ``mirror`` evaluation toggled. A limit: a file whose offsets are conicity would
        need them kept; the format has no way to say so.
        """
        return compile_coefficients(tir_values(values), use_mode=values['evaluation_mode'],
                                    mirror=not values['mirror'])

    def mounted_changes(self, values: Mapping[str, Any], side: str) -> dict[str, Any]:
        """
        Return the changes of the tyre on a wheel of ``side``: mirrored by its TYRESIDE.

        A file describes a tyre of one side (``TYRESIDE``); MF-Tyre and Adams mount it as
        it is on that side and as its mirror image on the other (Fy, Mx, Mz and the slip
        angle and inclination they see mirrored), so that a car's left and right tyres
        pull against each other. A ``SYMMETRIC`` or ``UNKNOWN`` side, or a center wheel,
        is never mirrored; ``mirror: true`` is the explicit override: the mirror image
        on every wheel. The conicity follows the side as for any model.
        """
        changes = super().mounted_changes(values, side)
        opposite = {'LEFT': 'right', 'RIGHT': 'left'}.get(values['TYRESIDE'])
        if not values['mirror'] and side == opposite:
            changes['mirror'] = True
        return changes

    def mirrored(self, values: Mapping[str, Any], read: Mapping[str, Any]) -> bool:
        """Return True if the set evaluates the mirror image of the file's tyre."""
        return bool(values['mirror'])

    def slip_properties(self, coefficients: Any, fz: float, road_friction_scale: float,
                        pressure: float | None, speed: float | None,
                        temperature: float | None) -> SlipProperties:
        """
        Return the slip stiffnesses K_xk, |K_ya| and the peak forces D_x, D_y, in closed form.

        MF-Tyre's relaxation lengths are ``K/C`` with the model's own K_xk and K_ya
        (:mod:`.carcass`), the slopes at the shifted origin; the transient stage divides
        these by the carcass stiffnesses, so its relaxation lengths are MFeval's. The
        friction limits are the peak factors ``D = mu Fz`` of the pure-slip curves (the
        model's ``mu_x``, ``mu_y`` at zero slip), one model call instead of the sweeps of
        the numerical default (100 times faster: the stage calls it at each load).
        """
        if not (fz > 0.0 and math.isfinite(fz)):
            return numerical_slip_properties(self, coefficients, fz, road_friction_scale,
                                             pressure, speed, temperature)
        r = point(coefficients, 0.0, 0.0, 0.0, fz, road_friction_scale, pressure, speed,
                  temperature)
        return SlipProperties(abs(float(r.longitudinal_stiffness)),
                              abs(float(r.cornering_stiffness)),
                              abs(float(r.mu_x)) * fz, abs(float(r.mu_y)) * fz)

    def transient_speed_floor(self, values: Mapping[str, Any]) -> float:
        """Return VXLOW with the low-speed mode on (evaluation mode 1xx), else 0."""
        limits, _ = parse_use_mode(values['evaluation_mode'])
        return float(values['VXLOW']) if limits else 0.0

    def carcass_stiffness(self, params: Any, fz: float, pressure: float | None
                          ) -> tuple[float, float] | None:
        """Return the file's carcass (:func:`.carcass.stiffnesses`) at ``fz`` [N]."""
        r = point(params.coefficients, 0.0, 0.0, 0.0, fz, 1.0, pressure, None, None)
        return carcass.stiffnesses(params, fz, pressure, float(r.longitudinal_stiffness),
                                   float(r.cornering_stiffness))

    def load_range(self, values: Mapping[str, Any]) -> tuple[float, float]:
        """Return [FZMIN, FZMAX] [N], the load limits of the file."""
        return float(values['FZMIN']), float(values['FZMAX'])

    def describe(self, values: Mapping[str, Any]) -> list[tuple[str, str]]:
        """Return the version, the evaluation mode, the side and what was defaulted."""
        limits, alpha_star = parse_use_mode(values['evaluation_mode'])
        mode = (f"{values['evaluation_mode']} ("
                + ('limits and low-speed model on' if limits else 'no limits, no low-speed '
                   'model') + ', ' + ('tan(alpha), sin(gamma)' if alpha_star
                                      else 'alpha, gamma as given') + ', turn slip where '
                'given: Pacejka 2012 sec. 4.3.3-4.3.4 as MFeval)')
        defaulted = values['file.defaulted']
        ts_defaulted = [n for n in TURN_SLIP_PARAMETERS if n in defaulted]
        turn_slip = ('the coefficients of the file' if not ts_defaulted else
                     f'{len(ts_defaulted)} of {len(TURN_SLIP_PARAMETERS)} coefficients take '
                     "MFeval 4.3.1's defaults (the file does not set them): "
                     + ', '.join(ts_defaulted))
        return [('version', f"MF {VERSIONS[values['FITTYP']]} (FITTYP {values['FITTYP']})"),
                ('evaluation mode', mode),
                ('turn slip', turn_slip),
                ('tyre side', f"{values['TYRESIDE']} (mirror: "
                 f"{'yes' if values['mirror'] else 'no'})"),
                ('nominal load', f"{values['FNOMIN']:g} N, free radius "
                 f"{values['geometry.unloaded_radius']:g} m, pressure "
                 f"{values['INFLPRES']:g} Pa (nominal {values['NOMPRES']:g} Pa)"),
                ('carcass', carcass.describe(values)),
                ('defaulted', f'{len(defaulted)}: ' + ', '.join(defaulted)
                 if defaulted else 'none')]


MODEL = MagicFormulaModel()
