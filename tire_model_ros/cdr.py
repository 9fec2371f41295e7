"""The serialized (CDR) form of the tire node's messages, read and written with ``struct``.

The node takes its inputs and gives its outputs as serialized messages: rclpy's own
conversion between a serialized message and a Python message object (a nested object
per header, stamp and vector) costs it more than the tire model does, message for
message. This module reads the few fields the node uses straight from the bytes and
writes the ``WrenchStamped`` it publishes in one ``struct.pack``.

The format is the ROS 2 middlewares' plain CDR (OMG XCDR version 1): a 4-byte
encapsulation header (``00 01 00 00`` little-endian, ``00 00 00 00`` big-endian), then
the fields in order, each aligned to its size counted from the end of that header. A
``std_msgs/Header`` is ``int32 sec, uint32 nanosec, uint32 length, frame_id bytes,
NUL``; the float64 fields that follow start at the next multiple of 8.

The readers return None for anything else (another encapsulation, too few bytes): the
node then falls back to rclpy's deserialization, so no input is misread. The node also
checks, once at start-up, that rclpy reads what :class:`WrenchStampedWriter` writes and
that these readers read what rclpy writes, and uses rclpy's messages if not.
"""

from __future__ import annotations

import struct

#: Plain CDR, little-endian (the encapsulation header every ROS 2 middleware writes on
#: x86 and arm64 machines).
CDR_LE = b'\x00\x01\x00\x00'
_HEADER = {1: struct.Struct('<iII'), 0: struct.Struct('>iII')}  # sec, nanosec, length
_VECTOR3 = {1: struct.Struct('<3d'), 0: struct.Struct('>3d')}
_DOUBLE = {1: struct.Struct('<d'), 0: struct.Struct('>d')}
_ENCAPSULATION = 4
_STRING_AT = 12  # the frame_id bytes, after sec, nanosec and length (from the header's end)


def _payload(data: bytes) -> tuple[int, int, int, int] | None:
    """Return (byte order key, sec, nanosec, offset of the first float64) or None."""
    if len(data) < _ENCAPSULATION + _STRING_AT + 1 or data[0] != 0 or data[1] > 1:
        return None
    order = data[1]
    sec, nanosec, length = _HEADER[order].unpack_from(data, _ENCAPSULATION)
    if length < 1:  # a CDR string always counts its terminating NUL
        return None
    return order, sec, nanosec, _ENCAPSULATION + ((_STRING_AT + length + 7) & ~7)


def read_vector3_stamped(data: bytes) -> tuple[int, int, float, float, float] | None:
    """Read ``(sec, nanosec, x, y, z)`` of a serialized ``geometry_msgs/Vector3Stamped``.

    Returns None if ``data`` is not plain CDR of at least the right length.
    """
    head = _payload(data)
    if head is None or len(data) < head[3] + 24:
        return None
    order, sec, nanosec, offset = head
    x, y, z = _VECTOR3[order].unpack_from(data, offset)
    return sec, nanosec, x, y, z


def read_wrench_stamped_force_z(data: bytes) -> tuple[int, int, float] | None:
    """Read ``(sec, nanosec, wrench.force.z)`` of a serialized ``WrenchStamped``.

    Returns None if ``data`` is not plain CDR of at least the right length.
    """
    head = _payload(data)
    if head is None or len(data) < head[3] + 48:
        return None
    order, sec, nanosec, offset = head
    return sec, nanosec, _DOUBLE[order].unpack_from(data, offset + 16)[0]


class WrenchStampedWriter:
    """Write ``geometry_msgs/WrenchStamped`` messages of one ``frame_id`` as plain CDR."""

    def __init__(self, frame_id: str) -> None:
        name = frame_id.encode('utf-8') + b'\x00'
        pad = -(_STRING_AT + len(name)) % 8
        self._string = struct.pack('<I', len(name)) + name + bytes(pad)
        self._struct = struct.Struct(f'<4siI{len(self._string)}s6d')

    def __call__(self, sec: int, nanosec: int, fx: float, fy: float, fz: float,
                 mx: float, my: float, mz: float) -> bytes:
        """Return the serialized message: stamp, this frame_id, force [N], torque [N m]."""
        return self._struct.pack(CDR_LE, sec, nanosec, self._string, fx, fy, fz, mx, my, mz)
