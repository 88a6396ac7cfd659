"""Tests of rgtools.evaluate (the rectangle metric, R@k tables, predictions files) and rgtools.predict."""

import json

import cv2
import numpy as np
import pytest

from rgtools.errors import DataError
from rgtools.evaluate import (
    EvalConfig,
    canonical_name,
    evaluate,
    match_matrix,
    read_predictions,
    recall_at_k,
    rescale_rects,
    table2_markdown,
    table3_markdown,
)
from rgtools.grasps import rect_from_center_angle
from rgtools.models import ModelConfig
from rgtools.predict import PredictConfig, predict, rects_from_crop
from rgtools.testing import run_cli
from rgtools.train import TrainConfig, train


def rect(cx, cy, deg, w=40.0, h=16.0):
    return rect_from_center_angle(cx, cy, np.deg2rad(deg), w, h)[0]


@pytest.fixture(scope="module")
def tiny_ckpt(tiny_shards, tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "grconvnet"
    train(TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="grconvnet", image_size=32, channels=4),
                      out=str(out), epochs=1, batch_size=8))
    return out


def test_rectangle_metric_angle_gate_is_pi_periodic():
    gt = rect(50, 50, 10)[None]
    cases = {0: True, 35: True, 39.9: True, 40.1: False, 190: True, -15: True, 100: False}
    for deg, expected in cases.items():
        assert match_matrix(rect(50, 50, deg)[None], gt)[0, 0] == expected, deg
    assert match_matrix(rect(50, 50, 10)[None], gt, angle_threshold_deg=5)[0, 0]


def test_rectangle_metric_iou_threshold():
    gt = rect(50, 50, 0)[None]  # 40 × 16, area 640
    # Shifted along the opening axis by d: IoU = (40 − d) / (40 + d); > 0.25 iff d < 24.
    assert match_matrix(rect(73, 50, 0)[None], gt)[0, 0]
    assert not match_matrix(rect(75, 50, 0)[None], gt)[0, 0]
    assert match_matrix(rect(50, 50, 0)[None], gt, iou_threshold=0.99)[0, 0]  # identical: IoU 1
    assert match_matrix(np.zeros((0, 7)), gt).shape == (0, 1)


def test_recall_at_k_uses_any_of_the_top_k_and_any_gt():
    gt = np.stack([rect(20, 20, 0), rect(80, 80, 90)])
    pred = np.stack([rect(50, 50, 0), rect(80, 80, 88), rect(20, 20, 0)])
    assert recall_at_k(pred, gt) == {1: False, 3: True}
    assert recall_at_k(pred[1:], gt) == {1: True, 3: True}
    assert recall_at_k(np.zeros((0, 7)), gt) == {1: False, 3: False}


def test_canonical_name():
    assert canonical_name("  Mug  Handle ") == "mug handle"
    assert canonical_name("t - shirt") == canonical_name("T-shirt")


def _gt_predictions(tiny_shards, path, size=32, shift=0.0):
    from rgtools.data import ReasoningGraspDataset

    lines = []
    for s in ReasoningGraspDataset(tiny_shards.path, split="test", image_size=size):
        rects = s["rects"].numpy().copy()
        rects[:, [0, 2]] += shift
        lines.append(json.dumps({"key": s["key"], "instruction_id": s["instruction_id"], "image_size": size,
                                 "rects": rects[:3].tolist(), "text": s["target_name"]}))
    path.write_text("\n".join(lines) + "\n")
    return len(lines)


def test_perfect_predictions_score_one_and_far_ones_zero(tiny_shards, tmp_path):
    n = _gt_predictions(tiny_shards, tmp_path / "perfect.jsonl", size=64)
    _gt_predictions(tiny_shards, tmp_path / "far.jsonl", size=32, shift=100.0)
    result = evaluate(EvalConfig(data=str(tiny_shards.path), predictions=[str(tmp_path / "perfect.jsonl"),
                                                                          str(tmp_path / "far.jsonl")],
                                 image_size=32, out=str(tmp_path / "eval"), num_overlays=2))
    perfect, far = result.metrics["rows"]
    assert perfect["samples"] == n and perfect["missing"] == 0
    assert perfect["scenarios"]["all"]["r1"] == 1.0  # rescaled from 64 px to 32 px
    assert far["scenarios"]["all"]["r3"] == 0.0
    assert perfect["text_accuracy"]["all"] == 1.0
    assert len(result.overlays) == 4 and all(p.is_file() for p in result.overlays)
    assert (tmp_path / "eval" / "metrics.json").is_file()


def test_evaluate_checkpoint_tables_and_predictions_round_trip(tiny_shards, tiny_ckpt, tmp_path):
    out = tmp_path / "eval"
    result = evaluate(EvalConfig(data=str(tiny_shards.path), ckpts=[str(tiny_ckpt)], out=str(out), num_overlays=4))
    row = result.metrics["rows"][0]
    assert row["label"].startswith("GR-ConvNet") and row["samples"] > 0 and row["seconds_per_1000"] > 0
    for scen in ("object/explicit", "object/implicit", "part/explicit", "part/implicit"):
        assert 0.0 <= row["scenarios"][scen]["r1"] <= row["scenarios"][scen]["r3"] <= 1.0
    table = result.table_md.read_text()
    assert "Implicit Instruction<br>Part Grasping" in table and row["label"] in table
    assert result.text_md is None  # no reasoning model
    preds = read_predictions(row["predictions"])
    assert len(preds) == row["samples"] and all(r["rects"].shape[1] == 7 for r in preds.values())
    again = evaluate(EvalConfig(data=str(tiny_shards.path), predictions=[row["predictions"]], image_size=32,
                                out=str(tmp_path / "again"), num_overlays=0))
    assert again.metrics["rows"][0]["scenarios"] == row["scenarios"]


GOOD = [10.0, 12.0, 30.0, 12.0, 10.0, 0.9, 3]


@pytest.mark.parametrize(("rects", "field", "problem"), [
    ([[1, 2, 3, 4, 5]], "rects[0]", "expected 7 numbers"),                     # a 5-number row: not regrouped
    ([GOOD, [1, 2, 3, 4, 5, 6, 7, 8]], "rects[1]", "got 8"),
    ([GOOD[:4] + ["x", 0.5, 1]], "rects[0][4]", "expected a number, got 'x'"),
    ([GOOD[:5] + [float("nan"), 1]], "rects[0][5]", "finite"),
    ([GOOD[:2] + [True] + GOOD[3:]], "rects[0][2]", "expected a number"),
    ([1, 2, 3, 4, 5, 6, 7], "rects[0]", "expected 7 numbers"),                  # flat, not a list of rows
])
def test_malformed_prediction_rows_name_file_line_and_field(tmp_path, rects, field, problem):
    path = tmp_path / "bad.jsonl"
    good = json.dumps({"key": "k0", "instruction_id": "i0", "rects": [GOOD]})
    path.write_text(good + "\n\n" + json.dumps({"key": "k1", "instruction_id": "i1", "rects": rects},
                                               allow_nan=True) + "\n")
    with pytest.raises(DataError) as exc:
        read_predictions(path)
    msg = str(exc.value)
    assert msg.startswith(f"{path}: line 3, field {field}:") and problem in msg and "\n" not in msg


@pytest.mark.parametrize(("line", "problem"), [
    ("not json", "line 1: not JSON"),
    ('{"key": "a", "rects": []}', "line 1, field instruction_id: missing"),
    ('{"key": "a", "instruction_id": "b", "rects": [], "image_size": -3}', "field image_size"),
    ('{"key": "a", "instruction_id": "b", "rects": {"x": 1}}', "field rects: expected a list"),
])
def test_malformed_prediction_lines(tmp_path, line, problem):
    (tmp_path / "bad.jsonl").write_text(line + "\n")
    with pytest.raises(DataError, match=problem):
        read_predictions(tmp_path / "bad.jsonl")


def test_rescale_maps_pixel_centres_and_round_trips():
    rects = np.array([[10.0, 20.5, 31.25, 20.5, 8.0, 0.7, 4.0], [0.0, 0.0, 223.0, 223.0, 1.0, 0.1, 2.0]])
    up = rescale_rects(rects, 224, 448)
    # pixel centre 0 of the 224 crop covers [-0.5, 0.5) → centre 0.5 of the 448 crop; 223 → 446.5
    assert np.allclose(up[1, :4], [0.5, 0.5, 446.5, 446.5])
    assert np.allclose(up[:, 4], 2 * rects[:, 4]) and np.allclose(up[:, 5:], rects[:, 5:])
    assert np.allclose(rescale_rects(up, 448, 224), rects, atol=1e-5)
    assert np.allclose(rescale_rects(rects, 224, 224), rects)


def test_prediction_rescaled_from_another_crop_size_is_scored_like_the_original(tiny_shards, tmp_path):
    """Ground truth written at 64 px and read at 32 px: a naive × 0.5 would shift each point by 0.25 px; the
    scored rectangles must equal the 32 px ground truth exactly (checked on the decoded records)."""
    from rgtools.data import ReasoningGraspDataset

    at32 = {(s["key"], s["instruction_id"]): s["rects"].numpy() for s in
            ReasoningGraspDataset(tiny_shards.path, split="test", image_size=32)}
    _gt_predictions(tiny_shards, tmp_path / "p64.jsonl", size=64)
    recs = read_predictions(tmp_path / "p64.jsonl")
    key = next(iter(recs))
    back = rescale_rects(recs[key]["rects"], 64, 32)
    assert np.allclose(back[:, :5], at32[key][:3, :5], atol=0.02)


def test_table3_layout_paper_order_and_reference():
    scen = {s: {"n": 2, "r1": 0.5, "r3": 1.0} for s in ("object/explicit", "object/implicit", "part/explicit",
                                                       "part/implicit")}
    rows = [{"label": "R (with depth)", "model": "reasoning-grconvnet", "depth": True, "scenarios": scen},
            {"label": "No language", "model": "grconvnet", "depth": False, "scenarios": scen},
            {"label": "R", "model": "reasoning-grconvnet", "depth": False, "scenarios": scen},
            {"label": "Box", "model": "vlm-bbox-grconvnet", "depth": False, "scenarios": scen},
            {"label": "T", "model": "text-grconvnet", "depth": False, "scenarios": scen}]
    md = table3_markdown(rows)
    ours, paper = md.split("For reference")
    labels = [line.split("|")[1].strip() for line in ours.splitlines() if line.startswith("| ") and "%" in line]
    assert labels == ["Box", "T", "R", "R (with depth)", "No language"]
    assert ours.count("50.00%") == 20 and ours.count("100.00%") == 20
    assert "| Reasoning Grasping (with depth) | 60.75% | 76.63% |" in paper and paper.count("%") >= 48
    assert "CLIP + GR-ConvNet | 50.40%" in paper
    t2 = table2_markdown([{"label": "R", "text_accuracy": {s: 0.5 for s in scen}}])
    assert "| Object Grasping | 50.00% | 50.00% |" in t2 and "| Part Grasping | 95.33% | 88.79% |" in t2


def test_protocols_resolve_threshold_and_distance():
    assert EvalConfig(data="x", predictions=[]).peak_settings(224) == (None, 20)
    assert EvalConfig(data="x", protocol="grconvnet").peak_settings(128) == (0.2, 11)
    assert EvalConfig(data="x", protocol="grconvnet", peak_threshold=0.5, min_distance=3).peak_settings(64) == (0.5, 3)
    from rgtools.errors import ConfigError

    with pytest.raises(ConfigError, match="--protocol"):
        EvalConfig(data="x", ckpts=["r"], protocol="nope").validate()


def test_grconvnet_protocol_drops_low_quality_peaks(tiny_shards, tiny_ckpt, tmp_path):
    top = evaluate(EvalConfig(data=str(tiny_shards.path), ckpts=[str(tiny_ckpt)], out=str(tmp_path / "a"),
                              num_overlays=0))
    ref = evaluate(EvalConfig(data=str(tiny_shards.path), ckpts=[str(tiny_ckpt)], out=str(tmp_path / "b"),
                              num_overlays=0, protocol="grconvnet", peak_threshold=1e6))
    assert top.metrics["rows"][0]["protocol"] == "topk" and ref.metrics["rows"][0]["peak_threshold"] == 1e6
    kept = [len(r["rects"]) for r in read_predictions(ref.metrics["rows"][0]["predictions"]).values()]
    assert max(kept) == 0 and ref.metrics["rows"][0]["scenarios"]["all"]["r3"] == 0.0
    # top-k keeps peaks whatever their quality: every sample gets some (at most k; a tiny crop may hold fewer
    # peaks that are min_distance apart)
    counts = [len(r["rects"]) for r in read_predictions(top.metrics["rows"][0]["predictions"]).values()]
    assert min(counts) >= 1 and max(counts) <= 3
    per = top.metrics["rows"][0]["per_target"]
    assert per and sum(t["n"] for t in per) == top.metrics["rows"][0]["samples"]


def test_predict_image_with_depth_and_camera(tiny_ckpt, tmp_path):
    rng = np.random.default_rng(0)
    cv2.imwrite(str(tmp_path / "rgb.png"), rng.integers(0, 255, (48, 64, 3), dtype=np.uint8))
    cv2.imwrite(str(tmp_path / "depth.png"), np.full((48, 64), 700, np.uint16))
    (tmp_path / "K.json").write_text(json.dumps({"fx": 60.0, "fy": 60.0, "cx": 32.0, "cy": 24.0}))
    result = predict(PredictConfig(ckpt=str(tiny_ckpt), rgb=str(tmp_path / "rgb.png"), depth=str(tmp_path / "depth.png"),
                                   camera=str(tmp_path / "K.json"), instruction="pick up the mug", k=2,
                                   out=str(tmp_path / "pred")))
    assert 1 <= len(result.rects) <= 2 and result.text is None
    assert np.all((result.rects[:, 0] >= 8) & (result.rects[:, 0] <= 56))  # inside the centred 48 px crop
    assert result.grasps is not None and result.grasps.shape[1] == 17
    assert np.allclose(result.grasps[:, 15], 0.7)  # height from the depth at the grasp point (metres)
    doc = json.loads(result.json_path.read_text())
    assert len(doc["rects"]) == len(result.rects) and result.overlay_path.is_file()
    back = rects_from_crop(result.rects_crop, tuple(doc["crop"]))
    assert np.allclose(back, result.rects, atol=1e-3)



def test_cli_eval_and_predict(tiny_shards, tiny_ckpt, tmp_path, capsys):
    assert run_cli(["eval", "--ckpt", str(tiny_ckpt), "--data", str(tiny_shards.path), "--out", str(tmp_path / "e"),
                 "--overlays", "0", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[0]["samples"] > 0
    cv2.imwrite(str(tmp_path / "x.png"), np.zeros((40, 40, 3), np.uint8))
    assert run_cli(["predict", "--ckpt", str(tiny_ckpt), "--rgb", str(tmp_path / "x.png"), "--instruction", "grab it",
                 "--out", str(tmp_path / "p")]) == 0
    assert "overlay" in capsys.readouterr().out
    assert run_cli(["eval", "--data", str(tiny_shards.path)]) == 1  # neither --ckpt nor --predictions
    assert "--ckpt" in capsys.readouterr().err


def test_catalog_names_for_constrained_decoding(tmp_path):
    from rgtools.catalog import bundled_catalog
    from rgtools.evaluate import catalog_names

    (tmp_path / "manifest.json").write_text(json.dumps({"dataset": "synthetic"}))
    names = catalog_names(str(tmp_path))
    obj = next(iter(bundled_catalog("synthetic")))
    assert obj.name in names and (not obj.parts or obj.target_name(obj.parts[0]) in names)
    with pytest.raises(DataError):
        catalog_names(str(tmp_path / "missing"))


def test_predict_refuses_bad_intrinsics_and_a_crop_outside_the_image(tiny_ckpt, tmp_path):
    from rgtools.errors import RgtoolsError

    rng = np.random.default_rng(0)
    cv2.imwrite(str(tmp_path / "rgb.png"), rng.integers(0, 255, (48, 64, 3), dtype=np.uint8))
    cv2.imwrite(str(tmp_path / "depth.png"), np.full((48, 64), 700, np.uint16))
    (tmp_path / "K.json").write_text(json.dumps({"fx": 0.0, "fy": 60.0, "cx": 32.0, "cy": 24.0}))
    with pytest.raises(RgtoolsError, match="fx, fy > 0"):
        predict(PredictConfig(ckpt=str(tiny_ckpt), rgb=str(tmp_path / "rgb.png"), depth=str(tmp_path / "depth.png"),
                              camera=str(tmp_path / "K.json"), instruction="pick up the mug", out=str(tmp_path / "p")))
    with pytest.raises(RgtoolsError, match="inside the 64x48 image"):
        predict(PredictConfig(ckpt=str(tiny_ckpt), rgb=str(tmp_path / "rgb.png"), crop=(40, 0, 40),
                              instruction="pick up the mug", out=str(tmp_path / "p")))
