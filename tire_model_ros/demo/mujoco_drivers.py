"""
Driver scripts (maneuvers) for the MuJoCo car of :mod:`.mujoco_car`.

A :class:`Maneuver` gives the initial speed, the duration, an optional drop height and
gravity vector (a tilted one is a grade), and each step the road-wheel steer angle
(positive left) and the drive and brake torques of the four wheels from the time and the
car's state. The planar car's scripts are :mod:`.drivers`; these are their 3-D
counterparts, with a few that only a car with suspension and tire deflection can run
(``wheel_drop``, ``hold_on_grade``), and the standstill ones of the transient-slip model
(``stop_and_hold``, ``park_on_grade``). :data:`MANEUVERS` names them for
``mujoco_sim_node``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
import math
from typing import Any

import numpy as np

from . import roads
from .mujoco_car import CarState, Controls, G, grade_gravity

Script = Callable[[float, CarState], Any]


def _four(x: Any) -> tuple[float, float, float, float]:
    arr = np.broadcast_to(np.asarray(x, dtype=float), (4,))
    return tuple(float(v) for v in arr)  # type: ignore[return-value]


def _none(t: float, s: CarState) -> float:
    return 0.0


def _smoothstep(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


@dataclass
class Maneuver:
    """
    A driver script: steer, drive and brake as functions of (time, CarState).

    ``steer`` returns a road-wheel angle [rad]; ``drive`` and ``brake`` return four
    torques [N m] (FOUR_WHEELS order) or one for all four; brake values are capacities
    B >= 0 of the brake law. ``drop_height`` lifts the car above its rest position at
    t = 0; ``gravity`` (world) tilted simulates a grade (:func:`.mujoco_car.grade_gravity`).
    ``initial_yaw_rate`` [rad/s], ``initial_lateral_speed`` [m/s] and ``initial_steer``
    [rad] start the car turning (:meth:`.mujoco_car.MujocoCar.reset`). ``brake_start``
    [s] is when a maneuver that brakes to stop applies the brakes (None: it never does; a
    parked car's brakes hold it); the summary's stopping figures count from it.
    """

    name: str
    steer: Script
    drive: Script
    brake: Script
    initial_speed: float = 0.0
    duration: float = 5.0
    drop_height: float = 0.0
    gravity: tuple[float, float, float] = (0.0, 0.0, -G)
    initial_yaw_rate: float = 0.0
    initial_lateral_speed: float = 0.0
    initial_steer: float = 0.0
    brake_start: float | None = None
    #: the road (a :class:`.roads.DemoRoad`): heights and friction for the car and tires
    road: Any = None

    def controls(self, t: float, state: CarState) -> Controls:
        """Evaluate the three scripts."""
        return Controls(float(self.steer(t, state)), _four(self.drive(t, state)),
                        _four(self.brake(t, state)))


class SpeedHold:
    """Rear-wheel drive torque holding a target speed: ``T = gain (u_ref(t) - u)`` each."""

    def __init__(self, target: Callable[[float], float], gain: float = 400.0,
                 limit: float = 1500.0) -> None:
        self.target, self.gain, self.limit = target, gain, limit

    def __call__(self, t: float, s: CarState) -> tuple[float, float, float, float]:
        """Return the four drive torques [N m]."""
        torque = min(max(self.gain * (self.target(t) - s.u), -self.limit), self.limit)
        return (0.0, 0.0, torque, torque)


class YawRateSteer:
    """
    Constant-radius steering: feedforward L/R plus PI feedback on the yaw rate.

    The target yaw rate is ``u/R + (k_e e + k_d de/dt) / u`` with ``e`` the distance from
    the circle's ``centre`` minus R (outward positive): the path error then obeys
    ``e'' + k_d e' + k_e e = 0`` (defaults: 0.5 rad/s, damping 0.8).
    """

    def __init__(self, radius: float, wheelbase: float, centre: Sequence[float] = (0.0, 0.0),
                 kp: float = 0.05, ki: float = 0.5, k_e: float = 0.25,
                 k_d: float = 0.8) -> None:
        self.radius, self.wheelbase, self.centre = radius, wheelbase, np.asarray(centre)
        self.kp, self.ki, self.k_e, self.k_d = kp, ki, k_e, k_d
        self.integral, self.t_last = 0.0, None

    def __call__(self, t: float, s: CarState) -> float:
        """Return the road-wheel steer angle [rad]."""
        if self.t_last is not None and t < self.t_last:   # a new run: start over
            self.integral, self.t_last = 0.0, None
        rel = s.position[:2] - self.centre
        dist = float(np.hypot(*rel))
        c, sn = math.cos(s.yaw), math.sin(s.yaw)
        vel = np.array([c * s.u - sn * s.v, sn * s.u + c * s.v])
        rate = float(rel @ vel) / dist
        u = max(s.u, 1.0)
        target = s.u / self.radius + (self.k_e * (dist - self.radius) + self.k_d * rate) / u
        error = target - s.yaw_rate
        if self.t_last is not None:
            self.integral += error * (t - self.t_last)
        self.t_last = t
        return self.wheelbase / self.radius + self.kp * error + self.ki * self.integral


def braking(speed: float = 25.0, brake: Sequence[float] = (900, 900, 450, 450),
            start: float = 0.5, duration: float = 6.0, name: str = 'braking') -> Maneuver:
    """
    Brake in a straight line from ``speed``: brake capacities stepped on at ``start``.

    The default capacities [N m] decelerate the car at about 0.55 g, shared front to rear
    as the loads are under that deceleration: every tire stays well below its peak
    longitudinal force (no wheel locks; ``braking_lockup`` is the one that does).
    """
    b = np.asarray(brake, dtype=float)
    return Maneuver(name, _none, _none, lambda t, s: b if t >= start else 0.0, speed,
                    duration, brake_start=start)


def braking_lockup(speed: float = 25.0, duration: float = 5.0) -> Maneuver:
    """Brake from ``speed`` with capacities above what the road can hold: all four lock."""
    return braking(speed, (4000, 4000, 2500, 2500), 0.5, duration, 'braking_lockup')


def step_steer(angle: float = 0.03, speed: float = 20.0, start: float = 0.5,
               ramp: float = 0.1, duration: float = 3.0) -> Maneuver:
    """Steer to ``angle`` (positive left, negative right) over ``ramp`` s at held speed."""
    return Maneuver(f'step_steer_{"left" if angle >= 0 else "right"}',
                    lambda t, s: angle * _smoothstep((t - start) / ramp),
                    SpeedHold(lambda t: speed), _none, speed, duration)


def steady_steer(angle: float = 0.005, speed: float = 20.0, duration: float = 6.0
                 ) -> Maneuver:
    """Steer to a fixed ``angle`` in 0.5 s at a held ``speed`` (for steady-state checks)."""
    return Maneuver('steady_steer', lambda t, s: angle * _smoothstep(t / 0.5),
                    SpeedHold(lambda t: speed), _none, speed, duration)


def constant_radius(radius: float = 60.0, speed: float = 8.0, acceleration: float = 0.4,
                    duration: float = 20.0, wheelbase: float = 2.7, cg_to_rear: float = 1.5
                    ) -> Maneuver:
    """
    Drive a circle of ``radius`` (left) with the speed rising at ``acceleration``.

    The car starts on the circle in its kinematic turn: yaw rate ``u/R``, the rear axle
    rolling along the circle (CG sideslip ``b u/R``), the front wheels at ``L/R``, as the
    planar demo's constant_radius starts at its yaw rate. Starting straight, the driver's
    feedforward L/R at t = 0 is a step steer: its yaw transient, not the circle, would be
    the run's largest lateral acceleration.
    """
    return Maneuver('constant_radius', YawRateSteer(radius, wheelbase, (0.0, radius)),
                    SpeedHold(lambda t: speed + acceleration * t), _none, speed, duration,
                    initial_yaw_rate=speed / radius,
                    initial_lateral_speed=cg_to_rear * speed / radius,
                    initial_steer=wheelbase / radius)


def braking_in_turn(steer: float = 0.03, speed: float = 20.0,
                    brake: Sequence[float] = (500, 500, 270, 270), start: float = 1.5,
                    duration: float = 5.0) -> Maneuver:
    """Turn left steadily at ``speed`` (steer reached in 0.5 s), then brake from ``start``."""
    b, hold = np.asarray(brake, dtype=float), SpeedHold(lambda t: speed)

    def on(t: float) -> float:
        return min(1.0, max(0.0, (t - start) / 0.2))

    return Maneuver('braking_in_turn', lambda t, s: steer * _smoothstep(t / 0.5),
                    lambda t, s: np.asarray(hold(t, s)) * (1.0 - on(t)),
                    lambda t, s: b * on(t), speed, duration, brake_start=start)


def wheel_drop(height: float = 0.05, brake: float = 500.0, duration: float = 3.0
               ) -> Maneuver:
    """Drop the car at rest from ``height`` above its rest position, brakes on (settling)."""
    return Maneuver('wheel_drop', _none, _none, lambda t, s: brake, 0.0, duration, height)


def hold_on_grade(grade: float = 0.1, brake: float = 800.0, duration: float = 3.0
                  ) -> Maneuver:
    """Stand with the brakes on, on a road rising along +x by ``grade``."""
    return Maneuver('hold_on_grade', _none, _none, lambda t, s: brake, 0.0, duration,
                    0.0, grade_gravity(grade))


def stop_and_hold(speed: float = 7.5, acceleration: float = 2.5,
                  brake: Sequence[float] = (1000, 1000, 500, 500), start: float = 3.5,
                  ramp: float = 0.2, duration: float = 15.0) -> Maneuver:
    """
    From rest: accelerate to ``speed``, brake from ``start`` to a full stop, stay stopped.

    The rear wheels drive (a speed hold on ``acceleration`` t, capped at ``speed``); at
    ``start`` the drive stops and the brake capacities rise over ``ramp`` s (as a driver
    presses the pedal) and stay on to the end: about 10 s at a standstill.
    """
    b, hold = np.asarray(brake, dtype=float), SpeedHold(
        lambda t: min(speed, acceleration * t))
    return Maneuver('stop_and_hold', _none,
                    lambda t, s: hold(t, s) if t < start else 0.0,
                    lambda t, s: b * _smoothstep((t - start) / ramp), 0.0, duration,
                    brake_start=start)


def park_on_grade(grade: float = 0.1, brake: float = 800.0, duration: float = 10.0
                  ) -> Maneuver:
    """Stand parked with the brakes on, on a road rising along +x by ``grade`` (10 %)."""
    return Maneuver('park_on_grade', _none, _none, lambda t, s: brake, 0.0, duration,
                    0.0, grade_gravity(grade))


def parking(lock: float = 0.55, speed: float = 1.4, walk: float = 8.0, stop: float = 2.0,
            still: float = 8.0, period: float = 4.0) -> Maneuver:
    """
    Steer lock to lock (+-``lock`` rad, period ``period``) at walking pace, then at rest.

    From ``speed`` (1.4 m/s), for ``walk`` s the rear wheels hold it while the front wheels sweep
    sinusoidally from lock to lock; then the brakes stop the car over ``stop`` s and hold
    it, and for ``still`` s the wheels are steered lock to lock at a standstill, where
    only the tires' turn-slip moment (the parking torque) resists. The steering-axis
    moment of the front wheels is the figure (``mujoco_sim_node``'s summary).
    """
    hold = SpeedHold(lambda t: speed)
    brake_on = walk

    def steer(t: float, s: CarState) -> float:
        ramp = _smoothstep(t / 1.0)
        return lock * ramp * math.sin(2.0 * math.pi * t / period)

    return Maneuver('parking', steer,
                    lambda t, s: hold(t, s) if t < brake_on else 0.0,
                    lambda t, s: 800.0 * _smoothstep((t - brake_on) / 0.5),
                    speed, walk + stop + still)


def coast(speed: float = 0.0, duration: float = 1.0) -> Maneuver:
    """Roll (or stand) with no input at all."""
    return Maneuver('coast', _none, _none, _none, speed, duration)


# -- on a road of their own (:mod:`.roads`): the tires read it, the world shows it ----------
def speed_bump(speed: float = 8.0, duration: float = 2.5) -> Maneuver:
    """Drive at a held ``speed`` over a 0.1 m x 0.5 m bump at x = 8 m (both axles)."""
    return Maneuver('speed_bump', _none, SpeedHold(lambda t: speed), _none, speed, duration,
                    road=roads.speed_bump())


def ramp(grade: float = 0.15, speed: float = 6.0, brake_at: float = 3.0,
         brake: Sequence[float] = (1500, 1500, 900, 900), duration: float = 10.0
         ) -> Maneuver:
    """
    Drive up a ``grade`` ramp of the height field (not tilted gravity), stop and hold.

    The speed is held until ``brake_at`` (the whole car then on the full grade), then the
    drive stops and the brakes come on over 0.3 s and stay on.
    """
    b, hold = np.asarray(brake, dtype=float), SpeedHold(lambda t: speed, limit=2500.0)
    return Maneuver('ramp', _none, lambda t, s: hold(t, s) if t < brake_at else 0.0,
                    lambda t, s: b * _smoothstep((t - brake_at) / 0.3), speed, duration,
                    road=roads.ramp(grade))


def split_mu_braking(speed: float = 20.0, brake: Sequence[float] = (1000, 1000, 300, 300),
                     start: float = 0.5, duration: float = 6.0) -> Maneuver:
    """
    Brake fully from ``speed``, no steering, left wheels on mu 0.3, right on 1.0.

    The pedal goes to the floor in 0.2 s; the capacities are a front-biased brake's: the
    left front (on 0.3) locks, the right front brakes near its limit and the rears keep
    rolling, so the car yaws right and stops. Capacities that lock the rears too leave
    it no lateral grip, and it spins round.
    """
    b = np.asarray(brake, dtype=float)
    return Maneuver('split_mu_braking', _none, _none,
                    lambda t, s: b * _smoothstep((t - start) / 0.2), speed, duration,
                    road=roads.split_mu())


MANEUVERS: dict[str, Callable[[], Maneuver]] = {
    'braking': braking, 'braking_lockup': braking_lockup,
    'constant_radius': constant_radius, 'step_steer': step_steer,
    'step_steer_right': lambda: step_steer(-0.03), 'braking_in_turn': braking_in_turn,
    'wheel_drop': wheel_drop, 'steady_steer': steady_steer, 'hold_on_grade': hold_on_grade,
    'coast': coast, 'stop_and_hold': stop_and_hold, 'park_on_grade': park_on_grade,
    'parking': parking}
MANEUVERS.update({'speed_bump': speed_bump, 'ramp': ramp, 'split_mu_braking': split_mu_braking})

__all__ = ['MANEUVERS', 'Maneuver', 'SpeedHold', 'YawRateSteer', 'braking',
           'braking_in_turn', 'braking_lockup', 'coast', 'constant_radius', 'hold_on_grade',
           'park_on_grade', 'parking', 'ramp', 'speed_bump', 'split_mu_braking',
           'steady_steer', 'step_steer', 'stop_and_hold', 'wheel_drop']
