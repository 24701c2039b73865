"""Collects each recorded frame's signals into named columns; writes them as CSV.

Columns are declared once (name → how to read it from the frame), so a later block adds its
columns by adding entries, without touching the writer. Numbers are written with `repr`-exact
17-significant-digit formatting, so equal runs give identical bytes.
"""

from __future__ import annotations

import csv
import io
import os
import re
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np


def column_names(columns: Sequence[tuple[str | tuple[str, ...], Any]]) -> list[str]:
    """The names of `Recorder` columns, in order: a name, or a tuple of names whose getter
    returns that many values (a vector at once)."""
    return [m for n, _ in columns for m in ((n,) if isinstance(n, str) else n)]


class Recorder:
    """Rows of named values. `record(frame)` reads every column's getter from `frame`.

    Rows are kept as tuples only until BLOCK of them are recorded, then as one numpy array per
    column (what `columns()` would make of them): an hour at 120 Hz takes tens of MB, not a GB
    of Python objects."""

    BLOCK = 4096

    def __init__(
        self, columns: Sequence[tuple[str | tuple[str, ...], Callable[[Any], Any]]]
    ) -> None:
        names = column_names(columns)
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate recorder columns: {names}")
        self.names = names
        self._getters = [(g, not isinstance(n, str)) for n, g in columns]
        self._blocks: list[list[np.ndarray]] = []  # per block, one array per column
        self._n_blocked = 0
        self._pending: list[tuple] = []

    def record(self, frame: Any) -> None:
        row: list = []
        for g, multi in self._getters:
            if multi:
                row += g(frame)
            else:
                row.append(g(frame))
        self._pending.append(tuple(row))
        if len(self._pending) >= self.BLOCK:
            self._blocks.append(_block(self._pending))
            self._n_blocked += len(self._pending)
            self._pending = []

    def __len__(self) -> int:
        return self._n_blocked + len(self._pending)

    def columns_from(self, start: int) -> dict[str, np.ndarray]:
        """Rows start.. as columns (what `columns()` holds from that row on)."""
        parts = self._blocks + ([_block(self._pending)] if self._pending else [])
        out: list[list[np.ndarray]] = [[] for _ in self.names]
        first = 0
        for b in parts:
            n = len(b[0])
            if start < first + n:
                for i, c in enumerate(b):
                    out[i].append(c[max(start - first, 0) :])
            first += n
        return {
            name: np.concatenate(o) if len(o) > 1 else (o[0] if o else np.array(()))
            for name, o in zip(self.names, out)
        }

    def columns(self) -> dict[str, np.ndarray]:
        """All columns by name, as `read_csv` returns them from the written file."""
        return self.columns_from(0)


def _block(rows: list[tuple]) -> list[np.ndarray]:
    """Rows as one array per column (numpy infers each column's type, as `columns()` shows)."""
    return [np.array(c) for c in zip(*rows)]


def csv_chunks(cols: dict[str, np.ndarray], rows: int = 4096, header: bool = True):
    """The CSV text of whole columns (the header line first, unless not wanted) in pieces of
    `rows` rows (a whole flight's text at once would take hundreds of MB of strings), formatted
    a column at a time (`_text_column`). The text is the csv module's, to the byte: its writer
    is used only for the header and for pieces with text it would quote (a join is five times
    faster than its writer on numbers, which it never quotes)."""
    n = len(next(iter(cols.values()))) if cols else 0
    if header:
        yield _csv_text([list(cols)])
    for a in range(0, n, rows):
        texts = [_text_column(c[a : a + rows]) for c in cols.values()]
        quoted = any(
            c.dtype.kind not in "fiub" and (c.dtype.kind != "U" or _needs_quotes(t, len(cols)))
            for c, t in zip(cols.values(), texts)
        )
        yield _csv_text(zip(*texts)) if quoted else "\n".join(map(",".join, zip(*texts))) + "\n"


_QUOTED = re.compile(r'[,"\r\n]')


def _needs_quotes(texts: list[str], n_columns: int) -> bool:
    """Whether the csv writer could quote one of a text column's strings: a delimiter, quote or
    line break in it, or an empty string alone on its row."""
    return _QUOTED.search("".join(texts)) is not None or (n_columns == 1 and "" in texts)


def _csv_text(rows) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()


def _text_column(c: np.ndarray) -> list[str]:
    """A column's values as text: floats as their shortest round-trip repr (exact, and the same
    bytes for the same values), integers and booleans as integers, text as it is."""
    if c.dtype.kind == "f":
        return list(map(repr, c.tolist()))
    if c.dtype.kind in "iub":
        return list(map(str, c.astype(int).tolist()))
    return c.tolist()


def write_atomic(path: str | Path, text: str) -> None:
    """Write a file so that readers see the old content or the new, never a half-written one."""
    write_atomic_chunks(path, (text,))


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary name beside `path` to write to; it replaces `path` when the block ends, and
    is removed if the block fails (a full disk leaves the old file, and no debris)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        # name the file being written, not its temporary (a write's error names no file at all)
        if e.errno is not None and e.filename in (None, str(tmp)):
            raise OSError(e.errno, e.strerror, str(path)) from e
        raise
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic_chunks(path: str | Path, chunks) -> None:
    """`write_atomic` for text that comes in pieces, so it is never whole in memory."""
    with atomic_path(path) as tmp, open(tmp, "w") as fh:
        for c in chunks:
            fh.write(c)


def read_csv(path: str | Path, columns: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Read a log written by `Recorder` back into columns (numbers as float, others as str);
    with `columns`, only those (the others are not parsed: less time and memory).

    Columns whose first value is a number are parsed by numpy's C reader (3× the speed of the
    csv module, the same doubles); if any of their values is not a number, the whole file is
    read the plain way, where such a column becomes text."""
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        header = next(reader, None)
        first = next(reader, None)
    if header is not None:
        _check_rows_whole(path, len(header))
    if header is None or first is None:
        return _read_csv_plain(path, columns)
    wanted = [i for i, n in enumerate(header) if columns is None or n in columns]
    numeric = [i for i in wanted if _is_number(first[i])]
    text = [i for i in wanted if not _is_number(first[i])]
    kw = dict(delimiter=",", skiprows=1, ndmin=2, quotechar='"', encoding="utf-8")
    try:
        nums = np.loadtxt(path, usecols=numeric, dtype=float, **kw) if numeric else None
        strs = np.loadtxt(path, usecols=text, dtype=str, **kw) if text else None
    except ValueError:
        return _read_csv_plain(path, columns)
    cols = {i: nums[:, j].copy() for j, i in enumerate(numeric)}
    cols.update({i: np.array(strs[:, j].tolist()) for j, i in enumerate(text)})
    return {header[i]: cols[i] for i in wanted}


def _check_rows_whole(path: str | Path, n_fields: int) -> None:
    """A log cut mid-row (by a copy or a full disk) is refused, naming its line: a row with
    another number of fields than the header, or a last row without its line break (a cut in
    its last field keeps the count); read, it would be a frame that never was. Blank lines
    are skipped, as the readers skip them."""
    where, line = "", b"\n"
    with open(path, "rb") as fh:
        for line_no, line in enumerate(fh, 1):
            where = f"line {line_no}: "
            if b'"' in line:  # a quoted field may hold commas, or a line break
                _check_rows_whole_quoted(path, n_fields)
                fh.seek(-1, 2)
                where, line = "", fh.read(1)
                break
            fields = line.count(b",") + 1
            if fields != n_fields and line.strip(b"\r\n"):
                raise ValueError(
                    f"{where}{fields} fields, the header has {n_fields} (a row cut short?)"
                )
    if not line.endswith(b"\n"):
        raise ValueError(f"{where}the last row ends without a line break (a row cut short?)")


def _check_rows_whole_quoted(path: str | Path, n_fields: int) -> None:
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        for row in reader:
            if row and len(row) != n_fields:
                raise ValueError(
                    f"line {reader.line_num}: {len(row)} fields, the header has {n_fields} "
                    "(a row cut short?)"
                )


def _is_number(v: str) -> bool:
    try:
        float(v)
    except ValueError:
        return False
    return True


def _read_csv_plain(
    path: str | Path, columns: Sequence[str] | None = None
) -> dict[str, np.ndarray]:
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], [r for r in rows[1:] if r]  # blank lines hold no row
    cols = list(zip(*body)) if body else [()] * len(header)
    out: dict[str, np.ndarray] = {}
    for name, col in zip(header, cols):
        if columns is not None and name not in columns:
            continue
        try:
            out[name] = np.array(list(map(float, col)))
        except ValueError:
            out[name] = np.array(col)
    return out
