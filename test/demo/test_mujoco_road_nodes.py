"""
The MuJoCo car over a speed bump with real tire nodes: one road, and the forces in the bag.

The tire nodes read the maneuver's road files (``demo.roads.write_road``), the car's world
reads the same files into its ``hfield``; the run equals the in-process one, and its bag
holds the nodes' ``~/markers``: per wheel an arrow from the contact point, in the states'
world frame, that a viewer (and ``demo.marker_record.render_markers``) can draw.
"""

from dataclasses import replace
import math
import subprocess
import sys

from fixtures.demo_output import figures
from fixtures.ros_harness import NodeProcess, write_params
import numpy as np
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.wheels import FOUR_WHEELS

pytest.importorskip('mujoco')
pytest.importorskip('rclpy')
pytestmark = pytest.mark.ros


def test_the_bump_over_dds_equals_the_in_process_run_and_the_bag_shows_the_forces(tmp_path):
    from tire_model_ros.demo import mujoco_drivers as md
    from tire_model_ros.demo.marker_record import read_markers, render_markers
    from tire_model_ros.demo.mujoco_car import CarParameters, MujocoCar
    from tire_model_ros.demo.mujoco_run import rest_time, simulate
    from tire_model_ros.demo.roads import read_road, road_summary, write_road
    from tire_model_ros.demo.wrench_sources import InProcessWrenchSource
    import yaml
    tire = load_preset('default')
    maneuver = replace(md.speed_bump(), duration=1.2)
    road_file = write_road(maneuver.road, str(tmp_path / 'road'))
    road = yaml.safe_load(open(road_file))['/**']['ros__parameters']['road']
    common = {'input': 'state', 'load_source': 'deflection', 'tire_preset': 'default',
              'wrench_frame': 'world', 'marker_rate': 20.0, 'road': road,
              'qos': {'input': {'reliability': 'reliable'}}}
    nodes = [NodeProcess(write_params(tmp_path / f'{name}.yaml', name, 'car', wheels=wheels,
                                      **common), name, namespace='car')
             for name, wheels in (('front_tires', FOUR_WHEELS[:2]),
                                  ('rear_tires', FOUR_WHEELS[2:]))]
    bag = tmp_path / 'bump'
    try:
        run = subprocess.run(
            [sys.executable, '-m', 'tire_model_ros.demo.mujoco_sim_node', '--ros-args',
             '-p', 'tire_namespace:=car', '-p', 'maneuver:=speed_bump',
             '-p', 'duration:=1.2', '-p', 'tire:=default', '-p', f'road_params:={road_file}',
             '-p', 'markers:=/car/front_tires/markers,/car/rear_tires/markers',
             '-p', f'bag:={bag}'],
            capture_output=True, text=True, timeout=300)
    finally:
        codes = [n.stop() for n in nodes]
    assert run.returncode == 0, run.stdout + run.stderr
    assert codes == [0, 0], [n.output() for n in nodes]
    same = read_road(road_file)
    h = simulate(maneuver, InProcessWrenchSource(tire, road=same), 1e-3,
                 params=CarParameters.for_tire(tire),
                 car=MujocoCar(CarParameters.for_tire(tire), 1e-3, maneuver.gravity, same))
    got = figures(run.stdout)
    want = road_summary(h, maneuver, rest_time(h))
    assert got['peak_fz_n'] == pytest.approx(want['peak_fz_n'], rel=1e-6)
    assert want['peak_fz_n'] > 1.5 * want['static_fz_n']
    # the bag: MarkerArrays of both nodes, one arrow per wheel, from the contact point
    arrays = read_markers(str(bag))
    assert len(arrays) > 10
    arrows = {}
    for _, arr in arrays:
        for m in arr.markers:
            if m.type == 0:
                assert m.header.frame_id == 'odom'
                tail, tip = ([p.x, p.y, p.z] for p in m.points[:2])
                assert all(math.isfinite(v) for v in tail + tip)
                arrows.setdefault(m.ns, []).append((np.array(tail), np.array(tip)))
    assert sorted(arrows) == sorted(FOUR_WHEELS)
    # at rest on the flat road before the bump: the arrow points up, C_z delta long
    tail, tip = arrows['front_left'][0]
    assert tail[2] == pytest.approx(0.0, abs=1e-9)
    assert abs(tail[1] - 0.775) < 0.01
    assert (tip - tail)[2] == pytest.approx(1e-4 * want['static_fz_n'], rel=0.05)
    png = tmp_path / 'markers.png'
    render_markers(str(bag), str(png))
    assert png.stat().st_size > 10_000
