# Town10 stand-in (training): a dense downtown grid (short blocks, two-lane east-west streets,
# one-lane north-south streets, many signals) with a curved two-lane avenue along its south side.
name: Town10
description: dense 5x4 downtown grid with short blocks and a curved avenue
seed: 10
grid:
  columns: 5
  rows: 4
  spacing_x: 75.0
  spacing_y: 65.0
  lanes_x: 2
  lanes_y: 1
  speed: 8.33
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g1_1: incoming, g3_2: incoming, g2_3: incoming}
  junction_types: {g2_2: priority, g4_1: priority}
edges:
  - {id: avenue, start: g0_0, end: g4_0, lanes: 2, speed: 11.11, bulge: -55.0}
layout:
  building_setback: [1.0, 3.0]
  building_frontage: [12.0, 26.0]
  building_depth: [12.0, 22.0]
  building_height: [12.0, 40.0]
  building_gap: [0.5, 3.0]
  tree_spacing: 22.0
  pole_spacing: 25.0
  parked_car_probability: 0.3
traffic: {vehicles: 60, pedestrians: 60}
