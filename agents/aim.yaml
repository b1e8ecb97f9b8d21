# AIM reference row: image-only TransFuser (ResNet34 + the same GRU waypoint decoder).
# Model config (schema: cogtf_bench/models/registry.py). `name` is the leaderboard row label of
# DESIGN.md §1 Table 1; `class` (the driving agent) arrives with the agent stage. `model` holds the
# fields of AIMConfig (architecture: transfuser | aim | cilrs; for transfuser the Cognitive
# TransFuser knobs ss_fusion, tl_fusion ∈ none|early|late|all and aux_heads ∈ none|tl|ss|tl_ss).
# `profiles` deep-merge overrides into `model`: quick = small inputs and widths for CPU runs, the
# same code path; paper = the paper's sizes.
name: "AIM"
model:
  architecture: aim
  imagenet_weights: null
profiles:
  quick:
    image_size: 128
    width_mult: 0.25
  paper: {}
