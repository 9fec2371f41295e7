"""
How the package's programs end on SIGINT and SIGTERM: quietly, with status 0, within 1 s.

rclpy's own handlers raise ``KeyboardInterrupt`` in whatever Python code runs when the
signal arrives; with the EventsExecutor that can be a callback called from C++, and a
second signal shortly after the first then aborts the process (``terminate called``).
So the programs start rclpy without its handlers and install these: the first signal
only sets :data:`REQUEST` (and wakes what is waiting: the node's spin, whose future it
completes, returns at once even while events keep arriving), every later one is
ignored, and the programs' loops end when they see it. Whatever a program still does
:data:`GRACE` seconds after the first signal (closing under a flood of messages, a slow
teardown of the middleware), the process then ends with status 0 all the same; and once
a program's main has returned after a signal, the process ends without the
interpreter's teardown.

During start-up (the interpreter, the package's imports, rclpy's), before the programs
take over, :func:`exit_on_signal` makes a signal end the process at once with status 0:
nothing has been written yet, and an exception raised there (``SystemExit`` in the
middle of a C extension's import is ``ImportError: initialization failed``) could be
printed or swallowed. The package installs it first thing when a process runs one of
its console scripts (``tire_model_ros/__init__.py``), before any other import.
"""

from __future__ import annotations

from collections.abc import Callable
import os
import signal
import sys
import threading
from types import FrameType
from typing import Any

#: Seconds after the first signal by which a program that is still running is ended.
GRACE = 0.7
#: The console scripts of the package (``setup.py``): their processes get these handlers.
PROGRAMS = ('tire-model', 'tire_force_node', 'vehicle_sim_node', 'mujoco_sim_node')


def end_process(code: int = 0) -> None:
    """End the process now with status ``code``: no half-written file, stdio flushed."""
    # a write under way leaves no stray temporary (the module may be half imported yet)
    remove = getattr(sys.modules.get('tire_model_ros.core.files'), 'remove_temporaries', None)
    if remove is not None:
        try:
            remove()
        except Exception:  # noqa: BLE001 - ending the process comes first
            pass
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:  # noqa: BLE001 - a closed or broken stream: nothing to keep
            pass
    os._exit(code)


def _end_after(seconds: float) -> None:
    threading.Event().wait(seconds)
    end_process(0)


class ShutdownRequest:
    """Whether a signal asked the process to stop, and which one."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signal_name = ''
        self._wake: list[Callable[[], None]] = []
        #: seconds the program has to end by itself after the first signal (None: no limit)
        self.grace: float | None = GRACE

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
        if self.grace is not None:
            threading.Thread(target=_end_after, args=(self.grace,), daemon=True,
                             name='shutdown-deadline').start()
        for wake in self._wake:
            try:
                wake()
            except Exception:  # noqa: BLE001 - a handler must not raise
                pass


REQUEST = ShutdownRequest()


def _exit_now(signum: int, frame: FrameType | None) -> None:
    end_process(0)


def exit_on_signal() -> None:
    """Until :func:`request_on_signal`, SIGINT and SIGTERM end the process at once, status 0."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, _exit_now)


def is_program(argv0: str) -> bool:
    """Tell whether ``argv0`` (``sys.argv[0]``) is one of the package's console scripts."""
    return os.path.basename(argv0) in PROGRAMS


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
