# AIM reference row: image-only TransFuser (ResNet34 + the same GRU waypoint decoder).
# A model row (docs/design.md §7); the shared fields are in shared/image_only.yaml.
base: shared/image_only.yaml
name: "AIM"
model:
  architecture: aim
