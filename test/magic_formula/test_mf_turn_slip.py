"""
Turn slip of the Magic Formula beyond the MFeval cases (``evaluate(..., turn_slip=phi)``).

The cases of MFeval are in test_mf_conformance.py. Here: no turn slip (None, 0, zero
elements of an array) is bit for bit the model without it; the scalar and array paths
agree with turn slip at every use mode; signs and mirror image; the parking torque at
standstill (no limits, so MFeval's low-speed fading is off) is finite, bounded by the
moment at vanishing speed of book eq. 4.95 and opposes the yaw rate; a model without turn
slip ignores it; degenerate turn-slip coefficients give finite results.
"""

import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.core.presets import load_preset
from tire_model_ros.magic_formula.results import FLOAT_FIELDS

MF61 = load_tire(D.tir_path('MagicFormula61_Parameters'))
TYRES = {stem: load_tire(D.tir_path(stem)) for stem in D.TYRES}
GRID = [(k, a, g, fz, v) for k in (0.0, -0.05, 0.1) for a in (0.0, 0.08, -0.2)
        for g in (0.0, 0.04) for fz in (2000.0, 4000.0) for v in (0.0, 0.4, 5.0, -12.0)]


def _fields(out):
    return [float(np.asarray(getattr(out, f))) for f in FLOAT_FIELDS]


def _same_bits(a, b):
    return all((x == y) or (math.isnan(x) and math.isnan(y)) for x, y in zip(a, b))


@pytest.mark.parametrize('stem', D.TYRES)
def test_no_turn_slip_is_bit_identical(stem):
    tire = TYRES[stem]
    for k, a, g, fz, v in GRID:
        plain = _fields(evaluate(tire, k, a, g, fz, speed=v))
        for phi in (None, 0.0, 0, -0.0):
            assert _same_bits(_fields(evaluate(tire, k, a, g, fz, speed=v, turn_slip=phi)),
                              plain), (stem, k, a, g, fz, v, phi)
    # array path: the zero elements of a turn-slip array are the model without it
    k, a, g, fz, v = (np.array(c) for c in zip(*GRID))
    plain = tire.model.array(tire.coefficients, k, a, g, fz, 1.0, None, v, None)
    phi = np.where(np.arange(len(GRID)) % 2 == 0, 0.0, 0.3)
    mixed = tire.model.array(tire.coefficients, k, a, g, fz, 1.0, None, v, None,
                             turn_slip=phi)
    zeros = phi == 0.0
    for f in FLOAT_FIELDS:
        x, y = np.asarray(getattr(mixed, f))[zeros], np.asarray(getattr(plain, f))[zeros]
        assert np.array_equal(x, y, equal_nan=True), (stem, f)
    # ... and some non-zero elements do change
    assert not np.allclose(np.asarray(mixed.fy)[~zeros], np.asarray(plain.fy)[~zeros])


@pytest.mark.parametrize('mode', (111, 112, 121, 211, 212, 221))
@pytest.mark.parametrize('stem', D.TYRES)
def test_scalar_and_array_agree_with_turn_slip(stem, mode):
    tire = TYRES[stem].replace({'evaluation_mode': mode})
    co = tire.coefficients
    rows = [(k, a, g, fz, v, phi) for k, a, g, fz, v in GRID for phi in (-2.0, 0.15)]
    k, a, g, fz, v, phi = (np.array(c) for c in zip(*rows))
    arr = tire.model.array(co, k, a, g, fz, 1.0, None, v, None, turn_slip=phi)
    r0, f0 = co.UNLOADED_RADIUS, co.FNOMIN
    for i, row in enumerate(rows):
        one = tire.model.point(co, *row[:4], 1.0, None, row[4], None, turn_slip=row[5])
        for f in FLOAT_FIELDS:
            x, y = float(getattr(one, f)), float(np.asarray(getattr(arr, f))[i])
            assert math.isfinite(x) and math.isfinite(y), (f, row)
            scale = max(abs(x), f0 * r0 if f[0] == 'm' else (f0 if f[0] == 'f' else 1.0))
            assert abs(x - y) <= 1e-12 * scale, (stem, mode, f, row, x, y)


def test_turn_slip_reduces_the_peak_force_and_mirrors():
    """Pacejka's zeta1, zeta2: a spinning tyre transmits less; left and right turns mirror."""
    alpha = np.linspace(-0.6, 0.6, 241)
    straight = evaluate(MF61, 0.0 * alpha, alpha, 0.0, 4000.0, speed=10.0)
    for phi in (5.0, -5.0):
        turned = evaluate(MF61, 0.0 * alpha, alpha, 0.0, 4000.0, speed=10.0, turn_slip=phi)
        assert np.max(np.abs(turned.fy)) < 0.95 * np.max(np.abs(straight.fy))   # zeta2
        assert np.array_equal(turned.mu_y, straight.mu_y)   # the friction coefficient stays
    braking = evaluate(MF61, 0.1, 0.0, 0.0, 4000.0, speed=10.0)
    spun = evaluate(MF61, 0.1, 0.0, 0.0, 4000.0, speed=10.0, turn_slip=1.0)
    assert abs(spun.fx) < abs(braking.fx)
    # the spin alone (no slip angle, no camber) gives a lateral force and an aligning
    # moment, of opposite sign for left and right turns
    left = evaluate(MF61, 0.0, 0.0, 0.0, 4000.0, speed=10.0, turn_slip=0.2)
    right = evaluate(MF61, 0.0, 0.0, 0.0, 4000.0, speed=10.0, turn_slip=-0.2)
    plain = evaluate(MF61, 0.0, 0.0, 0.0, 4000.0, speed=10.0)
    for f in ('fy', 'mz'):
        dl, dr = getattr(left, f) - getattr(plain, f), getattr(right, f) - getattr(plain, f)
        assert dl * dr < 0.0 and abs(dl + dr) < 0.05 * abs(dl - dr), f
    # the mirror image of the tyre sees the mirrored turn
    mirrored = MF61.replace({'mirror': True})
    m = evaluate(mirrored, 0.0, -0.1, 0.0, 4000.0, speed=10.0, turn_slip=-0.3)
    o = evaluate(MF61, 0.0, 0.1, 0.0, 4000.0, speed=10.0, turn_slip=0.3)
    assert m.fy == pytest.approx(-o.fy, rel=1e-12) and m.mz == pytest.approx(-o.mz, rel=1e-12)


@pytest.mark.parametrize('mode', (211, 212))
def test_parking_torque_at_standstill(mode):
    """
    Give the parking torque at standstill: the spin moment of sec. 4.3.4, bounded.

    The wheel yaws about its contact (steering); the moment is finite, below Mzp_inf /
    sin(pi/2 QDRP1) (4.94-4.95) and opposes the yaw rate, for any rate.
    """
    tire = MF61.replace({'evaluation_mode': mode})
    co = tire.coefficients
    fz = 4000.0
    mu_y = evaluate(tire, 0.0, 0.0, 0.0, fz, speed=0.0).mu_y
    r0, fz0 = co.UNLOADED_RADIUS, co.LFZO * co.FNOMIN
    mzp_inf = co.QCRP1 * mu_y * r0 * fz * math.sqrt(fz / fz0) * co.LMP      # (4.95)
    bound = mzp_inf / math.sin(math.pi / 2 * co.QDRP1)
    moments = []
    for phi in (-1e3, -50.0, -3.0, -0.5, 0.5, 3.0, 50.0, 1e3):
        out = evaluate(tire, 0.0, 0.0, 0.0, fz, speed=0.0, turn_slip=phi)
        assert math.isfinite(out.mz) and abs(out.mz) <= bound * (1 + 1e-12)
        # SAE: phi > 0 turning left, i.e. yaw rate r < 0 about z down; the moment on the
        # tyre opposes it, so mz > 0 (SAE) for phi > 0
        assert out.mz * phi > 0.0, (phi, out.mz)
        # at standstill the whole moment is the spin moment (no trail: cos(alpha') = 0)
        assert out.spin_moment == pytest.approx(out.mz, rel=1e-12)
        moments.append(abs(out.mz))
    assert max(moments) > 0.5 * mzp_inf                     # near Mzp_inf at large spin
    # MFeval's low-speed model (limits on) fades it with everything else at standstill
    faded = evaluate(MF61, 0.0, 0.0, 0.0, fz, speed=0.0, turn_slip=50.0)
    assert faded.mz == 0.0
    assert evaluate(tire, 0.0, 0.1, 0.0, fz, speed=3.0).spin_moment == 0.0


def test_a_model_without_turn_slip_ignores_it():
    salaani = load_preset('default')
    assert not salaani.model.has_turn_slip
    plain = evaluate(salaani, 0.02, 0.05, 0.01, 4000.0)
    assert tuple(evaluate(salaani, 0.02, 0.05, 0.01, 4000.0, turn_slip=0.7)) == tuple(plain)
    assert MF61.model.has_turn_slip


@pytest.mark.parametrize('change', [
    {'QDRP1': 2.0}, {'PECP1': 1.0}, {'PHYP2': 0.0}, {'QCRP1': 0.0}, {'PKYP1': 0.0},
    {'QDZ10': 0.0, 'QDZ11': 0.0}])
def test_degenerate_turn_slip_coefficients_stay_finite(change):
    """Where MFeval divides by zero (sin(pi/2 QDRP1) = 0, epsilon = 1, DHyp = 0 ...)."""
    tire = MF61.replace(change)
    for k, a, g, fz, v in GRID:
        for phi in (-3.0, 0.4):
            out = evaluate(tire, k, a, g, fz, speed=v, turn_slip=phi)
            assert all(math.isfinite(x) for x in _fields(out)), (change, k, a, g, fz, v)


def test_non_finite_turn_slip_gives_nan():
    out = evaluate(MF61, 0.0, 0.1, 0.0, 4000.0, turn_slip=math.nan)
    assert math.isnan(out.fy) and math.isnan(out.mz)
    arr = MF61.model.array(MF61.coefficients, np.zeros(2), np.full(2, 0.1), np.zeros(2),
                           np.full(2, 4000.0), 1.0, None, None, None,
                           turn_slip=np.array([math.inf, 0.2]))
    assert math.isnan(arr.fy[0]) and math.isfinite(arr.fy[1])


def test_describe_names_the_turn_slip_defaults():
    mf52 = TYRES['MagicFormula52_Parameters']
    lines = dict(mf52.describe())
    assert lines['turn slip'].startswith('20 of 20 coefficients take MFeval 4.3.1')
    assert 'QDRP1' in lines['turn slip']
    assert dict(MF61.describe())['turn slip'] == (
        'the coefficients of the file')


@pytest.mark.parametrize('convention', ('sae', 'iso'))
def test_transient_tire_steps_with_turn_slip(convention):
    """With no carcass stiffness the step is evaluate at the kinematic slips, phi too."""
    from tire_model_ros import TransientTire
    # the file's own carcass (issue 21) off: steady state in both directions
    steady = MF61.replace({'LONGITUDINAL_STIFFNESS': 0.0, 'LATERAL_STIFFNESS': 0.0})
    assert TransientTire(steady).law.at(4000.0) == (0.0, 0.0)
    tt = TransientTire(steady, convention=convention)
    s = 1.0 if convention == 'sae' else -1.0
    vx, vsx, vsy, phi = 10.0, 0.3, s * 0.8, s * 0.4     # the same state in either axes
    out, _ = tt.step(tt.initial_state(), 0.001, vx, vsx, vsy, 0.02, 4000.0, turn_slip=phi)
    ref = evaluate(MF61, vsx / vx, math.atan(0.8 / vx), 0.02, 4000.0, turn_slip=0.4)
    plain = evaluate(MF61, vsx / vx, math.atan(0.8 / vx), 0.02, 4000.0)
    assert out.result.fy == pytest.approx(ref.fy, rel=1e-12)
    assert out.result.mz == pytest.approx(ref.mz, rel=1e-12)
    assert out.result.mz != pytest.approx(plain.mz, rel=1e-3)
    none, _ = tt.step(tt.initial_state(), 0.001, vx, vsx, vsy, 0.02, 4000.0)
    assert tuple(none.result) == tuple(
        tt.step(tt.initial_state(), 0.001, vx, vsx, vsy, 0.02, 4000.0, turn_slip=0.0)[0].result)
