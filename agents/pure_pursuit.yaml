# Privileged reference driver: follows the dense route by pure pursuit, ignores lights and traffic.
name: Pure pursuit (privileged reference)
class: cogtf_bench.control.pure_pursuit:PurePursuitAgent
params:
  target_speed: 6.0
