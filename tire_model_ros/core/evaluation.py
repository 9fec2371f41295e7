"""
``evaluate``: forces and moments of any registered tire model, stateless.

Python or numpy float scalars take the model's scalar path (``point``, plain ``math``)
and give floats; anything else takes its array path and gives arrays that broadcast like
numpy's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .operating_point import check_operating_point
from .parameters import TireParameters

_SCALARS = frozenset((float, int))
_NUMPY_SCALARS = (np.floating, np.integer)


def evaluate(params: TireParameters, kappa: Any, alpha: Any, gamma: Any, fz: Any, *,
             road_friction_scale: float = 1.0, pressure: float | None = None,
             speed: float | None = None, temperature: float | None = None,
             turn_slip: Any = None) -> Any:
    """
    Compute the tire's forces and moments in SAE axes, SI units.

    The inputs, in SAE axes and SI units:

    * ``kappa``: longitudinal slip (u - R*omega)/u [-], positive when braking;
    * ``alpha``: slip angle atan(v/u) [rad], positive when the wheel moves to its right;
    * ``gamma``: inclination [rad], positive with the wheel top leaning right;
    * ``fz``: normal load [N], positive pressing the tire on the road;
    * ``road_friction_scale``: road friction / test-surface friction (wet road, ice) [-];
    * ``pressure`` [Pa], ``speed`` (forward speed of the wheel centre) [m/s],
      ``temperature`` [K]: the operating point (None: the tire's reference);
    * ``turn_slip``: phi_t [1/m], the wheel's path curvature in the axes of ``alpha``
      (SAE: -r / V_c, r the yaw rate about z down; phi_t,SAE = -phi_t,ISO-W), positive
      turning left while rolling forward. None or 0: no turn slip, the model's results
      exactly as without the argument. A model without turn slip
      (:attr:`.model.TireModel.has_turn_slip` False, Salaani's) ignores it.

    An operating point outside its physical range raises :class:`.errors.ParameterError`.
    Returns the model's result NamedTuple: ``fx, fy, fz, mx, my, mz``, the model's own
    quantities, ``clamped`` and ``above_load_range``.
    """
    model = params.model
    co = params.coefficients
    if (road_friction_scale == 1.0 and pressure is None and speed is None
            and temperature is None):
        road = 1.0
    else:
        road, pressure, speed, temperature = check_operating_point(
            road_friction_scale, pressure, speed, temperature)
    if turn_slip is not None and model.has_turn_slip and not (
            type(turn_slip) in _SCALARS and turn_slip == 0):
        return _with_turn_slip(model, co, kappa, alpha, gamma, fz, road, pressure, speed,
                               temperature, turn_slip)
    if ((type(kappa) in _SCALARS and type(alpha) in _SCALARS and type(gamma) in _SCALARS
            and type(fz) in _SCALARS) or all(
            isinstance(v, (float, int)) or isinstance(v, _NUMPY_SCALARS)
            for v in (kappa, alpha, gamma, fz))):
        try:
            return model.point(co, float(kappa), float(alpha), float(gamma), float(fz),
                               road, pressure, speed, temperature)
        except OverflowError:  # an integer beyond any double: no finite input
            return model.point(co, *(float('nan'),) * 4, road, pressure, speed,
                               temperature)
    return model.array(co, kappa, alpha, gamma, fz, road, pressure, speed, temperature)


def _with_turn_slip(model: Any, co: Any, kappa: Any, alpha: Any, gamma: Any, fz: Any,
                    road: float, pressure: float | None, speed: float | None,
                    temperature: float | None, turn_slip: Any) -> Any:
    """Call the model as ``evaluate`` does, with a turn slip (checked operating point)."""
    if all(isinstance(v, (float, int)) or isinstance(v, _NUMPY_SCALARS)
           for v in (kappa, alpha, gamma, fz, turn_slip)):
        try:
            return model.point(co, float(kappa), float(alpha), float(gamma), float(fz),
                               road, pressure, speed, temperature,
                               turn_slip=float(turn_slip))
        except OverflowError:  # an integer beyond any double: no finite input
            return model.point(co, *(float('nan'),) * 4, road, pressure, speed,
                               temperature, turn_slip=float('nan'))
    return model.array(co, kappa, alpha, gamma, fz, road, pressure, speed, temperature,
                       turn_slip=turn_slip)
