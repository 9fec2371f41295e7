"""
The MuJoCo car on a road of its own: speed bump, ramp and split-mu (demo.roads).

The car and its in-process tires read one road, the files a tire node reads
(``demo.roads.maneuver_road``); the world holds the same heights as an ``hfield`` geom.
The tire is the Goodyear preset with the demo's geometry estimates, steady-state slip.
"""

import dataclasses
import math

import numpy as np
import pytest
from tire_model_ros import load_preset
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.mujoco_car import CarParameters, MujocoCar
from tire_model_ros.demo.mujoco_run import rest_time, simulate, summary
from tire_model_ros.demo.roads import maneuver_road, read_road, road_summary, write_road
from tire_model_ros.demo.tire_estimates import with_geometry
from tire_model_ros.demo.wrench_sources import InProcessWrenchSource

mujoco = pytest.importorskip('mujoco')
G = 9.81
TIRE = with_geometry(load_preset('goodyear_p225_60r16')).replace({
    'transient.longitudinal_stiffness': 0.0, 'transient.lateral_stiffness': 0.0})
P = CarParameters.for_tire(TIRE)


def run(maneuver, **changes):
    maneuver = dataclasses.replace(maneuver, **changes)
    road = maneuver_road(maneuver)
    car = MujocoCar(P, 1e-3, maneuver.gravity, road)
    return simulate(maneuver, InProcessWrenchSource(TIRE, road=road), params=P, car=car)


def test_the_world_holds_the_tire_nodes_height_field(tmp_path):
    maneuver = md.speed_bump()
    road = read_road(write_road(maneuver.road, str(tmp_path)))     # as a tire node reads it
    car = MujocoCar(P, 1e-3, maneuver.gravity, road)
    mujoco.mj_forward(car.model, car.data)
    field = mujoco.mj_name2id(car.model, mujoco.mjtObj.mjOBJ_GEOM, 'road_field')
    assert field >= 0
    geom = np.zeros(1, dtype=np.int32)
    for x, y in ((7.9, 0.3), (8.0, -0.77), (8.13, 1.0), (8.21, -1.5)):   # on the bump
        down = mujoco.mj_ray(car.model, car.data, np.array([x, y, 5.0]),
                             np.array([0.0, 0.0, -1.0]), None, 1, -1, geom)
        assert geom[0] == field
        # MuJoCo draws the grid in triangles, the tires read it bilinearly: within a
        # cell's curvature
        assert 5.0 - down == pytest.approx(road.height(x, y)[0], abs=2e-4)
    assert road.height(8.0, 0.0)[0] == pytest.approx(0.1, abs=1e-9)   # the bump's top


def test_over_the_speed_bump_the_load_peaks_above_the_static_load():
    h = run(md.speed_bump(), duration=2.0)
    s = road_summary(h, md.speed_bump(), rest_time(h))
    static = P.static_loads(G).max()
    assert s['static_fz_n'] == pytest.approx(static, rel=0.05)
    assert s['peak_fz_n'] > 1.5 * static
    # the front axle meets the bump first (front wheel centre at 8 m: t = 6.8 m / 8 m/s)
    t_peak_front = h['t'][np.argmax(h['fz'][:, 0])]
    t_peak_rear = h['t'][np.argmax(h['fz'][:, 2])]
    assert 0.7 < t_peak_front < t_peak_rear < 1.4
    assert np.all(np.isfinite(h['fz']))


def test_the_brakes_hold_the_car_on_the_fifteen_percent_ramp():
    h = run(md.ramp(), duration=6.0)
    rest = rest_time(h)
    assert rest is not None and rest < 4.5
    late = h['t'] >= rest + 1.0
    assert np.abs(h['u'][late]).max() < 0.01
    assert summary(h)['creep_settled_m'] < 0.01
    # on the ramp (not tilted gravity): the chassis is pitched nose-up by the grade
    assert -h['pitch'][-1] == pytest.approx(math.atan(0.15), abs=0.01)
    assert h['z'][-1] > 1.5
    # held: the tires carry the weight's share along the road and across it (contact axes)
    theta = math.atan(0.15)
    assert h['fx'][-1].sum() == pytest.approx(P.mass * G * math.sin(theta), rel=2e-3)
    assert h['fz'][-1].sum() == pytest.approx(P.mass * G * math.cos(theta), rel=2e-3)


def test_split_mu_braking_yaws_toward_the_high_friction_side():
    maneuver = md.split_mu_braking()
    h = run(maneuver)
    rest = rest_time(h)
    assert rest is not None
    # no steering: the right wheels (mu 1.0) brake harder than the left (0.3) ones (until
    # the car, turned and drifting right, brings its left wheels onto the high side)
    braking = (h['t'] > 0.8) & (h['t'] < 1.2)
    fx = h['fx'][braking]
    assert fx[:, 1].mean() < 2.0 * fx[:, 0].mean() < 0.0        # ISO: braking is -x
    assert h['r'][braking].mean() < 0.0                         # turning right
    s = road_summary(h, maneuver, rest)
    assert s['yaw_at_stop_deg'] < -2.0                          # turned right (clockwise)
    # the left front, on mu 0.3, locks; the rears and the right front roll and steer it
    assert np.all(np.abs(h['spin'][braking][:, 1:]) > 1.0)
