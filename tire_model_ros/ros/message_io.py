"""
How the tire node reads its input messages and writes its wrenches.

The node subscribes with ``raw=True`` and publishes bytes: :mod:`tire_model_ros.io.cdr`
reads and writes the serialized messages directly, which is the node's fast path. This
module checks once, against rclpy's own serialization, that the fast path means the
same messages for the middleware in use, and supplies rclpy's (de)serialization where
it does not: for any message the CDR readers do not accept (say, another encapsulation)
and for every message if the check fails.
"""

from __future__ import annotations

from collections.abc import Callable
import math

from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock

from ..io import cdr
from ..io.cdr import OdometryFields, UndecodableMessage

KinematicsReader = Callable[[bytes], tuple[int, int, float, float, float]]
StateReader = Callable[[bytes], OdometryFields]
LoadReader = Callable[[bytes], tuple[int, int, float]]
WrenchWriter = Callable[[int, int, float, float, float, float, float, float],
                        'bytes | WrenchStamped']


def _deserialize(data: bytes, msg_type: type) -> object:
    try:
        return deserialize_message(data, msg_type)
    except Exception as exc:  # noqa: BLE001 - rclpy raises several kinds here
        raise UndecodableMessage(
            f'cannot deserialize {len(data)} bytes as {msg_type.__name__}: '
            f'{type(exc).__name__}: {exc}') from None


def _kinematics_fallback(data: bytes) -> tuple[int, int, float, float, float]:
    msg = _deserialize(data, Vector3Stamped)
    stamp, v = msg.header.stamp, msg.vector
    return stamp.sec, stamp.nanosec, v.x, v.y, v.z


def _load_fallback(data: bytes) -> tuple[int, int, float]:
    msg = _deserialize(data, WrenchStamped)
    stamp = msg.header.stamp
    return stamp.sec, stamp.nanosec, msg.wrench.force.z


def _state_fallback(data: bytes) -> OdometryFields:
    msg = _deserialize(data, Odometry)
    stamp, pose, twist = msg.header.stamp, msg.pose.pose, msg.twist.twist
    p, q, v, w = pose.position, pose.orientation, twist.linear, twist.angular
    return OdometryFields(stamp.sec, stamp.nanosec, msg.header.frame_id, msg.child_frame_id,
                          (p.x, p.y, p.z), (q.x, q.y, q.z, q.w), (v.x, v.y, v.z),
                          (w.x, w.y, w.z))


def _reader(fast: bool, read: Callable[[bytes], tuple | None],
            fallback: Callable[[bytes], tuple]) -> Callable[[bytes], tuple]:
    if not fast:
        return fallback

    def reader(data: bytes) -> tuple:
        values = read(data)
        return fallback(data) if values is None else values
    return reader


def kinematics_reader(fast: bool) -> KinematicsReader:
    """
    Return a reader of serialized ``Vector3Stamped``: ``(sec, nanosec, x, y, z)``.

    It raises :class:`UndecodableMessage` for bytes that are no such message.
    """
    return _reader(fast, cdr.read_vector3_stamped, _kinematics_fallback)


def load_reader(fast: bool) -> LoadReader:
    """
    Return a reader of serialized ``WrenchStamped``: ``(sec, nanosec, force.z)``.

    It raises :class:`UndecodableMessage` for bytes that are no such message.
    """
    return _reader(fast, cdr.read_wrench_stamped_force_z, _load_fallback)


def state_reader(fast: bool) -> StateReader:
    """
    Return a reader of serialized ``nav_msgs/Odometry``: :class:`~.cdr.OdometryFields`.

    It raises :class:`UndecodableMessage` for bytes that are no such message.
    """
    return _reader(fast, cdr.read_odometry, _state_fallback)


class _MessageWriter:
    """Fill one reused ``WrenchStamped`` (what the node publishes without the fast path)."""

    def __init__(self, frame_id: str) -> None:
        self.msg = WrenchStamped()
        self.msg.header.frame_id = frame_id

    def __call__(self, sec: int, nanosec: int, fx: float, fy: float, fz: float,
                 mx: float, my: float, mz: float) -> WrenchStamped:
        msg = self.msg
        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        force, torque = msg.wrench.force, msg.wrench.torque
        force.x, force.y, force.z, torque.x, torque.y, torque.z = fx, fy, fz, mx, my, mz
        return msg


def wrench_writer(frame_id: str, fast: bool) -> WrenchWriter:
    """Return a writer of the wrench messages of ``frame_id`` (bytes on the fast path)."""
    return cdr.WrenchStampedWriter(frame_id) if fast else _MessageWriter(frame_id)


class FrameWriters:
    """
    The wrench writers of the frame ids the states name, bounded in count and bytes.

    The ids come from the senders: a writer is kept per id for the next message of that
    frame, at most ``max_entries`` of them and ``max_bytes`` of ids in all (the service
    refuses ids longer than its ``MAX_FRAME_ID``); past either bound the cache starts
    afresh, so a stream of distinct ids costs a bounded, reused amount of memory.
    """

    def __init__(self, fast: bool, max_entries: int = 256, max_bytes: int = 64 * 1024) -> None:
        self.fast = fast
        self.max_entries, self.max_bytes = max_entries, max_bytes
        self._writers: dict[str, WrenchWriter] = {}
        self.bytes = 0   #: UTF-8 bytes of the ids held

    def __len__(self) -> int:
        """Return the number of writers held."""
        return len(self._writers)

    def get(self, frame: str) -> WrenchWriter:
        """Return the writer of ``frame`` (made and kept if new)."""
        writer = self._writers.get(frame)
        if writer is None:
            size = len(frame.encode('utf-8', 'surrogatepass'))
            if (len(self._writers) >= self.max_entries
                    or self.bytes + size > self.max_bytes):
                self._writers.clear()
                self.bytes = 0
            writer = self._writers[frame] = wrench_writer(frame, self.fast)
            self.bytes += size
        return writer


def clock_seconds(data: bytes) -> int:
    """Return ``clock.sec`` of a serialized ``rosgraph_msgs/Clock`` (0 if unreadable)."""
    sec = cdr.read_time_sec(data)
    if sec is None:
        try:
            sec = deserialize_message(data, Clock).clock.sec
        except Exception:  # noqa: BLE001 - not a clock: nothing to count
            return 0
    return sec


def fast_path_matches() -> bool:
    """
    Tell whether rclpy's serialization and :mod:`tire_model_ros.io.cdr` agree here.

    Checked on probe messages with a stamp, a multi-byte frame_id and distinct values in
    every field: rclpy must read the writer's bytes back as the same message, and the
    readers must read rclpy's bytes as the same values.
    """
    stamp, frame = (-7, 123_456_789), 'probe_\u00e9'
    values = (1.5, -2.25, 3.125, -4.0e-3, 5.0e6, -6.0e-300)
    try:
        back = deserialize_message(cdr.WrenchStampedWriter(frame)(*stamp, *values),
                                   WrenchStamped)
        f, t = back.wrench.force, back.wrench.torque
        written = ((back.header.stamp.sec, back.header.stamp.nanosec), back.header.frame_id,
                   (f.x, f.y, f.z, t.x, t.y, t.z)) == (stamp, frame, values)
        kin = Vector3Stamped()
        kin.header.stamp.sec, kin.header.stamp.nanosec = stamp
        kin.header.frame_id = frame
        kin.vector.x, kin.vector.y, kin.vector.z = values[:3]
        load = WrenchStamped()
        load.header = kin.header
        load.wrench.force.x, load.wrench.force.y, load.wrench.force.z = values[3:]
        load.wrench.torque.x = math.pi
        odom = Odometry()
        odom.header = kin.header
        odom.child_frame_id = 'wheel_\u00fc'
        pose, twist = odom.pose.pose, odom.twist.twist
        pose.position.x, pose.position.y, pose.position.z = values[:3]
        q = pose.orientation
        q.x, q.y, q.z, q.w = values[2:]
        twist.linear.x, twist.linear.y, twist.linear.z = values[3:]
        twist.angular.x, twist.angular.y, twist.angular.z = values[:3]
        odom.pose.covariance[0] = odom.twist.covariance[35] = math.e
        expected = cdr.OdometryFields(*stamp, frame, 'wheel_\u00fc', values[:3], values[2:],
                                      values[3:], values[:3])
        read = (cdr.read_vector3_stamped(serialize_message(kin)) == (*stamp, *values[:3])
                and cdr.read_wrench_stamped_force_z(serialize_message(load))
                == (*stamp, values[5])
                and cdr.read_odometry(serialize_message(odom)) == expected)
    except Exception:  # noqa: BLE001 - any failure means: do not use the fast path
        return False
    return written and read
