# Town02 stand-in (training): the smallest town, a 3x3 grid with one link removed so that its
# junctions are T-junctions; single-lane roads.
name: Town02
description: small 3x3 grid, 1 lane per direction, T-junctions
seed: 2
grid:
  columns: 3
  rows: 3
  spacing_x: 100.0
  spacing_y: 80.0
  lanes_x: 1
  lanes_y: 1
  speed: 8.33
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g1_1: incoming}
  remove_edges: [[g0_1, g1_1]]
layout:
  building_setback: [2.0, 5.0]
  building_height: [6.0, 15.0]
  building_frontage: [10.0, 20.0]
  tree_spacing: 14.0
  parked_car_probability: 0.3
traffic: {vehicles: 25, pedestrians: 25}
