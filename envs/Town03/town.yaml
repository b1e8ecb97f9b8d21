# Town03 stand-in (training): two-lane roads, a central roundabout where the grid's middle
# junction would be, and curved bypasses east and west of the grid.
name: Town03
description: 3x3 two-lane grid with a central roundabout and two curved bypass roads
seed: 3
grid:
  columns: 3
  rows: 3
  spacing_x: 150.0
  spacing_y: 140.0
  lanes_x: 2
  lanes_y: 2
  speed: 11.11
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g1_0: incoming, g2_1: incoming}
  junction_types: {g0_1: priority}
  remove_nodes: [g1_1]
rings:
  - id: rb
    center: [150.0, 140.0]
    radius: 24.0
    lanes: 1
    speed: 8.0
    roundabout: true
    arms: [g1_0, g2_1, g1_2, g0_1]
    arm_lanes: 2
    arm_speed: 11.11
    junction_type: priority
edges:
  - {id: east_bypass, start: g2_2, end: g2_0, lanes: 2, speed: 13.89, bulge: 90.0}
  - {id: west_bypass, start: g0_0, end: g0_2, lanes: 1, speed: 13.89, bulge: 70.0}
layout:
  building_height: [8.0, 35.0]
  parked_car_probability: 0.2
traffic: {vehicles: 70, pedestrians: 40}
