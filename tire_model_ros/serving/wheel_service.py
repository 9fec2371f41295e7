"""
Per-wheel serving logic of the tire node, free of ROS.

The node (:mod:`tire_model_ros.ros.node`) and the offline bag replay call the same code,
so a replay computes exactly what the node publishes. For each wheel a
:class:`.channels.WheelChannel` keeps the latest normal load and the counters that
diagnostics report; the :class:`.service_config.ServiceConfig` says how wrenches are
computed.

Rules, message by message:

* a load message with a non-finite ``force.z`` is rejected and the previous load stays;
* a kinematics message with a non-finite slip or inclination is rejected: no wrench;
* before the first load, or with a load further than ``max_load_age`` seconds of
  message-stamp time from the kinematics stamp (older, or from the future; 0 disables the
  check), no wrench;
* otherwise one wrench is computed with the core model, at the inclination plus the
  tire's conicity on a left wheel (minus on a right one: the conicity mirrors; see
  :func:`tire_model_ros.core.wheels.model_inclination`). A load <= 0 gives a zero wrench
  (wheel in the air), and out-of-domain slips are clipped by the core's rule and counted.

With ``input: state`` a wheel's state message (:meth:`WheelService.on_state`) takes the
place of its kinematics:

* the state is turned into the model's inputs by the side's
  :class:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter` (contact frame,
  inclination, slips by the low-speed rule, deflection); a state it cannot use (a
  non-finite field, a quaternion norm out of range, a wheel lying flat on the road) is
  rejected, with the adapter's reason;
* the load comes from the deflection (``load_source: deflection``; airborne, delta <= 0,
  gives a zero wrench) or from ``W/load`` under the rules above (``load_source: topic``;
  the topic's load is used as given, the engine knows the contact);
* with a tire that has transient slip (``tire.transient.*`` carcass stiffnesses), the
  wheel's :class:`~tire_model_ros.transient.wheel_stage.TransientWheel` integrates its
  contact-point deflections to the state's stamp and the model sees the transient slips
  (the stream rules of :mod:`tire_model_ros.transient.relaxation`: a stamp that goes back is
  held, a gap re-initialises); a rejected, stale or load-less state does not step it;
* with ``turn_slip`` on and a model that has it, the turn slip phi = psi_dot / V_c from
  the state's yaw rate (:mod:`tire_model_ros.wheel.turn_slip`, bounded below the
  slip-speed floor) goes to the model, and its spin moment into the wrench;
* the model's result becomes the wrench at the wheel centre, in the wheel (link) or the
  world frame (``wrench_frame``), rolling resistance included; a wrench that is not
  finite (a state of absurd magnitude) is rejected, never published.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
import math
from math import isfinite
import time
from typing import Any

from .channels import WheelChannel
from .road_channel import road_refused
from .service_config import ServiceConfig, Wrench
from ..wheel.kinematics import KinematicsError
from ..wheel.turn_slip import model_turn_slip, turn_slip, yaw_rate

#: Outcomes of one kinematics message.
SERVED, REJECTED, NO_LOAD, STALE = 'served', 'rejected', 'no_load', 'stale'
#: Longest frame id a state may carry [characters] (as the node's frame_id_template).
MAX_FRAME_ID = 256
#: The wrench's frame for ``wrench_frame: world`` when a state names no header.frame_id.
DEFAULT_WORLD_FRAME = 'odom'


class WheelService:
    """Serve wrenches for a set of wheels that share one tire and one configuration."""

    def __init__(self, config: ServiceConfig, channels: Sequence[WheelChannel],
                 settings: Mapping[str, Any] | None = None, node_name: str = '',
                 namespace: str = '') -> None:
        self.config = config
        self.channels = {ch.name: ch for ch in channels}
        #: the node parameters the service was built from (checked, defaults filled in)
        self.settings = dict(settings or {})
        self.node_name = node_name
        self.namespace = namespace
        #: the last runtime change of note (a new base tire), for the diagnostics
        self.last_change = ''

    def note(self, text: str) -> None:
        """Record a change of note for the diagnostics."""
        self.last_change = text

    def on_load(self, ch: WheelChannel, stamp_ns: int, fz: float) -> bool:
        """Take a normal-load message; returns False (and counts it) if rejected."""
        ch.totals['loads_in'] += 1
        if not math.isfinite(fz):
            ch.problem('rejected', f'load rejected: force.z = {fz!r} is not finite',
                       stamp_ns)
            return False
        ch.load, ch.load_stamp_ns = fz, stamp_ns
        return True

    def on_undecodable(self, ch: WheelChannel, kind: str, reason: str) -> None:
        """
        Count an input message of ``kind`` (kinematics, state or load) that could not be read.

        It counts as received and rejected; a previous load stays in force.
        """
        ch.count({'kinematics': 'kinematics_in', 'state': 'states_in'}.get(kind, 'loads_in'))
        ch.problem('rejected', f'{kind} rejected: {reason}', None)

    def _load_refused(self, ch: WheelChannel, stamp_ns: int, against: str) -> str | None:
        """
        Return NO_LOAD or STALE (recorded on ``ch``) if the wheel's load cannot serve.

        The load is stale beyond ``max_load_age`` on either side of the ``against``
        message's stamp (a load from the future is no more valid than an old one).
        """
        if ch.load_stamp_ns is None:
            ch.problem('no_load', 'no load received yet', stamp_ns)
            return NO_LOAD
        cfg = self.config
        limit = cfg.max_load_age_ns
        age = stamp_ns - ch.load_stamp_ns
        if limit and (age > limit or age < -limit):
            ch.problem('stale', (f'load stale: {age * 1e-9:.3f} s old' if age > 0 else
                                 f'load from the future: {-age * 1e-9:.3f} s ahead')
                       + f' of the {against} stamp, beyond max_load_age '
                       f'{cfg.max_load_age:g} s', stamp_ns)
            return STALE
        return None

    def on_kinematics(self, ch: WheelChannel, stamp_ns: int, kappa: float, alpha: float,
                      gamma: float) -> tuple[str, Wrench | None]:
        """
        Serve one kinematics message (slips in the configured convention).

        Returns the outcome and, when served, ``(fx, fy, fz, mx, my, mz)`` in the
        configured convention.
        """
        ch.totals['kinematics_in'] += 1
        ch.kinematics_stamp_ns = stamp_ns
        if not (math.isfinite(kappa) and math.isfinite(alpha) and math.isfinite(gamma)):
            ch.problem('rejected', f'kinematics rejected: non-finite input (kappa={kappa!r}, '
                       f'alpha={alpha!r}, gamma={gamma!r})', stamp_ns)
            return REJECTED, None
        refused = self._load_refused(ch, stamp_ns, 'kinematics')
        if refused is not None:
            return refused, None
        cfg = self.config
        t0 = time.perf_counter_ns()
        wrench = self.compute(cfg, kappa, alpha, gamma + cfg.conicity_gamma[ch.side], ch.load,
                              ch, stamp_ns)
        ch.compute_ns += time.perf_counter_ns() - t0
        ch.last_served, ch.last_slips = (None, wrench, stamp_ns), (kappa, alpha, ch.load)
        ch.totals['wrenches_out'] += 1
        return SERVED, wrench

    def on_state(self, ch: WheelChannel, stamp_ns: int, position: Sequence[float],
                 orientation: Sequence[float], linear: Sequence[float],
                 angular: Sequence[float]) -> tuple[str, Wrench | None]:
        """
        Serve one wheel-state message (``input: state``).

        ``position`` [m] and ``orientation`` (quaternion x, y, z, w) are the wheel centre's
        pose in the world, z up; ``linear`` [m/s] and ``angular`` [rad/s] the twist in the
        link frame (``nav_msgs/Odometry``, REP 105). Returns the outcome and, when served,
        ``(fx, fy, fz, mx, my, mz)``: the force [N] and moment [N m] to apply at the wheel
        centre, in the ``wrench_frame`` axes.
        """
        ch.totals['states_in'] += 1
        ch.kinematics_stamp_ns = stamp_ns
        cfg = self.config
        load = None
        if cfg.load_from_topic:
            refused = self._load_refused(ch, stamp_ns, 'state')
            if refused is not None:
                return refused, None
            load = ch.load
        plane = None
        if cfg.road_from_topic:
            if road_refused(ch, stamp_ns, cfg.max_load_age_ns, cfg.max_load_age):
                return STALE if ch.road_stamp_ns is not None else NO_LOAD, None
            plane = ch.road_plane
        t0 = time.perf_counter_ns()
        adapter = cfg.adapters[ch.side]
        try:
            i = adapter.inputs(position, orientation, linear, angular, load, plane)
        except KinematicsError as exc:
            ch.problem('rejected', f'state rejected: {exc}', stamp_ns)
            return REJECTED, None
        if cfg.wheel_friction:
            i = i._replace(friction=i.friction * cfg.wheel_friction.get(ch.name, 1.0))
        phi = None
        if cfg.turn_slip_active:                    # phi from the wheel's yaw rate
            phi = turn_slip(yaw_rate(i.rotation, angular, adapter.geometry.axis, i.omega),
                            i.vx, i.vy, cfg.slip_speed_floor)
            ch.last_turn_slip = phi
            phi = model_turn_slip(phi, i.vx)
        elif ch.last_turn_slip is not None:         # turned off: no stale value shown
            ch.last_turn_slip = None
        stage = ch.transient
        if stage is not None and stage.active:
            if ch.epoch_ns is None:
                ch.epoch_ns = stamp_ns
            # seconds since the wheel's first state: full float precision for the step
            i = stage.before(i, (stamp_ns - ch.epoch_ns) * 1e-9)
            result = stage.after(i, cfg.state_models[ch.side](i, phi))
        else:
            result = cfg.state_models[ch.side](i, phi)
        (fx, fy, fz), (mx, my, mz) = adapter.wrench(i, result)
        wrench = (fx, fy, fz, mx, my, mz)
        if not (isfinite(fx) and isfinite(fy) and isfinite(fz) and isfinite(mx)
                and isfinite(my) and isfinite(mz)):
            ch.problem('rejected', f'state rejected: the wrench is not finite {wrench!r} '
                       f'(position {tuple(position)!r}, velocity {tuple(linear)!r})',
                       stamp_ns)
            return REJECTED, None
        ch.compute_ns += time.perf_counter_ns() - t0
        if result.clamped:
            ch.problem('clamped', 'input outside the physical domain, clamped', stamp_ns)
        if i.fz <= 0.0:
            ch.count('airborne')
        if result.above_load_range:
            ch.count('above_load_range')
        ch.last_inputs = i
        ch.last_served = (position, wrench, stamp_ns)
        ch.totals['wrenches_out'] += 1
        return SERVED, wrench

    def state_frame_id(self, ch: WheelChannel, frame_id: str, child_frame_id: str,
                       stamp_ns: int | None = None) -> str | None:
        """
        Return the header.frame_id of a state's wrench, or None for a state refused for it.

        ``wrench_frame: wheel``: the state's ``child_frame_id`` (the wheel link), or the
        wheel's ``frame_id_template`` id when the state names none; ``world``: the
        state's ``header.frame_id``, or :data:`DEFAULT_WORLD_FRAME` when it names none
        (REP 105's world-fixed frame of odometry). A frame id longer than
        :data:`MAX_FRAME_ID` characters (the ids come from the senders, and each id the
        node writes is kept) refuses the state: counted, and the reason in the
        diagnostics.
        """
        for field, name in (('header.frame_id', frame_id), ('child_frame_id', child_frame_id)):
            if len(name) > MAX_FRAME_ID:
                ch.count('states_in')
                ch.problem('rejected', f'state rejected: {field} has {len(name)} characters, '
                           f'more than the {MAX_FRAME_ID} a frame id may have '
                           f'({name[:32]!r}...)', stamp_ns)
                return None
        if self.config.wrench_frame == 'world':
            return frame_id or DEFAULT_WORLD_FRAME
        return child_frame_id or ch.frame_id

    @staticmethod
    def compute(cfg: ServiceConfig, kappa: float, alpha: float, gamma: float, load: float,
                ch: WheelChannel | None = None, stamp_ns: int | None = None) -> Wrench:
        """
        Compute the wrench ``(fx, fy, fz, mx, my, mz)`` in ``cfg.convention``.

        Exactly ``evaluate()`` on the slips converted to SAE axes, then
        ``conventions.wrench_from_sae`` (:func:`.service_config.wrench_function`); the
        result's flags are counted on ``ch``.
        """
        wrench_of = cfg.wrench if ch is None else cfg.wrenches[ch.side]
        result, wrench = wrench_of(kappa, alpha, gamma, load)
        if ch is not None:
            if result.clamped:
                ch.problem('clamped', 'input outside the physical domain, clamped', stamp_ns)
            if load <= 0.0:
                ch.count('airborne')
            if result.above_load_range:
                ch.count('above_load_range')
        return wrench
