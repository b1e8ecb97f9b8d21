# TransFuser (CVPR 2021): RGB ResNet34 + LiDAR ResNet18, four fusion transformers.
# A model row (docs/design.md §7); the shared fields are in shared/transfuser.yaml.
base: shared/transfuser.yaml
name: "TransFuser (baseline)"
