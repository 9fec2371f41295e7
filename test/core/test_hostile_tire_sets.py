"""
Tire sets and tire files that look valid or are hostile (issues 13 and 14).

Degenerate laws are refused wherever a set is built (issue 13, item 1), tire files in the
wrong unit are refused with the unit they look like (13/7), unusual published data are
warned about (13/1), files that are no parameter file are refused in one line (14/8 and
14/12), and ``evaluate`` keeps its promises on numpy scalars, huge integers and its
operating point (14/4, 14/12, 14/13). Expected values come from the laws as the paper
writes them and from the tire files' own numbers, not from the code under test.
"""

import math

from conftest import ROOT
import numpy as np
import pytest
from tire_model_ros import evaluate, list_presets, load_preset, ParameterError, TireParameters
import yaml

TIRES = ROOT / 'config' / 'tires'


def _file_values(name):
    """Return the preset's numbers as its YAML file holds them (not through the package)."""
    return yaml.safe_load((TIRES / f'{name}.yaml').read_text())['tire']


# -- issue 13, item 1: laws that vanish or leave the physical range -------------------------
def test_log_form_on_the_default_tire_is_refused_everywhere_a_set_is_built():
    """
    Eq 63 is 0 at and below its reference load; the default tire's lies above its range.

    C_alpha = -C_m (1 - exp(...)) with lambda = max(ln Fz - ln Fz_ref, 0) = 0 for every
    Fz <= Fz_ref: every lateral force of the range would be 0.
    """
    raw = _file_values('default')
    lo, hi = raw['load_range']
    ref = raw['cornering_stiffness']['reference_load']
    assert raw['cornering_stiffness']['form'] == 'ratio' and ref > hi  # the trap's premise
    tire = load_preset('default')
    raw['cornering_stiffness']['form'] = 'log'
    for build in (lambda: tire.replace({'cornering_stiffness.form': 'log'}),
                  lambda: TireParameters.from_dict(raw),
                  lambda: TireParameters.from_dict({'tire': raw})):
        with pytest.raises(ParameterError) as err:
            build()
        text = str(err.value)
        assert err.value.name.startswith('tire.cornering_stiffness'), text
        assert 'C_alpha = 0' in text or 'no cornering stiffness' in text, text
        # the load where it vanishes and the parameters involved
        assert f'{lo:.0f}' in text and f'{hi:.0f}' in text, text
        assert 'reference_load' in text and 'log' in text, text


def test_log_form_below_the_range_is_accepted_and_stiff_everywhere():
    tire = load_preset('default')
    ok = tire.replace({'cornering_stiffness.form': 'log',
                       'cornering_stiffness.reference_load': 0.5 * tire.load_range[0]})
    fz = np.geomspace(*tire.load_range, 20)
    out = evaluate(ok, 0.0, 0.01, 0.0, fz)
    assert (np.abs(out.fy) > 0).all()


def test_a_friction_law_that_vanishes_in_the_range_is_refused():
    # eq 59: mu = mu0 (Fz/Fz0)^(eta2 + eta1 ln(Fz/Fz0)); eta2 = -10 at Fz = 5 Fz0 gives
    # mu0 * 5^-10 ~ 1e-7: no road tire
    tire = load_preset('default')
    with pytest.raises(ParameterError) as err:
        tire.replace({'friction.y.eta2': -10.0, 'friction.y.eta1': 0.0})
    assert err.value.name == 'tire.friction.y' and 'peak friction' in str(err.value)


def test_a_decay_that_makes_sliding_friction_negative_is_refused():
    tire = load_preset('default')
    with pytest.raises(ParameterError) as err:
        tire.replace({'friction.x.decay': [0.0, 0.0, -2.0]})   # D = -2: mu_s = 3 mu_p
    assert err.value.name == 'tire.friction.x.decay' and 'D = -2' in str(err.value)


def _decay(values, d, fz):
    d1, d2, d3 = values['friction'][d]['decay']
    return (d1 * fz + d2) * fz + d3


@pytest.mark.parametrize('name', list_presets())
def test_published_decays_above_one_are_warned_about(name):
    """Eq 60, D = d1 Fz^2 + d2 Fz + d3, from the file: a warning exactly where D > 1."""
    raw = _file_values(name)
    fz = np.geomspace(max(raw['load_range'][0], 1e-3 * raw['load_range'][1]),
                      raw['load_range'][1], 2000)
    tire = load_preset(name)
    for d in ('x', 'y'):
        above = (_decay(raw, d, fz) > 1.0).any()
        warned = [w for w in tire.warnings if w.startswith(f'tire.friction.{d}.decay')]
        assert bool(warned) == above, (name, d, tire.warnings)


def test_the_continental_decay_warning_names_its_loads():
    raw = _file_values('continental_p265_70r17')
    tested = 3001.0 * 4.4482216152605          # the published fz_max [N]
    assert _decay(raw, 'x', tested) > 1.0      # the published set does this at its top
    preset = load_preset('continental_p265_70r17')
    assert not [w for w in preset.warnings if 'decay' in w]   # its range ends before
    full = preset.replace({'load_range': [preset.load_range[0], tested]})
    (warning,) = [w for w in full.warnings if 'friction.x.decay' in w]
    assert 'D = ' in warning and 'Fz = ' in warning


def test_a_trail_that_turns_negative_in_the_range_is_warned_about():
    # t_z = tz1 Fz^2 + tz2 Fz is 0 at Fz = -tz2/tz1 = 5816 N, negative above it
    tire = load_preset('default')
    tz2 = tire['aligning_moment.trail'][1]
    moved = tire.replace({'aligning_moment.trail': [-tz2 / 5816.0, tz2]})
    assert any(w.startswith('tire.aligning_moment.trail') and 't_z < 0' in w
               for w in moved.warnings), moved.warnings


def test_a_camber_stiffness_that_turns_negative_is_warned_about():
    # C_gamma = (cg2 Fz + cg1) Fz is 0 at Fz = -cg1/cg2 = 5000 N
    tire = load_preset('default')
    cg1 = tire['camber.stiffness'][0]
    moved = tire.replace({'camber.stiffness': [cg1, -cg1 / 5000.0]})
    assert any(w.startswith('tire.camber.stiffness') for w in moved.warnings), moved.warnings


# -- issue 13, item 7: a tire file in the wrong unit ---------------------------------------
def _write(tmp_path, raw, name='tire.yaml'):
    path = tmp_path / name
    path.write_text(yaml.safe_dump({'tire': raw}))
    return path


def test_a_load_range_in_kn_is_refused_with_the_unit_it_looks_like(tmp_path):
    raw = _file_values('default')
    raw['load_range'] = [1.06, 10.24]
    with pytest.raises(ParameterError) as err:
        TireParameters.from_yaml(_write(tmp_path, raw))
    assert err.value.name == 'tire.load_range' and 'kN' in str(err.value)


def test_a_whole_file_in_kn_is_refused(tmp_path):
    raw = _file_values('default')
    raw['load_range'] = [v / 1e3 for v in raw['load_range']]
    for key in ('nominal_load', 'load_floor'):
        raw['friction'][key] /= 1e3
    raw['cornering_stiffness']['reference_load'] /= 1e3
    raw['longitudinal_stiffness']['reference_load'] /= 1e3
    with pytest.raises(ParameterError, match='kN'):
        TireParameters.from_yaml(_write(tmp_path, raw))


def test_a_stiffness_in_kn_per_rad_is_refused_with_its_hint():
    tire = load_preset('default')
    with pytest.raises(ParameterError) as err:   # 71 kN/rad written as 71.4
        tire.replace({'cornering_stiffness.saturation':
                      tire['cornering_stiffness.saturation'] / 1e3})
    assert err.value.name == 'tire.cornering_stiffness' and 'kN' in str(err.value)


def test_a_trail_in_mm_is_refused_with_its_hint():
    tire = load_preset('default')
    tz1, tz2 = tire['aligning_moment.trail']
    with pytest.raises(ParameterError) as err:    # 60 mm written as 60 (m)
        tire.replace({'aligning_moment.trail': [tz1 * 1e3, tz2 * 1e3]})
    assert err.value.name == 'tire.aligning_moment.trail' and 'mm' in str(err.value)


# -- issue 14, items 8 and 12: files that are no parameter file -----------------------------
def _bomb(levels=9, width=9):
    lines = ['a0: &a0 [x, x, x, x, x, x, x, x, x]']
    for i in range(1, levels):
        refs = ', '.join([f'*a{i - 1}'] * width)
        lines.append(f'a{i}: &a{i} [{refs}]')
    lines.append(f'tire: *a{levels - 1}')
    return '\n'.join(lines) + '\n'


HOSTILE = {
    'binary': lambda: bytes(range(256)) * 8,
    'utf16': lambda: (TIRES / 'default.yaml').read_text().encode('utf-16'),
    'latin1': lambda: '# r\xe9glage\n'.encode('latin-1') + (TIRES / 'default.yaml').read_bytes(),
    'deeply_nested': lambda: ('tire: ' + '[' * 5000 + ']' * 5000 + '\n').encode(),
    'deeply_nested_mappings': lambda: ('tire:\n' + ''.join(
        ' ' * i + f'k{i}:\n' for i in range(1, 400)) + ' ' * 400 + 'x: 1\n').encode(),
    'alias_bomb': lambda: _bomb().encode(),
    'oversized': lambda: (TIRES / 'default.yaml').read_bytes() + b'#' * 30_000_000 + b'\n',
    'not_yaml': lambda: b'tire: [unclosed\n',
    'a_list': lambda: b'- 1\n- 2\n',
}


@pytest.mark.parametrize('kind', sorted(HOSTILE))
def test_hostile_tire_files_are_refused_in_one_line(tmp_path, kind):
    path = tmp_path / 'tire.yaml'
    path.write_bytes(HOSTILE[kind]())
    with pytest.raises(ParameterError) as err:
        TireParameters.from_yaml(path)
    text = str(err.value)
    assert '\n' not in text and str(path) in text, text
    assert len(text) < 400, text


def test_a_tire_file_with_a_utf8_bom_is_read(tmp_path):
    path = tmp_path / 'bom.yaml'
    path.write_bytes(b'\xef\xbb\xbf' + (TIRES / 'default.yaml').read_bytes())
    assert TireParameters.from_yaml(path) == load_preset('default')


# -- issue 14, items 4, 12 and 13: evaluate ----------------------------------------------
def test_numpy_scalars_give_python_floats():
    """The README promises floats for scalar inputs; float32 and int64 are scalars too."""
    tire = load_preset('default')
    for kind in (np.float32, np.float64, np.int64, np.float16):
        out = evaluate(tire, kind(0), kind(0.05) if kind is not np.int64 else kind(0),
                       kind(0), kind(4000))
        for name in out._fields:
            value = getattr(out, name)
            if name in ('clamped', 'above_load_range'):
                assert type(value) is bool, (kind, name, type(value))
            else:
                assert type(value) is float, (kind, name, type(value))
    # the same numbers as the plain floats (float32(0.05) is not 0.05: compare at it)
    a = evaluate(tire, np.float32(0.02), np.float32(0.05), np.float32(0.0), np.float32(4000))
    b = evaluate(tire, float(np.float32(0.02)), float(np.float32(0.05)), 0.0, 4000.0)
    assert a == b


def test_an_integer_beyond_any_double_is_the_infinity_it_rounds_to():
    """IEEE rounding of 10**400 overflows to inf: the answer is the one for inf, no raise."""
    tire = load_preset('default')
    for i in range(4):
        args = [0.01, 0.02, 0.0, 4000.0]
        huge, inf = list(args), list(args)
        huge[i], inf[i] = 10 ** 400, math.inf
        a, b = evaluate(tire, *huge), evaluate(tire, *inf)
        for x, y in zip(a, b):
            assert x == y or (math.isnan(x) and math.isnan(y)), (i, a, b)


@pytest.mark.parametrize('kwargs, name', [
    ({'road_friction_scale': 1e308}, 'road_friction_scale'),
    ({'road_friction_scale': math.inf}, 'road_friction_scale'),
    ({'road_friction_scale': 0.0}, 'road_friction_scale'),
    ({'road_friction_scale': math.nan}, 'road_friction_scale'),
    ({'pressure': 1e300}, 'pressure'),
    ({'pressure': -1.0}, 'pressure'),
    ({'temperature': 1e300}, 'temperature'),
    ({'speed': 1e300}, 'speed'),
])
def test_an_operating_point_beyond_physics_is_refused(kwargs, name):
    with pytest.raises(ParameterError) as err:
        evaluate(load_preset('default'), 0.1, 0.1, 0.0, 4000.0, **kwargs)
    assert err.value.name == name


@pytest.mark.parametrize('changes', [
    # the values of issue 14, item 4 that gave NaN or a ZeroDivisionError
    {'longitudinal_stiffness.reference': 1e308},
    {'aligning_moment.trail': [1e300, 0.0]},
    {'overturning_moment.arm': [1e300, 0.0, 0.0]},
    {'aligning_moment.m1': 1e-300},
    {'aligning_moment.m0': 1e-300},
    {'cornering_stiffness.saturation': 1e308},
    {'friction.x.peak': 1e300},
    {'operating_point.speed.friction': 1e300},
])
def test_the_values_that_gave_nan_are_refused_naming_them(changes):
    (name,) = changes
    with pytest.raises(ParameterError) as err:
        load_preset('default').replace(changes)
    assert err.value.name.startswith('tire.' + name.rsplit('.', 1)[0]), str(err.value)


@pytest.mark.parametrize('kind', ['dev_zero', 'fifo', 'directory'])
def test_files_that_never_end_or_block_are_refused(tmp_path, kind):
    """A tire file that is /dev/zero or a FIFO: refused, not read forever (or blocked on)."""
    import os
    import subprocess
    import sys
    path = {'dev_zero': '/dev/zero', 'fifo': str(tmp_path / 'fifo'),
            'directory': str(tmp_path)}[kind]
    if kind == 'fifo':
        os.mkfifo(path)
    # in a child bounded in memory and time: reading /dev/zero would take all there is
    code = ('import resource, sys\n'
            'resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))\n'
            'from tire_model_ros import TireParameters, ParameterError\n'
            'try:\n'
            '    TireParameters.from_file(sys.argv[1])\n'
            'except ParameterError as exc:\n'
            '    print(exc)\n')
    res = subprocess.run([sys.executable, '-c', code, path], capture_output=True, text=True,
                         timeout=60)
    assert res.returncode == 0 and res.stderr == '', res.stderr
    assert res.stdout.startswith(f"tire = '{path}': ") and len(res.stdout.splitlines()) == 1
