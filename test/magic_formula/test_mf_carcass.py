"""
The .tir file's own carcass (issue 21 item 4): MFeval's Cx, Cy, sigmax, sigmay.

Reference: MFeval 4.3.1's outputs in ``golden/source_rows.csv``, the 50 rows copied
verbatim (all 30 columns) from the Open-Grid golden tables (``SOURCES.md``), 10 per
tyre, MF 5.2, 6.1 and 6.2 among them, at loads 0.5-1.5 FNOMIN and several pressures and
inclinations. Tolerance as the conformance test: 1e-9 + 1e-6 |MFeval|. Then the
transient stage: ``TransientTire(load_tire(...)).relaxation_lengths`` is MFeval's
sigmax, sigmay; a runtime ``transient.*`` overrides; ``--describe`` names the source.
"""

from fixtures import mf_data as D
import pytest
from tire_model_ros import evaluate, load_tire, TransientTire
from tire_model_ros.magic_formula.carcass import carcass

ROWS = D.source_rows()
CASES = D.cases()
TIRES = {stem: load_tire(D.tir_path(stem)) for stem in D.TYRES}


def close(got, ref):
    return abs(got - ref) <= 1e-9 + 1e-6 * abs(ref)


@pytest.mark.parametrize('stem, case, ref', ROWS, ids=[f'{s}-{c}' for s, c, _ in ROWS])
def test_the_carcass_is_mfevals(stem, case, ref):
    tire = TIRES[stem].replace({'evaluation_mode': CASES[case]['usemode']})
    kappa, alpha, gamma, fz, pressure, speed = D.operating_point(tire, CASES[case])
    out = evaluate(tire, kappa, alpha, gamma, fz, pressure=pressure, speed=speed)
    c = carcass(tire, fz, pressure, gamma, float(out.longitudinal_stiffness),
                float(out.cornering_stiffness))
    for name, got in (('Cx', c.cx), ('Cy', c.cy), ('sigmax', c.sigmax),
                      ('sigmay', c.sigmay)):
        assert close(got, ref[name]), (stem, case, name, got, ref[name])


FLAT = [(s, c, r) for s, c, r in ROWS if CASES[c]['gamma'] == 0.0 and not CASES[c]['p_rel']]


@pytest.mark.parametrize('stem, case, ref', FLAT, ids=[f'{s}-{c}' for s, c, _ in FLAT])
def test_the_transient_stage_relaxes_over_mfevals_lengths(stem, case, ref):
    """Was (0.0, 0.0): the file's carcass went unused and nothing said so."""
    tt = TransientTire(TIRES[stem])
    assert tt.law.active
    sx, sy = tt.relaxation_lengths(CASES[case]['fz_rel'] * TIRES[stem]['FNOMIN'])
    assert close(sx, ref['sigmax']) and close(sy, ref['sigmay']), (sx, sy, ref)


def test_a_runtime_transient_value_overrides_the_file():
    tire = TIRES['MagicFormula61_Parameters']
    own = TransientTire(tire).relaxation_lengths(4000.0)
    set_ = TransientTire(tire.replace({'transient.longitudinal_stiffness': 8e5,
                                       'transient.lateral_stiffness': 2e5}))
    sx, sy = set_.relaxation_lengths(4000.0)
    assert sx != pytest.approx(own[0], rel=1e-3) and sx > 0 and sy > 0
    off = TransientTire(tire.replace({'transient.longitudinal_stiffness': 1e-300}))
    assert off.relaxation_lengths(4000.0)[1] == 0.0      # set: the file is not used


def test_describe_says_where_the_carcass_comes_from():
    import subprocess
    import sys
    path = D.tir_path('MagicFormula61_Parameters')
    out = subprocess.run([sys.executable, '-m', 'tire_model_ros.cli.main', 'eval', '--tire',
                          str(path), '--describe'], capture_output=True, text=True,
                         timeout=60)
    line = next(x for x in out.stdout.splitlines() if x.startswith('carcass:'))
    assert 'LONGITUDINAL_STIFFNESS = 391220' in line and 'override' in line


def test_at_rest_the_file_carcass_is_a_spring():
    """
    A locked wheel whose centre creeps 0.1 mm: Fx = -k_x u (was 0: MF's low-speed fade).

    The Magic Formula's low-speed mode takes its forces to 0 at rest; with the transient
    stage running the model gets at least VXLOW, so the carcass spring holds.
    """
    from tire_model_ros.transient.wheel_stage import TransientWheel
    from tire_model_ros.wheel.wheel_state import WheelStateAdapter
    tire = TIRES['MagicFormula61_Parameters']
    adapter = WheelStateAdapter(tire, side='right', wrench_frame='world')   # its TYRESIDE
    tw = TransientWheel(adapter.tire, low_speed=1e-9)            # the spring alone
    h = tire['geometry.unloaded_radius'] - 0.01
    at_rest = ((0.0, 0.0, h), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    rest = adapter.serve(*at_rest, load=4000.0, transient=tw, stamp=0.0)
    assert abs(rest.force[0]) < 1e-6 and abs(rest.force[1]) < 1e-6   # offsets faded
    moved = ((0.0, 0.0, h), (0.0, 0.0, 0.0, 1.0), (0.1, 0.0, 0.0), (0.0, 0.0, 0.0))
    served = adapter.serve(*moved, load=4000.0, transient=tw, stamp=0.001)
    kx = tw.law.at(4000.0)[0]
    assert tw.state.u == pytest.approx(-1e-4, rel=0.01)
    assert served.force[0] == pytest.approx(kx * tw.state.u, rel=0.05)


@pytest.mark.parametrize('stem, changes, expect', [
    ('MagicFormula61_Parameters', {}, "the file's LONGITUDINAL_STIFFNESS = 391220"),
    ('MagicFormula52_Parameters', {}, "the file's relaxation lengths PTX1-3"),
    ('MagicFormula61_Parameters', {'transient.longitudinal_stiffness': 8e5},
     'tire.transient.* (set: they override'),
])
def test_the_diagnostics_say_where_the_carcass_comes_from(stem, changes, expect):
    """A wheel channel's diagnostics name the carcass source: the file's, or an override."""
    from tire_model_ros.serving.channels import WheelChannel
    from tire_model_ros.transient.wheel_stage import TransientWheel
    tire = TIRES[stem].replace(changes) if changes else TIRES[stem]
    ch = WheelChannel('w', 'left', 'w', input_kind='state', transient=TransientWheel(tire))
    _, _, values = ch.report()
    assert values['carcass_source'].startswith(expect), values['carcass_source']
    assert float(values['relaxation_length_kappa_m']) >= 0.0


@pytest.mark.parametrize('preset, expect', [
    ('goodyear_p225_60r16', 'carcass: tire.transient.*: k_x = 400000 N/m, k_y = 160000 N/m'),
])
def test_describe_names_a_presets_carcass(preset, expect):
    """A model without a carcass line of its own: --describe names tire.transient.*."""
    from tire_model_ros import load_preset
    from tire_model_ros.cli.eval import describe
    assert expect in describe(load_preset(preset))
    off = load_preset(preset).replace({'transient.longitudinal_stiffness': 0.0,
                                       'transient.lateral_stiffness': 0.0})
    assert 'carcass: none: ' in describe(off)
