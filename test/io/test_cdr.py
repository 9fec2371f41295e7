"""The node's serialized-message fast path against rclpy's own serialization."""

import math
import struct

from hypothesis import given, settings
from hypothesis import strategies as st
import pytest
from tire_model_ros.io import cdr

serialization = pytest.importorskip('rclpy.serialization')
geometry = pytest.importorskip('geometry_msgs.msg')
message_io = pytest.importorskip('tire_model_ros.ros.message_io')
deserialize_message, serialize_message = (serialization.deserialize_message,
                                          serialization.serialize_message)
Vector3Stamped, WrenchStamped = geometry.Vector3Stamped, geometry.WrenchStamped

frame_ids = st.text(st.characters(blacklist_categories=['Cs'], blacklist_characters='\x00'),
                    max_size=40)
floats = st.floats(width=64)  # NaN and infinities included: the node rejects them itself
secs = st.integers(-2**31, 2**31 - 1)
nanosecs = st.integers(0, 2**32 - 1)
SETTINGS = settings(max_examples=300, deadline=None)


def same(a, b):
    """Equal tuples, NaN equal to NaN, -0.0 different from 0.0 (bit for bit)."""
    def bits(v):
        return struct.pack('<d', v) if isinstance(v, float) else v
    return [bits(x) for x in a] == [bits(x) for x in b]


def kinematics(sec, nanosec, frame, x, y, z):
    m = Vector3Stamped()
    m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id = sec, nanosec, frame
    m.vector.x, m.vector.y, m.vector.z = x, y, z
    return m


def load(sec, nanosec, frame, wrench):
    m = WrenchStamped()
    m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id = sec, nanosec, frame
    f, t = m.wrench.force, m.wrench.torque
    f.x, f.y, f.z, t.x, t.y, t.z = wrench
    return m


def big_endian_vector3_stamped(sec, nanosec, frame, x, y, z):
    """Plain CDR, big-endian, laid out by hand from the OMG CDR rules."""
    name = frame.encode() + b'\x00'
    body = struct.pack('>iII', sec, nanosec, len(name)) + name
    body += bytes(-len(body) % 8)
    return b'\x00\x00\x00\x00' + body + struct.pack('>3d', x, y, z)


@SETTINGS
@given(secs, nanosecs, frame_ids, floats, floats, floats)
def test_kinematics_read_as_rclpy_wrote_them(sec, nanosec, frame, x, y, z):
    data = serialize_message(kinematics(sec, nanosec, frame, x, y, z))
    assert same(cdr.read_vector3_stamped(data), (sec, nanosec, x, y, z))


@SETTINGS
@given(secs, nanosecs, frame_ids, st.tuples(*[floats] * 6))
def test_load_read_as_rclpy_wrote_it(sec, nanosec, frame, wrench):
    data = serialize_message(load(sec, nanosec, frame, wrench))
    assert same(cdr.read_wrench_stamped_force_z(data), (sec, nanosec, wrench[2]))


@SETTINGS
@given(secs, nanosecs, frame_ids, st.tuples(*[floats] * 6))
def test_wrench_written_as_rclpy_reads_and_writes_it(sec, nanosec, frame, wrench):
    data = cdr.WrenchStampedWriter(frame)(sec, nanosec, *wrench)
    back = deserialize_message(data, WrenchStamped)
    f, t = back.wrench.force, back.wrench.torque
    assert (back.header.stamp.sec, back.header.stamp.nanosec) == (sec, nanosec)
    assert back.header.frame_id == frame
    assert same((f.x, f.y, f.z, t.x, t.y, t.z), wrench)
    ours = serialize_message(back)
    assert len(data) == len(ours) and data[:4] == ours[:4] == cdr.CDR_LE


@SETTINGS
@given(secs, nanosecs, frame_ids, floats, floats, floats)
def test_big_endian_read_as_rclpy_reads_it(sec, nanosec, frame, x, y, z):
    data = big_endian_vector3_stamped(sec, nanosec, frame, x, y, z)
    m = deserialize_message(data, Vector3Stamped)
    assert same(cdr.read_vector3_stamped(data), (sec, nanosec, x, y, z))
    assert same((m.header.stamp.sec, m.header.stamp.nanosec, m.vector.x, m.vector.y,
                 m.vector.z), (sec, nanosec, x, y, z))


def test_anything_else_is_left_to_rclpy():
    good = serialize_message(kinematics(3, 4, 'front_left', 0.1, 0.2, 0.3))
    good_load = serialize_message(load(3, 4, 'front_left', (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)))
    for n in range(len(good)):
        assert cdr.read_vector3_stamped(good[:n]) is None, n
    for n in range(len(good_load)):
        assert cdr.read_wrench_stamped_force_z(good_load[:n]) is None, n
    for encapsulation in (b'\x00\x07\x00\x00', b'\x00\x06\x00\x00', b'\x01\x01\x00\x00',
                          b'\x00\x0b\x00\x00'):
        assert cdr.read_vector3_stamped(encapsulation + good[4:]) is None
        assert cdr.read_wrench_stamped_force_z(encapsulation + good_load[4:]) is None
    empty_string = good[:12] + struct.pack('<I', 0) + good[16:]
    huge_string = good[:12] + struct.pack('<I', 2**32 - 1) + good[16:]
    assert cdr.read_vector3_stamped(empty_string) is None
    assert cdr.read_vector3_stamped(huge_string) is None


def xcdr2_vector3_stamped(sec, nanosec, frame, x, y, z):
    """XCDR version 2, plain, little-endian: 8-byte values aligned to 4 only."""
    name = frame.encode() + b'\x00'
    body = struct.pack('<iII', sec, nanosec, len(name)) + name
    body += bytes(-len(body) % 4)
    return b'\x00\x07\x00\x00' + body + struct.pack('<3d', x, y, z)


def test_readers_fall_back_to_rclpy():
    data = xcdr2_vector3_stamped(5, 6, 'ab', 0.5, -0.25, 0.125)
    assert cdr.read_vector3_stamped(data) is None
    assert message_io.kinematics_reader(True)(data) == (5, 6, 0.5, -0.25, 0.125)
    m = load(7, 8, 'x', (1.0, 2.0, 3.5, 4.0, 5.0, 6.0))
    xcdr2 = b'\x00\x07\x00\x00' + serialize_message(m)[4:]  # 'x\0' ends 8-aligned
    assert cdr.read_wrench_stamped_force_z(xcdr2) is None
    assert message_io.load_reader(True)(xcdr2) == (7, 8, 3.5)
    for read in (message_io.kinematics_reader(True), message_io.kinematics_reader(False),
                 message_io.load_reader(True), message_io.load_reader(False)):
        with pytest.raises(message_io.UndecodableMessage, match='cannot deserialize 8 bytes'):
            read(b'garbage!')


def test_without_the_fast_path_the_same_values_come_out():
    kin = serialize_message(kinematics(-1, 2, 'w', 0.1, -0.2, 0.3))
    lo = serialize_message(load(-1, 2, 'w', (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)))
    assert message_io.kinematics_reader(False)(kin) == message_io.kinematics_reader(True)(kin)
    assert message_io.load_reader(False)(lo) == message_io.load_reader(True)(lo) == (-1, 2, 3.0)
    wrench = (1.5, -2.0, 4000.0, 0.0, -0.0, math.pi)
    typed = message_io.wrench_writer('fl_tire', False)(9, 10, *wrench)
    fast = message_io.wrench_writer('fl_tire', True)(9, 10, *wrench)
    assert isinstance(typed, WrenchStamped) and isinstance(fast, bytes)
    assert deserialize_message(fast, WrenchStamped) == typed


def test_the_fast_path_matches_this_middleware():
    assert message_io.fast_path_matches()
