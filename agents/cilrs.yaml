# CILRS reference row: ResNet34 + speed → command-conditioned control branches.
# A model row (docs/design.md §7); the shared fields are in shared/image_only.yaml.
base: shared/image_only.yaml
name: "CILRS"
model:
  architecture: cilrs
