# Cognitive TransFuser (ours): early SS fusion + TL auxiliary head.
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Ours: Early fusion (SS) + Aux. head (TL)"
model:
  ss_fusion: early
  aux_heads: tl
  ss_net_weights: null  # the pre-trained, frozen SS network (state dict); null = untrained
profiles:
  quick:
    ss_net: {base_channels: 16, blocks_per_stage: [1, 1, 1], context_channels: 32, ffm_channels: 64}
