"""Files a resume reads, written so that a kill at any moment leaves the old file or the new one, never half.

A write goes to a temporary file in the target's folder (``.NAME.<random>.tmp``: same file system,
hidden), is flushed and ``fsync``'d, renamed over ``NAME`` (``os.replace``, atomic on POSIX), and
the folder is ``fsync``'d so that the rename itself survives a power cut. A writer that fails
removes its temporary file and leaves the old file as it was; one killed before the rename leaves
the old file intact and its temporary file behind (hidden, never read, never reused).

- :func:`write_bytes_atomic`, :func:`write_text_atomic` (UTF-8), :func:`write_json_atomic` (indented
  by 2, newline-terminated): one call per file;
- :func:`atomic_write`: the same for a writer that wants an open file, e.g.
  ``with atomic_write(path) as fh: np.savez(fh, ...)`` or ``model.save(fh)``;
- :func:`read_json`: a JSON file, or :class:`RunFolderError` naming the file.
"""

from __future__ import annotations

import json
import os
import secrets
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any, Iterator


class RunFolderError(RuntimeError):
    """A file of a run folder is damaged or is not what its writer writes; the message names the
    file (and the line or field)."""


def fsync_folder(folder: str | os.PathLike) -> None:
    """Make the entries of ``folder`` (a file created, renamed or removed in it) durable."""
    fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _create_temporary(path: Path) -> tuple[int, Path]:
    """A new, empty temporary file beside ``path`` (mode 0o666 less the umask), open for writing."""
    while True:
        tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
        try:
            return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666), tmp
        except FileExistsError:
            continue


@contextmanager
def atomic_write(path: str | os.PathLike, mode: str = "wb", *, encoding: str | None = None,
                 newline: str | None = None) -> Iterator[IO]:
    """An open file (``mode`` ``"wb"`` or ``"w"``; text defaults to UTF-8) whose content replaces
    ``path`` atomically when the block ends without an exception; on an exception the file at
    ``path`` is left as it was and the exception propagates."""
    if mode not in ("wb", "w"):
        raise ValueError(f"mode must be 'wb' or 'w', got {mode!r}")
    path = Path(path)
    fd, tmp = _create_temporary(path)
    try:
        if mode == "w":
            fh = os.fdopen(fd, mode, encoding=encoding or "utf-8", newline=newline)
        else:
            fh = os.fdopen(fd, mode)
    except BaseException:
        os.close(fd)
        tmp.unlink(missing_ok=True)
        raise
    try:
        with fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    fsync_folder(path.parent)


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` so that a reader sees the old or the new file, never half."""
    with atomic_write(path, "wb") as fh:
        fh.write(data)


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` so that a reader sees the old or the new file, never half."""
    with atomic_write(path, "w") as fh:
        fh.write(text)


def write_json_atomic(path: str | os.PathLike, data: Any) -> None:
    """Write ``data`` as JSON (indented by 2, newline-terminated) to ``path`` so that a reader sees
    the old or the new file, never half."""
    with atomic_write(path, "w") as fh:
        json.dump(data, fh, indent=2)
        fh.write("\n")


def read_json(path: str | os.PathLike) -> Any:
    """The JSON document in ``path``; :class:`RunFolderError` naming the file if it is not valid JSON
    (``FileNotFoundError`` if there is none)."""
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise RunFolderError(f"{path}: not valid JSON ({exc})") from exc
