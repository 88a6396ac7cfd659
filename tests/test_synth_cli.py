"""``rgtools synth`` end to end: determinism across workers, users' meshes, the CLI and its errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from rgtools import graspnet
from rgtools.catalog import catalog_for_root
from rgtools.errors import ConfigError
from rgtools.synth import SynthConfig, synthesize
from rgtools.testing import run_cli

#: scipy.io.savemat writes "Created on: <date>" into the first 116 bytes of every .mat header.
MAT_TEXT_HEADER = 116



def _tree(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_same_seed_gives_identical_files_for_any_number_of_workers(tmp_path):
    common = dict(scenes=2, frames=2, object_ids=(16, 17), cameras=("realsense",), grasp_points=3,
                  min_objects=2, max_objects=2, seed=7)
    one = _tree(synthesize(SynthConfig(out=tmp_path / "one", workers=1, **common)).root)
    two = _tree(synthesize(SynthConfig(out=tmp_path / "two", workers=2, **common)).root)
    assert one.keys() == two.keys()
    assert any(k.endswith("rect/0001.npy") for k in one) and "collision_label/scene_0001/collision_labels.npz" in one
    differ = []
    for name, data in one.items():
        other = two[name]
        if name == "config.json":  # the git commit may move on between the two runs
            a, b = json.loads(data), json.loads(other)
            a.pop("git_sha"), b.pop("git_sha")
            same = a == b
        elif name.endswith(".mat"):  # only the creation date of scipy's header may differ
            same = data[MAT_TEXT_HEADER:] == other[MAT_TEXT_HEADER:]
        else:
            same = data == other
        if not same:
            differ.append(name)
    assert not differ


def _write_meshes(folder):
    folder.mkdir()
    trimesh.creation.box((0.04, 0.06, 0.09)).export(folder / "brick.stl")
    trimesh.creation.icosphere(subdivisions=2, radius=0.03).export(folder / "pebble.ply")


def test_cli_builds_a_dataset_from_user_meshes(tmp_path, capsys):
    _write_meshes(tmp_path / "meshes")
    out = tmp_path / "mine"
    assert run_cli(["-q", "synth", "--out", str(out), "--objects", str(tmp_path / "meshes" / "*"), "--scenes", "1",
                 "--frames", "2", "--cameras", "kinect", "--grasp-points", "4", "--min-objects", "2"]) == 0
    assert "wrote" in capsys.readouterr().out
    catalog = catalog_for_root(out)
    assert [(o.id, o.name, o.parts) for o in catalog] == [(0, "brick", []), (1, "pebble", [])]
    assert graspnet.list_part_ground_truth(out) == []  # object-level only
    assert graspnet.list_frames(out, 0, "kinect") == [0, 1] and graspnet.list_frames(out, 0, "realsense") == []
    report = graspnet.check_root(graspnet.CheckConfig(root=out, poses=True))
    assert not [p for p in report.errors if "realsense" not in p.path], [str(p) for p in report.errors]
    label = graspnet.read_label(graspnet.frame_path(out, 0, "kinect", "label", 0))
    assert set(np.unique(label).tolist()) == {0, 1, 2}
    config = json.loads((out / "config.json").read_text())
    assert config["config"]["objects"].endswith("*") and config["command"] == "rgtools synth"


def test_cli_reports_a_bad_mesh_in_one_line_and_writes_nothing(tmp_path, capsys):
    folder = tmp_path / "meshes"
    _write_meshes(folder)
    box = trimesh.creation.box((0.04, 0.06, 0.09))
    trimesh.Trimesh(box.vertices, box.faces[:-1], process=False).export(folder / "broken.ply")
    out = tmp_path / "mine"
    assert run_cli(["synth", "--out", str(out), "--objects", str(folder / "*"), "--scenes", "1", "--frames", "1"]) == 1
    err = capsys.readouterr().err.strip()
    assert "broken.ply" in err and "watertight" in err and len(err.splitlines()) == 1
    assert not out.exists() and not any(p.name.startswith(".mine") for p in tmp_path.iterdir())


@pytest.mark.parametrize("args, option", [
    (["--scenes", "0"], "--scenes"),
    (["--cameras", "kinect,webcam"], "--cameras"),
    (["--objects", "/nonexistent/*.obj"], "--objects"),
    (["--min-objects", "5", "--max-objects", "3"], "objects per scene"),
])
def test_cli_rejects_bad_options(tmp_path, capsys, args, option):
    assert run_cli(["synth", "--out", str(tmp_path / "x"), *args]) == 1
    assert option in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_existing_output_needs_overwrite(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "notes.txt").write_text("mine")
    with pytest.raises(ConfigError, match="already exists"):
        SynthConfig(out=tmp_path / "data").validate()
    with pytest.raises(ConfigError, match="not a dataset written by rgtools synth"):
        SynthConfig(out=tmp_path / "data", overwrite=True).validate()


def test_help_lists_examples(capsys):
    assert run_cli(["synth", "--help"]) == 0
    assert "rgtools synth --out" in capsys.readouterr().out
