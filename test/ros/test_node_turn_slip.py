"""
Turn slip in tire_force_node (``input: state``): phi from a hand-built wheel's yaw rate.

A Magic Formula tire (MFeval's MF 6.1 example, ``evaluation_mode`` 212: no MFeval
low-speed fading, so the parking torque acts at standstill) on one upright wheel, heading
+x, rolling at 5 m/s forward or in reverse while yawing left (+z) or right. The node's
diagnostics give phi = psi_dot / |V_c| (SAE, positive turning left, in both directions
of travel); at standstill the wheel steered about its contact gets the parking torque:
finite, below the bound of Pacejka's eq. 4.94-4.95, opposing the yaw rate, and the one
the model gives at phi = 2 psi_dot / v_low (the low-speed rule of wheel/turn_slip.py),
none with ``turn_slip: false``. A Salaani tire says once that it ignores turn slip.
"""

import math

from fixtures import mf_data as D
from fixtures.ros_harness import NodeProcess, set_parameters, write_params
import numpy as np
import pytest
from test_node_state import StateDriver, values  # the state-input harness
from tire_model_ros import evaluate, load_tire

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')

S = 1_000_000_000
TIR = D.tir_path('MagicFormula61_Parameters')
TIRE = load_tire(TIR).replace({'evaluation_mode': 212})
FLOOR = 1.0                      # the node's slip_speed_floor (its default)


def start(ros, tmp_path, name, **params):
    params = {'input': 'state', 'wheels': ['front_left'], 'diagnostics_period': 0.2,
              'wrench_frame': 'world', 'qos': {'input': {'reliability': 'reliable'}},
              **params}
    proc = NodeProcess(write_params(tmp_path / f'{name}.yaml', name, name, **params), name,
                       namespace=name)
    drv = StateDriver(ros, name, ['front_left'])
    drv.wait_matched()
    return proc, drv


def wheel_state(speed, yaw_rate, load=4000.0):
    """Return an upright wheel heading +x at ``speed``, rolling freely, yawing at a rate."""
    r0, cz = TIRE['geometry.unloaded_radius'], TIRE['geometry.vertical_stiffness']
    deflection = load / cz
    re = r0 - deflection / 3.0                  # the package's default rolling radius
    omega = speed / re
    # link axes = world axes (no yaw, no camber): the twist is the world one
    return (0.0, 0.0, r0 - deflection), (0.0, 0.0, 0.0, 1.0), (speed, 0.0, 0.0), (
        0.0, omega, yaw_rate)


def test_phi_sign_left_right_forward_reverse_and_the_parking_torque(ros, tmp_path):
    name = 'turn_slip_mf'
    proc, drv = start(ros, tmp_path, name, tire_file=str(TIR),
                      tire={'evaluation_mode': 212})
    try:
        stamp = 10
        # the first state again until answered: matched on the driver's side is not yet
        # matched on the node's, and a loaded machine drops it in between
        for _ in range(20):
            drv.send('front_left', stamp * S, *wheel_state(5.0, 0.5))
            if drv.wrench_at('front_left', stamp * S, timeout=1.5) is not None:
                break
        for speed in (5.0, -5.0):
            for yaw in (0.5, -0.5):
                drv.send('front_left', stamp * S, *wheel_state(speed, yaw))
                assert drv.wrench_at('front_left', stamp * S) is not None, proc.output()
                want = f'{yaw / abs(speed):.6g}'
                report = drv.status(name, 'front_left',
                                    lambda st, w=want: {kv.key: kv.value for kv in st.values}
                                    .get('turn_slip_1pm') == w)
                assert report is not None, (speed, yaw, proc.output())
                assert report['turn_slip'] == 'on (from the wheel state)'
                stamp += 1
        # standstill, steered about the contact: the parking torque
        fz = 4000.0
        mu_y = evaluate(TIRE, 0.0, 0.0, 0.0, fz, speed=0.0).mu_y
        co = TIRE.coefficients
        mzp_inf = (co.QCRP1 * mu_y * co.UNLOADED_RADIUS * fz
                   * math.sqrt(fz / (co.LFZO * co.FNOMIN)) * co.LMP)   # (4.95)
        moments = {}
        for yaw in (1.0, -1.0):
            drv.send('front_left', stamp * S, *wheel_state(0.0, yaw, fz))
            msg = drv.wrench_at('front_left', stamp * S)
            assert msg is not None, proc.output()
            got = values(msg)
            assert np.all(np.isfinite(got))
            assert got[2] == pytest.approx(fz, rel=1e-9)
            tz = got[5]                                 # about world z (up), at the centre
            assert tz * yaw < 0.0, (yaw, tz)            # opposes the steering
            assert abs(tz) <= mzp_inf / math.sin(math.pi / 2 * co.QDRP1) * (1 + 1e-9)
            # by hand: the model at phi = psi_dot / D, D = v_low / 2 at V_c = 0; ISO z up
            ref = evaluate(TIRE, 0.0, 0.0, 0.0, fz, speed=0.0, turn_slip=2.0 * yaw / FLOOR)
            assert tz == pytest.approx(-ref.mz, rel=1e-9)
            moments[yaw] = tz
            stamp += 1
        assert moments[1.0] == pytest.approx(-moments[-1.0], rel=1e-12)
        # turn_slip false at runtime: no turn slip, no parking torque
        set_parameters(ros, name, {'turn_slip': False})
        drv.send('front_left', stamp * S, *wheel_state(0.0, 1.0, fz))
        msg = drv.wrench_at('front_left', stamp * S)
        assert msg is not None and abs(values(msg)[5]) < 1e-9 * mzp_inf
        report = drv.status(name, 'front_left', lambda st: any(
            kv.key == 'turn_slip' and kv.value.startswith('off') for kv in st.values)
            and not any(kv.key == 'turn_slip_1pm' for kv in st.values))
        assert report is not None      # off, and no stale phi shown
    finally:
        assert proc.stop() == 0, proc.output()


def test_a_model_without_turn_slip_says_so_once(ros, tmp_path):
    name = 'turn_slip_salaani'
    proc, drv = start(ros, tmp_path, name)
    try:
        drv.send('front_left', 5 * S, (0.0, 0.0, 0.3), (0.0, 0.0, 0.0, 1.0), (5.0, 0.0, 0.0),
                 (0.0, 16.0, 0.5))
        assert drv.wrench_at('front_left', 5 * S) is not None, proc.output()
        report = drv.status(name, 'front_left', lambda st: any(
            kv.key == 'turn_slip' for kv in st.values))
        assert report['turn_slip'].startswith('ignored: the salaani model has no turn slip')
        assert 'turn_slip_1pm' not in report
        # an unrelated runtime change does not repeat the notice
        set_parameters(ros, name, {'max_load_age': 0.2})
    finally:
        assert proc.stop() == 0, proc.output()
    assert proc.output().count('turn_slip: ignored') == 1, proc.output()
