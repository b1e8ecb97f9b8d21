# Environment presets. Each entry registers the Gymnasium id "CogTF-<name>-v0" with these
# EnvConfig fields (cogtf_bench/environments/config.py documents every field and its default); `town`
# follows the route set. Pass `config={...}` to gymnasium.make to override any of them, e.g.
# {"route_set": "town01_tiny"}.
# Every preset runs CARLA's default light cycle (one approach green at a time: green 10 s, yellow
# 3 s, all-red 2 s) with each junction's phase drawn from the run's seed, as CARLA's own towns
# (docs/conventions.md, "Traffic lights"); {"light_cycle": "program"} gives the nets' programs.
Town05Short: {route_set: town05_short, light_cycle: carla, light_offsets: seeded}
Town05Long: {route_set: town05_long, light_cycle: carla, light_offsets: seeded}
Town01: {route_set: town01_short, light_cycle: carla, light_offsets: seeded}
Town02: {route_set: town02_short, light_cycle: carla, light_offsets: seeded}
Town03: {route_set: town03_short, light_cycle: carla, light_offsets: seeded}
Town04: {route_set: town04_short, light_cycle: carla, light_offsets: seeded}
Town06: {route_set: town06_short, light_cycle: carla, light_offsets: seeded}
Town07: {route_set: town07_short, light_cycle: carla, light_offsets: seeded}
Town10: {route_set: town10_short, light_cycle: carla, light_offsets: seeded}
