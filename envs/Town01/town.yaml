# Town01 stand-in (training): a small grid of single-lane two-way roads whose removed links turn
# every junction into a signalised T-junction, as in CARLA's Town01.
name: Town01
description: small 4x3 grid, 1 lane per direction, all T-junctions (mostly signalised)
seed: 1
grid:
  columns: 4
  rows: 3
  spacing_x: 110.0
  spacing_y: 100.0
  lanes_x: 1
  lanes_y: 1
  speed: 11.11
  junction_type: traffic_light
  tls_layout: opposites
  tls_layouts: {g2_1: incoming, g1_2: incoming}
  junction_types: {g0_1: priority}
  remove_edges: [[g1_0, g1_1], [g2_1, g2_2]]
layout:
  building_setback: [3.0, 6.0]
  building_height: [6.0, 20.0]
  parked_car_probability: 0.2
traffic: {vehicles: 40, pedestrians: 30}
