"""
The recording loop of the MuJoCo car, and the summary of a run.

:func:`simulate` steps a :class:`.mujoco_car.MujocoCar` through a
:class:`.mujoco_drivers.Maneuver` with any wrench source (:mod:`.wrench_sources`) and
records time histories; :func:`summary` gives the figures that mean something for the
maneuver: the peaks of one that steers, the stop of one that brakes, the creep of a car
that has come to rest.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
import math
import time
from typing import Any

import numpy as np

from .lockstep import stamp
from .mujoco_car import CarParameters, CarState, Controls, MujocoCar
from .mujoco_drivers import Maneuver
from .wrench_sources import contact_wrench

#: Scalar channels: time, chassis position and attitude, heading-axes speeds and
#: accelerations, yaw rate, steer, and the horizontal speed.
SCALARS = ('t', 'x', 'y', 'z', 'yaw', 'roll', 'pitch', 'u', 'v', 'r', 'ax', 'ay', 'steer',
           'speed')
#: Per-wheel channels (n, 4): suspension and spin joints, and the tire's exchange.
WHEEL_CHANNELS = ('slide', 'spring', 'spin', 'kappa', 'alpha', 'gamma', 'deflection',
                  'omega', 'fx', 'fy', 'fz', 'mz', 'carcass_u', 'carcass_v', 'force',
                  'torque')


#: Every figure :func:`summary` can give (each defined in docs/demo.md).
FIGURES = ('duration_s', 'distance_m', 'final_speed_mps', 'peak_lateral_acceleration_mps2',
           'peak_yaw_rate_radps', 'mean_deceleration_mps2', 'min_wheel_speed_radps',
           'stopping_distance_m', 'stopping_time_s', 'creep_m', 'creep_settled_m')
#: Road-wheel steer [rad] above which a run steers (the joint's own play is far below).
STEERS = 1e-3


class StopRun(Exception):
    """Raised by a wrench source (or a driver) to end a run early, e.g. on a signal."""


@dataclass
class History:
    """
    Time histories of a run (one row per step; wheel channels are (n, 4)).

    ``force`` and ``torque`` are (n, 4, 3): the wheel-centre wrenches in world axes.
    """

    maneuver: str
    dt: float
    data: dict[str, np.ndarray] = field(default_factory=dict)
    wall_time: float = 0.0            #: [s] for the whole run
    total_mass: float = 0.0           #: [kg]

    def __getitem__(self, key: str) -> np.ndarray:
        return self.data[key]

    @property
    def wall_per_simulated_second(self) -> float:
        """Return the wall time per simulated second [s/s]."""
        return self.wall_time / max(len(self.data['t']) * self.dt, 1e-12)


def simulate(maneuver: Maneuver, source: Any, dt: float = 1e-3,
             duration: float | None = None, params: CarParameters | None = None,
             car: MujocoCar | None = None,
             on_step: Callable[[MujocoCar, CarState, Controls], bool | None] | None = None
             ) -> History:
    """
    Run a maneuver in closed loop and record time histories.

    Recorded per step (SI; world axes unless said), at the start of the step: ``t``;
    chassis ``x, y, z``, ``yaw``, ``roll``, ``pitch``; ``u, v`` (heading axes), ``r`` the
    yaw rate, ``speed`` the horizontal speed; ``ax, ay`` (the CG's horizontal
    acceleration during the step, heading axes: MuJoCo's accelerometer plus gravity);
    ``steer``; per wheel ``slide`` (suspension position), ``spring`` (the slide's passive
    force, positive up), ``spin`` (joint rate) and, when the source keeps ``outputs``,
    the tire's ``kappa, alpha`` (SAE), ``gamma`` (the wheel's inclination), ``deflection``,
    ``omega``, ``fx, fy, fz, mz`` (ISO contact axes) and the ``force``, ``torque`` at the
    wheel centre (world); when it keeps ``transients`` (one transient-slip stage a wheel),
    ``carcass_u``, ``carcass_v``: the contact-point deflections [m] (SAE: v right).
    ``on_step(car, state, controls)`` runs after each step; when it returns True the run
    ends there, and when the source raises :class:`StopRun` it ends before that step
    (the histories hold the steps taken).
    """
    duration = maneuver.duration if duration is None else duration
    car = car or MujocoCar(params or CarParameters(), dt, maneuver.gravity)
    car.reset(maneuver.initial_speed, maneuver.drop_height, maneuver.gravity,
              maneuver.initial_yaw_rate, maneuver.initial_lateral_speed,
              maneuver.initial_steer)
    n = int(round(duration / dt))
    rec = {k: np.zeros(n) for k in SCALARS}
    rec.update({k: np.full((n, 4), np.nan) for k in WHEEL_CHANNELS[:-2]})
    rec['force'], rec['torque'] = np.full((n, 4, 3), np.nan), np.full((n, 4, 3), np.nan)
    d = car.data
    start = time.perf_counter()
    for i in range(n):
        try:
            state, used = car.step(maneuver.controls, source)
        except StopRun:
            rec = {k: v[:i] for k, v in rec.items()}
            break
        acc = car.acceleration()
        c, s = math.cos(state.yaw), math.sin(state.yaw)
        rot = d.xmat[car.chassis].reshape(3, 3)
        rec['t'][i] = state.t
        rec['x'][i], rec['y'][i], rec['z'][i] = state.position
        rec['yaw'][i], rec['u'][i], rec['v'][i] = state.yaw, state.u, state.v
        rec['r'][i], rec['speed'][i] = state.yaw_rate, math.hypot(state.u, state.v)
        rec['ax'][i], rec['ay'][i] = c * acc[0] + s * acc[1], -s * acc[0] + c * acc[1]
        rec['roll'][i] = math.atan2(rot[2, 1], rot[2, 2])
        rec['pitch'][i] = -math.asin(max(-1.0, min(1.0, rot[2, 0])))
        rec['steer'][i] = state.steer
        rec['slide'][i] = d.qpos[car.slide_qpos]
        rec['spring'][i] = d.qfrc_passive[car.slide_dofs]
        rec['spin'][i] = state.wheel_spin
        for j, stage in enumerate(getattr(source, 'transients', ()) or ()):
            if stage.active:
                rec['carcass_u'][i, j], rec['carcass_v'][i, j] = stage.state[:2]
        for j, o in enumerate(getattr(source, 'outputs', ()) or ()):
            k = o.inputs
            rec['kappa'][i, j], rec['alpha'][i, j] = _sae_slips(source, j, k)
            rec['gamma'][i, j], rec['deflection'][i, j] = k.inclination, k.deflection
            rec['omega'][i, j] = k.omega
            (rec['fx'][i, j], rec['fy'][i, j], rec['fz'][i, j],
             rec['mz'][i, j]) = contact_wrench(o)
            rec['force'][i, j], rec['torque'][i, j] = o.force, o.torque
        if on_step is not None and on_step(car, state, used):
            rec = {k: v[:i + 1] for k, v in rec.items()}
            break
    wall = time.perf_counter() - start
    return History(maneuver.name, dt, rec, wall, car.total_mass)


def _sae_slips(source: Any, j: int, k: Any) -> tuple[float, float]:
    """Return the SAE slips of wheel j's inputs (the adapters' convention may be ISO)."""
    adapters = getattr(source, 'adapters', None)
    sign = -1.0 if adapters is not None and adapters[j].convention == 'iso' else 1.0
    return sign * k.kappa, sign * k.alpha


def summary(h: History, maneuver: Maneuver | None = None, stop_speed: float = 1.0,
            settle_time: float = 0.5, rest_speed: float = 0.01, rest_settle: float = 1.0
            ) -> dict[str, float]:
    """
    Summarise a run: the figures that mean something for its maneuver (docs/demo.md).

    Every run: ``duration_s``, ``distance_m`` (the path of the chassis) and
    ``final_speed_mps``. A run that steers (above :data:`STEERS`):
    ``peak_lateral_acceleration_mps2`` and ``peak_yaw_rate_radps``, after ``settle_time``
    (the start-up settling of the suspension and spins, not the maneuver). A maneuver
    that brakes to stop (its ``brake_start``): ``mean_deceleration_mps2``, the speed lost
    from the brake's application to the stop (or to the end of the run) over that time, and
    ``min_wheel_speed_radps`` over it (0: a wheel locked); when the car stopped (the
    horizontal speed below ``rest_speed``), ``stopping_distance_m`` and
    ``stopping_time_s`` from the brake's application to that moment. Once the car came to
    rest, ``creep_m`` is the distance the chassis moved after that first moment of rest:
    for a car that drove (above ``stop_speed``), the first rest after that; for one that
    never did (parked), from its first moment at rest. It includes the car rocking on its
    springs as it settles; ``creep_settled_m`` is the distance moved from ``rest_settle``
    after that moment on (the creep proper), when the run lasts so long.
    """
    t, x, y = h['t'], h['x'], h['y']
    if not len(t):
        return {'duration_s': 0.0}
    steps = np.hypot(np.diff(x), np.diff(y)) if len(x) > 1 else np.zeros(0)
    out = {'duration_s': float(t[-1] + h.dt), 'distance_m': float(np.sum(steps)),
           'final_speed_mps': float(h['u'][-1])}
    if np.max(np.abs(h['steer'])) > STEERS:
        late = t >= min(settle_time, t[-1])
        out['peak_lateral_acceleration_mps2'] = float(np.max(np.abs(h['ay'][late])))
        out['peak_yaw_rate_radps'] = float(np.max(np.abs(h['r'][late])))
    brake_start = getattr(maneuver, 'brake_start', None)
    if brake_start is not None and brake_start <= t[-1]:
        out.update(_braking(h, steps, float(brake_start), rest_speed))
    first = _first_rest(h['speed'], stop_speed, rest_speed)
    if first is not None:
        out['creep_m'] = float(np.sum(steps[first:]))
        settled = int(np.searchsorted(t, t[first] + rest_settle))
        if settled < len(t):
            out['creep_settled_m'] = float(np.sum(steps[settled:]))
    return out


def _braking(h: History, steps: np.ndarray, brake_start: float, rest_speed: float
             ) -> dict[str, float]:
    """Return the figures of a stop from ``brake_start`` [s] (see :func:`summary`)."""
    t, speed = h['t'], h['speed']
    i = int(np.searchsorted(t, brake_start))
    rest = np.nonzero(speed[i:] < rest_speed)[0]
    j = i + int(rest[0]) if len(rest) else len(t) - 1
    out = {}
    if j > i:
        out['mean_deceleration_mps2'] = float((speed[i] - speed[j]) / (t[j] - t[i]))
    out['min_wheel_speed_radps'] = float(np.min(np.abs(h['spin'][i:j + 1])))
    if len(rest):
        out['stopping_distance_m'] = float(np.sum(steps[i:j]))
        out['stopping_time_s'] = float(t[j] - t[i])
    return out


def _first_rest(speed: np.ndarray, stop_speed: float, rest_speed: float) -> int | None:
    """Return the step the car first came to rest (after driving, if it drove), or None."""
    moved = np.nonzero(speed > stop_speed)[0]
    start = int(moved[0]) if len(moved) else 0
    rest = np.nonzero(speed[start:] < rest_speed)[0]
    return start + int(rest[0]) if len(rest) else None


def rest_time(h: History, stop_speed: float = 1.0, rest_speed: float = 0.01
              ) -> float | None:
    """Return the time [s] the car first came to rest, as :func:`summary` takes it."""
    first = _first_rest(h['speed'], stop_speed, rest_speed) if len(h['t']) else None
    return None if first is None else float(h['t'][first])


class Recorder:
    """Wraps a wrench source: keeps each step's states and wrenches for the bag."""

    def __init__(self, source: Any, world_frame: str) -> None:
        self.source = source
        self.world_frame = world_frame
        self.stamps: list[int] = []
        self.states: list[list[float]] = []
        self.wrenches: list[list[tuple]] = []
        self.frames: list[list[str]] = []

    @property
    def outputs(self) -> Any:
        """Return the wrapped source's outputs."""
        return getattr(self.source, 'outputs', ())

    @property
    def adapters(self) -> Any:
        """Return the wrapped source's adapters."""
        return getattr(self.source, 'adapters', None)

    @property
    def transients(self) -> Any:
        """Return the wrapped source's transient-slip stages."""
        return getattr(self.source, 'transients', ())

    def spin_damping(self) -> list[float]:
        """Return the wrapped source's spin damping."""
        return self.source.spin_damping()

    def __call__(self, t: float, states: Any) -> Any:
        """Call the source and record the exchange."""
        wrenches = self.source(t, states)
        self.stamps.append(stamp(t))
        self.states.append([x for s in states for x in (
            *s.position, *s.orientation, *s.linear_velocity, *s.angular_velocity)])
        answers = getattr(self.source, 'answers', None)
        if answers:   # over DDS: the wrenches as the tire nodes sent them
            self.frames.append([a[0] for a in answers])
            self.wrenches.append([a[1] for a in answers])
        else:
            self.frames.append([self.world_frame] * 4)
            self.wrenches.append([(*f, *q) for f, q in wrenches])
        return wrenches


__all__ = ['FIGURES', 'History', 'Recorder', 'SCALARS', 'StopRun', 'WHEEL_CHANNELS', 'rest_time',
           'simulate', 'summary']
