"""
A wheel's state in, a wrench at its centre out: the one path the node and the replay share.

:class:`WheelStateAdapter` turns one wheel's rigid-body state (what a wheel link's
``nav_msgs/Odometry`` carries: centre position and orientation in the world, z up, and
the twist in the link frame, REP 103/105) into what a tire model takes, and the model's
result back into the wrench to apply at the wheel centre:

1. :meth:`~WheelStateAdapter.inputs`: the rules of :mod:`.kinematics` (contact frame,
   inclination, loaded radius, deflection and its rate, the low-speed and reverse slip
   rule), the load (given, e.g. from a topic, or from the deflection by
   :mod:`.vertical_load`), and conicity by side (:func:`.wheels.model_inclination`). It
   returns :class:`ModelInputs`: the slips in the model call's axis convention (the
   core's ``evaluate`` takes SAE), the inclination the model sees, the load, the speed
   for the speed-sensitive laws, and what step 2 needs.
2. The caller evaluates the tire model (``evaluate``, or the serving layer's prepared
   function) at those inputs.
3. :meth:`~WheelStateAdapter.wrench`: the model's SAE result (its first six fields
   ``fx, fy, fz, mx, my, mz``) plus the rolling resistance My (:mod:`.rolling_resistance`),
   with Mz and the model's My multiplied by ``direction`` (in reverse the trail lies ahead of
   the contact, and the rolling-resistance moment turns round),
   turned into ISO contact axes and carried to the wheel centre, in the ``wheel`` (link)
   frame or the ``world`` frame: ``F`` and ``M + r x F``.

:meth:`~WheelStateAdapter.serve` does all three with the tire's own model.

Per-message cost: everything that does not change between messages (radii, spin axis,
load law, rolling-resistance law, signs, the model's scalar function) is prepared when
the adapter is built, and :meth:`~WheelStateAdapter.inputs` and
:meth:`~WheelStateAdapter.wrench` are the rules of :mod:`.kinematics` written out on
plain floats (3x faster than their vector-by-vector reference,
``test/fixtures/wheel_reference.py``, which the tests hold them to;
``benchmarks/wheel_state.py`` times both). Invalid states (a non-finite field, a
quaternion norm out of range, a wheel lying flat) take the checked path,
:func:`.kinematics.check_state`, which raises :class:`.kinematics.KinematicsError`
naming the field, the value and the rule.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import atan, atan2, hypot, isfinite, sqrt, tanh
from typing import Any, NamedTuple

from .kinematics import (
    check_state,
    check_wrench_frame,
    flat_wheel,
    FLAT_WHEEL_COS,
    KinematicsError,
    WheelGeometry,
)
from .low_speed import fade_zero_slip, friction_limits, standstill_weight
from .road import ContactPlane, heading_of, pose_on_plane, Road, rotate
from .rolling_resistance import RollingResistance, SMOOTHING_SPEED
from .vertical_load import deflection_fault, load_law, max_deflection
from ..core import conventions
from ..core.errors import ParameterError

Vec3 = tuple[float, float, float]
#: a NamedTuple from a tuple, without the generated __new__: about 2x faster per
#: message (benchmarks/wheel_state.py --tricks)
_new = tuple.__new__


class ModelInputs(NamedTuple):
    """
    What a tire model takes for one wheel state, and what the way back needs.

    ``kappa``, ``alpha`` are in the adapter's ``convention``; ``gamma`` is the inclination
    the model sees (the wheel's ``inclination`` plus the side's conicity, the same number
    in SAE and ISO). World vectors are in world axes. ``vx``, ``vy`` are the wheel
    centre's velocity in the ISO contact axes (:mod:`.kinematics`): the slip velocities
    ``Vsx = vx - rolling_speed`` and ``Vsy = vy`` that the transient-slip stage
    (:mod:`.transient_wheel`) integrates.
    """

    kappa: float                  #: longitudinal slip, the call's convention [-]
    alpha: float                  #: slip angle, the call's convention [rad]
    gamma: float                  #: inclination the model sees, conicity included [rad]
    fz: float                     #: normal load [N] (given, or from the deflection)
    speed: float                  #: |Vx| [m/s], for the speed-sensitive laws
    direction: float              #: Vx / D in [-1, 1]: sign of travel, smooth through 0
    inclination: float            #: the wheel's own inclination gamma [rad]
    deflection: float             #: delta = R0 - R_l [m], <= 0 airborne
    deflection_rate: float        #: d(delta)/dt [m/s], positive compressing
    loaded_radius: float          #: R_l [m]
    omega: float                  #: spin rate [rad/s], positive rolling forward
    rolling_speed: float          #: omega Re [m/s]
    effective_radius: float       #: Re [m]
    slip_denominator: float       #: D(Vx) of the low-speed rule [m/s]
    heading: tuple[float, float]  #: contact x axis (world x, y components)
    lever_arm: Vec3               #: C minus the wheel centre, world axes [m]
    rotation: tuple[float, ...]   #: world <- link, 9 numbers row by row
    vx: float                     #: centre velocity along contact x [m/s], signed
    vy: float                     #: centre velocity along contact y (left, ISO) [m/s]
    #: on a tilted road (:mod:`.road`): world <- road frame, 9 numbers row by row, in
    #: which ``heading``, ``lever_arm`` and ``rotation`` are then given; None: world axes
    road_rotation: tuple[float, ...] | None = None
    friction: float = 1.0         #: the road's friction scale under the wheel [-]


class WheelWrench(NamedTuple):
    """A served wheel: the wrench at its centre, the model's inputs and its result."""

    force: Vec3                   #: [N], in the adapter's wrench frame
    torque: Vec3                  #: [N m], about the wheel centre, same frame
    inputs: ModelInputs
    result: Any                   #: the model's SAE result


#: ``model(inputs, turn_slip=None)`` -> the model's SAE result (:func:`model_call`)
ModelCall = Callable[..., Any]


def model_call(tire: Any, convention: str = 'sae', road_friction_scale: float = 1.0,
               pressure: float | None = None, temperature: float | None = None,
               slip_speed_floor: float = 1.0) -> ModelCall:
    """
    Return ``model(inputs, turn_slip=None)`` -> the tire model's SAE result at ``inputs``.

    The one model call of the wheel-state path (:meth:`WheelStateAdapter.serve`, the
    serving layer's ``state_models``). ``inputs`` are an adapter's :class:`ModelInputs`
    with slips in ``convention``; ``turn_slip`` the model's phi [1/m]
    (:func:`.turn_slip.model_turn_slip`), None or 0 none. The model's scalar path is
    called at the inputs' slips turned to SAE, their inclination and load, the road
    friction ``road_friction_scale`` times the inputs' ``friction``, ``pressure`` [Pa],
    ``temperature`` [K] and ``speed = |Vx|``; rolling backwards (``vx < 0``) with the
    tire's ``backward_coefficients`` (ply steer turns round). Below ``slip_speed_floor``
    [m/s] the zero-slip forces of a model that does not handle low speed itself fade out
    (:mod:`.low_speed`).
    """
    model_ = tire.model
    point = model_.point
    forward = tire.coefficients
    road = float(road_friction_scale)
    s = conventions.lateral_sign(convention)
    fade = not model_.handles_low_speed
    floor = float(slip_speed_floor)

    def model(i: ModelInputs, turn_slip: float | None = None) -> Any:
        # rolling backwards: the tire's backward coefficients (ply steer turns round)
        co = forward if i.vx >= 0.0 else tire.backward_coefficients
        mu = road * i.friction                 # the road's friction scale under the wheel
        if turn_slip:
            r = point(co, s * i.kappa, s * i.alpha, i.gamma, i.fz, mu, pressure, i.speed,
                      temperature, turn_slip=turn_slip)
        else:
            r = point(co, s * i.kappa, s * i.alpha, i.gamma, i.fz, mu, pressure, i.speed,
                      temperature)
        if fade and i.speed < floor:
            zero = point(co, 0.0, 0.0, i.gamma, i.fz, mu, pressure, i.speed, temperature)
            r = fade_zero_slip(r, zero, standstill_weight(i.speed, floor), friction_limits(
                model_, co, i.fz, mu, pressure, i.speed, temperature))
        return r

    return model


class WheelStateAdapter:
    """
    One wheel's state to a tire model's inputs, and the model's result to a wrench.

    * ``tire``: the :class:`~.parameters.TireParameters` (its ``geometry.*``,
      ``rolling_resistance.*`` and ``conicity`` values are used, and its model by
      :meth:`serve`);
    * ``geometry``: the :class:`.kinematics.WheelGeometry` (None: built from the tire's
      values with the default settings, :meth:`.kinematics.WheelGeometry.from_parameters`);
    * ``side``: ``'left'``, ``'right'`` or ``'center'``: the tire is mounted on it
      (:meth:`.parameters.TireParameters.mounted`: conicity, mirror image);
    * ``convention``: the axes of the model call's slips, ``'sae'`` (``evaluate``) or
      ``'iso'`` (the serving layer's prepared function in ISO);
    * ``wrench_frame``: ``'wheel'`` (the link frame) or ``'world'``;
    * ``pressure``: the inflation pressure [Pa] for the rolling-resistance law (None: its
      reference); ``road_friction_scale``, ``pressure`` and ``temperature`` also go to the
      model in :meth:`serve`;
    * ``smoothing_speed``: v_s of the rolling-resistance tanh [m/s];
    * ``road``: a :class:`.road.Road` (height field, friction map, enveloping) whose
      contact plane under the wheel replaces the flat road (None: the flat road at
      ``geometry.road_height``).
    """

    def __init__(self, tire: Any, geometry: WheelGeometry | None = None, side: str = 'left',
                 convention: str = 'sae', wrench_frame: str = 'wheel',
                 pressure: float | None = None, temperature: float | None = None,
                 road_friction_scale: float = 1.0,
                 smoothing_speed: float = SMOOTHING_SPEED, road: Road | None = None) -> None:
        self.tire = tire = tire.mounted(side)   # the side's conicity and mirror image
        self.road = road
        self.geometry = geometry = (WheelGeometry.from_parameters(tire) if geometry is None
                                    else geometry)
        self.side = side
        self.convention = conventions.check(convention)
        self.wrench_frame = check_wrench_frame(wrench_frame)
        self.rolling_resistance = RollingResistance.from_parameters(tire)
        if not (smoothing_speed > 0.0):
            raise ParameterError('smoothing_speed', smoothing_speed, 'must be > 0')
        self.smoothing_speed = float(smoothing_speed)
        self.pressure, self.temperature = pressure, temperature
        self.road_friction_scale = float(road_friction_scale)
        try:
            self._law: tuple[float, float] | None = load_law(tire)
        except ParameterError as exc:
            self._law, self._law_error = None, exc
        self._conicity = float(tire['conicity'])   # the mounted tire's: by side
        self._sign = conventions.lateral_sign(convention)
        self._axis = geometry.axis
        lo, hi = geometry.quaternion_norm_range
        self._norm2 = (lo * lo, hi * hi)
        self._max_deflection = max_deflection(self.geometry.unloaded_radius)
        self._world = self.wrench_frame == 'world'
        self._rr = None if self.rolling_resistance.is_zero else self.rolling_resistance
        self._model = model_call(tire, self.convention, self.road_friction_scale, pressure,
                                 temperature, geometry.slip_speed_floor)

    # -- the way in -----------------------------------------------------------------------
    def inputs(self, position: Sequence[float], orientation: Sequence[float],
               linear_velocity: Sequence[float], angular_velocity: Sequence[float],
               load: float | None = None, plane: ContactPlane | None = None) -> ModelInputs:
        """
        Return the model's inputs for one wheel state.

        With a ``road``, the state is first put into the road frame of the contact plane
        under the wheel (:func:`.road.pose_on_plane`): the flat-road rules then hold on
        the tilted plane, and the inputs carry the plane's rotation and friction scale.
        A given ``plane`` (e.g. the simulator's, from a topic) takes the road's place.

        ``position`` [m] is the wheel centre in the world (z up), ``orientation`` the link
        quaternion ``(x, y, z, w)`` (world <- link), ``linear_velocity`` [m/s] and
        ``angular_velocity`` [rad/s] the twist in link axes. ``load`` [N] is the normal
        load (e.g. from a topic), or None to compute it from the deflection
        (``geometry.vertical_stiffness`` must then be given). Raises
        :class:`.kinematics.KinematicsError` for an unusable state.
        """
        road = self.road
        if road is None and plane is None:
            return self._inputs(position, orientation, linear_velocity, angular_velocity,
                                load)
        try:
            if plane is None:
                plane = road.contact_plane(position, heading_of(orientation, self._axis)
                                           if road.enveloping_length > 0.0 else (1.0, 0.0))
            pos, ori, q = pose_on_plane(plane, position, orientation,
                                        self.geometry.road_height)
            return self._inputs(pos, ori, linear_velocity, angular_velocity, load, q,
                                plane.friction)
        except (KinematicsError, TypeError, ValueError) as exc:
            # name the state as given (raises if that is unusable), else the road's reason
            self._inputs(position, orientation, linear_velocity, angular_velocity, load)
            raise KinematicsError(f'on the road plane {plane!r}: {exc}') from None

    def _inputs(self, position: Sequence[float], orientation: Sequence[float],
                linear_velocity: Sequence[float], angular_velocity: Sequence[float],
                load: float | None = None, road_rotation: tuple[float, ...] | None = None,
                friction: float = 1.0) -> ModelInputs:
        try:
            px, py, pz = position
            qx, qy, qz, qw = orientation
            vx_l, vy_l, vz_l = linear_velocity
            wx_l, wy_l, wz_l = angular_velocity
            finite = (isfinite(px) and isfinite(py) and isfinite(pz) and isfinite(qx)
                      and isfinite(qy) and isfinite(qz) and isfinite(qw)
                      and isfinite(vx_l) and isfinite(vy_l) and isfinite(vz_l)
                      and isfinite(wx_l) and isfinite(wy_l) and isfinite(wz_l))
        except (TypeError, ValueError, OverflowError):   # not 4 vectors of numbers
            finite = False
        geo = self.geometry
        n2 = qx * qx + qy * qy + qz * qz + qw * qw if finite else 0.0
        lo2, hi2 = self._norm2
        if not (finite and lo2 <= n2 <= hi2):
            # the checked path names the problem (and raises)
            check_state(geo, position, orientation, linear_velocity, angular_velocity)
            state = (position, orientation, linear_velocity, angular_velocity)
            raise KinematicsError(f'state = {state!r}: must be four vectors of numbers')
        if n2 != 1.0:
            inv = 1.0 / sqrt(n2)
            qx, qy, qz, qw = qx * inv, qy * inv, qz * inv, qw * inv
        # rotation world <- link (rows)
        xx, yy, zz = qx * qx, qy * qy, qz * qz
        xy, xz, yz = qx * qy, qx * qz, qy * qz
        wx, wy, wz = qw * qx, qw * qy, qw * qz
        r00, r01, r02 = 1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy)
        r10, r11, r12 = 2.0 * (xy + wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz - wx)
        r20, r21, r22 = 2.0 * (xz - wy), 2.0 * (yz + wx), 1.0 - 2.0 * (xx + yy)
        bx, by, bz = self._axis
        a0 = r00 * bx + r01 * by + r02 * bz
        a1 = r10 * bx + r11 * by + r12 * bz
        a2 = r20 * bx + r21 * by + r22 * bz
        cos_g = hypot(a0, a1)
        if cos_g < FLAT_WHEEL_COS:
            raise KinematicsError(flat_wheel(orientation))
        # world velocities (the angular one only for the camber rate, its z-cross term)
        v0 = r00 * vx_l + r01 * vy_l + r02 * vz_l
        v1 = r10 * vx_l + r11 * vy_l + r12 * vz_l
        v2 = r20 * vx_l + r21 * vy_l + r22 * vz_l
        w0 = r00 * wx_l + r01 * wy_l + r02 * wz_l
        w1 = r10 * wx_l + r11 * wy_l + r12 * wz_l
        inv_c = 1.0 / cos_g
        cx, cy = a1 * inv_c, -a0 * inv_c           # contact x; contact y is (-cy, cx, 0)
        height = pz - geo.road_height
        loaded = height * inv_c
        k = loaded * inv_c * a2
        lever = (k * a0, k * a1, -height)          # C is on the road
        deflection = geo.unloaded_radius - loaded
        if deflection > self._max_deflection:   # the rim on the road: refused (vertical_load)
            raise KinematicsError(deflection_fault(deflection, geo.unloaded_radius, height))
        rate = -(v2 * inv_c + height * a2 * (w0 * a1 - w1 * a0) * inv_c * inv_c * inv_c)
        vx = v0 * cx + v1 * cy
        vy = v1 * cx - v0 * cy
        omega = wx_l * bx + wy_l * by + wz_l * bz
        re = geo.unloaded_radius - geo.rolling_radius_factor * (
            deflection if deflection > 0.0 else 0.0)
        floor = geo.slip_speed_floor
        den = vx if vx >= 0.0 else -vx
        speed = den
        if den < floor:
            den = 0.5 * (vx * vx + floor * floor) / floor
        direction = vx / den
        direction = 1.0 if direction > 1.0 else (-1.0 if direction < -1.0 else direction)
        if load is None:
            law = self._law
            if law is None:
                raise self._law_error
            if deflection > 0.0:
                fz = law[0] * deflection + law[1] * rate
                if fz < 0.0:
                    fz = 0.0
            else:
                fz = 0.0
        else:
            fz = float(load)
            if not isfinite(fz):
                raise KinematicsError(f'load = {load!r}: must be finite')
        s = self._sign
        gamma = atan2(a2, cos_g)
        return _new(ModelInputs, (
            s * (vx - omega * re) / den, s * atan(-vy / den), gamma + self._conicity, fz,
            speed, direction, gamma, deflection, rate, loaded, omega, omega * re, re, den,
            (cx, cy), lever, (r00, r01, r02, r10, r11, r12, r20, r21, r22), vx, vy,
            road_rotation, friction))

    # -- the way back ---------------------------------------------------------------------
    def wrench(self, inputs: ModelInputs, result: Sequence[float]) -> tuple[Vec3, Vec3]:
        """
        Return (force, torque) at the wheel centre in the adapter's wrench frame.

        ``result`` is the model's result in SAE axes (its first six items ``fx, fy, fz,
        mx, my, mz``, as every registered model returns them, whatever the convention of
        its slips): ``my`` and ``mz`` are multiplied by ``inputs.direction`` (the model saw
        a forward speed; the share of ``mz`` that is a turn-slip ``spin_moment`` by
        sign(Vx) only, see :mod:`.turn_slip`), the rolling resistance My is added to
        ``my``, and the wrench is turned into ISO contact axes (``(Fx, -Fy, load)``,
        ``(Mx, -My, -Mz)``) and carried from the contact point to the centre.
        """
        fx, fy, fz, mx, my, mz = result[:6]
        # the model was given |Vx|: its own rolling-resistance moment (the Magic Formula's
        # My) opposes forward rolling; backwards it changes sign with the travel
        my = my * inputs.direction
        rr = self._rr
        if rr is not None and fz > 0.0:
            v = inputs.rolling_speed
            fr = rr.force(fz, v, self.pressure)
            my = my + tanh(v / self.smoothing_speed) * fr * inputs.loaded_radius
        # ISO contact axes: y left, z up. A turn-slip spin moment (the model's spin_moment,
        # :mod:`.turn_slip`) turns with the yaw, not the travel: back by sign(Vx) only
        spin = getattr(result, 'spin_moment', 0.0)
        if spin:
            mz = (mz - spin) * inputs.direction + (spin if inputs.vx >= 0.0 else -spin)
            fy, my, mz = -fy, -my, -mz
        else:
            fy, my, mz = -fy, -my, -mz * inputs.direction
        cx, cy = inputs.heading
        f0, f1 = cx * fx - cy * fy, cy * fx + cx * fy
        rx, ry, rz = inputs.lever_arm
        t0 = cx * mx - cy * my + ry * fz - rz * f1
        t1 = cy * mx + cx * my + rz * f0 - rx * fz
        t2 = mz + rx * f1 - ry * f0
        if self._world:
            q = inputs.road_rotation
            if q is not None:  # road axes to world axes
                return rotate(q, (f0, f1, fz)), rotate(q, (t0, t1, t2))
            return (f0, f1, fz), (t0, t1, t2)
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = inputs.rotation
        return ((r00 * f0 + r10 * f1 + r20 * fz, r01 * f0 + r11 * f1 + r21 * fz,
                 r02 * f0 + r12 * f1 + r22 * fz),
                (r00 * t0 + r10 * t1 + r20 * t2, r01 * t0 + r11 * t1 + r21 * t2,
                 r02 * t0 + r12 * t1 + r22 * t2))

    # -- both, with the tire's own model --------------------------------------------------
    def serve(self, position: Sequence[float], orientation: Sequence[float],
              linear_velocity: Sequence[float], angular_velocity: Sequence[float],
              load: float | None = None, transient: Any = None,
              stamp: float | None = None) -> WheelWrench:
        """
        Return the wrench of one wheel state with the tire's own model (in-process use).

        :meth:`inputs`, the model call of :func:`model_call` (the model's scalar path
        with this adapter's road friction, pressure and temperature and ``speed = |Vx|``;
        rolling backwards, with the tire's ``backward_coefficients``: ply steer turns
        round; below the slip-speed floor the zero-slip forces fade out,
        :mod:`.low_speed`), then :meth:`wrench`. With ``transient``, this wheel's
        :class:`.transient_wheel.TransientWheel` (same convention), and the message's
        ``stamp`` [s], the transient-slip stage runs around the model call: the inputs
        and result returned are then the transient ones.
        """
        i = self.inputs(position, orientation, linear_velocity, angular_velocity, load)
        if transient is not None:
            if stamp is None:
                raise ValueError('serve: a transient stage needs the stamp of the state')
            if transient.convention != self.convention:
                raise ValueError(f'serve: the transient stage is in {transient.convention!r} '
                                 f'axes, the adapter in {self.convention!r}')
            i = transient.before(i, stamp)
        result = self._model(i)
        if transient is not None:
            result = transient.after(i, result)
        force, torque = self.wrench(i, result)
        return WheelWrench(force, torque, i, result)


__all__ = ['ModelCall', 'ModelInputs', 'WheelStateAdapter', 'WheelWrench', 'model_call']
