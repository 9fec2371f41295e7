"""One wheel of a served set: its latest load, its counters and its diagnostic report."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
import re
import string
from typing import Any

from ..core.conventions import SIDES
from ..core.errors import ParameterError
from ..transient.relaxation import carcass_source

_NAME = re.compile(r'[A-Za-z_][A-Za-z0-9_]*')
#: What each wheel counts; diagnostics report them.
COUNTERS = ('kinematics_in', 'states_in', 'loads_in', 'wrenches_out', 'rejected', 'clamped',
            'stale', 'no_load', 'airborne', 'above_load_range')


@dataclass
class WheelChannel:
    """One wheel: its latest load and its counters (totals and since the last report)."""

    name: str
    side: str
    frame_id: str
    load: float = 0.0
    load_stamp_ns: int | None = None
    kinematics_stamp_ns: int | None = None
    totals: dict[str, int] = field(default_factory=lambda: dict.fromkeys(COUNTERS, 0))
    #: totals at the last report: the window is totals minus this (one increment a count)
    reported: dict[str, int] = field(default_factory=lambda: dict.fromkeys(COUNTERS, 0))
    compute_ns: int = 0
    last_problem: str = ''
    #: message stamp [ns] of the input that caused the last problem (None: never)
    last_problem_stamp_ns: int | None = None
    #: level of the last problem (ERROR for a rejection, else WARN)
    last_problem_level: str = 'OK'
    #: wrenches served when the last problem came: none since means it still stands
    served_at_problem: int = 0
    #: what the wheel's input topic carries: 'kinematics' (slips) or 'state'
    input_kind: str = 'kinematics'
    #: input state: the model inputs of the latest served state (a ModelInputs), or None
    last_inputs: Any = None
    #: input state: the turn slip phi [1/m] of the latest served state (None: not computed)
    last_turn_slip: float | None = None
    #: input state: the wheel's transient-slip stage (a TransientWheel), or None
    transient: Any = None
    #: input state: the first state's stamp [ns]; stamps go to the stage relative to it
    epoch_ns: int | None = None
    #: road.source topic: the latest road plane from W/road and its stamp [ns]
    road_plane: Any = None
    road_stamp_ns: int | None = None
    #: the latest served wheel for the markers: (position, wrench, stamp_ns) of a state,
    #: or (None, wrench, stamp_ns) of slips ((kappa, alpha, load) then in last_slips)
    last_served: Any = None
    last_slips: Any = None

    def count(self, key: str) -> None:
        """Add one to counter ``key``."""
        self.totals[key] += 1

    def problem(self, key: str, text: str, stamp_ns: int | None) -> None:
        """Count ``key`` and keep ``text`` as the last problem, with its message stamp."""
        self.totals[key] += 1
        self.last_problem = text
        self.last_problem_stamp_ns = stamp_ns
        self.last_problem_level = 'ERROR' if key == 'rejected' else 'WARN'
        self.served_at_problem = self.totals['wrenches_out']

    def load_age(self) -> float | None:
        """Age [s] of the latest load at the latest kinematics stamp; None if unknown."""
        if self.load_stamp_ns is None or self.kinematics_stamp_ns is None:
            return None
        return (self.kinematics_stamp_ns - self.load_stamp_ns) * 1e-9

    def report(self) -> tuple[str, str, dict[str, str]]:
        """
        Level (OK, WARN, ERROR), message and key values since the last report.

        ERROR if an input was rejected, WARN if a load was missing or stale or an input was
        clamped, else OK. Starts a new window.
        """
        w = {k: v - self.reported[k] for k, v in self.totals.items()}
        if w['rejected']:
            level = 'ERROR'
        elif w['stale'] or w['no_load'] or w['clamped']:
            level = 'WARN'
        else:
            level = 'OK'
        standing = (self.last_problem and self.totals['wrenches_out'] == self.served_at_problem)
        if level == 'OK' and not w['wrenches_out'] and standing:
            # traffic stopped after problems only: the last one still stands, at its level
            level = self.last_problem_level
            message = (f'no {self.input_kind} since the last report; last: '
                       f'{self.last_problem}')
        elif level == 'OK':
            if w['wrenches_out']:
                message = f"serving: {w['wrenches_out']} wrenches since the last report"
            elif self.totals['wrenches_out']:
                message = f'idle: no {self.input_kind} since the last report'
            else:
                message = f'waiting for {self.input_kind}'

        else:
            problems = ('rejected', 'stale', 'no_load', 'clamped')
            parts = [f"{w[k]} {k.replace('_', ' ')}" for k in problems if w[k]]
            message = ', '.join(parts) + f' since the last report; last: {self.last_problem}'
        age = self.load_age()
        served = self.totals['wrenches_out']
        values = {k: str(v) for k, v in self.totals.items()}
        values.update({
            'side': self.side,
            'frame_id': self.frame_id,
            'last_load_n': f'{self.load:.6g}' if self.load_stamp_ns is not None else 'none',
            'last_load_age_s': f'{age:.6f}' if age is not None else 'none',
            'compute_time_us': f'{self.compute_ns / served * 1e-3:.2f}' if served else 'none',
            'last_problem': self.last_problem or 'none',
            'last_problem_stamp_s': ('none' if self.last_problem_stamp_ns is None
                                     else f'{self.last_problem_stamp_ns * 1e-9:.9f}'),
        })
        i = self.last_inputs
        if i is not None:  # what the node computed from the latest served state
            values.update({
                'slip_ratio': f'{i.kappa:.6g}', 'slip_angle_rad': f'{i.alpha:.6g}',
                'inclination_rad': f'{i.inclination:.6g}', 'speed_mps': f'{i.speed:.6g}',
                'load_n': f'{i.fz:.6g}', 'deflection_m': f'{i.deflection:.6g}',
                'spin_rate_radps': f'{i.omega:.6g}',
                'effective_radius_m': f'{i.effective_radius:.6g}'})
        if self.last_turn_slip is not None:
            values['turn_slip_1pm'] = f'{self.last_turn_slip:.6g}'
        t = self.transient
        if t is not None and t.active:
            d = t.diagnostics
            values.update({'transient_u_m': f'{d.u:.6g}', 'transient_v_m': f'{d.v:.6g}',
                           'relaxation_length_kappa_m': f'{d.sigma_kappa:.6g}',
                           'relaxation_length_alpha_m': f'{d.sigma_alpha:.6g}',
                           'carcass_source': carcass_source(t.tire)})
        self.reported = dict(self.totals)
        return level, message, values


def make_channels(wheels: Sequence[str], sides: Sequence[str],
                  frame_id_template: str, node_name: str = '',
                  namespace: str = '', input_kind: str = 'kinematics') -> list[WheelChannel]:
    """Channels for ``wheels``; ParameterError naming the parameter if anything is off."""
    if not wheels:
        raise ParameterError('wheels', list(wheels), 'must name at least one wheel')
    if len(set(wheels)) != len(wheels):
        raise ParameterError('wheels', list(wheels), 'names must be unique')
    if len(sides) != len(wheels):
        raise ParameterError('wheel_sides', list(sides),
                             f'must have one entry per wheel ({len(wheels)})')
    for s in sides:
        if s not in SIDES:
            raise ParameterError('wheel_sides', list(sides),
                                 f'each must be one of {", ".join(SIDES)}')
    for w in wheels:
        if not _NAME.fullmatch(w):
            raise ParameterError('wheels', list(wheels),
                                 f'{w!r} is not a valid ROS name (letters, digits and '
                                 'underscores, not starting with a digit)')
    return [WheelChannel(w, s, format_frame_id(frame_id_template, w, node_name, namespace),
                         input_kind=input_kind)
            for w, s in zip(wheels, sides)]


def format_frame_id(template: str, wheel: str, node_name: str = '',
                    namespace: str = '') -> str:
    """
    Expand a frame-id template (ParameterError if invalid).

    ``{wheel}`` is the wheel's name, ``{node}`` the node's and ``{namespace}`` the node's
    namespace without its leading slash and followed by one (``'car1/'``), empty in the
    root namespace: ``'{namespace}{wheel}_tire'`` gives ``car1/front_left_tire``.
    """
    ns = namespace.strip('/')
    try:
        for _, name, spec, conversion in string.Formatter().parse(template):
            # no format spec or conversion: '{wheel:>2000000000}' would build 2 GB first
            if name is not None and (spec or conversion):
                raise ValueError(f'{{{name}}} takes no format spec or conversion')
        text = template.format(wheel=wheel, node=node_name, namespace=f'{ns}/' if ns else '')
    except Exception as exc:  # noqa: BLE001 - str.format raises many kinds
        raise ParameterError('frame_id_template', template,
                             'only {wheel}, {node} and {namespace} may be used '
                             f'({type(exc).__name__}: {exc})') from None
    if len(text) > 256 or any(c in text for c in '\x00\n'):
        raise ParameterError('frame_id_template', template,
                             'must give a frame id of at most 256 characters, one line')
    return text
