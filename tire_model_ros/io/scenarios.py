"""
Input-bag scenarios: per-wheel kinematics and loads of a car, for tests and demos.

Each scenario is a prescribed time history of every wheel's slip ratio, slip angle,
inclination and normal load at ``RATE`` Hz. The slips are ISO 8855 / REP 103, the node's
default axes (kappa > 0 driving, alpha > 0 when the wheel moves to its left). The loads
are static loads with quasi-static longitudinal and lateral transfer,
``dFz = m a h / L`` and ``m a h / (2 t)``, for a 1500 kg car (wheelbase 2.7 m, track 1.55 m,
CG height 0.55 m). These are inputs with a realistic shape, not a vehicle simulation
(that is the vehicle node's job). Each tick logs a wheel's load 5 ms before its
kinematics (both stamped with their log times).

The scenarios: ``slip_angle_sweep``, ``braking_lockup``, ``acceleration_spin``,
``braking_in_turn``, ``step_steer``, ``wheel_lift``, ``bad_data`` (NaN kinematics, a
stale load, out-of-domain slips, a non-finite load).

For a node with ``input: state`` the same scenario is written as wheel states
(:func:`wheel_states`): each wheel link's ``nav_msgs/Odometry`` is built so that the
wheel-state kinematics (:mod:`tire_model_ros.wheel.kinematics`) give back the scenario's
slips, inclination and, through the tire's vertical stiffness, its load: the wheel
heading along world x at ``STATE_SPEED``, rolled about it by the inclination, its centre
at the height ``(R0 - Fz/C_z) cos(gamma)`` with no vertical velocity (so the deflection
rate is 0 and the damping adds nothing), the lateral velocity ``V tan(alpha)`` and the
spin ``V (1 + kappa) / Re``. A wheel with no load is 1 cm above the road. The loads are
also written on ``W/load``, for ``load_source: topic``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np

from .bags import BagWriter, VECTOR3_STAMPED, WRENCH_STAMPED
from .cdr import encode_odometry, encode_stamped, ODOMETRY
from ..core.load_transfer import G, wheel_loads
from ..core.wheels import FOUR_WHEELS

RATE = 100.0                      #: messages per second and wheel on each topic
MASS = 1500.0                     #: [kg]
WHEELBASE, TRACK, CG_HEIGHT, CG_TO_FRONT = 2.7, 1.55, 0.55, 1.2   #: [m]
#: share of the lateral load transfer on each axle
FRONT_ROLL_SHARE, REAR_ROLL_SHARE = 0.55, 0.45
START_NS = 1_000_000_000          #: stamp of the first message (1 s)
LOAD_LEAD_NS = 5_000_000          #: loads lead kinematics by half a period (DDS does not
#: order messages across topics: the lead keeps a live replay in the recorded order)
STATE_SPEED = 20.0                #: forward speed of the wheel states [m/s]
#: wheel-centre positions (x, y) relative to the car's reference point [m]
WHEEL_OFFSETS = {'front_left': (CG_TO_FRONT, TRACK / 2), 'front_right': (CG_TO_FRONT, -TRACK / 2),
                 'rear_left': (CG_TO_FRONT - WHEELBASE, TRACK / 2),
                 'rear_right': (CG_TO_FRONT - WHEELBASE, -TRACK / 2)}


def loads(ax: np.ndarray, ay: np.ndarray) -> np.ndarray:
    """
    Per-wheel normal loads [N], shape (n, 4), for accelerations ax, ay [m/s^2] (ISO).

    Braking (ax < 0) moves load forward, a left turn (ay > 0) onto the right wheels.
    """
    return wheel_loads(mass=MASS, wheelbase=WHEELBASE, cg_to_front=CG_TO_FRONT,
                       track=TRACK, cg_height=CG_HEIGHT, front_roll_share=FRONT_ROLL_SHARE,
                       rear_roll_share=REAR_ROLL_SHARE, ax=ax, ay=ay, g=G)


def _time(duration: float) -> np.ndarray:
    return np.arange(int(round(duration * RATE))) / RATE


def _ramp(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    return np.clip((t - t0) / (t1 - t0), 0.0, 1.0)


def slip_angle_sweep() -> dict[str, np.ndarray]:
    """Constant speed, slip angle swept -12 to +12 deg on every wheel, light camber."""
    t = _time(6.0)
    alpha = np.radians(-12.0 + 24.0 * _ramp(t, 0.5, 5.5))
    ay = -np.clip(alpha * 40.0, -9.0, 9.0)
    return _pack(t, np.zeros((t.size, 4)), np.repeat(alpha[:, None], 4, 1),
                 np.full((t.size, 4), np.radians(-1.0)), loads(np.zeros_like(t), ay))


def braking_lockup() -> dict[str, np.ndarray]:
    """Straight braking, slip ratio ramped to -1 (locked) on every wheel."""
    t = _time(5.0)
    kappa = -_ramp(t, 0.5, 4.0) ** 2
    ax = -9.0 * np.minimum(1.0, -kappa * 8.0)
    return _pack(t, np.repeat(kappa[:, None], 4, 1), np.zeros((t.size, 4)),
                 np.zeros((t.size, 4)), loads(ax, np.zeros_like(t)))


def acceleration_spin() -> dict[str, np.ndarray]:
    """Rear-wheel drive launch: rear slip ratio rising to +1.5 (wheel spin)."""
    t = _time(4.0)
    rear = 1.5 * _ramp(t, 0.3, 3.5) ** 1.5
    kappa = np.column_stack([np.zeros_like(t), np.zeros_like(t), rear, rear])
    ax = 4.0 * np.minimum(1.0, rear * 10.0)
    return _pack(t, kappa, np.zeros((t.size, 4)), np.zeros((t.size, 4)),
                 loads(ax, np.zeros_like(t)))


def braking_in_turn() -> dict[str, np.ndarray]:
    """Steady left turn (ay = 5 m/s^2) with braking slip growing to -0.3 (combined slip)."""
    t = _time(5.0)
    kappa = -0.3 * _ramp(t, 1.0, 4.5)
    alpha = np.radians(np.array([-3.0, -3.0, -2.5, -2.5]))
    ax = -8.0 * np.minimum(1.0, -kappa * 10.0)
    return _pack(t, np.repeat(kappa[:, None], 4, 1), np.tile(alpha, (t.size, 1)),
                 np.zeros((t.size, 4)), loads(ax, np.full_like(t, 5.0)))


def step_steer() -> dict[str, np.ndarray]:
    """Step steer at 1 s: front slip angle rises to 4 deg (tau 0.1 s), rear lags behind."""
    t = _time(4.0)
    front = np.radians(-4.0) * (1 - np.exp(-np.clip(t - 1.0, 0, None) / 0.1))
    rear = np.radians(-3.0) * (1 - np.exp(-np.clip(t - 1.15, 0, None) / 0.2))
    alpha = np.column_stack([front, front, rear, rear])
    ay = 7.0 * front / np.radians(-4.0)
    return _pack(t, np.zeros((t.size, 4)), alpha, np.zeros((t.size, 4)),
                 loads(np.zeros_like(t), ay))


def wheel_lift() -> dict[str, np.ndarray]:
    """Hard left turn lifting the inner (left) rear wheel off the ground and back."""
    t = _time(4.0)
    ay = 9.5 * np.sin(np.pi * _ramp(t, 0.5, 3.5))
    fz = loads(np.zeros_like(t), ay)
    fz[:, 2] -= 2500.0 * np.sin(np.pi * _ramp(t, 1.2, 2.8)) ** 2  # anti-roll bar share
    alpha = np.tile(np.radians([-5.0, -5.0, -4.0, -4.0]), (t.size, 1))
    return _pack(t, np.zeros((t.size, 4)), alpha, np.zeros((t.size, 4)), fz)


def bad_data() -> dict[str, np.ndarray]:
    """Mild cornering with a segment of bad data on the front-left and rear-right wheels."""
    t = _time(3.0)
    alpha = np.tile(np.radians([-2.0, -2.0, -1.5, -1.5]), (t.size, 1))
    kappa = np.full((t.size, 4), 0.02)
    fz = loads(np.zeros_like(t), np.full_like(t, 3.0))
    data = _pack(t, kappa, alpha, np.zeros((t.size, 4)), fz)
    i0 = int(1.0 * RATE)
    data['kinematics'][i0:i0 + 5, 0, 0] = np.nan          # non-finite kappa
    data['kinematics'][i0 + 10, 0, 1] = np.inf            # non-finite alpha
    data['kinematics'][i0 + 20:i0 + 25, 3, 0] = -1.6      # braking beyond lock (clamped)
    data['kinematics'][i0 + 30:i0 + 33, 3, 1] = 2.2       # |alpha| > pi/2 (clamped)
    data['load'][i0 + 40, 3] = np.inf                     # non-finite load (kept: old one)
    data['load_ok'][i0 + 50:i0 + 70, 0] = False           # 0.2 s without loads: stale
    return data


def _pack(t: np.ndarray, kappa: np.ndarray, alpha: np.ndarray, gamma: np.ndarray,
          fz: np.ndarray) -> dict[str, np.ndarray]:
    return {'t': t, 'kinematics': np.stack([kappa, alpha, gamma], axis=2), 'load': fz,
            'load_ok': np.ones_like(fz, dtype=bool)}


SCENARIOS: dict[str, Callable[[], dict[str, np.ndarray]]] = {
    f.__name__: f for f in (slip_angle_sweep, braking_lockup, acceleration_spin,
                            braking_in_turn, step_steer, wheel_lift, bad_data)}


def wheel_states(data: dict[str, np.ndarray], wheel: str, unloaded_radius: float,
                 vertical_stiffness: float, rolling_radius_factor: float = 1.0 / 3.0
                 ) -> np.ndarray:
    """
    Return the wheel link states (n, 13) that reproduce a scenario's wheel inputs.

    Columns as :func:`.cdr.encode_odometry` takes them: position, orientation (x, y, z,
    w), twist linear and angular in the link frame (spin axis +y). The slips of
    ``data['kinematics']`` are ISO; ``unloaded_radius`` [m], ``vertical_stiffness``
    [N/m] and ``rolling_radius_factor`` are the tire's ``geometry.*`` values.
    """
    i = FOUR_WHEELS.index(wheel)
    t = data['t']
    kappa, alpha, gamma = (data['kinematics'][:, i, k] for k in range(3))
    fz = data['load'][:, i]
    loaded = fz > 0
    deflection = np.where(loaded, fz / vertical_stiffness, -0.01)
    with np.errstate(invalid='ignore'):
        height = np.where(loaded, (unloaded_radius - deflection) * np.cos(gamma),
                          unloaded_radius + 0.01)
        re = unloaded_radius - rolling_radius_factor * np.maximum(deflection, 0.0)
        v = STATE_SPEED
        vy_world = v * np.tan(alpha)
        c, s = np.cos(gamma), np.sin(gamma)
        dx, dy = WHEEL_OFFSETS[wheel]
        out = np.zeros((t.size, 13))
        out[:, 0], out[:, 1], out[:, 2] = v * t + dx, dy, height
        out[:, 3], out[:, 6] = np.sin(gamma / 2), np.cos(gamma / 2)   # roll about x
        # link velocity = R^T (V, Vy, 0) for the roll R_x(gamma)
        out[:, 7], out[:, 8], out[:, 9] = v, vy_world * c, -vy_world * s
        out[:, 11] = v * (1.0 + kappa) / re
    return out


def write_scenario(name: str, out: str | Path, storage: str = 'mcap',
                   namespace: str = '', input_kind: str = 'slips',
                   tire: object | None = None) -> int:
    """
    Write scenario ``name`` as an input bag for the node; returns the message count.

    ``input_kind`` is the node's ``input``: ``'slips'`` writes ``W/kinematics`` and ``W/load``;
    ``'state'`` writes ``W/state`` (:func:`wheel_states`, with the ``geometry.*`` of
    ``tire``, a TireParameters; None: the default preset) and ``W/load``.
    """
    if name not in SCENARIOS:
        raise ValueError(f'scenario {name!r}: must be one of {sorted(SCENARIOS)}')
    if input_kind not in ('slips', 'state'):
        raise ValueError(f"input {input_kind!r}: must be 'slips' or 'state'")
    data = SCENARIOS[name]()
    stamps = START_NS + np.round(data['t'] * 1e9).astype(np.int64)
    prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
    if input_kind == 'state':
        if tire is None:
            from ..core.presets import load_preset
            tire = load_preset('default')
        keys = ('unloaded_radius', 'vertical_stiffness', 'rolling_radius_factor')
        geometry = [tire[f'geometry.{k}'] for k in keys]
        if not (geometry[0] > 0 and geometry[1] > 0):
            raise ValueError(f'tire {tire.name!r}: a state scenario needs '
                             'geometry.unloaded_radius and geometry.vertical_stiffness > 0')
    rows = []
    for i, wheel in enumerate(FOUR_WHEELS):
        if input_kind == 'state':
            kin = encode_odometry(stamps + LOAD_LEAD_NS, 'world', f'{wheel}_wheel',
                                  wheel_states(data, wheel, *geometry))
            leaf, kin_type = 'state', ODOMETRY
        else:
            kin = encode_stamped(stamps + LOAD_LEAD_NS, f'{wheel}_hub',
                                 data['kinematics'][:, i])
            leaf, kin_type = 'kinematics', VECTOR3_STAMPED
        wrench = np.zeros((stamps.size, 6))
        wrench[:, 2] = data['load'][:, i]
        ld = encode_stamped(stamps, f'{wheel}_hub', wrench)
        for j in range(stamps.size):
            rows.append((int(stamps[j] + LOAD_LEAD_NS), i, f'{prefix}/{wheel}/{leaf}',
                         kin_type, kin[j]))
            if data['load_ok'][j, i]:
                rows.append((int(stamps[j]), i, f'{prefix}/{wheel}/load', WRENCH_STAMPED,
                             ld[j]))
    rows.sort(key=lambda r: (r[0], r[1]))
    with BagWriter(out, storage) as writer:
        for t, _, name_, msgtype, raw in rows:
            writer.write(name_, msgtype, t, raw)
    return len(rows)
