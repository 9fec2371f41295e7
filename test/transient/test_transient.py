"""
Transient slip and standstill (transient/relaxation.py, transient/tire.py), physically.

Expected values come from the physics, not from the module: the relaxation length is
its definition sigma = (4/pi) C / k with C from ``evaluate`` at zero slip; a step in slip
follows 1 - exp(-s/sigma) of the rolled distance s; a long step is the steady-state model
at the kinematic slips; a mass on the tire at rest is a damped spring that holds below the
friction limit and slides above it. SAE axes (``evaluate``'s) unless a test says ISO.
"""

import math
import os

from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset, ParameterError, TransientTire
from tire_model_ros.transient.relaxation import (
    intervals,
    next_interval,
    SETTINGS,
    TransientSettings,
    TransientState,
)

KX, KY = 4.0e5, 1.6e5
STEADY = load_preset('default').replace({'transient.longitudinal_stiffness': 0.0,
                                         'transient.lateral_stiffness': 0.0})
TIRE = STEADY.replace({'transient.longitudinal_stiffness': KX,
                       'transient.lateral_stiffness': KY})
FZ = 4000.0
SPEEDS = (2.0, 10.0, 30.0)
STEPS = (1e-4, 1e-3, 1e-2, 5e-2)
G = 9.80665


def tire(params=TIRE, **kw):
    return TransientTire(params, **kw)


def sigmas(fz=FZ, kx=KX, ky=KY):
    """Relaxation lengths from their definition sigma = (4/pi) C / k [m]."""
    o = evaluate(STEADY, 0.0, 0.0, 0.0, fz)
    return (4 / math.pi * o.longitudinal_stiffness / kx,
            4 / math.pi * o.cornering_stiffness / ky)


def limits(fz=FZ):
    """Friction limits mu_peak Fz [N] (x, y) of the steady-state model."""
    o = evaluate(STEADY, 0.0, 0.0, 0.0, fz)
    return o.mu_peak_x * fz, o.mu_peak_y * fz


def force(kappa, alpha, gamma=0.0, fz=FZ):
    """Steady-state SAE (Fx, Fy) at SAE slips."""
    o = evaluate(STEADY, kappa, alpha, gamma, fz)
    return o.fx, o.fy


def rolling(tt, speed, fz=FZ):
    """Return the state of a wheel rolling straight without slip."""
    return tt.step(tt.initial_state(), 0.0, speed, 0.0, 0.0, 0.0, fz)[1]


def run(tt, dts, vx, vsx, vsy, gamma=0.0, fz=FZ, state=None):
    """Step message by message; return the outputs and the final state."""
    state = tt.initial_state() if state is None else state
    cols = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                 for a in (dts, vx, vsx, vsy, gamma, fz)))
    outs = []
    for row in zip(*(c.tolist() for c in cols)):
        out, state = tt.step(state, *row)
        outs.append(out)
    return outs, state


# -- signs and the steady state ------------------------------------------------------------

@pytest.mark.parametrize('vx, vsx, vsy', [(10.0, -0.3, 0.0), (10.0, 0.5, 0.0),
                                          (20.0, 0.0, 0.7), (20.0, 0.0, -0.7),
                                          (15.0, 0.4, -1.2), (-8.0, 0.2, 0.3)])
def test_the_steady_state_is_the_kinematic_slip(vx, vsx, vsy):
    """
    At steady state kappa' = vsx/|vx| and tan(alpha') = vsy/|vx| (SAE), reverse too.

    The first message starts relaxed and rolls |vx| max_gap (>= 8 m, 18 relaxation
    lengths): steady to e^-18 ~ 1e-8; the next long step lands on it to rounding.
    """
    tt = tire()
    out, state = tt.step(tt.initial_state(), 0.0, vx, vsx, vsy, 0.0, FZ)
    again, _ = tt.step(state, 0.5, vx, vsx, vsy, 0.0, FZ)
    for o, rel in ((out, 1e-7), (again, 1e-11)):
        assert o.kappa == pytest.approx(vsx / abs(vx), rel=rel, abs=1e-15)
        assert math.tan(o.alpha) == pytest.approx(vsy / abs(vx), rel=rel, abs=1e-15)
        # rolling backwards the tire's ply steer turns round (backward_coefficients)
        params = STEADY if vx > 0 else STEADY.replace({'ply_steer': -STEADY['ply_steer']})
        o_ss = evaluate(params, vsx / abs(vx), math.atan(vsy / abs(vx)), 0.0, FZ)
        fx, fy = o_ss.fx, o_ss.fy
        assert o.result.fx == pytest.approx(fx, rel=rel, abs=1e-9)
        assert o.result.fy == pytest.approx(fy, rel=rel, abs=1e-9)
    sk, sa = sigmas()
    assert (out.sigma_kappa, out.sigma_alpha) == pytest.approx((sk, sa), rel=1e-12)
    assert tt.relaxation_lengths(FZ) == pytest.approx((sk, sa), rel=1e-12)


def test_physical_signs():
    """Driving: S' ahead and Fx forward; a wheel moving right: S' left of it, pushed left."""
    tt = tire()
    drive, _ = tt.step(tt.initial_state(), 0.0, 10.0, -0.5, 0.0, 0.0, FZ)   # omega Re > vx
    assert drive.u > 0 and drive.result.fx > 0
    brake, _ = tt.step(tt.initial_state(), 0.0, 10.0, 0.5, 0.0, 0.0, FZ)
    assert brake.u < 0 and brake.result.fx < 0
    right, _ = tt.step(tt.initial_state(), 0.0, 10.0, 0.0, 0.5, 0.0, FZ)    # moves right
    assert right.alpha > 0 and right.v < 0 and right.result.fy < 0          # SAE y right
    iso = tire(convention='iso')
    left, _ = iso.step(iso.initial_state(), 0.0, 10.0, 0.0, -0.5, 0.0, FZ)  # the same
    assert (left.alpha, left.v, left.damping_y) == (-right.alpha, -right.v, -right.damping_y)
    assert left.result == right.result                                      # SAE result


def test_the_linear_range_force_is_the_carcass_spring():
    """Small slip: F = C_F kappa' = C_F u / sigma = k u (the spring the deflection is)."""
    tt = tire(TIRE.replace({'ply_steer': 0.0}))
    out, _ = tt.step(tt.initial_state(), 0.0, 10.0, 1e-5, 1e-5, 0.0, FZ)
    assert out.result.fx == pytest.approx(KX * out.u, rel=1e-4)
    assert out.result.fy == pytest.approx(KY * out.v, rel=1e-4)


# -- step responses ------------------------------------------------------------------------

def step_response(speed, dt, direction, slip=0.002, fz=FZ):
    """Straight rolling, then a step in slip at t = 0: (s, sigma, relative force)."""
    tt = tire()
    sk, sa = sigmas(fz)
    sigma = sk if direction == 'x' else sa
    n = max(4, int(math.ceil(5 * sigma / speed / dt)))
    vsx = slip * speed if direction == 'x' else 0.0
    vsy = speed * math.tan(slip) if direction == 'y' else 0.0
    series, _ = tt.replay(dt, speed, np.full(n, vsx), np.full(n, vsy), 0.0, fz,
                          rolling(tt, speed, fz))
    k = 0 if direction == 'x' else 1
    f0 = force(0.0, 0.0, fz=fz)[k]
    fss = force(slip if direction == 'x' else 0.0, slip if direction == 'y' else 0.0,
                fz=fz)[k]
    s = speed * dt * np.arange(1, n + 1)
    return s, sigma, (series.result[k] - f0) / (fss - f0)


@pytest.mark.parametrize('direction', ['y', 'x'])
@pytest.mark.parametrize('speed', SPEEDS)
@pytest.mark.parametrize('dt', STEPS)
def test_a_step_follows_the_exponential_of_the_rolled_distance(direction, speed, dt):
    """F(s) = F_ss (1 - exp(-s/sigma)), s = V t, to 1 % (what is left: the curvature)."""
    s, sigma, rel = step_response(speed, dt, direction)
    error = np.max(np.abs(rel - (1.0 - np.exp(-s / sigma))))
    assert error < 0.01
    assert error < 1.5e-3


def test_the_slip_itself_is_the_analytic_exponential_for_any_steps():
    tt = tire()
    sk, sa = sigmas()
    state = rolling(tt, 10.0)
    t = 0.0
    for dt in (1e-4, 3e-3, 0.02, 0.05, 1e-3):
        out, state = tt.step(state, dt, 10.0, 0.05, 10.0 * math.tan(0.1), 0.0, FZ)
        t += dt
        assert out.kappa == pytest.approx(0.005 * (1 - math.exp(-10.0 * t / sk)), rel=1e-12)
        assert math.tan(out.alpha) == pytest.approx(
            math.tan(0.1) * (1 - math.exp(-10.0 * t / sa)), rel=1e-12)


@pytest.mark.parametrize('speed', SPEEDS)
def test_a_long_step_lands_on_the_steady_state_without_overshoot(speed):
    """Dt >> sigma/V: the steady-state model at the kinematic slips (combined, non-linear)."""
    tt = tire(max_gap=1e3)                         # the long step is not a gap
    alpha, kappa = math.radians(8.0), 0.08
    vsx, vsy = kappa * speed, speed * math.tan(alpha)
    state = rolling(tt, speed)
    sk, sa = sigmas()
    out, _ = tt.step(state, 100 * max(sk, sa) / speed, speed, vsx, vsy, 0.0, FZ)
    fx, fy = force(kappa, alpha)
    assert (out.result.fx, out.result.fy) == pytest.approx((fx, fy), rel=1e-12)
    for dt in (1e-4, 1e-3, 0.01, 0.1, 1.0):     # any dt: monotonic, never beyond
        n = int(min(2000, math.ceil(10 * sa / speed / dt)))
        series, _ = tt.replay(dt, speed, np.full(n, vsx), np.full(n, vsy), 0.0, FZ, state)
        assert np.all(np.diff(series.kappa) >= 0) and np.all(np.diff(series.alpha) >= 0)
        assert series.kappa.max() <= kappa * (1 + 1e-12)
        assert series.alpha.max() <= alpha * (1 + 1e-12)
        assert np.abs(series.result.fy).max() <= abs(fy) * (1 + 1e-12)


def test_held_inputs_are_integrated_exactly():
    """One step of dt equals two of dt/2: no discretisation error for held inputs."""
    tt = tire()
    state = tt.step(tt.initial_state(), 0.0, 5.0, 0.1, -0.2, 0.0, FZ)[1]
    for dt in (1e-6, 1e-3, 0.04, 0.7):
        _, one = tt.step(state, dt, 12.0, -0.4, 0.9, 0.0, 5000.0)
        half = tt.step(state, dt / 2, 12.0, -0.4, 0.9, 0.0, 5000.0)[1]
        _, two = tt.step(half, dt / 2, 12.0, -0.4, 0.9, 0.0, 5000.0)
        assert two.u == pytest.approx(one.u, rel=1e-13, abs=1e-18)
        assert two.v == pytest.approx(one.v, rel=1e-13, abs=1e-18)


def sine_error(dt, speed=10.0, freq=2.0, amplitude=0.002, t_end=0.5):
    """Max |v - v_exact| for a sinusoidal lateral slip velocity sampled per step."""
    tt = tire()
    _, sa = sigmas()
    a, w, big_a = speed / sa, 2 * math.pi * freq, speed * math.tan(amplitude)
    n = int(round(t_end / dt))
    t = dt * np.arange(1, n + 1)
    series, _ = tt.replay(dt, speed, 0.0, big_a * np.sin(w * t), 0.0, FZ, rolling(tt, speed))
    # dv/dt + a v = -A sin(w t), v(0) = 0 (SAE: the deflection opposes the slip velocity)
    p, q = -big_a * a / (a * a + w * w), big_a * w / (a * a + w * w)
    exact = p * np.sin(w * t) + q * np.cos(w * t) - q * np.exp(-a * t)
    return np.max(np.abs(series.v - exact)), np.max(np.abs(exact))


def test_it_converges_to_the_continuous_solution_at_first_order():
    errors = [sine_error(dt)[0] for dt in (4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4)]
    orders = [math.log2(e1 / e2) for e1, e2 in zip(errors, errors[1:])]
    assert all(0.95 < p < 1.05 for p in orders), orders
    err, scale = sine_error(1e-5)
    assert err < 1e-3 * scale


# -- the rules -----------------------------------------------------------------------------

def warmed(tt, speed=6.0):
    """Return a wheel in a transient (half relaxed)."""
    return tt.step(rolling(tt, speed), 0.03, speed, 0.3, 0.4, 0.0, FZ)


def test_dt_zero_changes_nothing():
    tt = tire()
    out, state = warmed(tt)
    again, same = tt.step(state, 0.0, 6.0, 0.3, 0.4, 0.0, FZ)
    assert same == state and again == out                      # bit for bit
    other, kept = tt.step(state, 0.0, 7.0, -0.1, -0.2, 0.01, 4500.0)
    assert kept == state and (other.u, other.v) == (state.u, state.v)


def test_a_backwards_stamp_holds_the_state():
    tt = tire()
    _, state = warmed(tt)
    held_out, held = tt.step(state, -0.02, 6.0, 0.3, 0.4, 0.0, FZ)
    zero_out, _ = tt.step(state, 0.0, 6.0, 0.3, 0.4, 0.0, FZ)
    assert held == state and held_out == zero_out


@pytest.mark.parametrize('dt', [1.5, 100.0, -1.5, math.inf, math.nan])
def test_a_long_gap_or_a_time_reset_holds_the_inputs_over_max_gap(dt):
    """An unknown interval: from the deflection held, the new inputs held over max_gap."""
    tt = tire()
    _, state = warmed(tt)
    out, new = tt.step(state, dt, 1.5, -0.05, -0.1, 0.0, FZ)
    want, want_state = tt.step(state, 1.0, 1.5, -0.05, -0.1, 0.0, FZ)
    assert new == want_state and out == want
    short = tt.replace(max_gap=0.5)
    assert short.step(state, 0.9, 1.5, -0.05, -0.1, 0.0, FZ) == \
        short.step(state, 0.5, 1.5, -0.05, -0.1, 0.0, FZ)


@pytest.mark.parametrize('fz', [0.0, -300.0])
def test_airborne_resets_and_touchdown_relaxes(fz):
    """In the air: no force, no deflection; on touchdown u = -sigma vsx/V (1 - e^(-V t/sigma))."""
    tt = tire()
    _, state = warmed(tt)
    air, state = tt.step(state, 0.01, 6.0, 0.3, 0.4, 0.0, fz)
    assert (air.result.fx, air.result.fy, air.u, air.v) == (0.0, 0.0, 0.0, 0.0)
    assert state == TransientState(0.0, 0.0, True)
    sk, sa = sigmas()
    down, _ = tt.step(state, 0.01, 6.0, 0.3, 0.4, 0.0, FZ)
    assert down.u == pytest.approx(-sk * 0.3 / 6.0 * (1 - math.exp(-0.06 / sk)), rel=1e-12)
    assert down.v == pytest.approx(-sa * 0.4 / 6.0 * (1 - math.exp(-0.06 / sa)), rel=1e-12)


def test_a_parameter_change_keeps_the_deflection_and_reevaluates_sigma():
    tt = tire()
    _, state = warmed(tt)
    stiffer = tt.replace(TIRE.replace({'transient.lateral_stiffness': 2 * KY}))
    out, new = stiffer.step(state, 0.0, 6.0, 0.3, 0.4, 0.0, FZ)
    _, sa = sigmas()
    assert new == state
    assert out.sigma_alpha == pytest.approx(sa / 2, rel=1e-12)
    assert math.tan(out.alpha) == pytest.approx(-state.v / (sa / 2), rel=1e-12)
    final, _ = stiffer.step(new, 0.9, 6.0, 0.3, 0.4, 0.0, FZ)
    assert math.tan(final.alpha) == pytest.approx(0.4 / 6.0, rel=1e-9)


def test_the_first_step_starts_at_the_steady_state():
    tt = tire()
    out, _ = tt.step(tt.initial_state(), 0.005, 20.0, 0.4, 1.0, 0.0, FZ)
    assert (out.result.fx, out.result.fy) == pytest.approx(force(0.02, math.atan(0.05)),
                                                           rel=1e-12)


def test_intervals_hold_backwards_stamps_and_restart_on_a_reset():
    stamps = [10.0, 10.01, 10.02, 10.015, 10.03, 2.0, 2.01]
    np.testing.assert_allclose(intervals(stamps, max_gap=1.0),
                               [0.0, 0.01, 0.01, -0.005, 0.01, -8.03, 0.01], atol=1e-12)
    dt = intervals([1.0, 1.01, math.nan, 1.02], max_gap=1.0)
    assert dt[1] == pytest.approx(0.01) and math.isnan(dt[2]) and dt[3] == pytest.approx(0.01)
    assert next_interval(math.nan, 5.0, 1.0) == (0.0, 5.0)
    assert next_interval(5.0, 4.5, 1.0) == (-0.5, 5.0)         # held: the reference stays


def test_non_finite_input_gives_nan_and_keeps_the_state():
    tt = tire()
    _, state = warmed(tt)
    for bad in ((math.nan, 0.0, 0.0, FZ), (6.0, math.inf, 0.0, FZ), (6.0, 0.0, 0.0, math.nan)):
        vx, vsx, vsy, fz = bad
        out, new = tt.step(state, 0.01, vx, vsx, vsy, 0.0, fz)
        assert new == state and math.isnan(out.result.fx) and math.isnan(out.result.fy)


def test_settings_are_validated_with_the_parameter_rules():
    assert TransientSettings().max_gap == 1.0 and SETTINGS.names() == [
        'low_speed', 'damping_ratio', 'damping_mass', 'max_gap']
    for bad, rule in (({'max_gap': 0.0}, 'max_gap = 0.0: must satisfy 0 < value'),
                      ({'damping_ratio': -1.0}, 'damping_ratio = -1.0'),
                      ({'low_speed': math.nan}, 'low_speed = nan: must be finite'),
                      ({'damping_mass': 'x'}, "damping_mass = 'x': must be a number")):
        with pytest.raises(ParameterError, match=rule):
            TransientSettings(**bad)
    with pytest.raises(ParameterError, match='max_gaps.*did you mean max_gap'):
        tire(max_gaps=2.0)
    with pytest.raises(ParameterError, match='tire.transient.lateral_stiffness = -1.0'):
        TIRE.replace({'transient.lateral_stiffness': -1.0})


# -- standstill ----------------------------------------------------------------------------

def pull(tt, mass, pull_force, direction='x', t_end=10.0, dt=1e-3, fz=FZ):
    """
    Pull a body of ``mass`` on the tire, at rest, with ``pull_force`` from t = 0.

    m dV/dt = P + F(tire); the wheel does not turn, so the slip velocity is the body's
    velocity (du/dt = -vsx at rest). Semi-implicit Euler for the body. SAE axes.
    """
    state = tt.initial_state()
    out, state = tt.step(state, 0.0, 0.0, 0.0, 0.0, 0.0, fz)
    vel = pos = 0.0
    rows = []
    for i in range(int(round(t_end / dt))):
        f = out.result.fx if direction == 'x' else out.result.fy
        vel += dt * (pull_force + f) / mass
        pos += dt * vel
        if direction == 'x':
            out, state = tt.step(state, dt, vel, vel, 0.0, 0.0, fz)
        else:
            out, state = tt.step(state, dt, 0.0, 0.0, vel, 0.0, fz)
        rows.append((dt * (i + 1), pos, vel, out.u if direction == 'x' else out.v,
                     out.result.fx, out.result.fy))
    return np.array(rows).T


@pytest.mark.parametrize('direction', ['x', 'y'])
@pytest.mark.parametrize('mass', [40.0, FZ / G])
def test_a_standstill_pull_below_the_limit_holds_without_creep(direction, mass):
    """
    U -> P/k (small P), static balance, creep < 1 um from 3 to 10 s, no ringing.

    40 kg is the damping's design mass (zeta = 1): no back-swing (above 1e-9 of the peak
    velocity) while the force stays below the friction limit; at 0.9 of the limit the
    limit caps the damping in the first 0.1 s and the back-swing is about 1 %. The
    corner's share of a car, Fz/g = 408 kg, sees zeta = sqrt(40/408) = 0.31: it rings,
    and is within 1e-4 m/s and 1e-4 of its final deflection after 2 s (measured: at most
    3e-5 m/s; from 3 s on it moves less than 1e-8 m).
    """
    limit = limits()[0 if direction == 'x' else 1]
    k = KX if direction == 'x' else KY
    f0 = force(0.0, 0.0)[0 if direction == 'x' else 1]          # ply-steer preload
    design = mass == 40.0
    for frac in (0.05, 0.3, 0.9):
        p = frac * limit
        t, pos, vel, defl, fx, fy = pull(tire(), mass, p, direction)
        f = fx if direction == 'x' else fy
        assert f[-1] == pytest.approx(-p, rel=1e-9)                    # static balance
        if frac == 0.05:
            assert defl[-1] == pytest.approx(-(p + f0) / k, rel=0.02)  # u = P/k
        assert abs(pos[-1] - pos[np.searchsorted(t, 3.0)]) < 1e-6      # creep < 1 um
        late = t >= (1.0 if design else 2.0)
        assert np.abs(vel[late]).max() < (1e-3 if design else 1e-4)
        assert np.abs(defl[late] - defl[-1]).max() < (1e-3 if design else 1e-4) * abs(
            defl[-1])
        if design:   # no oscillation, but where the friction limit caps the damping
            assert vel.min() >= -(1e-9 if frac < 0.9 else 0.02) * vel.max()
        assert np.hypot(fx, fy).max() <= max(limits()) * (1 + 1e-12)


@pytest.mark.parametrize('direction', ['x', 'y'])
def test_standstill_ringing_is_the_damped_oscillator(direction):
    """
    A small pull on the corner mass rings as the linear oscillator of the carcass spring.

    First back-swing of the velocity: exp(-pi zeta / sqrt(1 - zeta^2)) with zeta = c / (2
    sqrt(k m)), c = 2 sqrt(k 40 kg); period 2 pi / (omega sqrt(1 - zeta^2)).
    """
    mass = FZ / G
    k = KX if direction == 'x' else KY
    zeta = math.sqrt(40.0 / mass)
    limit = limits()[0 if direction == 'x' else 1]
    t, pos, vel, defl, fx, fy = pull(tire(), mass, 0.02 * limit, direction, t_end=1.0,
                                     dt=1e-4)
    assert -vel.min() / vel.max() == pytest.approx(
        math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta)), rel=0.03)
    half_period = math.pi / (math.sqrt(k / mass) * math.sqrt(1 - zeta * zeta))
    assert t[np.argmin(vel)] - t[np.argmax(vel)] == pytest.approx(half_period, rel=0.03)


@pytest.mark.parametrize('direction', ['x', 'y'])
def test_a_standstill_pull_above_the_limit_slides(direction):
    limit = limits()[0 if direction == 'x' else 1]
    t, pos, vel, defl, fx, fy = pull(tire(), 40.0, 1.2 * limit, direction, t_end=2.0)
    assert vel[-1] > 0.2 * limit / 40.0 * 1.5      # accelerates: P - F >= 0.2 P
    assert np.all(np.diff(vel[t > 0.2]) > 0)
    mu = max(evaluate(STEADY, 1.0, 0.0, 0.0, FZ).mu_sliding_x,
             evaluate(STEADY, 0.0, 1.5, 0.0, FZ).mu_sliding_y)
    assert np.hypot(fx, fy).max() <= max(max(limits()), mu * FZ) * (1 + 1e-12)


def test_the_friction_cap_bounds_the_deflection_at_rest():
    """A wheel spinning on the spot: S' slides at 3 F_max / k, the force is saturated."""
    tt = tire()
    lx, ly = limits()
    state = rolling(tt, 0.0)
    series, state = tt.replay(0.01, 0.0, np.full(1000, 1.0), -0.5, 0.0, FZ, state)
    cap_u, cap_v = 3 * lx / KX, 3 * ly / KY
    assert np.abs(series.u).max() == pytest.approx(cap_u, rel=1e-12)
    assert np.abs(series.v).max() == pytest.approx(cap_v, rel=1e-12)
    assert (state.u, state.v) == pytest.approx((-cap_u, cap_v), rel=1e-12)
    o = evaluate(STEADY, 0.0, 0.0, 0.0, FZ)
    fx, fy = force(3 * lx / (4 / math.pi * o.longitudinal_stiffness),      # braking
                   -math.atan(3 * ly / (4 / math.pi * o.cornering_stiffness)))
    assert (series.result.fx[-1], series.result.fy[-1]) == pytest.approx((fx, fy), rel=1e-12)
    assert series.damping_x[-1] == 0.0 and series.damping_y[-1] == 0.0   # sliding


def test_the_low_speed_damping_law():
    """C = 2 zeta sqrt(k m) (1 + cos(pi V/V_low))/2 below V_low, on the deflection rate."""
    tt = tire(damping_ratio=0.7, damping_mass=50.0)
    out, _ = tt.step(rolling(tt, 0.0), 1e-3, 0.0, -0.01, 0.02, 0.0, FZ)
    c_x, c_y = 2 * 0.7 * math.sqrt(KX * 50.0), 2 * 0.7 * math.sqrt(KY * 50.0)
    assert out.damping_x == pytest.approx(c_x * 0.01, rel=1e-12)     # du/dt = -vsx
    assert out.damping_y == pytest.approx(-c_y * 0.02, rel=1e-12)
    _, sa = sigmas()
    for speed, weight in ((0.25, (1 + math.cos(math.pi / 4)) / 2), (0.5, 0.5)):
        out, _ = tt.step(rolling(tt, speed), 1e-3, speed, 0.0, 0.02, 0.0, FZ)
        rate = -0.02 - speed / sa * out.v                               # dv/dt, the ODE
        assert out.damping_y == pytest.approx(c_y * weight * rate, rel=1e-12)
    for speed in (1.0, 2.0, 30.0):
        series, _ = tt.replay(1e-3, speed, np.linspace(-0.1, 0.1, 50), 0.05, 0.0, FZ)
        assert not series.damping_x.any() and not series.damping_y.any()


# -- zero stiffness, finiteness, replay ------------------------------------------------------

finite = st.floats(allow_nan=False, allow_infinity=False)
# TRANSIENT_EXAMPLES=5000 pytest ... for a longer search
SETTINGS_HYP = settings(max_examples=int(os.environ.get('TRANSIENT_EXAMPLES', '120')),
                        deadline=None, suppress_health_check=[HealthCheck.too_slow])


@SETTINGS_HYP
@given(st.floats(1e-3, 80.0), st.floats(-30.0, 30.0), st.floats(-30.0, 30.0),
       st.floats(-0.2, 0.2), st.floats(1.0, 12000.0), st.floats(0.0, 2.0), st.booleans())
def test_zero_carcass_stiffness_is_the_steady_state_model(vx, vsx, vsy, gamma, fz, dt, both):
    params = STEADY if both else STEADY.replace({'transient.lateral_stiffness': KY})
    tt = tire(params)
    state = tt.initial_state()
    for _ in range(2):
        out, state = tt.step(state, dt, vx, vsx, vsy, gamma, fz)
    expected = evaluate(STEADY, vsx / vx, math.atan(vsy / vx), gamma, fz)
    if both:
        assert out.result == expected                          # bit for bit
        assert (out.u, out.v, out.damping_x, out.damping_y) == (0.0, 0.0, 0.0, 0.0)
    else:
        assert out.kappa == vsx / vx and out.sigma_kappa == 0.0 and out.u == 0.0


def test_zero_stiffness_at_rest_is_defined():
    tt = tire(STEADY)
    out, _ = tt.step(tt.initial_state(), 0.0, 0.0, 0.0, 0.0, 0.0, FZ)
    assert out.result == evaluate(STEADY, 0.0, 0.0, 0.0, FZ)
    out, _ = tt.step(tt.initial_state(), 0.0, 0.0, -0.3, 0.2, 0.0, FZ)
    assert out.result == evaluate(STEADY, -1e300, math.pi / 2, 0.0, FZ)   # spinning, sideways


dts = st.one_of(st.just(0.0), st.floats(-2.0, 2.0), st.floats(1e-12, 1e-6),
                st.floats(1e3, 1e300), finite)
speeds = st.one_of(st.just(0.0), st.floats(-50.0, 50.0), finite)
loads = st.one_of(st.just(0.0), st.floats(-100.0, 0.0), st.floats(1e-300, 1.0),
                  st.floats(1.0, 2e4), finite)
message = st.tuples(dts, speeds, speeds, speeds, st.floats(-1.0, 1.0) | finite, loads)
sequences = st.lists(message, min_size=1, max_size=12)
options = st.fixed_dictionaries({
    'transient.longitudinal_stiffness': st.sampled_from([0.0, 1.0, KX, 1e8]),
    'transient.lateral_stiffness': st.sampled_from([0.0, 1e-3, KY]),
    'transient.load_exponent': st.sampled_from([0.0, 0.5, -2.0]),
    'low_speed': st.sampled_from([0.0, 1.0, 10.0]),
    'damping_ratio': st.sampled_from([0.0, 1.0, 100.0])})


def from_options(opts):
    tire_values = {k: v for k, v in opts.items() if k.startswith('transient.')}
    return tire(STEADY.replace(tire_values),
                **{k: v for k, v in opts.items() if not k.startswith('transient.')})


@SETTINGS_HYP
@given(options, sequences)
def test_finite_inputs_give_finite_outputs(opts, msgs):
    tt = from_options(opts)
    state = tt.initial_state()
    for msg in msgs:
        out, state = tt.step(state, *msg)
        values = [out.result.fx, out.result.fy, *out[1:], state.u, state.v]
        assert all(math.isfinite(v) for v in values), (out, state)


@SETTINGS_HYP
@given(options, st.lists(st.tuples(dts, st.floats(-40.0, 40.0), st.floats(-40.0, 40.0),
                                   st.floats(-40.0, 40.0), st.just(0.0),
                                   st.floats(0.0, 12000.0)), min_size=1, max_size=12))
def test_the_force_never_exceeds_the_friction_bound(opts, msgs):
    tt = from_options(opts)
    state = tt.initial_state()
    for msg in msgs:
        out, state = tt.step(state, *msg)
        r = out.result
        mu = max(r.mu_peak_x, r.mu_peak_y, r.mu_sliding_x, r.mu_sliding_y)
        assert math.hypot(r.fx, r.fy) <= mu * msg[-1] * (1 + 1e-12) + 1e-9


def assert_close(got, want, rtol, atol, name):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    both_nan = np.isnan(got) & np.isnan(want)
    ok = both_nan | (np.abs(got - want) <= rtol * np.abs(want) + atol)
    assert np.all(ok), (name, got[~ok], want[~ok])


@SETTINGS_HYP
@given(options, sequences)
def test_replay_equals_stepping(opts, msgs):
    tt = from_options(opts)
    cols = [np.array(c) for c in zip(*msgs)]
    series, final = tt.replay(*cols)
    outs, state = run(tt, *cols)
    assert final.initialised == state.initialised
    np.testing.assert_allclose([final.u, final.v], [state.u, state.v], rtol=1e-12, atol=0)
    scale = 1e-12 * np.maximum(1.0, np.abs(cols[5]))   # forces and moments: 1e-12 Fz
    for name in ('kappa', 'alpha', 'u', 'v', 'sigma_kappa', 'sigma_alpha', 'damping_x',
                 'damping_y'):
        absolute = scale if name.startswith('damping') else 0.0
        assert_close(getattr(series, name), [getattr(o, name) for o in outs], 1e-12,
                     absolute, name)
    for field in ('fx', 'fy', 'mz'):
        assert_close(getattr(series.result, field), [getattr(o.result, field) for o in outs],
                     1e-12, scale, field)


def test_replay_of_a_long_sequence_matches_to_1e_12():
    rng = np.random.default_rng(7)
    n = 3000
    dt = np.abs(rng.normal(2e-3, 2e-3, n))
    dt[::500] = -0.01
    dt[250] = 3.0
    vx = np.clip(np.cumsum(rng.normal(0, 0.3, n)), -5, 40)
    vsx, vsy = rng.normal(0, 0.3, n), rng.normal(0, 0.5, n)
    fz = 4000 + 1500 * np.sin(np.arange(n) / 50)
    fz[1000:1010] = 0.0
    tt = tire()
    series, _ = tt.replay(dt, vx, vsx, vsy, 0.01, fz)
    outs, _ = run(tt, dt, vx, vsx, vsy, 0.01, fz)
    for name in ('fx', 'fy'):
        want = np.array([getattr(o.result, name) for o in outs])
        np.testing.assert_allclose(getattr(series.result, name), want, rtol=1e-12, atol=1e-9)
    for name in ('u', 'v'):
        np.testing.assert_array_equal(getattr(series, name), [getattr(o, name) for o in outs])


def test_relaxation_lengths_follow_the_load_law():
    params = TIRE.replace({'transient.load_exponent': 0.7, 'transient.reference_load': 3000.0})
    tt = tire(params)
    for f in (2000.0, 4000.0, 8000.0):
        law = (f / 3000.0) ** 0.7
        assert tt.relaxation_lengths(f) == pytest.approx(sigmas(f, KX * law, KY * law),
                                                         rel=1e-12)


def test_the_stateful_evaluator_is_public():
    import tire_model_ros
    assert 'TransientTire' in tire_model_ros.__all__
    assert tire_model_ros.TransientTire is TransientTire


# -- the edges of issue 21: start-up, gaps and glitches --------------------------------------

GOODYEAR = load_preset('goodyear_p225_60r16')


@pytest.mark.parametrize('vx, vsx, vsy', [(1e-9, 1e-9, 0.0), (-1e-9, -1e-9, 0.0),
                                          (0.0, 0.0, 1e-9), (0.0, -1e-9 * 0.31, 0.0)])
def test_the_first_message_and_a_gap_obey_the_distance_rolled(vx, vsx, vsy):
    """
    A slip velocity of rounding size at rest: no force at the first message (was 4.2 kN).

    From relaxed, ``du/dt = -vs`` over max_gap with nothing rolled: ``|u| <= |vs|`` T,
    here 1e-9 m, so the force is below a millinewton (k u = 4e-4 N).
    """
    tt = tire(GOODYEAR)
    zero, _ = tt.step(tt.initial_state(), 0.0, vx, 0.0, 0.0, 0.0, FZ)   # no slip velocity
    out, state = tt.step(tt.initial_state(), 0.0, vx, vsx, vsy, 0.0, FZ)
    assert abs(state.u) <= 1.01e-9 and abs(state.v) <= 1.01e-9
    assert abs(out.result.fx - zero.result.fx) < 1e-3
    assert abs(out.result.fy - zero.result.fy) < 1e-3


def test_a_pause_keeps_the_deflection_of_a_standing_wheel():
    """A 10 s gap at rest: the deflection that held the wheel is kept (no work is done)."""
    tt = tire(GOODYEAR)
    _, state = tt.step(tt.initial_state(), 0.0, 0.0, 0.0, 0.0, 0.0, FZ)
    _, state = tt.step(state, 0.01, 0.0, 1e-3, 0.0, 0.0, FZ)      # pushed 10 um
    held, _ = tt.step(state, 0.001, 0.0, 0.0, 0.0, 0.0, FZ)
    for gap in (10.0, -10.0, math.nan):
        out, after = tt.step(state, gap, 1e-12, 1e-12, 0.0, 0.0, FZ)
        assert after.u == pytest.approx(state.u, rel=1e-9, abs=1.1e-12)
        assert out.result.fx == pytest.approx(held.result.fx, rel=1e-6)


@pytest.mark.parametrize('speed', [20.0, 2.0, 1.5, 0.0])
@pytest.mark.parametrize('spin', [1000.0, 1e300])
def test_a_glitch_relaxes_within_a_few_relaxation_lengths(speed, spin):
    """
    One 1 ms state with a wild spin, then clean rolling: the carcass holds at most 3 F_max/k.

    Capped at every speed, the deflection relaxes as e^(-s/sigma) from the cap, so |Fx|
    is below 10 % of F_max once 4 relaxation lengths are rolled (3 e^-4 < 0.1 of the
    linear force); at rest the force stays below the friction limit.
    """
    tt = tire(GOODYEAR)
    re = 0.31
    state = tt.step(tt.initial_state(), 0.0, speed, 0.0, 0.0, 0.0, FZ)[1]
    _, state = tt.step(state, 0.001, speed, speed - spin * re, 0.0, 0.0, FZ)
    sk, _ = tt.relaxation_lengths(FZ)
    fmax = tt.properties(FZ).longitudinal_friction
    assert abs(state.u) <= 3 * fmax / tt.law.at(FZ)[0] * (1 + 1e-12)
    free = tt.step(tt.initial_state(), 0.0, speed, 0.0, 0.0, 0.0, FZ)[0].result.fx
    dt = 0.001
    n = int(4 * sk / speed / dt) + 1 if speed > 0 else 2000
    series, _ = tt.replay(dt, speed, np.zeros(n), 0.0, 0.0, FZ, state)
    assert np.all(np.abs(series.result.fx) <= 1.2 * fmax)
    if speed > 0:
        assert abs(series.result.fx[-1] - free) < 0.1 * fmax


def lockup_then_release(tt, mass, v0=5.0, dt=1e-3, t_end=3.0, fz=FZ):
    """
    Brake a corner of ``mass`` from ``v0`` with its wheel locked (spin 0) until it stands.

    m dV/dt = Fx(tire), the slip velocity is the body's velocity (``vsx = vx``), the
    wheel stays locked after the stop, so the carcass springs the body back. Returns the
    positions, velocities and deflections of each step.
    """
    state = tt.step(tt.initial_state(), 0.0, v0, 0.0, 0.0, 0.0, fz)[1]
    out, state = tt.step(state, dt, v0, v0, 0.0, 0.0, fz)
    vel, pos = v0, 0.0
    rows = []
    for _ in range(int(round(t_end / dt))):
        vel += dt * out.result.fx / mass
        pos += dt * vel
        out, state = tt.step(state, dt, vel, vel, 0.0, 0.0, fz)
        rows.append((pos, vel, out.u))
    return np.array(rows).T


def test_after_a_locked_slide_stops_the_contact_point_springs_back_within_f_max_over_k():
    """
    A locked wheel slides a 408 kg corner (Fz/g) to rest from 5 m/s; then it springs back.

    Friction holds at most F_max on the carcass spring, so the carcass deflection the
    body is sprung back by is at most F_max / k (10.7 mm for the Goodyear at 4 kN):
    measured from the stop to where the carcass first lets go (its deflection crosses
    0), 0.985 F_max / k; the slip state sat at the cap 3 F_max / k, by which the body
    sprang back before (2.88 F_max / k, 30.8 mm). Settled, after the ringing of the
    underdamped corner (zeta = 0.31), 1.026 F_max / k (partial sliding on each reload).
    """
    tt = tire(GOODYEAR)
    fmax = tt.properties(FZ).longitudinal_friction
    limit = fmax / tt.law.at(FZ)[0]
    pos, vel, u = lockup_then_release(tt, FZ / G)
    stop = int(np.argmax(vel <= 0.0))
    assert 0 < stop and abs(u[stop]) > 2.5 * limit            # it slid: the state at the cap
    release = stop + int(np.argmax(u[stop:] * u[stop] <= 0.0))
    assert release > stop
    assert pos[stop] - pos[release] <= 1.01 * limit
    assert pos[stop] - pos[release] >= 0.9 * limit             # and it does spring back
    assert abs(vel[-1]) < 1e-6
    assert pos[stop] - pos[-1] <= 1.05 * limit


@pytest.mark.parametrize('state', [1e-9, 1e-3, 0.01, 0.03, 0.0322, -0.02, 1.0])
def test_the_carcass_deflection_is_the_brush_curve_and_inverts(state):
    """u_c = F_brush / k <= F_max / k, equal at the cap; slip_state inverts it to 1e-12."""
    from tire_model_ros.transient.relaxation import carcass_deflection, slip_state
    k, limit = 4.0e5, 4291.67
    cap = 3 * limit / k
    u = carcass_deflection(min(max(state, -cap), cap), k, limit)
    theta = min(abs(state) * k / (3 * limit), 1.0)
    assert u == pytest.approx(math.copysign(limit * (1 - (1 - theta) ** 3) / k, state),
                              rel=1e-12)
    assert abs(u) <= limit / k * (1 + 1e-15)
    assert slip_state(u, k, limit) == pytest.approx(min(max(state, -cap), cap), rel=1e-9)


@pytest.mark.parametrize('params', [GOODYEAR, 'MagicFormula61_Parameters'])
def test_transient_tire_turns_ply_steer_round_in_reverse(params):
    """Free rolling at +-10 m/s through TransientTire: the zero-slip Fy changes sign."""
    if isinstance(params, str):
        from conftest import ROOT
        from tire_model_ros import load_tire
        params = load_tire(str(ROOT / 'test' / 'data' / 'magic_formula' / 'tir'
                               / f'{params}.tir'))
        params = params.replace({'transient.longitudinal_stiffness': KX,
                                 'transient.lateral_stiffness': KY})
    tt = tire(params)
    fz = 4000.0
    ahead, _ = tt.step(tt.initial_state(), 0.0, 10.0, 0.0, 0.0, 0.0, fz)
    back, _ = tt.step(tt.initial_state(), 0.0, -10.0, 0.0, 0.0, 0.0, fz)
    assert abs(ahead.result.fy) > 20.0
    assert back.result.fy == pytest.approx(-ahead.result.fy, rel=1e-9)
    series, _ = tt.replay(0.001, np.array([10.0, -10.0]), 0.0, 0.0, 0.0, fz)
    assert series.result.fy[1] == pytest.approx(-series.result.fy[0], rel=1e-6)
