# Town06 stand-in (training): long straight three-lane boulevards (1.4 km) with few junctions,
# linked by two-lane cross streets.
name: Town06
description: three 1.4 km 3-lane boulevards, 2-lane cross streets, 9 junctions
seed: 6
grid:
  columns: 3
  rows: 3
  spacing_x: 700.0
  spacing_y: 130.0
  lanes_x: 3
  lanes_y: 2
  speed: 16.67
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g1_1: incoming}
  junction_types: {g0_1: priority}
layout:
  building_probability: 0.5
  building_frontage: [20.0, 50.0]
  building_height: [6.0, 18.0]
  tree_spacing: 25.0
  pole_spacing: 40.0
  parked_car_probability: 0.1
traffic: {vehicles: 100, pedestrians: 20}
