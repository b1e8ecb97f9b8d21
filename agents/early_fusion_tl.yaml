# Early fusion (TL): the TL detector's features join transformer block 1.
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Early fusion (TL)"
model:
  tl_fusion: early
  tl_net_weights: null  # the pre-trained, frozen TL detector (state dict); null = untrained
profiles:
  quick:
    tl_net: {width_mult: 0.25, neck_channels: 16}
