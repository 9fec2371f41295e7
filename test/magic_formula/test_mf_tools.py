"""
A .tir tire served like Salaani's: the serving layer, offline replay, bag compare, curves, plots.

Nothing in these paths knows the Magic Formula: they take a ``.tir`` where they take a
tire file, and what they compute is ``evaluate()`` on the same tire.
"""

import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset, load_tire
from tire_model_ros.cli.main import main as cli
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae
from tire_model_ros.core.wheels import side_of
from tire_model_ros.io.bags import read_messages
from tire_model_ros.io.cdr import decode_stamped
from tire_model_ros.io.scenarios import write_scenario
from tire_model_ros.plots.curves import curves, law_values
from tire_model_ros.serving.assembly import build_service, prepare_change
from tire_model_ros.serving.replay import replay

TIR = D.tir_path('MagicFormula61_Parameters')


@pytest.fixture(scope='module')
def tire():
    return load_tire(TIR)


def iso_wrench(tire, kappa, alpha, gamma, fz, **operating):
    out = evaluate(tire, *slips_to_sae('iso', kappa, alpha, gamma), fz, **operating)
    force, torque = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return (*force, *torque)


def test_the_serving_layer_serves_a_tir(tire):
    svc = build_service({'tire_file': str(TIR), 'max_load_age': 0.0, 'pressure': 250000.0})
    assert svc.config.params.model_name == 'magic_formula'
    ch = svc.channels['front_right']      # the file's TYRESIDE: the tyre as evaluate() has it
    svc.on_load(ch, 0, 4500.0)
    outcome, wrench = svc.on_kinematics(ch, 0, 0.03, -0.04, 0.02)
    assert outcome == 'served'
    assert wrench == pytest.approx(iso_wrench(tire, 0.03, -0.04, 0.02, 4500.0,
                                              pressure=250000.0), rel=1e-15)


def test_a_coefficient_change_is_validated_as_a_whole(tire):
    svc = build_service({'tire_file': str(TIR)})
    change = prepare_change(svc, {'tire.PDY1': 1.1})
    assert change.config.params['PDY1'] == 1.1
    with pytest.raises(Exception, match='tire.PCY1 = 0.0: the shape factor'):
        prepare_change(svc, {'tire.PCY1': 0.0})
    with pytest.raises(Exception, match='is a salaani tire and this node serves a '
                                        'magic_formula one'):
        prepare_change(svc, {'tire_file': '', 'tire_preset': 'default'})


def test_offline_replay_of_a_tir(tire, tmp_path):
    """The vectorised replay of a .tir equals evaluate() at each message's latest load."""
    write_scenario('braking_in_turn', tmp_path / 'in')
    res = replay(tmp_path / 'in', tmp_path / 'out', {'tire_file': str(TIR),
                                                     'max_load_age': 0.0}, progress=False)
    got = {(wheel, int(stamp)): row for wheel in res.topics
           for stamp, row in zip(res.stamp_ns[wheel], res.wrench[wheel])}
    load, expected = {}, {}
    for topic, _, _, raw in read_messages(tmp_path / 'in'):
        wheel, kind = topic.strip('/').split('/')
        if kind == 'load':
            _, wrench = decode_stamped(raw, 6)
            load[wheel] = wrench[2]
        elif wheel in load and load[wheel] > 0.0:
            stamp, (k, a, g) = decode_stamped(raw, 3)
            # each wheel's tyre as mounted on its side (mirrored on the left: TYRESIDE)
            expected[(wheel, stamp)] = iso_wrench(tire.mounted(side_of(wheel)), k, a, g,
                                                  load[wheel])
    assert len(expected) > 100 and set(expected) <= set(got)
    for key, w in expected.items():
        np.testing.assert_allclose(got[key], w, rtol=1e-12, atol=1e-9)


def test_bag_compare_of_replays(tmp_path, capsys):
    write_scenario('step_steer', tmp_path / 'in')
    for name, extra in (('a', {}), ('b', {}), ('c', {'tire.PKY1': -20.0})):
        replay(tmp_path / 'in', tmp_path / name, {'tire_file': str(TIR), 'max_load_age': 0.0,
                                                  **extra}, progress=False)
    assert cli(['bag', 'compare', str(tmp_path / 'a'), str(tmp_path / 'b')]) == 0
    assert cli(['bag', 'compare', str(tmp_path / 'c'), str(tmp_path / 'a')]) == 1
    capsys.readouterr()


def test_load_laws_are_the_model_quantities(tire):
    fz = np.array([1000.0, 4000.0, 8000.0])
    law = law_values(tire, fz)
    out = evaluate(tire, 0.0, 0.0, 0.0, fz)
    np.testing.assert_array_equal(law['peak_friction_y'], out.mu_y)
    np.testing.assert_array_equal(law['peak_friction_x'], out.mu_x)
    # the zero-slip slopes are close to the MF's own K_ya, K_xk and t, which are the
    # slopes of the curves shifted by SHy, SVy (4.E20, 4.E29) and the trail without Mzr
    np.testing.assert_allclose(law['cornering_stiffness'], out.cornering_stiffness,
                               rtol=3e-3)
    np.testing.assert_allclose(law['longitudinal_stiffness'], out.longitudinal_stiffness,
                               rtol=3e-3)
    np.testing.assert_allclose(law['pneumatic_trail'], out.pneumatic_trail, rtol=3e-2)
    # the overturning arm is not an MF quantity: derived as dMx/dFy at zero slip. The MF
    # 6.1 Mx (MF-Tyre equation manual) at gamma = 0 and Fy near 0, in ISO-W axes, has the
    # slope R0 Fz LMX (QSX3 + QSX4 cos(QSX5 atan((QSX6 Fz/Fz0)^2)) QSX8 QSX9) / Fz0 (the
    # SAE slope has the other sign: Fy changes sign, Mx does not)
    q = tire
    fz_n = fz / q['FNOMIN']
    shape = np.cos(q['QSX5'] * np.arctan((q['QSX6'] * fz_n) ** 2))
    slope_iso = (q['geometry.unloaded_radius'] * fz * q['LMX'] / q['FNOMIN']
                 * (q['QSX3'] + q['QSX4'] * shape * q['QSX8'] * q['QSX9']))
    np.testing.assert_allclose(law['overturning_arm'], -slope_iso, rtol=2e-3)


def test_salaani_and_mf_plot_the_same_quantities():
    """
    The zero-slip slopes of Salaani's eq 53-56 are (4/pi) C_alpha, (4/pi) C_kappa.

    (At the curve's centre, alpha = ply_steer; the slope at alpha = 0 is 1e-4 from it.)
    """
    tire = load_preset('default')
    fz = np.array([2000.0, 5000.0, 9000.0])
    law = law_values(tire, fz)
    out = evaluate(tire, 0.0, 0.0, 0.0, fz)
    np.testing.assert_allclose(law['cornering_stiffness'],
                               4 / math.pi * out.cornering_stiffness, rtol=1e-4)
    np.testing.assert_allclose(law['longitudinal_stiffness'],
                               4 / math.pi * out.longitudinal_stiffness, rtol=1e-4)
    np.testing.assert_array_equal(law['overturning_arm'], out.overturning_arm)


def test_curves_and_plot_compare_an_mf_and_a_salaani_tire(tmp_path):
    pytest.importorskip('matplotlib')
    assert cli(['curves', str(TIR), '-o', str(tmp_path / 'c.csv')]) == 0
    out = tmp_path / 'plots'
    assert cli(['plot', str(TIR), '-o', str(out), '--compare', 'default']) == 0
    assert len(list(out.glob('*.png'))) == 11
    from tire_model_ros.plots.figures import render
    figs = render(load_preset('default'), 'sae', compare=load_tire(TIR))
    lines = [ln for ln in figs['fy_alpha'].axes[0].get_lines() if ln.get_gid() == 'compare']
    mf = curves(load_tire(TIR), [c.fz[0] for c in curves(load_preset('default'))
                                 if c.figure == 'fy_alpha'])
    mine = [c for c in mf if c.figure == 'fy_alpha']
    assert len(lines) == len(mine) == 4
    for line, c in zip(lines, mine):
        ref = evaluate(load_tire(TIR), c.kappa, c.alpha, c.gamma, c.fz)
        np.testing.assert_allclose(line.get_ydata(), ref.fy, rtol=1e-12)
        np.testing.assert_allclose(line.get_xdata(), np.degrees(c.alpha), rtol=1e-12)
    assert math.isfinite(float(np.max(np.abs(lines[0].get_ydata()))))
