"""
A .tir tire on the wheel-state path: the Magic Formula sees |Vx| and fades itself out.

The adapter computes the slips with its own low-speed rule and passes ``speed = |Vx|``;
the reverse sign of Mz is its ``direction``. The Magic Formula applies its own low-speed
reductions (``handles_low_speed``), so the adapter does not fade its zero-slip forces.
"""

from fixtures import mf_data as D
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

TIRE = load_tire(D.tir_path('MagicFormula61_Parameters'))
R0 = TIRE['geometry.unloaded_radius']
H = R0 - 0.02                                           # 20 mm deflection


def serve(vx, omega, vy=0.0):
    # the file's own side (TYRESIDE = 'RIGHT'): the tyre as evaluate() gives it
    adapter = WheelStateAdapter(TIRE, side='right', convention='sae', wrench_frame='wheel')
    return adapter.serve((0.0, 0.0, H), (0.0, 0.0, 0.0, 1.0), (vx, vy, 0.0),
                         (0.0, omega, 0.0), load=5000.0)


@pytest.mark.parametrize('vx', [20.0, -20.0, 3.0])
def test_the_model_gets_the_slips_and_the_speed_magnitude(vx):
    served = serve(vx, 0.97 * vx / R0, 0.4)
    i = served.inputs
    assert i.speed == pytest.approx(abs(vx)) and i.direction == (1.0 if vx > 0 else -1.0)
    # backwards: the tyre's backward coefficients, its mirror image (ply steer turns round)
    tire = TIRE if vx > 0 else TIRE.replace({'mirror': not TIRE['mirror']})
    assert served.result == evaluate(tire, i.kappa, i.alpha, i.gamma, i.fz, speed=i.speed)
    assert i.fz == 5000.0 and served.result.fz == 5000.0


def test_near_standstill_the_magic_formula_fades_its_own_forces():
    """Below VXLOW (1 m/s) the model's low-speed mode reduces its zero-slip forces."""
    assert TIRE.model.handles_low_speed and TIRE['VXLOW'] == 1.0
    slow, fast = serve(0.05, 0.05 / R0), serve(20.0, 20.0 / R0)
    out = evaluate(TIRE, slow.inputs.kappa, slow.inputs.alpha, slow.inputs.gamma, 5000.0,
                   speed=0.05)
    assert slow.result == out     # the adapter adds no fading of its own
    # the shifts (ply steer, conicity, residual torque) fade with the speed
    assert abs(slow.result.fy) < 0.05 * abs(fast.result.fy)
    assert abs(slow.result.residual_torque) < 0.05 * abs(fast.result.residual_torque)


def test_the_rolling_resistance_moment_opposes_rolling_in_both_directions():
    """The MF's My is given |Vx|: backwards the adapter turns it round with the travel."""
    moments = {}
    for vx in (20.0, -20.0):
        served = serve(vx, vx / R0)
        # the contact point's moment about the spin axis (+y, ISO): the centre's torque
        # less the lever arm's share, r x F with r = (0, 0, -H)
        moments[vx] = served.torque[1] + H * served.force[0]
        assert served.result.my != 0.0
    assert moments[20.0] < 0.0 < moments[-20.0]            # against omega, either way
    assert moments[-20.0] == pytest.approx(-moments[20.0], rel=0.05)
