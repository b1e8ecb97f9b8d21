# Data-collection profiles for `cogtf-bench collect --profile <name>`; fields documented in
# cogtf_bench/data/collection.py (CollectionProfile). Training never sees Town05: it is only the
# validation split, as in the paper.

quick:  # ≈ 17k frames in a few minutes on 2 cores: the tiny straights plus the first 16 short
  # routes of every training town, one weather each, no steer noise. The learning curve was
  # measured on this collection (docs/benchmarks.md, "Learning curve": then named `curve`).
  # Before the fourth session quick held the tiny straights and 9 short routes (4.7k frames): the
  # quick TransFuser scored DS 41 on the study's 8 Town05 Short routes at 5.9k samples, 56-59 on
  # this collection at 6.4k-25.6k (docs/benchmarks.md, "The quick profile, fourth session").
  # Tried and not kept (docs/benchmarks.md, "The quick profile"): the first 8 short routes of
  # every training town with recovery steer noise (≈8k frames): DS ≈35 instead of 54 on the
  # study's 8 Town05 Short routes at the same 5.9k training samples (one run each).
  route_sets:
    - {town: Town01, route_set: town01_tiny, routes: 10}
    - {town: Town02, route_set: town02_tiny, routes: 10}
    - {town: Town03, route_set: town03_tiny, routes: 10}
    - {town: Town04, route_set: town04_tiny, routes: 10}
    - {town: Town06, route_set: town06_tiny, routes: 10}
    - {town: Town07, route_set: town07_tiny, routes: 10}
    - {town: Town10, route_set: town10_tiny, routes: 10}
    - {town: Town01, route_set: town01_short, routes: 16}
    - {town: Town02, route_set: town02_short, routes: 16}
    - {town: Town03, route_set: town03_short, routes: 16}
    - {town: Town04, route_set: town04_short, routes: 16}
    - {town: Town06, route_set: town06_short, routes: 16}
    - {town: Town07, route_set: town07_short, routes: 16}
    - {town: Town10, route_set: town10_short, routes: 16}
    - {town: Town05, route_set: town05_short, routes: 8, split: val}
  weathers: [ClearNoon, CloudySunset, WetNoon, HardRainNoon]
  weathers_per_route: 1
  seeds: [0]
  steer_noise_std: 0.0
  light_cycle: carla         # the evaluation's lights (envs/presets.yaml), seeded per run
  light_offsets: seeded

paper:  # ≈150k frames over 7 training towns x 14 weathers (TransFuser's dataset size)
  route_sets:
    - {town: Town01, route_set: town01_tiny}
    - {town: Town02, route_set: town02_tiny}
    - {town: Town03, route_set: town03_tiny}
    - {town: Town04, route_set: town04_tiny}
    - {town: Town06, route_set: town06_tiny}
    - {town: Town07, route_set: town07_tiny}
    - {town: Town10, route_set: town10_tiny}
    - {town: Town01, route_set: town01_short}
    - {town: Town02, route_set: town02_short}
    - {town: Town03, route_set: town03_short}
    - {town: Town04, route_set: town04_short}
    - {town: Town06, route_set: town06_short}
    - {town: Town07, route_set: town07_short}
    - {town: Town10, route_set: town10_short}
    - {town: Town05, route_set: town05_short, split: val}
  weathers: [ClearNoon, CloudyNoon, WetNoon, WetCloudyNoon, MidRainyNoon, HardRainNoon, SoftRainNoon,
             ClearSunset, CloudySunset, WetSunset, WetCloudySunset, MidRainSunset, HardRainSunset,
             SoftRainSunset]
  weathers_per_route: 2  # ≈125k frames measured by `cogtf-bench bench collect` (paper: ≈150k)
  seeds: [0]
  steer_noise_std: 0.1
  noise_period: 12.0
  noise_duration: 1.0
  light_cycle: carla
  light_offsets: seeded

paper-smoke:  # the paper profile's recording (256 px, steer noise) on three routes: the smoke test's data
  route_sets:
    - {town: Town01, route_set: town01_tiny, routes: 2}
    - {town: Town05, route_set: town05_short, routes: 1, split: val}
  weathers: [ClearNoon, WetSunset]
  weathers_per_route: 1
  seeds: [0]
  steer_noise_std: 0.1
  noise_period: 12.0
  noise_duration: 1.0
  traffic: {vehicles: 10, pedestrians: 5}
  light_cycle: carla
  light_offsets: seeded

quick-lights:  # ≈ quick's 17k frames, weighted towards the lights (issue 21 item 3): of every
  # training route set the routes passing the most signalised junctions instead of the first
  # ones, and each junction's light phase offset drawn from the run's seed (the stand-in nets
  # start every program at time 0). Such routes wait at more reds: measured at quick's route
  # counts they record ≈ 1.8x quick's frames (short routes ≈ 260 frames against quick's 122),
  # so 6 short routes a town instead of 16 (an estimate: ≈ 4.9k tiny + 11k short + 0.6k val
  # frames; not collected in full). Town05 (validation) keeps quick's routes. Measured against
  # quick in docs/benchmarks.md, "Data where lights matter (issue 21 item 3)".
  route_sets:
    - {town: Town01, route_set: town01_tiny, routes: 10, order: signalised}
    - {town: Town02, route_set: town02_tiny, routes: 10, order: signalised}
    - {town: Town03, route_set: town03_tiny, routes: 10, order: signalised}
    - {town: Town04, route_set: town04_tiny, routes: 10, order: signalised}
    - {town: Town06, route_set: town06_tiny, routes: 10, order: signalised}
    - {town: Town07, route_set: town07_tiny, routes: 10, order: signalised}
    - {town: Town10, route_set: town10_tiny, routes: 10, order: signalised}
    - {town: Town01, route_set: town01_short, routes: 6, order: signalised}
    - {town: Town02, route_set: town02_short, routes: 6, order: signalised}
    - {town: Town03, route_set: town03_short, routes: 6, order: signalised}
    - {town: Town04, route_set: town04_short, routes: 6, order: signalised}
    - {town: Town06, route_set: town06_short, routes: 6, order: signalised}
    - {town: Town07, route_set: town07_short, routes: 6, order: signalised}
    - {town: Town10, route_set: town10_short, routes: 6, order: signalised}
    - {town: Town05, route_set: town05_short, routes: 8, split: val}
  weathers: [ClearNoon, CloudySunset, WetNoon, HardRainNoon]
  weathers_per_route: 1
  seeds: [0]
  steer_noise_std: 0.0
  light_cycle: carla
  light_offsets: seeded
