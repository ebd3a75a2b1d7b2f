"""The campaign's evaluation cache: every solver run once, keyed by what it depends on.

An evaluation is identified by its *key*: the SHA-256 of the deck text and the evaluator's
version (``wheelsim --version``, or pymoo's for the analytic evaluator). Each lives in
``<cache>/<key>/`` (the deck, the solver's outputs and ``result.json``;
``results/<campaign>/component/evals/`` in the workflow); a key already there is never run
again, whichever generation, campaign restart or trade-off asks for it. The folder is built
under a temporary name and renamed when complete, so an interrupted run leaves no entry.

A timeout is not cached (it depends on the limit, not on the deck). Every real (not cached)
evaluation appends one line to the cache's journal (``evaluations.log``).

One key is evaluated by one process at a time: a job takes the key's lock (a POSIX record
lock on one byte of ``<cache>/.lock``, released by the kernel when the process dies)
before it looks the key up, so a twin job (a killed Snakemake's orphan, a restarted Slurm
job beside the old one) waits for the first and takes its result instead of running the
solver again. A cached ``result.json`` that does not parse (a disk that lost it) is
discarded with a message naming it, and the evaluation runs again.

The cache is shared by all the evaluation jobs of a campaign, which is why its folder and
journal are not the outputs of any one job: the rules name them as parameters.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import hashlib
import json
import os
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..atomic_io import write_json_atomic, write_text_atomic

__all__ = ["EvaluationCache", "evaluation_key", "library_versions"]


@functools.cache
def library_versions() -> str:
    """Versions of the Python libraries an evaluation record depends on."""
    from importlib.metadata import version

    return ", ".join(f"{name} {version(name)}" for name in ("numpy", "pandas", "pyarrow", "pymoo", "meshio"))


def evaluation_key(deck: str, version: str) -> str:
    """Content address of an evaluation: SHA-256 of deck text and version (24 hex)."""
    return hashlib.sha256((deck + "\0" + version).encode("utf-8")).hexdigest()[:24]


@dataclass(frozen=True)
class EvaluationCache:
    """The cache folder and its journal (one line per real evaluation)."""

    folder: Path
    journal: Path

    def __post_init__(self):
        object.__setattr__(self, "folder", Path(self.folder))
        object.__setattr__(self, "journal", Path(self.journal))

    def entry(self, key: str) -> Path:
        """The folder of evaluation ``key``."""
        return self.folder / key

    def include_path(self, path) -> str:
        """``path`` as a deck inside an entry of the cache names it (relative, POSIX)."""
        # Entries sit one level below the cache folder, and so do the temporary folders
        # they are built in: one relative path serves both.
        return Path(os.path.relpath(path, self.folder / "entry")).as_posix()

    def _log(self, key: str, label: str, status: str, wall: float) -> None:
        stamp = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
        line = f"{stamp} key={key} {label} status={status} wall_time_s={wall:.3f}\n"
        self.journal.parent.mkdir(parents=True, exist_ok=True)
        # One short write with O_APPEND: concurrent jobs never interleave within a line.
        fd = os.open(self.journal, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            os.write(fd, line.encode("utf-8"))
        finally:
            os.close(fd)

    @contextlib.contextmanager
    def _key_lock(self, key: str, blocking: bool = True):
        """Hold the lock of ``key`` (yields False at once if ``blocking`` is false and it is taken)."""
        self.folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.folder / ".lock", os.O_RDWR | os.O_CREAT, 0o644)
        # One byte per key, at an offset drawn from the key (48 bits: a collision only
        # makes two different evaluations wait for each other).
        offset = int(key[:12], 16)
        try:
            try:
                fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB, 1, offset)
            except OSError:
                if not blocking:
                    yield False
                    return
                print(f"{self.entry(key)}: another process is evaluating it; waiting for its result", file=sys.stderr)
                fcntl.lockf(fd, fcntl.LOCK_EX, 1, offset)
            yield True
        finally:
            os.close(fd)  # releases the lock

    def cached_result(self, key: str) -> dict | None:
        """The cached result of ``key``, or None; a corrupt one is discarded (and said so)."""
        path = self.entry(key) / "result.json"
        try:
            with open(path, encoding="utf-8") as stream:
                result = json.load(stream)
            if not isinstance(result, dict) or result.get("key") != key or "status" not in result:
                raise ValueError("not the record of this evaluation")
        except FileNotFoundError:
            if self.entry(key).exists():
                self._discard(key, f"{path}: missing")
            return None
        except (ValueError, UnicodeDecodeError) as exc:
            self._discard(key, f"{path}: truncated or corrupt ({exc})")
            return None
        return result

    def _discard(self, key: str, problem: str) -> None:
        print(f"{problem}: discarded, the evaluation runs again", file=sys.stderr)
        shutil.rmtree(self.entry(key))

    def remove_leftovers(self) -> list[Path]:
        """Remove the build folders of killed evaluations (``.tmp-<key>-*``); return them.

        A folder whose key is being evaluated by a live process is kept.
        """
        removed = []
        if not self.folder.is_dir():
            return removed
        for path in sorted(self.folder.glob(".tmp-*")):
            key = path.name[len(".tmp-") :].split("-", 1)[0]
            with self._key_lock(key, blocking=False) as free:
                if free:
                    shutil.rmtree(path, ignore_errors=True)
                    removed.append(path)
        return removed

    def run(self, deck: str, version: str, run, label: str) -> dict:
        """Return the cached result of ``deck`` under ``version``, or run it once and cache it.

        ``run(workdir) -> dict`` does the evaluation inside a fresh folder holding
        ``deck.inp``. The returned dict has ``key``, ``version``, ``wall_time_s``,
        ``libraries`` and ``cached``.
        """
        key = evaluation_key(deck, version)
        with self._key_lock(key):
            return self._run_locked(key, deck, version, run, label)

    def _run_locked(self, key: str, deck: str, version: str, run, label: str) -> dict:
        final = self.entry(key)
        cached = self.cached_result(key)
        if cached is not None:
            return {**cached, "cached": True}
        # Same depth as the final folder, so the deck's relative include resolves in both.
        workdir = Path(tempfile.mkdtemp(prefix=f".tmp-{key}-", dir=self.folder))
        try:
            write_text_atomic(workdir / "deck.inp", deck)
            start = time.perf_counter()
            result = run(workdir)
            wall = time.perf_counter() - start
            result = {**result, "key": key, "version": version, "wall_time_s": wall, "libraries": library_versions()}
            if result["status"] == "timeout":
                # Not a property of the deck but of the limit: a later call may allow longer.
                shutil.rmtree(workdir, ignore_errors=True)
                self._log(key, label, result["status"], wall)
                return {**result, "cached": False}
            write_json_atomic(workdir / "result.json", result)
            try:
                os.rename(workdir, final)
            except OSError:
                # Another job finished the same key first: its result is the same run's result.
                if not (final / "result.json").exists():
                    raise
                shutil.rmtree(workdir, ignore_errors=True)
            self._log(key, label, result["status"], wall)
        except BaseException:
            shutil.rmtree(workdir, ignore_errors=True)
            raise
        return {**result, "cached": False}
