# Environment presets. Each entry registers the Gymnasium id "CogTF-<name>-v0" with these
# EnvConfig fields (cogtf_bench/environments/config.py documents every field and its default); `town`
# follows the route set. Pass `config={...}` to gymnasium.make to override any of them, e.g.
# {"route_set": "town01_tiny"}.
Town05Short: {route_set: town05_short}
Town05Long: {route_set: town05_long}
Town01: {route_set: town01_short}
Town02: {route_set: town02_short}
Town03: {route_set: town03_short}
Town04: {route_set: town04_short}
Town06: {route_set: town06_short}
Town07: {route_set: town07_short}
Town10: {route_set: town10_short}
