"""Salaani's model as a :class:`tire_model_ros.core.model.TireModel` of the registry."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from . import sanity, schema
from .arrays import array
from .coefficients import Coefficients, compile_coefficients
from .forces import TireForces
from .functions import FOUR_OVER_PI
from .point import point
from ..core.model import TireModel
from ..core.slip_properties import SlipProperties


class SalaaniModel(TireModel):
    """Salaani, "Analytical Tire Forces and Moments with Physical Parameters" (2008)."""

    name = 'salaani'
    title = ("Salaani's analytical tire model (Tire Science and Technology 36(1), 2008)")
    schema = schema.SCHEMA
    result = TireForces
    point = staticmethod(point)
    array = staticmethod(array)
    #: the load-law quantities the result holds as defined (core.model.LAW_QUANTITIES): not
    #: C_alpha, C_kappa and t_z, which the patch integral turns into the zero-slip slopes
    #: (4/pi) C_alpha, (4/pi) C_kappa and pi t_z / (4 m0^2) (eq 53-56)
    laws = {'peak_friction_x': 'mu_peak_x', 'peak_friction_y': 'mu_peak_y',
            'overturning_arm': 'overturning_arm'}

    def check(self, values: Mapping[str, Any]) -> None:
        """Apply the rules across parameters and the laws' physical sense."""
        schema.check(values)
        sanity.check(values)

    def warnings(self, values: Mapping[str, Any]) -> list[str]:
        """Return what is physical but unusual about the set (:func:`.sanity.warnings`)."""
        return sanity.warnings(values)

    def coefficients(self, values: Mapping[str, Any]) -> Coefficients:
        """Return the named coefficients of a checked parameter set."""
        return compile_coefficients(values)

    def backward_coefficients(self, values: Mapping[str, Any]) -> Coefficients:
        """Return the coefficients rolling backwards: the ply steer turned round."""
        return compile_coefficients({**values, 'ply_steer': -values['ply_steer']})

    def load_range(self, values: Mapping[str, Any]) -> tuple[float, float]:
        """Return ``load_range`` [N]."""
        lo, hi = values['load_range']
        return lo, hi

    def slip_properties(self, coefficients: Coefficients, fz: float,
                        road_friction_scale: float, pressure: float | None,
                        speed: float | None, temperature: float | None) -> SlipProperties:
        """
        Return the small-slip stiffnesses and friction limits in closed form.

        The slopes at zero slip are ``(4/pi) C_kappa`` and ``(4/pi) C_alpha`` (the paper's
        element stiffness, eq 33-34; ``docs/model.md``) with the stiffnesses of the load
        laws eq 63-64 and eq 1-2 at this operating point; the friction limits are
        ``mu_peak Fz`` (eq 59, with the road friction scale). One scalar evaluation at
        zero slip gives all four (the transient-slip model's hook, an extension).
        """
        r = point(coefficients, 0.0, 0.0, 0.0, fz, road_friction_scale, pressure, speed,
                  temperature)
        return SlipProperties(FOUR_OVER_PI * r.longitudinal_stiffness,
                              FOUR_OVER_PI * r.cornering_stiffness, r.mu_peak_x * r.fz,
                              r.mu_peak_y * r.fz)


MODEL = SalaaniModel()
