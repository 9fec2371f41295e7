"""ROS declarations of the tire node's parameters (definitions: ``node_config``).

Every field of the core schema (:data:`tire_model_ros.parameters.SCHEMA`) becomes a ROS
parameter ``tire.<dotted name>`` with a ``ParameterDescriptor`` that carries its units and
rule. The ``tire.*`` parameters and the numeric node parameters use dynamic typing, so a
value of the wrong type (``1`` for ``1.0``, a string for a number) reaches the core's
validation and is rejected with its name, value and rule. rclpy would otherwise raise its
own type error at start-up.
"""

from __future__ import annotations

from typing import Any

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.parameter import Parameter

from .node_config import NodeParameter
from .parameters import PREFIX, Field


def declared_default(p: NodeParameter) -> Any:
    """Return the value to declare: a type where the parameter has no default."""
    return Parameter.Type.STRING_ARRAY if p.default is None else p.default


def node_descriptor(p: NodeParameter) -> ParameterDescriptor:
    """Build the descriptor of one node parameter."""
    return ParameterDescriptor(name=p.name, description=p.description,
                               additional_constraints=p.constraints, read_only=p.read_only,
                               dynamic_typing=p.numeric)


def tire_descriptor(field: Field) -> ParameterDescriptor:
    """Build the descriptor of one ``tire.*`` parameter from the core schema."""
    if field.kind == 'choice':
        rule = 'one of ' + ', '.join(field.choices)
    elif field.kind == 'floats':
        rule = f'{field.length} finite numbers'
    elif field.kind == 'float':
        rule = field.rule().replace('must ', '')
    else:
        rule = 'a string'
    return ParameterDescriptor(name=PREFIX + field.name, description=field.description,
                               additional_constraints=rule, dynamic_typing=True)


def tire_parameter_value(value: Any) -> Any:
    """Convert a core value to a ROS parameter value (tuples become lists)."""
    return list(value) if isinstance(value, tuple) else value


def from_ros(value: Any) -> Any:
    """Convert a ROS parameter value to a plain Python value (arrays become lists)."""
    if value is None or isinstance(value, (str, bool, int, float)):
        return value
    try:
        return list(value)
    except TypeError:
        return value
