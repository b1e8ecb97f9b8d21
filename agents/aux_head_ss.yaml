# Aux. head (SS): a segmentation decoder head (training only).
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Aux. head (SS)"
model:
  aux_heads: ss
