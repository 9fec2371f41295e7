"""The road parameters and W/road of the serving layer (``input: state``), without ROS."""

import os

import numpy as np
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.errors import ParameterError
from tire_model_ros.serving.assembly import apply_change, build_service, prepare_change
from tire_model_ros.serving.road_channel import on_road
from tire_model_ros.serving.wheel_service import NO_LOAD, SERVED, STALE

TIRE = load_preset('default')
R0 = TIRE['geometry.unloaded_radius']
CZ = TIRE['geometry.vertical_stiffness']
STATE = {'input': 'state', 'wrench_frame': 'world', 'wheels': ['front_left', 'front_right'],
         'tire.transient.longitudinal_stiffness': 0.0,
         'tire.transient.lateral_stiffness': 0.0}
LEVEL = (0.0, 0.0, 0.0, 1.0)


def plateau(tmp_path, height=0.2, name='plateau.npy'):
    h = np.zeros((11, 11))
    h[3:8, 3:8] = height
    path = tmp_path / name
    np.save(path, h)
    return str(path)


def serve(service, wheel='front_left', stamp=10**9, z=R0 - 0.01, x=0.0, y=0.0):
    ch = service.channels[wheel]
    return service.on_state(ch, stamp, (x, y, z), LEVEL, (5.0, 0.0, 0.0),
                            (0.0, 5.0 / R0, 0.0))


def test_the_node_serves_the_map_and_refuses_a_bad_file_as_a_whole(tmp_path):
    service = build_service({**STATE, 'road.heightfield': plateau(tmp_path),
                             'road.heightfield_origin': [-5.0, -5.0],
                             'road.heightfield_resolution': 1.0})
    outcome, w = serve(service, z=0.2 + R0 - 0.01)
    assert outcome == SERVED and w[2] == pytest.approx(CZ * 0.01, rel=1e-9)
    bad = tmp_path / 'bad.npy'
    np.save(bad, np.array([[0.0, np.inf], [0.0, 0.0]]))
    for change, reason in (({'road.heightfield': str(bad)}, 'must be finite'),
                           ({'road.heightfield': str(tmp_path / 'none.npy')}, 'readable'),
                           ({'road.friction_map': plateau(tmp_path, 1.0, 'f.npy')}, '> 0'),
                           ({'road.heightfield_resolution': -1.0}, 'road.heightfield_resol'),
                           ({'road.heightfield_origin': [0.0]}, 'exactly 2 numbers'),
                           ({'road.heightfield': 'a\x00b.npy'}, 'readable .npy')):
        with pytest.raises(ParameterError, match=reason):
            prepare_change(service, change)
    assert serve(service, z=0.2 + R0 - 0.01)[1][2] == pytest.approx(CZ * 0.01, rel=1e-9)
    # a valid new map takes over whole; an unrelated change keeps the loaded road
    apply_change(service, prepare_change(service, {'road.heightfield':
                                                   plateau(tmp_path, 0.1, 'p2.npy')}))
    road = service.config.road
    assert serve(service, z=0.1 + R0 - 0.01)[1][2] == pytest.approx(CZ * 0.01, rel=1e-9)
    apply_change(service, prepare_change(service, {'road_friction_scale': 0.9}))
    assert service.config.road is road


def test_wheel_friction_scales_multiply_the_road_friction_per_wheel(tmp_path):
    base = build_service(STATE)
    scaled = build_service({**STATE, 'road.wheel_friction_scales': [0.3, 1.0]})
    low = build_service({**STATE, 'road_friction_scale': 0.3})
    assert serve(scaled)[1] == pytest.approx(serve(low)[1], rel=1e-12)
    assert serve(scaled, 'front_right')[1] == pytest.approx(serve(base, 'front_right')[1],
                                                            rel=1e-12)
    with pytest.raises(ParameterError, match='one entry per wheel'):
        build_service({**STATE, 'road.wheel_friction_scales': [0.3]})
    with pytest.raises(ParameterError, match='road.wheel_friction_scales'):
        build_service({**STATE, 'road.wheel_friction_scales': [0.0, 1.0]})


def test_the_road_topic_overrides_the_map_under_the_load_rules():
    service = build_service({**STATE, 'road.source': 'topic', 'max_load_age': 0.1})
    ch = service.channels['front_left']
    assert serve(service)[0] == NO_LOAD and 'no road' in ch.last_problem
    # a road 0.2 m up, tilted 10 % about y (normal -0.1, 0, 1): the load is along it
    t = np.arctan(0.1)
    q = (0.0, -np.sin(t / 2), 0.0, np.cos(t / 2))
    assert on_road(ch, 10**9, (0.0, 0.0, 0.2), q)
    n = np.array([-0.1, 0.0, 1.0]) / np.sqrt(1.01)
    centre = np.array([0.0, 0.0, 0.2]) + n * (R0 - 0.01)
    outcome, w = service.on_state(ch, 10**9, tuple(centre), LEVEL, (0, 0, 0), (0, 0, 0))
    assert outcome == SERVED
    assert np.array(w[:3]) @ n == pytest.approx(CZ * 0.01, rel=1e-9)
    assert np.linalg.norm(np.cross(w[:3], n)) < 1e-9 * CZ * 0.01
    assert serve(service, stamp=10**9 + 2 * 10**8)[0] == STALE
    assert 'road stale' in ch.last_problem
    assert not on_road(ch, 10**9, (0.0, 0.0, np.nan), q)
    assert not on_road(ch, 10**9, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))   # upside down
    assert 'a road, not a wall' in ch.last_problem


def test_a_map_file_rewritten_in_place_is_read_again_when_set(tmp_path):
    path = plateau(tmp_path, 0.2)
    service = build_service({**STATE, 'road.heightfield': path,
                             'road.heightfield_origin': [-5.0, -5.0]})
    old = service.config.road
    h = np.zeros((11, 11))
    h[3:8, 3:8] = 0.05
    np.save(path, h)                     # the same path, new heights
    os.utime(path, ns=(1, 10**18))       # a clock that did not tick cannot hide it
    apply_change(service, prepare_change(service, {'road.heightfield': path}))
    assert service.config.road is not old
    assert serve(service, z=0.05 + R0 - 0.01)[1][2] == pytest.approx(CZ * 0.01, rel=1e-9)
    np.save(path, np.full((3, 3), np.nan))
    os.utime(path, ns=(1, 2 * 10**18))
    with pytest.raises(ParameterError, match='must be finite'):
        prepare_change(service, {'road.heightfield': path})
    assert serve(service, z=0.05 + R0 - 0.01)[1][2] == pytest.approx(CZ * 0.01, rel=1e-9)
