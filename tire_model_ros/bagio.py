"""rosbag2 bags (mcap and sqlite3) through the ``rosbags`` library, and fast CDR codecs.

Bags written here are ordinary rosbag2 bags (``metadata.yaml`` plus one storage file);
mcap files carry their message definitions and zstd-compressed chunks, so ``ros2 bag``
and the ``mcap`` tools read them. ``geometry_msgs/msg/Vector3Stamped`` and
``WrenchStamped``, the node's topics, are encoded and decoded here directly (little-endian
CDR, as rmw writes it): per message this is ~1 us against ~10 us through a generic
serializer, which is what makes bag replay fast. Tests hold these codecs byte-equal to
rosbags' own.

Every failure to read or write a bag raises :class:`BagError`, naming the file and the
problem.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from functools import lru_cache
from pathlib import Path
import struct
from typing import Any

import numpy as np

VECTOR3_STAMPED = 'geometry_msgs/msg/Vector3Stamped'
WRENCH_STAMPED = 'geometry_msgs/msg/WrenchStamped'
STORAGES = ('mcap', 'sqlite3')
_CDR_LE = b'\x00\x01\x00\x00'
_HEAD = struct.Struct('<iII')  # stamp.sec, stamp.nanosec, frame_id length (with its NUL)
# an mcap Message record: opcode, length, channel id, sequence, log time, publish time
_RECORD = struct.Struct('<BQHIQQ')


def _message_compression() -> Any:
    from rosbags.rosbag2 import CompressionMode
    return CompressionMode.MESSAGE


class BagError(Exception):
    """A bag could not be read or written; the message names the file and the problem."""


@lru_cache(maxsize=1)
def typestore() -> Any:
    """Return the rosbags type store of ROS 2 Jazzy's standard messages."""
    from rosbags.typesys import Stores, get_typestore
    return get_typestore(Stores.ROS2_JAZZY)


# -- CDR codecs ---------------------------------------------------------------------------
def _data_offset(frame_len: int) -> int:
    # doubles align to 8 bytes from the start of the data, i.e. after the 4-byte header
    return 4 + ((12 + frame_len + 7) & ~7)


def decode_stamped(raw: bytes | memoryview, count: int) -> tuple[int, tuple[float, ...]]:
    """Decode the stamp [ns] and first ``count`` doubles of a stamped geometry message.

    Works for Vector3Stamped (count 3) and WrenchStamped (count 6): a std_msgs/Header
    followed by doubles.
    """
    sec, nsec, n = _HEAD.unpack_from(raw, 4)
    return sec * 1_000_000_000 + nsec, struct.unpack_from(f'<{count}d', raw,
                                                          _data_offset(n))


def decode_many(raws: Sequence[bytes], count: int) -> tuple[np.ndarray, np.ndarray]:
    """Decode the stamps [ns] (n,) and doubles (n, count) of many stamped messages.

    Messages of one layout (the same frame_id length, as on one topic) are decoded as one
    numpy buffer; others one by one.
    """
    n = len(raws)
    if n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros((0, count))
    size = len(raws[0])
    frame_len = _HEAD.unpack_from(raws[0], 4)[2]
    off = _data_offset(frame_len)
    if off + 8 * count <= size and all(len(r) == size for r in raws):
        buf = np.frombuffer(b''.join(raws), dtype=np.uint8).reshape(n, size)
        if (buf[:, 12:16] == buf[0, 12:16]).all():
            sec = buf[:, 4:8].copy().view('<i4').reshape(n).astype(np.int64)
            nsec = buf[:, 8:12].copy().view('<u4').reshape(n).astype(np.int64)
            vals = buf[:, off:off + 8 * count].copy().view('<f8').reshape(n, count)
            return sec * 1_000_000_000 + nsec, vals
    decoded = [decode_stamped(r, count) for r in raws]
    return (np.array([d[0] for d in decoded], dtype=np.int64),
            np.array([d[1] for d in decoded], dtype=float).reshape(n, count))


def encode_stamped(stamps_ns: np.ndarray, frame_id: str, values: np.ndarray) -> list[bytes]:
    """Encode CDR messages of a std_msgs/Header and ``values.shape[1]`` doubles, one a row.

    ``values`` (n, 3) gives Vector3Stamped, (n, 6) WrenchStamped. All messages share one
    frame_id, so they share one layout and are built as one numpy buffer.
    """
    frame = frame_id.encode() + b'\x00'
    off = _data_offset(len(frame))
    n, width = values.shape
    size = off + 8 * width
    buf = np.zeros((n, size), dtype=np.uint8)
    buf[:, :4] = np.frombuffer(_CDR_LE, dtype=np.uint8)
    sec, nsec = np.divmod(np.asarray(stamps_ns, dtype=np.int64), 1_000_000_000)
    buf[:, 4:8] = sec.astype('<i4').view(np.uint8).reshape(n, 4)
    buf[:, 8:12] = nsec.astype('<u4').view(np.uint8).reshape(n, 4)
    buf[:, 12:16] = np.frombuffer(struct.pack('<I', len(frame)), dtype=np.uint8)
    buf[:, 16:16 + len(frame)] = np.frombuffer(frame, dtype=np.uint8)
    buf[:, off:] = np.ascontiguousarray(values, dtype='<f8').view(np.uint8).reshape(n, -1)
    flat = buf.tobytes()
    return [flat[i * size:(i + 1) * size] for i in range(n)]


# -- reading ------------------------------------------------------------------------------
def _open_reader(path: Path) -> Any:
    from rosbags.rosbag2 import Reader
    if not path.exists():
        raise BagError(f'{path}: no such bag')
    try:
        reader = Reader(path)
        reader.open()
    except Exception as exc:  # noqa: BLE001 - rosbags raises several kinds
        raise BagError(f'{path}: not a readable rosbag2 bag, or damaged or truncated '
                       f'({type(exc).__name__}: '
                       f'{exc})') from None
    return reader


def bag_topics(path: str | Path) -> dict[str, str]:
    """Map each topic of a bag to its message type."""
    reader = _open_reader(Path(path))
    try:
        return {c.topic: c.msgtype for c in reader.connections}
    finally:
        reader.close()


def read_messages(path: str | Path, topics: Sequence[str] | None = None
                  ) -> Iterator[tuple[str, str, int, bytes]]:
    """Yield ``(topic, msgtype, log_time_ns, raw_cdr)`` in log-time order.

    ``topics`` limits the topics read. A truncated or corrupt bag raises BagError when the
    damage is reached.
    """
    path = Path(path)
    reader = _open_reader(path)
    try:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        if not conns:  # rosbags reads an empty connection list as "all of them"
            return
        try:
            for conn, stamp, raw in reader.messages(connections=conns):
                yield conn.topic, conn.msgtype, stamp, raw
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001
            raise BagError(f'{path}: damaged or truncated ({type(exc).__name__}: {exc})'
                           ) from None
    finally:
        try:
            reader.close()
        except Exception:  # noqa: BLE001 - closing a damaged bag may fail too
            pass


# -- writing ------------------------------------------------------------------------------
class BagWriter:
    """Write a rosbag2 bag: ``with BagWriter(path) as w: w.write(topic, type, t, raw)``.

    ``storage`` is ``mcap`` (Jazzy's default; zstd chunk compression) or ``sqlite3``.
    """

    def __init__(self, path: str | Path, storage: str = 'mcap', compress: bool = True) -> None:
        from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
        if storage not in STORAGES:
            raise BagError(f'{path}: storage {storage!r} must be one of {list(STORAGES)}')
        self.path = Path(path)
        if self.path.exists():
            raise BagError(f'{self.path}: already exists (rosbag2 writes a new directory)')
        plugin = StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3
        self._writer = Writer(self.path, version=9, storage_plugin=plugin)
        if compress and storage == 'mcap':
            self._writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        self._conns: dict[str, Any] = {}

    def __enter__(self) -> BagWriter:
        try:
            self._writer.open()
        except Exception as exc:  # noqa: BLE001
            raise BagError(f'{self.path}: cannot create ({exc})') from None
        return self

    def __exit__(self, *exc: object) -> None:
        self._writer.close()

    def ensure(self, topic: str, msgtype: str) -> Any:
        """Add the topic's connection if it is new (a topic may have no message)."""
        conn = self._conns.get(topic)
        if conn is None:
            conn = self._conns[topic] = self._writer.add_connection(
                topic, msgtype, typestore=typestore())
        return conn

    def write(self, topic: str, msgtype: str, log_time_ns: int, raw: bytes) -> None:
        """Append one serialized message."""
        conn = self._conns.get(topic) or self.ensure(topic, msgtype)
        self._writer.write(conn, int(log_time_ns), raw)

    def write_many(self, messages: Sequence[tuple[int, str, str, bytes]]) -> None:
        """Append ``(log_time_ns, topic, msgtype, raw)`` messages, in log-time order.

        For mcap this builds the message records in bulk and appends them to the open chunk
        of rosbags' mcap writer, keeping its chunk index and statistics as its own
        ``write`` does: ~1 us a message instead of ~6. Where that writer's internals are
        not as expected (another rosbags version, sqlite3), it writes one by one.
        """
        storage = getattr(self._writer, 'storage', None)
        chunk = getattr(storage, 'chunk', None)
        fast = (type(storage).__name__ == 'McapWriter' and chunk is not None
                and all(hasattr(storage, a) for a in ('channel_stats', 'close_chunk',
                                                      'message_start_time'))
                and hasattr(chunk, 'bio') and hasattr(chunk, 'msgs')
                and self._writer.compression_mode != _message_compression())
        if not fast:
            for t, topic, msgtype, raw in messages:
                self.write(topic, msgtype, t, raw)
            return
        pack = _RECORD.pack
        for start in range(0, len(messages), 4096):
            batch = messages[start:start + 4096]
            chunk = storage.chunk
            bio, index = chunk.bio, chunk.msgs
            offset = bio.tell()
            parts = []
            for t, topic, msgtype, raw in batch:
                conn = self._conns.get(topic) or self.ensure(topic, msgtype)
                cid = conn.id
                parts.append(pack(0x05, 22 + len(raw), cid, 0, t, t))
                parts.append(raw)
                index[cid].append((t, offset))
                offset += 31 + len(raw)
                storage.channel_stats[cid] += 1
                self._writer.counts[cid] += 1
            bio.write(b''.join(parts))
            t0, t1 = batch[0][0], batch[-1][0]
            chunk.message_start_time = min(t0, chunk.message_start_time)
            chunk.message_end_time = max(t1, chunk.message_end_time)
            storage.message_start_time = min(t0, storage.message_start_time)
            storage.message_end_time = max(t1, storage.message_end_time)
            if bio.tell() > 2**20:
                storage.close_chunk()
