# Town07 stand-in (training): rural, narrow curved single-lane roads between a small village
# (one traffic light, sidewalks) and unsignalised country junctions.
name: Town07
description: rural curved 1-lane roads, one signalised village junction, unsignalised elsewhere
seed: 7
lane_width: 3.0
sidewalk_width: 2.0
nodes:
  - {id: village, x: 0.0, y: 0.0, type: traffic_light, tls_layout: opposites}
  - {id: mill, x: 260.0, y: 20.0, type: priority}
  - {id: farm, x: 240.0, y: 270.0, type: right_before_left}
  - {id: church, x: -40.0, y: 310.0, type: priority}
  - {id: lake, x: -290.0, y: 130.0, type: allway_stop}
  - {id: forest, x: -230.0, y: -210.0, type: priority}
  - {id: quarry, x: 120.0, y: -270.0, type: priority}
  - {id: ridge, x: 470.0, y: 190.0, type: priority}
edges:
  - {start: village, end: mill, speed: 11.11, bulge: 12.0}
  - {start: village, end: church, speed: 11.11, bulge: -18.0}
  - {start: village, end: forest, speed: 11.11, bulge: 15.0}
  - {start: village, end: quarry, speed: 11.11, bulge: -10.0}
  - {start: village, end: lake, speed: 11.11, bulge: 20.0, sidewalks: false}
  - {start: mill, end: farm, speed: 13.89, bulge: 35.0, sidewalks: false}
  - {start: mill, end: ridge, speed: 13.89, bulge: -30.0, sidewalks: false}
  - {start: ridge, end: farm, speed: 13.89, bulge: -25.0, sidewalks: false}
  - {start: farm, end: church, speed: 13.89, bulge: -45.0, sidewalks: false}
  - {start: church, end: lake, speed: 13.89, bulge: 25.0, sidewalks: false}
  - {start: lake, end: forest, speed: 13.89, bulge: -50.0, sidewalks: false}
  - {start: forest, end: quarry, speed: 13.89, bulge: -45.0, sidewalks: false}
  - {start: quarry, end: mill, speed: 13.89, bulge: -40.0, sidewalks: false}
layout:
  building_probability: 0.2
  building_setback: [4.0, 12.0]
  building_frontage: [8.0, 16.0]
  building_depth: [8.0, 14.0]
  building_height: [6.0, 10.0]
  building_gap: [10.0, 40.0]
  tree_spacing: 9.0
  pole_spacing: 60.0
  sign_spacing: 150.0
  parked_car_probability: 0.03
  wall_probability: 0.3
traffic: {vehicles: 30, pedestrians: 10}
