"""
One model call for the wheel-state path: the adapter's ``serve`` and the service's.

``WheelStateAdapter.serve`` (in-process use, the demos) and the node's
``ServiceConfig.state_models`` both call :func:`tire_model_ros.wheel.wheel_state.model_call`;
the same state must give the same result and wrench through either, bit for bit (the two
paths do identical float operations), forward, in reverse (the backward coefficients)
and below the slip-speed floor (the zero-slip fade of a model without its own).
"""

from conftest import ROOT
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.presets import load_tire
from tire_model_ros.serving.service_config import ServiceConfig
from tire_model_ros.wheel.wheel_state import model_call

MF61 = ROOT / 'test' / 'data' / 'magic_formula' / 'tir' / 'MagicFormula61_Parameters.tir'
#: (position, orientation, linear velocity, angular velocity): forward, reverse, creeping
STATES = {
    'forward': ((0.0, 0.0, 0.31), (0.01, 0.0, 0.05, 0.9987), (20.0, -0.5, 0.02),
                (0.1, 60.0, 0.2)),
    'reverse': ((1.0, 2.0, 0.31), (0.0, 0.02, 0.0, 0.9998), (-6.0, 0.3, 0.0),
                (0.0, -17.0, 0.1)),
    'creeping': ((0.0, 0.0, 0.31), (0.0, 0.0, 0.0, 1.0), (0.4, 0.05, 0.0), (0.0, 1.1, 0.0)),
}


def _tires():
    steady = {'transient.longitudinal_stiffness': 0.0, 'transient.lateral_stiffness': 0.0}
    return {'salaani': load_preset('default').replace(steady),
            'mf61': load_tire(MF61)}


@pytest.mark.parametrize('tire_name', ['salaani', 'mf61'])
@pytest.mark.parametrize('state_name', sorted(STATES))
@pytest.mark.parametrize('convention', ['iso', 'sae'])
def test_serve_and_the_service_make_the_same_call(tire_name, state_name, convention):
    tire = _tires()[tire_name]
    cfg = ServiceConfig(tire, convention=convention, input_mode='state',
                        road_friction_scale=0.8, slip_speed_floor=1.5)
    for side in ('left', 'right'):
        adapter = cfg.adapters[side]
        served = adapter.serve(*STATES[state_name])
        result = cfg.state_models[side](served.inputs)
        assert result == served.result
        assert adapter.wrench(served.inputs, result) == (served.force, served.torque)


def test_the_call_fades_zero_slip_forces_only_below_the_floor():
    """Salaani has no low-speed mode: at rest its ply steer force is faded out."""
    tire = load_preset('default')
    cfg = ServiceConfig(tire, input_mode='state', slip_speed_floor=1.0)
    i = cfg.adapters['left'].inputs(*STATES['creeping'])
    call = model_call(cfg.mounted['left'], 'iso', slip_speed_floor=1.0)
    plain = model_call(cfg.mounted['left'], 'iso', slip_speed_floor=1e-9)
    assert i.speed < 1.0
    faded, raw = call(i), plain(i)
    assert faded.fz == raw.fz and faded.my == raw.my
    assert abs(faded.fy) < abs(raw.fy)
    moving = i._replace(speed=2.0)
    assert call(moving) == plain(moving)
