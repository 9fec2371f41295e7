"""
The checksums of an mcap file: written where our writer leaves them out, checked on read.

The mcap format (https://mcap.dev/spec) carries three CRC-32s: one per chunk (of its
uncompressed records), one of the data section (in the DataEnd record) and one of the
summary section (in the Footer). A value of 0 means "not computed"; rosbags' writer
computes none of them, and its reader checks only the chunk CRCs that are there. So every
mcap file this package writes gets all three (:func:`add_crcs`), and every one it reads is
checked first (:func:`check_crcs`): a corrupted byte anywhere but in the footer is then an
error naming the file and the offset, never a silently different replay.
"""

from __future__ import annotations

from collections.abc import Iterator
import mmap
from pathlib import Path
import struct
from zlib import crc32

MAGIC = b'\x89MCAP0\r\n'
_CHUNK, _DATA_END, _FOOTER = 0x06, 0x0F, 0x02
_FOOTER_SIZE = 1 + 8 + 20   # opcode, length, summary_start, summary_offset_start, crc
Buffer = bytes | bytearray | mmap.mmap


class CrcError(ValueError):
    """An mcap file whose bytes do not match its checksums (or that is no mcap file)."""


def _records(data: Buffer, start: int, end: int) -> Iterator[tuple[int, int, int, int]]:
    """Yield ``(opcode, offset of the record, offset of its content, content length)``."""
    pos = start
    while pos + 9 <= end:
        opcode = data[pos]
        (length,) = struct.unpack_from('<Q', data, pos + 1)
        if pos + 9 + length > end:
            raise CrcError(f'record at byte {pos} runs past the end of its section')
        yield opcode, pos, pos + 9, length
        pos += 9 + length
        if opcode == _DATA_END:
            return


def _chunk_parts(data: Buffer, content: int) -> tuple[int, str, int, int]:
    """Return (uncompressed size, compression, offset and size of the records)."""
    (size,) = struct.unpack_from('<Q', data, content + 16)
    (name_len,) = struct.unpack_from('<I', data, content + 28)
    compression = data[content + 32:content + 32 + name_len].decode('ascii', 'replace')
    records = content + 32 + name_len
    (records_size,) = struct.unpack_from('<Q', data, records)
    return size, compression, records + 8, records_size


def _decompress(raw: memoryview, compression: str, size: int) -> bytes:
    if compression == '':
        return bytes(raw)
    if compression == 'zstd':
        import zstandard
        return zstandard.ZstdDecompressor().decompress(bytes(raw), max_output_size=size)
    if compression == 'lz4':
        import lz4.frame
        return lz4.frame.decompress(bytes(raw))
    raise CrcError(f'chunk compression {compression!r} is not supported')


def _layout(data: Buffer) -> tuple[int, int, int]:
    """Return (data end record offset, summary start, footer offset) of a whole file."""
    if len(data) < 2 * len(MAGIC) + _FOOTER_SIZE or data[:len(MAGIC)] != MAGIC \
            or data[-len(MAGIC):] != MAGIC:
        raise CrcError('not an mcap file (no magic at its start and end)')
    footer = len(data) - len(MAGIC) - _FOOTER_SIZE
    if data[footer] != _FOOTER:
        raise CrcError(f'no footer record at byte {footer}')
    summary_start, _ = struct.unpack_from('<QQ', data, footer + 9)
    data_end = None
    for opcode, pos, _, _ in _records(data, len(MAGIC), summary_start or footer):
        if opcode == _DATA_END:
            data_end = pos
    if data_end is None:
        raise CrcError('no data-end record before the summary')
    return data_end, summary_start, footer


def add_crcs(path: str | Path) -> None:
    """
    Compute and write, in place, every CRC of an mcap file that its writer left at 0.

    The file is patched where the checksums are (4 bytes each, through a memory map), never
    rewritten: a process ended half-way leaves every byte of the data where it was, and a
    CRC still 0 means "not computed".
    """
    with open(path, 'r+b') as handle, mmap.mmap(handle.fileno(), 0) as data:
        data_end, summary_start, footer = _layout(data)
        for opcode, _, content, _ in _records(data, len(MAGIC), data_end + 1):
            if opcode == _CHUNK and struct.unpack_from('<I', data, content + 24)[0] == 0:
                size, compression, records, records_size = _chunk_parts(data, content)
                view = memoryview(data)
                try:
                    raw = _decompress(view[records:records + records_size], compression,
                                      size)
                finally:
                    view.release()
                struct.pack_into('<I', data, content + 24, crc32(raw))
        struct.pack_into('<I', data, data_end + 9, _crc(data, 0, data_end))
        if summary_start:
            struct.pack_into('<I', data, footer + 25, _crc(data, summary_start, footer + 25))
        data.flush()


def check_crcs(path: str | Path) -> None:
    """
    Raise :class:`CrcError` naming the offset if a CRC of the file does not match.

    The data-section and summary CRCs are checked when present (cheap: one pass over the
    bytes); if the data section's does not match, each chunk's is checked to name the
    chunk. Chunk CRCs alone (a writer that gives no section CRCs) are checked as rosbags
    reads the chunks.
    """
    if Path(path).stat().st_size == 0:
        raise CrcError('empty file')
    with open(path, 'rb') as handle, \
            mmap.mmap(handle.fileno(), 0, access=mmap.ACCESS_READ) as data:
        data_end, summary_start, footer = _layout(data)
        (want,) = struct.unpack_from('<I', data, data_end + 9)
        data_ok = not want or _crc(data, 0, data_end) == want
        summary_ok = True
        if summary_start:
            (want,) = struct.unpack_from('<I', data, footer + 25)
            summary_ok = not want or _crc(data, summary_start, footer + 25) == want
    if not data_ok:
        _find_bad_chunk(Path(path).read_bytes(), data_end)
        raise CrcError(f'data section (bytes {len(MAGIC)} to {data_end}): its checksum does '
                       'not match (a record header or index is corrupted)')
    if not summary_ok:
        raise CrcError(f'summary section (bytes {summary_start} to {footer}): its '
                       'checksum does not match')


def _crc(data: mmap.mmap, start: int, end: int) -> int:
    view = memoryview(data)
    try:
        return crc32(view[start:end])
    finally:
        view.release()


def _find_bad_chunk(data: bytes, data_end: int) -> None:
    """Raise CrcError naming the first chunk whose own CRC does not match."""
    for opcode, pos, content, _ in _records(data, len(MAGIC), data_end):
        if opcode != _CHUNK:
            continue
        (chunk_crc,) = struct.unpack_from('<I', data, content + 24)
        size, compression, records, records_size = _chunk_parts(data, content)
        try:
            raw = _decompress(memoryview(data)[records:records + records_size],
                              compression, size)
        except CrcError:
            raise
        except Exception as exc:  # noqa: BLE001 - a corrupt frame fails in many ways
            raise CrcError(f'chunk at byte {pos} does not decompress '
                           f'({type(exc).__name__})') from None
        if chunk_crc and crc32(raw) != chunk_crc:
            raise CrcError(f'chunk at byte {pos}: its checksum does not match')
