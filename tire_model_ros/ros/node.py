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

from collections.abc import Mapping, Sequence
import sys
from typing import Any

from geometry_msgs.msg import PoseStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from . import diagnostics, message_io
from .arguments import (
    check_params_files,
    command_line_parameters,
    params_files,
    untyped_overrides,
    usage,
)
from .callbacks import guarded, kinematics_callback, load_callback, state_callback
from .graph_checks import DuplicateNameCheck
from .markers import MarkerPublisher, road_callback
from .parameter_services import ParameterServices
from .parameters import coerce, declare_all, declared_value, field_of, from_ros, take_overrides
from .runtime import ConfigurationError, run
from .tire_loading import BackgroundTire, large_tire_file
from ..core.errors import ParameterError
from ..serving.assembly import apply_change, build_service, Change, prepare_change
from ..serving.service_config import turn_slip_status
from ..serving.value_hints import explained, setting_warnings


def _qos(reliability: str, depth: int, history: str = 'keep_last') -> QoSProfile:
    return QoSProfile(
        history=HistoryPolicy.KEEP_ALL if history == 'keep_all' else HistoryPolicy.KEEP_LAST,
        depth=depth, durability=DurabilityPolicy.VOLATILE,
        reliability=(ReliabilityPolicy.RELIABLE if reliability == 'reliable'
                     else ReliabilityPolicy.BEST_EFFORT))


class TireForceNode(Node):
    """Serve tire wrenches for a list of wheels sharing one tire parameter set."""

    def __init__(self, node_name: str = 'tire_force_node', params_files: Sequence[str] = (),
                 command_line: Mapping[str, str] | None = None, **kwargs: Any) -> None:
        # Overrides declared as given, own parameter services: docs/node.md, "rclpy
        # workarounds".
        try:
            super().__init__(node_name, automatically_declare_parameters_from_overrides=True,
                             start_parameter_services=False, **kwargs)
        except ValueError as exc:  # rclpy cannot declare an override without a type
            raise ConfigurationError(
                untyped_overrides(params_files, command_line or {}, self.get_name(),
                                  self.get_namespace()) or str(exc)
            ) from None
        try:
            check_params_files(params_files, self.get_fully_qualified_name())
            self.service = build_service(take_overrides(self), self.get_name(),
                                         self.get_namespace())
            declare_all(self, self.service)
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
                serve = state_callback(self.service, ch, pub, self._frame_writers,
                                       self.fast_io, self.markers.frames)
                kin = self.create_subscription(Odometry, f'{ch.name}/state', guarded(
                    serve, ch, self.context, self.get_logger()), in_qos, raw=True)
            else:
                serve = kinematics_callback(self.service, ch, pub, self._writers, self.fast_io)
                kin = self.create_subscription(Vector3Stamped, f'{ch.name}/kinematics', guarded(
                    serve, ch, self.context, self.get_logger()), in_qos, raw=True)
            load = None
            if self.input != 'state' or settings['load_source'] == 'topic':
                load = self.create_subscription(WrenchStamped, f'{ch.name}/load', load_callback(
                    self.service, ch, self.fast_io), in_qos, raw=True)
            if self.input == 'state' and settings['road.source'] == 'topic':
                self.create_subscription(PoseStamped, f'{ch.name}/road', road_callback(ch),
                                         in_qos)
            self._endpoints[ch.name] = (kin, load, pub)
        self.diagnostics = diagnostics.NodeDiagnostics(
            self, self.service, self._endpoints,
            'state_publishers' if self.input == 'state' else 'kinematics_publishers',
            settings['diagnostics_period'])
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
        for line in diagnostics.start_lines(self.service, self._endpoints, self.fast_io):
            self.get_logger().info(line)
        self._report_warnings(self.service.config.params)
        self._report_settings(settings)
        self._turn_slip_notice()

    def _turn_slip_notice(self) -> None:
        """Say once that turn_slip is on for a model that ignores it (and no more)."""
        cfg = self.service.config
        if cfg.turn_slip and not cfg.params.model.has_turn_slip and not self._told_turn_slip:
            self._told_turn_slip = True
            self.get_logger().info(f'turn_slip: {turn_slip_status(cfg)}')

    def _report_warnings(self, params: Any) -> None:
        for line in params.warnings:
            self.get_logger().warning(f'tire {params.name!r}: {line}')

    def _report_settings(self, settings: Any) -> None:
        for line in setting_warnings(settings):
            self.get_logger().warning(line)

    # -- runtime reconfiguration: validate in on-set, apply in post-set ------------------
    def _pre_set_parameters(self, changes: list[Parameter]) -> list[Parameter]:
        """Keep each parameter's type: an integer for a double becomes that double."""
        out = []
        for p in changes:
            field = field_of(self.service, p.name)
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
            self.diagnostics.start(change.settings['diagnostics_period'])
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


def main(args: list[str] | None = None) -> int:
    """Run the node until SIGINT or SIGTERM; exit status 2 for invalid parameters."""
    return run(lambda argv: TireForceNode(params_files=params_files(argv),
                                          command_line=command_line_parameters(argv)),
               args, name='tire_force_node', usage=usage)


if __name__ == '__main__':
    sys.exit(main())
