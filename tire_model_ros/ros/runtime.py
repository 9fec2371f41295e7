"""
How the package's three ROS programs run: one :func:`run` for all of them.

``tire_force_node``, ``vehicle_sim_node`` and ``mujoco_sim_node`` answer ``--help``
without starting rclpy, start it without its signal handlers (:mod:`.shutdown` takes
SIGINT and SIGTERM), build their node, choose an executor, then either spin until a
signal (the tire node) or run their own work to its end (the demos), and always take the
node, the executor and rclpy down quietly. Exit status 2 for arguments rcl cannot parse
and for a :class:`ConfigurationError`.

The ways in which this differs from a plain ``rclpy.spin(node)`` work around rclpy: they
are listed, with the rclpy release they were measured on, in docs/node.md ("rclpy
workarounds"). :mod:`.shutdown` stays a module of its own: the package imports it first
thing in a program's process, before rclpy, and it must stay that light.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
import sys
from typing import Any

from .arguments import wants_help
from .shutdown import close, GRACE, REQUEST, request_on_signal


class ConfigurationError(Exception):
    """The node's start-up parameters are invalid; the message says which and why."""


def program_node(name: str) -> Callable[[Sequence[str]], Any]:
    """
    Return a factory of a plain rclpy node ``name`` that declares every override as given.

    rclpy drops an override of a name never declared, silently; declared as given, a
    misspelt one reaches :func:`.parameters.program_parameters` and is refused.
    """
    def factory(argv: Sequence[str]) -> Any:
        import rclpy
        return rclpy.create_node(name, automatically_declare_parameters_from_overrides=True)
    return factory


def make_executor(kind: str) -> tuple[Any, str]:
    """Return the executor named ``kind`` and its name, falling back to single-threaded."""
    from rclpy.executors import SingleThreadedExecutor
    if kind == 'events':
        try:
            from rclpy.experimental import EventsExecutor
            return EventsExecutor(), 'events'
        except ImportError:
            pass
    return SingleThreadedExecutor(), 'single'


def run(node_factory: Callable[[Sequence[str]], Any], argv: Sequence[str] | None, *,
        name: str, usage: Callable[[], str],
        work: Callable[[Any, Any], int] | None = None, grace: float | None = GRACE) -> int:
    """
    Run the program ``name``; return its exit status.

    ``node_factory(argv)`` builds the node once rclpy is up (a
    :class:`ConfigurationError` is exit status 2); its ``executor_kind`` attribute, if
    it has one, names the executor (``single``, ``events``). ``work(node, executor)``
    runs the program and returns its status; without it the node is spun until a signal
    or a shutdown of the context (status 0). ``grace``: the seconds the process has to
    end by itself after the first signal (None: until ``work`` is done; a demo writes its
    bag and plot after a signal).
    """
    argv = list(sys.argv if argv is None else argv)
    if wants_help(argv):   # answered without starting: no rclpy
        sys.stdout.write(usage())
        return 0
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    REQUEST.grace = grace
    request_on_signal()  # rclpy's handlers raise inside callbacks: ours only take note
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as exc:  # noqa: BLE001 - rcl's parse errors of --ros-args
        print(f'{name}: invalid arguments: {exc}', file=sys.stderr)
        return 2
    try:
        node = node_factory(argv)
    except ConfigurationError as exc:
        print(f'{name}: invalid configuration: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    wanted = getattr(node, 'executor_kind', 'single')
    executor, kind = make_executor(wanted)
    if kind != wanted:
        node.get_logger().warning(f'executor {wanted} unavailable, using {kind}')
    executor.add_node(node)
    try:
        if work is not None:
            return work(node, executor)
        spin_until_shutdown(executor, node.get_logger().error)
        return 0
    finally:
        close(executor, node)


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
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.task import Future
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
