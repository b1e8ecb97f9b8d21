# The privileged expert (docs/design.md §6): lateral PID on the angle to a route point 4 m ahead,
# speed PID, 7 m/s (4 m/s in turns), 0 for a non-green light, a vehicle or a pedestrian in its
# path. Every field of cogtf_bench.expert.agent.ExpertConfig may be set under params.
name: Expert (privileged autopilot)
class: cogtf_bench.expert.agent:ExpertAgent
params:
  target_speed: 7.0
  turn_speed: 4.0
  aim_distance: 4.0
