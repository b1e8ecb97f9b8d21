# `make benchmark` / `cogtf-bench benchmark --profile <name>`: what the study runs, per profile.
# Fields are documented in cogtf_bench/benchmarks/study.py (StudyProfile). Every stage skips
# what is already complete in its output folder and resumes what was interrupted.

quick:  # a laptop CPU in under an hour on a CPU with native bfloat16 (a 2-core Zen 4 or Xeon): every agent, a documented subset of the routes
  collection: quick          # envs/collection.yaml profile
  model_profile: quick       # model/training sizes (agents/*.yaml profiles, agents/shared/training.yaml)
  data: data/quick
  runs: runs/quick
  results: results/quick
  workers: 2
  seeds: 1                   # training seeds per learned row (the hour holds one)
  goal_hours: 1.0            # what `--plan` compares its projection with (README's promise)
  agents: [expert, cilrs, aim, transfuser, early_fusion_tl, late_fusion_tl, early_fusion_ss,
           all_fusion_ss, aux_head_tl, aux_head_ss, aux_head_tl_ss, cogtf]
  evaluations:
    # 12 of the 32 Short routes (ids cycle straight / left / right: every 4th, and 2, 10, 18,
    # 26 — 4 straight, 4 left, 4 right, spread over the town) and 1 of the 10 Long routes
    # (485 m). A Long run costs a worker ≈ 8 Short runs, so one. 20 Short routes detected
    # 17.4 DS but took 70 min on a 2-core Zen 4; these 12 fit the hour there (59.0 min with
    # the install, fresh clone P) and detect 24.1 DS (docs/benchmarks.md, "Fresh clone P").
    # The route runs are handed out longest routes first (study.longest_routes_first).
    - {route_set: town05_short, env: CogTF-Town05Short-v0, routes: ["0", "2", "4", "8", "10", "12", "16", "18", "20", "24", "26", "28"], repetitions: 1}
    - {route_set: town05_long, env: CogTF-Town05Long-v0, routes: ["0"], repetitions: 1}
  transfer:
    - {route_set: highway_intersection, env: CogTF-HighwayIntersection-v0, routes: [south_left, east_straight], repetitions: 1}

paper:  # the full study: all routes, 3 repetitions (a GPU box for training)
  collection: paper
  model_profile: paper
  data: data/paper
  runs: runs/paper
  results: results/paper
  workers: auto              # collection and evaluation: one process per CPU core
  train_concurrent: 4        # trainings sharing the GPU at once (batch 10 alone leaves it idle); unmeasured on a GPU
  seeds: 3                   # training seeds per learned row: mean ± std over seeds in the report
  agents: [expert, cilrs, aim, transfuser, early_fusion_tl, late_fusion_tl, early_fusion_ss,
           all_fusion_ss, aux_head_tl, aux_head_ss, aux_head_tl_ss, cogtf]
  evaluations:
    - {route_set: town05_short, env: CogTF-Town05Short-v0, repetitions: 3}
    - {route_set: town05_long, env: CogTF-Town05Long-v0, repetitions: 3}
  transfer:
    - {route_set: highway_intersection, env: CogTF-HighwayIntersection-v0, repetitions: 3}
    - {route_set: highway_roundabout, env: CogTF-HighwayRoundabout-v0, repetitions: 3}

paper-smoke:  # every stage of paper at paper sizes (models, 256 px inputs, settings) at a tiny scale:
  # three recorded routes, a few training steps per network, one route per set cut at 2 s of
  # simulated time. The paper path under test on a CPU (tests/test_paper_smoke.py, minutes).
  collection: paper-smoke
  model_profile: paper       # agents/*.yaml paper sizes
  training: paper-smoke      # agents/shared/training.yaml: the paper's options, two steps a job
  data: data/paper-smoke
  runs: runs/paper-smoke
  results: results/paper-smoke
  workers: auto
  train_concurrent: 2        # the concurrent-training path (training/concurrent.py)
  seeds: 1
  agents: [expert, cilrs, aim, cogtf]
  evaluations:
    - {route_set: town05_short, env: CogTF-Town05Short-v0, routes: ["0"], repetitions: 1, max_seconds: 2.0}
    - {route_set: town05_long, env: CogTF-Town05Long-v0, routes: ["0"], repetitions: 1, max_seconds: 2.0}
  transfer:
    - {route_set: highway_intersection, env: CogTF-HighwayIntersection-v0, routes: [south_left], repetitions: 1, max_seconds: 2.0}
  transfer_agents: [expert, cogtf]
