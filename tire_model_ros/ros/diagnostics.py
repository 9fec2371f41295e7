"""
Diagnostics of the tire node: one ``DiagnosticStatus`` per wheel, and what it logs.

:class:`NodeDiagnostics` publishes ``/diagnostics`` on a steady timer, counts the
``/clock`` messages rclpy's time source refuses and logs each wheel's new input problems;
:func:`start_lines` are the node's start-up description.
"""

from __future__ import annotations

import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rosgraph_msgs.msg import Clock

from . import message_io
from ..serving.problem_log import ProblemLog
from ..serving.service_config import turn_slip_status
from ..serving.wheel_service import WheelService

LEVELS = {'OK': DiagnosticStatus.OK, 'WARN': DiagnosticStatus.WARN,
          'ERROR': DiagnosticStatus.ERROR}


#: Longest value of a diagnostics key [characters]: a status stays small at any rate.
MAX_VALUE = 2000


def _bounded(text: str) -> str:
    if len(text) <= MAX_VALUE:
        return text
    return text[:MAX_VALUE] + f'... ({len(text) - MAX_VALUE} more characters)'


def array(node_name: str, service: WheelService, stamp: Any,
          connections: dict[str, dict[str, int]] | None = None,
          node_values: dict[str, str] | None = None) -> DiagnosticArray:
    """
    Build the DiagnosticArray of every wheel's report since the previous one.

    ``connections`` adds per-wheel counts of matched endpoints (publishers of its inputs,
    subscribers of its wrench): 0 tells a user that a topic is not connected;
    ``node_values`` are the node's own (the same on every wheel).
    """
    msg = DiagnosticArray()
    msg.header.stamp = stamp
    cfg = service.config
    # the tire as mounted on each wheel's side: which wheels get its mirror image
    mirrored = [ch.name for ch in service.channels.values() if cfg.mounted[ch.side].mirrored]
    for ch in service.channels.values():
        level, message, values = ch.report()
        values['tire'] = cfg.params.name
        values['tire_mirrored'] = 'yes' if ch.name in mirrored else 'no'
        values['mirrored_wheels'] = ', '.join(mirrored) or 'none'
        values['tire_model'] = cfg.params.model_name
        values['tire_warnings'] = _bounded(' | '.join(cfg.params.warnings) or 'none')
        values['axis_convention'] = cfg.convention
        values['last_change'] = service.last_change or 'none'
        values.update(node_values or {})
        values.update({k: str(v) for k, v in (connections or {}).get(ch.name, {}).items()})
        status = DiagnosticStatus(level=LEVELS[level], name=f'{node_name}: {ch.name}',
                                  message=message, hardware_id=ch.name)
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg.status.append(status)
    return msg


class NodeDiagnostics:
    """
    The node's ``/diagnostics``: a status per wheel every period, new problems logged.

    ``endpoints`` maps each wheel to its (input subscription, load subscription or None,
    wrench publisher); ``inputs`` names the input's count in the status
    (``kinematics_publishers``, ``state_publishers``).
    """

    def __init__(self, node: Any, service: WheelService, endpoints: dict[str, tuple],
                 inputs: str, period: float) -> None:
        self.node, self.service, self.endpoints, self.inputs = node, service, endpoints, inputs
        #: /clock messages refused because rclpy's time source cannot take them
        self.clocks_rejected = 0
        self._clock_sub = node.create_subscription(Clock, '/clock', self._check_clock, 10,
                                                   raw=True)
        self._pub = node.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._problems, self._started = ProblemLog(), time.monotonic()
        self._timer = None
        self.start(period)

    def start(self, period: float) -> None:
        """(Re)start the timer at ``period`` [s]."""
        if self._timer is not None:
            self.node.destroy_timer(self._timer)
        # steady clock: diagnostics keep coming with use_sim_time and a paused /clock
        self._timer = self.node.create_timer(period, self.publish,
                                             clock=RosClock(clock_type=ClockType.STEADY_TIME))

    def _check_clock(self, data: bytes) -> None:
        # rclpy's time source raises on a negative stamp (the spin loop keeps the node up
        # and logs it); this counts them for the diagnostics.
        if message_io.clock_seconds(data) < 0:
            self.clocks_rejected += 1

    def log_problems(self) -> None:
        """Log each wheel's new kinds of input problems and a silent input (throttled)."""
        now, logger = time.monotonic(), self.node.get_logger()
        for line in self._problems.lines(self.service.channels.values(), now):
            logger.warning(line)
        graph = None
        for name, (kin, _, _) in self.endpoints.items():
            if now - self._started < self._problems.silence:
                break
            graph = graph if graph is not None else dict(self.node.get_topic_names_and_types())
            said = self._problems.silent(self.service.channels[name], kin.topic_name,
                                         now - self._started, graph,
                                         {e[0].topic_name for e in self.endpoints.values()})
            if said:
                (logger.warning if said[0] else logger.info)(said[1])

    def publish(self) -> None:
        """Publish one DiagnosticStatus per wheel on /diagnostics (and log new problems)."""
        self.log_problems()
        connections = {}
        for name, (kin, load, pub) in self.endpoints.items():
            connections[name] = {self.inputs: kin.get_publisher_count(),
                                 'wrench_subscribers': pub.get_subscription_count()}
            if load is not None:
                connections[name]['load_publishers'] = load.get_publisher_count()
        msg = array(self.node.get_name(), self.service, self.node.get_clock().now().to_msg(),
                    connections, {'clocks_rejected': str(self.clocks_rejected),
                                  'turn_slip': turn_slip_status(self.service.config)})
        self._pub.publish(msg)


def start_lines(service: WheelService, endpoints: dict[str, tuple], fast_io: bool) -> list[str]:
    """Return the node's start-up description: wheels, tire, input, topics."""
    settings, params = service.settings, service.config.params
    if settings['input'] == 'state':
        how = (f"input state (W/state, load from {settings['load_source']}, wrenches at "
               f"the wheel centre in the {settings['wrench_frame']} frame)")
    else:
        how = f'input slips (W/kinematics, W/load), axes {service.config.convention}'
    return [
        f'serving {len(service.channels)} wheels '
        f"({', '.join(service.channels)}) with tire '{params.name}' "
        f'({params.model_name} model), {how}, messages '
        f"{'read and written as CDR bytes' if fast_io else 'through rclpy'}",
        'listening on ' + ', '.join(t.topic_name for e in endpoints.values() for t in e[:2]
                                    if t is not None)
        + '; publishing ' + ', '.join(e[2].topic_name for e in endpoints.values())]
