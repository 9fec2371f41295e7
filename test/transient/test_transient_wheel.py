"""
The transient-slip stage of one wheel (transient/wheel_stage.py), fed by wheel states.

It sits between ``WheelStateAdapter.inputs`` and the model call: a tire without carcass
stiffness passes through untouched (bit for bit); one with them builds its force over the
relaxation length of the rolled distance, applies the stream rules by stamp, works in SAE
and ISO alike, with any registered model, and its replay is its stepping.
"""

import math

from fixtures.magic_formula_lite import B, C, lite_tire, MU
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.transient.relaxation import TransientState
from tire_model_ros.transient.wheel_stage import TransientWheel
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

R0, CZ, H = 0.338, 2.3e5, 0.32
RE = R0 - (R0 - H) / 3
KX, KY = 4.0e5, 1.6e5
GEOMETRY = {'geometry.unloaded_radius': R0, 'geometry.vertical_stiffness': CZ,
            'geometry.vertical_damping': 500.0}
STEADY = load_preset('default').replace({**GEOMETRY, 'transient.longitudinal_stiffness': 0.0,
                                         'transient.lateral_stiffness': 0.0})
TIRE = STEADY.replace({'transient.longitudinal_stiffness': KX,
                       'transient.lateral_stiffness': KY})
FZ = 4000.0


def state(vx=10.0, vy=0.0, omega=None, z=H):
    """Return an upright wheel heading world +x (link = world axes): (p, q, v, w)."""
    omega = vx / RE if omega is None else omega
    return (0.0, 0.0, z), (0.0, 0.0, 0.0, 1.0), (vx, vy, 0.0), (0.0, omega, 0.0)


def model(tire, i, convention):
    s = -1.0 if convention == 'iso' else 1.0
    return tire.model.point(tire.coefficients, s * i.kappa, s * i.alpha, i.gamma, i.fz, 1.0,
                            None, i.speed, None)


def serve(adapter, tw, stamp, st_, load=FZ):
    """Serve one message as the node does: inputs, before, the model, after, wrench."""
    i = tw.before(adapter.inputs(*st_, load=load), stamp)
    result = tw.after(i, model(adapter.tire, i, adapter.convention))
    return i, result, adapter.wrench(i, result)


def test_the_contact_velocities_are_in_the_inputs():
    i = WheelStateAdapter(TIRE).inputs(*state(12.0, -0.7, 11.0 / RE), load=FZ)
    assert (i.vx, i.vy) == pytest.approx((12.0, -0.7), rel=1e-15)
    assert i.vx - i.rolling_speed == pytest.approx(1.0, rel=1e-12)   # Vsx = Vx - omega Re
    assert i.kappa == pytest.approx(1.0 / 12.0, rel=1e-12)          # SAE: Vsx / |Vx|


@settings(max_examples=100, deadline=None)
@given(st.floats(-30.0, 30.0), st.floats(-5.0, 5.0), st.floats(-100.0, 100.0),
       st.floats(0.28, 0.345), st.sampled_from(['sae', 'iso']))
def test_without_carcass_stiffness_the_stage_is_the_identity(vx, vy, omega, z, convention):
    adapter = WheelStateAdapter(STEADY, convention=convention)
    tw = TransientWheel(STEADY, convention)
    assert not tw.active
    for stamp in (0.0, 0.001):
        i = adapter.inputs(*state(vx, vy, omega, z))
        assert tw.before(i, stamp) is i
        result = model(STEADY, i, convention)
        assert tw.after(i, result) is result
        plain = adapter.serve(*state(vx, vy, omega, z))
        assert adapter.serve(*state(vx, vy, omega, z), transient=tw, stamp=stamp) == plain


@pytest.mark.parametrize('convention', ['sae', 'iso'])
@pytest.mark.parametrize('speed, dt', [(3.0, 1e-3), (10.0, 1e-3), (10.0, 0.02),
                                       (30.0, 5e-3)])
def test_a_step_in_slip_angle_builds_over_the_relaxation_length(convention, speed, dt):
    """Fy(s) - Fy(0) = (Fy_ss - Fy(0)) (1 - exp(-s/sigma_alpha)), s = V t, to 1 %."""
    adapter = WheelStateAdapter(TIRE, convention=convention)
    tw = TransientWheel(TIRE, convention)
    o = evaluate(TIRE, 0.0, 0.0, 0.0, FZ)
    sigma = 4 / math.pi * o.cornering_stiffness / KY
    slip = 0.002
    _, first, _ = serve(adapter, tw, 100.0, state(speed))
    n = int(math.ceil(5 * sigma / speed / dt))
    fy = []
    for k in range(1, n + 1):
        _, result, _ = serve(adapter, tw, 100.0 + k * dt, state(speed, speed * math.tan(slip)))
        fy.append(result.fy)
    steady = evaluate(TIRE, 0.0, -slip, 0.0, FZ, speed=speed).fy    # moving left: SAE -alpha
    s = speed * dt * np.arange(1, n + 1)
    rel = (np.array(fy) - first.fy) / (steady - first.fy)
    assert np.max(np.abs(rel - (1 - np.exp(-s / sigma)))) < 0.01
    assert tw.diagnostics.sigma_alpha == pytest.approx(sigma, rel=1e-12)
    assert tw.diagnostics.dt == pytest.approx(dt, rel=1e-9)


def test_sae_and_iso_give_the_same_wrench():
    runs = {}
    for convention in ('sae', 'iso'):
        adapter = WheelStateAdapter(TIRE, convention=convention, wrench_frame='world')
        tw = TransientWheel(TIRE, convention)
        out = []
        for k in range(50):
            st_ = state(0.3 + 0.1 * k, 0.05 * math.sin(k / 5), (0.2 + 0.1 * k) / RE)
            out.append(serve(adapter, tw, 0.002 * k, st_)[2])
        runs[convention] = (out, tw.state)
    assert runs['sae'][0] == runs['iso'][0]
    (u1, v1, _), (u2, v2, _) = runs['sae'][1], runs['iso'][1]
    assert u1 == u2 and v1 == -v2


def test_standstill_the_tire_is_the_carcass_spring():
    """A locked wheel whose centre creeps 0.1 mm forward: Fx = -k_x u, no slip anywhere."""
    adapter = WheelStateAdapter(TIRE.replace({'ply_steer': 0.0}), wrench_frame='world')
    tw = TransientWheel(adapter.tire, low_speed=1e-9)         # no damping: the spring alone
    serve(adapter, tw, 0.0, state(0.0, 0.0, 0.0))
    _, result, (force, _) = serve(adapter, tw, 0.001, state(0.1, 0.0, 0.0))
    sigma = 4 / math.pi * evaluate(TIRE, 0.0, 0.0, 0.0, FZ).longitudinal_stiffness / KX
    # du/dt + (V/sigma) u = -Vsx over 1 ms at V = Vsx = 0.1 m/s: S' stays behind, 0.1 mm
    assert tw.state.u == pytest.approx(-sigma * -math.expm1(-1e-4 / sigma), rel=1e-12)
    assert force[0] == pytest.approx(KX * tw.state.u, rel=2e-3)   # the spring pulls back
    assert result.fx == force[0]


def test_the_stamp_rules():
    adapter = WheelStateAdapter(TIRE)
    tw = TransientWheel(TIRE, max_gap=0.5)
    a = state(5.0, 0.4, 5.2 / RE)
    i0, r0, _ = serve(adapter, tw, 10.0, a)        # first: from relaxed over max_gap
    kin = adapter.inputs(*a, load=FZ)
    built = [-math.expm1(-5.0 * 0.5 / sigma) for sigma in
             (tw.diagnostics.sigma_kappa, tw.diagnostics.sigma_alpha)]
    assert i0.kappa == pytest.approx(-0.2 / 5.0 * built[0], rel=1e-12)
    assert math.tan(i0.alpha) == pytest.approx(-0.4 / 5.0 * built[1], rel=1e-12)
    assert kin.kappa == pytest.approx(-0.2 / 5.0, rel=1e-12)
    b = state(5.0, -0.4, 4.8 / RE)
    serve(adapter, tw, 10.01, b)
    moving = tw.state
    again = serve(adapter, tw, 10.01, b)                        # a repeat: the same output
    assert tw.state == moving and tw.diagnostics.dt == 0.0
    assert again == serve(adapter, tw, 10.01, b)
    serve(adapter, tw, 10.005, b)                               # older: held
    assert tw.state == moving and tw.reference_time == 10.01
    serve(adapter, tw, 10.02, b)
    assert tw.diagnostics.dt == pytest.approx(0.01)             # from the held reference
    for stamp in (11.0, 5.0, math.nan):                         # gap, reset, no stamp
        ref = tw.replace()                 # the state held, the inputs held over max_gap
        want, _, _ = serve(adapter, ref, ref.reference_time + 0.5, a)
        i, _, _ = serve(adapter, tw, stamp, a)
        assert (i.kappa, i.alpha) == (want.kappa, want.alpha) and tw.state == ref.state
        serve(adapter, tw, 20.0 if stamp != 5.0 else 5.01, b)
    i, air, _ = serve(adapter, tw, 30.0, a, load=0.0)           # airborne
    assert tw.state == TransientState(0.0, 0.0, True) and air.fx == air.fy == 0.0
    tw.reset()
    assert tw.state == TransientState() and math.isnan(tw.reference_time)


def test_a_parameter_change_keeps_the_state():
    adapter = WheelStateAdapter(TIRE)
    tw = TransientWheel(TIRE)
    serve(adapter, tw, 0.0, state(6.0))
    serve(adapter, tw, 0.02, state(6.0, 0.5))
    stiffer = tw.replace(TIRE.replace({'transient.lateral_stiffness': 2 * KY}),
                         damping_ratio=0.5)
    assert stiffer.state == tw.state and stiffer.reference_time == 0.02
    assert stiffer.settings.damping_ratio == 0.5
    i, _, _ = serve(adapter, stiffer, 0.02, state(6.0, 0.5))
    sigma = stiffer.diagnostics.sigma_alpha
    assert sigma == pytest.approx(tw.diagnostics.sigma_alpha / 2, rel=1e-12)
    assert math.tan(i.alpha) == pytest.approx(-tw.state.v / sigma, rel=1e-12)
    assert not tw.replace(STEADY).active                          # steady: starts over
    wet = tw.replace(road_friction_scale=0.5)                     # the road, not the tire
    assert wet.state == tw.state and wet.road_friction_scale == 0.5


def test_the_serve_shortcut_runs_the_stage():
    adapter = WheelStateAdapter(TIRE, wrench_frame='world')
    one, two = TransientWheel(TIRE), TransientWheel(TIRE)
    for k, v in enumerate((0.0, 0.3, 0.3, -0.2)):   # above the slip-speed floor: no fade
        st_ = state(2.0, v, 1.6 / RE)
        served = adapter.serve(*st_, load=FZ, transient=one, stamp=0.01 * k)
        i, result, (force, torque) = serve(adapter, two, 0.01 * k, st_)
        assert served.inputs == i and served.result == result
        assert (served.force, served.torque) == (force, torque)
    with pytest.raises(ValueError, match='stamp'):
        adapter.serve(*st_, load=FZ, transient=one)
    with pytest.raises(ValueError, match="'iso' axes"):
        adapter.serve(*st_, load=FZ, transient=TransientWheel(TIRE, 'iso'), stamp=1.0)


@pytest.mark.parametrize('road', [1.0, 0.5])
def test_the_damping_stays_inside_the_friction_ellipse(road):
    """A wheel at rest kicked sideways at 2 m/s: the damping would be 10 kN, far beyond."""
    adapter = WheelStateAdapter(TIRE, road_friction_scale=road)
    tw = TransientWheel(TIRE).replace(road_friction_scale=road)
    for stamp, kick in ((0.0, 0.0), (0.001, 2.0)):
        i = tw.before(adapter.inputs(*state(0.0, kick, 0.0), load=FZ), stamp)
        result = tw.after(i, TIRE.model.point(TIRE.coefficients, i.kappa, i.alpha, i.gamma,
                                              i.fz, road, None, i.speed, None))
    o = evaluate(TIRE, 0.0, 0.0, 0.0, FZ, road_friction_scale=road)
    lx, ly = o.mu_peak_x * FZ, o.mu_peak_y * FZ
    assert (result.fx / lx) ** 2 + (result.fy / ly) ** 2 == pytest.approx(1.0, rel=1e-9)
    assert abs(tw.diagnostics.damping_y) > 0.0


def test_replay_is_stepping():
    """The offline recursion over recorded inputs equals the node's per-message calls."""
    adapter = WheelStateAdapter(TIRE)
    rng = np.random.default_rng(3)
    n = 600
    stamps = np.cumsum(np.abs(rng.normal(2e-3, 2e-3, n)))
    stamps[100] = stamps[99] - 0.003                            # held
    stamps[300:] += 2.0                                         # a gap
    speeds = np.clip(np.cumsum(rng.normal(0, 0.2, n)), -3, 20)
    inputs = [adapter.inputs(*state(v, 0.3 * math.sin(k / 30), (v + 0.1 * rng.normal()) / RE),
                             load=0.0 if 400 <= k < 405 else FZ + 500 * math.sin(k / 40))
              for k, v in enumerate(speeds)]
    tw = TransientWheel(TIRE)
    stepped = []
    for t, i in zip(stamps, inputs):
        j = tw.before(i, t)
        stepped.append((j.kappa, j.alpha, tw.after(j, model(TIRE, j, 'sae'))))
    series, (final, ref) = TransientWheel(TIRE).replay(stamps, inputs)
    assert final == tw.state and ref == tw.reference_time
    np.testing.assert_array_equal(series.kappa, [s[0] for s in stepped])
    np.testing.assert_array_equal(series.alpha, [s[1] for s in stepped])
    out = TIRE.model.array(TIRE.coefficients, series.kappa, series.alpha,
                           [i.gamma for i in inputs], [i.fz for i in inputs], 1.0, None,
                           None, None)
    fx, fy = series.after(out.fx, out.fy)
    np.testing.assert_allclose(fx, [s[2].fx for s in stepped], rtol=1e-12, atol=1e-8)
    np.testing.assert_allclose(fy, [s[2].fy for s in stepped], rtol=1e-12, atol=1e-8)
    assert np.any(series.damping_x != 0.0)                      # it did cross low speed
    half, start = TransientWheel(TIRE).replay(stamps[:250], inputs[:250])
    rest, end = TransientWheel(TIRE).replay(stamps[250:], inputs[250:], start)
    np.testing.assert_array_equal(np.concatenate([half.alpha, rest.alpha]), series.alpha)
    assert end == (final, ref)


def test_another_model_through_the_generic_slip_properties():
    """A pure-slip Magic Formula: sigma = B C D / k with D = mu Fz, and its step response."""
    tire = lite_tire(**GEOMETRY, **{'transient.lateral_stiffness': KY,
                                    'transient.longitudinal_stiffness': KX})
    adapter = WheelStateAdapter(tire)
    tw = TransientWheel(tire)
    speed, dt, slip = 10.0, 1e-3, 1e-3
    sigma = B * C * MU * FZ / KY
    serve(adapter, tw, 0.0, state(speed))
    fy = [serve(adapter, tw, k * dt, state(speed, -speed * math.tan(slip)))[1].fy
          for k in range(1, 300)]
    assert tw.diagnostics.sigma_alpha == pytest.approx(sigma, rel=2e-6)   # h^2 of the
    assert tw.diagnostics.sigma_kappa == pytest.approx(B * C * MU * FZ / KX, rel=2e-6)
    s = speed * dt * np.arange(1, 300)
    steady = -MU * FZ * math.sin(C * math.atan(B * slip))   # moving right: SAE alpha > 0
    assert np.max(np.abs(np.array(fy) / steady - (1 - np.exp(-s / sigma)))) < 2e-3
