"""
Hand-derived checks of the wheel kinematics (contact frame, slips, wrench transfer).

The kinematics are those of the readable reference (test/fixtures/wheel_reference.py),
which test_wheel_state.py holds the package's fast path to; the state checks are the
package's own (``check_state``, and the adapter that calls it).

Every expected number is worked out by hand in the test from the definitions, not from
the implementation. Quaternions are (x, y, z, w), world <- link.
"""

import math

from fixtures.wheel_reference import wheel_kinematics, wrench_at_centre
from hypothesis import given, settings
from hypothesis import strategies as st
import pytest
from tire_model_ros import evaluate, load_preset, ParameterError
from tire_model_ros.wheel.kinematics import (
    check_state,
    KinematicsError,
    slip_denominator,
    WheelGeometry,
)
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

R0 = 0.31
H = 0.30                               # centre height: deflection 0.01 m
RE = R0 - 0.01 / 3                     # the R0 - delta/3 rule
IDENTITY = (0.0, 0.0, 0.0, 1.0)
GEO = WheelGeometry(unloaded_radius=R0)
TIRE = load_preset('goodyear_p225_60r16')
TIRE0 = TIRE.replace({'ply_steer': 0.0})


def q_axis(axis, angle):
    s = math.sin(angle / 2)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def kin(v=(10.0, 0.0, 0.0), w=(0.0, 10.0 / RE, 0.0), q=IDENTITY, p=(1.0, 2.0, H), geo=GEO):
    return wheel_kinematics(geo, p, q, v, w)


def flat(x):
    if isinstance(x, (tuple, list)):
        return [y for item in x for y in flat(item)]
    return [x]


def approx(x, rel=1e-12, tol=1e-12):
    return pytest.approx(flat(x) if isinstance(x, (tuple, list)) else x, rel=rel, abs=tol)


def same(a, b, tol=1e-12):
    return flat(a) == approx(flat(b), tol=tol)


# -- slips ---------------------------------------------------------------------------------


def test_pure_rolling_has_zero_slip_and_an_identity_contact_frame():
    k = kin()
    assert k.kappa_sae == approx(0.0) and k.kappa_iso == approx(0.0)
    assert k.alpha_sae == 0.0 and k.inclination == 0.0
    assert same(k.contact_point, (1.0, 2.0, 0.0))
    assert same(k.contact_axes, ((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    assert same(k.contact_quaternion, IDENTITY)
    assert k.loaded_radius == approx(H) and k.deflection == approx(0.01)
    assert k.effective_radius == approx(RE) and k.omega == approx(10.0 / RE)
    assert same(k.lever_arm, (0.0, 0.0, -H))
    assert k.in_contact and k.speed == 10.0 and k.direction == 1.0


def test_locked_wheel_has_kappa_sae_one():
    k = kin(w=(0.0, 0.0, 0.0))
    assert k.kappa_sae == approx(1.0) and k.kappa_iso == approx(-1.0)
    assert k.slip_velocity_x == approx(10.0)
    assert evaluate(TIRE, k.kappa_sae, k.alpha_sae, 0.0, 4000.0).fx < 0  # pushes back


def test_driving_slip():
    k = kin(w=(0.0, 11.0 / RE, 0.0))          # R omega = 11 at u = 10: -0.1 SAE
    assert k.kappa_sae == approx(-0.1) and k.kappa_iso == approx(0.1)
    assert evaluate(TIRE, k.kappa_sae, 0.0, 0.0, 4000.0).fx > 0


def test_lateral_sliding_gives_the_slip_angle_and_a_restoring_force():
    k = kin(v=(10.0, 1.0, 0.0))               # moving to the left
    assert k.alpha_iso == approx(math.atan(0.1)) and k.alpha_sae == approx(-math.atan(0.1))
    assert k.vy == approx(1.0) and k.slip_velocity_y == approx(1.0)
    fy_sae = evaluate(TIRE, k.kappa_sae, k.alpha_sae, 0.0, 4000.0).fy
    assert fy_sae > 1000.0                    # SAE y is right: pushed right


@pytest.mark.parametrize('gamma', [0.1, -0.07])
def test_a_wheel_rolled_about_its_heading(gamma):
    k = kin(q=q_axis((1, 0, 0), gamma))
    # rotating +y about +x by gamma lifts the left end of the axle: the top leans right
    assert k.inclination == approx(gamma)
    assert k.loaded_radius == approx(H / math.cos(gamma))
    assert k.deflection == approx(R0 - H / math.cos(gamma))
    # the wheel plane's downward radial line: rotated -z = (0, sin g, -cos g)
    assert same(k.contact_point, (1.0, 2.0 + H * math.tan(gamma), 0.0))
    assert same(k.lever_arm, (0.0, H * math.tan(gamma), -H))
    assert same(k.contact_axes, ((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    # the package: camber with the top leaning right pushes right (SAE Fy > 0)
    fy = evaluate(TIRE, 0.0, 0.0, k.inclination, 4000.0).fy - evaluate(
        TIRE, 0.0, 0.0, 0.0, 4000.0).fy
    assert math.copysign(1.0, fy) == math.copysign(1.0, gamma)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4).filter(
    lambda q: 0.1 < sum(c * c for c in q)))
def test_the_inclination_is_chronos_camber_number(q):
    """
    Chrono's ``ChTire::CalculateKinematics`` camber, atan2(n.z, n.y), is the same number.

    Written from Chrono's steps: X = a x Z normalised, Y = Z x X, n the spin axis a in
    (X, Y, Z); the docstring of wheel/kinematics.py states the agreement (issue 21 item 8).
    """
    norm = math.sqrt(sum(c * c for c in q))
    x, y, z, w = (c / norm for c in q)
    a = (2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x))  # R @ (0, 1, 0)
    horizontal = math.hypot(a[0], a[1])
    if horizontal < 0.2:                  # nearly flat: refused by the package
        return
    big_x = (a[1] / horizontal, -a[0] / horizontal, 0.0)    # a x (0, 0, 1), normalised
    big_y = (-big_x[1], big_x[0], 0.0)                      # (0, 0, 1) x X
    n_y = a[0] * big_y[0] + a[1] * big_y[1]
    camber = math.atan2(a[2], n_y)
    k = kin(q=(x, y, z, w), p=(0.0, 0.0, 0.2))
    assert k.inclination == pytest.approx(camber, abs=1e-14)


def test_yawed_and_translated_frames_give_the_same_slips():
    ref = kin(v=(10.0, 0.8, -0.1), w=(0.3, 9.0 / RE, 0.2))
    for yaw in (0.4, math.pi / 2, 2.5, -1.0):
        k = kin(v=(10.0, 0.8, -0.1), w=(0.3, 9.0 / RE, 0.2), q=q_axis((0, 0, 1), yaw),
                p=(-50.0, 300.0, H))
        for name in ('kappa_sae', 'alpha_sae', 'inclination', 'deflection', 'vx', 'vy',
                     'omega', 'deflection_rate'):
            assert getattr(k, name) == approx(getattr(ref, name), tol=1e-12), name
        c, s = math.cos(yaw), math.sin(yaw)
        assert same(k.contact_axes, ((c, s, 0), (-s, c, 0), (0, 0, 1)))
        assert same(k.contact_quaternion, (0, 0, math.sin(yaw / 2), math.cos(yaw / 2)))
        assert same(k.contact_point, (-50.0, 300.0, 0.0))


def test_road_height_shifts_the_contact_only():
    geo = WheelGeometry(unloaded_radius=R0, road_height=-2.0)
    k = kin(p=(0.0, 0.0, H - 2.0), geo=geo)
    assert same(k.contact_point, (0.0, 0.0, -2.0)) and k.deflection == approx(0.01)


# -- reverse -------------------------------------------------------------------------------


def test_reverse_pure_rolling_has_zero_slip():
    k = kin(v=(-10.0, 0.0, 0.0), w=(0.0, -10.0 / RE, 0.0))
    assert k.kappa_sae == approx(0.0) and k.omega < 0 and k.direction == -1.0
    assert k.speed == 10.0


def test_braking_in_reverse_pushes_against_the_motion():
    half = kin(v=(-10.0, 0.0, 0.0), w=(0.0, -5.0 / RE, 0.0))
    assert half.kappa_sae == approx(-0.5)     # (u - R omega) / |u| = (-10 + 5) / 10
    locked = kin(v=(-10.0, 0.0, 0.0), w=(0.0, 0.0, 0.0))
    assert locked.kappa_sae == approx(-1.0)
    for k in (half, locked):
        assert evaluate(TIRE, k.kappa_sae, k.alpha_sae, 0.0, 4000.0).fx > 1000.0


def test_reverse_lateral_sliding_to_the_left_is_pushed_right():
    k = kin(v=(-10.0, 1.0, 0.0), w=(0.0, -10.0 / RE, 0.0))
    assert k.alpha_iso == approx(math.atan(0.1))
    out = evaluate(TIRE0, k.kappa_sae, k.alpha_sae, 0.0, 4000.0)
    assert out.fy > 1000.0                    # SAE: to the right
    # The same tire turned around rolls forward with velocity (10, -1) in its own axes;
    # its trail is behind C in its travel direction. The direction factor gives that Mz.
    turned = evaluate(TIRE0, 0.0, kin(v=(10.0, -1.0, 0.0)).alpha_sae, 0.0, 4000.0)
    assert k.direction * out.mz == approx(turned.mz, rel=1e-9)
    assert turned.mz > 0                       # SAE z down: ISO Mz < 0, clockwise


# -- spin axes -----------------------------------------------------------------------------


def test_spin_axis_minus_y():
    # link turned 180 deg about z: link -y is world +y, link -x is the heading (world +x)
    geo = WheelGeometry(unloaded_radius=R0, spin_axis='-y')
    k = kin(v=(-10.0, 0.0, 0.0), w=(0.0, -10.0 / RE, 0.0), q=q_axis((0, 0, 1), math.pi),
            geo=geo)
    assert same(k.contact_axes, ((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    assert k.omega == approx(10.0 / RE) and k.vx == approx(10.0)
    assert k.kappa_sae == approx(0.0, tol=1e-12) and k.alpha_sae == approx(0.0, tol=1e-12)


def test_spin_axis_plus_z():
    # link turned -90 deg about x: link z is world +y (left), link y is world -z
    geo = WheelGeometry(unloaded_radius=R0, spin_axis='+z')
    q = q_axis((1, 0, 0), -math.pi / 2)
    k = kin(v=(10.0, 0.0, 1.0), w=(0.0, 0.0, 9.0 / RE), q=q, geo=geo)
    # world velocity (10, 1, 0): link z is world +y
    assert k.vx == approx(10.0) and k.vy == approx(1.0) and k.vz == approx(0.0, tol=1e-12)
    assert k.omega == approx(9.0 / RE) and k.kappa_sae == approx(0.1)
    assert k.alpha_iso == approx(math.atan(0.1)) and k.inclination == approx(0.0, tol=1e-12)
    assert k.loaded_radius == approx(H)


def test_spin_axis_as_a_vector_is_normalised():
    geo = WheelGeometry(unloaded_radius=R0, spin_axis=(0.0, 3.0, 0.0))
    assert geo.axis == (0.0, 1.0, 0.0)
    assert kin(geo=geo) == kin()


# -- validation ----------------------------------------------------------------------------


@pytest.mark.parametrize('scale', [2.5, 1e-2, 1e2, 1 + 1e-9])
def test_non_unit_quaternions_are_normalised(scale):
    q = q_axis((0.6, 0.0, 0.8), 0.3)
    ref, k = kin(q=q), kin(q=tuple(scale * c for c in q))
    for a, b in zip(ref[:-2], k[:-2]):
        assert same(a, b, tol=1e-12)


@pytest.mark.parametrize('q', [(0, 0, 0, 0), (0, 0, 0, 1e-4), (0, 0, 0, 1e4)])
def test_zero_or_absurd_quaternions_are_rejected(q):
    with pytest.raises(KinematicsError, match='orientation'):
        kin(q=q)


GOOD_STATE = {'position': (1.0, 2.0, H), 'orientation': (0.0, 0.0, 0.0, 1.0),
              'linear_velocity': (10.0, 0.0, 0.0), 'angular_velocity': (0.0, 30.0, 0.0)}


@pytest.mark.parametrize('field, index', [(f, k) for f, v in GOOD_STATE.items()
                                          for k in range(len(v))])
@pytest.mark.parametrize('bad', [math.nan, math.inf])
def test_a_non_finite_component_is_named_by_check_state_and_the_adapter(field, index, bad):
    """Each of the 13 numbers of a state, NaN or inf: the error names it and its value."""
    state = {f: list(v) for f, v in GOOD_STATE.items()}
    state[field][index] = bad
    want = rf'{field}\[{index}\] = {bad!r}: must be finite'
    with pytest.raises(KinematicsError, match=want) as info:
        check_state(GEO, **state)
    assert isinstance(info.value, ValueError)
    adapter = WheelStateAdapter(TIRE.replace({'geometry.unloaded_radius': R0}), GEO)
    with pytest.raises(KinematicsError, match=want):
        adapter.inputs(*state.values())


def test_check_state_returns_the_state_as_floats_the_quaternion_normalised():
    c, q, v, w = check_state(GEO, (1, 2, H), (0.0, 0.0, 0.0, 2.0), (10, 0, 0), (0, 30, 0))
    assert (c, q, v, w) == ((1.0, 2.0, H), (0.0, 0.0, 0.0, 1.0), (10.0, 0.0, 0.0),
                            (0.0, 30.0, 0.0))
    assert all(type(x) is float for x in (*c, *q, *v, *w))


@pytest.mark.parametrize('state, match', [
    (((1.0, 2.0), IDENTITY, (1, 0, 0), (0, 1, 0)), r'position = \(1.0, 2.0\): must be 3'),
    (((1, 2, H), (0, 0, 0, 0), (1, 0, 0), (0, 1, 0)), r'orientation .* norm 0.0 must be in'),
    (((1, 2, H), IDENTITY, 'abc', (0, 1, 0)), r"linear_velocity = 'abc': must be 3 numbers"),
    (((1, 2, H), IDENTITY, (1, 0, 0), (0, 10 ** 400, 0)), r'angular_velocity = .*: must be 3'),
    (((1, 2, H), q_axis((1, 0, 0), math.pi / 2), (1, 0, 0), (0, 1, 0)), 'lies flat'),
])
def test_check_state_names_the_field_and_the_rule(state, match):
    with pytest.raises(KinematicsError, match=match):
        check_state(GEO, *state)
    with pytest.raises(KinematicsError, match=match):
        WheelStateAdapter(TIRE.replace({'geometry.unloaded_radius': R0}), GEO).inputs(*state)


def test_wrong_sizes_and_flat_wheels_are_rejected():
    with pytest.raises(KinematicsError, match='position'):
        kin(p=(1.0, 2.0))
    with pytest.raises(KinematicsError, match='lies flat'):
        kin(q=q_axis((1, 0, 0), math.pi / 2))


@pytest.mark.parametrize('kwargs, name', [
    ({'unloaded_radius': 0.0}, 'unloaded_radius'),
    ({'unloaded_radius': R0, 'slip_speed_floor': -1.0}, 'slip_speed_floor'),
    ({'unloaded_radius': R0, 'spin_axis': 'y'}, 'spin_axis'),
    ({'unloaded_radius': R0, 'spin_axis': (0, 0, 0)}, 'spin_axis'),
    ({'unloaded_radius': R0, 'rolling_radius_factor': 2.0}, 'rolling_radius_factor'),
    ({'unloaded_radius': R0, 'quaternion_norm_range': (2.0, 3.0)}, 'quaternion_norm'),
    ({'unloaded_radius': R0, 'quaternion_norm_range': 'ab'}, 'quaternion_norm'),
    ({'unloaded_radius': R0, 'road_height': math.nan}, 'road_height'),
    ({'unloaded_radius': math.inf}, 'unloaded_radius'),
])
def test_geometry_is_validated(kwargs, name):
    with pytest.raises(KinematicsError, match=name):
        WheelGeometry(**kwargs)


def test_geometry_from_a_tire_takes_its_radius_and_rolling_radius_factor():
    tire = TIRE.replace({'geometry.unloaded_radius': 0.338,
                         'geometry.rolling_radius_factor': 0.25})
    geo = WheelGeometry.from_parameters(tire, spin_axis='-y', road_height=0.5,
                                        slip_speed_floor=2.0)
    assert geo == WheelGeometry(0.338, '-y', 0.5, 2.0, 0.25)
    flat_values = {'tire.geometry.unloaded_radius': 0.3,
                   'tire.geometry.rolling_radius_factor': 0.0}
    assert WheelGeometry.from_parameters(flat_values).rolling_radius_factor == 0.0
    with pytest.raises(ParameterError, match=r'tire.geometry.unloaded_radius = 0.0: must be > 0'):
        WheelGeometry.from_parameters(TIRE.replace({'geometry.unloaded_radius': 0.0}))
    with pytest.raises(ParameterError, match='rolling_radius_factor'):
        WheelGeometry.from_parameters({'geometry.unloaded_radius': 0.3})


# -- low speed -----------------------------------------------------------------------------


def test_the_denominator_is_exact_above_the_floor_and_smooth_below():
    assert slip_denominator(3.0, 1.0) == 3.0 and slip_denominator(-1.0, 1.0) == 1.0
    assert slip_denominator(0.0, 1.0) == 0.5 and slip_denominator(0.5, 1.0) == 0.625
    h = 1e-7  # slope 1 on both sides of the floor
    assert (slip_denominator(1.0 + h, 1.0) - slip_denominator(1.0 - h, 1.0)) / (2 * h) == \
        approx(1.0, rel=1e-6)


def test_standstill_gives_zero_slip_and_spinning_on_the_spot_a_bounded_one():
    still = kin(v=(0.0, 0.0, 0.0), w=(0.0, 0.0, 0.0))
    assert still.kappa_sae == 0.0 and still.alpha_sae == 0.0 and still.direction == 0.0
    out = evaluate(TIRE, still.kappa_sae, still.alpha_sae, 0.0, 4000.0)
    assert out.fx == 0.0 and abs(out.fy) < 30.0        # only ply steer remains
    spin = kin(v=(0.0, 0.2, 0.0), w=(0.0, 2.0, 0.0))   # floor 1 m/s: D = 0.5
    assert spin.kappa_sae == approx(-2.0 * RE / 0.5) and spin.alpha_iso == approx(
        math.atan(0.4))


def _sweep(n):
    """Slips, forces and the reversed-trail Mz over Vx in [-0.5, 0.5] at fixed omega, Vy."""
    rows = []
    for i in range(n):
        k = kin(v=(-0.5 + i / (n - 1), 0.3, 0.0), w=(0.0, 0.4, 0.0))
        out = evaluate(TIRE, k.kappa_sae, k.alpha_sae, 0.0, 4000.0)
        rows.append((k.kappa_sae, k.alpha_sae, out.fx, out.fy, k.direction * out.mz))
    return rows


def _max_jumps(rows):
    return [max(abs(b[j] - a[j]) for a, b in zip(rows, rows[1:])) for j in range(5)]


def test_slips_and_forces_are_continuous_through_zero_speed():
    coarse, fine = _sweep(1001), _sweep(2001)    # both contain Vx = 0
    assert all(math.isfinite(x) for row in fine for x in row)
    # no jump: halving the step halves the largest change between neighbours
    for jc, jf in zip(_max_jumps(coarse), _max_jumps(fine)):
        assert jf < 0.6 * jc
    left, right = kin(v=(-1e-12, 0.3, 0.0)), kin(v=(1e-12, 0.3, 0.0))
    assert left.alpha_sae == approx(right.alpha_sae) and left.kappa_sae == approx(
        right.kappa_sae, tol=1e-10)


# -- deflection rate -----------------------------------------------------------------------


def _rotate(q, w_world, dt):
    """Advance q by the world angular velocity w for dt (exact for constant w)."""
    n = math.sqrt(sum(c * c for c in w_world))
    axis = tuple(c / n for c in w_world)
    dq = q_axis(axis, n * dt)
    x1, y1, z1, w1 = dq
    x2, y2, z2, w2 = q
    return (w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2)


def test_deflection_rate_of_a_falling_wheel():
    assert kin(v=(10.0, 0.0, -0.5)).deflection_rate == approx(0.5)


def test_deflection_and_inclination_rates_match_finite_differences():
    q0 = q_axis((0.3, -0.2, 0.93), 0.2)
    v_link, w_link = (8.0, 0.5, -0.3), (0.4, 25.0, -0.3)
    k0 = kin(v=v_link, w=w_link, q=q0)
    rot = k0.link_rotation
    v_w = [sum(rot[i][j] * v_link[j] for j in range(3)) for i in range(3)]
    w_w = [sum(rot[i][j] * w_link[j] for j in range(3)) for i in range(3)]
    dt = 1e-6
    ks = []
    for s in (-1, 1):
        p = tuple(c + s * dt * vv for c, vv in zip((1.0, 2.0, H), v_w))
        ks.append(kin(v=v_link, w=w_link, q=_rotate(q0, w_w, s * dt), p=p))
    assert (ks[1].deflection - ks[0].deflection) / (2 * dt) == approx(
        k0.deflection_rate, rel=1e-6, tol=1e-8)
    assert (ks[1].inclination - ks[0].inclination) / (2 * dt) == approx(
        k0.inclination_rate, rel=1e-6, tol=1e-8)


# -- wrench transfer -----------------------------------------------------------------------


def test_a_forward_force_at_the_contact_slows_the_spin_by_r_fx():
    k = kin()
    force, torque = wrench_at_centre(k, (1000.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert same(force, (1000.0, 0.0, 0.0))
    # r x F = (0, 0, -R) x (Fx, 0, 0) = (0, -R Fx, 0): -R Fx about the spin axis (+y)
    assert same(torque, (0.0, -H * 1000.0, 0.0))


def test_lateral_and_normal_forces_and_moments_at_the_centre():
    k = kin()
    _, t = wrench_at_centre(k, (0.0, 500.0, 4000.0), (10.0, -20.0, 30.0))
    # (0, 0, -R) x (0, Fy, Fz) = (R Fy, 0, 0), plus the moment itself
    assert same(t, (10.0 + H * 500.0, -20.0, 30.0))


def test_wrench_of_a_cambered_wheel():
    g = 0.1
    k = kin(q=q_axis((1, 0, 0), g))
    _, t = wrench_at_centre(k, (0.0, 0.0, 4000.0), (0.0, 0.0, 0.0))
    # C is H tan(g) to the left of the centre: r x F = (H tan g * Fz, 0, 0)
    assert same(t, (H * math.tan(g) * 4000.0, 0.0, 0.0), tol=1e-9)


def test_wrench_in_wheel_axes_of_a_yawed_wheel():
    yaw = math.pi / 2                        # link x = world y, link y = world -x
    k = kin(q=q_axis((0, 0, 1), yaw))
    f_w, t_w = wrench_at_centre(k, (1000.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert same(f_w, (0.0, 1000.0, 0.0)) and same(t_w, (H * 1000.0, 0.0, 0.0), tol=1e-9)
    f_l, t_l = wrench_at_centre(k, (1000.0, 0.0, 0.0), (0.0, 0.0, 0.0), frame='wheel')
    assert same(f_l, (1000.0, 0.0, 0.0)) and same(t_l, (0.0, -H * 1000.0, 0.0), tol=1e-9)
    with pytest.raises(KinematicsError, match='frame'):
        wrench_at_centre(k, (0, 0, 0), (0, 0, 0), frame='contact')


# -- properties ----------------------------------------------------------------------------

finite = st.floats(-50.0, 50.0)
unit = st.floats(-2.0, 2.0)


@settings(max_examples=300, deadline=None)
@given(q=st.tuples(unit, unit, unit, unit).filter(
    lambda q: math.sqrt(sum(c * c for c in q)) > 0.1),
    v=st.tuples(finite, finite, finite), w=st.tuples(finite, finite, finite),
    z=st.floats(0.0, 0.5))
def test_outputs_are_finite_and_consistent(q, v, w, z):
    try:
        k = wheel_kinematics(GEO, (0.0, 0.0, z), q, v, w)
    except KinematicsError as exc:
        assert 'lies flat' in str(exc)
        return
    assert all(math.isfinite(x) for x in (k.kappa_sae, k.alpha_sae, k.deflection,
                                          k.deflection_rate, k.inclination, k.omega))
    assert abs(k.alpha_sae) < math.pi / 2 and -1.0 <= k.direction <= 1.0
    ex, ey, ez = k.contact_axes
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))  # noqa: E731
    assert k.contact_point[2] == 0.0
    for a in (ex, ey, ez):
        assert dot(a, a) == approx(1.0, tol=1e-12)
    assert dot(ex, ey) == approx(0.0) and dot(ex, ez) == approx(0.0)
    # the lever arm lies in the wheel plane, across the heading
    rot = k.link_rotation
    axis = [rot[i][1] for i in range(3)]
    assert dot(k.lever_arm, axis) == approx(0.0, tol=1e-9 * (1 + k.loaded_radius))
    assert dot(k.lever_arm, ex) == approx(0.0, tol=1e-9 * (1 + k.loaded_radius))
