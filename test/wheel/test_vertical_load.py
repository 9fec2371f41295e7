"""
The normal load from the deflection: Fz = max(0, C_z delta + D_z d(delta)/dt) in contact.

Expected values are worked out by hand from the law.
"""

import math

import pytest
from tire_model_ros import load_preset, ParameterError
from tire_model_ros.wheel.vertical_load import load_law, static_deflection, vertical_load
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

CZ, DZ = 2.3e5, 500.0


def test_in_contact_it_is_a_spring_and_a_damper():
    assert vertical_load(0.01, 0.0, CZ, DZ) == pytest.approx(2300.0, rel=1e-15)
    assert vertical_load(0.01, 0.2, CZ, DZ) == pytest.approx(2300.0 + 100.0, rel=1e-15)
    assert vertical_load(0.01, -0.2, CZ, DZ) == pytest.approx(2300.0 - 100.0, rel=1e-15)


def test_in_the_air_or_pulling_it_is_zero():
    assert vertical_load(0.0, 1.0, CZ, DZ) == 0.0          # touching, not deflected
    assert vertical_load(-0.02, 5.0, CZ, DZ) == 0.0        # above the road
    assert vertical_load(0.001, -1.0, CZ, DZ) == 0.0       # rebounding: 230 - 500 < 0
    assert vertical_load(math.nextafter(0.0, 1.0), 0.0, CZ, 0.0) == pytest.approx(0.0)


def test_the_static_deflection_carries_the_load():
    delta = static_deflection(4000.0, CZ)
    assert delta == pytest.approx(4000.0 / 2.3e5)
    assert vertical_load(delta, 0.0, CZ, DZ) == pytest.approx(4000.0, rel=1e-14)


def test_the_law_comes_from_the_tire_and_needs_the_stiffness():
    tire = load_preset('default').replace({'geometry.vertical_stiffness': 0.0})
    with pytest.raises(ParameterError, match=r'tire.geometry.vertical_stiffness = 0.0: must '
                                             r'be > 0 for the load from the deflection'):
        load_law(tire)
    given = tire.replace({'geometry.vertical_stiffness': CZ, 'geometry.vertical_damping': DZ})
    assert load_law(given) == (CZ, DZ)


def test_the_adapter_uses_the_law_only_without_a_given_load():
    tire = load_preset('default').replace({'geometry.unloaded_radius': 0.338,
                                           'geometry.vertical_stiffness': CZ,
                                           'geometry.vertical_damping': DZ})
    adapter = WheelStateAdapter(tire)
    state = ((0.0, 0.0, 0.328), (0, 0, 0, 1), (20.0, 0.0, -0.1), (0.0, 60.0, 0.0))
    i = adapter.inputs(*state)
    assert i.deflection == pytest.approx(0.01) and i.deflection_rate == pytest.approx(0.1)
    assert i.fz == pytest.approx(CZ * 0.01 + DZ * 0.1, rel=1e-12)
    assert adapter.inputs(*state, load=3210.0).fz == 3210.0
    airborne = adapter.inputs((0.0, 0.0, 0.4), *state[1:])
    assert airborne.fz == 0.0 and airborne.deflection < 0
    no_law = WheelStateAdapter(tire.replace({'geometry.vertical_stiffness': 0.0}))
    assert no_law.inputs(*state, load=3210.0).fz == 3210.0
    with pytest.raises(ParameterError, match='tire.geometry.vertical_stiffness'):
        no_law.inputs(*state)
