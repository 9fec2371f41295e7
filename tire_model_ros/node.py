"""``tire_force_node``: per-wheel kinematics and load in, tire wrenches out.

For each wheel ``W`` of the ``wheels`` parameter (names relative to the node namespace):

* subscribes ``W/kinematics`` (geometry_msgs/Vector3Stamped: x = kappa, y = alpha [rad],
  z = gamma [rad]) and ``W/load`` (geometry_msgs/WrenchStamped: force.z = normal load [N],
  positive pressing on the road);
* publishes ``W/wrench`` (geometry_msgs/WrenchStamped): the road's force [N] and moment
  [N m] on the tire at the contact point, stamped with the kinematics stamp;
* publishes ``/diagnostics`` (diagnostic_msgs/DiagnosticArray), one status per wheel.

Slips, inclination, forces and moments use the ``axis_convention`` parameter (``iso``:
ISO 8855 / REP 103, the default, or ``sae``). The node holds no physics: it calls
:class:`tire_model_ros.wheel_service.WheelService`, which calls the core model.
"""

from __future__ import annotations

from collections.abc import Callable
import sys
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from rcl_interfaces.msg import SetParametersResult
import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import ParameterUninitializedException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.task import Future

from . import diagnostics, message_io
from .node_config import (
    NODE_PARAMETERS,
    RELIABILITIES,
    RUNTIME_NODE_PARAMETERS,
    base_tire,
    choice,
    number,
    service_config,
)
from .parameters import PREFIX, SCHEMA, ParameterError, TireParameters
from .ros_params import (
    declared_default,
    from_ros,
    node_descriptor,
    tire_descriptor,
    tire_parameter_value,
)
from .wheel_service import (
    ServiceConfig,
    WheelChannel,
    WheelService,
    default_sides,
    format_frame_id,
    make_channels,
)


class ConfigurationError(Exception):
    """The node's start-up parameters are invalid; the message says which and why."""


def _qos(reliability: str, depth: int) -> QoSProfile:
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth, durability=DurabilityPolicy.VOLATILE,
        reliability=(ReliabilityPolicy.RELIABLE if reliability == 'reliable'
                     else ReliabilityPolicy.BEST_EFFORT))


class TireForceNode(Node):
    """Serve tire wrenches for a list of wheels sharing one tire parameter set."""

    def __init__(self, node_name: str = 'tire_force_node', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        try:
            self._declare_and_configure()
        except (ParameterError, ValueError, FileNotFoundError) as exc:
            raise ConfigurationError(str(exc)) from None
        except Exception as exc:  # rclpy's own errors on declaration (types, names)
            raise ConfigurationError(f'{type(exc).__name__}: {exc}') from None
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.get_logger().info(
            f"serving {len(self.service.channels)} wheels "
            f"({', '.join(self.service.channels)}) with tire "
            f"'{self.service.config.params.name}', axes {self.service.config.convention}, "
            f"messages {'read and written as CDR bytes' if self.fast_io else 'through rclpy'}")

    # -- start-up -------------------------------------------------------------------------
    def _declare_and_configure(self) -> None:
        for p in NODE_PARAMETERS:
            self.declare_parameter(p.name, declared_default(p), node_descriptor(p))
        get = self._value
        base = base_tire({'tire_file': get('tire_file'), 'tire_preset': get('tire_preset')})
        for field in SCHEMA:
            self.declare_parameter(PREFIX + field.name,
                                   tire_parameter_value(base[field.name]),
                                   tire_descriptor(field))
        self._reject_unknown_overrides()
        params = TireParameters.from_dict(
            {PREFIX + f.name: from_ros(get(PREFIX + f.name)) for f in SCHEMA})
        config = self._config_from(params, {n: get(n) for n in RUNTIME_NODE_PARAMETERS},
                                   None)
        wheels = from_ros(get('wheels'))
        if not isinstance(wheels, list) or not all(isinstance(w, str) for w in wheels):
            raise ValueError(f'wheels = {wheels!r}: must be a list of names')
        sides = from_ros(get('wheel_sides'))
        sides = default_sides(wheels) if sides is None else sides
        template = get('frame_id_template')
        channels = make_channels(wheels, sides, template, self.get_name())
        self.service = WheelService(config, channels)
        self._frame_id_template = template
        in_rel = choice('qos.input.reliability', get('qos.input.reliability'), RELIABILITIES)
        out_rel = choice('qos.output.reliability', get('qos.output.reliability'),
                         RELIABILITIES)
        in_qos = _qos(in_rel, int(number('qos.input.depth', get('qos.input.depth'), low=1,
                                         integer=True)))
        out_qos = _qos(out_rel, int(number('qos.output.depth', get('qos.output.depth'),
                                           low=1, integer=True)))
        self.executor_kind = choice('executor', get('executor'), ('events', 'single'))
        # Serialized messages in and out (message_io): rclpy's message objects would cost
        # the node more per message than the tire model does.
        self.fast_io = message_io.fast_path_matches()
        self._writers = {ch.name: message_io.wrench_writer(ch.frame_id, self.fast_io)
                         for ch in channels}
        self._endpoints = {}
        for ch in channels:
            pub = self.create_publisher(WrenchStamped, f'{ch.name}/wrench', out_qos)
            kin = self.create_subscription(Vector3Stamped, f'{ch.name}/kinematics',
                                           self._kinematics_callback(ch, pub), in_qos,
                                           raw=True)
            load = self.create_subscription(WrenchStamped, f'{ch.name}/load',
                                            self._load_callback(ch), in_qos, raw=True)
            self._endpoints[ch.name] = (kin, load, pub)
        self._diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._diag_timer = None
        self._start_diagnostics(number('diagnostics_period', get('diagnostics_period'),
                                       low=0.0, strict=True))

    def _value(self, name: str) -> Any:
        try:
            return self.get_parameter(name).value
        except ParameterUninitializedException:  # declared by type only, and not given
            return None

    def _reject_unknown_overrides(self) -> None:
        # rclpy silently ignores overrides of undeclared parameters; a typo in a tire.*
        # key of a params file must not go unnoticed.
        overrides = getattr(self, '_parameter_overrides', {})
        for name in overrides:
            if name.startswith(PREFIX) and not self.has_parameter(name):
                TireParameters.from_dict({name: overrides[name].value})  # raises, with hint

    def _config_from(self, params: TireParameters, values: dict[str, Any],
                     current: ServiceConfig | None) -> ServiceConfig:
        return service_config(params, values, self.get_name(), current)

    def _start_diagnostics(self, period: float) -> None:
        if self._diag_timer is not None:
            self.destroy_timer(self._diag_timer)
        # steady clock: diagnostics keep coming with use_sim_time and a paused /clock
        self._diag_timer = self.create_timer(period, self.publish_diagnostics,
                                             clock=Clock(clock_type=ClockType.STEADY_TIME))

    # -- message callbacks (hot path: no allocation of parameters, no validation) ---------
    def _kinematics_callback(self, ch: WheelChannel, pub: Any) -> Callable[[bytes], None]:
        service = self.service
        writers = self._writers
        read = message_io.kinematics_reader(self.fast_io)
        logger = self.get_logger()
        context = self.context

        def callback(data: bytes) -> None:
            try:
                try:
                    sec, nanosec, kappa, alpha, gamma = read(data)
                except message_io.UndecodableMessage as exc:
                    service.on_undecodable(ch, 'kinematics', str(exc))
                    return
                _, w = service.on_kinematics(ch, sec * 1_000_000_000 + nanosec, kappa, alpha,
                                             gamma)
                if w is not None:
                    pub.publish(writers[ch.name](sec, nanosec, *w))
            except Exception as exc:  # a callback never raises; count and report
                if not context.ok():  # shutting down: publishing is over, not an error
                    return
                ch.count('rejected')
                ch.last_problem = f'internal error: {type(exc).__name__}: {exc}'
                logger.error(ch.last_problem, throttle_duration_sec=5.0)

        return callback

    def _load_callback(self, ch: WheelChannel) -> Callable[[bytes], None]:
        service = self.service
        read = message_io.load_reader(self.fast_io)

        def callback(data: bytes) -> None:
            try:
                sec, nanosec, fz = read(data)
            except message_io.UndecodableMessage as exc:
                service.on_undecodable(ch, 'load', str(exc))
                return
            except Exception as exc:  # a callback never raises; count and report
                service.on_undecodable(ch, 'load', f'{type(exc).__name__}: {exc}')
                return
            service.on_load(ch, sec * 1_000_000_000 + nanosec, fz)

        return callback

    # -- runtime reconfiguration ----------------------------------------------------------
    def _on_set_parameters(self, changes: list[Parameter]) -> SetParametersResult:
        """Validate the complete merged set; apply all of it or none of it."""
        current = self.service.config
        tire_changes: dict[str, Any] = {}
        values = {n: self._value(n) for n in RUNTIME_NODE_PARAMETERS}
        for p in changes:
            if p.name.startswith(PREFIX):
                tire_changes[p.name] = from_ros(p.value)
            elif p.name in RUNTIME_NODE_PARAMETERS:
                values[p.name] = p.value
        if not tire_changes and not any(p.name in RUNTIME_NODE_PARAMETERS for p in changes):
            return SetParametersResult(successful=True)  # not ours (use_sim_time, ...)
        try:
            params = current.params.replace(tire_changes) if tire_changes else current.params
            config = self._config_from(params, values, current)
        except (ParameterError, ValueError) as exc:
            self.get_logger().warning(f'parameter change rejected: {exc}')
            return SetParametersResult(successful=False, reason=str(exc))
        template = values['frame_id_template']
        if template != self._frame_id_template:
            for ch in self.service.channels.values():
                ch.frame_id = format_frame_id(template, ch.name, self.get_name())
                self._writers[ch.name] = message_io.wrench_writer(ch.frame_id, self.fast_io)
            self._frame_id_template = template
        self.service.config = config  # one assignment: the next message sees all of it
        period = float(values['diagnostics_period'])
        if period != float(self._value('diagnostics_period')):
            self._start_diagnostics(period)
        return SetParametersResult(successful=True)

    # -- diagnostics ----------------------------------------------------------------------
    def publish_diagnostics(self) -> None:
        """Publish one DiagnosticStatus per wheel on /diagnostics."""
        connections = {name: {'kinematics_publishers': kin.get_publisher_count(),
                              'load_publishers': load.get_publisher_count(),
                              'wrench_subscribers': pub.get_subscription_count()}
                       for name, (kin, load, pub) in self._endpoints.items()}
        msg = diagnostics.array(self.get_name(), self.service,
                                self.get_clock().now().to_msg(), connections)
        self._diag_pub.publish(msg)


def make_executor(kind: str) -> tuple[Any, str]:
    """Return the executor named ``kind`` and its name, falling back to single-threaded."""
    if kind == 'events':
        try:
            from rclpy.experimental import EventsExecutor
            return EventsExecutor(), 'events'
        except ImportError:
            pass
    return SingleThreadedExecutor(), 'single'


def main(args: list[str] | None = None) -> int:
    """Run the node until SIGINT or SIGTERM; exit status 2 for invalid parameters."""
    try:
        rclpy.init(args=args)
    except Exception as exc:  # noqa: BLE001 - rcl's parse errors of --ros-args
        print(f'tire_force_node: invalid arguments: {exc}', file=sys.stderr)
        return 2
    try:
        node = TireForceNode()
    except ConfigurationError as exc:
        print(f'tire_force_node: invalid configuration: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    executor, kind = make_executor(node.executor_kind)
    if kind != node.executor_kind:
        node.get_logger().warning(f'executor {node.executor_kind} unavailable, using {kind}')
    executor.add_node(node)
    try:
        spin_until_shutdown(executor)
    finally:
        _shutdown(executor, node)
    return 0


def spin_until_shutdown(executor: Any) -> None:
    """Spin ``executor`` until the context shuts down (SIGINT, SIGTERM or a shutdown call).

    This rclpy's EventsExecutor busy-loops and ignores shutdown in spin() and in an
    unbounded spin_until_future_complete(). Bounded calls work: each one runs every
    callback that is ready for up to 0.1 s, so the check of the context in between costs
    nothing per message (a spin_once() loop pays it for every message).
    """
    try:
        while rclpy.ok():
            try:
                # A fresh future each time: the executor adds a done-callback to it per call.
                executor.spin_until_future_complete(Future(), timeout_sec=0.1)
            except Exception:
                # A signal may shut the context down between ok() and the spin; the
                # executor then fails on the dead context. That is a shutdown, not an error.
                if rclpy.ok():
                    raise
    except (KeyboardInterrupt, ExternalShutdownException):
        pass


def _shutdown(executor: Any, node: Node) -> None:
    # Remove the node before destroying it: the EventsExecutor aborts the process if its
    # callbacks disappear behind its back. A second signal must not cut this short.
    for step in (lambda: executor.remove_node(node), node.destroy_node, executor.shutdown,
                 rclpy.try_shutdown):
        try:
            step()
        except KeyboardInterrupt:
            pass
        except Exception:  # noqa: BLE001 - best effort on the way out
            pass


if __name__ == '__main__':
    sys.exit(main())
