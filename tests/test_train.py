"""Tests of rgtools.train: a tiny run on exported shards, checkpoints, resume, the schedule, DDP."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from test_models_fakes import FakeDataset, fake_collate

from rgtools.errors import ConfigError
from rgtools.models import ModelConfig
from rgtools.train import TrainConfig, cosine_lr, load_model, train

TINY = {"image_size": 32, "channels": 4, "feature_dim": 8, "decoder_hidden": 16}


def test_train_on_shards_writes_checkpoint_and_resumes(tiny_shards, tmp_path):
    cfg = TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="grconvnet", use_depth=True, **TINY),
                      out=str(tmp_path / "run"), epochs=1, batch_size=8)
    result = train(cfg)
    run = tmp_path / "run"
    for name in ("model.safetensors", "config.json", "training_state.pt", "history.json", "loss.png"):
        assert (run / name).is_file(), name
    assert result.steps > 0 and result.samples_per_s > 0
    doc = json.loads((run / "config.json").read_text())
    assert doc["model"]["name"] == "grconvnet" and doc["model"]["use_depth"] is True and doc["epoch"] == 0
    assert doc["train"]["epochs"] == 1 and "rgtools_version" in doc
    model, _ = load_model(run)
    assert model.cfg.in_channels == 4

    resumed = train(TrainConfig(**{**cfg.__dict__, "epochs": 2, "resume": True}))
    assert resumed.steps == 2 * result.steps
    history = json.loads((run / "history.json").read_text())
    assert [e["epoch"] for e in history["epochs"]] == [0, 1]
    with pytest.raises(ConfigError):  # different architecture than the run's config.json
        train(TrainConfig(**{**cfg.__dict__, "model": ModelConfig(name="grconvnet", **TINY), "resume": True,
                             "epochs": 3}))


def test_relevance_weight_trains_on_shards_with_the_readers_masks(tiny_shards, tmp_path):
    # the reader adds the target masks only when the loss needs them; the run logs the relevance term
    cfg = TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="text-grconvnet", fusion="gated",
                                                                     relevance_weight=0.5, **TINY),
                      out=str(tmp_path / "run"), epochs=1, batch_size=8, max_steps_per_epoch=2)
    train(cfg)
    epoch = json.loads((tmp_path / "run" / "history.json").read_text())["epochs"][0]
    assert epoch["relevance"] > 0 and epoch["steps"] == 2


def test_verify_names_trains_on_shards_with_the_catalogs_names(tiny_shards, tmp_path):
    # train fills in the export's catalog as the candidate names and saves them, so eval and predict use them
    from rgtools.catalog import catalog_names
    from rgtools.train import collate_fn, open_dataset

    cfg = TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="reasoning-grconvnet", fusion="gated",
                                                                     verify_names=3, **TINY),
                      out=str(tmp_path / "run"), epochs=1, batch_size=8, max_steps_per_epoch=2)
    train(cfg)
    run = tmp_path / "run"
    assert json.loads((run / "history.json").read_text())["epochs"][0]["verify"] > 0
    model, _ = load_model(run)
    names = catalog_names(str(tiny_shards.path))
    assert model.cfg.target_names == names and model.cfg.verify_names == 3
    batch = next(iter(torch.utils.data.DataLoader(open_dataset(str(tiny_shards.path), split="test", image_size=32),
                                                  batch_size=4, collate_fn=collate_fn())))
    assert set(model.infer(batch).texts) <= set(names)


def test_text_name_loss_warms_up_and_trains_on_shards(tiny_shards, tmp_path):
    from rgtools.catalog import catalog_names

    cfg = TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="text-grconvnet", fusion="gated",
                                                                     name_weight=0.1, **TINY),
                      out=str(tmp_path / "run"), epochs=1, batch_size=8, max_steps_per_epoch=2, text_warmup_steps=5)
    train(cfg)
    history = json.loads((tmp_path / "run" / "history.json").read_text())
    assert history["epochs"][0]["name"] > 0
    assert history["warmup"]["steps"] == 5 and history["warmup"]["pairs"] > 0
    model, _ = load_model(tmp_path / "run")
    assert model.cfg.target_names == catalog_names(str(tiny_shards.path)) and model.cfg.name_weight == 0.1
    assert model.name_head.out_features == len(model.cfg.target_names)


def test_training_reduces_the_loss_on_fixed_samples(tmp_path):
    torch.manual_seed(0)
    cfg = TrainConfig(data="fake", model=ModelConfig(name="text-grconvnet", **TINY), out=str(tmp_path / "t"),
                      epochs=6, batch_size=4, lr=3e-3)
    result = train(cfg, dataset=FakeDataset(8, 32), collate=fake_collate)
    losses = [e["loss"] for e in result.history["epochs"]]
    assert losses[-1] < 0.7 * losses[0]


def test_reasoning_backend_frozen_from_the_third_epoch(tmp_path):
    cfg = TrainConfig(data="fake", model=ModelConfig(name="reasoning-grconvnet", **TINY), out=str(tmp_path / "r"),
                      epochs=3, batch_size=4)
    ds = FakeDataset(8, 32)
    train(TrainConfig(**{**cfg.__dict__, "epochs": 2}), dataset=ds, collate=fake_collate)
    before, _ = load_model(tmp_path / "r")
    train(TrainConfig(**{**cfg.__dict__, "resume": True}), dataset=ds, collate=fake_collate)
    after, _ = load_model(tmp_path / "r")
    decoder = [k for k in before.persistent_state() if k.startswith("reasoner.")]
    assert decoder
    for k in decoder:  # the offline decoder did not move in epoch 3
        assert torch.equal(before.state_dict()[k], after.state_dict()[k]), k
    assert not torch.equal(before.state_dict()["grasp.conv1.0.weight"], after.state_dict()["grasp.conv1.0.weight"])
    hist = json.loads((tmp_path / "r" / "history.json").read_text())
    third = hist["epochs"][2]
    assert third["loss"] == pytest.approx(third["grasp"], rel=1e-6)  # λt = 0


def test_cosine_schedule():
    assert cosine_lr(1.0, 0.0) == 1.0 and cosine_lr(1.0, 1.0) == pytest.approx(0.0)
    assert cosine_lr(2.0, 0.5) == pytest.approx(1.0)


def test_config_errors(tmp_path):
    with pytest.raises(ConfigError):
        TrainConfig(data="").validate()
    with pytest.raises(ConfigError):
        TrainConfig(data="x", epochs=0).validate()
    with pytest.raises(ConfigError):
        TrainConfig(data="x", instruct_json="a.json").validate()  # needs the llava backend
    with pytest.raises(ConfigError):
        train(TrainConfig(data="x", out=str(tmp_path / "none"), resume=True, model=ModelConfig(**TINY)),
              dataset=FakeDataset(2, 32), collate=fake_collate)


@pytest.mark.slow
def test_ddp_two_processes_gloo(tiny_shards, tmp_path):
    torchrun = shutil.which("torchrun", path=str(Path(sys.executable).parent))
    rgtools = shutil.which("rgtools", path=str(Path(sys.executable).parent))
    if torchrun is None or rgtools is None:
        pytest.skip("torchrun / rgtools console scripts not installed")
    env = {**os.environ, "OMP_NUM_THREADS": "1", "RGTOOLS_NO_PROGRESS": "1"}
    out = tmp_path / "ddp"
    proc = subprocess.run(
        [torchrun, "--standalone", "--nproc_per_node", "2", "--no-python", rgtools, "-q", "train",
         "--data", str(tiny_shards.path), "--model", "grconvnet", "--image-size", "32", "--channels", "4",
         "--epochs", "1", "--batch-size", "4", "--device", "cpu", "--out", str(out), "--json"],
        capture_output=True, text=True, timeout=240, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (out / "model.safetensors").is_file()
    model, doc = load_model(out)
    assert doc["step"] > 0


def test_instructions_per_target_and_text_warm_up_on_shards(tiny_shards, tmp_path):
    from rgtools.data import ReasoningGraspDataset

    full = ReasoningGraspDataset(tiny_shards.path, split="train")
    one = ReasoningGraspDataset(tiny_shards.path, split="train", instructions_per_target=1)
    pairs = full.instruction_pairs()
    assert pairs == sorted(set(pairs)) and all(isinstance(t, str) and n for t, n in pairs)
    assert {n for _, n in pairs} <= {s["target_name"] for s in full}
    assert 0 < one.count() < full.count()

    cfg = TrainConfig(data=str(tiny_shards.path), model=ModelConfig(name="reasoning-grconvnet", **TINY),
                      out=str(tmp_path / "w"), epochs=1, batch_size=8, instructions_per_target=1,
                      text_warmup_steps=5)
    result = train(cfg)
    assert result.history["warmup"]["steps"] == 5 and result.history["warmup"]["pairs"] == len(pairs)
    assert result.steps == -(-one.count() // 8)  # one epoch over one instruction per target
    with pytest.raises(ConfigError):
        TrainConfig(data="x", instructions_per_target=-1).validate()
