"""The ImageNet stand-in: one pre-trained image-encoder file initialises every row's image
branch (real models at quick size; the file's weights here come from a seeded init)."""

from __future__ import annotations

import pytest
import torch

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.registry import build_model, list_model_configs, load_model_config
from cogtf_bench.training.pretrain import EncoderSegmentation, encoder_spec, load_image_init


@pytest.fixture(scope="module")
def encoder_file(tmp_path_factory):
    spec = encoder_spec("quick")
    torch.manual_seed(123)
    net = EncoderSegmentation(spec["backbone"], spec["width_mult"])
    logits = net(torch.rand(2, 3, spec["image_size"], spec["image_size"]) * 255)
    assert logits.shape == (2, 19, spec["image_size"] // 8, spec["image_size"] // 8)
    path = tmp_path_factory.mktemp("enc") / "image_encoder.pt"
    torch.save({"state_dict": net.encoder.state_dict(), "encoder": spec}, path)
    return path, net.encoder.state_dict()


@pytest.mark.parametrize("row", list_model_configs())
def test_the_init_is_loaded_into_every_row(row, encoder_file):
    path, expected = encoder_file
    torch.manual_seed(0)
    model = build_model(load_model_config(row, "quick"))
    before = {k: v.clone() for k, v in model.state_dict().items()}
    description = load_image_init(model, path)
    assert "pre-trained on collected semantic labels" in description
    state = model.image_encoder.state_dict()
    assert set(state) == set(expected)
    assert all(torch.equal(state[k], expected[k]) for k in expected)
    # only the image branch changed
    others = [k for k in before if not k.startswith("image_encoder.")]
    assert others and all(torch.equal(before[k], model.state_dict()[k]) for k in others)


def test_a_mismatched_encoder_file_is_refused(encoder_file, tmp_path):
    path, _ = encoder_file
    model = build_model(load_model_config("transfuser", "paper"))  # full width: shapes differ
    with pytest.raises(ConfigError, match="wrong shape.*pre-train a matching one"):
        load_image_init(model, path)
