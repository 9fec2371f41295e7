"""
The MuJoCo car in closed loop with real tire nodes (``input: state``) over DDS.

Two ``tire_force_node`` processes, as ``make demo`` starts them (the front tires answer in
their wheel frames, the rear tires in the world frame): the run equals the in-process run
of the same maneuver, which serves the same wheel states through the package's core.
"""

from dataclasses import replace
import re
import subprocess
import sys

from fixtures.demo_output import figures
from fixtures.ros_harness import NodeProcess, write_params
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.wheels import FOUR_WHEELS

pytest.importorskip('mujoco')
pytest.importorskip('rclpy')
pytestmark = pytest.mark.ros


def test_the_car_with_tire_nodes_equals_the_in_process_car(tmp_path):
    from tire_model_ros.demo import mujoco_drivers as md
    from tire_model_ros.demo.mujoco_car import CarParameters
    from tire_model_ros.demo.mujoco_run import simulate, summary
    from tire_model_ros.demo.wrench_sources import InProcessWrenchSource
    tire = load_preset('default')
    common = {'input': 'state', 'load_source': 'deflection', 'tire_preset': 'default',
              'qos': {'input': {'reliability': 'reliable'}}}
    nodes = [NodeProcess(write_params(tmp_path / f'{name}.yaml', name, 'car', wheels=wheels,
                                      wrench_frame=frame, **common), name, namespace='car')
             for name, wheels, frame in (('front_tires', FOUR_WHEELS[:2], 'wheel'),
                                         ('rear_tires', FOUR_WHEELS[2:], 'world'))]
    try:
        run = subprocess.run(
            [sys.executable, '-m', 'tire_model_ros.demo.mujoco_sim_node', '--ros-args',
             '-p', 'tire_namespace:=car', '-p', 'maneuver:=braking_in_turn',
             '-p', 'duration:=0.4', '-p', 'tire:=default'],
            capture_output=True, text=True, timeout=180)
    finally:
        codes = [n.stop() for n in nodes]
    assert run.returncode == 0, run.stdout + run.stderr
    assert codes == [0, 0], [n.output() for n in nodes]
    m = replace(md.MANEUVERS['braking_in_turn'](), duration=0.4)
    h = simulate(m, InProcessWrenchSource(tire), 1e-3, params=CarParameters.for_tire(tire))
    got = figures(run.stdout)
    for key, value in summary(h, m).items():
        assert got[key] == pytest.approx(value, abs=1e-4), key
    assert "wrench frames: ['front_left_wheel', 'front_right_wheel', 'odom']" in run.stdout
    # a state left unanswered for 0.1 s (a loaded machine) is sent again: the same stamp,
    # which the transient stage takes as dt = 0 (nothing changes), so the run is the same
    assert re.search(r'\d+ states sent, 1600 wrenches received', run.stdout), run.stdout
