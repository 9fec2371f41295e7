"""
rosbag2 bags (mcap and sqlite3) through the ``rosbags`` library.

Bags written here are ordinary rosbag2 bags (``metadata.yaml`` plus one storage file);
mcap files carry their message definitions and zstd-compressed chunks, so ``ros2 bag``
and the ``mcap`` tools read them. The node's messages are encoded and decoded by
:mod:`.cdr` (per message ~1 us against ~10 us through a generic serializer, which is what
makes bag replay fast); tests hold that codec byte-equal to rosbags' own.

Every failure to read or write a bag raises :class:`BagError`, naming the file and the
problem.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from functools import lru_cache
from pathlib import Path
import struct
from typing import Any
from zlib import crc32

from .mcap_crc import add_crcs, check_crcs, CrcError

VECTOR3_STAMPED = 'geometry_msgs/msg/Vector3Stamped'
WRENCH_STAMPED = 'geometry_msgs/msg/WrenchStamped'
STORAGES = ('mcap', 'sqlite3')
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
    from rosbags.typesys import get_typestore, Stores
    return get_typestore(Stores.ROS2_JAZZY)


# -- reading ------------------------------------------------------------------------------
def _open_reader(path: Path) -> Any:
    from rosbags.rosbag2 import Reader
    if not path.exists():
        raise BagError(f'{path}: no such bag')
    for storage in (path.glob('*.mcap') if path.is_dir() else ()):
        try:
            check_crcs(storage)
        except (CrcError, OSError, struct.error) as exc:
            raise BagError(f'{storage}: damaged or truncated: {exc} (a bag whose recorder '
                           f'died is made readable by tire-model bag reindex {path})'
                           ) from None
    try:
        reader = Reader(path)
        reader.open()
    except Exception as exc:  # noqa: BLE001 - rosbags raises several kinds
        hint = ''
        if path.is_dir() and any(path.glob('*.mcap')):
            hint = ('; a bag whose recorder died is made readable by tire-model bag reindex '
                    f'{path}')
        raise BagError(f'{path}: not a readable rosbag2 bag, or damaged or truncated '
                       f'({type(exc).__name__}: '
                       f'{exc}){hint}') from None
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
    """
    Yield ``(topic, msgtype, log_time_ns, raw_cdr)`` in log-time order.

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
def _checksum_chunks(storage: Any) -> None:
    """
    Make rosbags' mcap writer give each chunk its CRC as it writes it.

    It writes 0 ("not computed"); the CRC of the uncompressed records, known when the
    chunk closes, is patched in right after the chunk is written, so :func:`.mcap_crc.
    add_crcs` at the end has no chunk to decompress again (the end of a long recording
    stays quick). Where the writer's internals are not as expected it does nothing.
    """
    if type(storage).__name__ != 'McapWriter' or not all(
            hasattr(storage, a) for a in ('close_chunk', 'chunk', 'bio')):
        return
    close_chunk = storage.close_chunk

    def close_with_crc() -> None:
        crc = crc32(storage.chunk.bio.getbuffer())
        start = storage.bio.tell()
        close_chunk()
        end = storage.bio.tell()
        storage.bio.seek(start + 9 + 24)   # opcode, length; start, end, size: the CRC
        storage.bio.write(struct.pack('<I', crc))
        storage.bio.seek(end)

    storage.close_chunk = close_with_crc


class BagWriter:
    """
    Write a rosbag2 bag: ``with BagWriter(path) as w: w.write(topic, type, t, raw)``.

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
        _checksum_chunks(getattr(self._writer, 'storage', None))
        return self

    def __exit__(self, *exc: object) -> None:
        self._writer.close()
        for storage in self.path.glob('*.mcap'):  # rosbags writes no CRC: add them
            add_crcs(storage)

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

    def flush(self) -> None:
        """
        Put every message written so far into the file (a crash then loses none of them).

        mcap: the open chunk is closed (compressed and written) and the file flushed, so
        the file holds complete chunks only and :func:`.bag_reindex.reindex` recovers all
        of them; sqlite3: the transaction is committed. Where the writer's internals are
        not as expected (another rosbags version) it does nothing.
        """
        storage = getattr(self._writer, 'storage', None)
        chunk = getattr(storage, 'chunk', None)
        if chunk is not None and hasattr(storage, 'close_chunk') and getattr(chunk, 'msgs', None):
            storage.close_chunk()
        for handle in (getattr(storage, 'bio', None), getattr(storage, 'conn', None)):
            commit = getattr(handle, 'flush', None) or getattr(handle, 'commit', None)
            if commit is not None:
                commit()

    def write_many(self, messages: Sequence[tuple[int, str, str, bytes]]) -> None:
        """
        Append ``(log_time_ns, topic, msgtype, raw)`` messages, in log-time order.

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
