"""
What a new user reads in ``--help`` and sees when piping into ``head`` (issue 22, 2.5, 2.8).

Help texts state each default once, flags show none (``--no-refine`` is not "default:
True" when refinement runs by default), a range option's example is of its own quantity,
and every tire argument (the node's ``tire_file`` too) says that a ``.tir`` file works.
Every verb's output piped into a reader that has stopped reading ends without a traceback.
"""

from pathlib import Path
import re
import shutil
import subprocess
import sys

from conftest import ROOT
import pytest
from tire_model_ros.cli.main import build_parser
from tire_model_ros.serving.node_parameters import NODE_SCHEMA

BIN = Path(sys.executable).parent
DATA = ROOT / 'test' / 'data'
TIR = DATA / 'magic_formula' / 'tir' / 'PacejkaBook_Defaults.tir'


def _parser(*verb):
    parser = build_parser()
    for name in verb:
        parser = next(a for a in parser._subparsers._group_actions
                      if hasattr(a, 'choices')).choices[name]
    return parser


def help_text(*verb):
    """Return the help of ``tire-model VERB...`` as argparse formats it, on one line."""
    return re.sub(r'\s+', ' ', _parser(*verb).format_help())


def option_helps(*verb):
    """Return ``{option: its help as printed}`` of ``tire-model VERB...``."""
    parser = _parser(*verb)
    formatter = parser._get_formatter()
    return {(a.option_strings or [a.dest])[-1]: formatter._expand_help(a)
            for a in parser._actions if a.help}


VERBS = [('eval',), ('fit',), ('flat-track',), ('convert',), ('plot',), ('curves',),
         ('bag', 'replay'), ('bag', 'compare'), ('bag', 'scenario'), ('bag', 'play'),
         ('bag', 'record')]


@pytest.mark.parametrize('verb', VERBS, ids=['-'.join(v) for v in VERBS])
def test_each_default_is_said_once_and_flags_say_none(verb):
    for option, text in option_helps(*verb).items():
        assert text.count('(default:') <= 1, (option, text)
        for flag_value in ('None', 'False', 'True'):
            assert f'(default: {flag_value})' not in text, (option, text)


def test_the_fit_options_say_what_happens_without_them():
    for verb in ('fit', 'convert'):
        text = help_text(verb)
        refine = text[text.index('--no-refine'):]
        assert 'it runs if scipy is installed' in text
        assert 'default: True' not in refine and 'default: None' not in refine, text


def test_a_range_example_is_of_the_options_quantity():
    helps = option_helps('eval')
    assert '-0.2:0.2' not in helps['--fz'] and '2000:8000:2000' in helps['--fz'], helps
    assert '-0.2:0.2:0.05' in helps['--kappa']
    assert '-0.2:0.2' not in option_helps('plot')['--fz']


@pytest.mark.parametrize('verb', ['plot', 'curves', 'flat-track', 'convert', 'eval'])
def test_every_tire_argument_names_tir_files(verb):
    assert '.tir' in help_text(verb), verb


def test_the_node_tire_file_parameter_names_tir_files():
    field = next(f for f in NODE_SCHEMA if f.name == 'tire_file')
    assert '.tir' in field.description, field.description


def _closed_reader(argv, cwd):
    """Run ``argv`` with its stdout a pipe nobody reads any more (``| head`` once done)."""
    proc = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()
    _, err = proc.communicate(timeout=300)
    return proc.returncode, err.decode()


@pytest.fixture(scope='module')
def scratch(tmp_path_factory):
    d = tmp_path_factory.mktemp('pipes')
    exe = shutil.which('tire-model', path=str(BIN))
    subprocess.run([exe, 'flat-track', 'default', '-o', str(d / 'ft.csv'), '--levels', '3'],
                   check=True, capture_output=True, timeout=120)
    return d


PIPED = {
    'help': ['--help'],
    'eval': ['eval', '--fz', '2000:8000:10', '--alpha-deg=-12:12:1'],
    'eval-describe': ['eval', '--tire', str(TIR), '--describe'],
    'compare': ['bag', 'compare', str(DATA / 'step_steer.golden'),
                str(DATA / 'step_steer.golden')],
    'scenario': ['bag', 'scenario', 'step_steer', '{d}/sc'],
    'replay': ['bag', 'replay', str(DATA / 'step_steer.input'), '{d}/rp'],
    'curves': ['curves', 'default', '-o', '{d}/c.csv'],
    'flat-track': ['flat-track', 'default', '-o', '{d}/f.csv', '--levels', '3'],
    'fit': ['fit', '{d}/ft.csv', '-o', '{d}/fit.yaml', '--no-refine'],
}


@pytest.mark.parametrize('name', sorted(PIPED))
def test_output_piped_into_a_reader_that_stopped_ends_without_a_traceback(scratch, name):
    exe = shutil.which('tire-model', path=str(BIN))
    argv = [exe, *(a.format(d=scratch) for a in PIPED[name])]
    rc, err = _closed_reader(argv, scratch)
    assert 'Traceback' not in err and 'BrokenPipe' not in err, err
    assert rc in (0, 141), (rc, err)
