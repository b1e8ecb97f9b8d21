# The base of the camera-only reference rows (AIM, CILRS): `base: shared/image_only.yaml`, then
# the row's `name` and `model.architecture`. Merge rule and schema as shared/transfuser.yaml.
model:
  imagenet_weights: null  # optional local torchvision resnet34 state dict for the image branch
profiles:
  quick:
    image_size: 128
    width_mult: 0.25
  paper: {}
