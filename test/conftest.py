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
