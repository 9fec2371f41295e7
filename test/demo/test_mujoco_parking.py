"""
``make demo MANEUVER=parking``: the car steered over DDS on a tire with turn slip.

The tire nodes run a Magic Formula tire (MFeval's MF 6.1 example, evaluation mode 212).

The summary prints the steering-axis moment of the front wheels with turn slip (what the
tire nodes answered) and without (the same recorded states re-served with none): the
turn slip adds its moment, opposing the steering, so the two differ.
"""

import re
import subprocess
import sys

from fixtures import mf_data as D
from fixtures.ros_harness import NodeProcess, write_params
import pytest
from tire_model_ros.core.wheels import FOUR_WHEELS

pytest.importorskip('mujoco')
pytest.importorskip('rclpy')
pytestmark = pytest.mark.ros
LINE = re.compile(r'steering-axis moment, front wheels, walking pace: peak \|Mz\| '
                  r'([\d.]+) N m with turn slip, ([\d.]+) N m without')


def test_the_parking_summary_gives_the_moment_with_and_without_turn_slip(tmp_path):
    tir = str(D.tir_path('MagicFormula61_Parameters'))
    common = {'input': 'state', 'load_source': 'deflection', 'tire_file': tir,
              'tire': {'evaluation_mode': 212}, 'wrench_frame': 'world',
              'qos': {'input': {'reliability': 'reliable'}}}
    nodes = [NodeProcess(write_params(tmp_path / f'{name}.yaml', name, 'park', wheels=wheels,
                                      **common), name, namespace='park')
             for name, wheels in (('front_tires', FOUR_WHEELS[:2]),
                                  ('rear_tires', FOUR_WHEELS[2:]))]
    try:
        run = subprocess.run(
            [sys.executable, '-m', 'tire_model_ros.demo.mujoco_sim_node', '--ros-args',
             '-p', 'tire_namespace:=park', '-p', 'maneuver:=parking', '-p', 'duration:=1.5',
             '-p', f'tire:={tir}', '-p', f'plot:={tmp_path / "parking.png"}'],
            capture_output=True, text=True, timeout=600)
    finally:
        codes = [n.stop() for n in nodes]
    assert run.returncode == 0, run.stdout + run.stderr
    assert codes == [0, 0], [n.output() for n in nodes]
    found = LINE.search(run.stdout)
    assert found, run.stdout
    with_ts, without = float(found[1]), float(found[2])
    assert with_ts > 0.0 and without > 0.0 and abs(with_ts - without) > 0.5, run.stdout
    assert (tmp_path / 'parking.png').stat().st_size > 10000
