"""
A new tire file read off the executor thread, swapped in when it is ready.

A ``tire_file`` change is validated in rclpy's on-set callback and applied in its post-set
callback, like every runtime change. A file of up to :data:`SYNC_BYTES` (every real tire
file: a ``.tir`` is 5-30 kB) is read right there, in a few milliseconds, and ``ros2 param
set`` gets the answer of the whole check. A larger one (up to the readers' limits) takes
longer to read than the wheels can wait, so the on-set callback checks what needs no
parsing (the file is a regular readable file within its reader's limit, every node
setting of the change is valid) and accepts; the post-set callback hands the change to
:class:`BackgroundTire`, which builds the new parameter set on a worker thread while the
wheels are served with the old one, and the executor swaps it in between two messages.
If the file proves invalid, the node sets the changed parameters back, logs the reason
and notes it in the diagnostics (``last_change``); until then other parameter changes
are refused with a reason (one change at a time).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
import os
import threading
from typing import Any

from rclpy.clock import Clock, ClockType

from ..core.errors import ParameterError
from ..core.files import FileRefused, read_regular_file
from ..serving.assembly import BASE_PARAMETERS, Change, prepare_change
from ..serving.node_parameters import is_ros_own, is_tire_parameter, node_settings

#: Largest tire file read in the on-set callback [bytes]; larger ones are read aside.
SYNC_BYTES = 64 * 1024
#: Largest tire file of any reader [bytes] (the .tir reader's; YAML's is smaller).
MAX_TIRE_BYTES = 2 * 1024 * 1024


def large_tire_file(service: Any, changes: Mapping[str, Any]) -> str | None:
    """
    Return the new ``tire_file`` of ``changes`` if it is one to read aside, else None.

    Raises ParameterError for a change whose node settings are invalid, or whose file is
    not a regular readable file within the readers' limit (a FIFO, a directory, missing).
    """
    node_changes = {k: v for k, v in changes.items()
                    if not is_tire_parameter(k) and not is_ros_own(k)}
    settings = node_settings({**service.settings, **node_changes})
    path = settings['tire_file']
    if not path or all(settings[n] == service.settings[n] for n in BASE_PARAMETERS):
        return None
    try:
        size = os.stat(path).st_size
    except OSError as exc:
        raise ParameterError('tire_file', path, f'cannot read file: {exc.strerror}') from None
    if size <= SYNC_BYTES:
        return None
    try:
        read_regular_file(path, MAX_TIRE_BYTES)
    except FileRefused as exc:
        raise ParameterError('tire_file', path, f'refused: {exc.reason}') from None
    except OSError as exc:
        raise ParameterError('tire_file', path, f'cannot read file: {exc.strerror}') from None
    return path


class BackgroundTire:
    """Prepare a change on a worker thread; hand it to ``ready`` or ``failed`` on the executor."""

    def __init__(self, node: Any, ready: Callable[[Change], None],
                 failed: Callable[[dict[str, Any], ParameterError], None]) -> None:
        self.node = node
        self.ready, self.failed = ready, failed
        #: the tire file being read, or None
        self.busy: str | None = None
        self._lock = threading.Lock()
        self._done: tuple[dict[str, Any], Change | ParameterError] | None = None
        self._timer = None

    def start(self, service: Any, changes: Mapping[str, Any], path: str) -> None:
        """Read the tire of ``changes`` aside (``service``'s configuration as it is now)."""
        self.busy = path
        threading.Thread(target=self._work, args=(service, dict(changes)), daemon=True,
                         name='tire-file').start()
        self._timer = self.node.create_timer(0.02, self._deliver,
                                             clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _work(self, service: Any, changes: dict[str, Any]) -> None:
        try:
            result: Change | ParameterError = prepare_change(service, changes)
        except ParameterError as exc:
            result = exc
        except Exception as exc:  # noqa: BLE001 - a worker never dies silently
            result = ParameterError('tire_file', self.busy, f'{type(exc).__name__}: {exc}')
        with self._lock:
            self._done = (changes, result)

    def _deliver(self) -> None:
        with self._lock:
            done, self._done = self._done, None
        if done is None:
            return
        self.node.destroy_timer(self._timer)
        self._timer, self.busy = None, None
        changes, result = done
        if isinstance(result, ParameterError):
            self.failed(changes, result)
        elif result is not None:
            self.ready(result)
