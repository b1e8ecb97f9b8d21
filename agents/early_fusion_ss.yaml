# Early fusion (SS): the segmentation net's features join transformer block 1.
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Early fusion (SS)"
model:
  ss_fusion: early
  ss_net_weights: null  # the pre-trained, frozen SS network (state dict); null = untrained
profiles:
  quick:
    ss_net: {base_channels: 16, blocks_per_stage: [1, 1, 1], context_channels: 32, ffm_channels: 64}
