"""Sensors: the 3-D scene, front camera, semantic labels, pseudo-LiDAR, traffic lights, weather."""
