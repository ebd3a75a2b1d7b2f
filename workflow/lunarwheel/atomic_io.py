"""Atomic file writes: a file a stage writes is complete or absent, never half written.

Each writer puts the bytes in a temporary file in the destination folder, flushes and
fsyncs it, then renames it over the destination (``os.replace`` is atomic on POSIX), so an
interrupted run (kill, power loss) never leaves a partial file under the final name. A
kill between the temporary file and the rename leaves the temporary file
(``.<name>.<random>.tmp``); :func:`remove_leftover_temporaries` clears them when the next
run starts.

A write that fails (disk full, no permission) raises :class:`OSError` naming the
destination and the cause, e.g. ``[Errno 28] No space left on device:
'results/default/component/gen_003/algorithm.pkl'``: the bare error of ``write`` or
``fsync`` names neither.
"""

from __future__ import annotations

import io
import json
import os
import pickle
import re
import tempfile
from pathlib import Path

__all__ = [
    "write_bytes_atomic",
    "write_text_atomic",
    "write_json_atomic",
    "write_pickle_atomic",
    "write_parquet_atomic",
    "pickle_bytes",
    "parquet_bytes",
    "remove_leftover_temporaries",
]

# mkstemp's names: prefix, 8 random characters of [a-z0-9_], suffix.
_TEMPORARY = re.compile(r"^\..+\.[a-z0-9_]{8}\.tmp$")


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# Read once at import: os.umask can only be read by setting it, which is not thread-safe.
_UMASK = _current_umask()


def write_bytes_atomic(path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file and a rename; return the path.

    Raises
    ------
    OSError
        With ``filename`` the destination, when the folder, the temporary file or the
        rename cannot be made (the temporary file is removed).
    """
    path = Path(path)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as stream:
            # mkstemp makes the file private (0600); a result gets the permissions any new
            # file of this user would (umask), so colleagues and cluster jobs can read it.
            os.fchmod(stream.fileno(), 0o666 & ~_UMASK)
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        _discard(tmp)
        raise OSError(exc.errno, exc.strerror or str(exc), os.fspath(path)) from exc
    except BaseException:
        _discard(tmp)
        raise
    return path


def _discard(tmp) -> None:
    if tmp is not None and os.path.exists(tmp):
        os.unlink(tmp)


def write_text_atomic(path, text: str) -> Path:
    """Write UTF-8 text atomically."""
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_json_atomic(path, obj) -> Path:
    """Write ``obj`` as indented, key-sorted JSON (floats round-trip exactly)."""
    return write_text_atomic(path, json.dumps(obj, indent=1, sort_keys=True) + "\n")


def _order(item):
    return (type(item).__name__, repr(item))


class _CanonicalPickler(pickle._Pickler):
    """pickle's own (pure Python) pickler, writing the items of a set in a fixed order.

    A set pickles in its iteration order, which follows the string hashes that Python
    randomises per process (PYTHONHASHSEED): the same object would give other bytes in
    another process, and a checkpoint could not be checked against its recorded SHA-256
    after rebuilding it. Sorted, the bytes depend on the object alone.
    """

    dispatch = pickle._Pickler.dispatch.copy()

    def save_set(self, obj):
        self.write(pickle.EMPTY_SET)
        self.memoize(obj)
        items = sorted(obj, key=_order)
        for start in range(0, len(items), self._BATCHSIZE):
            self.write(pickle.MARK)
            for item in items[start : start + self._BATCHSIZE]:
                self.save(item)
            self.write(pickle.ADDITEMS)

    def save_frozenset(self, obj):
        self.write(pickle.MARK)
        for item in sorted(obj, key=_order):
            self.save(item)
        if id(obj) in self.memo:
            self.write(pickle.POP_MARK + self.get(self.memo[id(obj)][0]))
            return
        self.write(pickle.FROZENSET)
        self.memoize(obj)

    dispatch[set] = save_set
    dispatch[frozenset] = save_frozenset


# Protocol 4: with 5, numpy hands the pure Python pickler out-of-band buffers whose
# temporary copies it memoizes by id (an assertion fails once an id is reused).
_PROTOCOL = 4


def pickle_bytes(obj) -> bytes:
    """The bytes :func:`write_pickle_atomic` writes for ``obj``: the same bytes for the
    same object in any process (sets in a fixed order)."""
    buffer = io.BytesIO()
    _CanonicalPickler(buffer, protocol=_PROTOCOL).dump(obj)
    return buffer.getvalue()


def write_pickle_atomic(path, obj) -> Path:
    """Pickle ``obj`` atomically (:func:`pickle_bytes`)."""
    return write_bytes_atomic(path, pickle_bytes(obj))


def parquet_bytes(frame) -> bytes:
    """The bytes :func:`write_parquet_atomic` writes for ``frame`` (deterministic)."""
    buffer = io.BytesIO()
    frame.to_parquet(buffer, index=False, engine="pyarrow")
    return buffer.getvalue()


def write_parquet_atomic(path, frame) -> Path:
    """Write a pandas DataFrame as Parquet atomically (no index, deterministic bytes)."""
    return write_bytes_atomic(path, parquet_bytes(frame))


def remove_leftover_temporaries(folder, skip=()) -> list[Path]:
    """Remove the temporary files that killed writers left under ``folder``; return them.

    Only for a folder no other process writes to (the campaign's lock is held).
    ``skip`` names subfolders not to walk (e.g. the evaluation cache's entries).
    """
    removed = []
    skip = {Path(s) for s in skip}
    for root, dirs, files in os.walk(folder):
        dirs[:] = [d for d in dirs if Path(root, d) not in skip]
        for name in files:
            if _TEMPORARY.match(name):
                path = Path(root, name)
                try:
                    path.unlink()
                except FileNotFoundError:
                    continue
                removed.append(path)
    return removed
