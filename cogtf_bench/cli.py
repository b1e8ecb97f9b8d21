"""The `cogtf-bench` command line: towns and routes, data collection, training, leaderboard
evaluation, the report, videos, speed benchmarks and the whole study (`cogtf-bench benchmark`).

The sub-commands (listed below; ``cogtf-bench COMMAND --help`` gives their flags) are the
entries of cli.py's ``COMMANDS`` table, the speed benchmarks (``cogtf-bench bench --help``) those
of its ``BENCHES`` table. Bad input prints one line naming the problem and exits 2 (``--debug``
shows its traceback); an interrupt says what was kept.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path


def _cmd_build_towns(args: argparse.Namespace) -> int:
    """`cogtf-bench build-towns [TOWN ...]`: regenerate envs/<Town>/ from the town specs."""
    from cogtf_bench.world.network_builder import build_towns_command

    return build_towns_command(args.towns or None, Path(args.out) if args.out else None)


def _cmd_build_routes(args: argparse.Namespace) -> int:
    """`cogtf-bench build-routes`: regenerate routes/ from the towns."""
    from cogtf_bench.planning.route_generation import build_routes
    from cogtf_bench.resources import envs_dir, routes_dir

    out = Path(args.out) if args.out else routes_dir()
    start = time.perf_counter()
    paths = build_routes(envs_dir(), out)
    for path in paths:
        print(f"wrote {path}")
    print(f"{len(paths)} files in {time.perf_counter() - start:.1f} s")
    return 0


def _cmd_check_assets(args: argparse.Namespace) -> int:
    """`cogtf-bench check-assets --carla-data DIR`: verify the CARLA data folder (SHA-256)."""
    from cogtf_bench.world.carla_assets import MANIFEST, carla_data_dir, verify_assets

    assets = verify_assets(args.carla_data)
    print(f"{len(assets)} CARLA data files in {carla_data_dir(args.carla_data)} match {MANIFEST}")
    return 0


def _cmd_convert_carla_routes(args: argparse.Namespace) -> int:
    """`cogtf-bench convert-carla-routes SOURCE --out DIR`: a leaderboard route file onto
    CARLA's net, written as ``DIR/<name>.xml`` and its report ``DIR/<name>.json``."""
    from cogtf_bench.planning.carla_routes import convert_routes, write_converted
    from cogtf_bench.world.carla_assets import carla_net_path
    from cogtf_bench.world.road_network import RoadNetwork

    network = RoadNetwork.load(carla_net_path(args.town, args.carla_data))
    rule = {"rule": args.rule, "max_offset_m": args.max_offset, "max_yaw_deg": args.max_yaw}
    converted = convert_routes(
        args.source, network, args.max_offset, args.max_yaw, use_yaw=args.rule == "yaw"
    )
    name = args.name or Path(args.source).stem.replace("routes_", "carla_")
    for path in write_converted(Path(args.out), name, args.source, converted, **rule):
        print(f"wrote {path}")
    return 0


def _cmd_convert_carla_scenarios(args: argparse.Namespace) -> int:
    """`cogtf-bench convert-carla-scenarios ROUTES SCENARIOS... --out DIR`: CARLA trigger points
    onto a converted route set, written as ``DIR/<set>_scenarios.json``."""
    from cogtf_bench.planning.carla_routes import net_offset
    from cogtf_bench.planning.carla_scenarios import place_scenarios, read_triggers
    from cogtf_bench.planning.dense_route import plan_route
    from cogtf_bench.planning.route_files import read_routes, write_scenarios
    from cogtf_bench.world.carla_assets import carla_net_path
    from cogtf_bench.world.road_network import RoadNetwork

    network = RoadNetwork.load(carla_net_path(args.town, args.carla_data))
    triggers, skipped = read_triggers(args.scenarios, args.town, net_offset(network.path))
    routes_path = Path(args.routes)
    scenarios, dropped = {}, 0
    for route in read_routes(routes_path):
        placed, lost = place_scenarios(network, plan_route(network, route.keypoints), triggers)
        scenarios[route.id], dropped = placed, dropped + lost
    name = routes_path.stem
    out = write_scenarios(Path(args.out) / f"{name}_scenarios.json", name, scenarios)
    counts: dict[str, int] = {}
    for item in (s for placed in scenarios.values() for s in placed):
        counts[item["type"]] = counts.get(item["type"], 0) + 1
    print(f"wrote {out}: {sum(counts.values())} scenarios {dict(sorted(counts.items()))}; "
          f"{dropped} drawn but not playable; skipped types {skipped or 'none'}")  # fmt: skip
    return 0


def _cmd_envs(args: argparse.Namespace) -> int:
    """`cogtf-bench envs`: one line per registered environment (town, route set)."""
    import cogtf_bench
    from cogtf_bench.environments.config import make_env_config

    for env_id in cogtf_bench.ENV_IDS:
        preset = env_id.removeprefix("CogTF-").removesuffix("-v0")
        config = make_env_config(preset)
        print(f"{env_id:28s} town={config.town:7s} route_set={config.route_set}")
    return 0


def _make_env(env_id: str, overrides: dict):
    import gymnasium

    import cogtf_bench  # noqa: F401  (registers the ids)

    return gymnasium.make(env_id, config=overrides).unwrapped


def _cmd_drive(args: argparse.Namespace) -> int:
    """`cogtf-bench drive ENV_ID`: drive routes with the pure-pursuit follower, print records."""
    from cogtf_bench.episode import drive_route

    overrides = json.loads(args.config) if args.config else {}
    env = _make_env(args.env_id, overrides)
    routes = [args.route] if args.route is not None else env.route_ids[: args.count]
    try:
        for route in routes:
            route = (
                int(route)
                if isinstance(route, str) and route.isdigit() and route not in env.route_ids
                else route
            )
            result = drive_route(env, route, seed=args.seed)
            record = result.record
            scores = record["scores"]
            print(
                f"route {record['route_id']}: {record['status']}, DS {scores['score_composed']:.2f} "
                f"RC {scores['score_route']:.2f} IP {scores['score_penalty']:.3f}, "
                f"{result.steps} steps, {record['meta']['duration_system']:.1f} s wall"
            )
            for key, messages in record["infractions"].items():
                for message in messages:
                    print(f"  {key}: {message}")
    finally:
        env.close()
    return 0


def _print_bench(command: str, lines: list[str]) -> int:
    """Print the command line that reproduces a benchmark, then its figures."""
    print(command)
    for line in lines:
        print(line)
    return 0


def _bench_sensors(args: argparse.Namespace) -> int:
    """`bench sensors`: SUMO, the environment, and the environment with every sensor."""
    from cogtf_bench.benchmarks.sensor_bench import run_sensor_bench

    result = run_sensor_bench(args.preset, args.routes, args.steps, args.seed)
    return _print_bench(f"cogtf-bench bench sensors --preset {args.preset} --routes {args.routes} "
                        f"--steps {args.steps}", result.lines())  # fmt: skip


def _bench_tl_view(args: argparse.Namespace) -> int:
    """`bench tl-view`: the TL view's rendering, detector and TL-feature row cost, heads' sizes
    (issue 21)."""
    from cogtf_bench.benchmarks import tl_view_bench as bench

    lines = bench.render_cost(args.preset, args.routes, args.steps, args.seed)
    lines += bench.detector_cost(args.profile, iters=args.iters, threads=args.threads)
    lines += bench.head_sizes() + bench.leave_distances()
    lines += bench.row_cost(args.profile, iters=args.iters, threads=args.threads)
    return _print_bench(f"cogtf-bench bench tl-view --preset {args.preset} --routes {args.routes} "
                        f"--steps {args.steps} --profile {args.profile} --threads {args.threads} "
                        f"--iters {args.iters}", lines)  # fmt: skip


def _bench_models(args: argparse.Namespace) -> int:
    """`bench models`: latency, FPS and training samples/s of every model row."""
    import torch

    from cogtf_bench.models.latency import bench_models

    if args.threads:
        torch.set_num_threads(args.threads)
    print(
        f"cogtf-bench bench models --profile {args.profile} --threads {args.threads} --device {args.device}"
    )
    bench_models(args.profile, warmup=args.warmup, iters=args.iters, device=args.device)
    return 0


def _bench_evaluate(args: argparse.Namespace) -> int:
    """`bench evaluate`: simulated seconds per wall second of closed-loop evaluation."""
    from cogtf_bench.benchmarks.evaluate_bench import run_evaluate_bench

    print(
        f"cogtf-bench bench evaluate --steps {args.steps} (simulated seconds per agent: steps / 20)"
    )
    for row in run_evaluate_bench(seconds=args.steps / 20.0, threads=args.threads or 2):
        print(row.line())
    return 0


def _bench_collect(args: argparse.Namespace) -> int:
    """`bench collect`: recorded frames/s and the paper profile's projected time."""
    from cogtf_bench.benchmarks.collect_bench import run_collect_bench

    result = run_collect_bench(args.routes, workers=2)
    return _print_bench(f"cogtf-bench bench collect --routes {args.routes}", result.lines())


def _bench_env(args: argparse.Namespace) -> int:
    """`bench env`: bare SUMO steps/s against environment steps/s."""
    from cogtf_bench.benchmarks.env_bench import run_env_bench

    result = run_env_bench(args.preset, args.routes, args.steps, args.seed)
    return _print_bench(f"cogtf-bench bench env --preset {args.preset} --routes {args.routes} "
                        f"--steps {args.steps}", result.lines())  # fmt: skip


def _bench_learning(args: argparse.Namespace) -> int:
    """`bench throughput|gpu|learning`: training/inference speed, the GPU bench, the curve."""
    from cogtf_bench.benchmarks.learning_bench_cli import run_learning_bench

    return run_learning_bench(args)


def _add_learning_bench_arguments(p: argparse.ArgumentParser) -> None:
    from cogtf_bench.benchmarks.learning_bench_cli import add_learning_bench_arguments

    add_learning_bench_arguments(p)


@dataclass(frozen=True)
class Bench:
    """One `cogtf-bench bench NAME`: ``run`` prints its figures and returns the exit code;
    ``add_arguments`` adds the flags only it reads (the shared ones are in _args_bench)."""

    name: str
    run: Callable[[argparse.Namespace], int]
    add_arguments: Callable[[argparse.ArgumentParser], None] | None = None


# A new benchmark is one entry here (in the order `bench --help` lists them).
BENCHES: tuple[Bench, ...] = (
    Bench("env", _bench_env),
    Bench("sensors", _bench_sensors),
    Bench("tl-view", _bench_tl_view),
    Bench("collect", _bench_collect),
    Bench("models", _bench_models),
    Bench("evaluate", _bench_evaluate),
    # Training and inference throughput, the GPU bench and the learning curve share one set of
    # flags (benchmarks/learning_bench_cli.py), added once.
    Bench("throughput", _bench_learning, _add_learning_bench_arguments),
    Bench("gpu", _bench_learning),
    Bench("learning", _bench_learning),
)


def _cmd_bench(args: argparse.Namespace) -> int:
    """`cogtf-bench bench NAME`: the speed benchmark NAME (BENCHES)."""
    for bench in BENCHES:
        if bench.name == args.what:
            return bench.run(args)
    raise SystemExit(f"unknown benchmark {args.what!r}")


def _cmd_video(args: argparse.Namespace) -> int:
    """`cogtf-bench video`: an MP4 of one episode."""
    from cogtf_bench.video import record_video

    route = int(args.route) if args.route.isdigit() else args.route
    record = record_video(Path(args.out), args.preset, route, args.agent, args.seed, args.weather,
                          args.checkpoint, args.max_seconds, args.every)  # fmt: skip
    print(
        f"wrote {args.out}: route {record['route_id']} {record['status']}, DS {record['scores']['score_composed']:.2f}"
    )
    return 0


def _cmd_evaluate(args: argparse.Namespace) -> int:
    """`cogtf-bench evaluate`: leaderboard evaluation of an agent into --out (resumes)."""
    from cogtf_bench.evaluation.runner import evaluate
    from cogtf_bench.leaderboard.scoring import completed_routes

    overrides = json.loads(args.config) if args.config else None
    routes = args.routes.split(",") if args.routes else None
    results = evaluate(args.agent, Path(args.out), args.env, args.route_set, args.repetitions, args.seed,
                       args.weather, args.checkpoint, args.profile, args.workers, routes, overrides,
                       executor=args.executor, address=args.address)  # fmt: skip
    g = results["_checkpoint"]["global_record"]
    if g:
        s, sd = g["scores"], g["scores_std_dev"]
        print(f"DS {s['score_composed']:.2f} ± {sd['score_composed']:.2f}  RC {s['score_route']:.2f} ± "
              f"{sd['score_route']:.2f}  IP {s['score_penalty']:.3f}  over {g['meta']['num_records']} runs; "
              f"{completed_routes(results['_checkpoint']['records'])} completed")  # fmt: skip
    print(f"results: {args.out}")
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    """`cogtf-bench train ROW`: train a model row (resumes; --nproc: DDP under torchrun)."""
    from cogtf_bench.training import train
    from cogtf_bench.training.distributed import launch_if_asked, rank_zero_log

    out = Path(args.out) if args.out else Path("runs") / args.profile / Path(args.agent).stem
    if (code := launch_if_asked(args.nproc, args.argv, out)) is not None:
        return code
    say = rank_zero_log()  # under torchrun only rank 0 speaks
    result = train(args.agent, Path(args.data), out, profile=args.profile, device=args.device,
                   resume=not args.no_resume, epochs=args.epochs, seed=args.seed, workers=args.workers,
                   batch_size=args.batch_size, aux_dir=args.aux_dir, training_config=args.training_config,
                   image_init=args.image_init, log=say)  # fmt: skip
    say(f"best checkpoint: {result.best} (val {result.selection} {result.best_val_loss:.4f})")
    return 0


def _cmd_train_aux(args: argparse.Namespace) -> int:
    """`cogtf-bench train-aux ss|tl`: pre-train an auxiliary network."""
    from cogtf_bench.training import train_aux

    out = Path(args.out) if args.out else Path("runs") / args.profile / "aux" / args.kind
    result = train_aux(args.kind, Path(args.data), out, profile=args.profile, device=args.device,
                       resume=not args.no_resume, epochs=args.epochs, seed=args.seed, workers=args.workers,
                       batch_size=args.batch_size, training_config=args.training_config,
                       overrides={"tl_input": args.tl_input} if args.tl_input else None)  # fmt: skip
    print(f"best checkpoint: {result.best}; metrics: {Path(result.out_dir) / 'metrics.json'}")
    return 0


def _add_training_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", default="data/quick", help="dataset folder (cogtf-bench collect)")
    p.add_argument("--out", help="run folder (default: runs/<profile>/...)")
    p.add_argument("--profile", default="quick", choices=["quick", "paper"])
    p.add_argument("--device", default="auto", help="auto, cpu or cuda")
    p.add_argument("--epochs", type=int, help="override the profile's epochs")
    p.add_argument("--batch-size", type=int, help="override the profile's batch size")
    p.add_argument("--workers", type=int, help="data-loader worker processes")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--no-resume", action="store_true", help="start over instead of resuming last.pt"
    )
    p.add_argument(
        "--training-config", help="a training YAML instead of agents/shared/training.yaml"
    )


def _cmd_report(args: argparse.Namespace) -> int:
    """`cogtf-bench report RESULTS`: leaderboard tables and the HTML report."""
    from cogtf_bench.report import report_command

    return report_command(args.results, args.out, title=args.title, machine=args.machine, date=args.date,
                          show_missing_rows=args.all_rows, embed_videos=args.embed_videos)  # fmt: skip


def _cmd_collect(args: argparse.Namespace) -> int:
    """`cogtf-bench collect`: record imitation data with the expert (resumes)."""
    from cogtf_bench.data.collection import collect, load_collection_profile

    profile = args.profile
    if args.profiles:  # a user's profiles file instead of envs/collection.yaml
        profile = load_collection_profile(args.profile, Path(args.profiles))
    if args.tl_view:  # also record the TL view (sensors/tl_view.py), at that profile's size
        from dataclasses import replace

        from cogtf_bench.sensors.tl_view import TL_VIEW_SIZES

        if isinstance(profile, str):
            profile = load_collection_profile(profile)
        profile = replace(profile, tl_view=TL_VIEW_SIZES[args.tl_view])
    collect(profile, Path(args.out), workers=args.workers, executor=args.executor,
            address=args.address, name=args.profile)  # fmt: skip
    return 0


def _cmd_verify_data(args: argparse.Namespace) -> int:
    """`cogtf-bench verify-data ROOT`: check every file against its checksum (1: mismatches)."""
    from cogtf_bench.data.format import verify_dataset

    problems = verify_dataset(Path(args.root))
    for problem in problems:
        print(problem)
    print(
        f"{len(problems)} problem(s) in {args.root}"
        if problems
        else f"{args.root}: every file matches its checksum"
    )
    return 1 if problems else 0


def _cmd_benchmark(args: argparse.Namespace) -> int:
    """`cogtf-bench benchmark`: the study end to end."""
    from cogtf_bench.benchmarks.study import run_study

    if args.plan:
        from cogtf_bench.benchmarks.study_plan import run_plan

        return run_plan(args.profile, args.workers)
    return run_study(args.profile, args.executor, args.address, args.workers)


def _cmd_compare(args: argparse.Namespace) -> int:
    """`cogtf-bench compare`: a row against a baseline row, paired, with CIs and the design."""
    from cogtf_bench.benchmarks.compare import CompareRequest, run_compare

    if args.drive and not args.out:
        raise ValueError("--drive needs --out DIR (where the two rows' results files go)")
    paths = lambda values: tuple(Path(v) for v in values or ())  # noqa: E731
    request = CompareRequest(
        args.row, args.baseline, args.route_set, Path(args.results) if args.results else None,
        paths(args.row_results), paths(args.baseline_results), args.target, args.budget_min,
        args.seconds_per_route, args.workers, args.train_minutes, args.max_seeds, args.max_reps,
        args.sd_route, args.sd_seed, Path(args.out) if args.drive else None,
        tuple(args.checkpoint or ()), tuple(args.baseline_checkpoint or ()), args.profile,
    )  # fmt: skip
    return run_compare(request)


def _add_executor_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--executor",
        default="local",
        choices=["local", "ray"],
        help="where route runs go: local processes or a Ray cluster (docs/cluster.md)",
    )
    p.add_argument("--address", help="ray: auto or HOST:PORT of a running cluster (default: "
                   "start a local Ray)")  # fmt: skip


def _args_build_towns(p: argparse.ArgumentParser) -> None:
    p.add_argument("towns", nargs="*", help="town names (default: all)")
    p.add_argument("--out", help="output root (default: the envs/ folder)")


def _args_build_routes(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", help="output folder (default: the routes/ folder)")


def _add_carla_data(p: argparse.ArgumentParser) -> None:
    p.add_argument("--carla-data", metavar="DIR",
                   help="CARLA data folder (default: $COGTF_CARLA_DATA; no other default): "
                        "docs/carla_towns.md, 'Getting the data'")  # fmt: skip


def _args_check_assets(p: argparse.ArgumentParser) -> None:
    _add_carla_data(p)


def _args_convert_carla_routes(p: argparse.ArgumentParser) -> None:
    p.add_argument("source", help="leaderboard route XML in CARLA coordinates")
    p.add_argument("--out", required=True, help="output folder (written atomically)")
    _add_carla_data(p)
    p.add_argument("--town", default="Town05", help="CARLA town of the data folder (Town05)")
    p.add_argument("--name", help="output set name (default: routes_X -> carla_X)")
    p.add_argument("--rule", choices=["yaw", "leaderboard"], default="yaw",
                   help="yaw: nearest lane heading within --max-yaw; leaderboard: nearest lane "
                        "of any heading (leaderboard 1.0 reads only x, y, z)")  # fmt: skip
    p.add_argument("--max-offset", type=float, default=1.0, help="metres from the lane (1.0)")
    p.add_argument("--max-yaw", type=float, default=10.0, help="degrees from the lane (10)")


def _args_convert_carla_scenarios(p: argparse.ArgumentParser) -> None:
    p.add_argument("routes", help="a converted route set (convert-carla-routes' XML)")
    p.add_argument("scenarios", nargs="+", help="CARLA available_scenarios JSON files")
    p.add_argument("--out", required=True, help="output folder (written atomically)")
    _add_carla_data(p)
    p.add_argument("--town", default="Town05", help="CARLA town of the data folder (Town05)")


def _args_none(p: argparse.ArgumentParser) -> None:
    """A command without arguments."""


def _args_drive(p: argparse.ArgumentParser) -> None:
    p.add_argument("env_id", help="e.g. CogTF-Town05Short-v0")
    p.add_argument("--route", help="route id (default: the first --count routes)")
    p.add_argument("--count", type=int, default=1)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--config", help='EnvConfig overrides as JSON, e.g. \'{"traffic": {"vehicles": 0}}\''
    )


def _args_bench(p: argparse.ArgumentParser) -> None:
    p.add_argument("what", choices=[bench.name for bench in BENCHES])
    p.add_argument("--preset", default="Town05Short")
    p.add_argument("--routes", type=int, default=4)
    p.add_argument("--steps", type=int, default=600)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--profile", default="paper", choices=["quick", "paper"], help="models: size")
    p.add_argument("--threads", type=int, default=2, help="models: torch CPU threads (0: default)")
    p.add_argument("--device", default="cpu", help="models: cpu or cuda")
    p.add_argument("--warmup", type=int, default=2, help="models: untimed passes")
    p.add_argument("--iters", type=int, default=5, help="models: timed passes (median)")
    for bench in BENCHES:
        if bench.add_arguments is not None:
            bench.add_arguments(p)


def _args_evaluate(p: argparse.ArgumentParser) -> None:
    p.add_argument("--agent", default="expert", help="agent config in agents/ or a path")
    p.add_argument("--checkpoint", help="model checkpoint (learned agents)")
    p.add_argument("--profile", default="quick", choices=["quick", "paper"])
    p.add_argument("--env", default="CogTF-Town05Short-v0", help="environment id")
    p.add_argument("--route-set", help="route set (default: the environment's)")
    p.add_argument("--routes", help="comma-separated route ids (default: all)")
    p.add_argument("--repetitions", type=int, default=1)
    p.add_argument(
        "--seed", type=int, default=0, help="traffic seed of repetition 0 (r uses seed + r)"
    )
    p.add_argument("--weather", default="ClearNoon")
    p.add_argument("--workers", type=int, default=1, help="worker processes (one SUMO each)")
    p.add_argument("--config", help="EnvConfig overrides as JSON")
    p.add_argument("--out", required=True, help="results file (leaderboard 1.0 JSON)")
    _add_executor_arguments(p)


def _args_train(p: argparse.ArgumentParser) -> None:
    p.add_argument("agent", help="model row in agents/ (e.g. transfuser, cogtf) or a path")
    p.add_argument(
        "--aux-dir", help="folder with ss/ss_net.pt and tl/tl_net.pt (default: <out>/../aux)"
    )
    p.add_argument("--image-init",
                   help="pre-trained image encoder the image branch starts from, as the study's rows "
                        "do (runs/<profile>/aux/image_encoder/image_encoder.pt; default: from scratch)")  # fmt: skip
    _add_training_arguments(p)
    p.add_argument("--nproc", type=int, default=1,
                   help="DistributedDataParallel processes (torchrun; gloo on CPU, nccl on GPUs)")  # fmt: skip


def _args_train_aux(p: argparse.ArgumentParser) -> None:
    p.add_argument("kind", choices=["ss", "tl"])
    _add_training_arguments(p)
    p.add_argument("--tl-input", choices=["image", "tl_view"],
                   help="tl: train on the model image (default) or the collection's TL view")  # fmt: skip


def _args_report(p: argparse.ArgumentParser) -> None:
    p.add_argument("results", help="folder of <agent_key>__<route_set>.json results files")
    p.add_argument("--out", help="output folder (default: <results>/report)")
    p.add_argument("--title", default="cogtf-bench leaderboard")
    p.add_argument("--machine", help="machine the evaluation ran on (default: this one)")
    p.add_argument("--date", help="date shown (default: today)")
    p.add_argument(
        "--all-rows", action="store_true", help="list every paper row, even unevaluated ones"
    )
    p.add_argument("--embed-videos", action="store_true", help="inline the MP4s into the HTML")


def _args_collect(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--profile", default="quick", help="a profile of envs/collection.yaml (quick, paper)"
    )
    p.add_argument("--out", default="data/quick", help="dataset folder")
    p.add_argument("--workers", type=int, default=2, help="worker processes (one SUMO each)")
    p.add_argument("--profiles", help="a profiles YAML instead of envs/collection.yaml")
    p.add_argument("--tl-view", choices=["quick", "paper"],
                   help="also record the TL view at that profile's size (native 400 px / 426 px)")  # fmt: skip
    _add_executor_arguments(p)


def _args_verify_data(p: argparse.ArgumentParser) -> None:
    p.add_argument("root")


def _args_video(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", default="episode.mp4")
    p.add_argument("--preset", default="Town05Short")
    p.add_argument("--route", default="0", help="route id or index")
    p.add_argument("--agent", default="expert", help="agent config in agents/ (or a path)")
    p.add_argument("--checkpoint", help="model checkpoint, for learned agents")
    p.add_argument("--weather", help="weather preset (default: the preset's)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-seconds", type=float, help="stop after this much simulated time")
    p.add_argument("--every", type=int, default=1, help="keep every n-th frame")


def _args_compare(p: argparse.ArgumentParser) -> None:
    p.add_argument("--row", required=True, help="the row to test: agent key (agents/<key>.yaml, "
                   "the results files' <key>) or an agent config path")  # fmt: skip
    p.add_argument("--baseline", default="transfuser", help="the row it is compared against")
    p.add_argument("--route-set", default="town05_short", help="route set (routes/<name>.xml)")
    p.add_argument("--results", help="results folder: <DIR>/<row>__<set>.json and seeds/")
    p.add_argument(
        "--row-results", nargs="+", help="the row's results files, one per training seed"
    )
    p.add_argument("--baseline-results", nargs="+", help="the baseline's, in the same seed order")
    p.add_argument("--target", type=float, help="plan: detectable Δ DS wanted (DS points, 80 %% "
                   "power, two-sided α 0.05); the cheapest design meeting it")  # fmt: skip
    p.add_argument("--budget-min", type=float, help="plan: wall-clock minutes; the most sensitive "
                   "design that fits")  # fmt: skip
    p.add_argument("--seconds-per-route", type=float, help="worker seconds per route run (default: "
                   "calibrated from the results given, else docs/benchmarks.md's Zen 4 figure)")  # fmt: skip
    p.add_argument("--workers", type=int, default=2, help="parallel evaluation workers")
    p.add_argument("--train-minutes", type=float, default=0.0,
                   help="plan: minutes to train one seed of both rows (prices seeds)")  # fmt: skip
    p.add_argument("--max-seeds", type=int, default=3, help="plan: most training seeds allowed")
    p.add_argument("--max-reps", type=int, default=3, help="plan: most repetitions allowed")
    p.add_argument("--sd-route", type=float, help="plan: assumed route std of the paired Δ DS")
    p.add_argument("--sd-seed", type=float, help="plan: assumed training-seed std of the Δ DS")
    p.add_argument("--drive", action="store_true", help="drive the planned design into --out, "
                   "then compare (needs --target or --budget-min)")  # fmt: skip
    p.add_argument("--out", help="--drive: results folder to write (resumes)")
    p.add_argument("--checkpoint", nargs="+", help="--drive: the row's best.pt, one per seed")
    p.add_argument("--baseline-checkpoint", nargs="+", help="--drive: the baseline's, one per seed")
    p.add_argument(
        "--profile", default="quick", choices=["quick", "paper"], help="--drive: model size"
    )


def _args_benchmark(p: argparse.ArgumentParser) -> None:
    p.add_argument("--profile", choices=["quick", "paper", "paper-smoke"], default="quick")
    p.add_argument("--workers", type=int, help="collection and evaluation workers (default: the "
                   "profile's; with --executor ray, 0: one per cluster CPU)")  # fmt: skip
    p.add_argument("--plan", action="store_true", help="print each stage's projected time and "
                   "disk from a 1-2 min calibration; trains and writes nothing of the study")  # fmt: skip
    _add_executor_arguments(p)


@dataclass(frozen=True)
class Command:
    """One `cogtf-bench NAME`: ``add_arguments`` adds its arguments to its sub-parser, ``run``
    does the work and returns the exit code."""

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


# A new command is one entry here (in the order `cogtf-bench --help` lists them).
COMMANDS: tuple[Command, ...] = (
    Command("build-towns", "regenerate envs/<Town>/ from the town specs", _args_build_towns,
            _cmd_build_towns),
    Command("build-routes", "regenerate routes/ from the towns", _args_build_routes,
            _cmd_build_routes),
    Command("check-assets", "verify the CARLA data folder's networks and route files (SHA-256)",
            _args_check_assets, _cmd_check_assets),
    Command("convert-carla-routes", "convert a leaderboard route file onto CARLA's SUMO net",
            _args_convert_carla_routes, _cmd_convert_carla_routes),
    Command("convert-carla-scenarios", "place CARLA's scenario trigger points on a converted "
            "route set", _args_convert_carla_scenarios, _cmd_convert_carla_scenarios),
    Command("envs", "list the registered environments", _args_none, _cmd_envs),
    Command("drive", "drive routes with the pure-pursuit follower and print records", _args_drive,
            _cmd_drive),
    Command("bench", "speed benchmarks", _args_bench, _cmd_bench),
    Command("evaluate", "leaderboard evaluation of an agent (resumes from --out)", _args_evaluate,
            _cmd_evaluate),
    Command("train", "train a model row (TransFuser, a variant, AIM, CILRS); resumes", _args_train,
            _cmd_train),
    Command("train-aux", "pre-train the segmentation (ss) or traffic-light (tl) network",
            _args_train_aux, _cmd_train_aux),
    Command("report", "leaderboard tables and HTML report from a results folder", _args_report,
            _cmd_report),
    Command("collect", "record imitation data with the expert (resumes)", _args_collect,
            _cmd_collect),
    Command("verify-data", "check every file of a dataset against its checksum",
            _args_verify_data, _cmd_verify_data),
    Command("video", "write an MP4 of one episode (camera | LiDAR | map)", _args_video,
            _cmd_video),
    Command("compare", "a row against a baseline row: paired Δ with CIs, and the design for a "
            "target detectable difference", _args_compare, _cmd_compare),
    Command("benchmark", "run the study end to end", _args_benchmark, _cmd_benchmark),
)  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of `cogtf-bench`: one sub-command per entry of COMMANDS."""
    parser = argparse.ArgumentParser(prog="cogtf-bench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    parser.add_argument("--debug", action="store_true", help="show tracebacks of input errors")
    sub = parser.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        p = sub.add_parser(command.name, help=command.help)
        command.add_arguments(p)
        p.set_defaults(func=command.run)
    return parser


def _is_input_error(error: BaseException) -> bool:
    """Bad input rather than a bug: the project's config/results/dataset errors, --config JSON,
    and ValueError/FileNotFoundError that cogtf-bench itself raised about its arguments (a
    ValueError from inside a library is a bug and keeps its traceback)."""
    from cogtf_bench.configuration import ConfigError
    from cogtf_bench.data.format import DatasetError
    from cogtf_bench.leaderboard.scoring import ResultsError

    if isinstance(error, ConfigError | ResultsError | DatasetError | json.JSONDecodeError):
        return True
    if not isinstance(error, ValueError | FileNotFoundError) or error.__traceback__ is None:
        return False
    origin = traceback.extract_tb(error.__traceback__)[-1].filename
    return Path(origin).resolve().is_relative_to(Path(__file__).resolve().parent)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `cogtf-bench` console script: input errors print one line
    (``cogtf-bench <command>: ...``) and exit 2; ``--debug`` shows their traceback; SIGINT and
    SIGTERM end the run with one line saying what was kept (exit 130 / 143)."""
    from cogtf_bench.execution.interrupts import interrupted_line, interrupts_raise

    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    try:
        with (
            interrupts_raise()
        ):  # SIGINT / SIGTERM end the run (cogtf_bench/execution/interrupts.py)
            return int(args.func(args) or 0)
    except KeyboardInterrupt as error:
        line, code = interrupted_line(error)
        print(line, file=sys.stderr, flush=True)
        return code
    except Exception as error:
        if args.debug or not _is_input_error(error):
            raise
        text = (
            f"--config is not valid JSON ({error})"
            if isinstance(error, json.JSONDecodeError)
            else error
        )
        print(f"cogtf-bench {args.command}: {text}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
