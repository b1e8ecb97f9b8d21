"""Drive a route set with the expert and score it with the environment's leaderboard criteria.

``python -m cogtf_bench.expert.evaluate_expert Town05Short [--routes 0 3 7] [--seed 0]
[--output results.json]`` prints DS / RC / IP and the infractions per route, then the global
record (means over routes). :func:`evaluate_expert` is the same as a function.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import run_episode
from cogtf_bench.expert.agent import ExpertAgent, ExpertConfig
from cogtf_bench.leaderboard import scoring
from cogtf_bench.leaderboard.infractions import INFRACTION_KEYS


def evaluate_expert(
    preset: str,
    routes: Sequence[str | int] | None = None,
    seed: int = 0,
    config: ExpertConfig | None = None,
    env_config: dict[str, Any] | None = None,
    verbose: bool = True,
) -> list[dict[str, Any]]:
    """Leaderboard 1.0 route records of the expert on ``routes`` (ids or indices; all if None).

    Every route is reset with ``seed``, so a route's result does not depend on which others run.
    """
    env = CogTFEnv(preset, config=env_config)
    records = []
    try:
        chosen = list(routes) if routes is not None else env.route_ids
        for route in chosen:
            agent = ExpertAgent(config, env.config.ego)
            start = time.perf_counter()
            result = run_episode(env, agent, route, seed)
            record = result.record
            records.append(record)
            if verbose:
                print(format_record(record, time.perf_counter() - start), flush=True)
    finally:
        env.close()
    return records


def format_record(record: dict[str, Any], wall: float | None = None) -> str:
    """One line: route id, DS / RC / IP, status, infraction counts."""
    scores = record["scores"]
    counts = {k: len(v) for k, v in record["infractions"].items() if v}
    text = (
        f"route {record['route_id']:>3}: DS {scores['score_composed']:6.2f}  "
        f"RC {scores['score_route']:6.2f}  IP {scores['score_penalty']:.3f}  "
        f"{record['status']:<12} t={record['meta']['duration_game']:6.1f}s"
    )
    if wall is not None:
        text += f" ({wall:5.1f}s wall)"
    if counts:
        text += "  " + ", ".join(f"{k}={n}" for k, n in counts.items())
    return text


def summary(records: Sequence[dict[str, Any]]) -> str:
    """Global DS / RC / IP (mean ± sample std) and infraction totals."""
    glob = scoring.global_record(records)
    scores, std = glob["scores"], glob["scores_std_dev"]
    totals = {
        key: sum(len(r["infractions"].get(key, [])) for r in records) for key in INFRACTION_KEYS
    }
    lines = [
        f"{len(records)} routes: DS {scores['score_composed']:.2f} ± {std.get('score_composed', 0):.2f}"
        f"  RC {scores['score_route']:.2f} ± {std.get('score_route', 0):.2f}"
        f"  IP {scores['score_penalty']:.3f} ± {std.get('score_penalty', 0):.3f}",
        "infractions: " + ", ".join(f"{k}={n}" for k, n in totals.items()),
    ]
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("preset", help="environment preset, e.g. Town05Short or Town05Long")
    parser.add_argument("--routes", nargs="*", help="route ids (default: all)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output", type=Path, help="write a leaderboard 1.0 results file")
    args = parser.parse_args(argv)
    records = evaluate_expert(args.preset, args.routes, args.seed)
    print(summary(records))
    if args.output:
        scoring.save_results(args.output, scoring.build_results(records, total=len(records)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
