"""
Recover a bag whose recorder died: the readable records of its mcap file, made a bag again.

A recorder killed while it writes (``kill -9``, a power cut) leaves an mcap file without
its summary and footer, maybe with half a chunk at its end, and no ``metadata.yaml``;
readers refuse it. :func:`reindex` does what ``ros2 bag reindex`` does for such a bag: it
reads the file's records from the start (mcap spec, https://mcap.dev/spec: schemas,
channels and messages, at the top level or inside chunks) up to the first one that is
cut off or does not decompress, and writes them again as a complete bag (summary,
checksums, ``metadata.yaml``) in the bag's place. What was lost is at most the part of
the file after the last complete chunk, i.e. the recorder's last chunk.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
import shutil
import struct

from .bags import BagError, BagWriter
from .mcap_crc import _decompress, MAGIC

_SCHEMA, _CHANNEL, _MESSAGE, _CHUNK, _DATA_END, _FOOTER = 0x03, 0x04, 0x05, 0x06, 0x0F, 0x02


def _string(data: bytes | memoryview, pos: int) -> tuple[str, int]:
    (n,) = struct.unpack_from('<I', data, pos)
    end = pos + 4 + n
    if end > len(data):
        raise ValueError('string past the end of its record')
    return bytes(data[pos + 4:end]).decode('utf-8'), end


def _records(data: bytes | memoryview, start: int) -> Iterator[tuple[int, memoryview]]:
    """Yield ``(opcode, content)`` of each complete record from ``start`` (stops at a cut)."""
    view = memoryview(data)
    pos = start
    while pos + 9 <= len(view):
        opcode = view[pos]
        (length,) = struct.unpack_from('<Q', view, pos + 1)
        if pos + 9 + length > len(view):
            return   # the record the crash cut off
        yield opcode, view[pos + 9:pos + 9 + length]
        pos += 9 + length
        if opcode in (_DATA_END, _FOOTER):
            return


def _messages(path: Path) -> Iterator[tuple[str, str, int, bytes]]:
    """Yield ``(topic, msgtype, log_time_ns, raw)`` of every readable message, in file order."""
    data = path.read_bytes()
    if not data.startswith(MAGIC):
        raise BagError(f'{path}: not an mcap file (no magic at its start)')
    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, str]] = {}

    def handle(opcode: int, body: memoryview) -> Iterator[tuple[str, str, int, bytes]]:
        if opcode == _SCHEMA:
            (sid,) = struct.unpack_from('<H', body, 0)
            schemas[sid], _ = _string(body, 2)
        elif opcode == _CHANNEL:
            cid, sid = struct.unpack_from('<HH', body, 0)
            topic, _ = _string(body, 4)
            if sid in schemas:
                channels[cid] = (topic, schemas[sid])
        elif opcode == _MESSAGE:
            cid, _, log_time = struct.unpack_from('<HIQ', body, 0)
            if cid in channels:
                yield (*channels[cid], log_time, bytes(body[22:]))

    for opcode, body in _records(data, len(MAGIC)):
        if opcode == _CHUNK:
            (size,) = struct.unpack_from('<Q', body, 16)
            compression, pos = _string(body, 28)
            (records_size,) = struct.unpack_from('<Q', body, pos)
            raw = body[pos + 8:pos + 8 + records_size]
            if len(raw) < records_size:
                return
            try:
                inner = _decompress(raw, compression, size)
            except Exception:  # noqa: BLE001 - a damaged last chunk: the end of the data
                return
            for op, rec in _records(inner, 0):
                yield from handle(op, rec)
        else:
            yield from handle(opcode, body)


def reindex(path: str | Path) -> int:
    """
    Rewrite the bag folder ``path`` from the readable records of its mcap file.

    Returns the number of messages kept. The bag gets a complete mcap file and a new
    ``metadata.yaml``; its topics are those whose schema and channel were recorded.
    Raises :class:`.bags.BagError` if ``path`` holds no mcap file, or nothing readable.
    """
    path = Path(path)
    files = sorted(path.glob('*.mcap')) if path.is_dir() else []
    if len(files) != 1:
        raise BagError(f'{path}: expected a rosbag2 folder with one .mcap file, found '
                       f'{len(files)}')
    work = path.with_name(f'.{path.name}.reindex')
    if work.exists():
        shutil.rmtree(work)
    count = 0
    try:
        with BagWriter(work, 'mcap') as writer:
            for topic, msgtype, log_time, raw in _messages(files[0]):
                writer.write(topic, msgtype, log_time, raw)
                count += 1
        if count == 0:
            raise BagError(f'{files[0]}: no readable message')
        new = next(work.glob('*.mcap'))
        new.replace(files[0])
        (work / 'metadata.yaml').replace(path / 'metadata.yaml')
        # the metadata name the storage file by the folder's name: keep them consistent
        if files[0].name != new.name:
            text = (path / 'metadata.yaml').read_text()
            (path / 'metadata.yaml').write_text(text.replace(new.name, files[0].name))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return count
