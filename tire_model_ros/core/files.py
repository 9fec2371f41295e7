"""
Reading and writing files: one rule for every reader, and writes never left half done.

:func:`read_regular_file` is how every reader opens a file; :func:`write_atomically`
never leaves half a file or a stray temporary.
"""

from __future__ import annotations

import os
from pathlib import Path
import stat
import tempfile

#: temporaries of the writes under way: a process that ends at once removes them
_TEMPORARIES: set[str] = set()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomically(path: str | Path, text: str) -> None:
    """
    Write ``text`` to ``path`` through a temporary file in its directory, never half.

    The file gets the mode a plain ``open(path, 'w')`` would give it (0666 less the
    umask; an existing file keeps its own), not the temporary's 0600. A failure names
    ``path``, never the temporary.
    """
    path = Path(path)
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except OSError:
        mode = 0o666 & ~_umask()
    try:
        fd, tmp = tempfile.mkstemp(prefix=f'.{path.name}.', suffix='.tmp',
                                   dir=str(path.parent) if str(path.parent) else '.')
    except OSError as exc:
        raise OSError(exc.errno, f'cannot write {path}: {exc.strerror}') from None
    _TEMPORARIES.add(tmp)
    try:
        with os.fdopen(fd, 'w', newline='') as handle:
            handle.write(text)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        _TEMPORARIES.discard(tmp)


def remove_temporaries() -> None:
    """Remove the temporaries of writes under way (a process ending at once calls it)."""
    for tmp in list(_TEMPORARIES):
        try:
            os.unlink(tmp)
        except OSError:
            pass


class FileRefused(OSError):
    """A file that is not read: ``reason`` says why in words (a FIFO, too large, ...)."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


def read_regular_file(path: str | Path, max_bytes: int) -> bytes:
    """
    Return the bytes of the regular file ``path``, at most ``max_bytes`` of them.

    The one file-opening rule of every reader (YAML, ``.tir``): the file is opened without
    blocking and checked on the open descriptor, so a FIFO (whose ``open`` would wait for
    a writer), a device (``/dev/zero``: endless) or a directory is refused at once, even
    one swapped in after a check by name. Raises :class:`FileRefused` for a file that is
    not regular or is larger than ``max_bytes`` (also one that grew while read), and
    ``OSError`` for one that cannot be opened.
    """
    flags = os.O_RDONLY | getattr(os, 'O_NONBLOCK', 0) | getattr(os, 'O_NOCTTY', 0)
    fd = os.open(os.fspath(path), flags)
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise FileRefused('Is a directory')
        if not stat.S_ISREG(info.st_mode):
            kind = ('a FIFO' if stat.S_ISFIFO(info.st_mode) else
                    'a socket' if stat.S_ISSOCK(info.st_mode) else 'a device')
            raise FileRefused(f'not a regular file ({kind})')
        if info.st_size > max_bytes:
            raise FileRefused(f'{info.st_size} bytes, more than the {max_bytes} byte limit')
        if hasattr(os, 'set_blocking'):
            os.set_blocking(fd, True)
        chunks, size = [], 0
        while size <= max_bytes:
            chunk = os.read(fd, max_bytes + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > max_bytes:
            raise FileRefused(f'more than the {max_bytes} byte limit (it grew while read)')
        return b''.join(chunks)
    finally:
        os.close(fd)
