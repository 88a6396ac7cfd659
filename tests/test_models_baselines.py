"""The modular baseline's box sources (trained CNN, zero-shot VLM endpoint, ground truth), CLIP from local
weights, row labels, per-head dropout, depth inpainting and the LLaVA template option."""

import base64
import json

import cv2
import numpy as np
import pytest
import torch
from test_models_fakes import FakeDataset, fake_collate

from rgtools.errors import ConfigError
from rgtools.models import ModelConfig, build_model
from rgtools.models.baselines import TrainedBoxPredictor, VLMBoxSource, box_mask, parse_box
from rgtools.models.grconvnet import GRConvNet, prepare_input
from rgtools.models.registry import display_name
from rgtools.testing import FakeChatServer


@pytest.fixture(scope="module")
def batch():
    b = fake_collate(FakeDataset(8, 32, seed=2).samples)
    assert any(b["level"][i] == "part" for i in range(8)) and any(b["level"][i] == "object" for i in range(8))
    return b


# -- row labels -------------------------------------------------------------------------------------------


def test_display_name_says_what_ran():
    assert display_name(ModelConfig()) == "GR-ConvNet (no language)"
    assert display_name(ModelConfig(name="text-grconvnet")) == "Text (MiniLM) + GR-ConvNet"
    clip = ModelConfig(name="text-grconvnet", text_encoder="clip", clip_weights="/models/clip-vit-base-patch32")
    assert display_name(clip) == "Text (CLIP clip-vit-base-patch32) + GR-ConvNet"
    clip_file = ModelConfig(name="text-grconvnet", text_encoder="clip", clip_weights="/m/b32.pt", clip_arch="ViT-B-32")
    assert display_name(clip_file) == "Text (CLIP ViT-B-32) + GR-ConvNet"
    offline = ModelConfig(name="reasoning-grconvnet")
    offline.reasoner_image = False  # a field of the image-aware reasoner's branch; set either way here
    assert display_name(offline) == "Reasoning Grasping (offline GRU reasoner)"
    offline.reasoner_image = True
    assert display_name(offline) == "Reasoning Grasping (offline GRU reasoner, image-aware)"
    llava = ModelConfig(name="reasoning-grconvnet", backend="llava", llava_path="/m/llava-v0-7b/", use_depth=True)
    assert display_name(llava) == "Reasoning Grasping (LLaVA llava-v0-7b + LoRA r64) (with depth)"
    assert display_name(ModelConfig(name="vlm-bbox-grconvnet")) == \
        "VLM box (trained CNN, MiniLM; parts: object box) → GR-ConvNet"
    vlm = ModelConfig(name="vlm-bbox-grconvnet", box_source="vlm", box_model="llava-v1.6-34b", part_box="part")
    assert display_name(vlm) == "VLM box (zero-shot llava-v1.6-34b; parts: part box) → GR-ConvNet"
    assert display_name(ModelConfig(name="vlm-bbox-grconvnet", box_source="gt")).startswith("GT box (upper bound")
    assert ModelConfig(name="text-grconvnet").label == "Text (MiniLM) + GR-ConvNet"  # what evaluate prints
    # Every label is distinct across the options that change what ran.
    labels = {display_name(c) for c in (ModelConfig(name="vlm-bbox-grconvnet", box_source=s, part_box=p)
                                        for s in ("trained", "gt") for p in ("object", "part"))}
    assert len(labels) == 4


def test_old_bbox_config_keeps_the_part_box_it_was_trained_on():
    old = ModelConfig(name="vlm-bbox-grconvnet").to_dict()
    del old["part_box"]
    assert ModelConfig.from_dict(old).part_box == "part"
    assert ModelConfig.from_dict(ModelConfig(name="vlm-bbox-grconvnet").to_dict()).part_box == "object"


def test_new_options_are_validated():
    for bad in ({"box_source": "owl"}, {"part_box": "handle"}, {"depth_fill": "zero"}, {"llava_template": "v2"},
                {"dropout": 1.0}):
        with pytest.raises(ConfigError):
            ModelConfig(name="vlm-bbox-grconvnet", **bad).validate()
    with pytest.raises(ConfigError, match="box-base-url"):
        ModelConfig(name="vlm-bbox-grconvnet", box_source="vlm").validate()


# -- box sources ------------------------------------------------------------------------------------------


def test_trained_predictor_learns_the_configured_box(batch):
    """part_box = object trains on the object's box, part on the part's: the losses differ on part samples."""
    torch.manual_seed(0)
    obj = build_model(ModelConfig(name="vlm-bbox-grconvnet", image_size=32, channels=4))
    part = build_model(ModelConfig(name="vlm-bbox-grconvnet", image_size=32, channels=4, part_box="part"))
    assert torch.equal(obj.true_boxes(batch), batch["object_bbox"])
    assert torch.equal(part.true_boxes(batch), batch["bbox"])
    is_part = torch.tensor([lv == "part" for lv in batch["level"]])
    assert not torch.equal(batch["object_bbox"][is_part], batch["bbox"][is_part])
    assert torch.equal(batch["object_bbox"][~is_part], batch["bbox"][~is_part])
    assert isinstance(obj.box_predictor, TrainedBoxPredictor)
    loss, parts = obj.training_loss(batch)
    assert "box" in parts and torch.isfinite(loss)


def test_trained_predictor_loads_checkpoints_from_before_the_rename(batch):
    torch.manual_seed(0)
    cfg = ModelConfig(name="vlm-bbox-grconvnet", image_size=32, channels=4)
    model = build_model(cfg).eval()
    old = {("grounder." + k[len("box_predictor."):] if k.startswith("box_predictor.") else k): v
           for k, v in model.persistent_state().items()}
    assert any(k.startswith("grounder.") for k in old)
    clone = build_model(cfg).eval()
    clone.load_persistent_state(old)
    assert torch.equal(clone.infer(batch).boxes, model.infer(batch).boxes)


def test_gt_box_source_masks_the_quality_map_to_the_true_box(batch):
    torch.manual_seed(0)
    model = build_model(ModelConfig(name="vlm-bbox-grconvnet", image_size=32, channels=4, box_source="gt",
                                    part_box="part"))
    assert not hasattr(model, "box_predictor") and not hasattr(model, "text_encoder")
    loss, parts = model.training_loss(batch)
    assert "box" not in parts
    model.eval()
    inf = model.infer(batch)
    assert torch.equal(inf.boxes, batch["bbox"])
    inside = box_mask(batch["bbox"], 32)
    q = inf.maps[:, 0]
    for i in range(len(q)):  # every pixel outside the (grown) box is below every pixel inside
        assert q[i][~inside[i]].max() < q[i][inside[i]].min()
    with pytest.raises(ConfigError, match="ground-truth"):
        model.boxes({"rgb": batch["rgb"]})


def png_box(messages):
    """Decode the crop of a chat request and box its reddest region (the fake VLM)."""
    content = messages[1]["content"]
    url = next(c["image_url"]["url"] for c in content if c["type"] == "image_url")
    img = cv2.imdecode(np.frombuffer(base64.b64decode(url.split(",", 1)[1]), np.uint8), cv2.IMREAD_COLOR)
    red = (img[..., 2] > 180) & (img[..., 1] < 80)
    ys, xs = np.nonzero(red)
    return [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1]


def FakeVLM(reply):  # noqa: N802 (reads like the class it returns)
    """A loopback OpenAI-compatible server whose ``reply(messages) -> content`` answers boxes."""
    return FakeChatServer(lambda body, n: reply(body["messages"]))


def red_scene(n=3, size=32):
    """Crops with one red square each, at a different place, and the squares' boxes."""
    rgb = torch.full((n, 3, size, size), 0.5)
    boxes = []
    for i in range(n):
        x0, y0 = 2 + 7 * i, 3 + 5 * i
        rgb[i, :, y0:y0 + 8, x0:x0 + 10] = torch.tensor([0.95, 0.1, 0.1])[:, None, None]
        boxes.append([x0, y0, x0 + 10, y0 + 8])
    return rgb, torch.tensor(boxes, dtype=torch.float32)


def test_vlm_box_source_asks_the_endpoint_with_the_image_and_caches(tmp_path):
    pytest.importorskip("openai")
    rgb, truth = red_scene()
    instructions = ["I would like some coffee", "hand me the mug", "grasp the red thing"]
    with FakeVLM(lambda m: json.dumps({"box": png_box(m)})) as server:
        cfg = ModelConfig(name="vlm-bbox-grconvnet", image_size=32, channels=4, box_source="vlm",
                          box_base_url=server.base_url, box_model="fake-vlm", box_cache=str(tmp_path / "c.jsonl"))
        model = build_model(cfg).eval()
        batch = {"rgb": rgb, "depth": torch.ones(3, 1, 32, 32), "instruction": instructions}
        inf = model.infer(batch)
        assert torch.equal(inf.boxes, truth) and inf.box_ok == [True, True, True]
        body = server.requests[0]
        assert body["model"] == "fake-vlm" and body["temperature"] == 0.0
        text = body["messages"][1]["content"][0]["text"]
        assert "32 x 32 pixels" in text and "I would like some coffee" in text and "Which object" in text
        assert len(server.requests) == 3
        # A second model on the same cache asks nothing and gets the same boxes.
        again = build_model(cfg).eval().infer(batch)
        assert len(server.requests) == 3 and torch.equal(again.boxes, truth)
        lines = (tmp_path / "c.jsonl").read_text().splitlines()
        assert len(lines) == 3 and {json.loads(x)["prompt"] for x in lines} == {"box@1"}
    # Without a server the cache still answers (re-running an evaluation is free and offline).
    cached = VLMBoxSource("http://127.0.0.1:9/v1", "fake-vlm", cache=tmp_path / "c.jsonl",
                          chat=lambda *a: pytest.fail("asked the endpoint"))
    boxes, ok = cached(rgb, instructions)
    assert torch.equal(boxes, truth) and all(ok)


def test_vlm_box_source_retries_bad_answers_and_falls_back_to_the_whole_crop(tmp_path):
    rgb, truth = red_scene(2)
    calls = []

    def chat(messages, model, params, fmt):
        calls.append(messages)
        if "coffee" in messages[1]["content"][0]["text"]:
            return "I cannot tell." if len(messages) == 2 else "[0.0625, 0.09375, 0.375, 0.34375]"
        return "no idea"

    source = VLMBoxSource("http://x/v1", "m", cache=tmp_path / "c.jsonl", chat=chat, max_attempts=2,
                          part_box="part")
    assert source.target == "object or object part"
    boxes, ok = source(rgb, ["I would like some coffee", "something impossible"])
    assert ok == [True, False] and source.failures == 1 and len(calls) == 4
    assert torch.allclose(boxes[0], torch.tensor([2.0, 3.0, 12.0, 11.0]))  # normalised answer → pixels
    assert torch.equal(boxes[1], torch.tensor([0.0, 0.0, 32.0, 32.0]))
    assert "not valid" in calls[1][-1]["content"]


def test_parse_box_forms():
    assert parse_box('{"box": [10, 20, 30, 40]}', 64, 64) == (10, 20, 30, 40)
    assert parse_box('```json\n{"bbox": [30, 40, 10, 20]}\n```', 64, 64) == (10, 20, 30, 40)  # sorted corners
    assert parse_box("The mug is at [0.25, 0.5, 0.75, 1.0].", 64, 32) == (16, 16, 48, 32)
    assert parse_box("[-5, 2, 100, 50]", 64, 64) == (0, 2, 64, 50)  # clipped
    for bad in ("no box here", '{"box": [3, 3, 3, 9]}', "1 2 3"):
        with pytest.raises(ValueError):
            parse_box(bad, 64, 64)


# -- CLIP from local weights -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def tiny_clip(tmp_path_factory):
    """A random CLIPModel (text hidden 16, projection 8) and a word-level tokenizer with <s> … </s>, saved."""
    transformers = pytest.importorskip("transformers")
    from tokenizers import Tokenizer, models, pre_tokenizers, processors

    words = sorted({w for t in FakeDataset(12, 32, seed=3).samples for w in t["instruction"].lower().split()})
    vocab = {w: i for i, w in enumerate(["<unk>", "<s>", "</s>", "<pad>", *words])}
    tk = Tokenizer(models.WordLevel(vocab, unk_token="<unk>"))
    tk.pre_tokenizer = pre_tokenizers.Whitespace()
    tk.post_processor = processors.TemplateProcessing(single="<s> $A </s>", special_tokens=[("<s>", 1), ("</s>", 2)])
    tok = transformers.PreTrainedTokenizerFast(tokenizer_object=tk, unk_token="<unk>", bos_token="<s>",
                                               eos_token="</s>", pad_token="<pad>")
    text = dict(vocab_size=len(vocab), hidden_size=16, intermediate_size=32, num_hidden_layers=1,
                num_attention_heads=2, max_position_embeddings=32, bos_token_id=1, eos_token_id=2, pad_token_id=3)
    vision = dict(hidden_size=16, intermediate_size=32, num_hidden_layers=1, num_attention_heads=2, image_size=32,
                  patch_size=16)
    torch.manual_seed(0)
    model = transformers.CLIPModel(transformers.CLIPConfig(text_config=text, vision_config=vision, projection_dim=8))
    path = tmp_path_factory.mktemp("tiny_clip")
    model.save_pretrained(path)
    tok.save_pretrained(path)
    return path, model, tok


def test_clip_text_encoder_from_a_transformers_folder(tiny_clip, batch):
    from rgtools.models.text import build_text_encoder

    path, clip, tok = tiny_clip
    enc = build_text_encoder("clip", clip_weights=str(path))
    texts = ["pick up the mug", "i would like to drink some coffee"]
    emb = enc(texts)
    assert emb.shape == (2, 8) and enc.dim == 8
    assert np.allclose(emb.norm(dim=1).numpy(), 1.0, atol=1e-5)
    with torch.no_grad():  # CLIP's own text features, normalised
        ref = clip.get_text_features(**tok(texts, padding=True, return_tensors="pt"))
    ref = ref if isinstance(ref, torch.Tensor) else ref.pooler_output
    assert torch.allclose(emb, torch.nn.functional.normalize(ref, dim=-1), atol=1e-5)
    assert not any(p.requires_grad for p in enc.parameters())
    # The whole model trains and round-trips with the CLIP encoder, which stays out of the checkpoint.
    cfg = ModelConfig(name="text-grconvnet", text_encoder="clip", clip_weights=str(path), image_size=32, channels=4,
                      feature_dim=8)
    model = build_model(cfg)
    assert model.text_encoder.dim == 8
    loss, _ = model.training_loss(batch)
    loss.backward()
    state = model.persistent_state()
    assert not any(k.startswith("text_encoder.") for k in state)
    assert cfg.label == f"Text (CLIP {path.name}) + GR-ConvNet"


def test_clip_weights_errors(tmp_path):
    from rgtools.models.text import build_text_encoder

    with pytest.raises(ConfigError, match="not found"):
        build_text_encoder("clip", clip_weights=str(tmp_path / "missing"))
    (tmp_path / "bert").mkdir()
    (tmp_path / "bert" / "config.json").write_text('{"model_type": "bert"}')
    with pytest.raises(ConfigError, match="not CLIP"):
        build_text_encoder("clip", clip_weights=str(tmp_path / "bert"))


# -- dropout, depth, LLaVA template -----------------------------------------------------------------------


def test_dropout_draws_one_mask_per_head():
    torch.manual_seed(0)
    net = GRConvNet(3, 4, dropout=0.5)
    for head in net.heads:  # identical heads: any difference between their outputs comes from the masks
        head.load_state_dict(net.heads[0].state_dict())
    x = torch.rand(1, 3, 16, 16)
    net.train()
    out = net(x)
    assert not torch.allclose(out[0, 0], out[0, 1])
    net.eval()
    out = net(x)
    assert torch.allclose(out[0, 0], out[0, 1]) and torch.allclose(out[0, 0], out[0, 3])
    assert sum(p.numel() for p in net.parameters()) == sum(p.numel() for p in GRConvNet(3, 4).parameters())


def test_depth_fill_inpaint_versus_mean():
    depth = torch.linspace(0.5, 1.0, 16).view(1, 1, 1, 16).repeat(1, 1, 16, 1)  # a ramp in x
    holed = depth.clone()
    holed[..., 6:9, 6:10] = 0.0
    mean = prepare_input(None, holed)
    inpainted = prepare_input(None, holed, depth_fill="inpaint")
    ref = prepare_input(None, depth)
    hole = holed[0, 0] == 0
    err_inpaint = (inpainted - ref)[0, 0][hole].abs().max()
    err_mean = (mean - ref)[0, 0][hole].abs().max()
    assert err_inpaint < 0.03 < err_mean
    assert torch.equal(prepare_input(None, depth, depth_fill="inpaint"), ref)  # nothing to fill


def test_llava_templates():
    from rgtools.models.llava import TEMPLATES, V0_SYSTEM

    v1, v0 = TEMPLATES["v1"][0].format(q="hi"), TEMPLATES["v0"][0].format(q="hi")
    assert v1 == "USER: <image>\nhi ASSISTANT:"
    assert v0 == V0_SYSTEM + "###Human: <image>\nhi###Assistant:" and V0_SYSTEM.startswith("A chat between")
