"""Tests of rgtools.export: encoding, tar layout, splits, executors (byte-identical), resume, Cornell, CLI."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import tarfile
import time
from pathlib import Path

import numpy as np
import pytest
from test_export_support import CATALOG, FakeSource, write_instruction_file
from typer.testing import CliRunner

from rgtools.errors import ConfigError
from rgtools.export import (
    ExportConfig,
    FrameId,
    decode_sample,
    export,
    paper_split,
    read_manifest,
    verify_shards,
)
from rgtools.export.cornell import cpos_text, rect_corners
from rgtools.export.encode import decode_image, encode_png, read_tar, write_tar
from rgtools.export.sample import SampleSettings, bound_grasps, encode_frame
from rgtools.export.units import plan_shards
from rgtools.ids import parse_scene_ids

TESTS_DIR = Path(__file__).resolve().parent


def _config(tmp_path: Path, out: str, **kw) -> ExportConfig:
    root = tmp_path / "root"
    root.mkdir(exist_ok=True)
    instructions = tmp_path / "instructions.jsonl"
    if not instructions.exists():
        write_instruction_file(tmp_path)
    kw.setdefault("frames_per_shard", 2)
    kw.setdefault("executor", "serial")
    return ExportConfig(root=root, out=tmp_path / out, instructions=[instructions], **kw)


def _shard_bytes(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(out.glob("*.tar"))}


# ----------------------------------------------------------------------------------------------- encoding


def test_encode_frame_round_trip_keeps_16_bit_depth_and_arrays():
    frame = FakeSource().load(FrameId(1, "kinect", 2))
    instructions = {"0/handle": ["a", "b"], "3/": ["c"]}
    fields, meta = encode_frame(frame, "train", SampleSettings(rgb_format="png"), CATALOG, instructions)
    assert sorted(fields) == sorted(["rgb.png", "depth.png", "inst.png", "part.png", "rect.npy", "rect_part.npy",
                                     "grasp.npy", "grasp_part.npy", "json"])
    out = decode_sample(fields)
    assert out["depth"].dtype == np.uint16 and out["depth"].max() > 255
    np.testing.assert_array_equal(out["depth"], frame.depth)
    np.testing.assert_array_equal(out["rgb"], frame.rgb)  # png: lossless
    np.testing.assert_array_equal(out["inst"], frame.inst)
    np.testing.assert_array_equal(out["part"], frame.part)
    np.testing.assert_array_equal(out["rects"], frame.rects)
    np.testing.assert_array_equal(out["rect_parts"], frame.rect_parts)
    targets = {(t["obj_id"], t["part"]): t for t in meta["targets"]}
    assert set(targets) == {(0, ""), (0, "handle"), (0, "body"), (3, "")}
    assert targets[(0, "handle")]["num_rects"] == 2 and targets[(0, "")]["num_rects"] == 3
    assert targets[(0, "handle")]["instruction_ids"] == ["a", "b"]
    assert targets[(0, "body")]["instruction_ids"] == []
    assert targets[(0, "handle")]["target_name"] == "mug handle" and targets[(3, "")]["level"] == "object"
    assert json.loads(fields["json"]) == meta


def test_uint16_mask_and_json_schema_is_the_same_for_every_frame():
    src = FakeSource()
    keys = None
    for a in range(3):
        frame = src.load(FrameId(0, "kinect", a))
        frame.inst[0, 0] = 300
        fields, meta = encode_frame(frame, "test", SampleSettings(), {**CATALOG, 299: ("big", [])}, {})
        assert decode_image(fields["inst.png"]).dtype == np.uint16
        keys = keys or sorted(meta)
        assert sorted(meta) == keys


def test_malformed_frames_raise_one_line_data_errors():
    from rgtools.errors import DataError

    frame = FakeSource().load(FrameId(0, "kinect", 0))
    frame.K[0, 0] = np.nan
    with pytest.raises(DataError, match="s0000_kinect_0000: K has non-finite"):
        encode_frame(frame, "train", SampleSettings(), CATALOG, {})
    frame = FakeSource().load(FrameId(0, "kinect", 0))
    frame.rect_parts[0] = 7
    with pytest.raises(DataError, match="part index 7 of object 0"):
        encode_frame(frame, "train", SampleSettings(), CATALOG, {})
    frame = FakeSource().load(FrameId(0, "kinect", 0))
    with pytest.raises(DataError, match="not in the catalog"):
        encode_frame(frame, "train", SampleSettings(), {0: CATALOG[0]}, {})


def test_bound_grasps_keeps_positive_scores_best_first_and_stable():
    grasps = np.zeros((6, 17), np.float32)
    grasps[:, 0] = [0.5, -1, 0.9, 0.5, 0.0, 0.7]
    parts = np.arange(6, dtype=np.int16)
    kept, kept_parts = bound_grasps(grasps, parts, 3)
    np.testing.assert_array_equal(kept[:, 0], np.float32([0.9, 0.7, 0.5]))
    np.testing.assert_array_equal(kept_parts, [2, 5, 0])  # the first 0.5 wins the tie
    assert bound_grasps(grasps, parts, 0)[0].shape == (0, 17)


def test_tar_members_are_reproducible_ustar_and_read_by_webdataset(tmp_path):
    wds = pytest.importorskip("webdataset")
    samples = [("k1", {"b.txt": b"2", "a.txt": b"1"}), ("k2", {"a.txt": b"3"})]
    bufs = []
    for _ in range(2):
        buf = io.BytesIO()
        assert write_tar(buf, samples) == 2
        bufs.append(buf.getvalue())
    assert bufs[0] == bufs[1]
    with tarfile.open(fileobj=io.BytesIO(bufs[0])) as tar:
        members = tar.getmembers()
    assert [m.name for m in members] == ["k1.a.txt", "k1.b.txt", "k2.a.txt"]
    assert {(m.mtime, m.uid, m.gid, m.mode, m.uname) for m in members} == {(0, 0, 0, 0o444, "rgtools")}
    assert read_tar(io.BytesIO(bufs[0])) == [("k1", {"a.txt": b"1", "b.txt": b"2"}), ("k2", {"a.txt": b"3"})]
    path = tmp_path / "x.tar"
    path.write_bytes(bufs[0])
    got = list(wds.WebDataset(str(path), shardshuffle=False))
    assert [s["__key__"] for s in got] == ["k1", "k2"] and got[0]["b.txt"] == b"2"
    with pytest.raises(ValueError, match="dot"):
        write_tar(io.BytesIO(), [("a.b", {"x": b""})])


def test_png_encoding_is_deterministic():
    img = np.random.default_rng(0).integers(0, 65535, (20, 30)).astype(np.uint16)
    assert encode_png(img) == encode_png(img.copy())
    np.testing.assert_array_equal(decode_image(encode_png(img)), img)


# ----------------------------------------------------------------------------------------------- units


def test_paper_split_rule():
    split = paper_split(range(190))
    assert split.train == tuple(range(90)) and split.test == tuple(range(90, 100))
    small = paper_split([3, 1, 2, 0, 4])
    assert small.train == (0, 1, 2, 3) and small.test == (4,)
    assert paper_split([7]).test == (7,) and paper_split([7]).train == ()
    twenty = paper_split(range(20))
    assert len(twenty.test) == 2 and set(twenty.train).isdisjoint(twenty.test)


def test_parse_scene_ids_and_plan_shards():
    assert parse_scene_ids("3, 0-2,2") == [0, 1, 2, 3]
    with pytest.raises(ConfigError, match="--scenes"):
        parse_scene_ids("1-x")
    frames = [FrameId(s, "kinect", a) for s in (1, 0) for a in (1, 0)]
    plans = plan_shards(frames, "train", 3)
    assert [p.name for p in plans] == ["train-000000.tar", "train-000001.tar"]
    assert [f.key for p in plans for f in p.frames] == sorted(f.key for f in frames)


# ----------------------------------------------------------------------------------------------- export


def test_export_writes_manifest_index_and_split_instructions(tmp_path):
    manifest = export(_config(tmp_path, "out"), source=FakeSource())
    out = tmp_path / "out"
    assert manifest == read_manifest(out)
    assert manifest["split"] == {"rule": "paper", "train": [0, 1, 2], "test": [3]}
    assert manifest["counts"]["train"]["frames"] == 9 and manifest["counts"]["test"]["frames"] == 3
    assert [s["name"] for s in manifest["shards"]] == [f"train-{i:06d}.tar" for i in range(5)] + [
        "test-000000.tar", "test-000001.tar"]
    assert verify_shards(out) == []
    assert not list(out.glob("*.tmp"))
    instructions = {json.loads(line)["id"]: json.loads(line)
                    for line in (out / "index" / "instructions.jsonl").read_text().splitlines()}
    for shard in manifest["shards"]:
        with open(out / shard["name"], "rb") as f:
            for key, fields in read_tar(f):
                meta = json.loads(fields["json"])
                assert meta["split"] == shard["split"] and key == meta["key"]
                for target in meta["targets"]:
                    assert target["instruction_ids"]
                    assert {instructions[i]["split"] for i in target["instruction_ids"]} == {shard["split"]}
    samples = (out / "index" / "samples.jsonl").read_text().splitlines()
    assert len(samples) == 12
    total = sum(len(json.loads(t)["instruction_ids"])
                for t in (out / "index" / "targets.jsonl").read_text().splitlines())
    assert total == manifest["counts"]["train"]["samples"] + manifest["counts"]["test"]["samples"]


def test_export_serial_and_process_give_identical_bytes(tmp_path):
    export(_config(tmp_path, "serial", executor="serial"), source=FakeSource())
    export(_config(tmp_path, "process", executor="process", workers=2), source=FakeSource())
    serial, process = _shard_bytes(tmp_path / "serial"), _shard_bytes(tmp_path / "process")
    assert len(serial) == 7 and serial == process
    assert (tmp_path / "serial" / "manifest.json").read_bytes() == (tmp_path / "process" / "manifest.json").read_bytes()
    for name in ("samples", "targets", "instructions"):
        a = (tmp_path / "serial" / "index" / f"{name}.jsonl").read_bytes()
        assert a == (tmp_path / "process" / "index" / f"{name}.jsonl").read_bytes()


@pytest.fixture(scope="module")
def ray_cluster():
    """One real local Ray instance for this module (Ray's start takes seconds)."""
    ray = pytest.importorskip("ray")
    import test_export_support

    # address="local": a private instance, never another session's cluster on this machine
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False,
             object_store_memory=100 * 2**20, _node_ip_address="127.0.0.1")
    ray.cloudpickle.register_pickle_by_value(test_export_support)  # workers cannot import tests/
    yield ray
    ray.shutdown()


@pytest.mark.slow
def test_export_ray_matches_serial(tmp_path, ray_cluster):
    export(_config(tmp_path, "serial", executor="serial"), source=FakeSource())
    export(_config(tmp_path, "ray", executor="ray"), source=FakeSource())
    assert _shard_bytes(tmp_path / "serial") == _shard_bytes(tmp_path / "ray")
    assert (tmp_path / "serial" / "manifest.json").read_bytes() == (tmp_path / "ray" / "manifest.json").read_bytes()
    assert ray_cluster.is_initialized()  # an instance the caller started is left running


@pytest.mark.slow
def test_real_dataset_process_and_ray_match_the_serial_shards(tiny_shards, tmp_path, ray_cluster):
    """The default DatasetSource (a GraspNet-layout root with projected labels) through every executor."""
    for executor in ("process", "ray"):
        config = ExportConfig(root=tiny_shards.root, out=tmp_path / executor, instructions=tiny_shards.instructions,
                              executor=executor, workers=2, frames_per_shard=2)
        assert export(config) == tiny_shards.manifest
        assert _shard_bytes(tmp_path / executor) == _shard_bytes(tiny_shards.path)


@pytest.mark.parametrize("executor", ["serial", "process", "ray"])
def test_worker_errors_reach_the_driver_as_one_line(tmp_path, executor, request):
    from rgtools.errors import RgtoolsError

    if executor == "ray":
        request.getfixturevalue("ray_cluster")
    with pytest.raises(RgtoolsError, match=r"^scenes/s0001_kinect_0002.png: truncated PNG$"):
        export(_config(tmp_path, "out", executor=executor, workers=2),
               source=FakeSource(fail_key="s0001_kinect_0002"))


def test_resume_skips_complete_shards_and_rewrites_corrupt_ones(tmp_path):
    config = _config(tmp_path, "out")
    export(config, source=FakeSource())
    out = tmp_path / "out"
    reference = _shard_bytes(out)
    first = out / "train-000000.tar"
    stamp = first.stat().st_mtime_ns
    damaged = out / "train-000001.tar"
    data = bytearray(damaged.read_bytes())
    data[700] ^= 0xFF
    damaged.write_bytes(bytes(data))
    assert verify_shards(out) == ["train-000001.tar"]
    (out / "test-000001.tar").unlink()
    time.sleep(0.01)
    export(config, source=FakeSource())
    assert first.stat().st_mtime_ns == stamp  # verified and kept
    assert _shard_bytes(out) == reference and verify_shards(out) == []


def test_changed_settings_rewrite_shards(tmp_path):
    export(_config(tmp_path, "out"), source=FakeSource())
    before = _shard_bytes(tmp_path / "out")
    export(_config(tmp_path, "out", max_grasps=1), source=FakeSource())
    after = _shard_bytes(tmp_path / "out")
    assert before.keys() == after.keys() and all(before[k] != after[k] for k in before)


_KILL_SCRIPT = """
import sys
sys.path.insert(0, {tests!r})
from pathlib import Path
from test_export_support import FakeSource
from rgtools.export import ExportConfig, export
export(ExportConfig(root=Path({root!r}), out=Path({out!r}), instructions=[Path({instr!r})], executor="serial",
                    frames_per_shard=2), source=FakeSource(delay_s=0.25))
"""


def test_killed_export_resumes_to_identical_bytes(tmp_path):
    config = _config(tmp_path, "reference")
    export(config, source=FakeSource())
    reference = _shard_bytes(tmp_path / "reference")
    out = tmp_path / "killed"
    script = _KILL_SCRIPT.format(tests=str(TESTS_DIR), root=str(config.root), out=str(out),
                                 instr=str(config.instructions[0]))
    env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
    proc = subprocess.Popen([sys.executable, "-c", script], env=env)
    try:
        deadline = time.monotonic() + 60
        while len(list((out / "_parts").glob("*.json"))) < 2 and proc.poll() is None:
            assert time.monotonic() < deadline, "the export never finished a shard"
            time.sleep(0.02)
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
    written = _shard_bytes(out)
    assert 2 <= len(written) < len(reference)
    for name, data in written.items():  # never a truncated shard under a final name
        assert data == reference[name]
    assert not (out / "manifest.json").exists()
    export(ExportConfig(root=config.root, out=out, instructions=config.instructions, executor="serial",
                        frames_per_shard=2), source=FakeSource())
    assert _shard_bytes(out) == reference
    assert not list(out.glob("*.tmp"))


def test_config_errors_name_the_option(tmp_path):
    with pytest.raises(ConfigError, match="--executor"):
        export(_config(tmp_path, "out", executor="dask"), source=FakeSource())
    with pytest.raises(ConfigError, match="--test-scenes"):
        export(_config(tmp_path, "out", test_scenes="9"), source=FakeSource())
    with pytest.raises(ConfigError, match="--address"):
        export(_config(tmp_path, "out", address="auto"), source=FakeSource())
    with pytest.raises(ConfigError, match="--rgb-format"):
        export(_config(tmp_path, "out", rgb_format="webp"), source=FakeSource())


def test_custom_split_and_single_split(tmp_path):
    manifest = export(_config(tmp_path, "out", test_scenes="0", splits=("test",)), source=FakeSource())
    assert manifest["split"] == {"rule": "custom", "train": [1, 2, 3], "test": [0]}
    assert {s["split"] for s in manifest["shards"]} == {"test"} and manifest["counts"]["test"]["frames"] == 3


# ----------------------------------------------------------------------------------------------- cornell


def test_cornell_corners_span_opening_then_height():
    rects = np.array([[10, 20, 14, 23, 6, 0.9, 0]], np.float32)  # half opening (4, 3) → opening 10
    c = rect_corners(rects)[0]
    assert np.isclose(np.linalg.norm(c[1] - c[0]), 10) and np.isclose(np.linalg.norm(c[2] - c[1]), 6)
    np.testing.assert_allclose(c.mean(axis=0), [10, 20])
    lines = cpos_text(rects).splitlines()
    assert len(lines) == 4 and lines[0] == f"{c[0, 0]:.2f} {c[0, 1]:.2f}"


def test_cornell_export_part_level(tmp_path):
    manifest = export(_config(tmp_path, "cornell", format="cornell", cornell_level="part"), source=FakeSource())
    out = tmp_path / "cornell"
    cpos = sorted((out / "train").glob("*/pcd*cpos.txt"))
    assert len(cpos) == manifest["counts"]["train"]["images"] == 2 * 9  # handle and body in every frame
    rows = [json.loads(line) for line in (out / "index.jsonl").read_text().splitlines()]
    handle = next(r for r in rows if r["part"] == "handle")
    text = (out / handle["path"]).read_text().splitlines()
    assert len(text) == 4 * handle["num_rects"] == 8
    stem = str(out / handle["path"])
    depth = decode_image((Path(stem.replace("cpos.txt", "d.tiff"))).read_bytes())
    assert depth.dtype == np.float32 and depth.max() > 0.255
    assert Path(stem.replace("cpos.txt", "r.png")).is_file()


# ----------------------------------------------------------------------------------------------- CLI


def test_cli_reports_bad_options_in_one_line(tmp_path):
    from rgtools.cli import app

    (tmp_path / "root").mkdir()
    result = CliRunner().invoke(app, ["export", "--root", str(tmp_path / "root"), "--out", str(tmp_path / "o"),
                                      "--executor", "dask"])
    # a Literal choice: click rejects it as a usage error naming the option and the choices
    assert result.exit_code == 2 and "--executor" in result.output and "serial" in result.output
    result = CliRunner().invoke(app, ["export", "--help"])
    assert result.exit_code == 0 and "rgtools export --root" in result.output


# ----------------------------------------------------------------------------------------------- a real root


@pytest.fixture(scope="module")
def projected_root(tiny_graspnet_root, tmp_path_factory):
    """A copy of the tiny GraspNet root with a catalog, imported part labels, assignments and projections."""
    import shutil

    from rgtools.assign import AssignConfig, run_assign
    from rgtools.instructions.records import InstructionRecord, write_records
    from rgtools.parts import import_ground_truth
    from rgtools.project import ProjectConfig, run_project
    from rgtools.workspace import Workspace

    base = tmp_path_factory.mktemp("projected")
    root = base / "root"
    shutil.copytree(tiny_graspnet_root.root, root)
    objects = [{"id": o, "name": f"thing{o}", "category": "box", "parts": ["lid", "side"]} for o in (0, 2)]
    (root / "catalog.json").write_text(json.dumps({"dataset": "synthetic", "version": 1, "objects": objects}))
    import_ground_truth(root, Workspace.for_root(root))
    run_assign(AssignConfig(root=root))
    run_project(ProjectConfig(root=root, min_mask_area=0, min_part_area=0, fric_thresh=1.0))
    records = [InstructionRecord.create("synthetic", o, None, "instruction", "explicit", f"{split} pick {o}",
                                        status="approved", split=split) for o in (0, 2) for split in ("train", "test")]
    write_records(base / "instructions.jsonl", records)
    return root, base / "instructions.jsonl"


def test_cli_exports_a_projected_root_losslessly(projected_root, tmp_path):
    from rgtools import graspnet as g
    from rgtools.cli import app
    from rgtools.project import load_frame_labels
    from rgtools.workspace import Workspace

    root, instructions = projected_root
    out = tmp_path / "shards"
    result = CliRunner().invoke(app, ["export", "--root", str(root), "--out", str(out), "--instructions",
                                      str(instructions), "--executor", "serial", "--rgb-format", "png",
                                      "--max-grasps", "10", "--frames-per-shard", "4"])
    assert result.exit_code == 0, result.output
    manifest = read_manifest(out)
    assert manifest["split"]["train"] == [0] and manifest["split"]["test"] == [1]
    assert manifest["counts"]["train"]["frames"] == manifest["counts"]["test"]["frames"] == 6  # 2 cameras × 3
    ws = Workspace.for_root(root)
    with open(out / "train-000000.tar", "rb") as f:
        key, fields = read_tar(f)[0]
    assert key == "s0000_kinect_0000"
    sample = decode_sample(fields)
    np.testing.assert_array_equal(sample["depth"], g.read_depth(g.frame_path(root, 0, "kinect", "depth", 0)))
    np.testing.assert_array_equal(sample["rgb"], g.read_rgb(g.frame_path(root, 0, "kinect", "rgb", 0)))
    np.testing.assert_array_equal(sample["inst"], g.read_label(g.frame_path(root, 0, "kinect", "label", 0)))
    labels = load_frame_labels(ws.frame(0, "kinect", 0))
    np.testing.assert_array_equal(sample["part"], labels.part_mask)
    np.testing.assert_array_equal(sample["rects"], labels.rects)
    assert len(sample["grasps"]) == min(10, int((labels.grasps[:, 0] > 0).sum()))
    np.testing.assert_allclose(sample["meta"]["K"], g.read_camK(g.camera_file(root, 0, "kinect", "camK")))
    assert sample["meta"]["obj_ids"] == [0, 2] and len(sample["meta"]["object_poses"]) == 2
    stamp = (out / "train-000000.tar").stat().st_mtime_ns
    again = CliRunner().invoke(app, ["export", "--root", str(root), "--out", str(out), "--instructions",
                                     str(instructions), "--executor", "process", "--workers", "2", "--rgb-format",
                                     "png", "--max-grasps", "10", "--frames-per-shard", "4", "--json"])
    assert again.exit_code == 0, again.output
    assert json.loads(again.stdout) == manifest["counts"]
    assert (out / "train-000000.tar").stat().st_mtime_ns == stamp  # resumed: nothing rewritten


def test_frames_without_part_labels_are_reported(projected_root, tmp_path):
    import shutil

    root, instructions = projected_root
    copy = tmp_path / "root"
    shutil.copytree(root, copy)
    with pytest.raises(ConfigError, match="no part labels"):
        export(ExportConfig(root=copy, out=tmp_path / "out", instructions=[instructions], executor="serial"))


def test_re_projected_frames_rewrite_the_shards_that_hold_them(projected_root, tmp_path):
    """A resumed export compares its inputs too: frames re-projected with other settings are not kept stale."""
    import shutil

    from rgtools.project import ProjectConfig, run_project

    root, instructions = projected_root
    copy = tmp_path / "root"
    shutil.copytree(root, copy)
    shutil.copytree(root.parent / "root.rgtools", tmp_path / "root.rgtools")
    config = ExportConfig(root=copy, out=tmp_path / "out", instructions=[instructions], executor="serial",
                          frames_per_shard=2)
    export(config)
    before = _shard_bytes(tmp_path / "out")
    export(config)
    assert _shard_bytes(tmp_path / "out") == before  # nothing changed: every shard kept
    run_project(ProjectConfig(root=copy, min_mask_area=0, min_part_area=0, fric_thresh=0.2))
    export(config)
    after = _shard_bytes(tmp_path / "out")
    assert after.keys() == before.keys() and any(after[k] != before[k] for k in before)
    fresh = tmp_path / "fresh"
    export(ExportConfig(root=copy, out=fresh, instructions=[instructions], executor="serial", frames_per_shard=2))
    assert _shard_bytes(fresh) == after  # the resumed shards are what a fresh export writes
