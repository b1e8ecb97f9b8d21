"""Driving models (docs/design.md §7): TransFuser and the Cognitive TransFuser variants, the auxiliary
networks they fuse, and the CILRS and AIM reference rows.

- :mod:`~cogtf_bench.models.resnet` — ResNet18/34 with torchvision names, local ImageNet weights.
- :mod:`~cogtf_bench.models.transfuser` — TransFuser + the ss_fusion / tl_fusion / aux_heads knobs.
- :mod:`~cogtf_bench.models.stdc` — STDC-style real-time segmentation network (19 classes).
- :mod:`~cogtf_bench.models.tl_detector` — anchor-free traffic-light detector, NMS, mAP@0.5.
- :mod:`~cogtf_bench.models.aim`, :mod:`~cogtf_bench.models.cilrs` — reference rows.
- :mod:`~cogtf_bench.models.registry` — agents/*.yaml model configs → config → module.
- :mod:`~cogtf_bench.models.latency` — inference latency / training throughput benchmark.
"""

from cogtf_bench.models.registry import build_model, list_model_configs, load_model_config

__all__ = ["build_model", "list_model_configs", "load_model_config"]
