"""Models: TransFuser and the Cognitive TransFuser variants, auxiliary networks, baselines, configs.

Quick sizes everywhere except the parameter count, which only constructs the paper model.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.latency import bench_models, example_inputs, measure_latency
from cogtf_bench.models.registry import (
    build_model,
    list_model_configs,
    load_model_config,
    model_row_name,
)
from cogtf_bench.models.resnet import ResNet, load_imagenet_weights, resnet18, resnet34
from cogtf_bench.models.stdc import STDC_SIZES, STDCSeg
from cogtf_bench.models.tl_detector import (
    TL_SIZES,
    TLDetector,
    decode_detections,
    detection_loss,
    encode_targets,
    mean_average_precision,
)
from cogtf_bench.models.transfuser import TransFuser, TransFuserConfig, count_parameters

ROWS = [
    "transfuser",
    "early_fusion_tl",
    "late_fusion_tl",
    "early_fusion_ss",
    "all_fusion_ss",
    "aux_head_tl",
    "aux_head_ss",
    "aux_head_tl_ss",
    "cogtf",
    "cilrs",
    "aim",
]


@pytest.fixture(autouse=True, scope="module")
def one_thread():
    # One intra-op thread: small quick-size ops gain little from two, and spin-waiting threads
    # slow down badly when other processes share the cores.
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def quick(name: str):
    return load_model_config(name, "quick")


def test_every_row_has_a_config_and_shapes_are_right():
    assert set(ROWS) <= set(list_model_configs())
    for name in ROWS:
        config = quick(name)
        assert model_row_name(name)
        torch.manual_seed(0)
        model = build_model(config)
        inputs = example_inputs(config, batch=2)
        model.eval()
        with torch.no_grad():
            out = model(**inputs)
        if config.architecture == "cilrs":
            assert out["control"].shape == (2, 3)
            assert out["all_controls"].shape == (2, 6, 3)
            assert out["pred_speed"].shape == (2,)
            assert (out["control"][:, 1:] >= 0).all() and (out["control"][:, 0].abs() <= 1).all()
            continue
        assert out["waypoints"].shape == (2, 4, 2), name
        assert set(out) == {"waypoints"}, f"{name}: aux heads must not run at inference"
        model.train()
        out = model(**inputs)
        heads = getattr(config, "heads", ())
        if "tl" in heads:
            assert out["tl_logits"].shape == (2, 2)
        if "ss" in heads:
            side = config.image_size // 8
            assert out["ss_logits"].shape == (2, 19, side, side)


def test_gradients_reach_trainable_and_skip_frozen():
    config = replace(quick("cogtf"), tl_fusion="all", ss_fusion="all", aux_heads="tl_ss")
    config = replace(config, tl_net=TL_SIZES["quick"])
    torch.manual_seed(0)
    model = TransFuser(config)
    model.train()
    assert not model.ss_net.training and not model.tl_net.training, "frozen nets stay in eval"
    frozen_before = {k: v.clone() for k, v in model.ss_net.state_dict().items()}
    inputs = example_inputs(config, batch=2)
    targets = {
        "waypoints": torch.randn(2, 4, 2),
        "tl_state": torch.tensor([0, 1]),
        "semantics": torch.randint(0, 19, (2, config.image_size, config.image_size)),
    }
    losses = model.loss(model(**inputs), targets)
    assert set(losses) == {"loss", "wp", "tl", "ss"}
    losses["loss"].backward()
    frozen = {id(p) for p in [*model.ss_net.parameters(), *model.tl_net.parameters()]}
    assert frozen
    for name, p in model.named_parameters():
        if id(p) in frozen:
            assert not p.requires_grad and p.grad is None, name
        else:
            assert p.requires_grad, name
            assert p.grad is not None and p.grad.abs().sum() > 0, f"no gradient reaches {name}"
    torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=1e-3).step()
    for k, v in model.ss_net.state_dict().items():
        assert torch.equal(v, frozen_before[k]), f"frozen SS net changed: {k}"


def test_precomputed_aux_features_match():
    config = quick("early_fusion_ss")
    torch.manual_seed(0)
    model = build_model(config).eval()
    inputs = example_inputs(config, batch=2)
    with torch.no_grad():
        direct = model(**inputs)["waypoints"]
        cached = model(**inputs, aux_features=model.auxiliary_features(inputs["image"]))
    assert torch.allclose(direct, cached["waypoints"])


def test_transfuser_overfits_one_batch():
    torch.manual_seed(0)
    config = quick("transfuser")
    # No dropout so that the loss on the fixed batch is deterministic; same code path otherwise.
    config = replace(config, embd_pdrop=0.0, attn_pdrop=0.0, resid_pdrop=0.0)
    model = TransFuser(config).train()
    inputs = example_inputs(config, batch=4)
    # Plausible expert waypoints: 0.5…2.0 s ahead at 1–7 m/s, small lateral offsets (ego frame).
    g = torch.Generator().manual_seed(3)
    step = torch.stack([1 + 3 * torch.rand(4, generator=g), 0.3 * torch.randn(4, generator=g)], 1)
    targets = {"waypoints": step[:, None] * torch.arange(1, 5).float()[None, :, None]}
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)
    first = None
    for _ in range(150):
        loss = model.loss(model(**inputs), targets)["wp"]
        first = float(loss.detach()) if first is None else first
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        if float(loss.detach()) < first / 10:
            break
    assert float(loss.detach()) < first / 10, (
        f"L1 fell from {first:.3f} only to {float(loss.detach()):.3f}"
    )


def test_paper_parameter_count():
    model = TransFuser(TransFuserConfig())
    n = count_parameters(model)
    print(f"TransFuser paper size: {n / 1e6:.2f} M parameters")
    assert abs(n - 66.3e6) / 66.3e6 < 0.02
    assert model.image_encoder.widths == (64, 128, 256, 512)
    assert len(model.transformers[0].blocks) == 8


def test_resnet_stage_shapes():
    stages = resnet34(num_classes=0, width_mult=0.25).features(torch.zeros(1, 3, 64, 64))
    assert [tuple(s.shape[1:]) for s in stages] == [
        (16, 16, 16),
        (32, 8, 8),
        (64, 4, 4),
        (128, 2, 2),
    ]
    lidar = resnet18(in_channels=2, num_classes=0)
    assert lidar.conv1.weight.shape == (64, 2, 7, 7)


@pytest.mark.slow
def test_imagenet_weights_round_trip(tmp_path: Path):
    source = resnet34()
    with torch.no_grad():
        source.conv1.weight.normal_()
    path = tmp_path / "resnet34-local.pth"
    torch.save(source.state_dict(), path)
    # Into a ResNet34 with its classifier, and into TransFuser's fc-less image branch.
    fresh = resnet34()
    assert "resnet34" in load_imagenet_weights(fresh, path)
    assert torch.equal(fresh.fc.weight, source.fc.weight)
    config = replace(quick("transfuser"), width_mult=1.0, imagenet_weights=str(path))
    model = TransFuser(config)
    assert torch.equal(model.image_encoder.conv1.weight, source.conv1.weight)
    assert str(path) in model.weights_info["image_encoder"]
    # A ResNet18 file is a wrong file: reported by name with the first mismatched keys.
    wrong = tmp_path / "resnet18-not-34.pth"
    torch.save(resnet18().state_dict(), wrong)
    with pytest.raises(ConfigError, match="resnet18-not-34.pth.*missing.*layer"):
        load_imagenet_weights(resnet34(), wrong)
    garbage = tmp_path / "garbage.pth"
    garbage.write_bytes(b"not a checkpoint")
    with pytest.raises(ConfigError, match="garbage.pth"):
        load_imagenet_weights(resnet34(), garbage)
    with pytest.raises(ConfigError, match="does not exist"):
        load_imagenet_weights(resnet34(), tmp_path / "absent.pth")
    with pytest.raises(ConfigError, match="wrong shape"):
        load_imagenet_weights(ResNet("resnet34", in_channels=2), path)


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "row.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("model_section", "match"),
    [
        ("{architecture: transfuser, ss_fusoin: early}", "ss_fusoin"),
        ("{architecture: transfuser, ss_fusion: middle}", "ss_fusion.*middle"),
        ("{architecture: transformer}", "architecture.*transformer"),
        ("{architecture: aim, ss_fusion: early}", "ss_fusion.*aim"),
        ("{architecture: cilrs, aux_heads: tl}", "aux_heads.*cilrs"),
        ("{architecture: transfuser, aux_heads: tl, loss_weights: {tl: 0.0}}", "loss_weights.tl"),
        ("{architecture: transfuser, loss_weights: {lambda_tl: 1}}", "lambda_tl"),
        ("{architecture: transfuser, n_head: 3}", "n_head"),
        ("{architecture: transfuser, ss_net_weights: x.pt}", "ss_net_weights"),
        ("{architecture: transfuser, ss_fusion: early, ss_net: {base_chans: 8}}", "base_chans"),
    ],
)
def test_bad_configs_name_the_key(tmp_path: Path, model_section: str, match: str):
    path = _write(tmp_path, f"name: x\nmodel: {model_section}\n")
    with pytest.raises(ConfigError, match=match):
        load_model_config(path, "paper")


def test_bad_profile_and_top_level_keys(tmp_path: Path):
    path = _write(tmp_path, "name: x\nmodel: {architecture: transfuser}\nprofiles: {fast: {}}\n")
    with pytest.raises(ConfigError, match="fast"):
        load_model_config(path, "quick")
    path = _write(tmp_path, "name: x\nmodle: {}\n")
    with pytest.raises(ConfigError, match="modle"):
        load_model_config(path, "quick")
    path = _write(
        tmp_path, "name: x\nmodel: {}\nprofiles: {quick: {image_size: 128, anchors: 8}}\n"
    )
    with pytest.raises(ConfigError, match="anchors"):  # 128 px gives a 4×4 stage-4 map
        load_model_config(path, "quick")
    with pytest.raises(ConfigError, match="profile"):
        load_model_config("transfuser", "medium")
    with pytest.raises(ConfigError, match="no_such_row"):
        load_model_config("no_such_row", "quick")


def test_quick_profile_overrides_merge():
    paper, fast = load_model_config("cogtf", "paper"), quick("cogtf")
    assert (paper.ss_fusion, paper.aux_heads) == ("early", "tl") == (fast.ss_fusion, fast.aux_heads)
    assert paper.image_size == 256 and paper.n_layer == 8 and paper.width_mult == 1.0
    assert fast.image_size == 128 and fast.ss_net == STDC_SIZES["quick"]
    assert paper.loss_weights.ss == 0.3 and paper.loss_weights.tl == paper.loss_weights.wp == 1.0


def test_stdc_segmentation_shapes():
    net = STDCSeg(STDC_SIZES["quick"]).eval()
    image = torch.rand(2, 3, 64, 96) * 255
    with torch.no_grad():
        assert net(image).shape == (2, 19, 64, 96)
        assert net.features(image).shape == (2, 64, 8, 12)
        logits, detail = net(image, with_detail=True)
    assert detail.shape == (2, 1, 8, 12)


def test_tl_detector_decode_and_map():
    net = TLDetector(TL_SIZES["quick"]).eval()
    image = torch.rand(1, 3, 64, 64) * 255
    with torch.no_grad():
        out = net(image)
    assert net.features(image).shape == (1, 16, 16, 16)
    assert out["heatmap"].shape == (1, 3, 16, 16) and out["size"].shape == (1, 2, 16, 16)
    # Perfect outputs built from the targets decode to the ground-truth boxes: mAP@0.5 = 1.
    boxes = [torch.tensor([[10.0, 8.0, 18.0, 28.0], [40.0, 20.0, 48.0, 40.0]])]
    labels = [torch.tensor([0, 2])]
    t = encode_targets(boxes, labels, (16, 16), num_classes=3)
    perfect = {
        "heatmap": torch.logit(t["heatmap"].clamp(1e-4, 1 - 1e-4)),
        "size": t["size"],
        "offset": t["offset"],
    }
    assert float(detection_loss(perfect, t)) < float(detection_loss(out, t))
    dets = decode_detections(perfect, score_threshold=0.5)
    assert torch.allclose(dets[0]["boxes"][dets[0]["labels"].argsort()], boxes[0], atol=1e-4)
    preds = [{k: v.numpy() for k, v in d.items()} for d in dets]
    gts = [{"boxes": boxes[0].numpy(), "labels": labels[0].numpy()}]
    m, per_class = mean_average_precision(preds, gts, num_classes=3)
    assert m == pytest.approx(1.0) and np.isnan(per_class[1])
    # A confident false positive ranked first halves precision at that recall step.
    fp = {
        "boxes": np.vstack([[0, 0, 4, 4], preds[0]["boxes"]]),
        "scores": np.concatenate([[1.0], preds[0]["scores"]]),
        "labels": np.concatenate([[0], preds[0]["labels"]]),
    }
    m, per_class = mean_average_precision([fp], gts, num_classes=3)
    assert per_class[0] == pytest.approx(0.5) and per_class[2] == pytest.approx(1.0)


def test_latency_rows_are_consistent():
    # No timing is asserted (a loaded machine would fail it for the wrong reason, see
    # docs/benchmarks.md); what is checked is how each row is derived from its measurements.
    config = quick("transfuser")
    assert math.isfinite(measure_latency(config, batch=1, warmup=0, iters=1))
    rows = bench_models(
        "quick",
        names=["early_fusion_ss", "transfuser"],
        warmup=0,
        iters=1,
        train_iters=0,
        verbose=False,
    )
    assert [r["config"] for r in rows] == ["transfuser", "early_fusion_ss"]
    base, fused = rows
    assert base["ratio_to_transfuser"] == 1.0
    assert fused["ratio_to_transfuser"] == pytest.approx(fused["latency_ms"] / base["latency_ms"])
    for row in rows:
        assert row["fps"] == pytest.approx(1000.0 / row["latency_ms"])
        model = build_model(quick(row["config"]))
        assert row["params_m"] == pytest.approx(count_parameters(model) / 1e6)
    # The fused SS network is frozen: it adds parameters but no trainable ones.
    assert fused["params_m"] > base["params_m"]
    assert fused["trainable_params_m"] < fused["params_m"]


def test_tl_max_pooling_keeps_the_grid_and_takes_each_cells_peak():
    base = replace(quick("early_fusion_tl"), tl_net=TL_SIZES["quick"])
    torch.manual_seed(0)
    avg = TransFuser(base).eval()
    torch.manual_seed(0)
    peak = TransFuser(replace(base, tl_pooling="max")).eval()
    inputs = example_inputs(base, batch=2)
    features = avg.auxiliary_features(inputs["image"])
    a = base.anchors
    pooled = peak._pool_aux("tl", features["tl"])
    assert pooled.shape == (2, features["tl"].shape[1], a, a)
    assert torch.equal(pooled, torch.nn.functional.adaptive_max_pool2d(features["tl"], (a, a)))
    assert torch.equal(avg._pool_aux("tl", features["tl"]),
                       torch.nn.functional.adaptive_avg_pool2d(features["tl"], (a, a)))  # fmt: skip
    # Only the TL map: any other auxiliary map keeps average pooling.
    other = torch.randn(2, 8, 2 * a, 2 * a)
    assert torch.equal(peak._pool_aux("ss", other),
                       torch.nn.functional.adaptive_avg_pool2d(other, (a, a)))  # fmt: skip
    with torch.no_grad():
        out_avg = avg(**inputs, aux_features=features)["waypoints"]
        out_max = peak(**inputs, aux_features=features)["waypoints"]
    assert out_max.shape == out_avg.shape == (2, base.pred_len, 2)
    assert not torch.allclose(out_avg, out_max)  # same weights: only the pooling differs


def test_masked_frames_contribute_no_tl_loss():
    config = replace(quick("aux_head_tl"))
    torch.manual_seed(0)
    model = TransFuser(config).train()
    inputs = example_inputs(config, batch=4)
    outputs = model(**inputs)
    labels = torch.tensor([0, 1, 0, 1])
    targets = {"waypoints": torch.randn(4, 4, 2), "tl_state": labels}
    mask = torch.tensor([1.0, 0.0, 1.0, 0.0])
    masked = model.loss(outputs, {**targets, "tl_in_view": mask})["tl"]
    kept = torch.nn.functional.cross_entropy(outputs["tl_logits"][[0, 2]], labels[[0, 2]])
    assert torch.allclose(masked, kept)
    assert not torch.allclose(model.loss(outputs, targets)["tl"], masked)  # unmasked: all four
    # Masked frames' logits get no gradient from the TL term.
    logits = outputs["tl_logits"].detach().requires_grad_(True)
    model.loss({**outputs, "tl_logits": logits}, {**targets, "tl_in_view": mask})["tl"].backward()
    assert torch.all(logits.grad[[1, 3]] == 0) and torch.any(logits.grad[[0, 2]] != 0)
    none = model.loss(outputs, {**targets, "tl_in_view": torch.zeros(4)})["tl"]
    assert none.item() == 0.0
