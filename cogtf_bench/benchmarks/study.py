"""`make benchmark` / `cogtf-bench benchmark`: the study end to end, stage by stage.

Stages that exist run for real and skip themselves when their outputs are complete; stages not
built yet are listed as such, never faked. Today: towns and routes (checked, rebuilt if missing),
the world check (Town05 Short and Long routes driven by the privileged pure-pursuit follower in
traffic, scored by the leaderboard criteria) and the environment speed benchmark. The expert,
data collection, training and the leaderboard table follow (issues 4-6).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from cogtf_bench import scoring
from cogtf_bench.resources import envs_dir, routes_dir


@dataclass(frozen=True)
class StudyProfile:
    """How much of each route set the world check drives, and how long the speed bench runs."""

    name: str
    short_routes: int | None  # None: all
    long_routes: int | None
    repetitions: int
    bench_routes: int
    bench_steps: int


PROFILES = {
    "quick": StudyProfile(
        "quick", short_routes=4, long_routes=1, repetitions=1, bench_routes=2, bench_steps=400
    ),
    "paper": StudyProfile(
        "paper",
        short_routes=None,
        long_routes=None,
        repetitions=3,
        bench_routes=8,
        bench_steps=1000,
    ),
}

NOT_YET_BUILT = (
    "expert agent and data collection (issue 4)",
    "auxiliary networks, TransFuser and Cognitive TransFuser training (issue 5)",
    "leaderboard evaluation of learned agents and the paper's table (issue 6)",
)


def _stage(name: str) -> float:
    print(f"\n== {name}", flush=True)
    return time.perf_counter()


def _world_check(preset: str, count: int | None, repetitions: int, out_dir: Path) -> dict:
    from cogtf_bench.env import CogTFEnv
    from cogtf_bench.episode import drive_route

    env = CogTFEnv(preset)
    route_ids = env.route_ids if count is None else env.route_ids[:count]
    path = out_dir / f"world_check_{preset}.json"
    total = len(route_ids) * repetitions
    results = scoring.load_results(path) if path.is_file() else scoring.empty_results(total)
    done = {(r["route_id"], r.get("repetition", 0)) for r in results["_checkpoint"]["records"]}
    try:
        for repetition in range(repetitions):
            for route_id in route_ids:
                if (route_id, repetition) in done:
                    continue
                result = drive_route(env, route_id, seed=repetition)
                record = dict(result.record)
                record["index"] = repetition * len(route_ids) + env.route_ids.index(route_id)
                record["repetition"] = repetition
                record["seed"] = repetition
                results["_checkpoint"]["progress"][1] = total
                scoring.merge_record(results, record)
                scoring.save_results(path, results)
                s = record["scores"]
                print(f"  {preset} route {route_id} rep {repetition}: {record['status']:40s} "
                      f"DS {s['score_composed']:6.2f} RC {s['score_route']:6.2f}", flush=True)  # fmt: skip
    finally:
        env.close()
    return results


def run_study(profile_name: str) -> int:
    """Run every built stage of the study at ``profile_name`` ("quick" or "paper")."""
    profile = PROFILES[profile_name]
    out_dir = Path("results") / profile.name
    out_dir.mkdir(parents=True, exist_ok=True)
    print(f"cogtf-bench benchmark, profile {profile.name}; results in {out_dir}")

    start = _stage("towns")
    missing = [p for p in sorted(envs_dir().iterdir()) if (p / "town.yaml").is_file()
               and not (p / f"{p.name}.net.xml").is_file()]  # fmt: skip
    if missing:
        from cogtf_bench.world.network_builder import build_towns_command

        build_towns_command([p.name for p in missing], None)
    print(f"  towns complete ({time.perf_counter() - start:.1f} s)")

    start = _stage("routes")
    if not (routes_dir() / "town05_short.xml").is_file():
        from cogtf_bench.planning.route_generation import build_routes

        build_routes(envs_dir(), routes_dir())
    print(f"  route sets complete ({time.perf_counter() - start:.1f} s)")

    start = _stage("world check: privileged pure-pursuit follower in traffic (no learned agent)")
    summaries = []
    for preset, count in (
        ("Town05Short", profile.short_routes),
        ("Town05Long", profile.long_routes),
    ):
        results = _world_check(preset, count, profile.repetitions, out_dir)
        g = results["_checkpoint"]["global_record"]
        summaries.append(
            f"  {preset}: DS {g['scores']['score_composed']:.2f} ± {g['scores_std_dev']['score_composed']:.2f}, "
            f"RC {g['scores']['score_route']:.2f}, IP {g['scores']['score_penalty']:.3f} over "
            f"{g['meta']['num_records']} runs"
        )
    print("\n".join(summaries))
    print(
        f"  ({time.perf_counter() - start:.1f} s; the follower ignores lights and traffic, so "
        "infractions are expected: this checks the world and the scoring, not a policy)"
    )

    start = _stage("speed: cogtf-bench bench env")
    from cogtf_bench.benchmarks.env_bench import run_env_bench

    for line in run_env_bench("Town05Short", profile.bench_routes, profile.bench_steps).lines():
        print(f"  {line}")
    print(f"  ({time.perf_counter() - start:.1f} s)")

    print("\n== not built yet (skipped, nothing faked):")
    for stage in NOT_YET_BUILT:
        print(f"  - {stage}")
    return 0
