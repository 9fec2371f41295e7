"""
The demo cars' bags: every wheel's inputs and wrench, and the car's odometry, as rosbag2.

:func:`write_vehicle_bag` writes a run of the planar car (``vehicle_sim_node``: slips,
loads and wrenches in ISO axes), :func:`write_state_bag` a run of the MuJoCo car
(``mujoco_sim_node``: wheel states and the wrenches at the wheel centres). Sim-time
stamps: sim time t is stamp t + 1 s.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from .bags import BagWriter, VECTOR3_STAMPED, WRENCH_STAMPED
from .cdr import encode_odometry, encode_stamped, ODOMETRY
from ..core.wheels import FOUR_WHEELS

NS = 1_000_000_000
#: topic, frame and child frame of the planar vehicle's odometry (live and in the bag)
ODOM_TOPIC, ODOM_FRAME, BASE_FRAME = '/odom', 'odom', 'base_link'


def odometry_rows(log: dict[str, np.ndarray]) -> np.ndarray:
    """
    Return the vehicle's state as Odometry doubles, one row a step (``cdr.encode_odometry``).

    Position (x, y, 0) in ``odom``, the yaw as a quaternion about z, the body velocities
    (u, v, 0) and yaw rate (0, 0, r) in ``base_link``: the state at each step's end.
    """
    n = len(log['t'])
    rows = np.zeros((n, 13))
    rows[:, 0], rows[:, 1] = log['x'], log['y']
    rows[:, 5], rows[:, 6] = np.sin(log['yaw'] / 2), np.cos(log['yaw'] / 2)
    rows[:, 7], rows[:, 8], rows[:, 12] = log['u'], log['v'], log['r']
    return rows


def write_vehicle_bag(path: str, log: dict[str, np.ndarray]) -> int:
    """
    Write a bag of the run, sim-time stamps: every wheel's inputs and wrench, and odometry.

    Each step's kinematics, load and wrench carry the stamp they were exchanged with (the
    step's start, as the lockstep sent them); the vehicle's state after the step is
    ``/odom`` (nav_msgs/Odometry) at the step's end. Returns the number of messages.
    """
    stamps = np.round((log['input_t'] + 1.0) * NS).astype(np.int64)
    ends = np.round((log['t'] + 1.0) * NS).astype(np.int64)
    rows = [(int(t), ODOM_TOPIC, ODOMETRY, raw) for t, raw in zip(
        ends, encode_odometry(ends, ODOM_FRAME, BASE_FRAME, odometry_rows(log)))]
    for i, w in enumerate(FOUR_WHEELS):
        kin = np.column_stack([log['kappa'][:, i], log['alpha'][:, i], np.zeros(len(stamps))])
        load = np.zeros((len(stamps), 6))
        load[:, 2] = log['fz'][:, i]
        wr = np.zeros((len(stamps), 6))
        wr[:, 0], wr[:, 1], wr[:, 2] = log['fx'][:, i], log['fy'][:, i], log['fz'][:, i]
        for topic, mt, raws in ((f'/{w}/load', WRENCH_STAMPED, encode_stamped(stamps, '', load)),
                                (f'/{w}/kinematics', VECTOR3_STAMPED,
                                 encode_stamped(stamps, '', kin)),
                                (f'/{w}/wrench', WRENCH_STAMPED,
                                 encode_stamped(stamps, f'{w}_tire', wr))):
            rows += [(int(t), topic, mt, raw) for t, raw in zip(stamps, raws)]
    return _write(path, rows)


def write_state_bag(path: str, stamps: Sequence[int], states: Any, wrenches: Any,
                    frames: Sequence[Sequence[str]], odom: Sequence[tuple[int, tuple]],
                    namespace: str, world_frame: str,
                    extra: Sequence[tuple[int, str, str, bytes]] = ()) -> int:
    """
    Write every wheel's state and wrench and the chassis odometry; return the count.

    One step a row: ``stamps`` [ns], ``states`` the 13 Odometry doubles of each wheel
    (n, 4 * 13), ``wrenches`` each wheel's six numbers as sent (n, 4, 6) in the frame
    ``frames`` names (n, 4); ``odom`` (stamp, 13 doubles) of the chassis in
    ``world_frame``; ``extra`` bag rows ``(log_time_ns, topic, type, raw)`` written too.
    """
    prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
    stamps = np.array(stamps, dtype=np.int64)
    states = np.array(states).reshape(len(stamps), 4, 13)
    wrenches = np.array(wrenches, dtype=float).reshape(len(stamps), 4, 6)
    rows = []
    for i, w in enumerate(FOUR_WHEELS):
        raws = encode_odometry(stamps, world_frame, f'{w}_wheel', states[:, i])
        rows += [(int(t), f'{prefix}/{w}/state', ODOMETRY, r) for t, r in zip(stamps, raws)]
        wheel_frames = [f[i] for f in frames]
        for frame in sorted(set(wheel_frames)):
            take = np.array([f == frame for f in wheel_frames])
            raws = encode_stamped(stamps[take], frame, wrenches[take, i])
            rows += [(int(t), f'{prefix}/{w}/wrench', WRENCH_STAMPED, r)
                     for t, r in zip(stamps[take], raws)]
    if odom:
        raws = encode_odometry(np.array([o[0] for o in odom], dtype=np.int64), world_frame,
                               'base_link', np.array([o[1] for o in odom]))
        rows += [(o[0], '/odom', ODOMETRY, r) for o, r in zip(odom, raws)]
    rows += list(extra)
    return _write(path, rows)


def _write(path: str, rows: list[tuple[int, str, str, bytes]]) -> int:
    rows.sort(key=lambda r: r[0])
    with BagWriter(path) as writer:
        writer.write_many(rows)
    return len(rows)
