"""
Wheel kinematics for any tire model: from a wheel's rigid-body state to slips and back.

Salaani's paper defines the slips of a wheel rolling forward in SAE J670 axes,
``kappa = (u - R omega)/u`` and ``alpha = atan(v/u)``, and the inclination gamma; it
says nothing about where u, v, R and gamma come from. Everything in this module is
therefore an **extension** of the paper: it computes, once and for every model, what a
tire model needs from what a ``nav_msgs/Odometry`` of a wheel link carries (REP 103/105),
as Project Chrono's ``ChTire::CalculateKinematics`` does for its tires:

* the wheel centre position ``(x, y, z)`` in a world frame, z up; the road is the flat
  plane ``z = road_height``;
* the link orientation, a quaternion ``(x, y, z, w)`` rotating link vectors into the world;
* the twist in the link (child) frame: linear velocity ``(vx, vy, vz)`` of the wheel
  centre and angular velocity ``(wx, wy, wz)``, both expressed in link axes.

Rules (SI units throughout), each with its source:

* **Contact frame** (ISO 8855 C-axis system): origin at the contact point C, where the
  wheel plane's downward radial line through the centre meets the road; ``z`` = road
  normal (up); ``x`` = ``spin axis x z`` normalised (the wheel heading projected on the
  road); ``y = z x x`` (left). C is ``centre + h (a sin(gamma) - z) / cos^2(gamma)``
  with h the centre's height above the road and a the spin axis. The axes are Chrono's
  (``ChTire::CalculateKinematics``), and so is the origin to within the flat-road
  geometry: the one-point contact of Chrono's disc tires lies within 1.2e-5 m of C at
  inclinations up to 5 deg (an independent check over 10,000 random wheel states,
  issue 21), not a deflection-sized distance aside. The spin axis is the
  axis about which a positive rotation rolls the wheel forward: it points to the wheel's
  left (link ``+y`` in REP 103).
* **Inclination** ``gamma = atan2(a . z, |a x z|)``: the rotation of the wheel plane about
  the contact x axis, positive with the wheel top leaning to the RIGHT. This is the
  package's convention (SAE J670, and the same number in ISO 8855, see
  :mod:`.conventions`). Chrono's camber, ``atan2(n.z, n.y)`` in ``ChTire.cpp`` (n the
  spin axis in the contact frame), is the same number (within 4e-14 deg over the same
  10,000 states), whatever the comment beside it ("tipping left") suggests.
* **Loaded radius** ``R_l = h / cos(gamma)``, centre to C along the wheel plane, and the
  deflection ``delta = R0 - R_l`` (<= 0: airborne). Its rate is exact, with the camber-rate
  term: ``dR_l/dt = Vz / cos(gamma) + h sin(gamma) ((omega x a) . z) / cos^3(gamma)``
  (differentiation of the two formulas above).
* **Contact velocity** ``(Vx, Vy, Vz)``: the wheel centre's velocity expressed in the
  contact frame, C taken as a point carried along with the centre (Pacejka, *Tire and
  Vehicle Dynamics*, 3rd ed., ch. 2: "the forward speed of the wheel centre"; Chrono's
  ``V`` is the centre's velocity in the tire frame). The rim's rotation enters through
  the slip velocity ``Vsx = Vx - omega Re`` only. The contact centre's own motion from a
  camber rate (``R_l dgamma/dt`` sideways) is left out, as in both sources.
* **Spin rate** ``omega``: the angular velocity's component along the spin axis, positive
  rolling forward along contact x.
* **Effective rolling radius** ``Re = R0 - f max(delta, 0)``, f the tire's
  ``geometry.rolling_radius_factor`` (1/3 for radial tires: Rill, *Road Vehicle
  Dynamics*, 2012; Chrono's Pac02 and TMeasy tires use ``(2 R0 + R_l) / 3``; Pacejka ch. 2
  finds Re of a radial tire close to it). f = 0 gives ``Re = R0``.
* **Slips** under the low-speed and reverse rule below, in SAE (the core's convention) and
  ISO. ``speed = |Vx|`` is the speed to give speed-sensitive laws (``evaluate(speed=...)``
  means forward speed); the sign of travel is in ``direction``.

Low-speed and reverse rule. With the slip denominator ``D(Vx)``::

    D = |Vx|                            if |Vx| >= v_low
    D = (Vx^2 + v_low^2) / (2 v_low)    otherwise (>= v_low/2, C1 at |Vx| = v_low)

    kappa_iso = -Vsx / D        alpha_iso = atan(Vy / D)
    kappa_sae = +Vsx / D        alpha_sae = atan(-Vy / D)

Above ``v_low`` in forward travel these are the paper's definitions. The form is the
Magic Formula's practical slip (Pacejka ch. 4: ``kappa = -Vsx/|Vcx|``, and
``tan(alpha) sgn(Vcx)``, i.e. the ``|Vcx|`` denominator) with a smooth floor in place of
Chrono's regularised denominator (``|Vx| + 0.1`` in ChPac02Tire/ChTMeasyTire: smooth but
never exact) or a ``max(|Vx|, v)`` (continuous with a kink). The floor is this package's
choice: exact above ``v_low``, C1 everywhere, and it never divides by zero (``D >=
v_low/2``).

* Reverse: the denominator is ``|Vx|``, so the slips follow the slip velocity, not the
  travel direction. Rolling backwards without slip (``omega Re = Vx < 0``) gives
  ``kappa = 0``; braking in reverse (``|omega Re| < |Vx|``) gives a driving-side SAE
  kappa, i.e. a force pointing forward, against the motion; sliding to the left gives an
  ISO alpha > 0 and so a force to the right, whatever the travel direction.
* The pneumatic trail lies on the other side of C in reverse, so the aligning moment must
  change sign: multiply the model's Mz by ``direction = Vx / D`` (exactly +-1 above
  ``v_low``, 0 at standstill, continuous), which plays the role of MF's
  ``cos'(alpha) = Vcx / (Vc + eps)`` (Pacejka ch. 4).
* At standstill the slips are bounded, not zero, for a fixed slip velocity: they tend to
  ``2 Vs / v_low``. The forces vanish continuously as the slip velocities vanish, and near
  standstill the tire acts as a viscous damper of rate ``slope / (v_low / 2)``. A car held
  by its brakes therefore creeps on a grade; a relaxation-length (transient) model would
  remove the creep.

Quaternions of norm ``n`` with ``n_min <= n <= n_max`` (default 1e-3 .. 1e3) are
normalised; zero, non-finite or out-of-range norms raise :class:`KinematicsError`, as does
any non-finite field, each message naming the field, the value and the rule
(:func:`check_state`).

This module holds the rules, the geometry and the checks. The rules are computed, on
plain floats, by :class:`.wheel_state.WheelStateAdapter` (``inputs`` the way in,
``wrench`` the way back: ``F`` and ``M + r x F`` at the wheel centre, ``r = C -
centre``, rigid-body statics). Their readable reference, written from this docstring
vector by vector, is the test tree's ``test/fixtures/wheel_reference.py``, and the tests
hold the fast path to it over random states.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
import math
from typing import Any, Union

from ..core.errors import ParameterError

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]
SpinAxis = Union[str, Sequence[float]]

#: Named spin axes in the link frame.
SPIN_AXES: dict[str, Vec3] = {
    '+x': (1.0, 0.0, 0.0), '-x': (-1.0, 0.0, 0.0),
    '+y': (0.0, 1.0, 0.0), '-y': (0.0, -1.0, 0.0),
    '+z': (0.0, 0.0, 1.0), '-z': (0.0, 0.0, -1.0),
}
#: The frames a wrench at the wheel centre can be expressed in: the wheel link's, the world's.
WRENCH_FRAMES = ('wheel', 'world')
#: cos(gamma) below which the wheel lies flat on the road and has no heading.
FLAT_WHEEL_COS = 1e-9
#: The default range of quaternion norms that are normalised (others are rejected).
QUATERNION_NORM_RANGE = (1e-3, 1e3)


class KinematicsError(ValueError):
    """A wheel state or setting that cannot be used; the message names field, value, rule."""


def _finite_vector(name: str, value: Sequence[float], size: int) -> tuple[float, ...]:
    try:
        items = tuple(map(float, value))
    except (TypeError, ValueError, OverflowError) as exc:
        raise KinematicsError(f'{name} = {value!r}: must be {size} numbers') from exc
    if len(items) != size:
        raise KinematicsError(f'{name} = {value!r}: must be {size} numbers, got {len(items)}')
    if not math.isfinite(sum(items)):       # a NaN or inf, or an overflow of the sum
        for i, v in enumerate(items):
            if not math.isfinite(v):
                raise KinematicsError(f'{name}[{i}] = {v!r}: must be finite')
    return items


def _finite_positive(name: str, value: float) -> float:
    if not (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value) and value > 0):
        raise KinematicsError(f'{name} = {value!r}: must be a finite number > 0')
    return float(value)


def _dot(a: Sequence[float], b: Sequence[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _mat_vec(m: Mat3, v: Sequence[float]) -> Vec3:
    return (_dot(m[0], v), _dot(m[1], v), _dot(m[2], v))


def quaternion_to_matrix(q: Sequence[float]) -> Mat3:
    """Return the rotation matrix (rows) of a unit quaternion ``(x, y, z, w)``."""
    x, y, z, w = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
            (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
            (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


def slip_denominator(vx: float, slip_speed_floor: float) -> float:
    """
    Return the slip denominator D(Vx) [m/s] of the low-speed rule (>= floor / 2).

    ``|Vx|`` at and above ``slip_speed_floor``; below it the parabola
    ``(Vx^2 + floor^2) / (2 floor)``, which meets ``|Vx|`` with the same value and slope.
    """
    a = abs(vx)
    if a >= slip_speed_floor:
        return a
    return 0.5 * (vx * vx + slip_speed_floor * slip_speed_floor) / slip_speed_floor


def check_wrench_frame(frame: str) -> str:
    """Return ``frame`` if it is ``'wheel'`` or ``'world'``, else raise KinematicsError."""
    if frame not in WRENCH_FRAMES:
        raise KinematicsError(f'wrench_frame = {frame!r}: must be one of {list(WRENCH_FRAMES)}')
    return frame


@dataclass(frozen=True)
class WheelGeometry:
    """
    What the kinematics need to know about a wheel, validated once.

    * ``unloaded_radius``: R0 [m], > 0 (the tire's ``geometry.unloaded_radius``);
    * ``spin_axis``: the spin axis in the link frame: ``'+y'`` (default, REP 103 wheel
      links), ``'-y'``, ``'+z'``, ``'-z'``, ``'+x'``, ``'-x'`` or a 3-vector (normalised
      here). Positive rotation about it rolls the wheel forward; it points to the wheel's
      left;
    * ``road_height``: z of the flat road in the world frame [m];
    * ``slip_speed_floor``: v_low of the low-speed rule [m/s], > 0;
    * ``rolling_radius_factor``: f of ``Re = R0 - f max(delta, 0)`` [-], in [0, 1] (the
      tire's ``geometry.rolling_radius_factor``);
    * ``quaternion_norm_range``: (n_min, n_max), the orientation norms that are
      normalised; others are rejected.

    :meth:`from_parameters` takes R0 and f from a tire's parameter set and the rest from
    the caller (the node's settings).
    """

    unloaded_radius: float
    spin_axis: SpinAxis = '+y'
    road_height: float = 0.0
    slip_speed_floor: float = 1.0
    rolling_radius_factor: float = 1.0 / 3.0
    quaternion_norm_range: tuple[float, float] = QUATERNION_NORM_RANGE

    def __post_init__(self) -> None:
        _finite_positive('unloaded_radius', self.unloaded_radius)
        _finite_positive('slip_speed_floor', self.slip_speed_floor)
        if not (isinstance(self.road_height, (int, float)) and math.isfinite(self.road_height)):
            raise KinematicsError(f'road_height = {self.road_height!r}: must be finite')
        f = self.rolling_radius_factor
        if not (isinstance(f, (int, float)) and math.isfinite(f) and 0.0 <= f <= 1.0):
            raise KinematicsError(f'rolling_radius_factor = {f!r}: must be in [0, 1]')
        try:
            lo, hi = (float(x) for x in self.quaternion_norm_range)
        except (TypeError, ValueError) as exc:
            raise KinematicsError(f'quaternion_norm_range = {self.quaternion_norm_range!r}: '
                                  'must be two numbers (min, max)') from exc
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= 1.0 <= hi):
            raise KinematicsError(f'quaternion_norm_range = {self.quaternion_norm_range!r}: '
                                  'must satisfy 0 < min <= 1 <= max')
        object.__setattr__(self, 'quaternion_norm_range', (lo, hi))
        object.__setattr__(self, '_axis', _spin_axis(self.spin_axis))

    @classmethod
    def from_parameters(cls, tire: Any, spin_axis: SpinAxis = '+y', road_height: float = 0.0,
                        slip_speed_floor: float = 1.0,
                        quaternion_norm_range: tuple[float, float] = QUATERNION_NORM_RANGE
                        ) -> WheelGeometry:
        """
        Build the geometry from a tire's checked values and the node-side settings.

        ``tire`` is a :class:`~.parameters.TireParameters` or a mapping of its checked
        values by dotted name (``geometry.unloaded_radius``, ``geometry.rolling_radius_factor``;
        a ``tire.`` prefix is accepted). A radius of 0 means "not given" in a tire file:
        it raises :class:`~.errors.ParameterError` naming ``tire.geometry.unloaded_radius``.
        The other arguments are the node's settings (see the class).
        """
        r0 = _tire_value(tire, 'geometry.unloaded_radius')
        f = _tire_value(tire, 'geometry.rolling_radius_factor')
        if not (isinstance(r0, (int, float)) and math.isfinite(r0) and r0 > 0.0):
            raise ParameterError('tire.geometry.unloaded_radius', r0,
                                 'must be > 0 for the wheel-state input (0 = not given)')
        return cls(float(r0), spin_axis, road_height, slip_speed_floor, float(f),
                   quaternion_norm_range)

    @property
    def axis(self) -> Vec3:
        """Return the unit spin axis in the link frame."""
        return self._axis  # type: ignore[attr-defined]


def _tire_value(tire: Any, name: str) -> Any:
    """Return a tire parameter by dotted name from a TireParameters or a mapping."""
    if isinstance(tire, Mapping):
        if name in tire:
            return tire[name]
        if 'tire.' + name in tire:
            return tire['tire.' + name]
        raise ParameterError('tire.' + name, None, 'missing from the tire parameters')
    return tire[name]


def _spin_axis(spec: SpinAxis) -> Vec3:
    if isinstance(spec, str):
        if spec not in SPIN_AXES:
            raise KinematicsError(f'spin_axis = {spec!r}: must be one of {sorted(SPIN_AXES)} '
                                  'or a 3-vector')
        return SPIN_AXES[spec]
    v = _finite_vector('spin_axis', spec, 3)
    n = math.sqrt(_dot(v, v))
    if n < 1e-12:
        raise KinematicsError(f'spin_axis = {spec!r}: must not be zero')
    return (v[0] / n, v[1] / n, v[2] / n)


def check_state(geometry: WheelGeometry, position: Sequence[float],
                orientation: Sequence[float], linear_velocity: Sequence[float],
                angular_velocity: Sequence[float]) -> tuple[Vec3, Quat, Vec3, Vec3]:
    """
    Check one wheel state; return it as floats, the quaternion normalised.

    ``position`` [m] is the wheel centre in the world (z up), ``orientation`` the link
    quaternion ``(x, y, z, w)`` (world <- link), ``linear_velocity`` [m/s] and
    ``angular_velocity`` [rad/s] the twist in link axes. Raises :class:`KinematicsError`
    naming the bad field and its value: not 3 (4) numbers, a non-finite component
    (``linear_velocity[1] = nan``), a quaternion norm outside
    ``geometry.quaternion_norm_range``, or a wheel lying flat on the road (the spin axis
    along the road normal: no contact frame). The wheel-state adapter's fast path takes
    this path only for a state it cannot use, so that the error says why.
    """
    c = _finite_vector('position', position, 3)
    q = _finite_vector('orientation', orientation, 4)
    v = _finite_vector('linear_velocity', linear_velocity, 3)
    w = _finite_vector('angular_velocity', angular_velocity, 3)
    qn = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    lo, hi = geometry.quaternion_norm_range
    if not lo <= qn <= hi:
        raise KinematicsError(f'orientation = {tuple(orientation)!r}: norm {qn!r} must be in '
                              f'[{lo!r}, {hi!r}]')
    q = (q[0] / qn, q[1] / qn, q[2] / qn, q[3] / qn)
    a = _mat_vec(quaternion_to_matrix(q), geometry.axis)
    if math.hypot(a[0], a[1]) < FLAT_WHEEL_COS:
        raise KinematicsError(flat_wheel(orientation))
    return c, q, v, w  # type: ignore[return-value]


def flat_wheel(orientation: Sequence[float]) -> str:
    """Return the error message of a wheel lying flat on the road at ``orientation``."""
    return (f'orientation = {tuple(orientation)!r}: the spin axis must not be along the '
            'road normal (the wheel lies flat, no contact frame)')


__all__ = ['FLAT_WHEEL_COS', 'KinematicsError', 'QUATERNION_NORM_RANGE', 'SPIN_AXES',
           'WRENCH_FRAMES', 'WheelGeometry', 'check_state', 'check_wrench_frame',
           'flat_wheel', 'quaternion_to_matrix', 'slip_denominator']
