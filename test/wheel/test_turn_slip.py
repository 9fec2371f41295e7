"""
Turn slip from a wheel's state (wheel/turn_slip.py) and its spin moment in the wrench.

The yaw rate of the wheel plane is recovered from a link angular velocity built as
psi_dot n + gamma_dot x_c + Omega a (the decomposition of the module), for cambered and
yawed wheels; phi is bounded through standstill; the wheel-state wrench turns the spin
moment with the yaw, not the travel, continuously through Vx = 0.
"""

import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import load_tire
from tire_model_ros.wheel.turn_slip import model_turn_slip, turn_slip, yaw_rate
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

UP = np.array([0.0, 0.0, 1.0])


def _rotation(yaw, camber):
    """World <- link: yaw about z, then roll (camber) about the heading."""
    cy, sy, cr, sr = math.cos(yaw), math.sin(yaw), math.cos(camber), math.sin(camber)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ rx


@pytest.mark.parametrize('yaw,camber', [(0.0, 0.0), (0.7, 0.05), (-2.0, -0.2), (3.0, 0.4)])
@pytest.mark.parametrize('psi_dot,spin,camber_rate', [(0.8, 30.0, 0.0), (-1.5, -12.0, 0.3),
                                                      (0.0, 50.0, -0.2)])
def test_yaw_rate_separates_yaw_from_spin_and_camber_rate(yaw, camber, psi_dot, spin,
                                                          camber_rate):
    rot = _rotation(yaw, camber)
    axis_link = np.array([0.0, 1.0, 0.0])
    a = rot @ axis_link
    x_c = np.cross(a, UP) / np.linalg.norm(np.cross(a, UP))
    w_world = psi_dot * UP + camber_rate * x_c + spin * a
    w_link = rot.T @ w_world
    omega = float(w_link @ axis_link)             # what the kinematics call the spin
    got = yaw_rate(tuple(rot.reshape(-1)), tuple(w_link), tuple(axis_link), omega)
    assert got == pytest.approx(psi_dot, abs=1e-12 * (1.0 + abs(spin)))


def test_turn_slip_is_bounded_through_standstill():
    floor = 1.0
    assert turn_slip(0.5, 10.0, 0.0, floor) == pytest.approx(0.05)
    assert turn_slip(0.5, -6.0, 8.0, floor) == pytest.approx(0.05)      # |V_c| = 10
    assert turn_slip(0.5, 0.0, 0.0, floor) == pytest.approx(1.0)        # 2 psi_dot / v_low
    # continuous at the floor, monotonic below it
    assert turn_slip(0.5, floor, 0.0, floor) == pytest.approx(0.5)
    below = [turn_slip(1.0, v, 0.0, floor) for v in np.linspace(0.0, floor, 11)]
    assert all(x >= y for x, y in zip(below, below[1:])) and max(below) <= 2.0 / floor
    assert model_turn_slip(0.3, 2.0) == 0.3 and model_turn_slip(0.3, -2.0) == -0.3
    assert model_turn_slip(0.3, 0.0) == 0.3


def test_the_spin_moment_turns_with_the_yaw_not_the_travel():
    tire = load_tire(D.tir_path('MagicFormula61_Parameters')).replace(
        {'evaluation_mode': 212})
    adapter = WheelStateAdapter(tire, wrench_frame='world')
    r0, cz = tire['geometry.unloaded_radius'], tire['geometry.vertical_stiffness']
    z = r0 - 4000.0 / cz
    torque = []
    for vx in (-0.2, -0.05, -1e-6, 0.0, 1e-6, 0.05, 0.2):
        i = adapter.inputs((0.0, 0.0, z), (0.0, 0.0, 0.0, 1.0), (vx, 0.0, 0.0),
                           (0.0, 0.0, 1.0), 4000.0)
        phi = turn_slip(yaw_rate(i.rotation, (0.0, 0.0, 1.0), (0.0, 1.0, 0.0), i.omega),
                        i.vx, i.vy, 1.0)
        out = tire.model.point(tire.coefficients, i.kappa, i.alpha, i.gamma, i.fz, 1.0, None,
                               i.speed, None, turn_slip=model_turn_slip(phi, i.vx))
        _, t = adapter.wrench(i, out)
        torque.append(t[2])
    assert all(tz < 0.0 for tz in torque)            # opposes the left yaw, either way
    # forward and reverse at the same speed: the same moment (no sign flip through 0);
    # at Vx = 0 exactly MFeval's shift SHyp (prop. to sign(Vx)^2) vanishes, hence the
    # larger moment there (magic_formula.md)
    for k in range(3):
        assert torque[k] == pytest.approx(torque[6 - k], rel=0.05), torque
    assert abs(torque[3]) >= max(abs(t) for t in torque)
