"""
Conformance with MFeval 4.3.1 on the Open-Grid case table (``test/data/magic_formula``).

Every case of the table is evaluated for the five MFeval example tyres, loaded as a user
loads them (``load_tire('X.tir')``), and compared column by column with MFeval's outputs:
``|model - MFeval| <= 1e-9 + 1e-6 |MFeval|`` on Fx, Fy, Mx, My, Mz and the other outputs
the model exposes (Re, rho, 2a, t, mu_x, mu_y, omega, Rl, 2b, Mzr, K_ya, K_xk). The case
table gives loads, speeds and pressures relative to the tyre (as Open-Grid's reference
script does), and slips in MFeval's ISO-W axes: the package takes SAE, so kappa and alpha
are negated on the way in and Fy, My, Mz, Mzr, K_ya on the way out. The scalar path
answers one case per test (through ``evaluate``); the array path all cases of a tyre and
use mode in one call. The 17 turn-slip cases (use mode 112, phit != 0) pass the case's
turn slip (``turn_slip=-phit``, SAE) and are compared with the rows copied verbatim from
the Open-Grid files (``golden/<tyre>_turnslip.csv``); where MFeval's own output is not
finite (Mz and Mzr of the three tyres whose spin moment Drp is 0: NaN or -Inf) the model
must give a finite value instead and that column is not compared. Nothing is skipped.

The carcass (issue 21 item 4): MFeval's ``Cx, Cy, sigmax, sigmay`` of every case, copied
verbatim into ``golden/<tyre>_carcass.csv`` (SOURCES.md), against
:func:`.magic_formula.carcass.carcass` at the model's own K_xk and K_ya, at the same
tolerance; the tyres that have such a table are named in :data:`CARCASS_TYRES`.
"""

import csv
import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.magic_formula.carcass import carcass

ABS_TOL = 1e-9
REL_TOL = 1e-6
CASES = D.cases()
TIRES = {stem: load_tire(D.tir_path(stem)) for stem in D.TYRES}
GOLDEN = {stem: D.golden(stem) for stem in D.TYRES}
_MODES = {}


def tire_in_mode(stem, mode):
    """Return the tyre with ``evaluation_mode`` = the case's MFeval use mode."""
    if (stem, mode) not in _MODES:
        _MODES[stem, mode] = TIRES[stem].replace({'evaluation_mode': mode})
    return _MODES[stem, mode]


def mismatches(ref, out, label):
    """Return one line per golden column of ``ref`` that ``out`` misses."""
    bad = []
    for column, value in ref.items():
        field, sign = D.COLUMNS[column]
        got = sign * float(getattr(out, field))
        if not math.isfinite(value):        # MFeval's NaN / -Inf: the model stays finite
            if not math.isfinite(got):
                bad.append(f'{label} {column}: model {got}, not finite ({D.NON_FINITE})')
            continue
        if not abs(got - value) <= ABS_TOL + REL_TOL * abs(value):
            bad.append(f'{label} {column}: model {got:.12g}, MFeval {value:.12g}')
    return bad


PARAMS = [(stem, row) for stem in D.TYRES for row in range(len(CASES))]


@pytest.mark.parametrize('stem,row', PARAMS, ids=[f'{s}-{r:03d}' for s, r in PARAMS])
def test_case_scalar(stem, row):
    case = CASES[row]
    tire = tire_in_mode(stem, case['usemode'])
    kappa, alpha, gamma, fz, pressure, speed = D.operating_point(tire, case)
    out = evaluate(tire, kappa, alpha, gamma, fz, pressure=pressure, speed=speed,
                   turn_slip=D.turn_slip(case))
    ref = GOLDEN[stem][row]
    assert len(ref) >= 7
    bad = mismatches(ref, out, f'{stem} case {row}')
    assert not bad, '\n'.join(bad)


@pytest.mark.parametrize('stem', D.TYRES)
def test_cases_array(stem):
    """All cases of a tyre, one array call per use mode (speeds and pressures arrays)."""
    bad = []
    for mode in sorted({c['usemode'] for c in CASES}):
        rows = [i for i, c in enumerate(CASES) if c['usemode'] == mode]
        tire = tire_in_mode(stem, mode)
        k, a, g, fz, p, v = (np.array([math.nan if x is None else x for x in col])
                             for col in zip(*(D.operating_point(tire, CASES[i])
                                              for i in rows)))
        p = np.where(np.isnan(p), 0.0, p)   # a pressure <= 0: the file's INFLPRES
        phi = np.array([-CASES[i]['phit'] for i in rows])
        out = tire.model.array(tire.coefficients, k, a, g, fz, 1.0, p, v, None,
                               turn_slip=phi)
        for j, row in enumerate(rows):
            one = type(out)(*(np.asarray(f)[j] for f in out))
            bad += mismatches(GOLDEN[stem][row], one, f'{stem} case {row} (array)')
    assert not bad, '\n'.join(bad)


@pytest.mark.parametrize('stem', D.TYRES)
def test_every_supported_case_has_a_reference(stem):
    assert set(GOLDEN[stem]) == set(range(len(CASES)))
    full = {i for i, ref in GOLDEN[stem].items() if len(ref) == len(D.COLUMNS)}
    # MF 6.2: the transcription has 7 columns for every case and all 17 for 41 of them,
    # the 17 turn-slip cases all 17 columns
    assert len(full) == (41 + 17 if stem == 'MagicFormula62_Parameters' else len(CASES))


@pytest.mark.parametrize('stem', D.TYRES)
def test_turn_slip_rows_are_the_turn_slip_cases(stem):
    """The copied rows are the cases with phit != 0, and each is used with its phit."""
    rows = D.turn_slip_rows(stem)
    assert set(rows) == {i for i, c in enumerate(CASES) if c['phit'] != 0.0}
    assert all(CASES[i]['usemode'] == 112 for i in rows)
    assert all(len(ref) == len(D.COLUMNS) for ref in rows.values())


def test_case_table():
    assert len(CASES) == 393
    assert sum(c['usemode'] % 10 == 2 for c in CASES) == 17


def test_transcription_agrees_with_the_verbatim_rows():
    """The hand transcription equals the 50 rows re-read verbatim from the source."""
    rows = D.source_rows()
    assert len(rows) == 50 and {t for t, _, _ in rows} == set(D.TYRES)
    checked = 0
    for stem, case, values in rows:
        ref = D.transcribed(stem)[case]
        for column, value in ref.items():
            assert abs(value - values[column]) <= 1e-9 * abs(values[column]) + 1e-15, (
                stem, case, column, value, values[column])
            checked += 1
        # the verbatim row's inputs are the case table's
        c = CASES[case]
        assert (values['kappa'], values['alpha'], values['gamma']) == (
            c['kappa'], c['alpha'], c['gamma'])
    assert checked == 40 * 17 + 10 * 7


#: the tyres whose carcass columns are in ``golden/<tyre>_carcass.csv`` (all 393 cases)
CARCASS_TYRES = ('MagicFormula52_Parameters', 'MagicFormula61_Parameters',
                 'MagicFormula62_Parameters', 'FSAE_Defaults', 'PacejkaBook_Defaults')
CARCASS_COLUMNS = ('Cx', 'Cy', 'sigmax', 'sigmay')


def carcass_golden(stem):
    """Return ``{case: {column: value}}`` of a tyre's verbatim carcass columns."""
    with (D.DATA / 'golden' / f'{stem}_carcass.csv').open(newline='') as handle:
        return {int(r['row']): {c: float(r[c]) for c in CARCASS_COLUMNS}
                for r in csv.DictReader(handle)}


@pytest.mark.parametrize('stem', CARCASS_TYRES)
def test_the_carcass_of_every_case_is_mfevals(stem):
    """
    Cx, Cy, sigmax, sigmay of all 393 cases (turn slip with its phit), 1e-9 + 1e-6 |ref|.

    The cases above FZMAX (3 and 5 FNOMIN) and below PRESMIN (0.7 NOMPRES) are MFeval's
    limit checks: the carcass takes the load and pressure the forces take (without them
    Cx was 19 % off at 3 FNOMIN and negative at 5 FNOMIN).
    """
    ref = carcass_golden(stem)
    assert set(ref) == set(range(len(CASES)))
    bad = []
    for row, case in enumerate(CASES):
        tire = tire_in_mode(stem, case['usemode'])
        kappa, alpha, gamma, fz, pressure, speed = D.operating_point(tire, case)
        out = evaluate(tire, kappa, alpha, gamma, fz, pressure=pressure, speed=speed,
                       turn_slip=D.turn_slip(case))
        got = carcass(tire, fz, pressure, gamma, float(out.longitudinal_stiffness),
                      float(out.cornering_stiffness))
        for column, value in zip(CARCASS_COLUMNS, got):
            want = ref[row][column]
            if not abs(value - want) <= ABS_TOL + REL_TOL * abs(want):
                bad.append(f'{stem} case {row} {column}: model {value:.12g}, '
                           f'MFeval {want:.12g}')
    assert not bad, '\n'.join(bad)


@pytest.mark.parametrize('stem', CARCASS_TYRES)
def test_the_carcass_table_agrees_with_the_verbatim_rows(stem):
    """The carcass table's values are those of the 50 rows re-read verbatim (exactly)."""
    ref = carcass_golden(stem)
    rows = [(case, values) for s, case, values in D.source_rows() if s == stem]
    assert len(rows) == 10
    for case, values in rows:
        assert {c: values[c] for c in CARCASS_COLUMNS} == ref[case], case
