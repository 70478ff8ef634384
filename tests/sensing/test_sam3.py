"""SAM 3 adapter on a tiny randomly initialised Sam3Model (config sized like transformers' own
tests): tiling covers the image, NMS removes duplicates, scores combine logits and presence, and
instances project into the map frame. No weights: this checks plumbing, not segmentation."""

from __future__ import annotations

import numpy as np
import pytest

from worlds_flow.perception.project import project
from worlds_flow.perception.sam3 import mask_nms, tile_grid
from worlds_flow.perception.types import Instance
from worlds_flow.records import View
from worlds_flow.sim.observers import SyntheticObserver
from worlds_flow.sim.scenegen.generate import generate_scene

torch = pytest.importorskip("torch", reason="the sam3 extra (torch) is not installed")
pytest.importorskip("transformers", reason="the sam3 extra (transformers) is not installed")


def test_tile_grid_covers_with_overlap():
    tiles = tile_grid(2016, 2016, 1008, 0.2)
    assert len(tiles) == 9
    cover = np.zeros((2016, 2016), dtype=np.int32)
    for r0, c0, r1, c1 in tiles:
        assert r1 - r0 == c1 - c0 == 1008
        cover[r0:r1, c0:c1] += 1
    assert cover.min() >= 1
    starts = sorted({c0 for _, c0, _, _ in tiles})
    assert all((1008 - (b - a)) / 1008 >= 0.2 for a, b in zip(starts, starts[1:], strict=False))
    assert tile_grid(500, 700, 1008, 0.2) == [(0, 0, 500, 700)]


def test_mask_nms():
    m = np.zeros((100, 100), dtype=bool)
    m[10:30, 10:30] = True
    shifted = np.roll(m, 2, axis=1)
    other = np.zeros_like(m)
    other[60:80, 60:80] = True
    a = Instance.from_mask("car", "vehicle", "car", {}, m, 0.9)
    b = Instance.from_mask("car", "vehicle", "car", {}, shifted, 0.8)  # IoU 0.82: a duplicate
    c = Instance.from_mask("car", "vehicle", "car", {}, other, 0.7)
    d = Instance.from_mask("pool", "swimming_pool", None, {}, shifted, 0.6)  # other concept
    kept = mask_nms([b, c, a, d], 0.5)
    assert kept == [a, c, d]


def _tiny_model():
    from transformers.models.sam3.configuration_sam3 import (
        Sam3Config,
        Sam3DETRDecoderConfig,
        Sam3DETREncoderConfig,
        Sam3GeometryEncoderConfig,
        Sam3MaskDecoderConfig,
        Sam3VisionConfig,
        Sam3ViTConfig,
    )
    from transformers.models.sam3.modeling_sam3 import Sam3Model

    torch.manual_seed(0)
    torch.set_num_threads(1)  # tiny matrices: threads only contend on a shared CI machine
    backbone = Sam3ViTConfig(hidden_size=32, num_hidden_layers=2, num_attention_heads=4,
                             intermediate_size=64, num_channels=3, image_size=224, patch_size=14,
                             window_size=8, global_attn_indexes=[0, 1])
    cfg = Sam3Config(
        vision_config=Sam3VisionConfig(backbone_config=backbone, fpn_hidden_size=32,
                                       scale_factors=[2.0, 1.0]),
        text_config={"vocab_size": 1000, "hidden_size": 32, "intermediate_size": 64,
                     "projection_dim": 32, "num_hidden_layers": 2, "num_attention_heads": 4,
                     "max_position_embeddings": 32, "hidden_act": "gelu",
                     "bos_token_id": 1, "eos_token_id": 999, "pad_token_id": 0},
        geometry_encoder_config=Sam3GeometryEncoderConfig(
            hidden_size=32, num_layers=1, num_attention_heads=4, intermediate_size=64,
            mask_fuser_hidden_size=32, mask_fuser_num_layers=1),
        detr_encoder_config=Sam3DETREncoderConfig(hidden_size=32, num_layers=1,
                                                  num_attention_heads=4, intermediate_size=64),
        detr_decoder_config=Sam3DETRDecoderConfig(hidden_size=32, num_layers=1, num_queries=5,
                                                  num_attention_heads=4, intermediate_size=64),
        mask_decoder_config=Sam3MaskDecoderConfig(hidden_size=32, num_upsampling_stages=2),
    )
    from transformers.initialization import no_init_weights

    with no_init_weights():  # transformers' initialisers are slow; random normal weights do
        model = Sam3Model(cfg)
    gen = torch.Generator().manual_seed(0)
    with torch.no_grad():
        for name, p in model.named_parameters():
            if name.endswith("bias"):
                p.zero_()
            elif p.dim() == 1:  # norms
                p.fill_(1.0)
            else:
                p.copy_(torch.randn(p.shape, generator=gen) * 0.05)
        for b in model.buffers():
            if b.dtype.is_floating_point and not torch.isfinite(b).all():
                b.zero_()
    return model.eval()


def _tokenize(text: str):
    """A tiny local tokenizer: words hashed into the tiny vocabulary, padded to 8."""
    import zlib

    ids = [1] + [2 + zlib.crc32(w.encode()) % 990 for w in text.lower().split()][:6] + [999]
    ids += [0] * (8 - len(ids))
    mask = [1 if i else 0 for i in ids]
    return torch.tensor([ids]), torch.tensor([mask])


def test_sam3_adapter_end_to_end(world, tmp_path):
    from worlds_flow.perception.sam3 import Sam3Segmenter

    seg = Sam3Segmenter(_tiny_model(), _tokenize, score_threshold=0.0, nms_iou=0.5)
    calls: list[tuple[int, ...]] = []
    orig = seg.model.get_vision_features

    def spy(pixel_values):
        calls.append(tuple(pixel_values.shape))
        return orig(pixel_values=pixel_values)

    seg.model.get_vision_features = spy  # type: ignore[method-assign]
    scene = generate_scene(world, 7)
    obs, img = SyntheticObserver(world, scene).observe(View(view_id="v", x=-30, y=-10, alt=50),
                                                       ref="p0s0", out_dir=tmp_path)
    # the top-left 1500 px keep the observation's georeference (same x_min, y_max, gsd) and
    # make 2 x 2 tiles of 1008 px (the 2016 px grid of 9 is checked above)
    img = np.ascontiguousarray(img[:1500, :1500])
    res = seg.segment(img, ["red SUV", "helipad"], gsd_m=obs.gsd_m)
    assert calls == [(1, 3, 224, 224)] * 4  # vision features once per tile, not per concept
    assert res.unsupported == []  # open vocabulary
    assert res.instances and len(res.instances) <= 4 * 5 * 2
    for inst in res.instances:
        assert 0.0 <= inst.score <= 1.0 and inst.mask.shape == (1500, 1500)
    suv = [i for i in res.instances if i.concept == "red SUV"]
    assert suv and suv[0].cls == "vehicle" and suv[0].subtype == "suv"
    other = [i for i in res.instances if i.concept == "helipad"]
    assert not other or other[0].cls == "object"
    # NMS: no two kept instances of one concept overlap by more than the threshold
    from worlds_flow.perception.sam3 import _mask_iou

    for c in ("red SUV", "helipad"):
        kept = [i for i in res.instances if i.concept == c]
        assert all(_mask_iou(a, b) <= 0.5 for k, a in enumerate(kept) for b in kept[k + 1:])
    dets = project(res.instances, obs)
    assert dets and all(obs.view.footprint().buffer(1.0).contains(d.footprint) for d in dets)
    # scores are sigmoid(logits) x sigmoid(presence): a high threshold keeps nothing
    seg.score_threshold = 0.999
    assert seg.segment(img[:300, :300].copy(), ["car"]).instances == []
