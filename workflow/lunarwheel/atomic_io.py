"""Atomic file writes: a file a stage writes is complete or absent, never half written.

Each writer puts the bytes in a temporary file in the destination folder, flushes and
fsyncs it, then renames it over the destination (``os.replace`` is atomic on POSIX), so an
interrupted run (kill, power loss) never leaves a partial file under the final name.
"""

from __future__ import annotations

import json
import os
import pickle
import tempfile
from pathlib import Path

__all__ = [
    "write_bytes_atomic",
    "write_text_atomic",
    "write_json_atomic",
    "write_pickle_atomic",
    "write_parquet_atomic",
]


def write_bytes_atomic(path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file and a rename; return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def write_text_atomic(path, text: str) -> Path:
    """Write UTF-8 text atomically."""
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_json_atomic(path, obj) -> Path:
    """Write ``obj`` as indented, key-sorted JSON (floats round-trip exactly)."""
    return write_text_atomic(path, json.dumps(obj, indent=1, sort_keys=True) + "\n")


def write_pickle_atomic(path, obj) -> Path:
    """Pickle ``obj`` atomically (highest protocol)."""
    return write_bytes_atomic(path, pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))


def write_parquet_atomic(path, frame) -> Path:
    """Write a pandas DataFrame as Parquet atomically (no index, deterministic bytes)."""
    import io

    buffer = io.BytesIO()
    frame.to_parquet(buffer, index=False, engine="pyarrow")
    return write_bytes_atomic(path, buffer.getvalue())
