"""
The serving rules as users meet them, free of ROS (issues 13 and 14).

Wheel names as users write them (13/10), frame ids in namespaces (13/9), params files that
misspell or miss the node (13/2, 13/3), values echoed as given (13/17) and the two-sided
staleness of a load (14/5), through the one assembly path the node and the replay share.
"""

import pytest
from tire_model_ros import evaluate, load_preset, ParameterError
from tire_model_ros.serving.assembly import build_service, prepare_change
from tire_model_ros.serving.params_files import load_params_file
from tire_model_ros.serving.wheel_service import SERVED, STALE
import yaml

S = 1_000_000_000


# -- issue 13, item 10 ---------------------------------------------------------------------
@pytest.mark.parametrize('wheels, sides', [
    (['fl', 'fr', 'rl', 'rr'], ['left', 'right', 'left', 'right']),
    (['FL', 'FR', 'RL', 'RR'], ['left', 'right', 'left', 'right']),
    (['lf', 'rf', 'lr', 'rr'], ['left', 'right', 'left', 'right']),
    (['front_l', 'front_r', 'rear_l', 'rear_r'], ['left', 'right', 'left', 'right']),
    (['LeftFront', 'RightFront', 'left_rear', 'RearRight'], ['left', 'right', 'left', 'right']),
    (['front_left', 'front_right', 'rear_left', 'rear_right'],
     ['left', 'right', 'left', 'right']),
    (['front', 'rear'], ['center', 'center']),                # a single-track model
    (['center'], ['center']),
    (['wheel0', 'middle_l', 'middle_r'], ['center', 'left', 'right']),
])
def test_usual_wheel_names_are_served_with_the_side_they_tell(wheels, sides):
    service = build_service({'wheels': wheels})
    assert [ch.side for ch in service.channels.values()] == sides
    tire = load_preset('default')
    for ch in service.channels.values():   # every one of them is served
        service.on_load(ch, S, 4000.0)
        outcome, wrench = service.on_kinematics(ch, S, 0.0, 0.05, 0.0)
        assert outcome == SERVED
        assert wrench[1] == pytest.approx(-evaluate(tire, 0.0, -0.05, 0.0, 4000.0).fy,
                                          rel=1e-13)


def test_sides_can_be_given_center_included():
    service = build_service({'wheels': ['a', 'b', 'c'],
                             'wheel_sides': ['left', 'center', 'right']})
    assert [ch.side for ch in service.channels.values()] == ['left', 'center', 'right']
    with pytest.raises(ParameterError, match='wheel_sides'):
        build_service({'wheels': ['a', 'b'], 'wheel_sides': ['left', 'middle']})


# -- issue 13, item 9 ----------------------------------------------------------------------
@pytest.mark.parametrize('namespace, node, template, frame', [
    ('', 'tire_force_node', None, 'front_left_tire'),
    ('/car1', 'tire_force_node', None, 'car1/front_left_tire'),
    ('car2', 'tires', None, 'car2/front_left_tire'),
    ('/fleet/car3', 'tires', None, 'fleet/car3/front_left_tire'),
    ('/car1', 'tires', '{namespace}{node}/{wheel}', 'car1/tires/front_left'),
    ('', 'tires', '{namespace}{node}/{wheel}', 'tires/front_left'),
    ('/car1', 'tires', '{wheel}', 'front_left'),
])
def test_frame_ids_tell_namespaced_nodes_apart(namespace, node, template, frame):
    values = {'wheels': ['front_left']}
    if template is not None:
        values['frame_id_template'] = template
    service = build_service(values, node, namespace)
    assert service.channels['front_left'].frame_id == frame


# -- issue 13, items 2, 3 and 17 -----------------------------------------------------------
def _params_file(tmp_path, data):
    path = tmp_path / 'params.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize('key, meant', [('axis_conventon', 'axis_convention'),
                                        ('max_load_agee', 'max_load_age'),
                                        ('tire_presets', 'tire_preset')])
def test_a_misspelt_node_parameter_in_a_params_file_is_an_error(tmp_path, key, meant):
    path = _params_file(tmp_path, {'tire_force_node': {'ros__parameters': {key: 'sae'}}})
    with pytest.raises(ParameterError) as err:
        build_service(load_params_file(path))
    assert err.value.name == key and f'did you mean {meant}?' in str(err.value)


def test_a_params_file_for_other_nodes_names_its_sections_and_the_node(tmp_path):
    path = _params_file(tmp_path, {'tire_force_node': {'ros__parameters': {}},
                                   '/car/rear_tires': {'ros__parameters': {}}})
    with pytest.raises(ParameterError) as err:
        load_params_file(path, 'front_tires', '/car')
    text = str(err.value)
    assert '/car/front_tires' in text and 'tire_force_node' in text
    assert '/car/rear_tires' in text and '/**' in text


@pytest.mark.parametrize('values, shown', [
    ({'wheels': []}, 'wheels = []'),
    ({'wheels': ['a', 'a']}, "wheels = ['a', 'a']"),
    ({'max_load_age': 2049.83}, None),   # accepted: within an hour
    ({'max_load_age': 1e300}, 'max_load_age = 1e+300'),
    ({'diagnostics_period': 0}, 'diagnostics_period = 0'),
])
def test_rejections_echo_the_value_as_given(values, shown):
    if shown is None:
        build_service(values)
        return
    with pytest.raises(ParameterError) as err:
        build_service(values)
    assert str(err.value).startswith(shown + ':'), str(err.value)
    assert 'np.float64' not in str(err.value) and 'None' not in str(err.value)


def test_numbers_in_messages_are_numbers():
    """Issue 13, item 17: numpy numbers print as the numbers they are."""
    import numpy as np
    with pytest.raises(ParameterError) as err:
        load_preset('default').replace({'friction.y.peak': np.float64(2049.83)})
    assert str(err.value).startswith('tire.friction.y.peak = 2049.83:'), str(err.value)


# -- issue 14, item 5 ----------------------------------------------------------------------
@pytest.mark.parametrize('load_at, kinematics_at, outcome', [
    (100 * S, 100 * S + S // 20, SERVED),        # 0.05 s old
    (100 * S, 100 * S - S // 20, SERVED),        # 0.05 s ahead
    (100 * S, 100 * S + S // 5, STALE),          # 0.2 s old
    (100 * S, 100 * S - S // 5, STALE),          # 0.2 s ahead
    ((2 ** 31 - 1) * S, 100 * S, STALE),         # the load from 2038
])
def test_a_load_is_stale_before_and_after_the_kinematics(load_at, kinematics_at, outcome):
    service = build_service({'wheels': ['w'], 'max_load_age': 0.1})
    ch = service.channels['w']
    service.on_load(ch, load_at, 4000.0)
    assert service.on_kinematics(ch, kinematics_at, 0.0, 0.02, 0.0)[0] == outcome
    if outcome == STALE:
        assert ch.totals['stale'] == 1
        if load_at > kinematics_at:
            assert 'future' in ch.last_problem


def test_no_limit_serves_any_load():
    service = build_service({'wheels': ['w'], 'max_load_age': 0.0})
    ch = service.channels['w']
    service.on_load(ch, (2 ** 31 - 1) * S, 4000.0)
    assert service.on_kinematics(ch, 0, 0.0, 0.02, 0.0)[0] == SERVED


# -- issue 13, item 11: a re-base, validated as a whole ---------------------------------------
def test_a_new_base_tire_is_checked_as_a_whole_before_anything_changes():
    service = build_service({'tire.friction.y.peak': 1.0})
    before = service.config
    with pytest.raises(ParameterError, match='tire_preset'):
        prepare_change(service, {'tire_preset': 'michelin'})
    # the default tire with the log law: eq 63 is 0 over its whole range
    with pytest.raises(ParameterError, match='cornering_stiffness'):
        prepare_change(service, {'tire_preset': 'continental_p265_70r17',
                                 'tire.cornering_stiffness.form': 'log',
                                 'tire.cornering_stiffness.reference_load': 2e4})
    assert service.config is before
    change = prepare_change(service, {'tire_preset': 'continental_p265_70r17'})
    assert change.rebased and change.config.params == load_preset('continental_p265_70r17')
