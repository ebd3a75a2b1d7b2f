"""One campaign, one writer: the lock of ``results/<campaign>/``.

Snakemake runs with ``nolock`` (its own lock outlives a killed run and refuses the
restart), so the workflow takes this one instead: the Snakemake process that runs a
campaign's jobs holds an exclusive ``flock`` on ``results/<campaign>/.lock`` from the
moment it loads the workflow until it exits, and writes its pid, host, start time and
command line into the file. A second Snakemake on the same campaign is refused at once,
with the holder named. The kernel releases the lock when the holder dies however it dies
(``kill -9`` included), so a killed run's lock is simply taken over by the next run, which
says whose it was. The file stays (removing a lock file races with the next taker); a
clean exit empties it.

Only the main process that runs jobs takes it (:func:`runs_jobs`): not a dry run, a lint,
a report or a summary, and not the Snakemake that a Slurm job starts on its node
(``workflow.is_main_process`` is false there).
"""

from __future__ import annotations

import atexit
import errno
import fcntl
import json
import os
import socket
import sys
import time
from pathlib import Path

__all__ = ["CampaignLocked", "LOCK_NAME", "hold_campaign_lock", "runs_jobs"]

LOCK_NAME = ".lock"

# Snakemake options under which no job runs: these processes read the campaign only.
_READ_ONLY_OPTIONS = (
    "dryrun",
    "lint",
    "report",
    "summary",
    "detailed_summary",
    "dag",
    "rulegraph",
    "filegraph",
    "d3dag",
    "list_rules",
    "list_target_rules",
    "list_changes",
    "print_compilation",
    "unlock",
    "containerize",
    "export_cwl",
)

# The open lock file of this process (kept open: closing it releases the lock).
_held: dict[Path, int] = {}


class CampaignLocked(RuntimeError):
    """Another live process holds the campaign's lock."""


def runs_jobs(argv) -> bool:
    """Whether a Snakemake command line (without the program name) runs jobs."""
    from snakemake.cli import get_argument_parser

    try:
        options, _ = get_argument_parser().parse_known_args(list(argv))
    except SystemExit:  # not a command line Snakemake's parser knows: be safe and lock
        return True
    return not any(getattr(options, name, None) for name in _READ_ONLY_OPTIONS)


def _describe(holder: dict) -> str:
    started = holder.get("started")
    when = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(started)) if isinstance(started, (int, float)) else "?"
    return f"pid {holder.get('pid')} on {holder.get('host')}, started {when} ({holder.get('command')})"


def _read_holder(fd: int) -> dict:
    os.lseek(fd, 0, os.SEEK_SET)
    raw = os.read(fd, 1 << 16)
    try:
        holder = json.loads(raw) if raw.strip() else {}
    except ValueError:
        return {}
    return holder if isinstance(holder, dict) else {}


def _alive_here(holder: dict) -> bool:
    """Whether the recorded holder is a live Snakemake on this host (not a reused pid)."""
    pid, started = holder.get("pid"), holder.get("started")
    if holder.get("host") != socket.gethostname() or not isinstance(pid, int) or pid == os.getpid():
        return False
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as stream:
            if b"snakemake" not in stream.read():
                return False
        with open(f"/proc/{pid}/stat", encoding="ascii") as stream:
            ticks = int(stream.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/stat", encoding="ascii") as stream:
            boot = next(int(line.split()[1]) for line in stream if line.startswith("btime"))
    except (OSError, ValueError, IndexError, StopIteration):
        return False
    # A process that started after the holder wrote its start time is another one.
    return not isinstance(started, (int, float)) or boot + ticks / os.sysconf("SC_CLK_TCK") <= started + 2.0


def hold_campaign_lock(results_dir, say=None) -> dict:
    """Take the lock of ``results_dir`` for the life of this process; return the previous holder.

    ``say`` gets one line when a killed run's lock is taken over.

    Raises
    ------
    CampaignLocked
        If another process holds it, naming that process.
    OSError
        If the lock file cannot be made (naming it and the cause).
    """
    results_dir = Path(results_dir)
    path = results_dir / LOCK_NAME
    if path in _held:
        return {}
    try:
        return _take(results_dir, path, say)
    except OSError as exc:
        if exc.filename is not None:
            raise
        raise OSError(exc.errno, exc.strerror, os.fspath(path)) from exc


def _take(results_dir: Path, path: Path, say) -> dict:
    results_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as exc:
        holder = _read_holder(fd)
        os.close(fd)
        if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
            raise OSError(exc.errno, exc.strerror, os.fspath(path)) from exc
        raise CampaignLocked(
            f"{results_dir} is being written by another run: {_describe(holder)}; "
            f"wait for it to end or stop it (kill {holder.get('pid', '<pid>')}) and run the same command again"
        ) from None
    previous = _read_holder(fd)
    if previous and _alive_here(previous):
        # The lock was free although its holder lives: a filesystem that does not keep
        # locks. Refuse rather than write beside it.
        os.close(fd)
        raise CampaignLocked(
            f"{results_dir} is being written by another run: {_describe(previous)} "
            f"(its lock is not kept by this filesystem); wait for it to end or stop it"
        )
    holder = {
        "pid": os.getpid(),
        "host": socket.gethostname(),
        "started": time.time(),
        "command": " ".join(["snakemake", *sys.argv[1:]]),
    }
    os.ftruncate(fd, 0)
    os.pwrite(fd, (json.dumps(holder) + "\n").encode("utf-8"), 0)
    os.fsync(fd)
    _held[path] = fd
    atexit.register(_release, path)
    if previous and say is not None:
        say(f"took over the lock of {path} from {_describe(previous)}, which is no longer running")
    return previous


def _release(path: Path) -> None:
    """Empty the lock file and close it (a clean exit leaves no holder behind)."""
    fd = _held.pop(path, None)
    if fd is None:
        return
    try:
        os.ftruncate(fd, 0)
    finally:
        os.close(fd)
