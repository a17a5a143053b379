"""An append-only JSON-lines journal: one record (a JSON object) per line, durable once appended.

Each record has a key (``key(record)``: an evaluation index, an episode's name, ...; sortable,
e.g. an int, a string or a tuple of them) that appears once in the journal. :meth:`Journal.append`
writes the line, flushes and ``fsync``'s it before it returns; a record whose append did not return
may be absent.

Reading (:func:`read_journal`) heals what a kill can leave and refuses what it cannot:

- the bytes after the last newline (a line cut short before its newline: its append never
  returned), and a last line that is not valid JSON (cut short, newline-terminated by chance), are
  dropped with a warning naming the file and the line; with ``repair`` they are also cut off the file
  (so that the next append starts a clean line);
- any other line that is not valid JSON or not a JSON object, whose key is missing or invalid
  (``key`` raises ``ValueError``), or that ``validate`` refuses (``ValueError``), is a
  :class:`JournalError` naming the file, the line and the reason;
- a key on two lines is a :class:`JournalError` naming the file, the key and both lines.

``what`` names a record in messages (``"evaluation"``, ``"episode"``).
"""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from typing import Any, Callable

from .files import RunFolderError, fsync_folder

LOG = logging.getLogger(__name__)

Record = dict[str, Any]
KeyOf = Callable[[Record], Any]
Validate = Callable[[Record], Record]


class JournalError(RunFolderError):
    """A journal line is damaged, not a record, refused by its check, or repeats a key."""


def read_journal(path: str | os.PathLike, key: KeyOf, *, validate: Validate | None = None, what: str = "record",
                 repair: bool = False) -> list[Record]:
    """The records of the journal ``path`` in key order (none if it does not exist), each as
    ``validate`` returns it (it may fill a record in); see the module's docstring for what is
    healed (and, with ``repair``, cut off the file) and what is refused."""
    path = Path(path)
    if not path.exists():
        return []
    data = path.read_bytes()
    lines = data.split(b"\n")
    complete, tail = lines[:-1], lines[-1]  # tail: the bytes after the last newline
    records, line_of, good_bytes = [], [], 0
    for n, line in enumerate(complete, start=1):
        try:
            record = json.loads(line)
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            if n == len(complete) and not tail:
                break  # the last line, cut short and newline-terminated by chance: dropped below
            raise JournalError(f"{path}: line {n} is not valid JSON ({exc})") from exc
        if not isinstance(record, dict):
            raise JournalError(f"{path}: line {n}: not a JSON object but {line[:40].decode('utf-8', 'replace')!r}")
        try:
            k = key(record)
        except ValueError as exc:
            raise JournalError(f"{path}: line {n}: {exc}") from exc
        if validate is not None:
            try:
                record = validate(record)
            except ValueError as exc:
                raise JournalError(f"{path}: line {n} ({what} {k}): {exc}") from exc
        records.append((k, record))
        line_of.append(n)
        good_bytes += len(line) + 1
    if good_bytes != len(data):
        cut = len(records) + 1
        LOG.warning("%s: line %d is cut short (a write a kill interrupted): %s", path, cut,
                    "cut off the file" if repair else "ignored")
        if repair:
            with open(path, "r+b") as fh:
                fh.truncate(good_bytes)
                fh.flush()
                os.fsync(fh.fileno())
    first_line: dict[Any, int] = {}
    for (k, _), n in zip(records, line_of):
        if k in first_line:
            raise JournalError(f"{path}: {what} {k} appears twice (lines {first_line[k]} and {n})")
        first_line[k] = n
    return [record for _, record in sorted(records, key=lambda item: item[0])]


class Journal:
    """The journal ``path`` open for appending: its records so far (read, healed and checked as by
    :func:`read_journal` with ``repair``) and :meth:`append`. ``validate`` vets every record read
    and every record appended. A context manager (closes the file)."""

    def __init__(self, path: str | os.PathLike, key: KeyOf, *, validate: Validate | None = None,
                 what: str = "record"):
        self.path = Path(path)
        self._key, self._validate, self._what = key, validate, what
        self._by_key = {key(r): r for r in read_journal(self.path, key, validate=validate, what=what, repair=True)}
        created = not self.path.exists()
        self._fh = open(self.path, "a", encoding="utf-8")
        if created:
            fsync_folder(self.path.parent)

    def append(self, record: Record) -> Record:
        """Write ``record`` as one line and make it durable before returning; returns it as
        ``validate`` made it. :class:`JournalError` if its key is already in the journal or
        ``validate`` refuses it (nothing is written then)."""
        k = self._key(record)
        if k in self._by_key:
            raise JournalError(f"{self._what} {k} is already in the journal")
        if self._validate is not None:
            try:
                record = self._validate(record)
            except ValueError as exc:
                raise JournalError(f"{self._what} {k} cannot be journaled: {exc}") from exc
        self._fh.write(json.dumps(record) + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())
        self._by_key[k] = record
        return record

    @property
    def records(self) -> list[Record]:
        """Every record so far, in key order."""
        return [self._by_key[k] for k in sorted(self._by_key)]

    def __contains__(self, key: Any) -> bool:
        return key in self._by_key

    def __len__(self) -> int:
        return len(self._by_key)

    def close(self) -> None:
        self._fh.close()

    def __enter__(self) -> "Journal":
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()
