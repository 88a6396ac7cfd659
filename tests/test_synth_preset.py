"""``rgtools synth --preset graspnet-size``: what the preset resolves to, and that given options win over it.

The preset's full size (3,500 grasp points per object, 256 frames per camera) is for
``benchmarks/bench_pipeline_scale.py``; the one run here overrides it down to a frame.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from rgtools import graspnet
from rgtools.cli import main
from rgtools.errors import ConfigError
from rgtools.synth import SynthConfig
from rgtools.synth.dataset import GRASPNET_SIZE, PRESETS


def test_graspnet_size_resolves_to_graspnet_dimensions(tmp_path):
    cfg = SynthConfig(out=tmp_path / "gn", preset="graspnet-size").resolved()
    assert cfg.grasp_points == 3500 and cfg.frames == 256 and cfg.cameras == ("kinect", "realsense")
    assert cfg.min_objects == cfg.max_objects == 9
    assert cfg.model_max_edge == 0.002 and cfg.max_model_faces >= 1_000_000 and not cfg.compress_labels
    assert cfg.scenes == 15  # the number of scenes is the user's (the preset does not set it)
    # GraspNet's label density: points × 300 views × 12 angles × 4 depths per object
    assert cfg.grasp_points * 300 * 12 * 4 == 50_400_000
    assert cfg.resolved() is cfg  # resolving twice changes nothing
    cfg.validate()


def test_default_preset_changes_nothing_and_keeps_config_json(tmp_path):
    cfg = SynthConfig(out=tmp_path / "d")
    assert cfg.resolved() == cfg and PRESETS["default"] == {}
    doc = cfg.resolved().to_json()
    assert "preset" not in doc and "compress_labels" not in doc and "_resolved" not in doc
    doc = SynthConfig(out=tmp_path / "g", preset="graspnet-size").resolved().to_json()
    assert doc["preset"] == "graspnet-size" and doc["compress_labels"] is False and doc["grasp_points"] == 3500


def test_options_given_win_over_the_preset(tmp_path):
    # Python: fields that differ from their default are the caller's
    cfg = SynthConfig(out=tmp_path / "gn", preset="graspnet-size", frames=4, grasp_points=12).resolved()
    assert (cfg.frames, cfg.grasp_points, cfg.min_objects) == (4, 12, 9)
    # the command line: a given option wins even where it repeats the default
    cfg = SynthConfig(out=tmp_path / "gn", preset="graspnet-size").resolved({"frames", "compress_labels"})
    assert (cfg.frames, cfg.compress_labels, cfg.grasp_points) == (16, True, 3500)
    assert set(GRASPNET_SIZE) <= {f for f in SynthConfig.__dataclass_fields__}


def test_unknown_preset_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="--preset"):
        SynthConfig(out=tmp_path / "x", preset="huge").validate()  # type: ignore[arg-type]


def test_preset_run_with_overrides_from_the_command_line(tmp_path):
    """One scene, one frame, two objects: the preset's dense models, stored labels and object count, with
    the sizes the command line gave (``--frames 16`` repeats the default and still wins)."""
    out = tmp_path / "gn"
    args = ["synth", "--out", str(out), "--preset", "graspnet-size", "--scenes", "1", "--frames", "1",
            "--grasp-points", "6", "--min-part-points", "0", "--object-ids", "16,17", "--cameras", "kinect",
            "--no-sdf", "--no-textures"]
    try:
        main(args)
    except SystemExit as exc:
        assert not exc.code
    config = json.loads((out / "config.json").read_text())["config"]
    assert config["preset"] == "graspnet-size" and config["frames"] == 1 and config["grasp_points"] == 6
    assert config["min_objects"] == 9 and config["model_max_edge"] == 0.002 and config["cameras"] == ["kinect"]
    assert graspnet.list_frames(out, 0, "kinect") == [0]
    assert graspnet.read_object_id_list(graspnet.object_id_list_path(out, 0)).tolist() != []
    label = graspnet.read_grasp_label(out, 16, collision=False)
    assert isinstance(label.offsets, np.memmap) and label.scores.shape == (6, 300, 12, 4)  # stored, mapped
    # dense: the 2 mm edge gives far more vertices than the default 5 mm
    from rgtools.synth.dataset import _dense, _source_object

    default = SynthConfig(out=tmp_path / "unused")
    coarse = _dense(default, _source_object(default, default.catalog(), 16))
    assert len(graspnet.read_model_mesh(out, 16).vertices) > 2.5 * len(coarse.vertices)
