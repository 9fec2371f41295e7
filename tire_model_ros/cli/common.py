"""What the verbs of ``tire-model`` share: slip ranges, tire arguments, output files."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
import math
import os
from pathlib import Path
import re
import sys

import numpy as np
import yaml

from ..core.files import write_atomically
from ..core.parameters import TireParameters
from ..core.presets import load_tire

#: Most values one range may give.
MAX_RANGE_POINTS = 100_000
RANGE_HELP = 'a value, a comma list (1,2,3) or start:stop:step with stop included'
#: What a tire argument may be.
TIRE_HELP = 'a parameter file (YAML), a Magic Formula .tir file or a preset name'


def range_help(example: str) -> str:
    """Return :data:`RANGE_HELP` with an example range of the option's own quantity."""
    return f'{RANGE_HELP} ({example})'


_NUMBER = re.compile(r'-[0-9.]')


def parse_range(text: str) -> np.ndarray:
    """``'a:b:s'`` (b included) or ``'x,y,z'`` or ``'x'`` as a float array."""
    try:
        if ':' in text:
            parts = [float(p) for p in text.split(':')]
            if len(parts) != 3 or not all(map(math.isfinite, parts)):
                raise ValueError
            start, stop, step = parts
            if step <= 0:
                raise argparse.ArgumentTypeError(f'{text!r}: the step must be > 0')
            count = int(math.floor((stop - start) / step + 1e-9)) + 1
            if count < 1:
                raise argparse.ArgumentTypeError(f'{text!r}: stop is below start')
            if count > MAX_RANGE_POINTS:
                raise argparse.ArgumentTypeError(
                    f'{text!r}: {count} values; at most {MAX_RANGE_POINTS}')
            return start + step * np.arange(count)
        values = np.array([float(p) for p in text.split(',')])
        if not np.all(np.isfinite(values)):
            raise ValueError
        if values.size > MAX_RANGE_POINTS:
            raise argparse.ArgumentTypeError(f'{values.size} values; at most '
                                             f'{MAX_RANGE_POINTS}')
        return values
    except (ValueError, OverflowError):
        raise argparse.ArgumentTypeError(
            f'{text!r}: expected start:stop:step (step > 0) or a comma list of finite '
            'numbers') from None


def join_negative_values(argv: Sequence[str], options: Sequence[str]) -> list[str]:
    """
    Let range options take values that start with a minus: ``--kappa -0.2:0.2:0.05``.

    argparse reads ``-0.2:0.2:0.05`` as an option; joined as ``--kappa=-0.2:0.2:0.05`` it is
    the option's value, as the user meant.
    """
    out: list[str] = []
    args = list(argv)
    i = 0
    while i < len(args):
        arg = args[i]
        if arg in options and i + 1 < len(args) and _NUMBER.match(args[i + 1]):
            out.append(f'{arg}={args[i + 1]}')
            i += 2
            continue
        out.append(arg)
        i += 1
    return out


def add_fit_options(parser: argparse.ArgumentParser) -> None:
    """Add the identification's options, ``--form`` and ``--refine``/``--no-refine``."""
    parser.add_argument('--form', choices=('log', 'ratio', 'auto'), default='auto',
                        help='cornering-stiffness law: log (eq 63), ratio (2007) or auto '
                        '(the better of both)')
    refine = parser.add_mutually_exclusive_group()
    refine.add_argument('--refine', action='store_true', default=None,
                        help='require the global refinement (scipy); without either option '
                        'it runs if scipy is installed')
    refine.add_argument('--no-refine', dest='refine', action='store_false',
                        help='skip it: per-load least squares and load-law fits only')


def tire_argument(spec: str, warn: bool = True) -> TireParameters:
    """
    Load a tire named on the command line: a parameter file or a preset name.

    With ``warn`` (every command but ``eval --describe``, which prints them itself) the
    set's warnings go to stderr, one ``tire-model: SPEC: warning: ...`` line each: what
    the reader tolerated or defaulted reaches the user of any command.
    """
    params = load_tire(spec)
    if warn:
        for line in params.warnings:
            print(f'tire-model: {spec}: warning: {line}', file=sys.stderr)
    return params


class OutputError(ValueError):
    """An output would destroy an input or another output, or exists without --force."""


def check_outputs(outputs: dict[str, str | None], inputs: dict[str, str | None],
                  force: bool) -> None:
    """
    Refuse outputs that would overwrite an input, each other, or (without force) a file.

    ``outputs`` and ``inputs`` map option names (``-o``, ``--report``, ``data``) to paths.
    """
    def same(a: str, b: str) -> bool:
        pa, pb = Path(a), Path(b)
        try:
            return pa.exists() and pb.exists() and os.path.samefile(pa, pb)
        except OSError:
            return False

    seen: dict[Path, str] = {}
    for name, path in outputs.items():
        if path is None:
            continue
        resolved = Path(path).resolve()
        if resolved in seen:
            raise OutputError(f'{name} {path}: the same file as {seen[resolved]}')
        seen[resolved] = name
        for other, source in inputs.items():
            if source is not None and (resolved == Path(source).resolve()
                                       or same(path, source)):
                raise OutputError(f'{name} {path}: is the input {other}; it would be '
                                  'overwritten')
        if Path(path).is_dir():
            raise OutputError(f'{name} {path}: is a directory; give a file name')
        parent = Path(path).parent
        if not parent.is_dir():   # said before any computation, naming the output
            raise OutputError(f'{name} {path}: the directory {parent} does not exist')
        if not os.access(parent, os.W_OK | os.X_OK):
            raise OutputError(f'{name} {path}: the directory {parent} is not writable')
        if Path(path).exists() and not force:
            raise OutputError(f'{name} {path}: exists; pass --force to overwrite it')


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """
    Help that shows each option's default once (and keeps the description's line breaks).

    A help text that says its default itself keeps its own words; flags (``--force``,
    ``--no-refine``) and options with no default show none: the value argparse stores
    for a flag is not the behaviour without it.
    """

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ''
        if (action.default is None or 'default' in text
                or isinstance(action, (argparse._StoreConstAction,
                                       argparse.BooleanOptionalAction))):
            return text
        return super()._get_help_string(action)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return ''.join(indent + line for line in text.splitlines(keepends=True))


def write_parameter_file(params: TireParameters, output: str, report: str | None,
                         report_text: str) -> None:
    """
    Write ``params`` as a YAML tire file to ``output`` and ``report_text`` to ``report``.

    The text is loaded back and validated before anything is written, so that the file
    loads as the node will load it; each file is written atomically.
    """
    text = params.to_yaml()
    TireParameters.from_dict(yaml.safe_load(text)['tire'])
    write_atomically(output, text)
    if report:
        write_atomically(report, report_text)
