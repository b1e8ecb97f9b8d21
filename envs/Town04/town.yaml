# Town04 stand-in (training): a small single-lane town inside a three-lane elliptical highway
# ring (no sidewalks, 90 km/h) joined to the town by four two-lane arms.
name: Town04
description: small 3x3 town inside a 3-lane ring highway with four 2-lane arms
seed: 4
grid:
  columns: 3
  rows: 3
  spacing_x: 100.0
  spacing_y: 90.0
  lanes_x: 1
  lanes_y: 1
  speed: 11.11
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g1_1: incoming}
  junction_types: {g0_0: priority}
rings:
  - id: hw
    center: [100.0, 90.0]
    radius: 430.0
    radius_y: 330.0
    lanes: 3
    speed: 25.0
    roundabout: false
    arms: [g1_0, g2_1, g1_2, g0_1]
    arm_lanes: 2
    arm_speed: 16.67
    extra_nodes: 4
    junction_type: priority
    sidewalks: false
layout:
  building_probability: 0.6
  building_height: [6.0, 25.0]
  tree_spacing: 15.0
  parked_car_probability: 0.15
traffic: {vehicles: 90, pedestrians: 25}
