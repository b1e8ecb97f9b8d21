"""The ImageNet stand-in: one pre-trained image-encoder file initialises every row's image
branch, semantic or self-supervised (real models at quick size; the file's weights here come
from a seeded init; tests/test_training.py pre-trains on real data); the masks and loss of the
self-supervised objective; the study's choice of objective."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch
import torch.nn as nn

from cogtf_bench.benchmarks.study import StudyProfile, encoder_objective, load_study_profile
from cogtf_bench.configuration import ConfigError, from_mapping
from cogtf_bench.models.registry import build_model, list_model_configs, load_model_config
from cogtf_bench.training.masked_pretrain import (
    MASK_PATCH,
    MaskedReconstruction,
    masked_loss,
    random_patch_mask,
)
from cogtf_bench.training.pretrain import (
    EncoderSegmentation,
    encoder_dir_name,
    encoder_spec,
    load_image_init,
)

DESCRIBED = {"semantic": "pre-trained on collected semantic labels",
             "masked": "self-supervised (masked-patch reconstruction, no labels)"}  # fmt: skip


@pytest.fixture(scope="module", params=["semantic", "masked"])
def encoder_file(request, tmp_path_factory):
    """An encoder file of each objective, as pretrain_image_encoder writes it (the semantic one
    without ``objective``, as files written before the choice)."""
    spec, size = encoder_spec("quick"), encoder_spec("quick")["image_size"]
    torch.manual_seed(123)
    image = torch.rand(2, 3, size, size) * 255
    if request.param == "semantic":
        net = EncoderSegmentation(spec["backbone"], spec["width_mult"])
        assert net(image).shape == (2, 19, size // 8, size // 8)
        payload = {"state_dict": net.encoder.state_dict(), "encoder": spec}
    else:
        net = MaskedReconstruction(spec["backbone"], spec["width_mult"])
        assert net(image, random_patch_mask(2, (size, size))).shape == image.shape
        payload = {"state_dict": net.encoder.state_dict(), "encoder": spec, "objective": "masked"}
    path = tmp_path_factory.mktemp("enc") / "image_encoder.pt"
    torch.save(payload, path)
    return request.param, path, net.encoder.state_dict()


@pytest.mark.parametrize("row", list_model_configs())
def test_the_init_is_loaded_into_every_row(row, encoder_file):
    objective, path, expected = encoder_file
    torch.manual_seed(0)
    model = build_model(load_model_config(row, "quick"))
    before = {k: v.clone() for k, v in model.state_dict().items()}
    description = load_image_init(model, path)
    assert description.startswith(DESCRIBED[objective]) and str(path) in description
    state = model.image_encoder.state_dict()
    assert set(state) == set(expected)
    assert all(torch.equal(state[k], expected[k]) for k in expected)
    changed = [k for k in state if not torch.equal(state[k], before[f"image_encoder.{k}"])]
    assert any(k.endswith("weight") for k in changed)  # the init replaced the row's own
    # only the image branch changed
    others = [k for k in before if not k.startswith("image_encoder.")]
    assert others and all(torch.equal(before[k], model.state_dict()[k]) for k in others)


def test_a_model_without_an_image_branch_is_refused(encoder_file):
    _, path, _ = encoder_file
    with pytest.raises(ConfigError, match="Linear has no ResNet image_encoder"):
        load_image_init(nn.Linear(2, 2), path)


def test_a_mismatched_encoder_file_is_refused(encoder_file, tmp_path):
    _, path, _ = encoder_file
    model = build_model(load_model_config("transfuser", "paper"))  # full width: shapes differ
    with pytest.raises(ConfigError, match="wrong shape.*pre-train a matching one"):
        load_image_init(model, path)


def test_masks_hide_half_the_patches_reproducibly():
    mask = random_patch_mask(3, (128, 96), generator=torch.Generator().manual_seed(1))
    assert mask.shape == (3, 1, 128, 96)
    patches = mask[:, 0, ::MASK_PATCH, ::MASK_PATCH]  # one value per 16 px patch
    assert patches.sum(dim=(1, 2)).tolist() == [24.0, 24.0, 24.0]  # half of 8 × 6
    whole = patches.repeat_interleave(MASK_PATCH, 1).repeat_interleave(MASK_PATCH, 2)
    assert torch.equal(whole, mask[:, 0])  # whole patches hidden, never parts
    assert not torch.equal(patches[0], patches[1])  # each image its own mask
    again = random_patch_mask(3, (128, 96), generator=torch.Generator().manual_seed(1))
    assert torch.equal(mask, again)
    with pytest.raises(ValueError, match="multiple of the 16 px"):
        random_patch_mask(1, (120, 128))


def test_the_masked_loss_reads_hidden_pixels_only():
    torch.manual_seed(0)
    target = torch.randn(2, 3, 32, 32)
    mask = random_patch_mask(2, (32, 32))
    assert masked_loss(target.clone(), target, mask) == 0
    off_visible = target + 5.0 * (1 - mask)  # wrong where the encoder saw the pixels
    assert masked_loss(off_visible, target, mask) == 0
    off_hidden = target + 0.5 * mask
    assert masked_loss(off_hidden, target, mask) == pytest.approx(0.5)


def test_the_study_chooses_the_encoder_objective():
    quick = load_study_profile("quick")
    assert quick.encoder_objective is None and encoder_objective(quick) == "semantic"
    assert encoder_objective(load_study_profile("paper-smoke")) == "semantic"
    assert encoder_objective(replace(quick, encoder_objective="masked")) == "masked"
    assert encoder_dir_name("semantic") == "image_encoder"  # the folder the study always used
    assert encoder_dir_name("masked") == "image_encoder_masked"
    fields = {"collection": "quick", "model_profile": "quick", "data": "d", "runs": "r",
              "results": "s"}  # fmt: skip
    chosen = from_mapping(StudyProfile, {**fields, "encoder_objective": "masked"})
    assert encoder_objective(chosen) == "masked"
    with pytest.raises(ConfigError, match="encoder_objective"):
        from_mapping(StudyProfile, {**fields, "encoder_objective": "imagenet"})
