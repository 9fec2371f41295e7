"""
The wheel-state input of the serving layer (``input: state``), without ROS.

State bags written to reproduce a scenario's slips and loads must give the scenario's
wrenches (carried to the wheel centre); the load comes from the deflection or the topic
under the node's rules; reverse travel and standstill obey the physical sign statements;
the configuration is refused with the parameter's name when the tire lacks its geometry.
"""

import math

from conftest import ROOT
from fixtures.tolerances import BASELINE
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.core.errors import ParameterError
from tire_model_ros.io.bags import read_messages
from tire_model_ros.io.cdr import decode_many, read_odometry
from tire_model_ros.io.compare import compare
from tire_model_ros.io.scenarios import SCENARIOS, write_scenario
from tire_model_ros.serving.assembly import apply_change, build_service, prepare_change
from tire_model_ros.serving.params_files import load_params_file
from tire_model_ros.serving.replay import replay, replay_states
from tire_model_ros.wheel.low_speed import fade_zero_slip, standstill_weight

DATA = ROOT / 'test' / 'data'
STATE_PARAMS = ROOT / 'config' / 'tire_force_node_state.yaml'
SLIPS_PARAMS = ROOT / 'config' / 'tire_force_node.yaml'
TIRE = load_preset('default')
#: the steady-state tire: each state's wrench depends on that state alone
STEADY = {'tire.transient.longitudinal_stiffness': 0.0, 'tire.transient.lateral_stiffness': 0.0}
R0 = TIRE['geometry.unloaded_radius']
CZ = TIRE['geometry.vertical_stiffness']


def _wrenches(path, wheel):
    raws = [bytes(r) for _, _, _, r in read_messages(path, [f'/{wheel}/wrench'])]
    return decode_many(raws, 6)


@pytest.mark.parametrize('name', ['braking_in_turn', 'wheel_lift', 'step_steer',
                                  'slip_angle_sweep'])
def test_a_state_bag_gives_the_wrenches_of_its_slips(tmp_path, name):
    """
    The same scenario as slips and as wheel states: equal forces, moments + r x F.

    The states roll the wheel by the inclination about its heading (world x) with the
    centre at (R0 - Fz/C_z) cos(gamma): the contact point lies at
    r = R_l (0, sin(gamma), -cos(gamma)) from the centre (in the plane of the wheel,
    straight down its radius), so the centre's moment is M + r x F.
    """
    write_scenario(name, tmp_path / 'slips')
    write_scenario(name, tmp_path / 'states', input_kind='state')
    replay(tmp_path / 'slips', tmp_path / 'slips_out', load_params_file(SLIPS_PARAMS),
           progress=False)
    steady = {**load_params_file(STATE_PARAMS), 'tire.transient.longitudinal_stiffness': 0.0,
              'tire.transient.lateral_stiffness': 0.0}   # steady state: the slips' wrenches
    replay(tmp_path / 'states', tmp_path / 'states_out', steady, progress=False)
    data = SCENARIOS[name]()
    for k, wheel in enumerate(['front_left', 'front_right', 'rear_left', 'rear_right']):
        _, at_contact = _wrenches(tmp_path / 'slips_out', wheel)
        _, at_centre = _wrenches(tmp_path / 'states_out', wheel)
        assert at_contact.shape == at_centre.shape and len(at_centre) == len(data['t'])
        gamma = data['kinematics'][:, k, 2]
        loaded = R0 - data['load'][:, k] / CZ
        lever = np.column_stack([np.zeros_like(gamma), loaded * np.sin(gamma),
                                 -loaded * np.cos(gamma)])
        force = at_contact[:, :3]
        np.testing.assert_allclose(at_centre[:, :3], force, rtol=1e-9, atol=1e-6)
        np.testing.assert_allclose(at_centre[:, 3:], at_contact[:, 3:] + np.cross(lever, force),
                                   rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize('name', ['braking_in_turn_state', 'wheel_lift_state',
                                  'bad_data_state'])
def test_state_replay_equals_golden(tmp_path, name):
    replay(DATA / f'{name}.input', tmp_path / 'out', load_params_file(STATE_PARAMS),
           progress=False)
    reports = compare(tmp_path / 'out', DATA / f'{name}.golden', **BASELINE)
    assert reports and all(r.ok for r in reports.values()), name


def test_the_bad_state_scenario_shows_the_rules():
    service = build_service({**load_params_file(STATE_PARAMS), **STEADY})
    result = replay_states(DATA / 'bad_data_state.input', service)
    fl, rr = result.counts['front_left'], result.counts['rear_right']
    assert fl['rejected'] == 6 and fl['wrenches_out'] == fl['states_in'] - 6
    assert rr['rejected'] == 1 and rr['clamped'] >= 5      # inf load; braking past lock
    last = service.channels['rear_right'].last_problem
    assert last == 'state rejected: position[2] = -inf: must be finite'
    assert all(np.isfinite(w).all() for w in result.wrench.values())
    assert result.frame_id['front_left'][0] == 'world'    # wrench_frame: world


def state(height, vx=20.0, vy=0.0, omega=None, vz=0.0):
    """Return (position, q, v, w) of an upright wheel heading along world x at ``height``."""
    re = R0 - (R0 - height) / 3.0
    omega = vx / re if omega is None else omega
    return (0.0, 0.0, height), (0.0, 0.0, 0.0, 1.0), (vx, vy, vz), (0.0, omega, 0.0)


def test_load_from_the_topic_follows_the_node_rules():
    service = build_service({**STEADY, 'input': 'state', 'load_source': 'topic', 'wheels': ['w'],
                             'max_load_age': 0.1, 'wrench_frame': 'world'})
    ch = service.channels['w']
    h = R0 - 0.02
    assert service.on_state(ch, 10, *state(h)) == ('no_load', None)
    service.on_load(ch, 1_000_000_000, 3000.0)
    outcome, w = service.on_state(ch, 1_050_000_000, *state(h))
    assert outcome == 'served' and w[2] == 3000.0            # the topic's load, as given
    assert service.on_state(ch, 1_200_000_000, *state(h))[0] == 'stale'
    assert service.on_state(ch, 800_000_000, *state(h))[0] == 'stale'     # from the future
    # the topic's load is used even where the geometry says airborne: the engine knows
    service.on_load(ch, 2_000_000_000, 2500.0)
    assert service.on_state(ch, 2_000_000_000, *state(R0 + 0.1))[1][2] == 2500.0
    assert ch.totals['states_in'] == 5 and ch.totals['stale'] == 2


def test_deflection_load_spring_damper_and_airborne():
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    dz = TIRE['geometry.vertical_damping']
    _, w = service.on_state(ch, 1, *state(R0 - 0.015))
    assert w[2] == pytest.approx(CZ * 0.015, rel=1e-12)
    _, w = service.on_state(ch, 2, *state(R0 - 0.015, vz=-0.1))     # compressing
    assert w[2] == pytest.approx(CZ * 0.015 + dz * 0.1, rel=1e-12)
    _, w = service.on_state(ch, 3, *state(R0 - 0.001, vz=1.0))      # pulling: no tension
    assert w == (0.0,) * 6
    _, w = service.on_state(ch, 4, *state(R0 + 0.05))
    assert w == (0.0,) * 6 and ch.totals['airborne'] == 2


def test_reverse_travel_keeps_the_physical_signs():
    """Rolling backwards: braking pushes forward, a slide to the left is pushed right."""
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    h = R0 - 0.017
    re = R0 - 0.017 / 3
    _, free = service.on_state(ch, 1, *state(h, vx=-10.0))
    _, braked = service.on_state(ch, 2, *state(h, vx=-10.0, omega=-9.0 / re))
    _, slide = service.on_state(ch, 3, *state(h, vx=-10.0, vy=0.5))
    _, ahead = service.on_state(ch, 4, *state(h, vx=10.0, vy=0.5))
    _, free_ahead = service.on_state(ch, 5, *state(h, vx=10.0))
    assert abs(free[0]) < 1.0                       # free rolling backwards: no Fx
    assert braked[0] > 1000.0                       # against the motion (which is -x)
    assert slide[1] - free[1] < -1000.0 and ahead[1] - free[1] < -1000.0
    # backwards the tire's ply steer turns round (backward_coefficients), all else alike
    back = TIRE.replace({'ply_steer': -TIRE['ply_steer']})
    alpha = math.atan(-0.5 / 10.0)
    assert ahead[1] == pytest.approx(-evaluate(TIRE, 0.0, alpha, 0.0, CZ * 0.017).fy,
                                     rel=1e-9)
    assert slide[1] == pytest.approx(-evaluate(back, 0.0, alpha, 0.0, CZ * 0.017).fy,
                                     rel=1e-9)
    # the trail lies behind the contact in the direction of travel: Mz changes sign
    plain = evaluate(TIRE, 0.0, alpha, 0.0, CZ * 0.017)
    zero = evaluate(TIRE, 0.0, 0.0, 0.0, CZ * 0.017)
    plain_back = evaluate(back, 0.0, alpha, 0.0, CZ * 0.017)
    zero_back = evaluate(back, 0.0, 0.0, 0.0, CZ * 0.017)
    assert ahead[5] - free_ahead[5] == pytest.approx(-(plain.mz - zero.mz), rel=1e-9)
    assert slide[5] - free[5] == pytest.approx(plain_back.mz - zero_back.mz, rel=1e-9)


def test_standstill_fades_the_zero_slip_forces():
    """At rest ply steer pushes nothing; the fade is continuous at the floor."""
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    h = R0 - 0.017
    rolling = evaluate(TIRE, 0.0, 0.0, 0.0, CZ * 0.017)
    assert abs(rolling.fy) > 10.0                   # the default tire's ply steer
    _, rest = service.on_state(ch, 1, *state(h, vx=0.0))
    assert rest[0] == 0.0 and rest[1] == 0.0 and rest[5] == 0.0
    lateral = [service.on_state(ch, 2, *state(h, vx=v))[1][1] for v in (0.999999, 1.0, 2.0)]
    assert lateral[0] == pytest.approx(lateral[1], rel=1e-9)
    assert lateral[1] == pytest.approx(-rolling.fy, rel=1e-9) == lateral[2]
    half = service.on_state(ch, 3, *state(h, vx=0.5))[1][1]
    assert half == pytest.approx(0.5 * lateral[1], rel=1e-9)     # (1 - cos(pi/2)) / 2
    assert standstill_weight(0.0, 1.0) == 0.0 and standstill_weight(3.0, 1.0) == 1.0


def test_a_model_that_handles_low_speed_is_not_faded(monkeypatch):
    tire = load_preset('default')
    monkeypatch.setattr(tire.model, 'handles_low_speed', True)
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    monkeypatch.undo()
    faded = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    h = R0 - 0.017
    kept = service.on_state(service.channels['w'], 1, *state(h, vx=0.0))[1]
    gone = faded.on_state(faded.channels['w'], 1, *state(h, vx=0.0))[1]
    assert abs(kept[1]) > 10.0 and gone[1] == 0.0
    r = evaluate(TIRE, 0.0, 0.1, 0.0, 4000.0)
    z = evaluate(TIRE, 0.0, 0.0, 0.0, 4000.0)
    assert fade_zero_slip(r, z, 0.25).fy == pytest.approx(r.fy - 0.75 * z.fy, rel=1e-15)


def test_state_settings_change_atomically_and_input_is_read_only():
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w']})
    ch = service.channels['w']
    h = R0 - 0.017
    before = service.on_state(ch, 1, *state(h))[1]
    change = prepare_change(service, {'road.height': 0.01, 'wrench_frame': 'world'})
    assert service.on_state(ch, 2, *state(h))[1] == before       # not applied yet
    apply_change(service, change)
    _, after = service.on_state(ch, 3, *state(h))
    assert after[2] == pytest.approx(CZ * (0.017 + 0.01), rel=1e-9)   # the road rose
    with pytest.raises(ParameterError, match='input.*read-only'):
        prepare_change(service, {'input': 'slips'})
    with pytest.raises(ParameterError, match='spin_axis'):
        prepare_change(service, {'spin_axis': 'sideways'})


@pytest.mark.parametrize('change, name', [
    ({'geometry.unloaded_radius': 0.0}, 'tire.geometry.unloaded_radius'),
    ({'geometry.vertical_stiffness': 0.0}, 'tire.geometry.vertical_stiffness')])
def test_a_state_input_needs_the_tire_geometry(tmp_path, change, name):
    path = tmp_path / 'tire.yaml'
    path.write_text(TIRE.replace(change).to_yaml())
    with pytest.raises(ParameterError, match=name.replace('.', r'\.')):
        build_service({'input': 'state', 'tire_file': str(path)})
    build_service({'input': 'slips', 'tire_file': str(path)})   # slips need no geometry
    if 'vertical' in name:                                       # a topic load needs no C_z
        build_service({'input': 'state', 'load_source': 'topic', 'tire_file': str(path)})
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w']})
    with pytest.raises(ParameterError, match=name.replace('.', r'\.')):
        prepare_change(service, {f'tire.{k}': v for k, v in change.items()})


def test_state_frames_follow_the_states():
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w']})
    ch = service.channels['w']
    assert service.state_frame_id(ch, 'odom', 'w_link') == 'w_link'
    assert service.state_frame_id(ch, 'odom', '') == 'w_tire'     # the template's id
    apply_change(service, prepare_change(service, {'wrench_frame': 'world'}))
    assert service.state_frame_id(ch, 'odom', 'w_link') == 'odom'
    raw = next(r for _, _, _, r in read_messages(DATA / 'wheel_lift_state.input',
                                                 ['/front_left/state']))
    assert read_odometry(bytes(raw)).child_frame_id == 'front_left_wheel'


@pytest.mark.parametrize('mode', ['slips', 'state'])
def test_conicity_mirrors_between_the_sides_in_both_inputs(tmp_path, mode):
    """Identical tires with conicity: opposite lateral forces left and right at zero slip."""
    path = tmp_path / 'conical.yaml'
    path.write_text(TIRE.replace({'conicity': 0.02, 'ply_steer': 0.0}).to_yaml())
    service = build_service({'input': mode, 'tire_file': str(path), 'max_load_age': 0.0,
                             'wheels': ['front_left', 'front_right', 'front'],
                             'wrench_frame': 'world', 'axis_convention': 'sae'})
    fy = {}
    for name, ch in service.channels.items():
        if mode == 'slips':
            service.on_load(ch, 0, CZ * 0.017)
            fy[name] = service.on_kinematics(ch, 0, 0.0, 0.0, 0.0)[1][1]
        else:
            fy[name] = service.on_state(ch, 0, *state(R0 - 0.017))[1][1]
    cone = TIRE.replace({'conicity': 0.0, 'ply_steer': 0.0})
    thrust = evaluate(cone, 0.0, 0.0, 0.02, CZ * 0.017).fy     # SAE: the left tire's
    want_left = thrust if mode == 'slips' else -thrust         # state: world axes, y left
    assert abs(thrust) > 20.0
    assert fy['front_left'] == pytest.approx(want_left, rel=1e-9)
    assert fy['front_right'] == pytest.approx(-want_left, rel=1e-9)
    assert abs(fy['front']) < 1e-9                              # a center wheel: none


def test_transient_slip_in_the_service_keeps_its_state_across_a_change():
    """The deflections go on under new parameters: no force jump, no restart."""
    service = build_service({'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    h = R0 - 0.017
    assert ch.transient is not None and ch.transient.active       # the preset's carcass
    service.on_state(ch, 10**9, *state(h))                          # rolling straight
    ys = [service.on_state(ch, 10**9 + k * 10**7, *state(h, vy=-0.3))[1][1]
          for k in range(1, 4)]                                     # a slide builds up
    assert 0 < ys[0] < ys[1] < ys[2]
    v_before = ch.transient.state.v
    apply_change(service, prepare_change(service, {'road_friction_scale': 0.9}))
    assert ch.transient.state.v == v_before                        # kept
    nxt = service.on_state(ch, 10**9 + 4 * 10**7, *state(h, vy=-0.3))[1][1]
    assert ys[2] < nxt < ys[2] + (ys[2] - ys[1]) * 1.5              # goes on, no jump
    # the same stamp again: nothing changes (a re-sent state)
    assert service.on_state(ch, 10**9 + 4 * 10**7, *state(h, vy=-0.3))[1][1] == nxt
    # a tire without a carcass: the wheel starts over at the steady state
    apply_change(service, prepare_change(service, STEADY))
    assert not ch.transient.active
    steady = service.on_state(ch, 10**9 + 5 * 10**7, *state(h, vy=-0.3))[1][1]
    assert steady > nxt


@pytest.mark.parametrize('height', [0.0, -5.0, -1e6, 0.5 * R0 - 1e-3])
@pytest.mark.parametrize('load_source', ['deflection', 'topic'])
def test_a_wheel_centre_at_or_below_the_road_is_refused_with_a_reason(height, load_source):
    """
    A deflection beyond half R0 puts the rim on the road: the state is refused.

    Issue 23, item 6: z = 0 used to give Fz 77.8 kN, z = -5 a negative Re (a free wheel
    braked at -591 kN).
    """
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'],
                             'load_source': load_source, 'wrench_frame': 'world'})
    ch = service.channels['w']
    service.on_load(ch, 1, 4000.0)
    outcome, w = service.on_state(ch, 1, *state(height, omega=20.0 / R0))
    assert (outcome, w) == ('rejected', None)
    level, message, _ = ch.report()
    assert level != 'OK' and 'rim would be on the road' in message
    assert f'{height:.4g} m above the road' in message


def test_the_deflection_limit_keeps_re_above_its_floor():
    """Just inside the limit the state is served, with Re >= (1 - f/2) R0 and finite Fz."""
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    outcome, w = service.on_state(ch, 1, *state(0.5 * R0 + 1e-3))
    assert outcome == 'served'
    f = TIRE['geometry.rolling_radius_factor']
    assert ch.last_inputs.effective_radius >= (1.0 - f / 2.0) * R0
    assert w[2] == pytest.approx(CZ * (0.5 * R0 - 1e-3), rel=1e-9)


def test_refusals_only_keep_their_level_when_traffic_stops():
    """
    The last problem keeps its level once traffic stops, until a wrench is served.

    Issue 23, item 9: after states all refused for no load, the report once traffic
    stopped said "waiting for state" at level OK.
    """
    service = build_service({**STEADY, 'input': 'state', 'load_source': 'topic', 'wheels': ['w']})
    ch = service.channels['w']
    for k in range(200):
        assert service.on_state(ch, k, *state(R0 - 0.02))[0] == 'no_load'
    assert ch.report()[0] == 'WARN'
    level, message, _ = ch.report()          # no traffic since
    assert level == 'WARN' and 'no load received yet' in message, message
    service.on_load(ch, 10, 3000.0)
    assert service.on_state(ch, 10, *state(0.0))[0] == 'rejected'
    ch.report()
    assert ch.report()[0] == 'ERROR'
    assert service.on_state(ch, 10, *state(R0 - 0.02))[0] == 'served'
    ch.report()
    level, message, _ = ch.report()          # served since the problem: idle, OK
    assert level == 'OK' and message.startswith('idle'), message


@pytest.mark.parametrize('wrench_frame', ['wheel', 'world'])
def test_an_over_long_frame_id_refuses_the_state_with_its_length(wrench_frame):
    """
    Frame ids longer than 256 characters refuse the state, with the length.

    Issue 23, item 7: 300 states with distinct 1 MB child_frame_ids grew the node from 70
    to 338 MB (a writer kept per id).
    """
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'],
                             'wrench_frame': wrench_frame})
    ch = service.channels['w']
    huge = 'x' * 1_000_000
    for frame, child in ((huge, 'w_link'), ('odom', huge)):
        assert service.state_frame_id(ch, frame, child, 5) is None
        assert 'more than the 256 a frame id may have' in ch.last_problem
    assert ch.totals['rejected'] == 2 and ch.totals['states_in'] == 2
    assert service.state_frame_id(ch, 'odom', 'y' * 256) is not None


def test_a_world_wrench_of_a_state_without_frame_names_odom():
    """Issue 23, item 9: an empty header.frame_id gave the world wrench an empty frame id."""
    service = build_service({**STEADY, 'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    assert service.state_frame_id(service.channels['w'], '', 'w_link') == 'odom'
