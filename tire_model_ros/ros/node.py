"""
``tire_force_node``: per-wheel kinematics (or wheel states) and load in, tire wrenches out.

For each wheel ``W`` of the ``wheels`` parameter (names relative to the node namespace),
with ``input: slips`` (the default):

* subscribes ``W/kinematics`` (geometry_msgs/Vector3Stamped: x = kappa, y = alpha [rad],
  z = gamma [rad]) and ``W/load`` (geometry_msgs/WrenchStamped: force.z = normal load [N],
  positive pressing on the road);
* publishes ``W/wrench`` (geometry_msgs/WrenchStamped): the road's force [N] and moment
  [N m] on the tire at the contact point, stamped with the kinematics stamp;

with ``input: state``:

* subscribes ``W/state`` (nav_msgs/Odometry of the wheel link: pose of the wheel centre
  in the world, z up; twist in the link frame) and, with ``load_source: topic``,
  ``W/load``;
* publishes ``W/wrench``: the wrench to apply to the wheel body at its centre, in the
  link frame (``wrench_frame: wheel``, header.frame_id = the state's child_frame_id) or
  the world frame (``world``), stamped with the state's stamp;

and in both modes ``/diagnostics`` (diagnostic_msgs/DiagnosticArray), one status per
wheel.

Slips, inclination, forces and moments use the ``axis_convention`` parameter (``iso``:
ISO 8855 / REP 103, the default, or ``sae``). The node holds no physics: it calls
:class:`tire_model_ros.serving.wheel_service.WheelService`, which calls the tire model.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
import sys
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
import rclpy
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future
from rosgraph_msgs.msg import Clock
import yaml

from . import diagnostics, message_io
from .graph_checks import DuplicateNameCheck
from .markers import MarkerPublisher, road_callback
from .parameter_services import ParameterServices
from .parameters import coerce, declared_value, descriptor, from_ros
from .shutdown import close, REQUEST, request_on_signal
from .tire_loading import BackgroundTire, large_tire_file
from ..core.errors import ParameterError
from ..core.parameters import PREFIX
from ..serving.assembly import apply_change, build_service, Change, prepare_change
from ..serving.channels import WheelChannel
from ..serving.node_parameters import is_ros_own, NODE_SCHEMA
from ..serving.params_files import (
    load_params_file,
    no_section_error,
    read_params_file,
    sections_for,
)
from ..serving.problem_log import ProblemLog
from ..serving.service_config import turn_slip_status
from ..serving.value_hints import explained, setting_warnings


class ConfigurationError(Exception):
    """The node's start-up parameters are invalid; the message says which and why."""


def _qos(reliability: str, depth: int, history: str = 'keep_last') -> QoSProfile:
    return QoSProfile(
        history=HistoryPolicy.KEEP_ALL if history == 'keep_all' else HistoryPolicy.KEEP_LAST,
        depth=depth, durability=DurabilityPolicy.VOLATILE,
        reliability=(ReliabilityPolicy.RELIABLE if reliability == 'reliable'
                     else ReliabilityPolicy.BEST_EFFORT))


def params_files(argv: Sequence[str]) -> list[str]:
    """Return the files of every ``--params-file`` among the ROS arguments of ``argv``."""
    return [value for flag, value in _ros_arguments(argv) if flag == '--params-file']


def command_line_parameters(argv: Sequence[str]) -> dict[str, str]:
    """Return the ``-p name:=value`` overrides among the ROS arguments of ``argv``, as typed."""
    given = {}
    for flag, value in _ros_arguments(argv):
        if flag in ('-p', '--param') and ':=' in value:
            name, text = value.split(':=', 1)
            given[name.rsplit(':', 1)[-1]] = text   # a node-name prefix (node:name) dropped
    return given


def _ros_arguments(argv: Sequence[str]) -> list[tuple[str, str]]:
    """Return the (flag, value) pairs of the ROS arguments of ``argv``."""
    pairs, ros = [], False
    for i, arg in enumerate(argv):
        if arg == '--ros-args':
            ros = True
        elif arg == '--':
            ros = False
        elif ros and arg in ('--params-file', '-p', '--param') and i + 1 < len(argv):
            pairs.append((arg, argv[i + 1]))
    return pairs


class TireForceNode(Node):
    """Serve tire wrenches for a list of wheels sharing one tire parameter set."""

    def __init__(self, node_name: str = 'tire_force_node', params_files: Sequence[str] = (),
                 command_line: Mapping[str, str] | None = None, **kwargs: Any) -> None:
        # Overrides (params files, -p) are declared as given, so that every name can be
        # checked: rclpy would silently ignore an override of an undeclared parameter.
        # The parameter services are the node's own (parameter_services.py).
        try:
            super().__init__(node_name, automatically_declare_parameters_from_overrides=True,
                             start_parameter_services=False, **kwargs)
        except ValueError as exc:  # rclpy cannot declare an override without a type
            raise ConfigurationError(
                self._untyped_overrides(params_files, command_line or {}) or str(exc)
            ) from None
        try:
            for path in params_files:  # a file that says nothing to this node is a mistake
                data = read_params_file(path)
                if not sections_for(data, self.get_fully_qualified_name()):
                    raise no_section_error(path, data, self.get_fully_qualified_name())
            self.service = build_service(self._take_overrides(), self.get_name(),
                                         self.get_namespace())
            self._declare(self.service)
        except ParameterError as exc:
            raise ConfigurationError(explained(exc)) from None
        except FileNotFoundError as exc:
            raise ConfigurationError(str(exc)) from None
        except Exception as exc:  # rclpy's own errors on declaration (types, names)
            raise ConfigurationError(f'{type(exc).__name__}: {exc}') from None
        settings = self.service.settings
        in_qos = _qos(settings['qos.input.reliability'], settings['qos.input.depth'],
                      settings['qos.input.history'])
        out_qos = _qos(settings['qos.output.reliability'], settings['qos.output.depth'])
        self.executor_kind = settings['executor']
        # Serialized messages in and out (message_io): rclpy's message objects would cost
        # the node more per message than the tire model does.
        self.fast_io = message_io.fast_path_matches()
        channels = list(self.service.channels.values())
        self._writers = {ch.name: message_io.wrench_writer(ch.frame_id, self.fast_io)
                         for ch in channels}
        self.input = settings['input']
        #: frame id -> writer of the state wrenches (the frames come with the states)
        self._frame_writers = message_io.FrameWriters(self.fast_io)
        self._endpoints = {}
        self.markers = MarkerPublisher(self, self.service)
        for ch in channels:
            pub = self.create_publisher(WrenchStamped, f'{ch.name}/wrench', out_qos)
            if self.input == 'state':
                kin = self.create_subscription(Odometry, f'{ch.name}/state',
                                               self._state_callback(ch, pub), in_qos,
                                               raw=True)
            else:
                kin = self.create_subscription(Vector3Stamped, f'{ch.name}/kinematics',
                                               self._kinematics_callback(ch, pub), in_qos,
                                               raw=True)
            load = None
            if self.input != 'state' or settings['load_source'] == 'topic':
                load = self.create_subscription(WrenchStamped, f'{ch.name}/load',
                                                self._load_callback(ch), in_qos, raw=True)
            if self.input == 'state' and settings['road.source'] == 'topic':
                self.create_subscription(PoseStamped, f'{ch.name}/road', road_callback(ch),
                                         in_qos)
            self._endpoints[ch.name] = (kin, load, pub)
        #: /clock messages refused because rclpy's time source cannot take them
        self.clocks_rejected = 0
        self._clock_sub = self.create_subscription(Clock, '/clock', self._check_clock, 10,
                                                   raw=True)
        self._diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._problems, self._started = ProblemLog(), time.monotonic()
        self._diag_timer = None
        self._start_diagnostics(settings['diagnostics_period'])
        self._pending: Change | None = None
        self._pending_aside: tuple[dict[str, Any], str, dict[str, Any]] | None = None
        self._aside = BackgroundTire(self, self._apply, self._aside_failed)
        self._syncing = False
        self._told_turn_slip = False
        self.add_pre_set_parameters_callback(self._pre_set_parameters)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._post_set_parameters)
        self.parameter_services = ParameterServices(self, self.get_logger().error)
        self._name_check = DuplicateNameCheck(self)   # another node of this full name
        params = self.service.config.params
        if self.input == 'state':
            how = (f"input state (W/state, load from {settings['load_source']}, wrenches at "
                   f"the wheel centre in the {settings['wrench_frame']} frame)")
        else:
            how = f'input slips (W/kinematics, W/load), axes {self.service.config.convention}'
        self.get_logger().info(
            f'serving {len(self.service.channels)} wheels '
            f"({', '.join(self.service.channels)}) with tire '{params.name}' "
            f'({params.model_name} model), {how}, messages '
            f"{'read and written as CDR bytes' if self.fast_io else 'through rclpy'}")
        self.get_logger().info('listening on ' + ', '.join(
            t.topic_name for e in self._endpoints.values() for t in e[:2] if t is not None)
            + '; publishing ' + ', '.join(e[2].topic_name for e in self._endpoints.values()))
        self._report_warnings(params)
        self._report_settings(settings)
        self._turn_slip_notice()

    def _turn_slip_notice(self) -> None:
        """Say once that turn_slip is on for a model that ignores it (and no more)."""
        cfg = self.service.config
        if cfg.turn_slip and not cfg.params.model.has_turn_slip and not self._told_turn_slip:
            self._told_turn_slip = True
            self.get_logger().info(f'turn_slip: {turn_slip_status(cfg)}')

    # -- start-up -------------------------------------------------------------------------
    def _untyped_overrides(self, params_files: Sequence[str],
                           command_line: Mapping[str, str]) -> str:
        """Name the overrides rclpy has no type for (``[]``, null), as the user gave them."""
        given: dict[str, Any] = {}
        for path in params_files:
            try:
                given.update(load_params_file(path, self.get_name(), self.get_namespace()))
            except (ParameterError, FileNotFoundError):
                pass
        for name, text in command_line.items():   # -p wins over the files, as in rcl
            try:
                given[name] = yaml.safe_load(text)
            except yaml.YAMLError:
                given[name] = text
        unset = [name for name, value in given.items() if value is None or value == []]
        return '; '.join(str(ParameterError(name, given.get(name), 'a ROS parameter cannot '
                                            'hold an empty list or null: give a value, or '
                                            'leave the parameter out for its default'))
                         for name in unset)

    def _take_overrides(self) -> dict[str, Any]:
        """Return the overrides given to the node, and undeclare them (they get ours)."""
        values = {}
        for name, param in self.get_parameters_by_prefix('').items():
            if is_ros_own(name):
                continue
            values[name] = from_ros(param.value)
            self.undeclare_parameter(name)
        return values

    def _declare(self, service: Any) -> None:
        """
        Declare every node and tire parameter with its checked value and descriptor.

        All are dynamically typed, so that a value of the wrong type reaches the schema's
        check (a reason with the parameter's name); the pre-set callback keeps each one's
        type (an integer given for a double stays a double).
        """
        for field in NODE_SCHEMA:
            self.declare_parameter(field.name,
                                   declared_value(field, service.settings[field.name]),
                                   descriptor(field), ignore_override=True)
        params = service.config.params
        for field in params.model.schema:
            self.declare_parameter(field.label, declared_value(field, params[field.name]),
                                   descriptor(field), ignore_override=True)

    def _field(self, name: str) -> Any:
        if name.startswith(PREFIX):
            schema = self.service.config.params.model.schema
            return schema.by_name.get(name[len(PREFIX):])
        return NODE_SCHEMA.by_name.get(name)

    def _report_warnings(self, params: Any) -> None:
        for line in params.warnings:
            self.get_logger().warning(f'tire {params.name!r}: {line}')

    def _report_settings(self, settings: Any) -> None:
        for line in setting_warnings(settings):
            self.get_logger().warning(line)

    def _log_problems(self) -> None:
        """Log each wheel's new kinds of input problems and a silent input (throttled)."""
        now = time.monotonic()
        for line in self._problems.lines(self.service.channels.values(), now):
            self.get_logger().warning(line)
        graph = None
        for name, (kin, _, _) in self._endpoints.items():
            if now - self._started < self._problems.silence:
                break
            graph = graph if graph is not None else dict(self.get_topic_names_and_types())
            said = self._problems.silent(self.service.channels[name], kin.topic_name,
                                         now - self._started, graph,
                                         {e[0].topic_name for e in self._endpoints.values()})
            if said:
                (self.get_logger().warning if said[0] else self.get_logger().info)(said[1])

    def _start_diagnostics(self, period: float) -> None:
        if self._diag_timer is not None:
            self.destroy_timer(self._diag_timer)
        # steady clock: diagnostics keep coming with use_sim_time and a paused /clock
        self._diag_timer = self.create_timer(period, self.publish_diagnostics,
                                             clock=RosClock(clock_type=ClockType.STEADY_TIME))

    def _check_clock(self, data: bytes) -> None:
        # rclpy's time source raises on a negative stamp (the spin loop keeps the node up
        # and logs it); this counts them for the diagnostics.
        if message_io.clock_seconds(data) < 0:
            self.clocks_rejected += 1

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
                ch.problem('rejected', f'internal error: {type(exc).__name__}: {exc}', None)
                logger.error(ch.last_problem, throttle_duration_sec=5.0)

        return callback

    def _state_callback(self, ch: WheelChannel, pub: Any) -> Callable[[bytes], None]:
        service = self.service
        writers = self._frame_writers
        fast = self.fast_io
        read = message_io.state_reader(fast)
        logger = self.get_logger()
        context = self.context
        marker_frames = self.markers.frames

        def callback(data: bytes) -> None:
            try:
                try:
                    m = read(data)
                except message_io.UndecodableMessage as exc:
                    service.on_undecodable(ch, 'state', str(exc))
                    return
                stamp = m.sec * 1_000_000_000 + m.nanosec
                frame = service.state_frame_id(ch, m.frame_id, m.child_frame_id, stamp)
                if frame is None:   # an over-long frame id: refused, with the reason
                    return
                _, w = service.on_state(ch, stamp, m.position, m.orientation, m.linear,
                                        m.angular)
                if w is None:
                    return
                marker_frames[ch.name] = m.frame_id
                pub.publish(writers.get(frame)(m.sec, m.nanosec, *w))
            except Exception as exc:  # a callback never raises; count and report
                if not context.ok():  # shutting down: publishing is over, not an error
                    return
                ch.problem('rejected', f'internal error: {type(exc).__name__}: {exc}', None)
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

    # -- runtime reconfiguration: validate in on-set, apply in post-set ------------------
    def _pre_set_parameters(self, changes: list[Parameter]) -> list[Parameter]:
        """Keep each parameter's type: an integer for a double becomes that double."""
        out = []
        for p in changes:
            field = self._field(p.name)
            value = coerce(field, p.value) if field is not None else p.value
            out.append(p if value is p.value else Parameter(p.name, value=value))
        return out

    def _on_set_parameters(self, changes: list[Parameter]) -> SetParametersResult:
        """Validate the complete merged set; nothing changes until rclpy commits it."""
        self._pending = self._pending_aside = None
        if self._syncing:  # the node itself bringing tire.* in line with a new base
            return SetParametersResult(successful=True)
        values = {p.name: from_ros(p.value) for p in changes}
        try:
            if self._aside.busy is not None:   # one change at a time (tire_loading.py)
                raise ParameterError('tire_file', self._aside.busy, 'is being read: set '
                                     'parameters again once it is in force')
            path = large_tire_file(self.service, values)
            if path is not None:   # read aside, so that the wheels do not wait
                old = {p.name: self.get_parameter(p.name).value for p in changes
                       if self.has_parameter(p.name)}
                self._pending_aside = (values, path, old)
                return SetParametersResult(successful=True)
            change = prepare_change(self.service, values)
        except ParameterError as exc:
            reason = explained(exc)
            self.get_logger().warning(f'parameter change rejected: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        self._pending = change
        return SetParametersResult(successful=True)

    def _post_set_parameters(self, changes: list[Parameter]) -> None:
        """Apply the change validated for these parameters, all of it at once."""
        aside, self._pending_aside = self._pending_aside, None
        if aside is not None:
            values, path, self._aside_old = aside
            self._aside.start(self.service, values, path)
            self.get_logger().info(f'reading tire file {path} aside: the wheels are served '
                                   'with the current tire until it is in force')
            return
        change, self._pending = self._pending, None
        if change is None:
            return  # not ours (use_sim_time, ...), or the node's own sync
        self._apply(change)

    def _apply(self, change: Change) -> None:
        """Put a validated change in force: configuration, writers, timer, tire.* values."""
        old_period = self.service.settings['diagnostics_period']
        old_pressure = self.service.settings.get('pressure')
        apply_change(self.service, change)
        for ch in self.service.channels.values():
            self._writers[ch.name] = message_io.wrench_writer(ch.frame_id, self.fast_io)
        if change.settings['diagnostics_period'] != old_period:
            self._start_diagnostics(change.settings['diagnostics_period'])
        if change.settings.get('pressure') != old_pressure:
            self._report_settings(change.settings)
        if change.settings['marker_rate'] != self.markers.rate:
            self.markers.restart(change.settings['marker_rate'])
        if change.rebased:
            self._sync_tire_parameters()
        self._turn_slip_notice()

    def _aside_failed(self, values: dict[str, Any], exc: ParameterError) -> None:
        """Set the parameters back: the tire file read aside is invalid, the old tire stays."""
        self._syncing = True
        try:
            self.set_parameters([Parameter(n, value=v) for n, v in self._aside_old.items()])
        finally:
            self._syncing = False
        self.get_logger().warning(f'parameter change rejected: {exc}')
        self.service.note(f'tire_file change rejected after reading the file: {exc}; the '
                          'previous tire stays in force')

    def _sync_tire_parameters(self) -> None:
        """After a new base tire: every tire.* parameter shows the values now in force."""
        params = self.service.config.params
        stale = []
        for field in params.model.schema:
            value = declared_value(field, params[field.name])
            if from_ros(self.get_parameter(field.label).value) != from_ros(value):
                stale.append(Parameter(field.label, value=value))
        self._syncing = True
        try:
            if stale:
                self.set_parameters(stale)
        finally:
            self._syncing = False
        source = self.service.settings['tire_file'] or self.service.settings['tire_preset']
        self.get_logger().info(f"tire changed to '{params.name}' from {source}: "
                               f'{len(stale)} tire parameters re-based')
        self._report_warnings(params)
        self.service.note(f"tire re-based on {source} ('{params.name}')")

    # -- diagnostics ----------------------------------------------------------------------
    def publish_diagnostics(self) -> None:
        """Publish one DiagnosticStatus per wheel on /diagnostics (and log new problems)."""
        self._log_problems()
        inputs = 'state_publishers' if self.input == 'state' else 'kinematics_publishers'
        connections = {}
        for name, (kin, load, pub) in self._endpoints.items():
            connections[name] = {inputs: kin.get_publisher_count(),
                                 'wrench_subscribers': pub.get_subscription_count()}
            if load is not None:
                connections[name]['load_publishers'] = load.get_publisher_count()
        msg = diagnostics.array(self.get_name(), self.service,
                                self.get_clock().now().to_msg(), connections,
                                {'clocks_rejected': str(self.clocks_rejected),
                                 'turn_slip': turn_slip_status(self.service.config)})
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


def usage() -> str:
    """Return the ``--help`` text: what the node does, its parameters, an example."""
    lines = [
        'usage: tire_force_node [-h] [--ros-args ...]',
        '',
        'Serve tire wrenches: per wheel W, W/kinematics (geometry_msgs/Vector3Stamped: x',
        'kappa, y alpha [rad], z gamma [rad]) and W/load (geometry_msgs/WrenchStamped:',
        "force.z = normal load [N]) in, W/wrench (geometry_msgs/WrenchStamped: the road's",
        'force [N] and moment [N m] on the tire at the contact point) out, and',
        '/diagnostics. Axes: axis_convention (iso: ISO 8855 / REP 103, or sae).',
        'With input:=state, W/state (nav_msgs/Odometry of the wheel link) in and W/wrench',
        'out: the wrench to apply at the wheel centre, in the link or the world frame',
        '(wrench_frame); the load from the deflection (load_source) or W/load.',
        '',
        'parameters (-p NAME:=VALUE or --params-file FILE; runtime ones by ros2 param set):',
    ]
    for field in NODE_SCHEMA:
        default = 'from the wheel names' if field.default is None else field.default
        when = 'start-up' if field.read_only else 'runtime'
        lines.append(f'  {field.name} (default {default}; {when}): {field.description}')
    lines += [
        '  tire.* (runtime): every parameter of the tire model, e.g. tire.friction.y.peak',
        '',
        'example:',
        '  ros2 run tire_model_ros tire_force_node --ros-args -p axis_convention:=iso \\',
        '      -p tire_preset:=continental_p265_70r17',
        '  ros2 run tire_model_ros tire_force_node --ros-args -p input:=state \\',
        '      -p wrench_frame:=world',
        '',
        'exit status: 0 after SIGINT or SIGTERM, 2 for invalid arguments or parameters.',
    ]
    return '\n'.join(lines) + '\n'


def wants_help(argv: list[str]) -> bool:
    """Tell whether ``-h`` or ``--help`` comes before any ``--ros-args``."""
    own = argv[1:argv.index('--ros-args')] if '--ros-args' in argv else argv[1:]
    return '-h' in own or '--help' in own


def main(args: list[str] | None = None) -> int:
    """Run the node until SIGINT or SIGTERM; exit status 2 for invalid parameters."""
    argv = list(sys.argv if args is None else args)
    if wants_help(argv):
        sys.stdout.write(usage())
        return 0
    request_on_signal()  # rclpy's handlers raise inside callbacks: ours only take note
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as exc:  # noqa: BLE001 - rcl's parse errors of --ros-args
        print(f'tire_force_node: invalid arguments: {exc}', file=sys.stderr)
        return 2
    try:
        node = TireForceNode(params_files=params_files(argv),
                             command_line=command_line_parameters(argv))
    except ConfigurationError as exc:
        print(f'tire_force_node: invalid configuration: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    executor, kind = make_executor(node.executor_kind)
    if kind != node.executor_kind:
        node.get_logger().warning(f'executor {node.executor_kind} unavailable, using {kind}')
    executor.add_node(node)
    try:
        spin_until_shutdown(executor, node.get_logger().error)
    finally:
        close(executor, node)
    return 0


def spin_until_shutdown(executor: Any, log: Callable[[str], None] | None = None) -> None:
    """
    Spin ``executor`` until a signal (SIGINT, SIGTERM) or a shutdown of the context.

    This rclpy's EventsExecutor busy-loops and ignores shutdown in spin() and in an
    unbounded spin_until_future_complete(). Bounded calls work: each one runs every
    callback that is ready for up to 0.1 s, so the check in between costs nothing per
    message (a spin_once() loop pays it for every message). An exception from one of
    rclpy's own callbacks (its time source refuses a /clock with a negative stamp) is
    logged with ``log`` and the node keeps serving.
    """
    current = [Future()]
    REQUEST.on_wake(lambda: current[0].set_result(True))  # ends the spin under any load
    try:
        while rclpy.ok() and not REQUEST.requested:
            try:
                # A fresh future each time: the executor adds a done-callback to it per call.
                current[0] = Future()
                executor.spin_until_future_complete(current[0], timeout_sec=0.1)
            except (KeyboardInterrupt, ExternalShutdownException):
                return
            except Exception as exc:  # noqa: BLE001
                # A shutdown may kill the context between ok() and the spin; the executor
                # then fails on the dead context. That is a shutdown, not an error.
                if not rclpy.ok() or REQUEST.requested:
                    return
                if log is None:
                    raise
                log(f'a callback failed and was skipped: {type(exc).__name__}: {exc}')
    except (KeyboardInterrupt, ExternalShutdownException):
        pass


if __name__ == '__main__':
    sys.exit(main())
