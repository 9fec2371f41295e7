"""
Where the MuJoCo car's tire wrenches come from: the protocol, and the package in process.

A wrench source is any callable ``source(t, states)`` that maps the four
:class:`.mujoco_car.WheelState` of one step (sim time ``t``) to four ``(force, torque)``
at the wheel centres, in world axes [N], [N m]. It may also have

* ``spin_damping()``: per wheel, ``c = -dT_spin/d(omega)`` [N m s/rad] of the tire's
  torque about the spin axis at the last call, for the car's implicit spin integration;
* ``outputs``: per wheel, the last call's :class:`TireOutput`, which the recording loop
  logs.

:class:`InProcessWrenchSource` computes the wrenches with the package itself, exactly
the path the tire node's ``input: state`` mode takes: per wheel a
:class:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter` (kinematics, the load from
the deflection, conicity by side, rolling resistance, the reverse factor on Mz, the
wrench carried to the centre) around the tire's registered model, with the
transient-slip stage :class:`~tire_model_ros.transient.wheel_stage.TransientWheel` per
wheel (a tire without carcass stiffnesses passes through it unchanged). The demo holds
no tire physics of its own. The DDS source, which asks the tire nodes, is in
:mod:`.mujoco_sim_node`; both use :class:`SpinJacobian` for the spin stabiliser.
"""

from __future__ import annotations

from collections.abc import Sequence
import math
from typing import Any, NamedTuple, Protocol

from .mujoco_car import WheelState, Wrench
from ..core.parameters import TireParameters
from ..core.wheels import default_sides, FOUR_WHEELS
from ..transient.relaxation import decay_integral, fade, springback_gain
from ..transient.wheel_stage import TransientWheel
from ..wheel.kinematics import quaternion_to_matrix, WheelGeometry
from ..wheel.wheel_state import ModelInputs, WheelStateAdapter

SPIN_JACOBIANS = ('local', 'zero_slip')
_KAPPA_STEP = 1e-5


class WrenchSource(Protocol):
    """The interface the car steps with (``spin_damping`` and ``outputs`` are optional)."""

    def __call__(self, t: float, states: Sequence[WheelState]) -> Sequence[Wrench]:
        """Return (force, torque) at each wheel centre, world axes."""


class TireOutput(NamedTuple):
    """One wheel's last exchange: the model's inputs and the wheel-centre wrench (world)."""

    inputs: ModelInputs
    force: tuple[float, float, float]    #: [N], world axes, at the wheel centre
    torque: tuple[float, float, float]   #: [N m], world axes, about the wheel centre
    result: Any = None                   #: the model's SAE result, when computed here


def contact_wrench(out: TireOutput) -> tuple[float, float, float, float]:
    """
    Return ``(Fx, Fy, Fz, Mz)`` of an output in its ISO contact axes (x forward, y left).

    The force is the same at C and at the centre; ``Mz`` about C is the centre's z moment
    less that of the force on the lever arm, about the road normal (on a road with a
    height field the world wrench is first turned into the road frame of the contact
    plane, in which the heading and lever arm are given).
    """
    cx, cy = out.inputs.heading
    (f0, f1, f2), torque = out.force, out.torque
    q = getattr(out.inputs, 'road_rotation', None)
    if q is not None:   # world to road axes: Q^T
        f0, f1, f2 = (q[0] * f0 + q[3] * f1 + q[6] * f2, q[1] * f0 + q[4] * f1 + q[7] * f2,
                      q[2] * f0 + q[5] * f1 + q[8] * f2)
        torque = (0.0, 0.0, q[2] * torque[0] + q[5] * torque[1] + q[8] * torque[2])
    rx, ry, _ = out.inputs.lever_arm
    return (cx * f0 + cy * f1, cx * f1 - cy * f0, f2,
            torque[2] - (rx * f1 - ry * f0))


class SpinJacobian:
    """
    The slope ``c = -dT_spin/d(omega)`` of a tire's spin torque, for the implicit spin.

    ``T_spin = -R_l Fx`` and ``kappa_sae = (Vx - omega Re)/D`` give ``c = R_l s Re / D``
    with ``s = -dFx/dkappa_sae`` of the tire's own model, by central differences: at the
    wheel's slip (``'local'``, two more model calls; clipped at 0 past the force peak) or
    at zero slip (``'zero_slip'``: the largest slope, so over-damped spin transients at
    high slip). Only the integrator uses it: any c >= 0 gives the same solution as the
    step shrinks.

    With transient slip in x (a :class:`~tire_model_ros.transient.wheel_stage.TransientWheel`
    and the step ``h``) the force depends on the spin through the deflection, ``u(t + h)
    = u e^(-a h) - (Vx - omega Re) g`` with ``a = |Vx|/sigma_kappa``, ``g = (1 - e^(-a
    h))/a``, and through the low-speed damping ``c_x w du/dt``, so ``c = R_l Re (s g /
    sigma_kappa + c_x w e^(-a h))``. It tends to the steady form as ``a h`` grows (``g ->
    1/a``) and to the carcass spring's ``R_l Re k_x h`` at standstill.
    """

    def __init__(self, tire: TireParameters, method: str = 'local',
                 road_friction_scale: float = 1.0) -> None:
        if method not in SPIN_JACOBIANS:
            raise ValueError(f'spin_jacobian = {method!r}: must be one of {list(SPIN_JACOBIANS)}')
        self.method = method
        self._point = tire.model.point
        self._model = tire.model
        self._co = tire.coefficients
        self._road = float(road_friction_scale)

    def __call__(self, i: ModelInputs, kappa_sae: float, alpha_sae: float,
                 transient: TransientWheel | None = None, step: float = 0.0) -> float:
        """
        Return c [N m s/rad] for inputs ``i`` at these SAE slips (0 in the air).

        ``transient`` is the wheel's transient stage (after its ``before``), ``step`` the
        time step [s] of the integration it feeds.
        """
        if i.fz <= 0.0:
            return 0.0
        k = kappa_sae if self.method == 'local' else 0.0
        lo = min(k - _KAPPA_STEP, 1.0 - 2 * _KAPPA_STEP)
        hi = min(k + _KAPPA_STEP, 1.0)
        point, co, road = self._point, self._co, self._road
        f_lo = point(co, lo, alpha_sae, i.gamma, i.fz, road, None, i.speed, None)[0]
        f_hi = point(co, hi, alpha_sae, i.gamma, i.fz, road, None, i.speed, None)[0]
        slope = max(-(f_hi - f_lo) / (hi - lo), 0.0)
        sigma = transient.diagnostics.sigma_kappa if transient is not None else 0.0
        if not (transient is not None and transient.active and sigma > 0.0):
            return i.loaded_radius * slope * i.effective_radius / i.slip_denominator
        speed = abs(i.vx)
        a = speed / sigma
        settings = transient.settings
        kx = transient.law.at(i.fz)[0]
        damping = 2.0 * settings.damping_ratio * math.sqrt(kx * settings.damping_mass) * fade(
            speed, settings.low_speed)
        # a step that unloads the carcass at low speed moves the state by more (springback)
        gain = springback_gain(transient.diagnostics.u, i.vx - i.rolling_speed, speed, sigma,
                               kx, self._friction(i), settings.low_speed)
        return i.loaded_radius * i.effective_radius * (
            slope * gain * decay_integral(a, step) / sigma + damping * math.exp(-a * step))

    def _friction(self, i: ModelInputs) -> float:
        """Return the longitudinal friction limit [N] the transient stage uses at ``i``."""
        return float(self._model.slip_properties(self._co, i.fz, self._road, None, i.speed,
                                                 None).longitudinal_friction)


def four_tires(tire: TireParameters | Sequence[TireParameters]) -> list[TireParameters]:
    """Return one tire per wheel (FOUR_WHEELS order) from one tire or four."""
    if isinstance(tire, TireParameters):
        return [tire] * 4
    tires = list(tire)
    if len(tires) != 4:
        raise ValueError(f'tires: {len(tires)} given, one or four expected')
    return tires


class InProcessWrenchSource:
    """
    Tire wrenches from the package in process: :class:`WheelStateAdapter` + the model.

    ``tire`` is one TireParameters for all four wheels or four (FOUR_WHEELS order), with
    ``geometry.unloaded_radius`` and ``geometry.vertical_stiffness`` given (the load
    comes from the deflection). ``spin_axis``, ``road_height`` and ``slip_speed_floor``
    are the settings of :class:`~tire_model_ros.wheel.kinematics.WheelGeometry`;
    ``spin_jacobian`` is :class:`SpinJacobian`'s method; ``transient`` the keyword
    settings of each wheel's :class:`~tire_model_ros.transient.wheel_stage.TransientWheel`
    (the tire's ``transient.*`` carcass stiffnesses switch it on; the sim time is the
    stamp); ``dt`` the car's time step (for the spin stabiliser); ``road`` the
    :class:`~tire_model_ros.wheel.road.Road` under the wheels (None: the flat road).
    """

    def __init__(self, tire: TireParameters | Sequence[TireParameters],
                 road_friction_scale: float = 1.0, spin_jacobian: str = 'local',
                 slip_speed_floor: float = 1.0, spin_axis: str = '+y',
                 road_height: float = 0.0, transient: dict[str, Any] | None = None,
                 dt: float = 1e-3, road: Any = None) -> None:
        self.tires = four_tires(tire)
        sides = default_sides(FOUR_WHEELS)
        self.adapters = [
            WheelStateAdapter(t, WheelGeometry.from_parameters(
                t, spin_axis, road_height, slip_speed_floor), side, 'sae', 'world',
                road_friction_scale=road_friction_scale, road=road)
            for t, side in zip(self.tires, sides)]
        self.transients = [TransientWheel(a.tire, 'sae',   # the tire mounted on its side
                                          road_friction_scale=road_friction_scale,
                                          **(transient or {})) for a in self.adapters]
        self.jacobians = [SpinJacobian(t, spin_jacobian, road_friction_scale)
                          for t in self.tires]
        self.dt = float(dt)
        self.outputs: list[TireOutput] = []
        self._damping: list[float] = [0.0] * 4

    def __call__(self, t: float, states: Sequence[WheelState]) -> list[Wrench]:
        """Return (force, torque) at each wheel centre, world axes."""
        outputs, damping = [], []
        wheels = zip(self.adapters, self.transients, self.jacobians, states)
        for adapter, stage, jacobian, s in wheels:
            served = adapter.serve(s.position, s.orientation, s.linear_velocity,
                                   s.angular_velocity, transient=stage, stamp=t)
            i = served.inputs
            outputs.append(TireOutput(i, served.force, served.torque, served.result))
            damping.append(jacobian(i, i.kappa, i.alpha, stage, self.dt))
        self.outputs, self._damping = outputs, damping
        return [(o.force, o.torque) for o in outputs]

    def spin_damping(self) -> list[float]:
        """Return -dT_spin/d(omega) of each wheel at the last call [N m s/rad]."""
        return list(self._damping)


class DdsWrenchSource:
    """
    The car's wrench source over DDS: wheel states out, the tire nodes' wrenches back.

    ``lockstep`` is the exchange (:class:`.mujoco_lockstep.StateLockstep`): called with a
    step's time and states, it returns the states sent and each wheel's (frame, wrench).

    Wrenches in the wheel link frame are turned into world axes with the state's own
    orientation. The local :class:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter`
    gives the kinematics for the records and the spin stabiliser, at the load the tire
    node answered (the wrench's world z force).
    """

    def __init__(self, lockstep: Any, tire: Any, slip_speed_floor: float,
                 dt: float = 1e-3, road: Any = None) -> None:
        self.lockstep = lockstep
        tires = four_tires(tire)
        self.adapters = [WheelStateAdapter(t, WheelGeometry.from_parameters(
            t, slip_speed_floor=slip_speed_floor), side, 'sae', 'world', road=road)
            for t, side in zip(tires, default_sides(FOUR_WHEELS))]
        #: the tire's transient stage, run locally for the records and the stabiliser
        self.transients = [TransientWheel(a.tire) for a in self.adapters]   # mounted
        self.jacobians = [SpinJacobian(t) for t in tires]
        self.dt = float(dt)
        self.outputs: list[TireOutput] = []
        self._damping = [0.0] * 4
        #: the last step's wrenches as the tire nodes sent them: (frame_id, six numbers)
        self.answers: list[tuple[str, tuple]] = []

    def __call__(self, t: float, states: Any) -> list[tuple[tuple, tuple]]:
        """Return the tire nodes' (force, torque) at each wheel centre, world axes."""
        _, answers = self.lockstep(t, states)
        self.answers = answers
        wrenches, outputs, damping = [], [], []
        for s, (frame, w), ad, tw, jac in zip(states, answers, self.adapters,
                                              self.transients, self.jacobians):
            force, torque = w[:3], w[3:]
            if frame != self.lockstep.world_frame:
                rot = quaternion_to_matrix(_unit(s.orientation))
                force, torque = _rotate(rot, force), _rotate(rot, torque)
            i = tw.before(ad.inputs(s.position, s.orientation, s.linear_velocity,
                                    s.angular_velocity, load=max(force[2], 0.0)), t)
            outputs.append(TireOutput(i, force, torque))
            damping.append(jac(i, i.kappa, i.alpha, tw, self.dt))
            wrenches.append((force, torque))
        self.outputs, self._damping = outputs, damping
        return wrenches

    def spin_damping(self) -> list[float]:
        """Return -dT_spin/d(omega) of each wheel at the last call [N m s/rad]."""
        return list(self._damping)


def _unit(q: Any) -> tuple[float, float, float, float]:
    n = sum(c * c for c in q) ** 0.5
    return tuple(c / n for c in q)  # type: ignore[return-value]


def _rotate(rot: Any, v: Any) -> tuple[float, float, float]:
    return tuple(rot[k][0] * v[0] + rot[k][1] * v[1] + rot[k][2] * v[2] for k in range(3))


__all__ = ['DdsWrenchSource', 'InProcessWrenchSource', 'SPIN_JACOBIANS', 'SpinJacobian',
           'TireOutput', 'WrenchSource', 'contact_wrench', 'four_tires']
