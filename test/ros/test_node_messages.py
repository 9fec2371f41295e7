"""
What the node's log and its parameter replies tell a new user (issue 22, 2.11 and 2.12).

A value YAML 1.1 reads otherwise than the user meant (``1.6e5`` a string, ``y`` true) is
refused with the reason and what to type; a pressure in bar is accepted with a warning
naming the unit it looks like. The log says at start-up which topics the node listens on,
logs each new kind of input problem once per wheel (not once per message), and names a
wheel whose input is silent while the graph carries a topic of another name
(``/fl/kinematics`` for ``front_left``). A params file with two typos names both.
Real node processes over DDS, this test run's own domain.
"""

import math

from fixtures.param_client import set_params
from fixtures.ros_harness import Driver, NodeProcess, write_params
import pytest
from tire_model_ros.core.errors import ParameterError
from tire_model_ros.serving.node_parameters import node_settings
from tire_model_ros.serving.value_hints import explained, setting_warnings, yaml_number
import yaml

pytestmark = pytest.mark.ros

NAME = 'messages_node'
S = 1_000_000_000


@pytest.fixture(scope='module')
def served(ros, tmp_path_factory):
    path = write_params(tmp_path_factory.mktemp('messages') / 'p.yaml', NAME,
                        wheels=['front_left', 'front_right'], diagnostics_period=0.2,
                        qos={'input': {'reliability': 'reliable'}})
    proc = NodeProcess(path, NAME)
    # 'fl': what a user's simulator publishes for the wheel the node calls front_left
    drv = Driver(*ros, ['front_left', 'fl'])
    assert drv.spin_until(lambda: drv.kin['front_left'].get_subscription_count() > 0, 30.0)
    yield proc, drv
    assert proc.proc.poll() is None, proc.output()
    assert proc.stop() == 0


def wait_for_log(proc, drv, text, timeout=20.0):
    """Spin until the node's log shows ``text``; return the log."""
    drv.spin_until(lambda: text in proc.output(), timeout)
    return proc.output()


def test_the_start_up_log_names_the_topics_the_node_listens_on(served):
    proc, drv = served
    out = wait_for_log(proc, drv, 'listening on')
    line = next(x for x in out.splitlines() if 'listening on' in x)
    for topic in ('/front_left/kinematics', '/front_left/load', '/front_right/kinematics',
                  '/front_right/load', '/front_left/wrench'):
        assert topic in line, line


def test_a_rejected_input_is_logged_once_per_kind_not_per_message(served):
    proc, drv = served
    for k in range(20):
        drv.send_kinematics('front_left', (100 + k) * S, math.nan, 0.0)
    out = wait_for_log(proc, drv, 'first inputs rejected')
    drv.spin_until(lambda: False, 1.0)   # a few diagnostics periods: nothing more to say
    out = proc.output()
    lines = [x for x in out.splitlines() if 'front_left:' in x and 'rejected' in x]
    assert len(lines) == 1, lines
    assert 'kinematics rejected' in lines[0] and 'nan' in lines[0], lines[0]


def test_a_silent_wheel_is_named_with_the_topic_the_graph_has_instead(served):
    proc, drv = served
    for k in range(3):
        drv.send_kinematics('fl', (200 + k) * S, 0.0, 0.01)
    out = wait_for_log(proc, drv, 'no message on /front_right/kinematics', 30.0)
    line = next(x for x in out.splitlines() if 'no message on /front_right/kinematics' in x)
    assert '/fl/kinematics' in line and 'named otherwise' in line, line


def test_a_number_yaml_reads_as_a_string_is_refused_with_what_to_type(served, ros):
    proc, drv = served
    (res,) = set_params(ros, f'/{NAME}', [('tire.transient.lateral_stiffness', '1.6e5')])
    assert not res.successful
    assert "'1.6e5': must be a number" in res.reason and 'YAML 1.1' in res.reason
    assert 'type 1.6e+5' in res.reason, res.reason
    assert yaml.safe_load(yaml_number('1.6e5')) == 1.6e5   # what it says to type is a float


def test_a_pressure_in_bar_is_served_with_a_warning_naming_the_unit(served, ros):
    proc, drv = served
    (res,) = set_params(ros, f'/{NAME}', [('pressure', 2.2)])
    assert res.successful, res.reason
    try:
        out = wait_for_log(proc, drv, 'looks like bar')
        assert '2.2 bar = 220000 Pa' in out, out
    finally:
        (res,) = set_params(ros, f'/{NAME}', [('pressure', 0.0)])
        assert res.successful, res.reason


@pytest.mark.parametrize('given, meant', [(True, '+y'), (False, None)])
def test_a_yaml_boolean_for_a_choice_names_the_quirk(given, meant):
    with pytest.raises(ParameterError) as exc:
        node_settings({'spin_axis': given})
    text = explained(exc.value)
    assert 'YAML 1.1' in text and ('y, yes, on' if given else 'n, no, off') in text, text
    if meant:
        assert f'-p spin_axis:={meant}' in text, text


def test_setting_warnings_name_the_pressure_units():
    assert 'looks like psi' in setting_warnings({'pressure': 32.0})[0]
    assert 'looks like kPa' in setting_warnings({'pressure': 220.0})[0]
    assert setting_warnings({'pressure': 2.2e5}) == setting_warnings({'pressure': 0.0}) == []


def _refusal(tmp_path, text=None, extra=()):
    path = None
    if text is not None:
        path = tmp_path / 'p.yaml'
        path.write_text(text)
    proc = NodeProcess(path, 'typo_node', extra=extra)
    try:
        rc = proc.proc.wait(60)
    finally:
        proc.stop()
    return rc, proc.output()


def test_a_params_file_with_two_typos_names_both_at_once(tmp_path):
    rc, out = _refusal(tmp_path, 'typo_node:\n  ros__parameters:\n'
                                 '    axis_conventoin: sae\n'
                                 '    tire:\n      friction:\n        y:\n          peek: 1.0\n')
    assert rc == 2, out
    assert 'axis_conventoin' in out and 'did you mean axis_convention' in out, out
    assert 'tire.friction.y.peek' in out and 'did you mean tire.friction.y.peak' in out, out
    assert 'Traceback' not in out


def test_spin_axis_y_on_the_command_line_names_the_fix(tmp_path):
    rc, out = _refusal(tmp_path, extra=['-p', 'input:=state', '-p', 'spin_axis:=y'])
    assert rc == 2, out
    assert 'spin_axis = True' in out and '-p spin_axis:=+y' in out, out
