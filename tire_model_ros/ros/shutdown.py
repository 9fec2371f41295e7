"""
How the package's programs end on SIGINT and SIGTERM: quietly, with status 0.

rclpy's own handlers raise ``KeyboardInterrupt`` in whatever Python code runs when the
signal arrives; with the EventsExecutor that can be a callback called from C++, and a
second signal shortly after the first then aborts the process (``terminate called``).
So the programs start rclpy without its handlers and install these: the first signal
only sets :data:`REQUEST` (and wakes what is waiting), every later one is ignored, and the
programs' loops end when they see it. During start-up (imports, before the loops run),
:func:`exit_on_signal` turns a signal into a plain exit with status 0.
"""

from __future__ import annotations

from collections.abc import Callable
import signal
import threading
from types import FrameType
from typing import Any


class ShutdownRequest:
    """Whether a signal asked the process to stop, and which one."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signal_name = ''
        self._wake: list[Callable[[], None]] = []

    @property
    def requested(self) -> bool:
        """Tell whether a SIGINT or SIGTERM has arrived."""
        return self.event.is_set()

    def on_wake(self, wake: Callable[[], None]) -> None:
        """Call ``wake()`` when the request comes (to interrupt a wait)."""
        self._wake.append(wake)

    def handle(self, signum: int, frame: FrameType | None) -> None:
        """Record the first signal; ignore the ones after it. Never raises."""
        if self.event.is_set():
            return
        self.signal_name = signal.Signals(signum).name
        self.event.set()
        for wake in self._wake:
            try:
                wake()
            except Exception:  # noqa: BLE001 - a handler must not raise
                pass


REQUEST = ShutdownRequest()


def _exit_now(signum: int, frame: FrameType | None) -> None:
    raise SystemExit(0)


def exit_on_signal() -> None:
    """Until :func:`request_on_signal`, SIGINT and SIGTERM end the process with status 0."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, _exit_now)


def request_on_signal() -> ShutdownRequest:
    """From now on SIGINT and SIGTERM set :data:`REQUEST` (the first) and nothing else."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, REQUEST.handle)
    return REQUEST


def close(executor: Any, node: Any) -> None:
    """
    Take ``node`` and ``executor`` down and shut rclpy down, best effort and quietly.

    The node is removed from the executor before it is destroyed: the EventsExecutor
    aborts the process if its callbacks disappear behind its back. A step that fails (a
    context a signal already shut down) or a signal on the way out does not stop the rest.
    """
    import rclpy  # here, not above: the entry points import this module before rclpy
    for step in (lambda: executor.remove_node(node), node.destroy_node, executor.shutdown,
                 rclpy.try_shutdown):
        try:
            step()
        except KeyboardInterrupt:
            pass
        except Exception:  # noqa: BLE001 - best effort on the way out
            pass
