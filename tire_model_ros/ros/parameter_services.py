"""
The node's parameter services, answering every request a client can send.

rclpy's own ``ParameterService`` lets an exception out of its callbacks for requests it
cannot read (a ``ParameterValue`` whose type byte is no ROS type), which stops the node,
and answers an unknown name with "Invalid access to undeclared parameter(s)" without the
name. These services do what rclpy's do, through the node's public parameter API, and
answer such requests with a rejection that names the parameter and the problem, with a
"did you mean" for a misspelled name. They serve the standard service names, so ``ros2
param`` and every parameter client work unchanged.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from rcl_interfaces.msg import (
    ListParametersResult,
    ParameterType,
    ParameterValue,
    SetParametersResult,
)
from rcl_interfaces.srv import (
    DescribeParameters,
    GetParameters,
    GetParameterTypes,
    ListParameters,
    SetParameters,
    SetParametersAtomically,
)
from rclpy.exceptions import ParameterUninitializedException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import qos_profile_parameters

from ..core.errors import suggestion

_TYPES = {t.value for t in Parameter.Type}


def _reason(node: Node, msg: Any) -> str | None:
    """Why the parameter message ``msg`` cannot be set at all, or None."""
    name = msg.name
    if not isinstance(name, str) or not name:
        return f'parameter name {name!r}: must be a non-empty name'
    if msg.value.type not in _TYPES:
        return (f'{name}: the value has type byte {msg.value.type}, which is no ROS 2 '
                'parameter type')
    if msg.value.type == ParameterType.PARAMETER_NOT_SET:
        return f'{name}: a value is required (the request sets it to NOT_SET)'
    if not node.has_parameter(name):
        known = list(node.get_parameters_by_prefix(''))
        return f'{name}: unknown parameter of {node.get_name()}' + suggestion(name, known)
    return None


def _type_culprits(node: Node, msgs: list[Any]) -> list[str]:
    """Names among ``msgs`` whose value type the parameter's (static) type refuses."""
    out = []
    for msg in msgs:
        try:
            desc = node.describe_parameter(msg.name)
            current = node.get_parameter(msg.name).type_.value
        except Exception:  # noqa: BLE001 - undeclared or uninitialized: not a type clash
            continue
        if (not desc.dynamic_typing and current != ParameterType.PARAMETER_NOT_SET
                and msg.value.type != current):
            out.append(msg.name)
    return out


def _named(node: Node, result: SetParametersResult, msgs: list[Any]) -> SetParametersResult:
    """Make a rejection name its parameter: rclpy's own reasons do not."""
    if result.successful or any(m.name in result.reason for m in msgs):
        return result
    names = _type_culprits(node, msgs) or [m.name for m in msgs]
    return SetParametersResult(successful=False,
                               reason=f"{', '.join(names)}: {result.reason or 'rejected'}")


class ParameterServices:
    """The six standard parameter services of ``node``, robust to any request."""

    def __init__(self, node: Node, log: Callable[[str], None]) -> None:
        self._node = node
        self._log = log
        base = node.get_name()
        for kind, name, callback in (
                (DescribeParameters, 'describe_parameters', self._describe),
                (GetParameters, 'get_parameters', self._get),
                (GetParameterTypes, 'get_parameter_types', self._get_types),
                (ListParameters, 'list_parameters', self._list),
                (SetParameters, 'set_parameters', self._set),
                (SetParametersAtomically, 'set_parameters_atomically', self._set_atomically)):
            node.create_service(kind, f'{base}/{name}', self._guarded(callback),
                                qos_profile=qos_profile_parameters)

    def _guarded(self, callback: Callable[[Any, Any], Any]) -> Callable[[Any, Any], Any]:
        def guarded(request: Any, response: Any) -> Any:
            try:
                return callback(request, response)
            except Exception as exc:  # noqa: BLE001 - a request never stops the node
                self._log(f'parameter request failed: {type(exc).__name__}: {exc}')
                return response
        return guarded

    def _known(self, names: list[str]) -> list[str]:
        return [n for n in names if self._node.has_parameter(n)]

    def _describe(self, request: Any, response: Any) -> Any:
        response.descriptors = self._node.describe_parameters(self._known(request.names))
        return response

    def _get(self, request: Any, response: Any) -> Any:
        for name in request.names:
            if not self._node.has_parameter(name):
                response.values = []  # as rclpy: an unknown name gives no values
                return response
            try:
                value = self._node.get_parameter(name).get_parameter_value()
            except ParameterUninitializedException:  # declared, not set (wheel_sides)
                value = ParameterValue()
            response.values.append(value)
        return response

    def _get_types(self, request: Any, response: Any) -> Any:
        response.types = self._node.get_parameter_types(self._known(request.names))
        return response

    def _list(self, request: Any, response: Any) -> Any:
        try:
            response.result = self._node.list_parameters(list(request.prefixes),
                                                         request.depth)
        except (TypeError, ValueError):
            response.result = ListParametersResult()
        return response

    def _set_one(self, msg: Any) -> SetParametersResult:
        reason = _reason(self._node, msg)
        if reason is not None:
            return SetParametersResult(successful=False, reason=reason)
        try:
            return _named(self._node, self._node.set_parameters_atomically(
                [Parameter.from_parameter_msg(msg)]), [msg])
        except Exception as exc:  # noqa: BLE001 - rclpy's own rejections, with the name
            return SetParametersResult(successful=False,
                                       reason=f'{msg.name}: {type(exc).__name__}: {exc}')

    def _set(self, request: Any, response: Any) -> Any:
        response.results = [self._set_one(p) for p in request.parameters]
        return response

    def _set_atomically(self, request: Any, response: Any) -> Any:
        for msg in request.parameters:
            reason = _reason(self._node, msg)
            if reason is not None:
                response.result = SetParametersResult(successful=False, reason=reason)
                return response
        try:
            response.result = _named(self._node, self._node.set_parameters_atomically(
                [Parameter.from_parameter_msg(p) for p in request.parameters]),
                list(request.parameters))
        except Exception as exc:  # noqa: BLE001
            response.result = SetParametersResult(successful=False,
                                                  reason=f'{type(exc).__name__}: {exc}')
        return response
