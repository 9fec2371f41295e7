"""
Scripted driver inputs for the demonstration vehicle, and a ROS-free simulation loop.

A maneuver gives the initial speed, the duration and, each step, the steer angle and the
drive and brake torques from the time and the vehicle state. :func:`simulate` runs a
maneuver with any source of tire wrenches: the tire node over DDS in ``vehicle_sim_node``,
or the core model in the tests.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .vehicle import Vehicle, VehicleParameters

Controls = tuple[float, np.ndarray, np.ndarray]   # steer [rad], drive [N m] (4), brake (4)


@dataclass(frozen=True)
class Maneuver:
    """A scripted maneuver."""

    name: str
    speed: float                                         #: initial speed [m/s]
    duration: float                                      #: [s]
    controls: Callable[[float, Vehicle], Controls]
    stop_speed: float = 0.0                              #: end early below this speed
    #: initial yaw rate [rad/s]: a run that starts on a curve starts turning with it
    yaw_rate: float = 0.0


def _cruise(vehicle: Vehicle, target: float, gain: float = 400.0) -> np.ndarray:
    """Return the rear-wheel drive torque of a proportional speed controller [N m]."""
    torque = max(0.0, gain * (target - vehicle.s.u) + 60.0)
    return np.array([0.0, 0.0, torque / 2, torque / 2])


def step_steer(steer: float = 0.03) -> Maneuver:
    """20 m/s, the front wheels steered to ``steer`` rad at 0.5 s (0.1 s ramp), held."""
    def controls(t: float, v: Vehicle) -> Controls:
        return (steer * min(1.0, max(0.0, (t - 0.5) / 0.1)), _cruise(v, 20.0), np.zeros(4))
    return Maneuver('step_steer', 20.0, 4.0, controls)


def constant_radius(radius: float = 60.0) -> Maneuver:
    """Cornering on a 60 m radius, speed rising from 8 m/s at 0.4 m/s^2 (yaw-rate feedback)."""
    def controls(t: float, v: Vehicle) -> Controls:
        target = 8.0 + 0.4 * t
        wheelbase = v.p.wheelbase
        steer = wheelbase / radius + 0.5 * (v.s.u / radius - v.s.r)
        return (min(steer, 0.3), _cruise(v, target, 800.0), np.zeros(4))
    return Maneuver('constant_radius', 8.0, 20.0, controls, yaw_rate=8.0 / radius)


def straight_braking(lockup: bool = False) -> Maneuver:
    """Braking from 25 m/s: 65/35 brake torque split ramped in 0.2 s, to a stop."""
    peak = np.array([3000.0, 3000.0, 1600.0, 1600.0]) if lockup else np.array(
        [900.0, 900.0, 480.0, 480.0])

    def controls(t: float, v: Vehicle) -> Controls:
        return 0.0, np.zeros(4), peak * min(1.0, t / 0.2)
    return Maneuver('braking_lockup' if lockup else 'braking', 25.0, 8.0, controls,
                    stop_speed=0.5)


def braking_in_turn() -> Maneuver:
    """Steady turn at 20 m/s (steer 0.03 rad), then moderate braking from 1.5 s."""
    brake = np.array([500.0, 500.0, 270.0, 270.0])

    def controls(t: float, v: Vehicle) -> Controls:
        on = min(1.0, max(0.0, (t - 1.5) / 0.2))
        return 0.03, _cruise(v, 20.0) * (1 - on), brake * on
    return Maneuver('braking_in_turn', 20.0, 5.0, controls, stop_speed=2.0)


MANEUVERS: dict[str, Callable[[], Maneuver]] = {
    'step_steer': step_steer, 'constant_radius': constant_radius,
    'braking': straight_braking, 'braking_lockup': lambda: straight_braking(True),
    'braking_in_turn': braking_in_turn}

Wrenches = Callable[[float, np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]


def simulate(params: VehicleParameters, maneuver: Maneuver, wrenches: Wrenches,
             dt: float = 0.002, on_step: Callable[[Vehicle], None] | None = None
             ) -> dict[str, np.ndarray]:
    """
    Run ``maneuver`` and return its time histories.

    ``wrenches(t, kappa, alpha, gamma, fz)`` gives the (4, 6) ISO wrenches and
    ``on_step(vehicle)`` is called after each step. Returns the time histories, one entry
    a step: the state at the step's end (``t``, ``x``, ``y``, ``yaw``, ``u``, ``v``, ``r``,
    ``ax``, ``ay``, ``omega``) and the step's inputs and wrenches, taken at its start,
    ``input_t`` (``fx``, ``fy``, ``fz``, ``steer``, ``kappa``, ``alpha``).
    """
    car = Vehicle(params, maneuver.speed)
    car.s.r = maneuver.yaw_rate
    log: dict[str, list] = {k: [] for k in ('t', 'x', 'y', 'yaw', 'u', 'v', 'r', 'ax', 'ay',
                                            'omega', 'input_t', 'fx', 'fy', 'fz', 'steer',
                                            'kappa', 'alpha')}
    steps = int(round(maneuver.duration / dt))
    for _ in range(steps):
        s = car.s
        t_inputs = s.t
        steer, drive, brake = maneuver.controls(s.t, car)
        kappa, alpha, gamma, fz = car.wheel_inputs(steer)
        w = wrenches(s.t, kappa, alpha, gamma, fz)
        car.step(dt, steer, drive, brake, w)
        for key, value in (('t', s.t), ('x', s.x), ('y', s.y), ('yaw', s.yaw), ('u', s.u),
                           ('v', s.v), ('r', s.r), ('ax', s.ax), ('ay', s.ay),
                           ('omega', s.omega.copy()), ('input_t', t_inputs),
                           ('fx', w[:, 0].copy()),
                           ('fy', w[:, 1].copy()), ('fz', fz), ('steer', steer),
                           ('kappa', kappa), ('alpha', alpha)):
            log[key].append(value)
        if on_step is not None:
            on_step(car)
        if s.u < maneuver.stop_speed:
            break
    return {k: np.array(v) for k, v in log.items()}


#: Peaks are reported from this time on [s]: the first steps settle the tires' slips.
SETTLE_S = 0.5


def summary(log: dict[str, np.ndarray], stop_speed: float = 1.0) -> dict[str, float]:
    """
    Summarise a run: peak lateral acceleration and yaw rate, distance, speeds.

    Also the mean deceleration, and the stopping distance when the run ended below
    ``stop_speed``. Peaks are taken after :data:`SETTLE_S` (from the start if the run is
    shorter), so that the settling of the first steps is not reported as a peak.
    """
    steps = np.hypot(np.diff(log['x']), np.diff(log['y'])) if len(log['x']) > 1 else []
    later = log['t'] >= SETTLE_S
    if not later.any():
        later = np.ones_like(log['t'], dtype=bool)
    out = {'duration_s': float(log['t'][-1]) if len(log['t']) else 0.0,
           'peak_lateral_acceleration_mps2': float(np.max(np.abs(log['ay'][later]))),
           'peak_yaw_rate_radps': float(np.max(np.abs(log['r'][later]))),
           'distance_m': float(np.sum(steps)), 'final_speed_mps': float(log['u'][-1]),
           'min_wheel_speed_radps': float(np.min(log['omega'])),
           'mean_deceleration_mps2': float(-np.mean(log['ax']))}
    if out['final_speed_mps'] < stop_speed:
        out['stopping_distance_m'] = out['distance_m']
    return out
