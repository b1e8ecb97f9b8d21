# Town05 stand-in (evaluation only): a 5x5 grid of two-lane roads, mostly signalised, inside a
# two-lane outer ring road joined by four arms. Block length 120 m (east-west) x 110 m.
name: Town05
description: 5x5 signalised grid, 2 lanes per direction, inside a 2-lane elliptical ring road
role: evaluation
seed: 5
lane_width: 3.5
sidewalk_width: 2.5
grid:
  columns: 5
  rows: 5
  spacing_x: 120.0
  spacing_y: 110.0
  lanes_x: 2
  lanes_y: 2
  speed: 11.11
  junction_type: traffic_light
  tls_layout: opposites
  # Protected-turn junctions (every approach its own phase).
  tls_layouts: {g1_1: incoming, g3_1: incoming, g3_3: incoming, g1_3: incoming, g2_4: incoming,
                g4_2: incoming}
  # Unsignalised junctions (scenario S10): one priority cross, two priority T, one equal-rank.
  junction_types: {g2_1: priority, g0_3: priority, g4_1: priority, g3_2: right_before_left}
rings:
  - id: r
    center: [240.0, 220.0]
    radius: 390.0
    radius_y: 360.0
    lanes: 2
    speed: 16.67
    roundabout: false
    arms: [g2_0, g4_2, g2_4, g0_2]
    arm_lanes: 2
    arm_speed: 13.89
    extra_nodes: 4
    junction_type: priority
    sidewalks: true
tls: {cycle: 90, yellow: 3, all_red: 2, left_green: 6}
layout:
  building_probability: 0.9
  building_setback: [3.0, 7.0]
  building_frontage: [14.0, 34.0]
  building_depth: [12.0, 28.0]
  building_height: [6.0, 40.0]
  tree_spacing: 20.0
  pole_spacing: 30.0
  sign_spacing: 80.0
  parked_car_probability: 0.25
traffic: {vehicles: 120, pedestrians: 60}
