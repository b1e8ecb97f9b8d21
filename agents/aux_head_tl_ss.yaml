# Aux. head (TL & SS): both auxiliary heads (training only).
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "Aux. head (TL & SS)"
model:
  aux_heads: tl_ss
