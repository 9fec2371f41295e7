"""
Physical sense of the MuJoCo car with the package's tire, against MuJoCo's own state.

The wrench source is the package in process (demo.wrench_sources.InProcessWrenchSource:
wheel.wheel_state + the registered model), the time step 1 ms. The tire is the Goodyear
P225/60R16 preset with the geometry the presets do not give, from physical estimates
(demo.tire_estimates): R0 = 0.2032 + 0.6 * 0.225 = 0.3382 m, C_z = 2.3e5 N/m, D_z =
500 N s/m. Each test runs a few simulated seconds (about 0.25 s of CPU per simulated
second).
"""

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.mujoco_car import CarParameters, MujocoCar
from tire_model_ros.demo.mujoco_run import simulate, summary
from tire_model_ros.demo.tire_estimates import with_geometry
from tire_model_ros.demo.wrench_sources import InProcessWrenchSource
from tire_model_ros.wheel.kinematics import quaternion_to_matrix

# the demo modules import without mujoco (it is optional); the car needs it
mujoco = pytest.importorskip('mujoco')

G = 9.81
# the steady-state tire (transient slip: test_mujoco_transient.py)
TIRE = with_geometry(load_preset('goodyear_p225_60r16')).replace({
    'transient.longitudinal_stiffness': 0.0, 'transient.lateral_stiffness': 0.0})
CZ = TIRE['geometry.vertical_stiffness']
SYMMETRIC = TIRE.replace({'ply_steer': 0.0})    # no ply steer: left and right mirror exactly
P = CarParameters.for_tire(TIRE)


def source(tire=SYMMETRIC):
    return InProcessWrenchSource(tire)


def run(maneuver, tire=SYMMETRIC, **kw):
    return simulate(maneuver, source(tire), params=kw.pop('params', P), **kw)


def tail(h, start):
    return h['t'] >= start


def test_the_tire_data_of_the_demo():
    assert TIRE['geometry.unloaded_radius'] == pytest.approx(0.2032 + 0.6 * 0.225)
    assert 2.0e5 <= CZ <= 2.5e5 and TIRE['geometry.vertical_damping'] == 500.0
    assert P.wheel_radius == TIRE['geometry.unloaded_radius']


# -- the model -----------------------------------------------------------------------------


def _composite_inertia(car):
    m, d = car.model, car.data
    mujoco.mj_forward(m, d)
    bodies = range(1, m.nbody)
    mass = sum(m.body_mass[b] for b in bodies)
    cg = sum(m.body_mass[b] * d.xipos[b] for b in bodies) / mass
    inertia = np.zeros((3, 3))
    for b in bodies:
        rot = d.ximat[b].reshape(3, 3)
        r = d.xipos[b] - cg
        inertia += rot @ np.diag(m.body_inertia[b]) @ rot.T + m.body_mass[b] * (
            r @ r * np.eye(3) - np.outer(r, r))
    return mass, cg, inertia


def test_the_model_has_the_car_data():
    car = MujocoCar(P)
    mass, cg, inertia = _composite_inertia(car)
    assert mass == pytest.approx(1500.0)
    assert cg == pytest.approx([0.0, 0.0, 0.55], abs=1e-9)
    assert inertia[2, 2] == pytest.approx(2500.0)
    assert inertia[0, 0] == pytest.approx(550.0) and inertia[1, 1] == pytest.approx(2100.0)
    d, m = car.data, car.model
    wheel_x = [d.xpos[b][0] for b in car.wheel_bodies]
    wheel_y = [d.xpos[b][1] for b in car.wheel_bodies]
    assert wheel_x == pytest.approx([1.2, 1.2, -1.5, -1.5])          # wheelbase 2.7
    assert wheel_y == pytest.approx([0.775, -0.775, 0.775, -0.775])  # track 1.55
    static = P.static_loads()
    for b, load in zip(car.wheel_bodies, static):
        assert d.xpos[b][2] == pytest.approx(P.wheel_radius - load / CZ)
        assert np.all(m.body_ipos[b] == 0.0)                         # CoM at the centre
        assert m.body_inertia[b][1] == pytest.approx(1.2)
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == b]
        assert geoms and all(m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0
                             for g in geoms)


def test_wheel_states_are_the_odometry_of_the_wheel_links():
    """Link-frame twist from mj_objectVelocity against finite differences of xpos/xmat."""
    car = MujocoCar(P)
    car.reset(speed=15.0)
    man, src = md.step_steer(0.05, speed=15.0, start=0.0), source()
    for _ in range(300):                   # turning, rolling and pitching
        car.step(man.controls, src)
    mujoco.mj_step1(car.model, car.data)
    states = car.wheel_states()
    qvel = car.data.qvel.copy()
    h = 1e-6
    mujoco.mj_integratePos(car.model, car.data.qpos, qvel, h)
    mujoco.mj_kinematics(car.model, car.data)
    for s, b in zip(states, car.wheel_bodies):
        rot = np.array(quaternion_to_matrix(s.orientation))
        v_fd = (car.data.xpos[b] - np.array(s.position)) / h
        np.testing.assert_allclose(rot @ np.array(s.linear_velocity), v_fd, atol=1e-4)
        r1 = car.data.xmat[b].reshape(3, 3)
        skew = (r1 - rot) / h @ rot.T          # [w]x in world axes
        w_fd = np.array([skew[2, 1], skew[0, 2], skew[1, 0]])
        np.testing.assert_allclose(rot @ np.array(s.angular_velocity), w_fd, atol=1e-3)


def test_the_car_stands_still_at_its_rest_position():
    h = run(md.coast(0.0, 1.0))
    assert np.abs(h['u']).max() < 1e-6 and np.abs(h['z'] - 0.55).max() < 1e-6
    np.testing.assert_allclose(h['fz'][-1], P.static_loads(), rtol=1e-4)
    assert summary(h)['creep_m'] < 1e-6


# -- settling ------------------------------------------------------------------------------


def test_a_dropped_car_settles_at_the_static_deflection():
    h = run(md.wheel_drop(height=0.05, duration=3.0))
    static = P.static_loads()
    assert np.all(h['deflection'][0] < 0)                    # starts in the air
    assert np.all(h['fz'][0] == 0)
    np.testing.assert_allclose(h['deflection'][-1], static / CZ, rtol=1e-3)
    np.testing.assert_allclose(h['fz'][-1], static, rtol=1e-3)
    assert h['fz'][-1].sum() == pytest.approx(1500.0 * G, rel=1e-4)
    settled = np.abs(h['deflection'] / (static / CZ) - 1.0) < 0.01
    last_out = h['t'][np.nonzero(~settled.all(axis=1))[0].max()]
    assert last_out < 1.5                                     # within 1 % after 1.5 s


# -- braking -------------------------------------------------------------------------------


def _friction_bound(h):
    """Return the largest of the peak and sliding frictions the tire used (from the model)."""
    ok = h['fz'] > 0
    out = evaluate(TIRE, h['kappa'][ok], h['alpha'][ok], h['gamma'][ok], h['fz'][ok])
    return float(max(np.max(out.mu_peak_x), np.max(out.mu_sliding_x)))


@pytest.fixture(scope='module')
def braked():
    """Run the two straight stops from 25 m/s: ``braking`` and ``braking_lockup``."""
    return {m.name: (m, run(m, TIRE)) for m in (md.braking(25.0),
                                                md.braking_lockup(25.0, duration=5.0))}


@pytest.mark.parametrize('name', ['braking', 'braking_lockup'])
def test_straight_braking_decelerates_below_mu_g_and_holds_the_stopped_car(braked, name):
    maneuver, h = braked[name]
    t, u = h['t'], h['u']
    stop = np.argmax(u < 0.05)
    assert 0 < stop and t[stop] < maneuver.duration - 0.5
    mu = _friction_bound(h)                   # this tire slides above its peak
    braking = (t > 0.5) & (t < t[stop])
    mean = (u[np.argmax(t > 0.5)] - u[stop]) / (t[stop] - 0.5)
    window = int(0.1 / h.dt)                  # 0.1 s windows: no pitch bounce
    decel = -(u[window:] - u[:-window]) / (window * h.dt)
    assert mean < mu * G and decel.max() < mu * G
    assert mean > (0.6 if name == 'braking_lockup' else 0.45) * G   # and it does brake
    assert np.nanmax(h['kappa'][braking]) <= 1.05
    if maneuver.name == 'braking_lockup':
        assert np.all(np.nanmax(h['kappa'][braking], axis=0) > 0.99)   # all four lock
    assert abs(u[-1]) < 0.02 and np.abs(h['spin'][-1]).max() < 0.05   # held
    s = summary(h, maneuver)
    # the stop counts from the brakes' application at 0.5 s to the first moment at rest
    start, rest = np.searchsorted(t, 0.5), np.argmax((t > 0.5) & (h['speed'] < 0.01))
    steps = np.hypot(np.diff(h['x']), np.diff(h['y']))
    assert s['stopping_distance_m'] == pytest.approx(np.sum(steps[start:rest]))
    assert s['stopping_time_s'] == pytest.approx(t[rest] - t[start])
    assert s['mean_deceleration_mps2'] == pytest.approx(
        (h['speed'][start] - h['speed'][rest]) / (t[rest] - t[start]))
    assert s['distance_m'] - s['stopping_distance_m'] == pytest.approx(0.5 * 25.0, rel=0.02)
    assert 0.0 <= s['creep_m'] < 0.05         # it rocks on its springs, does not roll away
    assert 'peak_lateral_acceleration_mps2' not in s   # a straight line: no peaks to show


def _peak_braking(tire, fz):
    """Return the slip ratio and force of the peak braking force (pure slip) at loads fz."""
    kappa = -np.linspace(0.0, 1.0, 1001)
    loads = np.linspace(500.0, 9000.0, 35)
    fx = np.abs(evaluate(tire, kappa[None, :], 0.0, 0.0, loads[:, None]).fx)
    k = np.argmax(fx, axis=1)
    return (np.interp(fz, loads, -kappa[k]),
            np.interp(fz, loads, fx[np.arange(len(loads)), k]))


def test_braking_stays_below_the_peak_force_and_no_wheel_locks(braked):
    """Issue 22, item 2.3: ``braking`` is a firm stop, not ``braking_lockup`` again."""
    _, h = braked['braking']
    rolling = (h['t'] > 0.5) & (h['speed'] > 2.0)
    kappa, fx, fz = np.abs(h['kappa'][rolling]), np.abs(h['fx'][rolling]), h['fz'][rolling]
    kappa_peak, fx_peak = _peak_braking(TIRE, fz)
    assert np.all(kappa < 0.5 * kappa_peak), (kappa.max(0), kappa_peak.min())
    assert np.all(fx < 0.8 * fx_peak), (fx / fx_peak).max()
    assert np.all(np.abs(h['spin'][rolling]) > 1.0)        # every wheel rolls to the stop


def test_the_brakes_hold_the_car_on_a_ten_percent_grade():
    h = run(md.hold_on_grade(0.1, brake=800.0, duration=3.0), TIRE)
    late = tail(h, 2.0)
    # creep = brake deadband + tire slip at the low-speed floor: a few mm/s, no more
    assert np.abs(h['u'][late]).max() < 0.01
    pull = 1500.0 * G * math.sin(math.atan(0.1))
    assert h['fx'][-1].sum() == pytest.approx(pull, rel=1e-3)   # uphill, ISO +x
    assert summary(h)['creep_m'] < 0.03


# -- cornering -----------------------------------------------------------------------------


def _axle(tire, fz):
    """Axle cornering stiffness 2 dFy/dalpha [N/rad], trail, and axle camber stiffness."""
    e = 1e-4
    p, m = evaluate(tire, 0.0, e, 0.0, fz), evaluate(tire, 0.0, -e, 0.0, fz)
    gp, gm = evaluate(tire, 0.0, 0.0, e, fz), evaluate(tire, 0.0, 0.0, -e, fz)
    return -(p.fy - m.fy) / e, -(p.mz - m.mz) / (p.fy - m.fy), (gp.fy - gm.fy) / e


def _bicycle(tire, u, delta, roll=0.0):
    """
    Return the steady (v, r) of the linear bicycle model with trails (and roll camber).

    ISO axes: Fy_f = c_f (delta - (v + a r)/u) - cg_f roll, Fy_r = c_r (b r - v)/u - cg_r
    roll (camber = roll: the wheels lean with the body; top right pushes right); lateral
    balance Fy_f + Fy_r = m u r; yaw balance a Fy_f - b Fy_r - t_f Fy_f' - t_r Fy_r' = 0
    with Fy' the slip part (aligning moment -t Fy').
    """
    loads = P.static_loads()
    (cf, tf, gf), (cr, tr, gr) = _axle(tire, loads[0]), _axle(tire, loads[2])
    a, b, m = P.cg_to_front, P.wheelbase - P.cg_to_front, P.mass
    # unknowns (v, r); slip forces sf = cf (delta - (v + a r)/u), sr = cr (b r - v)/u
    lhs = np.array([[-(cf + cr) / u, (-cf * a + cr * b) / u - m * u],
                    [-(cf * (a - tf) - cr * (b + tr)) / u,
                     -(cf * a * (a - tf) + cr * b * (b + tr)) / u]])
    rhs = -np.array([cf * delta - (gf + gr) * roll,
                     cf * (a - tf) * delta - (gf * a - gr * b) * roll])
    v, r = np.linalg.solve(lhs, rhs)
    k = m * ((b + tr) / cf - (a - tf) / cr) / (P.wheelbase - tf + tr)
    return v, r, k, (cf, cr)


@pytest.mark.parametrize('speed, delta', [(30.0, 0.0035), (20.0, 0.005)])
def test_steady_cornering_matches_the_linear_bicycle_model(speed, delta):
    h = run(md.steady_steer(delta, speed, duration=5.0))
    late = tail(h, 4.0)
    u, r, d = h['u'][late].mean(), h['r'][late].mean(), h['steer'][late].mean()
    roll = h['roll'][late].mean()
    assert 0.5 < h['ay'][late].mean() < 1.0               # small lateral acceleration
    _, r_plain, k, (cf, cr) = _bicycle(SYMMETRIC, u, d)
    fz = P.static_loads()[0]
    assert cf == pytest.approx(2 * 4 / math.pi * evaluate(
        SYMMETRIC, 0.0, 0.0, 0.0, fz).cornering_stiffness, rel=1e-6)
    assert r_plain == pytest.approx(u * d / (P.wheelbase + k * u * u), rel=1e-9)
    assert r == pytest.approx(r_plain, rel=0.02)           # yaw rate = u d / (L + K u^2)
    _, r_camber, _, _ = _bicycle(SYMMETRIC, u, d, roll)
    assert r == pytest.approx(r_camber, rel=0.003)         # with the body's roll camber
    np.testing.assert_allclose(h['gamma'][late].mean(0), [roll] * 4, rtol=0.05)


def test_a_step_steer_left_and_right_mirror():
    left = run(md.step_steer(0.03))
    right = run(md.step_steer(-0.03))
    assert left['r'].max() > 0.1 and left['ay'].max() > 2.0
    np.testing.assert_allclose(left['r'], -right['r'], atol=1e-9)
    np.testing.assert_allclose(left['y'], -right['y'], atol=1e-9)
    np.testing.assert_allclose(left['x'], right['x'], atol=1e-9)
    np.testing.assert_allclose(left['roll'], -right['roll'], atol=1e-9)
    # the left wheels of one run are the right wheels of the other
    np.testing.assert_allclose(left['fz'][:, [0, 2]], right['fz'][:, [1, 3]], atol=1e-6)
    np.testing.assert_allclose(left['fy'][:, [0, 2]], -right['fy'][:, [1, 3]], atol=1e-6)
    s = summary(left)
    assert s['peak_lateral_acceleration_mps2'] == pytest.approx(np.abs(left['ay']).max())
    assert 'creep_m' not in s


@pytest.mark.parametrize('springs', [(3.0e4, 3.0e4), (4.5e4, 1.5e4)])
def test_roll_moves_load_to_the_outer_wheels_as_the_engine_says(springs):
    params = dataclasses.replace(P, suspension_stiffness=springs)
    h = run(md.steady_steer(0.05, 14.0, duration=4.0), params=params)
    late = tail(h, 3.0)
    fz, spring = h['fz'][late].mean(0), h['spring'][late].mean(0)
    fy, roll, ay = h['fy'][late].mean(0), h['roll'][late].mean(), h['ay'][late].mean()
    assert ay > 1.5 and roll > 0.02                       # left turn: body rolls right
    d_f, d_r = (fz[1] - fz[0]) / 2, (fz[3] - fz[2]) / 2   # outer (right) minus inner
    assert d_f > 0 and d_r > 0
    # each tire carries what its corner's spring pushes: along the tilted slide axis,
    # Fz cos - Fy sin + spring - m_u g cos = m_u a . axis = -m_u a_y sin (steady)
    mu = P.unsprung_mass
    c, s = math.cos(roll), math.sin(roll)
    np.testing.assert_allclose(fz * c - fy * s + spring - mu * G * c + mu * ay * s, 0.0,
                               atol=0.005 * min(d_f, d_r))
    # the axles share the transfer as their roll stiffnesses (spring and tire in series)
    series = [k * CZ / (k + CZ) for k in springs]
    assert d_f / d_r == pytest.approx(series[0] / series[1], rel=0.02)
    # and the whole transfer balances m a_y h plus the weight's arm from the roll
    car = MujocoCar(params)
    mujoco.mj_forward(car.model, car.data)
    m_s, h_s = car.model.body_mass[car.chassis], car.data.xipos[car.chassis][2]
    moment = P.mass * ay * P.cg_height + m_s * G * h_s * roll
    assert (d_f + d_r) * P.track == pytest.approx(moment, rel=0.05)


def test_constant_radius_follows_the_circle_as_speed_rises():
    h = run(md.constant_radius(60.0, 8.0, 0.4, duration=15.0))
    late = tail(h, 5.0)
    radius = np.hypot(h['x'], h['y'] - 60.0)
    assert np.abs(radius[late] - 60.0).max() < 1.0
    assert h['u'][-1] == pytest.approx(8.0 + 0.4 * 15.0, abs=0.5)
    ay = h['ay'][late]
    np.testing.assert_allclose(ay, h['u'][late] ** 2 / 60.0, rtol=0.03, atol=0.05)


def test_braking_in_a_turn_slows_and_keeps_turning():
    h = run(md.braking_in_turn(), TIRE)
    before, during = (h['t'] > 1.0) & (h['t'] < 1.5), (h['t'] > 2.0) & (h['t'] < 3.0)
    assert h['r'][before].mean() > 0.1 and h['ay'][before].mean() > 2.0
    assert h['ax'][during].mean() < -3.0 and h['r'][during].mean() > 0.0
    assert np.all(np.isfinite(h['fx'])) and h['u'][-1] < h['u'][0] - 5.0


def test_reversing_with_front_steer_turns_the_other_way_and_is_stable():
    speed, delta = -3.0, 0.05
    man = md.Maneuver('reverse', lambda t, s: delta, md.SpeedHold(lambda t: speed),
                      lambda t, s: 0.0, speed, 6.0)
    h = run(man)
    late = tail(h, 4.0)
    u, r = h['u'][late].mean(), h['r'][late].mean()
    assert u == pytest.approx(speed, abs=0.05)
    # near the kinematic limit r = u delta / L: turning right when reversing with left steer
    assert r == pytest.approx(u * delta / P.wheelbase, rel=0.05)
    assert np.abs(h['r'][late] - r).max() < 1e-3                # steady, no oscillation


def test_driving_through_zero_speed_from_reverse_to_forward_is_smooth():
    """A constant forward torque takes the car from -2 m/s through standstill to forward."""
    man = md.Maneuver('through_zero', lambda t, s: 0.02, lambda t, s: (0, 0, 300.0, 300.0),
                      lambda t, s: 0.0, -2.0, 4.0)
    h = run(man)
    u = h['u']
    assert u[0] < -1.9 and u[-1] > 1.0
    through = np.argmax(u > 0)
    assert 0 < through
    after = h['t'] > 0.1                          # past the torque step at t = 0
    for key in ('fx', 'fy', 'fz', 'mz'):
        assert np.all(np.isfinite(h[key]))
        jumps = np.abs(np.diff(h[key][after], axis=0)).max()
        assert jumps < 5.0, key                   # N (N m) per 1 ms step: no jump at u = 0
    assert np.abs(np.diff(h['r'][after])).max() < 1e-4
    # the yaw rate follows the sign of the speed (front steer left)
    assert h['r'][through - 300] < 0 < h['r'][-1]


# -- the module without mujoco -------------------------------------------------------------


def test_without_mujoco_the_modules_import_and_say_what_to_install():
    code = ('import sys; sys.modules["mujoco"] = None\n'
            'from tire_model_ros.demo import mujoco_car, mujoco_run, mujoco_sim_node\n'
            'try:\n'
            '    mujoco_car.MujocoCar()\n'
            'except mujoco_car.MujocoUnavailable as exc:\n'
            '    print(exc)\n')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines() == [
        'the MuJoCo car needs the mujoco package: pip install mujoco (or pip install '
        'tire_model_ros[sim])']
