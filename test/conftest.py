"""Shared fixtures. Each test run gets its own ROS domain, discovery on loopback only."""

import os
from pathlib import Path
import random

import pytest

os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(1, 101)))
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope='session')
def goodyear():
    from tire_model_ros import load_preset
    return load_preset('goodyear_p225_60r16')


@pytest.fixture(scope='session')
def presets():
    from tire_model_ros import list_presets, load_preset
    return {name: load_preset(name) for name in list_presets()}


@pytest.fixture(scope='module')
def ros(request):
    """
    Start rclpy and a driver node named after the test module; yield (node, executor).

    The DDS tests' side of the graph: its publishers, subscriptions and parameter clients
    talk to the node processes under test. One per module, shut down after it.
    """
    rclpy = pytest.importorskip('rclpy')
    from rclpy.executors import SingleThreadedExecutor
    rclpy.init()
    node = rclpy.create_node('driver_' + request.module.__name__.rsplit('.', 1)[-1])
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    yield node, executor
    executor.shutdown()
    node.destroy_node()
    rclpy.try_shutdown()
