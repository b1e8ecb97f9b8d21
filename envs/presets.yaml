# Environment presets. Each entry registers the Gymnasium id "CogTF-<name>-v0" with these
# EnvConfig fields (cogtf_bench/env_config.py documents every field and its default). Pass
# `config={...}` to gymnasium.make to override any of them, e.g. {"route_set": "Town01_tiny"}.
Town05Short: {town: Town05, route_set: town05_short}
Town05Long: {town: Town05, route_set: town05_long}
Town01: {town: Town01, route_set: Town01_short}
Town02: {town: Town02, route_set: Town02_short}
Town03: {town: Town03, route_set: Town03_short}
Town04: {town: Town04, route_set: Town04_short}
Town06: {town: Town06, route_set: Town06_short}
Town07: {town: Town07, route_set: Town07_short}
Town10: {town: Town10, route_set: Town10_short}
