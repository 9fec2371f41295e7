"""
Checks of the ROS graph a node makes at start-up: another node with its full name.

Two nodes with one full name both answer the same topics and one ``ros2 param set``
changes both, without a word from ROS. Discovery takes a moment (0.1-3 s), so the check
looks at the graph a few times during the node's first seconds and warns once.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from rclpy.clock import Clock, ClockType


def same_name_count(node: Any) -> int:
    """Return how many nodes on the graph have ``node``'s name and namespace (itself too)."""
    me = (node.get_name(), node.get_namespace())
    return sum(1 for entry in node.get_node_names_and_namespaces() if tuple(entry) == me)


class DuplicateNameCheck:
    """
    Warn (``warn(text)``, once) when another node with this node's full name is seen.

    It looks every ``period`` seconds (steady clock: sim time may be paused), ``checks``
    times, then stops; :attr:`found` tells whether it warned.
    """

    def __init__(self, node: Any, warn: Callable[[str], None] | None = None,
                 period: float = 0.5, checks: int = 10) -> None:
        self.node = node
        self.warn = warn or node.get_logger().warning
        self.left = checks
        self.found = False
        self._timer = node.create_timer(period, self._check,
                                        clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _check(self) -> None:
        self.left -= 1
        try:
            count = same_name_count(self.node)
        except Exception:  # noqa: BLE001 - a graph query on a context shutting down
            count = 1
        if count > 1:
            self.found = True
            self.warn(f'another node named {self.node.get_fully_qualified_name()} is on the '
                      f'graph ({count} in all): they answer the same topics, and one '
                      'parameter change reaches both; give each a name of its own '
                      '(-r __node:=NAME or a namespace)')
        if self.found or self.left <= 0:
            self.node.destroy_timer(self._timer)
