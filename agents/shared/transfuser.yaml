# The base of every TransFuser-family row (TransFuser and the Cognitive TransFuser variants): a
# row names it with `base: shared/transfuser.yaml` and gives only what differs (its `name`, the
# fusion knobs, the auxiliary networks it fuses). Merge rule: cogtf_bench/configuration.py
# (deep_merge: mappings merge key by key, other values replace). Schema:
# cogtf_bench/models/registry.py. `model` holds TransFuserConfig fields: ss_fusion, tl_fusion ∈
# none|early|late|all, aux_heads ∈ none|tl|ss|tl_ss. `profiles` deep-merge into `model`:
# quick = small inputs and widths for CPU runs (the same code path), paper = the paper's sizes.
model:
  architecture: transfuser
  ss_fusion: none
  tl_fusion: none
  aux_heads: none
  loss_weights: {wp: 1.0, tl: 1.0, ss: 0.3}
  imagenet_weights: null  # optional local torchvision resnet34 state dict for the image branch
profiles:
  quick:
    image_size: 128
    lidar_size: 128
    width_mult: 0.25
    n_layer: 2
    anchors: 4
  paper: {}
