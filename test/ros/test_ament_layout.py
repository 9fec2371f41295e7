"""The ament_python layout: colcon build installs what ros2 run and ros2 launch need."""

import os
from pathlib import Path
import shutil
import subprocess
import sys

from conftest import ROOT
from fixtures.ros_harness import Driver, NodeProcess
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')


@pytest.fixture(scope='module')
def install(tmp_path_factory):
    colcon = shutil.which('colcon', path=str(Path(sys.executable).parent))
    if colcon is None:
        pytest.fail('colcon is not installed (pip install colcon-common-extensions)')
    base = tmp_path_factory.mktemp('colcon')
    res = subprocess.run([colcon, '--log-base', str(base / 'log'), 'build', '--paths',
                          str(ROOT), '--build-base', str(base / 'build'), '--install-base',
                          str(base / 'install')], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout + res.stderr
    return base / 'install' / 'tire_model_ros'  # colcon's default isolated layout


def _env(install):
    site = next((install / 'lib').glob('python3*/site-packages'))
    env = dict(os.environ, PYTHONPATH=str(site), AMENT_PREFIX_PATH=str(install))  # sourced
    return env, site


def test_colcon_installs_the_ament_layout(install):
    for rel in ('lib/tire_model_ros/tire_force_node', 'lib/tire_model_ros/tire-model',
                'lib/tire_model_ros/vehicle_sim_node', 'lib/tire_model_ros/mujoco_sim_node',
                'share/tire_model_ros/config/vehicle.yaml',
                'share/tire_model_ros/config/tire_force_node_state.yaml',
                'share/ament_index/resource_index/packages/tire_model_ros',
                'share/tire_model_ros/package.bash',
                'share/tire_model_ros/package.xml',
                'share/tire_model_ros/config/passenger_car.yaml',
                'share/tire_model_ros/config/tire_force_node.yaml',
                'share/tire_model_ros/config/tires/default.yaml',
                'share/tire_model_ros/config/tires/goodyear_p225_60r16.yaml',
                'share/tire_model_ros/launch/passenger_car.launch.py'):
        assert (install / rel).exists(), rel
    assert os.access(install / 'lib/tire_model_ros/tire_force_node', os.X_OK)


def test_installed_package_finds_its_share_directory(install):
    env, site = _env(install)
    res = subprocess.run([sys.executable, '-c', 'import tire_model_ros, '
                          'tire_model_ros.core.presets as p; print(tire_model_ros.__file__); '
                          'print(p.share_directory())'],
                         env=env, capture_output=True, text=True, cwd='/')
    module, share = res.stdout.split()
    assert module.startswith(str(site)), module
    assert Path(share) == install / 'share' / 'tire_model_ros'


def test_installed_executable_serves(install):
    """What `ros2 run tire_model_ros tire_force_node` executes, started the same way."""
    env, _ = _env(install)
    exe = str(install / 'lib/tire_model_ros/tire_force_node')
    proc = NodeProcess(None, 'tire_force_node', exe=exe, env=env, namespace='layout')
    rclpy.init()
    try:
        from rclpy.executors import SingleThreadedExecutor
        node = rclpy.create_node('layout_driver')
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        drv = Driver(node, executor, ['rear_right'], namespace='layout', reliable=False)
        drv.wait_matched()
        drv.set_load('rear_right', 10**9, 4100.0)
        executor.shutdown()
        node.destroy_node()
    finally:
        rclpy.try_shutdown()
        assert proc.stop() == 0, proc.output()


#: top-level modules the package imports -> the rosdep key that brings each
ROSDEP_KEYS = {
    'rclpy': 'rclpy', 'geometry_msgs': 'geometry_msgs', 'nav_msgs': 'nav_msgs',
    'diagnostic_msgs': 'diagnostic_msgs', 'std_msgs': 'std_msgs',
    'rosgraph_msgs': 'rosgraph_msgs', 'rcl_interfaces': 'rcl_interfaces',
    'visualization_msgs': 'visualization_msgs',
    'builtin_interfaces': 'builtin_interfaces', 'launch': 'launch', 'launch_ros': 'launch_ros',
    'ament_index_python': 'ament_index_python', 'numpy': 'python3-numpy',
    'yaml': 'python3-yaml', 'rosbags': 'python3-rosbags-pip', 'scipy': 'python3-scipy',
    'matplotlib': 'python3-matplotlib', 'mujoco': 'python3-mujoco-pip',
    # the mcap CRC check decompresses chunks with rosbags' own dependencies
    'zstandard': 'python3-rosbags-pip', 'lz4': 'python3-rosbags-pip',
}


def test_package_xml_declares_every_import():
    """A Jazzy user's rosdep install brings what the node, launch file and tools import."""
    import ast
    import xml.etree.ElementTree as ET
    declared = {e.text for e in ET.parse(ROOT / 'package.xml').getroot()
                if e.tag in ('exec_depend', 'depend')}
    stdlib = set(sys.stdlib_module_names) | {'tire_model_ros', '__future__'}
    files = list((ROOT / 'tire_model_ros').rglob('*.py')) + list((ROOT / 'launch').glob('*.py'))
    imported = set()
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                imported |= {a.name.split('.')[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split('.')[0])
    third_party = imported - stdlib
    unknown = third_party - set(ROSDEP_KEYS)
    assert not unknown, f'imports with no rosdep key in this test: {sorted(unknown)}'
    missing = {ROSDEP_KEYS[m] for m in third_party} - declared
    assert not missing, f'package.xml lacks {sorted(missing)}'
