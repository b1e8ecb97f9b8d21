# Aux. head (TL): a stop/proceed head on the fused features (training only).
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Aux. head (TL)"
model:
  aux_heads: tl
