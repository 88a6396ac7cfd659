"""``rgtools demo`` end to end on a GraspNet-layout root whose parts come from the annotator's storage."""

import json
import shutil

import pytest

from rgtools import parts
from rgtools.cli import main
from rgtools.demo import DemoConfig, run_demo
from rgtools.workspace import Workspace


@pytest.fixture(scope="module")
def annotated_root(tiny_dataset, tmp_path_factory):
    """A copy of the tiny dataset as a user's download would be: no ``parts_gt/``; part labels approved
    in the workspace, as a reviewer leaves them after annotating in the browser."""
    root = tmp_path_factory.mktemp("demo") / "graspnet"
    shutil.copytree(tiny_dataset, root)
    ws = Workspace.for_root(root)
    for obj_id in parts.import_ground_truth(root, ws, num_points=2000):
        obj = parts.load_object_parts(ws, obj_id)
        parts.set_status(obj, "submitted", user="ana")
        parts.set_status(obj, "approved", user="lead")
        parts.save_object_parts(ws, obj, event={"op": "review", "status": "approved"})
    shutil.rmtree(root / "parts_gt")
    return root


def test_demo_on_a_graspnet_layout_root(annotated_root, tmp_path):
    out = tmp_path / "demo"
    cfg = DemoConfig(out=out, root=annotated_root, models=("grconvnet", "reasoning-grconvnet"), epochs=1,
                     image_size=64, channels=8, batch_size=4, max_steps_per_epoch=2, text_warmup_steps=3, workers=1)
    result = run_demo(cfg)

    # every stage ran, on the user's root (nothing synthesised), and each took measurable time
    assert not (out / "dataset").exists()
    assert list(result.stage_seconds) == ["parts", "assign", "project", "instructions", "stats", "export",
                                          "train grconvnet", "train reasoning-grconvnet", "eval", "report"]
    assert all(s >= 0 for s in result.stage_seconds.values())
    # the approved annotations reached the frames: part masks exist
    frames = sorted((result.workspace / "frames").rglob("*.npz"))
    assert frames
    manifest = json.loads((result.shards / "manifest.json").read_text())
    assert manifest["counts"]
    # both models were evaluated in the four scenarios; the reasoning model reports text accuracy
    rows = {r["label"]: r for r in result.metrics["rows"]}
    assert len(rows) == 2
    assert any(r.get("text_accuracy") for r in rows.values())
    for r in rows.values():
        for s in ("object/explicit", "object/implicit", "part/explicit", "part/implicit"):
            assert s in r["scenarios"]
    html = result.report.read_text()
    for heading in ("Dataset statistics", "Sample frames", "Grasp prediction accuracy", "Text generation accuracy",
                    "Prediction overlays", "Stage times"):
        assert heading in html
    assert "<img" in html
    assert "the paper&#x27;s Table III" in html and "Reasoning Grasping (with depth)" in html  # reference rows
    images = list((result.report.parent / "index_files").iterdir())
    assert any(p.name.endswith(".png") for p in images)


def test_demo_rejects_a_missing_root(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["demo", "--root", str(tmp_path / "nope"), "--out", str(tmp_path / "o")])
    assert exc.value.code == 1
    assert "expected a GraspNet-1Billion-layout folder" in capsys.readouterr().err


def test_full_demo_runs_every_table3_row():
    from rgtools.demo import FULL_RUNS

    full = DemoConfig(full=True, models=("grconvnet",))
    assert full.runs == list(FULL_RUNS)
    assert {(m, d) for m, d in full.runs} >= {(m, d) for m in ("vlm-bbox-grconvnet", "text-grconvnet",
                                                            "reasoning-grconvnet") for d in (False, True)}
    assert DemoConfig(models=("grconvnet",), depth=True).runs == [("grconvnet", True)]


def test_report_table3_has_our_rows_in_paper_order_and_the_papers():
    from rgtools.demo import table3_tables

    scen = {s: {"n": 1, "r1": 0.25, "r3": 0.5} for s in ("object/explicit", "object/implicit", "part/explicit",
                                                        "part/implicit")}
    rows = [{"label": "no language", "model": "grconvnet", "depth": False, "scenarios": scen},
            {"label": "reasoning", "model": "reasoning-grconvnet", "depth": False, "scenarios": scen}]
    (_, ours), (_, paper) = table3_tables(rows)
    assert [r["model"] for r in ours] == ["reasoning", "no language"]
    assert ours[0]["part/implicit R@3"] == "50.0%"
    assert len(paper) == 6 and paper[2]["model"] == "Reasoning Grasping" and paper[2]["object/explicit R@1"] == "64.5%"


def test_demo_checks_the_relevance_weight_against_the_fusion_before_any_stage():
    from rgtools.errors import ConfigError

    with pytest.raises(ConfigError, match="--relevance-weight"):
        DemoConfig(models=("text-grconvnet",), relevance_weight=0.1).validate()  # concat has no relevance map
    DemoConfig(models=("text-grconvnet",), fusion="gated", relevance_weight=0.1).validate()
    for flag, bad in (("--key-coords", {"key_coords": True}), ("--key-features", {"key_features": "local"}),
                      ("--verify-names", {"verify_names": 6})):
        with pytest.raises(ConfigError, match=flag):
            DemoConfig(**bad).validate()  # concat again
        DemoConfig(fusion="gated", **bad).validate()
    with pytest.raises(ConfigError, match="--name-weight"):
        DemoConfig(name_weight=float("nan")).validate()
    DemoConfig(name_weight=0.1).validate()  # the text model's name loss needs no relevance map
