"""
The state-to-wrench path the node and the replay share (wheel/wheel_state.py).

The adapter's inputs are held to the readable reference of the kinematics
(test/fixtures/wheel_reference.py) at 1e-12, its wrench to the reference's
wrench_at_centre of the ISO wrench at 1e-9, over random states, and a few cases are
worked by hand.
"""

import math

from fixtures.wheel_reference import wheel_kinematics, wrench_at_centre
from hypothesis import given, settings
from hypothesis import strategies as st
import pytest
from tire_model_ros import evaluate, load_preset, ParameterError
from tire_model_ros.core.conventions import wrench_from_sae
from tire_model_ros.wheel.kinematics import KinematicsError, WheelGeometry
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

R0, CZ, DZ = 0.338, 2.3e5, 500.0
TIRE = load_preset('default').replace({
    'geometry.unloaded_radius': R0, 'geometry.vertical_stiffness': CZ,
    'geometry.vertical_damping': DZ, 'rolling_resistance.c0': 0.01, 'conicity': 0.002})
H = 0.32
RE = R0 - (R0 - H) / 3


def q_axis(axis, angle):
    s = math.sin(angle / 2)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def adapter(**kw):
    return WheelStateAdapter(TIRE, **kw)


unit = st.floats(-2.0, 2.0)
speeds = st.floats(-40.0, 40.0)
rates = st.floats(-150.0, 150.0)
STATES = {
    'p': st.tuples(st.floats(-100, 100), st.floats(-100, 100), st.floats(0.0, 0.5)),
    'q': st.tuples(unit, unit, unit, unit).filter(lambda q: sum(c * c for c in q) > 0.01),
    'v': st.tuples(speeds, speeds, speeds), 'w': st.tuples(rates, rates, rates),
    'axis': st.sampled_from(['+y', '-y', '+z', '-x', (0.2, 0.9, -0.1)]),
    'floor': st.sampled_from([0.5, 1.0, 2.0])}


@settings(max_examples=300, deadline=None)
@given(**STATES)
def test_the_fast_path_is_the_checked_kinematics(p, q, v, w, axis, floor):
    geo = WheelGeometry(R0, spin_axis=axis, road_height=0.01, slip_speed_floor=floor)
    try:
        k = wheel_kinematics(geo, p, q, v, w)
    except KinematicsError:
        with pytest.raises(KinematicsError, match='lies flat'):
            adapter(geometry=geo).inputs(p, q, v, w)
        return
    if k.deflection > 0.5 * R0:   # the rim on the road: refused (issue 23, item 6)
        with pytest.raises(KinematicsError, match='rim would be on the road'):
            adapter(geometry=geo).inputs(p, q, v, w)
        return
    for side, sign in (('left', 1.0), ('right', -1.0)):
        i = WheelStateAdapter(TIRE, geo, side).inputs(p, q, v, w)
        close = {'rel': 1e-12, 'abs': 1e-12}
        assert i.kappa == pytest.approx(k.kappa_sae, **close)
        assert i.alpha == pytest.approx(k.alpha_sae, **close)
        assert i.inclination == pytest.approx(k.inclination, **close)
        assert i.gamma == pytest.approx(k.inclination + sign * 0.002, **close)
        for name in ('deflection', 'deflection_rate', 'loaded_radius', 'speed', 'direction',
                     'omega', 'effective_radius', 'slip_denominator'):
            assert getattr(i, name) == pytest.approx(getattr(k, name), **close), name
        assert i.rolling_speed == pytest.approx(k.omega * k.effective_radius, **close)
        assert list(i.heading) == pytest.approx(k.contact_axes[0][:2], **close)
        assert list(i.lever_arm) == pytest.approx(k.lever_arm, **close)
        assert list(i.rotation) == pytest.approx([x for row in k.link_rotation for x in row],
                                                 **close)
        expect = max(0.0, CZ * k.deflection + DZ * k.deflection_rate) if k.in_contact else 0.0
        assert i.fz == pytest.approx(expect, rel=1e-12, abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(**STATES)
def test_the_wrench_is_the_iso_wrench_carried_to_the_centre(p, q, v, w, axis, floor):
    geo = WheelGeometry(R0, spin_axis=axis, slip_speed_floor=floor)
    try:
        k = wheel_kinematics(geo, p, q, v, w)
    except KinematicsError:
        return
    if k.deflection > 0.5 * R0:   # refused (the test above)
        return
    i = adapter(geometry=geo).inputs(p, q, v, w, load=4000.0)
    out = evaluate(TIRE, i.kappa, i.alpha, i.gamma, i.fz, speed=i.speed)
    rr = math.tanh(i.rolling_speed / 0.1) * 0.01 * 4000.0 * k.loaded_radius
    force, moment = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my + rr,
                                    out.mz * k.direction)
    for frame in ('wheel', 'world'):
        got = adapter(geometry=geo, wrench_frame=frame).wrench(i, out)
        want = wrench_at_centre(k, force, moment, frame)
        for a, b in zip(got, want):
            assert list(a) == pytest.approx(list(b), rel=1e-9, abs=1e-7)


def test_serve_is_inputs_evaluate_wrench_in_either_convention():
    state = ((3.0, -2.0, H), q_axis((0.1, 0.2, 0.97), 0.4), (15.0, 0.8, 0.05),
             (0.2, 14.0 / RE, -0.1))
    sae, iso = adapter(convention='sae'), adapter(convention='iso')
    a, b = sae.serve(*state), iso.serve(*state)
    assert (b.inputs.kappa, b.inputs.alpha) == (-a.inputs.kappa, -a.inputs.alpha)
    assert b.inputs.gamma == a.inputs.gamma and a.force == b.force and a.torque == b.torque
    i = a.inputs
    out = evaluate(TIRE, i.kappa, i.alpha, i.gamma, i.fz, speed=i.speed)
    assert a.result == out and (a.force, a.torque) == sae.wrench(i, out)


def test_an_upright_wheel_rolling_forward_by_hand():
    """A braking wheel heading world +y, its wrench worked out in world and wheel axes."""
    yaw = math.pi / 2                                 # heading world +y
    ad = adapter(wrench_frame='world')
    i = ad.inputs((1.0, 2.0, H), q_axis((0, 0, 1), yaw), (10.0, 0.0, 0.0),
                  (0.0, 9.0 / RE, 0.0), load=4000.0)
    assert i.kappa == pytest.approx(0.1) and i.alpha == pytest.approx(0.0, abs=1e-15)
    assert i.fz == 4000.0 and i.speed == pytest.approx(10.0) and i.direction == 1.0
    assert list(i.heading) == pytest.approx([0.0, 1.0], abs=1e-15)
    result = (-1000.0, 200.0, 4000.0, 10.0, 0.0, 30.0)    # SAE: fx back, fy right
    fr_my = 0.01 * 4000.0 * H * math.tanh(9.0 / 0.1)       # SAE My of the rolling resistance
    force, torque = ad.wrench(i, result)
    # ISO contact: (Fx, Fy, Fz) = (-1000, -200, 4000): in the world x_c = +y, y_c = -x
    assert list(force) == pytest.approx([200.0, -1000.0, 4000.0])
    # moment at C (ISO): (10, -fr_my, -30) -> world (fr_my, 10, -30); r = (0, 0, -H)
    # r x F = (-H * Fy_w ... ) = (0 * 4000 - (-H)(-1000), (-H)(200) - 0, 0)
    assert list(torque) == pytest.approx([fr_my - H * 1000.0, 10.0 - H * 200.0, -30.0])
    force_w, torque_w = adapter(wrench_frame='wheel').wrench(i, result)
    # link axes: link x = world +y, link y = world -x
    assert list(force_w) == pytest.approx([-1000.0, -200.0, 4000.0])
    assert list(torque_w) == pytest.approx([10.0 - H * 200.0, -(fr_my - H * 1000.0), -30.0])


def test_in_reverse_the_aligning_moment_changes_sign():
    ad = adapter(wrench_frame='world')
    fwd = ad.inputs((0.0, 0.0, H), (0, 0, 0, 1), (10.0, 0.0, 0.0), (0.0, 10 / RE, 0.0))
    rev = ad.inputs((0.0, 0.0, H), (0, 0, 0, 1), (-10.0, 0.0, 0.0), (0.0, -10 / RE, 0.0))
    assert fwd.direction == 1.0 and rev.direction == -1.0
    zero = (0.0,) * 5
    assert ad.wrench(fwd, zero + (50.0,))[1][2] == pytest.approx(-50.0)   # ISO -Mz
    assert ad.wrench(rev, zero + (50.0,))[1][2] == pytest.approx(50.0)
    # the rolling resistance turns with the spin: about +y (left) against a reverse roll
    assert ad.wrench(fwd, (0.0, 0.0, 4000.0, 0.0, 0.0, 0.0))[1][1] == pytest.approx(
        -0.01 * 4000.0 * H)
    assert ad.wrench(rev, (0.0, 0.0, 4000.0, 0.0, 0.0, 0.0))[1][1] == pytest.approx(
        0.01 * 4000.0 * H)


@pytest.mark.parametrize('field, index', [('position', 0), ('orientation', 1),
                                          ('linear_velocity', 2), ('angular_velocity', 3)])
@pytest.mark.parametrize('bad', [math.nan, math.inf])
def test_bad_states_are_named(field, index, bad):
    state = [[0.0, 0.0, H], [0.0, 0.0, 0.0, 1.0], [10.0, 0.0, 0.0], [0.0, 30.0, 0.0]]
    state[index][1] = bad
    with pytest.raises(KinematicsError, match=rf'{field}\[1\] = {bad!r}: must be finite'):
        adapter().inputs(*state)


def test_other_bad_inputs_are_named():
    ad = adapter()
    good = ((0.0, 0.0, H), (0.0, 0.0, 0.0, 1.0), (10.0, 0.0, 0.0), (0.0, 30.0, 0.0))
    with pytest.raises(KinematicsError, match='orientation'):
        ad.inputs(good[0], (0.0, 0.0, 0.0, 0.0), *good[2:])
    with pytest.raises(KinematicsError, match='position'):
        ad.inputs((0.0, 0.0), *good[1:])
    with pytest.raises(KinematicsError, match='lies flat'):
        ad.inputs(good[0], q_axis((1, 0, 0), math.pi / 2), *good[2:])
    with pytest.raises(KinematicsError, match='load = nan'):
        ad.inputs(*good, load=math.nan)
    with pytest.raises(ValueError, match='wrench_frame'):
        adapter(wrench_frame='contact')
    with pytest.raises(ValueError, match='axis convention'):
        adapter(convention='nwu')
    with pytest.raises(ValueError, match='side'):
        adapter(side='centre')
    with pytest.raises(ParameterError, match='tire.geometry.unloaded_radius'):
        WheelStateAdapter(load_preset('default').replace({'geometry.unloaded_radius': 0.0}))
