"""
The wheel-state path at the edges a simulation meets first (issue 21), through the service.

The same :class:`~tire_model_ros.serving.wheel_service.WheelService` the node and the
replay run, fed one wheel's states: a fresh service's first message at a speed of rounding
size, a pause in the stamps under a car parked on a grade, a wheel yawed 90 degrees
sliding sideways. Expected values are physical: no force from a slip velocity of 1e-9 m/s,
no motion from a pause, the steady-state model's force at the slip angle of the slide.
"""

import math
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset, load_tire
from tire_model_ros.serving.assembly import build_service

PRESET = 'goodyear_p225_60r16'
R0 = load_preset(PRESET)['geometry.unloaded_radius']
R0_DEFAULT = load_preset('default')['geometry.unloaded_radius']
G = 9.80665
POSITION = (0.0, 0.0, 0.3208)
UPRIGHT = (0.0, 0.0, 0.0, 1.0)


def fresh(**settings):
    service = build_service({'input': 'state', 'tire_preset': PRESET, **settings})
    return service, service.channels['front_left']


@pytest.mark.parametrize('linear, angular', [((1e-9, 0.0, 0.0), (0.0, 0.0, 0.0)),
                                             ((-1e-9, 0.0, 0.0), (0.0, 0.0, 0.0)),
                                             ((0.0, 1e-9, 0.0), (0.0, 0.0, 0.0)),
                                             ((0.0, 0.0, 0.0), (0.0, 1e-9, 0.0))])
def test_the_first_state_at_a_rounding_speed_gives_no_force(linear, angular):
    """Was Fx = -4274 N, +4204 N, Fy = -4179 N, Fx = +4204 N: the carcass starts relaxed."""
    service, ch = fresh()
    outcome, wrench = service.on_state(ch, 10**9, POSITION, UPRIGHT, linear, angular)
    assert outcome == 'served' and wrench[2] > 3000.0
    assert abs(wrench[0]) < 0.01 and abs(wrench[1]) < 0.01


def _parked_on_grade(service, ch, mass, grade, seconds, t0_ns=10**9, x=0.0, v=0.0,
                     dt=1e-3):
    """Run a locked corner of ``mass`` on a grade, world x downhill: (x, v, Fx) per step."""
    pull = mass * G * math.sin(math.atan(grade))
    out = []
    for k in range(int(round(seconds / dt))):
        stamp = t0_ns + int(round(k * dt * 1e9))
        _, wrench = service.on_state(ch, stamp, (x, 0.0, POSITION[2]), UPRIGHT, (v, 0.0, 0.0),
                                     (0.0, 0.0, 0.0))
        v += (pull + wrench[0]) / mass * dt
        x += v * dt
        out.append((x, v, wrench[0]))
    return np.array(out)


def test_a_pause_in_the_stamps_does_not_move_a_parked_car():
    """400 kg on 10 %, 1 ms states, then 10 s without a state: was Fx = -4170 N, 31.4 mm."""
    service, ch = fresh(wrench_frame='world')
    before = _parked_on_grade(service, ch, 400.0, 0.1, 3.0)
    x, v, fx = before[-1]
    assert fx == pytest.approx(-400.0 * G * math.sin(math.atan(0.1)), rel=1e-3)
    after = _parked_on_grade(service, ch, 400.0, 0.1, 2.0, t0_ns=13 * 10**9 + 10**7, x=x,
                             v=v)
    assert np.abs(after[:, 0] - x).max() < 1e-5          # m: no creep
    assert np.abs(after[:, 1]).max() < 1e-3              # m/s
    assert np.abs(after[:, 2] - fx).max() < 5.0          # N


def _yawed_slide(forward, seconds=2.0, **settings):
    """Yaw 90 deg, world velocity (20, forward, 0), free rolling: the last world wrench."""
    service, ch = fresh(wrench_frame='world', **settings)
    s = math.sin(math.pi / 4)
    q = (0.0, 0.0, s, math.cos(math.pi / 4))
    x, y, z, w = q
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    linear = tuple((rot.T @ np.array([20.0, forward, 0.0])).tolist())
    spin = (0.0, forward / R0, 0.0)               # about free rolling (Re ~ R0)
    wrench = None
    for k in range(int(round(seconds / 1e-3))):
        wrench = service.on_state(ch, 10**9 + k * 10**6, POSITION, q, linear, spin)[1]
    return wrench


def test_a_wheel_sliding_sideways_gets_no_longitudinal_force():
    """Forward speed 4.4e-15 m/s of rounding: Fx along the heading (world y) was -2876 N."""
    wrench = _yawed_slide(0.0)
    assert abs(wrench[1]) < 1.0
    assert 2000.0 < -wrench[0] < 4500.0          # the sliding lateral force, world -x


@pytest.mark.parametrize('forward', [0.25, 0.5, 0.75])
def test_a_sideways_slide_below_the_low_speed_gives_the_sliding_force(forward):
    """Was 4215, 4010, 3164 N (slip angle capped at 12-20 deg); the steady model's ~2750 N."""
    transient = _yawed_slide(forward)
    steady = _yawed_slide(forward, seconds=0.002,
                          **{'tire.transient.longitudinal_stiffness': 0.0,
                             'tire.transient.lateral_stiffness': 0.0})
    assert transient[0] == pytest.approx(steady[0], rel=0.02)


@pytest.mark.parametrize('transient', [False, True])
def test_the_low_speed_fade_stays_within_friction_at_any_camber(transient):
    """
    Sliding sideways at 0.6 m/s, 0-0.35 m/s forward: |F_h| within the friction ellipse.

    Was 1.12, 1.37, 1.61 times the limit at 34, 57, 80 deg (the camber thrust taken
    linearly out of a saturated force). The limits are the steady model's peak
    frictions mu_peak Fz at the load served (``evaluate``).
    """
    tire = load_preset('default')
    steady = {} if transient else {'tire.transient.longitudinal_stiffness': 0.0,
                                   'tire.transient.lateral_stiffness': 0.0}
    r0 = tire['geometry.unloaded_radius']
    worst = 0.0
    for degrees in (-80.0, -57.0, -34.0, 0.0, 34.0, 57.0, 80.0):
        g = math.radians(degrees)
        q = (math.sin(g / 2), 0.0, 0.0, math.cos(g / 2))     # rolled about the heading
        for forward in np.linspace(0.0, 0.35, 8):
            service = build_service({'input': 'state', 'wheels': ['w'],
                                     'wrench_frame': 'world', **steady})
            ch = service.channels['w']
            linear = (forward, math.cos(g) * 0.6, -math.sin(g) * 0.6)   # world (v, 0.6, 0)
            for k in range(50 if transient else 1):
                _, w = service.on_state(ch, 10**9 + k * 10**6,
                                        (0.0, 0.0, (r0 - 0.015) * math.cos(g)), q, linear,
                                        (0.0, forward / r0, 0.0))
            o = evaluate(tire, 0.0, 0.0, 0.0, w[2])
            worst = max(worst, math.hypot(w[0] / (o.mu_peak_x * w[2]),
                                          w[1] / (o.mu_peak_y * w[2])))
    assert worst <= 1.0 + 1e-9


MF61 = str(Path(__file__).resolve().parents[1] / 'data' / 'magic_formula' / 'tir'
           / 'MagicFormula61_Parameters.tir')


@pytest.mark.parametrize('spec', [{'tire_preset': 'default'}, {'tire_file': MF61}],
                         ids=['salaani', 'magic_formula'])
def test_ply_steer_turns_round_in_reverse(spec):
    """
    Free rolling at -10 m/s: ply steer's Fy turns round, Mz does not (was the reverse).

    Ply steer is the part of a tire's pull that reverses with the direction of rolling
    (conicity is the part that does not): rolling backwards, the lateral force at zero
    slip is the forward one with its sign turned, and its aligning torque, the same
    pseudo slip angle's, keeps its sign (the trail turns round with it). World frame,
    heading +x: Fy is force.y, Mz torque.z, Mx torque.x.
    """
    tire = load_tire(spec['tire_file']) if 'tire_file' in spec else load_preset('default')
    r0 = tire['geometry.unloaded_radius']
    height, re = r0 - 0.017, r0 - 0.017 / 3
    wrench = {}
    for vx in (10.0, -10.0):
        service = build_service({'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world',
                                 'tire.transient.longitudinal_stiffness': 0.0,
                                 'tire.transient.lateral_stiffness': 0.0, **spec})
        ch = service.channels['w']
        wrench[vx] = service.on_state(ch, 10**9, (0.0, 0.0, height), UPRIGHT, (vx, 0.0, 0.0),
                                      (0.0, vx / re, 0.0))[1]
    ahead, back = wrench[10.0], wrench[-10.0]
    assert abs(ahead[1]) > 20.0
    assert back[1] == pytest.approx(-ahead[1], rel=1e-9)
    assert back[5] == pytest.approx(ahead[5], rel=1e-9)
    assert back[3] == pytest.approx(-ahead[3], rel=1e-9)


# -- the property of issue 21's "Done when": start, pause, reverse, slide at any heading ---

def _yawed_state(yaw, speed, course, spin, roll=0.0):
    """
    Return (q, v_link, w_link) of a wheel at ``yaw``, rolled by ``roll``, moving.

    The heading is yawed by ``yaw``, the wheel rolled by ``roll`` about it, and the
    centre moves at ``speed`` along world ``course`` (horizontal).
    """
    cz, sz = math.cos(yaw / 2), math.sin(yaw / 2)
    cx, sx = math.cos(roll / 2), math.sin(roll / 2)
    q = (cz * sx, sz * sx, sz * cx, cz * cx)              # q_z(yaw) * q_x(roll)
    x, y, z, w = q
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    v = rot.T @ np.array([speed * math.cos(course), speed * math.sin(course), 0.0])
    return q, tuple(v.tolist()), (0.0, spin, 0.0)


def _limit_ratio(wrench):
    """|F_h| over the friction ellipse of the steady model's peak frictions at the load."""
    tire = load_preset('default')
    fz = wrench[2]
    if not fz > 0.0:
        return 0.0
    o = evaluate(tire, 0.0, 0.0, 0.0, fz)
    return math.hypot(wrench[0] / (o.mu_peak_x * fz), wrench[1] / (o.mu_peak_y * fz))


@settings(max_examples=60, deadline=None)
@given(yaw=st.floats(-math.pi, math.pi), speed=st.sampled_from([0.0, 1e-12, 1e-9, 0.01])
       | st.floats(0.0, 30.0), course=st.floats(-math.pi, math.pi),
       spin=st.sampled_from([0.0, 1e-9]) | st.floats(-120.0, 120.0),
       gap=st.floats(1.5, 100.0), yaw2=st.floats(-math.pi, math.pi),
       speed2=st.floats(0.0, 30.0), spin2=st.floats(-120.0, 120.0),
       roll=st.floats(-1.4, 1.4))
def test_no_force_beyond_friction_at_a_first_message_or_after_a_gap(
        yaw, speed, course, spin, gap, yaw2, speed2, spin2, roll):
    """Any heading and inclination, sliding, forwards or backwards: |F_h| <= 1.2 limit."""
    service = build_service({'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    position = (0.0, 0.0, (R0_DEFAULT - 0.015) * math.cos(roll))
    first = service.on_state(ch, 10**9, position,
                             *_yawed_state(yaw, speed, course, spin, roll))[1]
    assert _limit_ratio(first) <= 1.2
    for k in range(1, 20):
        service.on_state(ch, 10**9 + k * 10**6, position,
                         *_yawed_state(yaw, speed, course, spin, roll))
    stamp = 10**9 + 19 * 10**6 + int(gap * 1e9)
    after = service.on_state(ch, stamp, position,
                             *_yawed_state(yaw2, speed2, course, spin2, roll))[1]
    assert _limit_ratio(after) <= 1.2


@settings(max_examples=40, deadline=None)
@given(push=st.floats(-0.05, 0.05), side=st.floats(-0.05, 0.05), gap=st.floats(1.5, 1e4),
       yaw=st.floats(-math.pi, math.pi))
def test_a_pause_does_no_work_on_a_standing_wheel(push, side, gap, yaw):
    """A wheel pushed 0.1 s, then standing: a pause keeps its force (no contact motion)."""
    service = build_service({'input': 'state', 'wheels': ['w'], 'wrench_frame': 'world'})
    ch = service.channels['w']
    position = (0.0, 0.0, R0_DEFAULT - 0.015)
    q, _, _ = _yawed_state(yaw, 0.0, 0.0, 0.0)
    for k in range(100):                                   # pushed at a few cm/s, locked
        service.on_state(ch, 10**9 + k * 10**6, position, q, (push, side, 0.0),
                         (0.0, 0.0, 0.0))
    t = 10**9 + 100 * 10**6
    for k in range(200):                                   # standing: the damping settles
        held = service.on_state(ch, t + k * 10**6, position, q, (0.0, 0.0, 0.0),
                                (0.0, 0.0, 0.0))[1]
    before = ch.transient.state
    after = service.on_state(ch, t + 199 * 10**6 + int(gap * 1e9), position, q,
                             (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))[1]
    assert ch.transient.state.u == before.u and ch.transient.state.v == before.v
    assert after[0] == pytest.approx(held[0], rel=1e-9, abs=1e-9)
    assert after[1] == pytest.approx(held[1], rel=1e-9, abs=1e-9)
