"""Atomic writes: the whole file or nothing, with the permissions of any new file."""

import stat

from lunarwheel.atomic_io import write_bytes_atomic, write_json_atomic


def test_a_written_file_has_the_users_default_permissions(tmp_path):
    """Not mkstemp's private 0600: what open() would give a new file under the umask."""
    path = write_bytes_atomic(tmp_path / "result.bin", b"wheel")
    plain = tmp_path / "plain.bin"
    plain.write_bytes(b"wheel")
    assert stat.S_IMODE(path.stat().st_mode) == stat.S_IMODE(plain.stat().st_mode)
    assert path.read_bytes() == b"wheel"


def test_a_rewrite_replaces_the_file_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "state.json"
    write_json_atomic(path, {"generation": 1})
    write_json_atomic(path, {"generation": 2})
    assert '"generation": 2' in path.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["state.json"]
