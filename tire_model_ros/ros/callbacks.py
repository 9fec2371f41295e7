"""
The tire node's message callbacks: serialized messages in, serialized wrenches out.

The hot path: no allocation of parameters, no validation beyond the serving layer's.
Every callback is built by :func:`guarded`, the one place that turns an unexpected
exception into a counted and logged problem of the wheel (a callback must never raise:
the EventsExecutor calls it from C++).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from . import message_io
from ..serving.channels import WheelChannel


def guarded(serve: Callable[[bytes], None], ch: WheelChannel, context: Any,
            logger: Any) -> Callable[[bytes], None]:
    """
    Return ``serve`` as a callback that never raises.

    An exception is wheel ``ch``'s problem (``rejected``, with the exception's type and
    text), logged at most every 5 s; while the context shuts down, publishing is over and
    an exception is no error.
    """
    def callback(data: bytes) -> None:
        try:
            serve(data)
        except Exception as exc:  # a callback never raises; count and report
            if not context.ok():
                return
            ch.problem('rejected', f'internal error: {type(exc).__name__}: {exc}', None)
            logger.error(ch.last_problem, throttle_duration_sec=5.0)
    return callback


def kinematics_callback(service: Any, ch: WheelChannel, pub: Any, writers: dict[str, Any],
                        fast: bool) -> Callable[[bytes], None]:
    """Return the serve step of ``W/kinematics``: slips in, the wrench of ``writers`` out."""
    read = message_io.kinematics_reader(fast)

    def serve(data: bytes) -> None:
        try:
            sec, nanosec, kappa, alpha, gamma = read(data)
        except message_io.UndecodableMessage as exc:
            service.on_undecodable(ch, 'kinematics', str(exc))
            return
        _, w = service.on_kinematics(ch, sec * 1_000_000_000 + nanosec, kappa, alpha, gamma)
        if w is not None:
            pub.publish(writers[ch.name](sec, nanosec, *w))
    return serve


def state_callback(service: Any, ch: WheelChannel, pub: Any, writers: Any, fast: bool,
                   marker_frames: dict[str, str]) -> Callable[[bytes], None]:
    """Return the serve step of ``W/state``: the wheel's state in, its wrench out."""
    read = message_io.state_reader(fast)

    def serve(data: bytes) -> None:
        try:
            m = read(data)
        except message_io.UndecodableMessage as exc:
            service.on_undecodable(ch, 'state', str(exc))
            return
        stamp = m.sec * 1_000_000_000 + m.nanosec
        frame = service.state_frame_id(ch, m.frame_id, m.child_frame_id, stamp)
        if frame is None:   # an over-long frame id: refused, with the reason
            return
        _, w = service.on_state(ch, stamp, m.position, m.orientation, m.linear, m.angular)
        if w is None:
            return
        marker_frames[ch.name] = m.frame_id
        pub.publish(writers.get(frame)(m.sec, m.nanosec, *w))
    return serve


def load_callback(service: Any, ch: WheelChannel, fast: bool) -> Callable[[bytes], None]:
    """Return the callback of ``W/load``: anything it cannot read is an undecodable load."""
    read = message_io.load_reader(fast)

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
