"""``rgtools train --preset paper``: the resolved configuration (nothing is trained)."""

import json

import pytest

from rgtools.errors import ConfigError
from rgtools.models import ModelConfig
from rgtools.testing import run_cli
from rgtools.train import TrainConfig, apply_preset


def _run(args, capsys):
    assert run_cli(args) == 0, capsys.readouterr().err
    return json.loads(capsys.readouterr().out)


def test_paper_preset_resolves_the_papers_hyperparameters(tmp_path, capsys):
    (tmp_path / "instruct.json").write_text("[]")
    cfg = _run(["train", "--data", "shards", "--preset", "paper", "--llava-path", "llava-7b",
                "--instruct-json", str(tmp_path / "instruct.json"), "--print-config"], capsys)
    m = cfg["model"]
    assert (m["name"], m["backend"], m["llava_path"]) == ("reasoning-grconvnet", "llava", "llava-7b")
    assert (m["lora_rank"], m["lora_alpha"], m["image_size"], m["channels"], m["quality_weight"]) == (64, 128, 224, 32, 1.0)
    assert (cfg["batch_size"], cfg["lr"], cfg["epochs"]) == (8, 5e-4, 5)
    assert (cfg["instruct_every"], cfg["instruct_limit"], cfg["instruct_json"]) == (2, 50_000, str(tmp_path / "instruct.json"))
    assert cfg["instructions_per_target"] == 0 and cfg["grad_clip"] == 0.0
    # λt = 1 for epochs 1-2, 0 from the third (and the LoRA frozen), λg = 1: the model's schedule
    from rgtools.models.registry import ReasoningGRConvNet

    assert ReasoningGRConvNet.freeze_epoch == 2


def test_explicit_options_win_over_the_preset(tmp_path, capsys):
    (tmp_path / "instruct.json").write_text("[]")
    cfg = _run(["train", "--data", "shards", "--preset", "paper", "--llava-path", "llava-7b", "--lr", "1e-4",
                "--lora-rank", "16", "--lora-alpha", "32", "--epochs", "3", "--instruct-json", str(tmp_path / "instruct.json"),
                "--print-config"], capsys)
    assert cfg["lr"] == 1e-4 and cfg["epochs"] == 3 and cfg["batch_size"] == 8
    assert cfg["model"]["lora_rank"] == 16 and cfg["model"]["lora_alpha"] == 32


def test_paper_preset_needs_llava_and_instruct_data(tmp_path):
    base = TrainConfig(data="shards", model=ModelConfig())
    with pytest.raises(ConfigError, match="--llava-path"):
        apply_preset(base, "paper")
    with pytest.raises(ConfigError, match="--instruct-json"):
        apply_preset(TrainConfig(data="shards", model=ModelConfig(llava_path="x")), "paper")
    with pytest.raises(ConfigError, match="--preset"):
        apply_preset(base, "fast")
