"""
The .tir reader: comments, line ends, quotes, sections, FITTYP, USE_MODE, units, errors.

Issue 17's list, point by point: ``[SECTION]`` blocks, ``$`` and ``!`` comments, quoted
strings, CRLF and LF (and CR), keys repeated across sections (``MASS``), FITTYP 5/6/21
(MF 5.2 / PAC2002), 61, 62, PAC2002 files without FITTYP, TYRESIDE, multi-digit
USE_MODE, UNITS converted exactly or refused with a reason; defaults listed; anything
that is not a .tir file refused in one line.
"""

import math

from fixtures import mf_data as D
from hypothesis import given, settings
from hypothesis import strategies as st
import pytest
from tire_model_ros import evaluate
from tire_model_ros.core.parameters import TireParameters
from tire_model_ros.magic_formula import defaults, MODEL, parse_tir, read_tir, TirError, values_of
from tire_model_ros.magic_formula.tir import MAX_BYTES

MINIMAL = """[MDI_HEADER]
FILE_TYPE = 'tir'
[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'second'
[MODEL]
FITTYP = 61
TYRESIDE = 'LEFT'
LONGVL = 16.7
[DIMENSION]
UNLOADED_RADIUS = 0.3135
WIDTH = 0.205
[VERTICAL]
FNOMIN = 4000
VERTICAL_STIFFNESS = 200000
[INERTIA]
MASS = 9.3
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.65
PDX1 = 1.21
PKX1 = 21.7
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 1.05
PKY1 = -15.3
PKY2 = 2.0
[ALIGNING_COEFFICIENTS]
QBZ1 = 10.0
QCZ1 = 1.1
QDZ1 = 0.1
"""


def parse(text, **kw):
    return parse_tir(text, **kw)


def tire(text):
    """Return the parameter set of a .tir text, as load_tire builds it."""
    return TireParameters(values_of(parse(text), 'text.tir'), MODEL)


def test_minimal_file_and_defaults():
    tir = parse(MINIMAL)
    assert tir.version == '6.1' and tir.fittyp == 61 and tir.fittyp_declared
    p = tir.parameters
    assert p['FNOMIN'] == 4000.0 and p['PKY1'] == -15.3
    # absent coefficients are defaulted and listed, with the source of the default
    assert 'PEX1' in tir.defaulted and 'QSX1' in tir.defaulted
    assert 'PCX1' not in tir.defaulted
    value, source = defaults.DEFAULTS['PEX1']
    assert p['PEX1'] == value and source
    out = evaluate(tire(MINIMAL), 0.05, 0.05, 0.0, 4000.0)
    assert all(math.isfinite(x) for x in out[:23])
    assert 'PEX1' in tire(MINIMAL)['file.defaulted']


def test_comments_dollar_bang_and_trailing():
    text = MINIMAL.replace('PDX1 = 1.21', 'PDX1 = 1.21   $ peak friction ! more')
    text = text.replace('PCX1 = 1.65', '! full-line bang comment\nPCX1 = 1.65 ! trailing bang')
    text = '$ leading comment line\n' + text + '$---------------------------------- end\n'
    tir = parse(text)
    assert tir.parameters['PDX1'] == 1.21 and tir.parameters['PCX1'] == 1.65


@pytest.mark.parametrize('eol', ['\n', '\r\n', '\r'])
def test_line_ends(eol):
    tir = parse(MINIMAL.replace('\n', eol))
    assert tir.parameters['PKY1'] == -15.3 and tir.version == '6.1'


def test_bytes_utf8_bom_and_latin1():
    assert parse(b'\xef\xbb\xbf' + MINIMAL.encode()).parameters['FNOMIN'] == 4000.0
    text = MINIMAL.replace("FILE_TYPE = 'tir'", "FILE_TYPE = 'tir' $ r\xe9sum\xe9")
    assert parse(text.encode('latin-1')).parameters['FNOMIN'] == 4000.0


def test_quotes_single_double_and_dollar_inside():
    text = MINIMAL.replace("TYRESIDE = 'LEFT'", 'TYRESIDE = "RIGHT"   $ mounted right')
    text = text.replace("FILE_TYPE = 'tir'", "FILE_TYPE = 'tir $ not a comment'")
    tir = parse(text)
    assert tir.tyreside == 'RIGHT'
    assert tir.sections['MDI_HEADER']['FILE_TYPE'] == 'tir $ not a comment'


def test_keys_repeated_across_sections_are_kept_per_section():
    tir = parse(MINIMAL)
    assert tir.sections['UNITS']['MASS'] == 'kg'
    assert tir.sections['INERTIA']['MASS'] == 9.3
    assert tir.parameters['MASS'] == 9.3


def test_key_repeated_in_a_section_last_wins_with_warning():
    tir = parse(MINIMAL.replace('PDX1 = 1.21', 'PDX1 = 1.21\nPDX1 = 1.3'))
    assert tir.parameters['PDX1'] == 1.3
    assert any('PDX1 repeated' in w for w in tir.warnings)


def test_lower_case_keys_and_fortran_exponent():
    tir = parse(MINIMAL.replace('PDX1 = 1.21', 'pdx1 = 1.21D0\nPEX1 = 2.5d-1'))
    assert tir.parameters['PDX1'] == 1.21 and tir.parameters['PEX1'] == 0.25


@pytest.mark.parametrize('code,version', [(5, '5.2'), (6, '5.2'), (21, '5.2'),
                                          (61, '6.1'), (62, '6.2')])
def test_fittyp_codes(code, version):
    text = MINIMAL.replace('FITTYP = 61', f'FITTYP = {code}')
    tir = parse(text)
    assert tir.version == version and tir.fittyp == code
    co = tire(text).coefficients
    assert co.mf52 == (version == '5.2') and co.mf62 == (version == '6.2')


def test_fittyp_unsupported_is_refused():
    with pytest.raises(TirError, match='FITTYP'):
        parse(MINIMAL.replace('FITTYP = 61', 'FITTYP = 7'))


def test_pac2002_without_fittyp():
    text = MINIMAL.replace('FITTYP = 61\n', "PROPERTY_FILE_FORMAT = 'PAC2002'\n")
    tir = parse(text)
    assert tir.version == '5.2' and not tir.fittyp_declared
    assert any('FITTYP missing' in w for w in tir.warnings)


def test_mf6_file_without_fittyp_is_taken_as_mf61():
    text = MINIMAL.replace('FITTYP = 61\n', '').replace('PKY2 = 2.0', 'PKY2 = 2.0\nPKY6 = -0.9')
    tir = parse(text)
    assert tir.version == '6.1' and not tir.fittyp_declared


@pytest.mark.parametrize('mode', [1, 4, 14, 114, 124, 434])
def test_use_mode_multi_digit(mode):
    text = MINIMAL.replace('LONGVL = 16.7', f'LONGVL = 16.7\nUSE_MODE = {mode}')
    assert parse(text).use_mode == mode
    notes = tire(text)['file.notes']
    assert any(f'USE_MODE = {mode}' in n and 'not interpreted' in n for n in notes)


def test_units_si_names_and_exact_conversion():
    text = (MINIMAL.replace("LENGTH = 'meter'", "LENGTH = 'mm'")
            .replace("FORCE = 'newton'", "FORCE = 'kN'")
            .replace('UNLOADED_RADIUS = 0.3135', 'UNLOADED_RADIUS = 313.5')
            .replace('WIDTH = 0.205', 'WIDTH = 205')
            .replace('FNOMIN = 4000', 'FNOMIN = 4')
            .replace('VERTICAL_STIFFNESS = 200000', 'VERTICAL_STIFFNESS = 0.2')
            .replace('LONGVL = 16.7', 'LONGVL = 16700'))
    p = parse(text).parameters
    assert p['UNLOADED_RADIUS'] == pytest.approx(0.3135, rel=1e-15)
    assert p['WIDTH'] == pytest.approx(0.205, rel=1e-15)
    assert p['FNOMIN'] == pytest.approx(4000.0, rel=1e-15)
    assert p['VERTICAL_STIFFNESS'] == pytest.approx(200000.0, rel=1e-15)   # kN/mm -> N/m
    assert p['LONGVL'] == pytest.approx(16.7, rel=1e-15)                   # mm/s -> m/s
    assert p['PDX1'] == 1.21                                               # dimensionless


def test_units_pressure_entry():
    text = (MINIMAL.replace("TIME = 'second'", "TIME = 'second'\nPRESSURE = 'bar'")
            .replace('[VERTICAL]', '[OPERATING_CONDITIONS]\nNOMPRES = 2.2\nINFLPRES = 2.0\n'
                     '[VERTICAL]'))
    p = parse(text).parameters
    assert p['NOMPRES'] == pytest.approx(2.2e5) and p['INFLPRES'] == pytest.approx(2.0e5)


@pytest.mark.parametrize('unit', ['deg', 'degrees'])
def test_units_degrees_refused_naming_the_unit(unit):
    with pytest.raises(TirError) as info:
        parse(MINIMAL.replace("ANGLE = 'radians'", f"ANGLE = '{unit}'"))
    message = str(info.value)
    assert unit in message and 'ANGLE' in message and '\n' not in message


def test_units_unknown_refused():
    with pytest.raises(TirError, match='furlong'):
        parse(MINIMAL.replace("LENGTH = 'meter'", "LENGTH = 'furlong'"))


def test_unknown_keys_kept_with_did_you_mean():
    tir = parse(MINIMAL.replace('PDX1 = 1.21', 'PDX1 = 1.21\nPDX11 = 3.0\nMY_OWN_KEY = 1'))
    unknown = {u.key: u for u in tir.unknown}
    assert unknown['PDX11'].suggestion in ('PDX1', 'PDX2', 'PDX3')
    assert unknown['MY_OWN_KEY'].suggestion is None
    assert tir.sections['LONGITUDINAL_COEFFICIENTS']['PDX11'] == 3.0
    assert 'did you mean' in str(unknown['PDX11'])


def test_tyreside_read():
    assert parse(MINIMAL).tyreside == 'LEFT'
    assert parse(MINIMAL.replace("'LEFT'", "'right'")).tyreside == 'RIGHT'
    assert tire(MINIMAL.replace("'LEFT'", "'right'"))['TYRESIDE'] == 'RIGHT'
    odd = tire(MINIMAL.replace("'LEFT'", "'OUTBOARD'"))
    assert odd['TYRESIDE'] == 'UNKNOWN'
    assert any('OUTBOARD' in n for n in odd['file.notes'])


@pytest.mark.parametrize('data', [
    b'', b'   \n\t\n', b'\x00\x01\x02\x03binary\xff\xfe', bytes(range(256)) * 10,
    'name: tyre\nfnomin: 4000\nlist:\n  - 1\n  - 2\n',
    '{"FNOMIN": 4000, "PDX1": 1.2}',
    'lorem ipsum dolor sit amet\nconsectetur adipiscing elit\n',
    '[SECTION]\nthis is not = a tyre\n',
    '<?xml version="1.0"?><tyre><FNOMIN>4000</FNOMIN></tyre>',
    12345, None,
])
def test_not_a_tir_raises_one_line_tir_error(data):
    with pytest.raises(TirError) as info:
        parse(data)
    assert isinstance(info.value, ValueError)
    assert '\n' not in str(info.value) and str(info.value)


def test_non_numeric_coefficient_refused():
    with pytest.raises(TirError, match='PDX1'):
        parse(MINIMAL.replace('PDX1 = 1.21', "PDX1 = 'abc'"))


def test_size_limit(tmp_path):
    big = MINIMAL + ('$' + 'x' * 98 + '\n') * (MAX_BYTES // 100 + 10)
    with pytest.raises(TirError, match='limit'):
        parse(big)
    path = tmp_path / 'big.tir'
    path.write_text(big)
    with pytest.raises(TirError, match='limit'):
        read_tir(path)


def test_read_missing_file(tmp_path):
    with pytest.raises(TirError, match='cannot be read'):
        read_tir(tmp_path / 'nope.tir')


def test_read_a_directory(tmp_path):
    with pytest.raises(TirError):
        read_tir(tmp_path)


@settings(max_examples=150, deadline=None)
@given(st.one_of(st.binary(max_size=400), st.text(max_size=400)))
def test_random_input_never_raises_another_type(data):
    try:
        parse(data)
    except TirError as exc:
        assert '\n' not in str(exc)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(MINIMAL.splitlines()), max_size=40),
       st.sampled_from(['\n', '\r\n']))
def test_shuffled_lines_never_raise_another_type(lines, eol):
    try:
        parse(eol.join(lines))
    except TirError:
        pass


@pytest.mark.parametrize('stem', D.TYRES)
def test_example_tyres_read_without_unknown_keys(stem):
    tir = read_tir(D.tir_path(stem))
    assert not tir.unknown, [str(u) for u in tir.unknown]


def test_mf52_table_section_skipped():
    path = D.tir_path('MagicFormula52_Parameters')
    tir = read_tir(path)
    assert tir.version == '5.2'
    assert '[SHAPE]' in path.read_text()
    assert path.name == tir.name


def test_many_unknown_keys_are_counted_and_summarised():
    """
    The did-you-mean search is bounded and the warnings summarised (issue 23, item 2).

    A 2 MB file with 149k unknown keys took 80.7 s and 119 MB to read, the node logged one
    line per key and every /diagnostics message was 3.2 MB.
    """
    n = 140_000
    text = MINIMAL + '[EXTRA]\n' + ''.join(f'PDY{k:06d} = 1\n' for k in range(n))
    text += ''.join(f'NOVALUE{k} =\n' for k in range(100))   # one warning each
    assert len(text) <= MAX_BYTES
    tir = parse(text)
    assert tir.unknown_count == n and len(tir.unknown) == 100
    assert all(u.key.startswith('PDY') for u in tir.unknown)
    # 100 of its own and 2 of the sections the file lacks (OVERTURNING, ROLLING: issue 21)
    assert len(tir.warnings) == 21 and tir.warnings[-1] == '82 more warnings like these'
    notes = values_of(tir, 'x.tir')['file.notes']
    assert len(notes) <= 45 and f'{n - 20} more unknown keys (not used)' in notes
