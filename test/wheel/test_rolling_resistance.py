"""
The rolling-resistance law: SAE J2452 in SI, as a moment My (SAE axes) opposing the rolling.

Expected values are worked out by hand from the law's definition.
"""

import math

from fixtures.wheel_reference import wheel_kinematics, wrench_at_centre
import pytest
from tire_model_ros import load_preset, ParameterError
from tire_model_ros.core.conventions import wrench_from_sae
from tire_model_ros.wheel.kinematics import WheelGeometry
from tire_model_ros.wheel.rolling_resistance import RollingResistance

R_L = 0.32


def test_every_shipped_tire_has_none_and_a_zero_law_gives_zero():
    law = RollingResistance.from_parameters(load_preset('default'))
    assert law == RollingResistance() and law.is_zero
    assert law.force(4000.0, 20.0) == 0.0 and law.moment(4000.0, 20.0, R_L) == 0.0


def test_the_simple_law_is_c0_times_the_load():
    law = RollingResistance(c0=0.01)
    assert law.force(4000.0, 20.0) == pytest.approx(40.0, rel=1e-15)
    assert law.force(2500.0, 0.0) == pytest.approx(25.0, rel=1e-15)
    assert law.force(0.0, 20.0) == 0.0 and law.force(-10.0, 20.0) == 0.0


def test_speed_load_and_pressure_terms():
    law = RollingResistance(c0=0.008, c1=1e-4, c2=2e-6, load_exponent=0.9,
                            pressure_exponent=-0.4, reference_load=4000.0,
                            reference_pressure=220e3)
    v, fz, p = 25.0, 5000.0, 250e3
    expected = (0.008 + 1e-4 * v + 2e-6 * v * v) * 4000.0 * (fz / 4000.0) ** 0.9 * (
        p / 220e3) ** -0.4
    assert law.force(fz, v, p) == pytest.approx(expected, rel=1e-13)
    assert law.force(fz, -v, p) == law.force(fz, v, p)            # magnitude of the speed
    at_ref = (0.008 + 1e-4 * v + 2e-6 * v * v) * 4000.0 * (fz / 4000.0) ** 0.9
    assert law.force(fz, v) == pytest.approx(at_ref, rel=1e-13)   # None: the reference
    with pytest.raises(ParameterError, match='pressure'):
        law.force(fz, v, -1.0)


def test_sae_j2452_coefficients_convert_to_si():
    """J2452 writes Fr = p^alpha Z^beta (a + b V + c V^2), p in kPa, Z in N, V in km/h."""
    a, b, c, alpha, beta = 0.04, 2e-5, 1e-7, -0.4, 0.9
    p_kpa, fz, v_kmh = 240.0, 4500.0, 80.0
    direct = p_kpa ** alpha * fz ** beta * (a + b * v_kmh + c * v_kmh ** 2)
    for ref_load, ref_p in ((4000.0, 220e3), (3000.0, 180e3)):
        law = RollingResistance.from_sae_j2452(a, b, c, alpha, beta, ref_load, ref_p)
        assert law.force(fz, v_kmh / 3.6, pressure=p_kpa * 1e3) == pytest.approx(
            direct, rel=1e-12)
    # beta = 1, alpha = 0: a is the plain coefficient, b per km/h is 3.6 b per m/s
    law = RollingResistance.from_sae_j2452(0.01, 1e-4, 0.0, 0.0, 1.0)
    assert (law.c0, law.c1, law.c2) == pytest.approx((0.01, 3.6e-4, 0.0), rel=1e-15)


def test_the_moment_opposes_rolling_and_is_smooth_through_zero_spin():
    law = RollingResistance(c0=0.01)
    fwd = law.moment(4000.0, 10.0, R_L)
    # SAE y points right; rolling forward turns the wheel about -y (SAE): the resisting
    # moment is about +y, the ISO moment (about the left axis) its negative
    assert fwd == pytest.approx(40.0 * R_L * math.tanh(10.0 / 0.1), rel=1e-15) and fwd > 0
    assert wrench_from_sae('iso', 0.0, 0.0, 4000.0, 0.0, fwd, 0.0)[1][1] < 0
    assert law.moment(4000.0, -10.0, R_L) == -fwd
    assert law.moment(4000.0, 0.0, R_L) == 0.0
    assert law.moment(4000.0, 1e-3, R_L) == pytest.approx(40.0 * R_L * math.tanh(1e-2),
                                                          rel=1e-12)
    assert law.moment(4000.0, 1e-3, R_L, smoothing_speed=1e-3) == pytest.approx(
        40.0 * R_L * math.tanh(1.0), rel=1e-12)
    assert law.moment(0.0, 10.0, R_L) == 0.0 and law.moment(-1.0, 10.0, R_L) == 0.0


def test_the_moment_at_the_contact_is_the_force_fr_at_free_rolling():
    """At steady free rolling the spin torque at the centre is 0 when Fx = -Fr."""
    law = RollingResistance(c0=0.012)
    k = wheel_kinematics(WheelGeometry(0.338), (0.0, 0.0, R_L), (0, 0, 0, 1), (20.0, 0, 0),
                         (0.0, 20.0 / 0.33, 0.0))
    my_sae = law.moment(4000.0, k.omega * k.effective_radius, k.loaded_radius)
    fr = law.force(4000.0, k.omega * k.effective_radius)
    force, moment = wrench_from_sae('iso', -fr, 0.0, 4000.0, 0.0, my_sae, 0.0)
    _, torque = wrench_at_centre(k, force, moment)
    assert fr == pytest.approx(48.0) and torque[1] == pytest.approx(0.0, abs=1e-10)


def test_a_tire_files_values_are_read_and_checked():
    tire = load_preset('default').replace({'rolling_resistance.c0': 0.009,
                                           'rolling_resistance.load_exponent': 0.95})
    law = RollingResistance.from_parameters(tire)
    assert law.c0 == 0.009 and law.load_exponent == 0.95 and law.reference_load == 4000.0
    values = {f'rolling_resistance.{n}': v for n, v in RollingResistance()._asdict().items()}
    values['rolling_resistance.reference_pressure'] = 0.0
    with pytest.raises(ParameterError, match='tire.rolling_resistance.reference_pressure'):
        RollingResistance.from_parameters(values)
