"""
Rolling resistance: the SAE J2452 form in SI units, as a moment My about the contact y axis.

The force (SAE J2452, "Stepwise Coastdown Methodology for Measuring Tire Rolling
Resistance", 1999, its standard form written in SI and normalised)::

    F_r = (c0 + c1 V + c2 V^2) F_z,ref (F_z / F_z,ref)^beta (p / p_ref)^alpha    [N]

with V the rolling speed ``|omega Re|`` [m/s] (a locked, sliding wheel does not roll and
has none), F_z the normal load and p the inflation pressure (None: the reference, i.e. no
pressure term). ``beta = 1, alpha = 0`` give the simple law ``F_r = c0 F_z``
(passenger-car tires: c0 = 0.008-0.012). SAE J2452 publishes ``F_r = p^alpha Z^beta
(a + b V + c V^2)`` with p in kPa, Z in N and V in km/h: :meth:`RollingResistance.from_sae_j2452`
converts those coefficients (``c0 = a s``, ``c1 = 3.6 b s``, ``c2 = 3.6^2 c s`` with
``s = p_ref[kPa]^alpha F_z,ref^(beta - 1)``).

The moment: the force acts at the contact point against the rolling, which is the same
as a moment ``F_r R_l`` about the contact y axis (R_l the loaded radius: at steady free
rolling the wheel's moment balance about its centre then gives exactly ``Fx = -F_r``).
Its sign opposes the spin and passes smoothly through zero spin with
``tanh(omega Re / v_s)`` (v_s = 0.1 m/s by default: this package's regularisation, so
that a wheel at rest gets no moment and a slowly turning one no jump). In the package's
SAE J670 axes (the core's: x forward, y RIGHT, z down, the axes of ``evaluate``'s ``my``)::

    My_sae = +tanh(omega Re / v_s) F_r R_l      (ISO 8855 / REP 103, y left: My_iso = -My_sae)

with omega positive rolling forward: a wheel rolling forward spins about the ISO +y (SAE
-y) axis, so the resisting moment is positive about SAE y. It is 0 when every coefficient
is 0 (the default of every tire file) or when ``F_z <= 0``.

This is an **extension** of Salaani's paper, whose model has no rolling resistance
(``my`` is always 0).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

from ..core.errors import ParameterError

#: Smoothing speed v_s of the tanh through zero spin [m/s].
SMOOTHING_SPEED = 0.1
#: km/h per m/s.
KMH_PER_MPS = 3.6


class RollingResistance(NamedTuple):
    """
    The rolling-resistance law of one tire (SI; see the module docstring).

    Field names follow the tire's ``rolling_resistance.*`` parameters.
    """

    c0: float = 0.0                       #: [-]
    c1: float = 0.0                       #: [s/m]
    c2: float = 0.0                       #: [s^2/m^2]
    load_exponent: float = 1.0            #: beta [-]
    pressure_exponent: float = 0.0        #: alpha [-]
    reference_load: float = 4000.0        #: F_z,ref [N]
    reference_pressure: float = 220e3     #: p_ref [Pa]

    @classmethod
    def from_parameters(cls, tire: Any) -> RollingResistance:
        """Return the law of a tire (TireParameters, or a mapping of its checked values)."""
        law = cls(*(float(tire[f'rolling_resistance.{name}']) for name in cls._fields))
        for name, value in zip(cls._fields, law):
            if not math.isfinite(value):
                raise ParameterError(f'tire.rolling_resistance.{name}', value, 'must be finite')
        for name in ('reference_load', 'reference_pressure'):
            if not getattr(law, name) > 0.0:
                raise ParameterError(f'tire.rolling_resistance.{name}', getattr(law, name),
                                     'must be > 0')
        return law

    @classmethod
    def from_sae_j2452(cls, a: float, b: float, c: float, alpha: float, beta: float,
                       reference_load: float = 4000.0, reference_pressure: float = 220e3
                       ) -> RollingResistance:
        """
        Convert SAE J2452's published coefficients to the SI form.

        J2452: ``F_r = p^alpha Z^beta (a + b V + c V^2)`` with p in kPa, Z in N, V in
        km/h (so a is in N^(1-beta) kPa^-alpha, b per km/h, c per (km/h)^2).
        ``reference_load`` [N] and ``reference_pressure`` [Pa] are the normalising
        point of the SI form; the law is the same for any choice.
        """
        scale = (reference_pressure / 1e3) ** alpha * reference_load ** (beta - 1.0)
        return cls(a * scale, b * KMH_PER_MPS * scale, c * KMH_PER_MPS ** 2 * scale,
                   beta, alpha, reference_load, reference_pressure)

    @property
    def is_zero(self) -> bool:
        """Return True when every coefficient is 0 (the law gives no resistance)."""
        return self.c0 == 0.0 and self.c1 == 0.0 and self.c2 == 0.0

    def force(self, fz: float, rolling_speed: float, pressure: float | None = None) -> float:
        """
        Return the rolling resistance force ``F_r >= 0`` [N] (0 for ``fz <= 0``).

        ``rolling_speed`` [m/s] (its magnitude is used); ``pressure`` [Pa], None for the
        reference pressure.
        """
        if not fz > 0.0 or self.is_zero:
            return 0.0
        v = abs(rolling_speed)
        ref = self.reference_load
        fr = (self.c0 + (self.c1 + self.c2 * v) * v) * ref
        if self.load_exponent != 1.0:
            fr *= (fz / ref) ** self.load_exponent
        else:
            fr *= fz / ref
        if pressure is not None and self.pressure_exponent != 0.0:
            if not (math.isfinite(pressure) and pressure > 0.0):
                raise ParameterError('pressure', pressure, 'must be > 0 for the rolling '
                                     'resistance pressure term')
            fr *= (pressure / self.reference_pressure) ** self.pressure_exponent
        return fr if fr > 0.0 else 0.0

    def moment(self, fz: float, rolling_speed: float, loaded_radius: float,
               pressure: float | None = None, smoothing_speed: float = SMOOTHING_SPEED
               ) -> float:
        """
        Return ``My`` in SAE axes [N m]: ``tanh(V / v_s) F_r R_l``, opposing the rolling.

        ``rolling_speed`` is the signed ``omega Re`` [m/s] (positive rolling forward) and
        ``loaded_radius`` R_l [m]. The ISO (REP 103) moment is its negative.
        """
        fr = self.force(fz, rolling_speed, pressure)
        if fr == 0.0:
            return 0.0
        return math.tanh(rolling_speed / smoothing_speed) * fr * loaded_radius
