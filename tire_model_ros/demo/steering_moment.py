"""
The steering-axis moment of the MuJoCo car's front wheels, with and without turn slip.

The car's steer joints turn about the chassis z axis through the wheel centres
(:mod:`.mujoco_car`), so the moment the tire puts on the steering is the z component of
its wrench about the wheel centre, in world axes (the road is level). "With turn slip" is
what the wrench source gave during the run (the tire nodes with ``turn_slip: true``);
"without" re-evaluates the same recorded wheel states, at the same loads, with the
package's wheel-state path and no turn slip (:meth:`.wheel_state.WheelStateAdapter.serve`
gives the model none). The difference is the tires' turn-slip moment: at a standstill,
the parking torque (Pacejka 2012 sec. 4.3.4).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ..core.wheels import default_sides, FOUR_WHEELS
from ..wheel.kinematics import quaternion_to_matrix, WheelGeometry
from ..wheel.wheel_state import WheelStateAdapter

#: the front wheels' indices in FOUR_WHEELS order
FRONT = (0, 1)


class SteeringMoments(NamedTuple):
    """Time [s] and the front wheels' steering-axis moments [N m], (n, 2) each."""

    t: np.ndarray
    with_turn_slip: np.ndarray
    without_turn_slip: np.ndarray


def steering_moments(tire: Any, stamps: Any, states: Any, wrenches: Any, frames: Any,
                     world_frame: str, slip_speed_floor: float) -> SteeringMoments:
    """
    Return the front wheels' steering-axis moments of a recorded run.

    ``stamps`` [ns], and per step and wheel (FOUR_WHEELS order) the ``states`` (13 numbers:
    position, quaternion x y z w, linear and angular velocity in link axes), the
    ``wrenches`` (force and torque at the centre, six numbers) in ``frames``.
    """
    sides = default_sides(FOUR_WHEELS)
    adapters = {j: WheelStateAdapter(tire, WheelGeometry.from_parameters(
        tire, slip_speed_floor=slip_speed_floor), sides[j], 'sae', 'world') for j in FRONT}
    n = len(stamps)
    with_ts, without = np.zeros((n, 2)), np.zeros((n, 2))
    for k in range(n):
        row = states[k]
        for c, j in enumerate(FRONT):
            s = row[13 * j:13 * j + 13]
            w = wrenches[k][j]
            force, torque = np.asarray(w[:3], dtype=float), np.asarray(w[3:], dtype=float)
            if frames[k][j] != world_frame:
                rot = np.asarray(quaternion_to_matrix(s[3:7]))
                force, torque = rot @ force, rot @ torque
            with_ts[k, c] = torque[2]
            served = adapters[j].serve(s[0:3], s[3:7], s[7:10], s[10:13],
                                       load=max(float(force[2]), 0.0))
            without[k, c] = served.torque[2]
    return SteeringMoments(np.asarray(stamps, dtype=float) * 1e-9, with_ts, without)


def summary_lines(m: SteeringMoments, speed: Any, moving: float = 0.5,
                  still: float = 0.01) -> list[str]:
    """
    Return the summary's lines: the peak |moment|, with and without turn slip.

    Over the steps where the car's horizontal ``speed`` [m/s] is above ``moving`` (at
    walking pace), and where it is below ``still`` (at a standstill).
    """
    n = min(len(m.t), len(speed))
    v = np.asarray(speed, dtype=float)[:n]
    out = []
    for label, mask in (('walking pace', v > moving), ('standstill', v < still)):
        if not np.any(mask):
            continue
        a = float(np.max(np.abs(m.with_turn_slip[:n][mask])))
        b = float(np.max(np.abs(m.without_turn_slip[:n][mask])))
        out.append(f'  steering-axis moment, front wheels, {label}: peak |Mz| {a:.1f} N m '
                   f'with turn slip, {b:.1f} N m without')
    return out


__all__ = ['SteeringMoments', 'steering_moments', 'summary_lines']
