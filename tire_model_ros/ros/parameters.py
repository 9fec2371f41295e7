"""
ROS declarations of the tire node's parameters (definitions: the schemas).

Every field of the node's schema (:data:`tire_model_ros.serving.node_parameters.NODE_SCHEMA`)
and of the tire model's schema (prefix ``tire.``) becomes a ROS parameter with a
``ParameterDescriptor`` that carries its description, unit and rule. The ``tire.*``
parameters and the numeric node parameters use dynamic typing, so a value of the wrong
type (a string for a number) reaches the schema's validation and is rejected with its
name, value and rule; rclpy would otherwise raise its own type error at start-up.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor

from ..core.errors import ParameterError, suggestion
from ..core.parameters import PREFIX
from ..core.schema import Field
from ..serving.node_parameters import is_ros_own, NODE_SCHEMA

#: Parameters rclpy gives every node: never a program's to reject.
ROS_OWN = ('use_sim_time', 'start_type_description_service')


def declared_value(field: Field, value: Any) -> Any:
    """Return the value to declare: lists for tuples; None (not set) where there is none."""
    return list(value) if isinstance(value, (tuple, list)) else value


def descriptor(field: Field, dynamic: bool = True) -> ParameterDescriptor:
    """Build the descriptor of one parameter (dynamically typed unless ``dynamic`` false)."""
    unit = f' [{field.unit}]' if field.unit and f'[{field.unit}]' not in field.description \
        else ''
    return ParameterDescriptor(name=field.label, description=field.description + unit,
                               additional_constraints=field.describe(),
                               read_only=field.read_only,
                               dynamic_typing=dynamic)


def coerce(field: Field, value: Any) -> Any:
    """
    Return ``value`` in the field's own type where it means the same number.

    An integer for a ``float`` field becomes a float (``ros2 param set X 2`` must not turn
    a double into an integer), a list of integers for a ``floats`` field a list of floats,
    an integral float for an ``int`` field an integer. Anything else is left for the
    field's check to accept or reject, with its reason.
    """
    if field.kind == 'float' and isinstance(value, int) and not isinstance(value, bool):
        try:
            return float(value)
        except OverflowError:
            return value
    if field.kind == 'int' and isinstance(value, float) and value.is_integer():
        return int(value)
    if field.kind == 'floats' and not isinstance(value, (str, bytes)):
        try:
            items = list(value)
        except TypeError:
            return value
        if items and all(isinstance(v, int) and not isinstance(v, bool) for v in items):
            return [float(v) for v in items]
    return value


def from_ros(value: Any) -> Any:
    """Convert a ROS parameter value to a plain Python value (arrays become lists)."""
    if value is None or isinstance(value, (str, bool, int, float)):
        return value
    try:
        return list(value)
    except TypeError:
        return value


def program_parameters(node: Any, defaults: Sequence[tuple[str, Any]]) -> dict[str, Any]:
    """
    Return a program's parameters: the overrides given (``-p``, params files) or defaults.

    ``node`` must be created with ``automatically_declare_parameters_from_overrides=True``
    (rclpy would otherwise drop an override of a name never declared, silently). An
    unknown name raises :class:`ParameterError` with a "did you mean"; a value whose
    type is not the default's raises one naming the parameter (an integer is taken for a
    float, and stays a float).
    """
    known = dict(defaults)
    given = {name: from_ros(p.value) for name, p in node.get_parameters_by_prefix('').items()
             if name not in ROS_OWN and not name.startswith('qos_overrides.')}
    for name in given:
        if name not in known:
            raise ParameterError(name, given[name], 'is not a parameter of this program'
                                 + suggestion(name, known))
    values = {}
    for name, default in defaults:
        if name not in given:
            node.declare_parameter(name, default)
            values[name] = default
            continue
        value = given[name]
        if isinstance(default, float) and isinstance(value, int) and not isinstance(
                value, bool):
            value = float(value)
        if type(value) is not type(default):
            kind = {bool: 'true or false', float: 'a number', int: 'an integer',
                    str: 'a string'}.get(type(default), type(default).__name__)
            raise ParameterError(name, value, f'must be {kind}')
        values[name] = value
    return values


def take_overrides(node: Any) -> dict[str, Any]:
    """Return the overrides given to ``node``, and undeclare them (they get ours)."""
    values = {}
    for name, param in node.get_parameters_by_prefix('').items():
        if is_ros_own(name):
            continue
        values[name] = from_ros(param.value)
        node.undeclare_parameter(name)
    return values


def declare_all(node: Any, service: Any) -> None:
    """
    Declare every node and tire parameter of ``service`` with its value and descriptor.

    All are dynamically typed, so that a value of the wrong type reaches the schema's
    check (a reason with the parameter's name); the pre-set callback keeps each one's
    type (an integer given for a double stays a double).
    """
    for field in NODE_SCHEMA:
        node.declare_parameter(field.name, declared_value(field, service.settings[field.name]),
                               descriptor(field), ignore_override=True)
    params = service.config.params
    for field in params.model.schema:
        node.declare_parameter(field.label, declared_value(field, params[field.name]),
                               descriptor(field), ignore_override=True)


def field_of(service: Any, name: str) -> Field | None:
    """Return the field of the node or tire parameter ``name`` (None: not ours)."""
    if name.startswith(PREFIX):
        return service.config.params.model.schema.by_name.get(name[len(PREFIX):])
    return NODE_SCHEMA.by_name.get(name)
