"""The LLaVA + LoRA reasoning backend on a tiny random LLaVA built offline from configs."""

import pytest
import torch
from test_models_fakes import FakeDataset, fake_collate

pytest.importorskip("peft")
transformers = pytest.importorskip("transformers")

from rgtools.models import ModelConfig, build_model  # noqa: E402
from rgtools.models.llava import InstructMixer, LlavaReasoner  # noqa: E402


@pytest.fixture(scope="module")
def tiny_llava(tmp_path_factory):
    """A random 2-layer LLaVA (CLIP 32 px / patch 8, Llama hidden 64) and a word-level tokenizer, saved."""
    from rgtools.testing import tiny_llava as build

    batch = fake_collate(FakeDataset(12, 32, seed=3).samples)
    words = {w for t in batch["instruction"] + batch["target_name"] for w in t.split()}
    words |= {"photo", "a", "describe", "it", "is"}
    path = build(tmp_path_factory.mktemp("tiny_llava"), words)
    return path, batch


def test_lora_targets_llm_linears_and_projector_only(tiny_llava):
    path, _ = tiny_llava
    r = LlavaReasoner.from_pretrained(path, ModelConfig(lora_rank=4, lora_alpha=8))
    names = [n for n, p in r.model.named_parameters() if p.requires_grad]
    lora = {n.split(".lora_")[0] for n in names if "lora_" in n}
    assert any("multi_modal_projector.linear_1" in n for n in lora)
    for kind in ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"):
        assert any(f"language_model.layers.0.{'self_attn' if 'proj' in kind and kind[0] in 'qkvo' else 'mlp'}.{kind}"
                   in n for n in lora), kind
    assert not any("vision_tower" in n for n in names)
    assert any("trainable_tokens" in n for n in names)
    assert r.tokenizer("[SPT]", add_special_tokens=False)["input_ids"] == [r.spt_id]


def test_reasoning_grconvnet_with_llava_trains_generates_and_round_trips(tiny_llava):
    path, batch = tiny_llava
    cfg = ModelConfig(name="reasoning-grconvnet", backend="llava", llava_path=str(path), image_size=32, channels=4,
                      feature_dim=8, lora_rank=8, lora_alpha=16, max_answer_tokens=6)
    torch.manual_seed(0)
    model = build_model(cfg)
    params = [p for p in model.parameters() if p.requires_grad]
    opt = torch.optim.Adam(params, lr=3e-3)
    first = None
    for step in range(2):
        loss, parts = model.training_loss(batch, epoch=0)
        opt.zero_grad()
        loss.backward()
        if step == 1:  # lora_B starts at zero, so lora_A gets gradient from the second step
            lora_grads = [p.grad for n, p in model.reasoner.model.named_parameters() if "lora_A" in n]
            assert any(g is not None and g.abs().sum() > 0 for g in lora_grads)
        opt.step()
        first = first or parts["text"]
    assert model.project.net[0].weight.grad.abs().sum() > 0
    model.eval()
    inf = model.infer(batch)
    assert inf.maps.shape == (12, 4, 32, 32) and len(inf.texts) == 12 and len(inf.text_ok) == 12
    state = model.persistent_state()
    assert any("lora_" in k for k in state)
    assert not any("vision_tower" in k and "lora_" not in k for k in state)
    clone = build_model(cfg)
    clone.load_persistent_state(state)
    clone.eval()
    assert torch.allclose(clone.infer(batch).maps, inf.maps, atol=1e-4)
    model.on_epoch_start(2)  # third epoch: LoRA frozen, λt = 0
    assert not any(p.requires_grad for n, p in model.reasoner.model.named_parameters() if "lora_" in n)
    assert model.lambda_text(2) == 0.0


def test_instruct_mixer_and_loss(tiny_llava, tmp_path):
    import json

    import cv2
    import numpy as np

    path, _ = tiny_llava
    cv2.imwrite(str(tmp_path / "a.png"), np.full((40, 40, 3), 128, np.uint8))
    (tmp_path / "instruct.json").write_text(json.dumps([
        {"image": "a.png", "conversations": [{"from": "human", "value": "<image>\ndescribe it"},
                                             {"from": "gpt", "value": "it is a photo"}]},
        {"conversations": [{"from": "human", "value": "describe a mug"}, {"from": "gpt", "value": "a mug"}]}]))
    mixer = InstructMixer(tmp_path / "instruct.json", seed=0)
    r = LlavaReasoner.from_pretrained(path, ModelConfig(lora_rank=4, lora_alpha=8))
    loss = r.instruct_loss(mixer.sample(3))
    loss.backward()
    assert torch.isfinite(loss)
    (tmp_path / "bad.json").write_text(json.dumps([{"conversations": []}]))
    from rgtools.errors import DataError

    with pytest.raises(DataError):
        InstructMixer(tmp_path / "bad.json")


def test_instruct_turns_and_answer_cut(tiny_llava, tmp_path):
    import json

    path, _ = tiny_llava
    conv = [{"from": "human", "value": "<image>\ndescribe it"}, {"from": "gpt", "value": "it is a photo a photo"},
            {"from": "human", "value": "describe a mug"}, {"from": "gpt", "value": "a mug"}]
    (tmp_path / "i.json").write_text(json.dumps([{"conversations": conv}]))
    first = InstructMixer(tmp_path / "i.json", turns="first").items[0]
    every = InstructMixer(tmp_path / "i.json", turns="all").items[0]
    assert first["turns"] == [("<image>\ndescribe it", "it is a photo a photo")]
    assert every["turns"] == [*first["turns"], ("describe a mug", "a mug")]
    r = LlavaReasoner.from_pretrained(path, ModelConfig(lora_rank=4, lora_alpha=8))
    ids, labels = r.instruct_sequence(every["turns"], with_image=False, max_answer_tokens=3)
    assert len(ids) == len(labels)
    taught = [t for t in labels if t != -100]
    tok = r.tokenizer
    assert taught == tok("it is a", add_special_tokens=False)["input_ids"] + [r.eos_id] + \
        tok("a mug", add_special_tokens=False)["input_ids"] + [r.eos_id]
    assert "USER" in tok.decode(ids) and tok.decode(ids).count("ASSISTANT") == 2
    full, _ = r.instruct_sequence(every["turns"], with_image=False, max_answer_tokens=0)
    assert len(full) == len(ids) + 3  # "it is a photo a photo" cut to "it is a"
    loss = r.instruct_loss([every], max_answer_tokens=0)
    loss.backward()
    assert torch.isfinite(loss)


def test_llava_v0_template_prompt(tiny_llava):
    path, _ = tiny_llava
    v0 = LlavaReasoner.from_pretrained(path, ModelConfig(lora_rank=4, lora_alpha=8, llava_template="v0"))
    v1 = LlavaReasoner.from_pretrained(path, ModelConfig(lora_rank=4, lora_alpha=8))
    a, b = v0.prompt_ids("describe it", with_image=False), v1.prompt_ids("describe it", with_image=False)
    assert a != b and len(a) > len(b)  # the v0 system line
    assert v0.prompt_ids("describe it").count(v0.image_id) == v0.num_image_tokens
