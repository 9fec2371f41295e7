"""
Salaani's analytical tire model (Tire Sci. Technol. 36(1), 2008), numpy only.

Axes and signs are the paper's (SAE J670 tire axes: x forward, y right, z down):

* ``kappa = (u - R*omega)/u``: positive when braking, 1 for a locked wheel (eq 3);
* ``alpha = atan(v/u)``: positive when the wheel moves to its right (eq 4) [rad];
* ``gamma``: positive when the wheel top leans to the right (+y) [rad];
* ``fz``: the normal load, positive when the tire is pressed on the road [N].

Outputs ``fx, fy, mx, mz`` are the road's force [N] and moment [N m] on the tire at the
contact point in those axes; ``my`` is 0 (no rolling resistance in the paper) and ``fz``
echoes the normal load. Convert to ISO 8855 / REP 103 with :mod:`tire_model_ros.core.conventions`.

Implementation: with ``c = cos(alpha)``, ``s = sin(alpha)``, ``q = 1 - kappa`` the adhesion
potential rate of eq 38 is ``sigma = N/w`` with
``N = |(C_kappa*kappa*c/mu_px, C_alpha*s/mu_py)|`` and ``w = c*q*Fz``. Eq 42, 52-54 and 56
are written in the normalised pair ``(N, w)/hypot(N, w)``, which is algebraically the
paper's expressions multiplied through by ``w``: zero slip (sigma = 0), the locked wheel
(kappa = 1) and |alpha| = pi/2 (sigma = inf) are then ordinary points, computed exactly,
with no division by zero.

Domain rule for inputs outside the physical range (counted in ``clamped``): kappa is
clipped to ``[KAPPA_MIN, 1]``, the effective slip angle ``alpha - ply_steer`` and gamma to
``[-pi/2, pi/2]``, the load to ``FZ_MAX``. ``fz <= 0`` (wheel off the ground) gives zero in
every field. A non-finite input gives NaN in every float field of that element only.

Modules: :mod:`.schema` (the parameters and their rules), :mod:`.coefficients` (named
coefficients, once per tire), :mod:`.load_laws` (eq 59-67, a float and an array form),
:mod:`.functions` (f_a and f_s), :mod:`.point` (the scalar path), :mod:`.arrays` (the
array path), :mod:`.forces` (the result), :mod:`.model` (the registry entry).
"""

from .forces import TireForces
from .functions import adhesion_function, sliding_function
from .model import MODEL, SalaaniModel
from .point import FZ_MAX, KAPPA_MIN

__all__ = ['FZ_MAX', 'KAPPA_MIN', 'MODEL', 'SalaaniModel', 'TireForces',
           'adhesion_function', 'sliding_function']
