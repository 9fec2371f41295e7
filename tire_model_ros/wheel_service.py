"""Per-wheel serving logic of the tire node, free of ROS.

The node (``node.py``) and the offline bag replay call the same code, so a replay computes
exactly what the node publishes. For each wheel a :class:`WheelChannel` keeps the latest
normal load and the counters that diagnostics report. A :class:`ServiceConfig` is
immutable: a reconfiguration replaces it in one assignment, so a message is always served
with one complete configuration, never half of one.

Rules, message by message:

* a load message with a non-finite ``force.z`` is rejected and the previous load stays;
* a kinematics message with a non-finite slip or inclination is rejected: no wrench;
* before the first load, or with a load older than ``max_load_age`` seconds of
  message-stamp time (kinematics stamp minus load stamp; 0 disables the check), no wrench;
* otherwise one wrench is computed with the core model. A load <= 0 gives a zero wrench
  (wheel in the air), and out-of-domain slips are clipped by the core's rule and counted.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
import math
import time

from . import conventions
from .parameters import TireParameters
from .point import point

#: Outcomes of one kinematics message.
SERVED, REJECTED, NO_LOAD, STALE = 'served', 'rejected', 'no_load', 'stale'
SIDES = ('left', 'right')


def _is_number(value: object) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value))


@dataclass(frozen=True)
class ServiceConfig:
    """Everything that determines the output, swapped atomically on reconfiguration.

    ``pressure`` [Pa] and ``temperature`` [K] are the operating point of eq 1-2; 0 means
    the tire's reference point (no correction). ``max_load_age`` is in seconds.
    """

    params: TireParameters
    convention: str = 'iso'
    max_load_age: float = 0.1
    road_friction_scale: float = 1.0
    pressure: float = 0.0
    temperature: float = 0.0

    def __post_init__(self) -> None:
        # The one place these settings are checked (the node and the replay build here).
        if self.convention not in conventions.CONVENTIONS:
            raise ValueError(f'axis_convention = {self.convention!r}: must be one of '
                             f'{list(conventions.CONVENTIONS)}')
        for name, value in (('max_load_age', self.max_load_age), ('pressure', self.pressure),
                            ('temperature', self.temperature)):
            if not (_is_number(value) and value >= 0.0):
                raise ValueError(f'{name} = {value!r}: must be a finite number >= 0')
        r = self.road_friction_scale
        if not (_is_number(r) and 0.0 < r <= 10.0):
            raise ValueError(f'road_friction_scale = {r!r}: must satisfy 0 < value <= 10')
        # Prepared once here, never per message: the tire's coefficients, the operating
        # point as evaluate() derives it, and the axis signs as the conventions module
        # gives them (its mappings are sign flips, read off by passing ones).
        co = self.params.compiled()
        offsets = co.offsets(self.pressure or None, None, self.temperature or None)
        in_signs = conventions.slips_to_sae(self.convention, 1.0, 1.0, 1.0)
        force, torque = conventions.wrench_from_sae(self.convention, 1.0, 1.0, 1.0, 1.0,
                                                    1.0, 1.0)
        object.__setattr__(self, '_hot', (co.point, float(r), *offsets, *in_signs, *force,
                                          *torque))
        object.__setattr__(self, '_age_ns', int(round(self.max_load_age * 1e9)))

    @property
    def max_load_age_ns(self) -> int:
        """The staleness limit in nanoseconds (0: no check)."""
        return self._age_ns

    def with_changes(self, **changes: object) -> ServiceConfig:
        """Return a validated copy with ``changes`` applied (ValueError if invalid)."""
        return replace(self, **changes)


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

    def count(self, key: str) -> None:
        """Add one to counter ``key``."""
        self.totals[key] += 1

    def load_age(self) -> float | None:
        """Age [s] of the latest load at the latest kinematics stamp; None if unknown."""
        if self.load_stamp_ns is None or self.kinematics_stamp_ns is None:
            return None
        return (self.kinematics_stamp_ns - self.load_stamp_ns) * 1e-9

    def report(self) -> tuple[str, str, dict[str, str]]:
        """Level (OK, WARN, ERROR), message and key values since the last report.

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
        if level == 'OK':
            message = (f"serving: {w['wrenches_out']} wrenches since the last report"
                       if w['kinematics_in'] else 'waiting for kinematics')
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
        })
        self.reported = dict(self.totals)
        return level, message, values


COUNTERS = ('kinematics_in', 'loads_in', 'wrenches_out', 'rejected', 'clamped', 'stale',
            'no_load', 'airborne', 'above_load_range')


def default_sides(wheels: Sequence[str]) -> list[str]:
    """Sides guessed from wheel names (``front_left`` is left); ValueError if ambiguous."""
    sides = []
    for w in wheels:
        low = w.lower()
        is_left, is_right = 'left' in low, 'right' in low
        if is_left == is_right:
            raise ValueError(f"wheel_sides: cannot tell the side of wheel '{w}' from its "
                             "name; give wheel_sides (left/right per wheel)")
        sides.append('left' if is_left else 'right')
    return sides


def make_channels(wheels: Sequence[str], sides: Sequence[str],
                  frame_id_template: str, node_name: str = '') -> list[WheelChannel]:
    """Channels for ``wheels``; ValueError naming the parameter if anything is off."""
    if not wheels:
        raise ValueError('wheels = []: must name at least one wheel')
    if len(set(wheels)) != len(wheels):
        raise ValueError(f'wheels = {list(wheels)}: names must be unique')
    if len(sides) != len(wheels):
        raise ValueError(f'wheel_sides = {list(sides)}: must have one entry per wheel '
                         f'({len(wheels)})')
    for s in sides:
        if s not in SIDES:
            raise ValueError(f"wheel_sides = {list(sides)}: each must be 'left' or 'right'")
    return [WheelChannel(w, s, format_frame_id(frame_id_template, w, node_name))
            for w, s in zip(wheels, sides)]


def format_frame_id(template: str, wheel: str, node_name: str = '') -> str:
    """Expand ``{wheel}`` and ``{node}`` in a frame-id template (ValueError if invalid)."""
    try:
        return template.format(wheel=wheel, node=node_name)
    except (KeyError, IndexError, ValueError) as exc:
        raise ValueError(f'frame_id_template = {template!r}: only {{wheel}} and {{node}} '
                         f'may be used ({exc})') from None


class WheelService:
    """Serve wrenches for a set of wheels that share one tire and one configuration."""

    def __init__(self, config: ServiceConfig, channels: Sequence[WheelChannel]) -> None:
        self.config = config
        self.channels = {ch.name: ch for ch in channels}

    def on_load(self, ch: WheelChannel, stamp_ns: int, fz: float) -> bool:
        """Take a normal-load message; returns False (and counts it) if rejected."""
        ch.totals['loads_in'] += 1
        if not math.isfinite(fz):
            ch.count('rejected')
            ch.last_problem = f'load rejected: force.z = {fz!r} is not finite'
            return False
        ch.load, ch.load_stamp_ns = fz, stamp_ns
        return True

    def on_undecodable(self, ch: WheelChannel, kind: str, reason: str) -> None:
        """Count an input message of ``kind`` (kinematics or load) that could not be read.

        It counts as received and rejected; a previous load stays in force.
        """
        ch.count('kinematics_in' if kind == 'kinematics' else 'loads_in')
        ch.count('rejected')
        ch.last_problem = f'{kind} rejected: {reason}'

    def on_kinematics(self, ch: WheelChannel, stamp_ns: int, kappa: float, alpha: float,
                      gamma: float) -> tuple[str, tuple[float, ...] | None]:
        """Serve one kinematics message (slips in the configured convention).

        Returns the outcome and, when served, ``(fx, fy, fz, mx, my, mz)`` in the
        configured convention.
        """
        ch.totals['kinematics_in'] += 1
        ch.kinematics_stamp_ns = stamp_ns
        if not (math.isfinite(kappa) and math.isfinite(alpha) and math.isfinite(gamma)):
            ch.count('rejected')
            ch.last_problem = (f'kinematics rejected: non-finite input (kappa={kappa!r}, '
                               f'alpha={alpha!r}, gamma={gamma!r})')
            return REJECTED, None
        if ch.load_stamp_ns is None:
            ch.count('no_load')
            ch.last_problem = 'no load received yet'
            return NO_LOAD, None
        cfg = self.config
        limit = cfg.max_load_age_ns
        if limit and stamp_ns - ch.load_stamp_ns > limit:
            ch.count('stale')
            ch.last_problem = (f'load stale: {(stamp_ns - ch.load_stamp_ns) * 1e-9:.3f} s old '
                               f'> max_load_age {cfg.max_load_age:g} s')
            return STALE, None
        t0 = time.perf_counter_ns()
        wrench = self.compute(cfg, kappa, alpha, gamma, ch.load, ch)
        ch.compute_ns += time.perf_counter_ns() - t0
        ch.totals['wrenches_out'] += 1
        return SERVED, wrench

    @staticmethod
    def compute(cfg: ServiceConfig, kappa: float, alpha: float, gamma: float, load: float,
                ch: WheelChannel | None = None) -> tuple[float, ...]:
        """Compute the wrench ``(fx, fy, fz, mx, my, mz)`` in ``cfg.convention``.

        Exactly ``evaluate()`` on the slips converted to SAE axes, then
        ``conventions.wrench_from_sae``, written out as the core's scalar path
        (:func:`tire_model_ros.point.point`) with everything that does not change from
        message to message prepared in the config: the per-message cost is what bounds
        the node's throughput.
        """
        (co, road, dp, du, dt, sk, sa, sg, s_fx, s_fy, s_fz, s_mx, s_my,
         s_mz) = cfg._hot
        r = point(co, sk * kappa, sa * alpha, sg * gamma, load, road, dp, du, dt)
        if ch is not None:
            if r[18]:
                ch.count('clamped')
                ch.last_problem = 'input outside the physical domain, clamped'
            if load <= 0.0:
                ch.count('airborne')
            if r[19]:
                ch.count('above_load_range')
        return (s_fx * r[0], s_fy * r[1], s_fz * r[2], s_mx * r[3], s_my * r[4],
                s_mz * r[5])
