# SS-network features fused into all four transformer blocks.
# Model config (schema: cogtf_bench/models/registry.py). `name` is the leaderboard row label of
# DESIGN.md §1 Table 1; `class` (the driving agent) arrives with the agent stage. `model` holds the
# fields of TransFuserConfig (architecture: transfuser | aim | cilrs; for transfuser the Cognitive
# TransFuser knobs ss_fusion, tl_fusion ∈ none|early|late|all and aux_heads ∈ none|tl|ss|tl_ss).
# `profiles` deep-merge overrides into `model`: quick = small inputs and widths for CPU runs, the
# same code path; paper = the paper's sizes.
name: "All fusion (SS)"
model:
  architecture: transfuser
  ss_fusion: all
  tl_fusion: none
  aux_heads: none
  loss_weights: {wp: 1.0, tl: 1.0, ss: 0.3}
  imagenet_weights: null  # optional local torchvision resnet34 state dict for the image branch
  ss_net_weights: null  # the pre-trained, frozen SS network (state dict); null = untrained
profiles:
  quick:
    image_size: 128
    lidar_size: 128
    width_mult: 0.25
    n_layer: 2
    anchors: 4
    ss_net: {base_channels: 16, blocks_per_stage: [1, 1, 1], context_channels: 32, ffm_channels: 64}
  paper: {}
