"""
Conicity mirrors between left and right tires; ply steer does not.

A conical tire pushes toward its cone's apex; on the right of the car it is turned about
the vertical, so identical left and right tires push in opposite directions. Ply steer is
a slip-angle offset of the model and pushes both the same way.
"""

import math

import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.core.conventions import side_sign
from tire_model_ros.core.wheels import model_inclination
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

FZ = 4000.0
BASE = load_preset('default').replace({'ply_steer': 0.0, 'geometry.unloaded_radius': 0.338})


def test_the_model_sees_plus_conicity_on_the_left_and_minus_on_the_right():
    assert model_inclination(0.01, 0.002, 'left') == pytest.approx(0.012)
    assert model_inclination(0.01, 0.002, 'right') == pytest.approx(0.008)
    assert side_sign('left') == 1.0 and side_sign('right') == -1.0
    assert model_inclination(0.01, 0.002, 'center') == 0.01
    with pytest.raises(ValueError, match="side = 'middle'"):
        model_inclination(0.0, 0.002, 'middle')


def test_identical_tires_at_zero_slip_push_opposite_ways_by_conicity():
    tire = BASE.replace({'conicity': 0.02})
    left = evaluate(tire, 0.0, 0.0, model_inclination(0.0, 0.02, 'left'), FZ)
    right = evaluate(tire, 0.0, 0.0, model_inclination(0.0, 0.02, 'right'), FZ)
    # both tires' SAE axes point forward and right: opposite numbers cancel on the car
    assert abs(left.fy) > 10.0
    assert left.fy == pytest.approx(-right.fy, rel=1e-12)
    assert left.fy + right.fy == pytest.approx(0.0, abs=1e-9)


def test_identical_tires_at_zero_slip_push_the_same_way_by_ply_steer():
    tire = BASE.replace({'ply_steer': 0.004})
    left = evaluate(tire, 0.0, 0.0, model_inclination(0.0, 0.0, 'left'), FZ)
    right = evaluate(tire, 0.0, 0.0, model_inclination(0.0, 0.0, 'right'), FZ)
    assert abs(left.fy) > 10.0 and left.fy == right.fy


def _world_fy(tire, side, y):
    """Return the world lateral force of a wheel rolling straight along +x, free of slip."""
    adapter = WheelStateAdapter(tire.replace({'geometry.vertical_stiffness': 2.3e5}),
                                side=side, wrench_frame='world')
    return adapter.serve((0.0, y, 0.338 - FZ / 2.3e5), (0, 0, 0, 1), (20.0, 0.0, 0.0),
                         (0.0, 20.0 / (0.338 - FZ / 2.3e5 / 3), 0.0)).force[1]


def test_on_the_car_conicity_cancels_and_ply_steer_adds():
    conical = BASE.replace({'conicity': 0.02})
    left, right = _world_fy(conical, 'left', 0.775), _world_fy(conical, 'right', -0.775)
    assert abs(left) > 10.0 and left + right == pytest.approx(0.0, abs=1e-9)
    # the left tire's cone pushes it as a camber of +0.02 (top right) would: to the
    # right in SAE, to -y in the world (REP 103, y left)
    assert left < 0
    steered = BASE.replace({'ply_steer': 0.004})
    left, right = _world_fy(steered, 'left', 0.775), _world_fy(steered, 'right', -0.775)
    assert abs(left) > 10.0 and left == pytest.approx(right, rel=1e-12)
    assert math.copysign(1.0, left) == math.copysign(
        1.0, -evaluate(steered, 0.0, 0.0, 0.0, FZ).fy)       # SAE y right is world -y
