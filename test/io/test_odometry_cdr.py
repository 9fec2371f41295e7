"""The Odometry codec (wheel states) against rclpy's own serialization of nav_msgs/Odometry."""

import struct

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros.io import cdr

serialization = pytest.importorskip('rclpy.serialization')
nav = pytest.importorskip('nav_msgs.msg')
deserialize_message, serialize_message = (serialization.deserialize_message,
                                          serialization.serialize_message)
Odometry = nav.Odometry

# multi-byte UTF-8 included (st.characters draws from the whole of Unicode)
frame_ids = st.text(st.characters(blacklist_categories=['Cs'], blacklist_characters='\x00'),
                    max_size=30)
floats = st.floats(width=64)  # NaN and infinities included
secs = st.integers(-2**31, 2**31 - 1)
nanosecs = st.integers(0, 2**32 - 1)
thirteen = st.tuples(*[floats] * 13)
SETTINGS = settings(max_examples=200, deadline=None)


def bits(values):
    """Floats as their bytes: NaN equal to NaN, -0.0 different from 0.0."""
    return [struct.pack('<d', v) if isinstance(v, float) else v for v in values]


def odometry(sec, nanosec, frame, child, values, covariance=0.0):
    m = Odometry()
    m.header.stamp.sec, m.header.stamp.nanosec = sec, nanosec
    m.header.frame_id, m.child_frame_id = frame, child
    p, o = m.pose.pose.position, m.pose.pose.orientation
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    (p.x, p.y, p.z, o.x, o.y, o.z, o.w, lin.x, lin.y, lin.z, ang.x, ang.y, ang.z) = values
    m.pose.covariance = [covariance + i for i in range(36)]
    m.twist.covariance = [-covariance - i for i in range(36)]
    return m


def fields_of(m):
    p, o = m.pose.pose.position, m.pose.pose.orientation
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    return (m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id, m.child_frame_id,
            p.x, p.y, p.z, o.x, o.y, o.z, o.w, lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)


def flat(read):
    return (read.sec, read.nanosec, read.frame_id, read.child_frame_id, *read.position,
            *read.orientation, *read.linear, *read.angular)


def big_endian_odometry(sec, nanosec, frame, child, values, covariance=1.5):
    """Plain CDR, big-endian, laid out by hand from the OMG CDR rules (origin after 4 bytes)."""
    body = struct.pack('>iI', sec, nanosec)
    for text in (frame, child):
        name = text.encode() + b'\x00'
        body += bytes(-len(body) % 4) + struct.pack('>I', len(name)) + name
    body += bytes(-len(body) % 8)
    body += struct.pack('>7d', *values[:7]) + struct.pack('>36d', *[covariance] * 36)
    body += struct.pack('>6d', *values[7:]) + struct.pack('>36d', *[covariance] * 36)
    return b'\x00\x00\x00\x00' + body


@SETTINGS
@given(secs, nanosecs, frame_ids, frame_ids, thirteen, floats)
def test_odometry_read_as_rclpy_wrote_it(sec, nanosec, frame, child, values, cov):
    data = serialize_message(odometry(sec, nanosec, frame, child, values, cov))
    read = cdr.read_odometry(data)
    assert bits(flat(read)) == bits((sec, nanosec, frame, child, *values))
    stamp, f, c, doubles = cdr.decode_odometry(data)
    assert stamp == sec * 1_000_000_000 + nanosec and (f, c) == (frame, child)
    assert bits(doubles) == bits(values)


@SETTINGS
@given(secs, nanosecs, frame_ids, frame_ids, thirteen)
def test_odometry_written_as_rclpy_reads_and_writes_it(sec, nanosec, frame, child, values):
    data = cdr.OdometryWriter(frame, child)(sec, nanosec, values[:3], values[3:7],
                                            values[7:10], values[10:])
    back = deserialize_message(data, Odometry)
    assert bits(fields_of(back)) == bits((sec, nanosec, frame, child, *values))
    assert list(back.pose.covariance) == [0.0] * 36 == list(back.twist.covariance)
    ours = serialize_message(back)
    assert len(data) == len(ours) and data[:4] == ours[:4] == cdr.CDR_LE


@SETTINGS
@given(secs, nanosecs, frame_ids, frame_ids, thirteen)
def test_big_endian_read_as_rclpy_reads_it(sec, nanosec, frame, child, values):
    data = big_endian_odometry(sec, nanosec, frame, child, values)
    m = deserialize_message(data, Odometry)
    assert bits(fields_of(m)) == bits((sec, nanosec, frame, child, *values))
    assert bits(flat(cdr.read_odometry(data))) == bits(fields_of(m))


def test_truncated_or_foreign_bytes_are_not_read():
    values = tuple(float(i) for i in range(13))
    good = serialize_message(odometry(3, 4, 'odom', 'front_left_wheel', values))
    assert cdr.read_odometry(good) is not None
    for n in range(len(good)):
        assert cdr.read_odometry(good[:n]) is None, n
        with pytest.raises(cdr.UndecodableMessage):
            cdr.decode_odometry(good[:n])
    big = big_endian_odometry(3, 4, 'odom', 'w', values)
    for n in range(len(big)):
        assert cdr.read_odometry(big[:n]) is None, n
    for encapsulation in (b'\x00\x07\x00\x00', b'\x00\x06\x00\x00', b'\x01\x01\x00\x00',
                          b'\x00\x0b\x00\x00'):
        assert cdr.read_odometry(encapsulation + good[4:]) is None
    # frame_id: empty (no NUL), running past the end, or without its NUL
    for length in (0, 2**32 - 1, 4):
        assert cdr.read_odometry(good[:12] + struct.pack('<I', length) + good[16:]) is None
    # child_frame_id (raw offset 24: 'odom\0' ends at 12 + 5 from the origin, aligned to 4
    # that is 20, plus the 4 encapsulation bytes): the same three, and bad UTF-8
    at = 4 + 20
    assert good[at:at + 4] == struct.pack('<I', len('front_left_wheel') + 1)
    for length in (0, 2**32 - 1, 3):
        assert cdr.read_odometry(good[:at] + struct.pack('<I', length) + good[at + 4:]) is None
    bad_utf8 = bytearray(good)
    bad_utf8[at + 4] = 0xff
    assert cdr.read_odometry(bytes(bad_utf8)) is None
    # another message's bytes: a WrenchStamped is too short to be an Odometry
    wrench = cdr.WrenchStampedWriter('odom')(1, 2, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
    assert cdr.read_odometry(wrench) is None


def test_many_decoded_at_once_equal_one_by_one():
    rng = np.random.default_rng(3)
    rows = rng.normal(size=(50, 13))
    stamps = rng.integers(0, 2**31, size=50) * 1_000_000_000 + rng.integers(0, 10**9, size=50)
    # rclpy leaves the padding bytes uninitialised: the batch must not depend on them
    raws = [serialize_message(odometry(int(s // 10**9), int(s % 10**9), 'odom', 'rl_wheel',
                                       tuple(r))) for s, r in zip(stamps, rows)]
    got_stamps, got, frames = cdr.decode_odometry_many(raws)
    np.testing.assert_array_equal(got_stamps, stamps)
    np.testing.assert_array_equal(got, rows)
    assert frames == [('odom', 'rl_wheel')] * 50
    # mixed frame ids of one length, and mixed byte orders: one by one, the same values
    mixed = raws[:2] + [serialize_message(odometry(1, 2, 'odom', 'rr_wheel', tuple(rows[2])))]
    mixed.append(big_endian_odometry(1, 2, 'map', 'xx', tuple(rows[3])))
    s, v, f = cdr.decode_odometry_many(mixed)
    np.testing.assert_array_equal(v, rows[:4])
    assert f == [('odom', 'rl_wheel')] * 2 + [('odom', 'rr_wheel'), ('map', 'xx')]
    assert s[2] == 1_000_000_002
    empty = cdr.decode_odometry_many([])
    assert empty[0].shape == (0,) and empty[1].shape == (0, 13) and empty[2] == []
    with pytest.raises(cdr.UndecodableMessage, match='nav_msgs/Odometry'):
        cdr.decode_odometry_many(raws[:3] + [raws[3][:-1]])


def test_encoded_rows_are_what_rclpy_reads():
    rng = np.random.default_rng(4)
    rows = rng.normal(size=(20, 13))
    stamps = np.arange(20, dtype=np.int64) * 1_000_000 + 3 * 1_000_000_000
    raws = cdr.encode_odometry(stamps, 'odom', 'fl_wheel_\u00e9\u6f22', rows)
    for stamp, row, raw in zip(stamps, rows, raws):
        m = deserialize_message(raw, Odometry)
        assert fields_of(m) == (int(stamp // 10**9), int(stamp % 10**9), 'odom',
                                'fl_wheel_\u00e9\u6f22', *row)
    writer = cdr.OdometryWriter('odom', 'fl_wheel_\u00e9\u6f22')
    assert raws[5] == writer(3, 5_000_000, rows[5, :3], rows[5, 3:7], rows[5, 7:10],
                             rows[5, 10:])
    s, v, _ = cdr.decode_odometry_many(raws)
    np.testing.assert_array_equal(s, stamps)
    np.testing.assert_array_equal(v, rows)
    with pytest.raises(ValueError, match='shape'):
        cdr.encode_odometry(stamps, 'odom', 'w', rows[:, :12])
