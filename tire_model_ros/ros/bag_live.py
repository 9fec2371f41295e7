"""
Play a bag onto live topics and record live topics into a bag (rclpy, real DDS).

For machines without ``ros2 bag``, and for the live regression tests. Messages travel as
serialized CDR, so any message type whose Python package is installed can be played and
recorded without being decoded.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
import importlib
from pathlib import Path
import shutil
import time
from typing import Any

from .shutdown import REQUEST, request_on_signal
from ..io.bags import bag_topics, BagError, BagWriter, read_messages

#: Seconds between two flushes of a recording into its file (a crash loses at most this).
FLUSH_PERIOD = 0.5


def message_class(msgtype: str) -> Any:
    """Import the rclpy message class of ``pkg/msg/Type`` (BagError if not installed)."""
    try:
        pkg, kind, name = msgtype.split('/')
        return getattr(importlib.import_module(f'{pkg}.{kind}'), name)
    except (ValueError, ImportError, AttributeError):
        raise BagError(f'message type {msgtype}: no Python package provides it here'
                       ) from None


def _qos(depth: int) -> Any:
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


class Interrupted(Exception):
    """A signal (SIGINT, SIGTERM) ended a wait before anything was played or recorded."""


def _init(node: Any, name: str) -> tuple[Any, bool]:
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    if node is not None:
        return node, False
    request_on_signal()  # rclpy's handlers would raise inside its callbacks
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    return rclpy.create_node(name), True


def _spin_briefly(node: Any, seconds: float) -> None:
    import rclpy
    try:
        rclpy.spin_once(node, timeout_sec=seconds)
    except Exception:  # noqa: BLE001 - a context shut down by a signal: the loop ends
        if not REQUEST.requested:
            raise


def play(path: str | Path, rate: float = 1.0, clock: bool = False,
         topics: Sequence[str] | None = None, wait_for_subscribers: float = 0.0,
         node: Any = None, ready: Callable[[], bool] | None = None) -> int:
    """
    Publish a bag's messages at their recorded timing; returns the number published.

    ``rate`` scales time (2 = twice as fast). ``clock`` also publishes ``/clock`` with each
    message's log time, for ``use_sim_time`` subscribers. With ``wait_for_subscribers`` > 0,
    waits up to that many seconds for every played topic to have a subscriber, and then
    for ``ready()`` (if given) to hold, spinning ``node``. A publisher can see its
    subscriber before the subscriber has matched the publisher (discovery is not
    symmetric), and a message sent in between may come late, after messages of other
    topics sent behind it: ``ready`` lets a caller who can see the subscriber's side (the
    tire node's diagnostics count the publishers of its inputs) wait for that too. A
    signal during the wait raises :class:`Interrupted`; one while playing stops it (the
    count so far is returned).
    """
    import rclpy
    if not (0 < rate < float('inf')):
        raise ValueError(f'rate = {rate}: must be a finite number > 0')
    if not (0 <= wait_for_subscribers <= 3600):
        raise ValueError(f'wait_for_subscribers = {wait_for_subscribers}: must be between 0 '
                         'and 3600 s')
    types = {t: m for t, m in bag_topics(path).items() if topics is None or t in topics}
    if topics:
        for t in topics:
            if t not in types:
                raise BagError(f'{path}: has no topic {t}')
    node, own = _init(node, 'tire_model_bag_play')
    try:
        pubs = {t: node.create_publisher(message_class(m), t, _qos(1000))
                for t, m in types.items()}
        clock_pub = None
        if clock:
            from rosgraph_msgs.msg import Clock
            clock_pub = node.create_publisher(Clock, '/clock', 10)
            clock_msg = Clock()
        end = time.monotonic() + wait_for_subscribers
        while wait_for_subscribers and time.monotonic() < end and not all(
                p.get_subscription_count() for p in pubs.values()):
            if REQUEST.requested:
                raise Interrupted('interrupted while waiting for subscribers')
            _spin_briefly(node, 0.02)
        while ready is not None and time.monotonic() < end and not ready():
            if REQUEST.requested:
                raise Interrupted('interrupted while waiting for the subscribers to match')
            _spin_briefly(node, 0.02)
        count = 0
        start_wall = start_log = None
        for topic, _, log_ns, raw in read_messages(path, list(types)):
            if REQUEST.requested:
                break
            if start_log is None:
                start_wall, start_log = time.monotonic(), log_ns
            due = start_wall + (log_ns - start_log) * 1e-9 / rate
            delay = due - time.monotonic()
            if delay > 0:
                REQUEST.event.wait(delay)
                if REQUEST.requested:
                    break
            if clock_pub is not None:
                clock_msg.clock.sec, clock_msg.clock.nanosec = divmod(log_ns, 1_000_000_000)
                clock_pub.publish(clock_msg)
            pubs[topic].publish(bytes(raw))
            count += 1
        return count
    finally:
        if own:
            node.destroy_node()
            rclpy.try_shutdown()


def record(path: str | Path, topics: Sequence[str], duration: float | None = None,
           count: int | None = None, storage: str = 'mcap', discovery_timeout: float = 10.0,
           node: Any = None, on_ready: Callable[[], None] | None = None) -> int:
    """
    Record ``topics`` into a new bag until ``duration`` s pass or ``count`` messages came.

    Topic types are discovered from the graph: it waits up to ``discovery_timeout`` s for
    every topic to have a publisher (BagError if one has none by then) and for the
    subscriptions to match; ``duration`` counts from then, when ``on_ready`` is called.
    A signal during the wait raises :class:`Interrupted` (no bag); one while recording
    stops it and the bag is completed. Log times are the node clock's receive times.
    Returns the number of messages recorded.

    Messages are written as they come, and every :data:`FLUSH_PERIOD` seconds what was
    written goes into the file as a complete chunk, so memory stays flat and a recorder
    killed at any point (``kill -9``) loses at most that last period: the bag is then
    made readable again by ``tire-model bag reindex`` (:mod:`..io.bag_reindex`).
    """
    import rclpy
    for name, value, low in (('duration', duration, 0.0), ('count', count, 1)):
        if value is not None and not (low <= value < float('inf')):
            raise ValueError(f'{name} = {value}: must be a finite number >= {low:g}')
    if not (0 <= discovery_timeout <= 3600):
        raise ValueError(f'discovery_timeout = {discovery_timeout}: must be between 0 and '
                         '3600 s')
    if Path(path).exists():
        raise BagError(f'{path}: already exists (rosbag2 writes a new directory)')
    node, own = _init(node, 'tire_model_bag_record')
    try:
        types: dict[str, str] = {}
        end = time.monotonic() + discovery_timeout
        while len(types) < len(topics) and time.monotonic() < end:
            if REQUEST.requested:
                raise Interrupted('interrupted while waiting for publishers')
            for name, kinds in node.get_topic_names_and_types():
                if name in topics and kinds:
                    types[name] = kinds[0]
            _spin_briefly(node, 0.05)
        missing = [t for t in topics if t not in types]
        if missing:
            raise BagError(f'{path}: no publisher of {missing} within {discovery_timeout} s '
                           '(--wait)')
        try:
            return _record_into(node, path, storage, types, end, duration, count, on_ready)
        except Interrupted:   # before the recording began: no bag, as documented
            shutil.rmtree(path, ignore_errors=True)
            raise
    finally:
        if own:
            node.destroy_node()
            rclpy.try_shutdown()


def _record_into(node: Any, path: str | Path, storage: str, types: dict[str, str],
                 end: float, duration: float | None, count: int | None,
                 on_ready: Callable[[], None] | None) -> int:
    """Record ``types`` (topic -> type) into a new bag as the messages come (``record``)."""
    with BagWriter(path, storage) as writer:
        for t, m in types.items():
            writer.ensure(t, m)
        clock = node.get_clock()
        received = [0]

        def store(raw: bytes, t: str, m: str) -> None:
            writer.write(t, m, clock.now().nanoseconds, raw)
            received[0] += 1

        subs = [node.create_subscription(
            message_class(m), t, lambda raw, t=t, m=m: store(raw, t, m), _qos(1000),
            raw=True) for t, m in types.items()]
        while time.monotonic() < end and not all(s.get_publisher_count() for s in subs):
            if REQUEST.requested:
                raise Interrupted('interrupted while waiting for publishers')
            _spin_briefly(node, 0.02)
        if on_ready is not None:
            on_ready()
        stop = None if duration is None else time.monotonic() + duration
        flushed = time.monotonic()
        spin = _busy_spinner(node, count, received)
        try:
            while (not REQUEST.requested and (stop is None or time.monotonic() < stop)
                   and (count is None or received[0] < count)):
                spin(0.05)
                if time.monotonic() - flushed >= FLUSH_PERIOD:
                    writer.flush()
                    flushed = time.monotonic()
        finally:
            for sub in subs:   # nothing more comes in while the bag is completed
                node.destroy_subscription(sub)
            spin(None)
    return received[0]


def _busy_spinner(node: Any, count: int | None, received: list[int]
                  ) -> Callable[[float | None], None]:
    """
    Return ``spin(seconds)``: run ``node``'s callbacks for up to that long (None: done).

    One executor for the whole recording (the events executor where there is one, as the
    tire node uses), each call running every callback that is ready: ``spin_once`` adds
    and removes the node for each message, which at a few kHz is most of the recorder's
    time and makes it drop messages.
    """
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.task import Future
    try:   # the node's own executor: a callback costs a fraction of the single one's
        from rclpy.experimental import EventsExecutor
        executor = EventsExecutor(context=node.context)
    except ImportError:
        executor = SingleThreadedExecutor(context=node.context)
    current = [Future()]

    def end_call() -> None:
        current[0].set_result(True)

    # the events executor's bounded spin does not return by its timeout while messages
    # keep coming: a timer and a signal end each call by completing its future
    REQUEST.on_wake(end_call)
    timer = node.create_timer(0.05, end_call)
    executor.add_node(node)

    def spin(seconds: float | None) -> None:
        if seconds is None:
            node.destroy_timer(timer)
            executor.remove_node(node)
            executor.shutdown()
            return
        current[0] = Future()
        if REQUEST.requested or (count is not None and received[0] >= count):
            return
        try:
            executor.spin_until_future_complete(current[0], timeout_sec=seconds)
        except Exception:  # noqa: BLE001 - a context shut down by a signal: the loop ends
            if not REQUEST.requested:
                raise

    return spin
