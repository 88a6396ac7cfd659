"""Tests of rgtools.models: GR-ConvNet, fusion, text encoders, the offline reasoner, the bbox baseline."""

import numpy as np
import pytest
import torch
from test_models_fakes import FakeDataset, fake_collate

from rgtools.errors import ConfigError
from rgtools.models import ModelConfig, build_model
from rgtools.models.baselines import TrainedBoxPredictor, box_mask
from rgtools.models.grconvnet import GRConvNet, grasp_loss, prepare_input, relevance_loss
from rgtools.models.reasoning import OfflineReasoner, answer_text, masked_mean, name_mask


@pytest.fixture(scope="module")
def batch():
    return fake_collate(FakeDataset(6, 32, seed=1).samples)


@pytest.mark.parametrize(("inch", "c", "expected"), [(4, 16, 479_156), (1, 32, 1_893_124)])
def test_grconvnet_matches_reference_parameter_counts(inch, c, expected):
    # Counts of the reference grconvnet3 (arch.txt of skumra/robotic-grasping).
    assert sum(p.numel() for p in GRConvNet(inch, c).parameters()) == expected


@pytest.mark.parametrize("size", [32, 64, 96])
def test_grconvnet_output_shape(size):
    net = GRConvNet(3, 4, cond_dim=5).eval()
    assert net.encode(torch.zeros(2, 3, size, size)).shape == (2, 16, size // 4, size // 4)
    assert net(torch.zeros(2, 3, size, size), torch.zeros(2, 5)).shape == (2, 4, size, size)


def test_conv6_as_plain_convolution_equals_the_transposed_layer():
    # decode() computes conv6 as a flipped plain convolution for speed; it must stay the layer's own result
    from rgtools.models.grconvnet import _stride1_transposed

    torch.manual_seed(0)
    net = GRConvNet(3, 8)
    x = torch.randn(2, 8, 32, 32, requires_grad=True)
    fast = _stride1_transposed(net.conv6, x)
    assert torch.allclose(fast, net.conv6(x), atol=1e-5)
    fast.square().sum().backward()
    grad_fast, weight_grad_fast = x.grad.clone(), net.conv6.weight.grad.clone()
    x.grad, net.conv6.weight.grad = None, None
    net.conv6(x).square().sum().backward()
    assert torch.allclose(grad_fast, x.grad, atol=1e-4)
    assert torch.allclose(weight_grad_fast, net.conv6.weight.grad, rtol=1e-4, atol=1e-3)


def test_attention_fusion_gates_the_features_by_a_relevance_map():
    # the relevance map depends on f, so two targets give different maps, and the key convolution learns
    torch.manual_seed(0)
    net = GRConvNet(3, 8, cond_dim=16, fusion="attention")
    x = torch.randn(2, 3, 32, 32)
    f1, f2 = torch.randn(2, 16), torch.randn(2, 16)
    out = net(x, f1)
    assert out.shape == (2, 4, 32, 32)
    assert not torch.allclose(out, net(x, f2))
    out.square().sum().backward()
    assert net.key.weight.grad is not None and net.key.weight.grad.abs().sum() > 0
    assert net.conv4[0].in_channels == 4 * 8 + 16 + 1
    with pytest.raises(ValueError, match="fusion"):
        GRConvNet(3, 8, cond_dim=16, fusion="sum")


def test_gated_fusion_multiplies_the_quality_map_by_the_relevance_map():
    # same parameters as attention; the quality map is the attention net's times the upsampled relevance,
    # the angle and width maps are untouched, and the quality loss reaches the key convolution through the gate
    torch.manual_seed(0)
    gated = GRConvNet(3, 8, cond_dim=16, fusion="gated").eval()
    plain = GRConvNet(3, 8, cond_dim=16, fusion="attention").eval()
    plain.load_state_dict(gated.state_dict())
    x, f = torch.randn(2, 3, 32, 32), torch.randn(2, 16)
    features = gated.encode(x)
    relevance = torch.sigmoid((gated.key(features) * f[:, :, None, None]).sum(1, keepdim=True) / 16 ** 0.5)
    where = torch.nn.functional.interpolate(relevance, size=(32, 32), mode="bilinear", align_corners=False)
    out, ref = gated(x, f), plain(x, f)
    assert torch.allclose(out[:, 1:], ref[:, 1:])
    assert torch.allclose(out[:, :1], ref[:, :1] * where, atol=1e-6)
    assert not torch.allclose(out[:, :1], ref[:, :1])
    gated.train()
    gated(x, f)[:, 0].square().sum().backward()
    assert gated.key.weight.grad.abs().sum() > 0


def test_key_coords_let_the_target_feature_place_the_relevance_map():
    # with the position terms a query alone can put the relevance peak at any cell, even on a featureless
    # image (a bump −(x − x0)² − (y − y0)² written through the key's coordinate weights); without them a
    # constant feature map gives a constant relevance map whatever the query
    from rgtools.models.grconvnet import COORDINATE_TERMS, cell_coordinates

    coords = cell_coordinates(4, 6)
    assert coords.shape == (1, len(COORDINATE_TERMS), 4, 6)
    assert torch.allclose(coords[0, 0, 0], (torch.arange(6) + 0.5) / 6 * 2 - 1)  # x runs along the columns
    assert torch.allclose(coords[0, 4], coords[0, 0] * coords[0, 1])
    net = GRConvNet(3, 2, cond_dim=5, fusion="gated", key_coords=True).eval()
    assert net.key.in_channels == 4 * 2 + 5
    features = torch.zeros(1, 8, 8, 8)
    with torch.no_grad():
        net.key.weight.zero_(), net.key.bias.zero_()
        for term in range(5):  # f's component `term` reads coordinate term `term`
            net.key.weight[term, 8 + term] = 1.0
    grid = cell_coordinates(8, 8)[0]
    for row, col in [(1, 6), (5, 2)]:
        x0, y0 = float(grid[0, row, col]), float(grid[1, row, col])
        query = torch.tensor([[2 * x0, 2 * y0, -1.0, -1.0, 0.0]]) * 5 ** 0.5  # logit = −(x−x0)² − (y−y0)² + c
        _, logits = net.decode_with_relevance(features, query)
        assert divmod(int(logits[0, 0].argmax()), 8) == (row, col)
    flat = GRConvNet(3, 2, cond_dim=5, fusion="gated").eval()
    _, logits = flat.decode_with_relevance(torch.ones(1, 8, 8, 8), torch.randn(1, 5))
    assert torch.allclose(logits, logits[0, 0, 0, 0].expand_as(logits))
    old = ModelConfig(name="text-grconvnet", fusion="gated").to_dict()
    del old["key_coords"]
    assert ModelConfig.from_dict(old).key_coords is False  # checkpoints saved before the option
    with pytest.raises(ConfigError, match="--key-coords"):  # concat has no relevance map to place
        ModelConfig(name="text-grconvnet", fusion="concat", key_coords=True).validate()


def test_a_local_key_reads_only_what_lies_near_its_cell():
    # key_features="local": the relevance logit of a cell depends on conv3's 18 px window around it, not on the
    # rest of the crop, while res5's cells see about 100 px
    torch.manual_seed(0)
    image = torch.rand(1, 3, 64, 64)
    far = image.clone()
    far[:, :, :8, :8] = 1 - far[:, :, :8, :8]  # the top-left corner changes; cell (8, 8) covers px 32–35
    f = torch.randn(1, 6)
    changes = {}
    for key_features in ("deep", "middle", "local"):
        torch.manual_seed(1)
        net = GRConvNet(3, 2, cond_dim=6, fusion="gated", key_features=key_features).eval()
        with torch.no_grad():
            logits = [net.decode_with_relevance(net.encode(x), f)[1][0, 0] for x in (image, far)]
        changes[key_features] = (logits[0] - logits[1]).abs()
    assert float(changes["local"][8:, 8:].max()) == 0.0 and float(changes["local"][0, 0]) > 0
    assert float(changes["deep"][8, 8]) > 0
    assert float(changes["middle"][12:, 12:].max()) == 0.0 and float(changes["middle"][5, 5]) > 0  # 50 px
    local = GRConvNet(3, 2, cond_dim=6, fusion="gated", key_features="local").eval()
    features = local.encode(image)
    assert features.shape == (1, 16, 16, 16)  # res5's 4C channels, then conv3's 4C
    shuffled = torch.cat([torch.randn(1, 8, 16, 16), features[:, 8:]], dim=1)
    with torch.no_grad():  # the key ignores res5; the decoder reads it
        (maps_a, logits_a), (maps_b, logits_b) = (local.decode_with_relevance(x, f) for x in (features, shuffled))
    assert torch.equal(logits_a, logits_b) and not torch.allclose(maps_a, maps_b)
    old = ModelConfig(name="text-grconvnet", fusion="gated").to_dict()
    del old["key_features"]
    assert ModelConfig.from_dict(old).key_features == "deep"  # checkpoints saved before the option
    with pytest.raises(ConfigError, match="--key-features"):
        ModelConfig(name="text-grconvnet", fusion="concat", key_features="local").validate()
    with pytest.raises(ConfigError, match="--key-features: expected deep, middle or local"):
        ModelConfig(name="text-grconvnet", fusion="gated", key_features="shallow").validate()


@pytest.mark.parametrize("key_coords,key_features", [(False, "deep"), (True, "deep"), (True, "local"),
                                                     (False, "middle")])
@pytest.mark.parametrize("fusion", ["attention", "gated"])
@pytest.mark.parametrize("name", ["text-grconvnet", "reasoning-grconvnet"])
def test_attention_fusion_models_train_and_round_trip(name, fusion, key_coords, key_features, batch):
    cfg = ModelConfig(name=name, image_size=32, channels=4, feature_dim=8, fusion=fusion, decoder_hidden=16,
                      key_coords=key_coords, key_features=key_features)
    model = build_model(cfg)
    assert model.grasp.key.in_channels == 4 * 4 + 5 * key_coords
    loss, _ = model.training_loss(batch, 0)
    loss.backward()
    assert f"[{fusion} fusion]" in cfg.label
    again = build_model(ModelConfig.from_dict(cfg.to_dict()))
    again.load_persistent_state(model.persistent_state())
    model.eval(), again.eval()
    assert torch.allclose(again.infer(batch).maps, model.infer(batch).maps, atol=1e-6)
    with pytest.raises(ConfigError, match="--fusion"):
        ModelConfig(name=name, fusion="sum").validate()


def test_relevance_loss_is_balanced_bce_against_the_cells_the_mask_touches():
    mask = torch.zeros(1, 1, 8, 8)
    mask[..., 0, 0] = 0.25  # one pixel, a quarter covered: its whole cell (0, 0) of the 2 × 2 grid is a positive
    logits = torch.zeros(1, 1, 2, 2, requires_grad=True)
    loss = relevance_loss(logits, mask)
    target = torch.tensor([[[[1.0, 0.0], [0.0, 0.0]]]])
    expected = torch.nn.functional.binary_cross_entropy_with_logits(logits, target, pos_weight=torch.tensor(3.0))
    assert torch.isclose(loss, expected)
    loss.backward()
    # balanced: the one positive is pushed up as hard as the three negatives together are pushed down
    grad = logits.grad[0, 0].flatten()
    assert grad[0] < 0 and (grad[1:] > 0).all() and torch.isclose(-grad[0], grad[1:].sum())
    assert torch.isfinite(relevance_loss(torch.zeros(1, 1, 2, 2), torch.zeros(1, 1, 8, 8)))  # no positive cell


@pytest.mark.parametrize("name", ["text-grconvnet", "reasoning-grconvnet"])
def test_relevance_weight_adds_the_mask_loss_and_trains_the_key(name, batch):
    torch.manual_seed(0)
    cfg = ModelConfig(name=name, image_size=32, channels=4, feature_dim=8, fusion="gated", decoder_hidden=16,
                      relevance_weight=2.0)
    model = build_model(cfg)
    loss, parts = model.training_loss(batch, 0)
    without = build_model(ModelConfig.from_dict({**cfg.to_dict(), "relevance_weight": 0.0}))
    without.load_persistent_state(model.persistent_state())
    loss0, parts0 = without.training_loss(batch, 0)
    assert "relevance" in parts and "relevance" not in parts0
    assert np.isclose(float(loss.detach() - loss0.detach()), 2.0 * parts["relevance"], rtol=1e-4, atol=1e-6)
    # the relevance term alone: its gradient reaches the key convolution and the target feature's projection
    model.zero_grad()
    features = model.grasp.encode(model.grasp_input(batch))
    _, logits = model.grasp.decode_with_relevance(features, model.target_feature(batch, train=True)[0])
    relevance_loss(logits, batch["mask"]).backward()
    assert model.grasp.key.weight.grad.abs().sum() > 0
    assert model.project.net[0].weight.grad.abs().sum() > 0
    with pytest.raises(ConfigError, match="--relevance-weight"):
        ModelConfig(name=name, relevance_weight=1.0).validate()  # concat has no relevance map
    with pytest.raises(ConfigError, match="--relevance-weight"):
        ModelConfig(name=name, fusion="gated", relevance_weight=float("nan")).validate()


def test_fusion_changes_output_and_trains_the_image_encoder():
    torch.manual_seed(0)
    net = GRConvNet(3, 4, cond_dim=3).eval()
    x = torch.rand(2, 3, 32, 32)
    a = net(x, torch.zeros(2, 3))
    b = net(x, torch.ones(2, 3))
    assert not torch.allclose(a, b)
    net.train()
    cond = torch.randn(2, 3, requires_grad=True)
    loss, _ = grasp_loss(net(x, cond), torch.zeros(2, 4, 32, 32))
    loss.backward()
    assert net.conv1[0].weight.grad.abs().sum() > 0  # image features are not detached
    assert cond.grad.abs().sum() > 0
    with pytest.raises(ValueError):
        net(x, torch.zeros(2, 4))


def test_grasp_loss_is_sum_of_four_smooth_l1():
    pred = torch.zeros(1, 4, 8, 8)
    target = torch.zeros(1, 4, 8, 8)
    target[:, 2] = 0.5
    loss, parts = grasp_loss(pred, target)
    assert loss.item() == pytest.approx(0.5 * 0.5**2)
    assert parts["sin"] == pytest.approx(0.125) and parts["quality"] == 0.0


def test_prepare_input_depth_first_and_normalised():
    rgb = torch.rand(2, 3, 8, 8)
    depth = torch.full((2, 1, 8, 8), 0.8)
    depth[:, :, 0, 0] = 0.0  # invalid → mean
    depth[:, :, 1, 1] = 3.0  # far → clipped
    x = prepare_input(rgb, depth)
    assert x.shape == (2, 4, 8, 8)
    assert x[:, 0, 0, 0].abs().max() < 1e-6
    assert x[:, 0].max() <= 1.0
    assert torch.allclose(x[:, 1:].mean(dim=(1, 2, 3)), torch.zeros(2), atol=1e-6)
    assert prepare_input(None, depth).shape == (2, 1, 8, 8)
    with pytest.raises(ValueError):
        prepare_input(None, None)


def test_name_mask_selects_tokens_between_spt():
    spt = 9
    ids = torch.tensor([[1, spt, 4, 5, spt, 2], [1, spt, spt, 2, 0, 0], [1, spt, 4, 2, 0, 0]])
    mask, ok = name_mask(ids, spt)
    assert mask.tolist()[0] == [False, False, True, True, False, False]
    assert ok.tolist() == [True, False, False]
    assert not mask[1].any() and not mask[2].any()
    states = torch.arange(6, dtype=torch.float32).view(1, 6, 1).repeat(3, 1, 2)
    mean = masked_mean(states, mask, torch.ones(3, 6, dtype=torch.bool))
    assert mean[0].tolist() == [2.5, 2.5] and mean[1].tolist() == [2.5, 2.5]


def test_config_validation():
    with pytest.raises(ConfigError):
        ModelConfig(name="nope").validate()
    with pytest.raises(ConfigError):
        ModelConfig(image_size=30).validate()
    with pytest.raises(ConfigError):
        ModelConfig(use_rgb=False, use_depth=False).validate()
    with pytest.raises(ConfigError):
        ModelConfig(name="reasoning-grconvnet", backend="llava").validate()
    cfg = ModelConfig(name="text-grconvnet", use_depth=True)
    assert ModelConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.in_channels == 4 and "with depth" in cfg.label


def test_offline_reasoner_learns_to_generate_spt_names():
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=32, max_answer_tokens=8)
    assert reasoner.tokenizer(answer_text("mug handle"), add_special_tokens=False)["input_ids"].count(
        reasoner.spt_id) == 2
    batch = {"instruction": ["I would like to drink coffee", "I need to cut the bread", "peel the fruit"],
             "target_name": ["mug", "knife handle", "banana"]}
    opt = torch.optim.Adam([p for p in reasoner.parameters() if p.requires_grad], lr=1e-2)
    first = None
    for _ in range(80):
        loss, h = reasoner.teacher_forced(batch)
        first = first if first is not None else loss.item()
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert h.shape == (3, 32)
    assert loss.item() < 0.1 * first
    names, h_gen, ok = reasoner.generate(batch)
    assert names == batch["target_name"] and all(ok)
    _, h_tf = reasoner.teacher_forced(batch)
    assert torch.allclose(h_gen, h_tf, atol=1e-5)  # same states for the same answer
    reasoner.set_frozen(True)
    assert not any(p.requires_grad for p in reasoner.parameters())


def test_trained_box_predictor_and_mask():
    torch.manual_seed(0)
    g = TrainedBoxPredictor(text_dim=4, image_size=32, cells=8)
    rgb = torch.rand(2, 3, 32, 32)
    text = torch.randn(2, 4)
    boxes = torch.tensor([[2.0, 2.0, 10.0, 12.0], [16.0, 8.0, 30.0, 20.0]])
    opt = torch.optim.Adam(g.parameters(), lr=1e-2)
    losses = []
    for _ in range(40):
        loss = g.loss(rgb, text, boxes)
        losses.append(loss.item())
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert losses[-1] < losses[0]
    g.eval()
    pred = g.predict(rgb, text)
    assert pred.shape == (2, 4) and torch.all(pred[:, 2:] >= pred[:, :2])
    centres = (pred[:, :2] + pred[:, 2:]) / 2
    true = (boxes[:, :2] + boxes[:, 2:]) / 2
    assert torch.all((centres - true).abs() <= 4.0)  # within one grid cell
    mask = box_mask(boxes, 32, margin=0.0)
    assert mask[0, 2, 2] and mask[0, 12, 10] and not mask[0, 13, 10] and not mask[0, 0, 0]


@pytest.mark.parametrize("name", ["grconvnet", "text-grconvnet", "reasoning-grconvnet", "vlm-bbox-grconvnet"])
def test_models_train_step_infer_and_state_round_trip(name, batch):
    torch.manual_seed(0)
    cfg = ModelConfig(name=name, image_size=32, channels=4, feature_dim=8, decoder_hidden=16, use_depth=True)
    model = build_model(cfg)
    loss, parts = model.training_loss(batch, epoch=0)
    loss.backward()
    assert torch.isfinite(loss) and "grasp" in parts
    assert ("text" in parts) == (name == "reasoning-grconvnet")
    assert ("box" in parts) == (name == "vlm-bbox-grconvnet")
    model.eval()
    inf = model.infer(batch)
    assert inf.maps.shape == (6, 4, 32, 32)
    assert (inf.texts is not None) == (name == "reasoning-grconvnet")
    assert (inf.boxes is not None) == (name == "vlm-bbox-grconvnet")
    state = model.persistent_state()
    assert not any(k.startswith(("text_encoder.", "reasoner.encoder.")) for k in state)
    clone = build_model(cfg)
    clone.load_persistent_state(state)
    clone.eval()
    assert torch.allclose(clone.infer(batch).maps, inf.maps, atol=1e-5)


def test_reasoning_schedule_freezes_backend_from_third_epoch(batch):
    model = build_model(ModelConfig(name="reasoning-grconvnet", image_size=32, channels=4, feature_dim=8,
                                    decoder_hidden=16))
    assert model.lambda_text(0) == 1.0 and model.lambda_text(1) == 1.0 and model.lambda_text(2) == 0.0
    model.on_epoch_start(2)
    loss, parts = model.training_loss(batch, epoch=2)
    loss.backward()
    assert all(p.grad is None for p in model.reasoner.parameters())
    assert model.project.net[0].weight.grad is not None
    assert loss.item() == pytest.approx(parts["grasp"], rel=1e-5)  # λt = 0


def test_text_encoder_is_frozen_and_cached():
    from rgtools.models.text import MiniLMEncoder

    enc = MiniLMEncoder()
    a = enc(["pick up the mug", "I would like some coffee"])
    b = enc(["I would like some coffee"])
    assert a.shape == (2, 384) and torch.allclose(a[1], b[0])
    assert np.allclose(a.norm(dim=1).numpy(), 1.0, atol=1e-5)
    assert not any(p.requires_grad for p in enc.parameters())


def test_clip_encoder_needs_local_weights(tmp_path):
    from rgtools.errors import MissingDependencyError
    from rgtools.models.text import build_text_encoder

    with pytest.raises(ConfigError):
        build_text_encoder("clip")
    with pytest.raises((ConfigError, MissingDependencyError)):  # no open_clip, or no such file
        build_text_encoder("clip", clip_weights=str(tmp_path / "missing.pt"))
    with pytest.raises(ConfigError):
        build_text_encoder("bert")


def test_offline_reasoner_constrained_to_candidates():
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=16, max_answer_tokens=8)
    batch = {"instruction": ["a", "b", "c"]}
    names, h, ok = reasoner.generate(batch, candidates=["mug", "knife handle", "toy dog head"])
    assert all(ok) and set(names) <= {"mug", "knife handle", "toy dog head"} and h.shape == (3, 16)
    # The choice is the candidate of highest sequence likelihood, so the batch order does not matter.
    names_rev, _, _ = reasoner.generate({"instruction": ["c", "b", "a"]},
                                        candidates=["mug", "knife handle", "toy dog head"])
    assert names_rev == names[::-1]


def test_quality_weight_emphasises_grasp_pixels():
    import torch

    from rgtools.models.grconvnet import grasp_loss

    target = torch.zeros(2, 4, 16, 16)
    target[:, 0, 4:6, 4:6] = 1.0  # a few grasp pixels
    zeros = torch.zeros_like(target)
    plain, _ = grasp_loss(zeros, target)
    same, _ = grasp_loss(zeros, target, quality_weight=1.0)
    weighted, parts = grasp_loss(zeros, target, quality_weight=20.0)
    assert torch.isclose(plain, same)
    # predicting "no grasp anywhere" costs more once grasp pixels weigh more
    assert weighted > plain
    assert parts["quality"] > float(plain)
    # a perfect prediction costs nothing either way
    assert float(grasp_loss(target, target, quality_weight=20.0)[0]) == 0.0


def test_offline_reasoner_warm_up_learns_names_from_text_alone():
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=32, max_answer_tokens=8)
    pairs = [("I would like to drink coffee", "mug"), ("I need to cut the bread", "knife handle"),
             ("peel the fruit", "banana")]
    losses = reasoner.warm_up(pairs, 200, lr=1e-2, batch_size=6)
    assert len(losses) == 200 and min(losses[-10:]) < 0.1 * losses[0]
    names, _, ok = reasoner.generate({"instruction": [p[0] for p in pairs]})
    assert names == [p[1] for p in pairs] and all(ok)
    assert reasoner.warm_up([], 10) == [] and reasoner.warm_up(pairs, 0) == []


def _ambiguous_batch(n: int = 8, size: int = 32) -> dict:
    """The same instruction for every sample; which object is meant is visible only in the image (a red
    square → the mug, a yellow one → the banana, at a random place)."""
    rng = np.random.default_rng(0)
    rgb = torch.full((n, 3, size, size), 0.5)
    names = []
    for i in range(n):
        red = i % 2 == 0
        x, y = (int(v) for v in rng.integers(0, size - 10, 2))
        rgb[i, :, y:y + 10, x:x + 10] = torch.tensor((0.9, 0.1, 0.1) if red else (0.9, 0.9, 0.1))[:, None, None]
        names.append("mug" if red else "banana")
    return {"instruction": ["hand me the thing on the table"] * n, "target_name": names, "rgb": rgb}


@pytest.mark.parametrize("image", [True, False])
def test_offline_reasoner_resolves_the_visible_target_from_the_image(image):
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=32, max_answer_tokens=6, image=image)
    batch = _ambiguous_batch()
    # lr 1e-2 (as the text-only tests) oscillates once the attention path is on; 3e-3 names all 8 by step 200
    opt = torch.optim.Adam([p for p in reasoner.parameters() if p.requires_grad], lr=3e-3)
    for _ in range(240):
        loss, _ = reasoner.teacher_forced(batch)
        opt.zero_grad()
        loss.backward()
        opt.step()
    names, h, ok = reasoner.generate(batch)
    right = sum(a == b for a, b in zip(names, batch["target_name"], strict=True))
    if image:
        assert right == len(names) and all(ok)
        # h_avg carries the image: the same answer text gives different h_avg for different images
        _, h_tf = reasoner.teacher_forced({**batch, "target_name": ["mug"] * len(names)})
        assert (h_tf[0] - h_tf[2]).abs().max() > 1e-3
        assert torch.allclose(h, reasoner.teacher_forced(batch)[1], atol=1e-5)
        # constrained decoding sees the image too
        cnames, _, _ = reasoner.generate(batch, candidates=["mug", "banana", "knife handle"])
        assert cnames == batch["target_name"]
    else:  # the text-only decoder gives one answer to one instruction: half right at best
        assert right <= len(names) // 2


def test_old_reasoning_checkpoints_load_as_text_only():
    old = ModelConfig(name="reasoning-grconvnet").to_dict()
    del old["reasoner_image"], old["reasoner_token_readout"]
    assert ModelConfig.from_dict(old).reasoner_image is False
    assert ModelConfig.from_dict(old).reasoner_token_readout is False
    new = ModelConfig.from_dict(ModelConfig(name="reasoning-grconvnet").to_dict())
    assert new.reasoner_image is True and new.reasoner_token_readout is True


def test_token_readout_adds_the_name_tokens_embeddings_to_h_avg():
    # h_avg = mean over the name tokens of (output state + √H · embedding); without the readout, the states alone
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=16, max_answer_tokens=8, image=False)
    batch = {"instruction": ["hand me the mug", "hand me the mug"], "target_name": ["mug handle", "mug rim"]}
    _, with_tokens = reasoner.teacher_forced(batch)
    reasoner.token_readout = False
    _, states_only = reasoner.teacher_forced(batch)
    for row, name in enumerate(batch["target_name"]):
        ids = torch.tensor(reasoner.name_ids(name))
        expected = reasoner.embed(ids).mean(0) * 16 ** 0.5
        assert torch.allclose(with_tokens[row] - states_only[row], expected, atol=1e-5)
    # the two names differ in one token: the readout separates them by that token's embedding at least
    gap = (with_tokens[0] - with_tokens[1]).norm() - (states_only[0] - states_only[1]).norm()
    assert gap > 0


def test_gt_names_inference_fuses_the_true_answer():
    torch.manual_seed(0)
    model = build_model(ModelConfig(name="reasoning-grconvnet", image_size=32, channels=4, decoder_hidden=16,
                                    max_answer_tokens=6)).eval()
    batch = {"instruction": ["I would like to drink coffee", "peel the fruit"], "target_name": ["mug", "banana"],
             "rgb": torch.rand(2, 3, 32, 32)}
    generated = model.infer(batch)
    assert generated.texts is not None and len(generated.texts) == 2
    model.gt_names = True
    oracle = model.infer(batch)
    assert oracle.texts is None  # no text accuracy for an oracle row
    with torch.no_grad():
        _, h = model.reasoner.teacher_forced(batch)
        expected = model.grasp(model.grasp_input(batch), model.project(h))
    assert torch.allclose(oracle.maps, expected, atol=1e-6)
    # an untrained decoder does not generate "mug" and "banana", so the fused features differ
    assert not torch.allclose(oracle.maps, generated.maps)


def test_reasoning_model_clips_the_backend_apart_from_the_grasp_path():
    torch.manual_seed(0)
    model = build_model(ModelConfig(name="reasoning-grconvnet", image_size=32, channels=4, decoder_hidden=16,
                                    max_answer_tokens=6))
    backend, grasp_path = model.clip_groups()
    trainable = {id(p) for p in model.parameters() if p.requires_grad}
    assert {id(p) for p in backend} | {id(p) for p in grasp_path} == trainable
    assert not {id(p) for p in backend} & {id(p) for p in grasp_path}
    assert {id(p) for p in backend} == {id(p) for p in model.reasoner.parameters() if p.requires_grad}
    # a text loss with a huge gradient leaves the grasp path's clipped step as it is without it
    batch = {"instruction": ["I would like to drink coffee"] * 2, "target_name": ["mug", "banana"],
             "rgb": torch.rand(2, 3, 32, 32), "maps": torch.rand(2, 4, 32, 32)}
    f, text_loss, _, _ = model.target_feature(batch, train=True)
    grasp = grasp_loss(model.grasp(model.grasp_input(batch), f), batch["maps"])[0]
    steps = []
    for loss in (grasp, grasp + 1e4 * text_loss):
        model.zero_grad()
        loss.backward(retain_graph=True)
        for group in model.clip_groups():
            torch.nn.utils.clip_grad_norm_(group, 1e-3)
        steps.append(torch.cat([p.grad.flatten() for p in grasp_path]))
    assert torch.allclose(steps[0], steps[1], rtol=1e-4, atol=1e-9)
    # one clip over everything would have shrunk it
    model.zero_grad()
    (grasp + 1e4 * text_loss).backward()
    torch.nn.utils.clip_grad_norm_([p for p in model.parameters() if p.requires_grad], 1e-3)
    assert torch.cat([p.grad.flatten() for p in grasp_path]).norm() < 0.1 * steps[0].norm()
    # frozen backend (third epoch on): one group; models without a backend: one group
    model.on_epoch_start(2)
    assert len(model.clip_groups()) == 1
    assert len(build_model(ModelConfig(name="grconvnet", image_size=32, channels=4)).clip_groups()) == 1


# -- the name verifier (ModelConfig.verify_names) -----------------------------------------------------

VERIFY_NAMES = ["mug", "mug handle", "banana", "banana stem", "knife", "knife handle", "cup", "cup handle",
                "spoon", "teapot spout"]


def test_relevance_logits_of_several_features_are_the_fusions_maps():
    torch.manual_seed(0)
    net = GRConvNet(3, 4, cond_dim=8, fusion="gated", key_coords=True).eval()
    features = net.encode(torch.rand(2, 3, 32, 32))
    conds = torch.randn(2, 3, 8)
    many = net.relevance_logits(features, conds)
    assert many.shape == (2, 3, 8, 8)
    for j in range(3):
        _, one = net.decode_with_relevance(features, conds[:, j])
        assert torch.allclose(many[:, j:j + 1], one, atol=1e-5)
    with pytest.raises(ValueError, match="relevance map"):
        GRConvNet(3, 4, cond_dim=8).relevance_logits(features, conds)


def test_rank_answers_is_an_exact_search_of_the_candidates():
    torch.manual_seed(0)
    reasoner = OfflineReasoner(hidden=16, max_answer_tokens=8).eval()
    batch = {"instruction": ["I would like to drink coffee", "peel the fruit"], "rgb": torch.rand(2, 3, 32, 32)}
    candidates = VERIFY_NAMES[:6]
    names, logp, h = reasoner.rank_answers(batch, candidates, k=3)  # 6 beams cover the 6 candidates: exact
    assert len(names) == 2 and all(len(row) == 3 for row in names) and logp.shape == (2, 3) and h.shape == (2, 3, 16)
    with torch.no_grad():
        memory = reasoner._memory(batch)
        h0, cond = reasoner._context(batch["instruction"], memory)
        seq = reasoner.encode_answers(candidates)
        inputs, labels = seq[:, :-1], seq[:, 1:]
        for i in range(2):
            mem = tuple(m[i:i + 1].expand(len(candidates), -1, -1) for m in memory)
            _, logits, _ = reasoner._run(inputs, h0[:, i:i + 1].expand(-1, len(candidates), -1).contiguous(),
                                         cond[i:i + 1].expand(len(candidates), -1), memory=mem)
            full = (logits.log_softmax(-1).gather(-1, labels[..., None])[..., 0] * (labels != reasoner.pad_id)).sum(1)
            best = full.argsort(descending=True)[:3]
            assert names[i] == [candidates[j] for j in best.tolist()]
            assert torch.allclose(logp[i], full[best], atol=1e-4)
    # each answer's h_avg is the teacher-forced one of that name, and the best is what generate() picks
    assert torch.allclose(h, reasoner.answer_states(batch, names), atol=1e-5)
    assert reasoner.generate(batch, candidates=candidates)[0] == [row[0] for row in names]
    # more answers asked for than there are candidates: all of them, once each
    names_all, logp_all, _ = reasoner.rank_answers(batch, candidates[:2], k=5)
    assert sorted(names_all[0]) == sorted(candidates[:2]) and torch.isfinite(logp_all).all()


def _verify_model(**kw) -> torch.nn.Module:
    cfg = ModelConfig(name="reasoning-grconvnet", image_size=32, channels=4, feature_dim=8, fusion="gated",
                      decoder_hidden=16, max_answer_tokens=8, verify_names=4, target_names=VERIFY_NAMES, **kw)
    return build_model(cfg)


def test_verifier_loss_uses_absent_look_alikes_and_trains_the_key(batch):
    torch.manual_seed(0)
    model = _verify_model()
    negatives = model.look_alikes(batch, 3)
    assert all(len(row) == 3 and not set(row) & set(present) for row, present in zip(negatives, batch["frame_names"],
                                                                                    strict=True))
    assert all(set(row) <= {"cup", "cup handle", "spoon", "teapot spout"} for row in negatives)
    loss, parts = model.training_loss(batch, 0)
    off = build_model(ModelConfig.from_dict({**model.cfg.to_dict(), "verify_names": 0}))
    off.load_persistent_state(model.persistent_state())
    assert "verify" in parts and "verify" not in off.training_loss(batch, 0)[1]
    model.zero_grad()
    features = model.grasp.encode(model.grasp_input(batch))
    f = model.target_feature(batch, train=True)[0]
    weight, verify = model.auxiliary_losses(batch, features, f, 0)["verify"]
    assert weight == model.cfg.verify_weight
    verify.backward()
    assert model.grasp.key.weight.grad.abs().sum() > 0 and model.project.net[0].weight.grad.abs().sum() > 0
    with pytest.raises(ConfigError, match="frame_names"):
        model.look_alikes({k: v for k, v in batch.items() if k != "frame_names"}, 3)
    # the config round-trips with its candidate names
    assert ModelConfig.from_dict(model.cfg.to_dict()).target_names == VERIFY_NAMES


def test_verified_inference_picks_the_most_likely_name_in_view(batch):
    torch.manual_seed(0)
    model = _verify_model().eval()
    out = model.infer(batch)
    assert set(out.texts) <= set(VERIFY_NAMES) and out.maps.shape == (6, 4, 32, 32)
    with torch.no_grad():
        features = model.grasp.encode(model.grasp_input(batch))
        names, logp, h = model.reasoner.rank_answers(batch, VERIFY_NAMES, 4)
        f, presence = model.presence_logits(features, h)
        best = (logp + torch.nn.functional.logsigmoid(presence)).argmax(1)
        assert out.texts == [names[i][j] for i, j in enumerate(best.tolist())]
        expected = model.grasp.decode(features, f[torch.arange(6), best])
    assert torch.allclose(out.maps, expected, atol=1e-6)


def test_verifier_learns_which_look_alike_is_in_view():
    # one instruction fits the mug and the cup; each frame shows one of them (red: mug, blue: cup). Trained on
    # the verifier's loss alone, the presence logit must rank the visible name above the other on new frames.
    torch.manual_seed(0)
    model = _verify_model(verify_weight=1.0)
    model.cfg.target_names = ["mug", "cup"]
    model.cfg.verify_names = 2

    def frames(n: int, seed: int) -> dict:
        rng = np.random.default_rng(seed)
        rgb = torch.full((n, 3, 32, 32), 0.5)
        mask = torch.zeros(n, 1, 32, 32)
        names = []
        for i in range(n):
            red = bool(rng.integers(2))
            x, y = (int(v) for v in rng.integers(0, 22, 2))
            rgb[i, :, y:y + 10, x:x + 10] = torch.tensor((0.9, 0.1, 0.1) if red else (0.1, 0.2, 0.9))[:, None, None]
            mask[i, :, y:y + 10, x:x + 10] = 1.0
            names.append("mug" if red else "cup")
        return {"instruction": ["I want a hot drink"] * n, "target_name": names, "frame_names": [[m] for m in names],
                "rgb": rgb, "mask": mask}

    params = [p for n, p in model.named_parameters() if p.requires_grad and not n.startswith("reasoner.")]
    opt = torch.optim.Adam(params, lr=1e-2)
    for step in range(60):  # 32 / 32 right after 60 steps with three torch seeds
        batch = frames(8, step)
        features = model.grasp.encode(model.grasp_input(batch))
        f = model.target_feature(batch, train=True, epoch=2)[0]
        _, loss = model.auxiliary_losses(batch, features, f, 2)["verify"]
        opt.zero_grad()
        loss.backward()
        opt.step()
    model.eval()
    test = frames(32, 10_000)
    with torch.no_grad():
        features = model.grasp.encode(model.grasp_input(test))
        h = model.reasoner.answer_states(test, [["mug", "cup"]] * 32)
        _, presence = model.presence_logits(features, h)
    picked = ["mug" if p[0] > p[1] else "cup" for p in presence.tolist()]
    right = sum(a == b for a, b in zip(picked, test["target_name"], strict=True))
    assert right >= 30, right


def test_verify_names_config():
    ModelConfig(name="reasoning-grconvnet", fusion="gated", verify_names=6).validate()
    for bad in ({"verify_names": 1}, {"verify_names": -2}, {"verify_names": 4, "fusion": "concat"},
                {"verify_names": 4, "name": "text-grconvnet"}, {"verify_names": 4, "verify_weight": float("nan")}):
        with pytest.raises(ConfigError, match="--verify"):
            ModelConfig(**{"name": "reasoning-grconvnet", "fusion": "gated", **bad}).validate()


def test_text_name_loss_classifies_the_target_from_the_fused_feature(batch):
    torch.manual_seed(0)
    names = sorted(set(batch["target_name"]))
    cfg = ModelConfig(name="text-grconvnet", image_size=32, channels=4, feature_dim=8, fusion="gated",
                      name_weight=0.5, target_names=names)
    model = build_model(cfg)
    loss, parts = model.training_loss(batch, 0)
    off = build_model(ModelConfig.from_dict({**cfg.to_dict(), "name_weight": 0.0}))
    off.load_persistent_state({k: v for k, v in model.persistent_state().items() if not k.startswith("name_head.")})
    loss0, parts0 = off.training_loss(batch, 0)
    assert "name" in parts and "name" not in parts0
    assert np.isclose(float(loss.detach() - loss0.detach()), 0.5 * parts["name"], rtol=1e-4, atol=1e-6)
    f = model.target_feature(batch, train=True)[0]
    model.zero_grad()
    model.auxiliary_losses(batch, None, f, 0)["name"][1].backward()
    assert model.project.net[0].weight.grad.abs().sum() > 0 and model.name_head.weight.grad.abs().sum() > 0
    # a name outside the catalog is ignored; a batch of only such names adds no loss
    unknown = {**batch, "target_name": ["not in the catalog"] * len(batch["target_name"])}
    assert model.auxiliary_losses(unknown, None, f, 0) == {}
    # the checkpoint holds the classifier and loads back into the same config
    again = build_model(ModelConfig.from_dict(model.cfg.to_dict()))
    again.load_persistent_state(model.persistent_state())
    assert torch.equal(again.name_head.weight, model.name_head.weight)
    for bad in ({"name_weight": -1.0}, {"name_weight": float("nan")}, {"name_weight": 1.0, "name": "grconvnet"}):
        with pytest.raises(ConfigError, match="--name-weight"):
            ModelConfig(**{"name": "text-grconvnet", **bad}).validate()
    with pytest.raises(ConfigError, match="--name-weight"):
        build_model(ModelConfig(name="text-grconvnet", name_weight=1.0))  # no names to classify into


def test_text_warm_up_refuses_pairs_that_name_no_known_target():
    model = build_model(ModelConfig(name="text-grconvnet", image_size=32, channels=4, feature_dim=8, name_weight=1.0,
                                    target_names=["mug", "knife"]))
    with pytest.raises(ConfigError, match="none of the 2 .* pairs"):
        model.warm_up_text([("pour me tea", "teapot"), ("open the door", "door handle")], 5, lr=1e-2)
    assert model.warm_up_text([], 5, lr=1e-2) == []


def test_text_name_loss_gathers_every_wording_of_a_target():
    # two wordings per target, implicit ones sharing no words with the name: trained on the name loss alone,
    # f of two wordings of one target must end closer than f of two targets.
    torch.manual_seed(0)
    wordings = {"mug": ["I want a hot drink", "pass me the mug"],
                "knife": ["I need to cut this bread", "hand me the knife"]}
    cfg = ModelConfig(name="text-grconvnet", image_size=32, channels=4, feature_dim=8, name_weight=1.0,
                      target_names=list(wordings))
    model = build_model(cfg)
    texts = [t for ts in wordings.values() for t in ts]
    targets = [n for n, ts in wordings.items() for _ in ts]
    batch = {"instruction": texts, "target_name": targets}

    @torch.no_grad()
    def cosines() -> tuple[float, float]:
        f = torch.nn.functional.normalize(model.target_feature(batch, train=True)[0], dim=-1)
        same = (f[0] @ f[1] + f[2] @ f[3]) / 2
        other = (f[0] @ f[2] + f[0] @ f[3] + f[1] @ f[2] + f[1] @ f[3]) / 4
        return float(same), float(other)

    grasp_before = {k: v.clone() for k, v in model.grasp.state_dict().items()}
    pairs = list(zip(texts, targets, strict=True)) + [("a name outside the catalog", "teapot")]
    losses = model.warm_up_text(pairs, 100, lr=1e-2, batch_size=8)  # the text warm-up: the name loss alone
    same, other = cosines()
    assert len(losses) == 100 and losses[-1] < 0.1 < losses[0] and same > other + 0.5, (losses[-1], same, other)
    assert all(torch.equal(v, model.grasp.state_dict()[k]) for k, v in grasp_before.items())  # text only
    with pytest.raises(ConfigError, match="--name-weight"):
        build_model(ModelConfig(name="text-grconvnet")).warm_up_text(pairs, 10, lr=1e-2)
    from rgtools.train import TrainConfig

    with pytest.raises(ConfigError, match="--name-weight"):
        TrainConfig(data="shards", model=ModelConfig(name="text-grconvnet"), text_warmup_steps=10).validate()
    TrainConfig(data="shards", model=cfg, text_warmup_steps=10).validate()
