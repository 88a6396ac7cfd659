"""Export faults: a full disk mid-shard, a file-size limit in worker processes, truncated shards and records.

Each run must stop with one line or repair what it finds, never keep a truncated shard, and a rerun must
finish byte-identical to an export that never failed.
"""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_export_support import FakeSource, export_config, export_tree

from rgtools.errors import RgtoolsError
from rgtools.export import export, read_manifest, verify_shards

TESTS_DIR = Path(__file__).resolve().parent


@pytest.fixture
def reference(tmp_path):
    export(export_config(tmp_path, "ref"), source=FakeSource())
    return export_tree(tmp_path / "ref")


def test_full_disk_mid_shard_stops_with_one_line_and_resumes(tmp_path, reference, monkeypatch):
    import rgtools.export.writer as writer

    real_write_tar = writer.write_tar
    calls = {"n": 0}

    def filling_disk(f, samples):  # the third shard hits ENOSPC after part of it reached the file
        calls["n"] += 1
        if calls["n"] == 3:
            f.write(b"\0" * 3000)
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real_write_tar(f, samples)

    monkeypatch.setattr(writer, "write_tar", filling_disk)
    out = tmp_path / "out"
    with pytest.raises(RgtoolsError) as exc:
        export(export_config(tmp_path, "out"), source=FakeSource())
    message = str(exc.value)
    assert "\n" not in message and message.startswith(str(out / "train-000002.tar") + ": No space left on device")
    assert "rerun" in message
    assert not list(out.glob("*.tmp")) and not (out / "manifest.json").exists()
    written = export_tree(out)
    assert {k for k in written if k.endswith(".tar")} == {"train-000000.tar", "train-000001.tar"}
    assert all(written[k] == reference[k] for k in written if k.endswith(".tar"))
    monkeypatch.setattr(writer, "write_tar", real_write_tar)
    export(export_config(tmp_path, "out"), source=FakeSource())
    assert export_tree(out) == reference and verify_shards(out) == []


def _kill_marked(mark: str) -> None:
    """SIGKILL the processes (descendants of this test's subprocess) whose environment carries ``mark``."""
    needle = f"RGTOOLS_TEST_MARK={mark}".encode()
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) == os.getpid():
            continue
        try:
            if needle in (proc / "environ").read_bytes().split(b"\0"):
                os.kill(int(proc.name), signal.SIGKILL)
        except (OSError, ValueError):
            continue


_LIMITED = """
import resource, signal, sys
sys.path.insert(0, {tests!r})
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes past the limit fail with EFBIG instead of killing us
resource.setrlimit(resource.RLIMIT_FSIZE, ({limit}, {limit}))
from pathlib import Path
from test_export_support import FakeSource
from rgtools.errors import RgtoolsError
from rgtools.export import ExportConfig, export
try:
    export(ExportConfig(root=Path({root!r}), out=Path({out!r}), instructions=[Path({instr!r})],
                        executor="process", workers=2, frames_per_shard=2), source=FakeSource())
except RgtoolsError as exc:
    print(exc)
    sys.exit(3)
"""


def test_file_size_limit_in_worker_processes_is_one_line_and_resumable(tmp_path, reference):
    """A real kernel refusal (RLIMIT_FSIZE → EFBIG) inside the process pool's workers."""
    limit = 8192
    assert min(len(v) for k, v in reference.items() if k.endswith(".tar")) > limit
    config = export_config(tmp_path, "out")
    script = _LIMITED.format(tests=str(TESTS_DIR), limit=limit, root=str(config.root), out=str(config.out),
                             instr=str(config.instructions[0]))
    mark = f"rgtools-test-{os.getpid()}-{time.monotonic_ns()}"
    env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1", "RGTOOLS_TEST_MARK": mark}
    out_path = tmp_path / "limited.out"
    try:
        with open(out_path, "w") as out_file:  # a file, not a pipe: a stray grandchild cannot block the read
            proc = subprocess.run([sys.executable, "-c", script], env=env, stdout=out_file, stderr=subprocess.STDOUT,
                                  timeout=120)
    finally:
        _kill_marked(mark)  # pool processes of the limited run that outlived it (rare, under load)
    output = out_path.read_text()
    proc.stdout, proc.stderr = output, output
    assert proc.returncode == 3, proc.stderr[-2000:]
    lines = [line for line in proc.stdout.splitlines() if "while writing" in line]
    assert len(lines) == 1 and "File too large while writing" in lines[0] and ".tar" in lines[0], proc.stdout[-2000:]
    assert not list(config.out.glob("*.tar")) and not list(config.out.glob("*.tmp"))
    export(config, source=FakeSource())
    assert export_tree(config.out) == reference


def test_truncated_shards_records_and_temporaries_are_repaired(tmp_path, reference):
    config = export_config(tmp_path, "out")
    export(config, source=FakeSource())
    out = config.out
    shard = out / "train-000001.tar"
    shard.write_bytes(shard.read_bytes()[:-1024])  # a truncated shard under its final name
    record = out / "_parts" / "train-000003.tar.json"
    record.write_text(record.read_text()[:100])  # a truncated completion record
    (out / "train-000004.123-abcd.tar.tmp").write_bytes(b"partial")  # left by a killed worker
    assert verify_shards(out) == ["train-000001.tar"]
    kept = out / "train-000000.tar"
    stamp = kept.stat().st_mtime_ns
    manifest = export(config, source=FakeSource())
    assert export_tree(out) == reference and verify_shards(out) == []
    assert kept.stat().st_mtime_ns == stamp
    assert json.loads(record.read_text())["sha256"] == next(s["sha256"] for s in manifest["shards"]
                                                           if s["name"] == "train-000003.tar")
    assert manifest == read_manifest(tmp_path / "ref")


def test_cornell_full_disk_is_one_line(tmp_path, monkeypatch):
    import rgtools.fileio as fileio

    real = fileio.write_bytes

    def full(path, data):
        if str(path).endswith("d.tiff"):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
        return real(path, data)

    monkeypatch.setattr(fileio, "write_bytes", full)
    with pytest.raises(RgtoolsError, match=r"_d\.tiff: No space left on device while writing") as exc:
        export(export_config(tmp_path, "out", format="cornell"), source=FakeSource())
    assert "\n" not in str(exc.value)
    assert not (tmp_path / "out" / "manifest.json").exists() and not list((tmp_path / "out" / "_parts").glob("*"))
