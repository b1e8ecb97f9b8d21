"""Command-line glue of `cogtf-bench bench throughput | gpu | learning` (kept out of cli.py so the
three benches add one hunk there)."""

from __future__ import annotations

import argparse
import json


def add_learning_bench_arguments(p: argparse.ArgumentParser) -> None:
    """Options of the three benches (``--profile``, ``--threads``, ``--steps`` are shared)."""
    p.add_argument("--data", default="data/quick", help="throughput, learning: a collection")
    p.add_argument("--samples", type=int, default=256,
                   help="throughput: training samples per candidate and round")  # fmt: skip
    p.add_argument("--rounds", type=int, default=3, help="throughput: interleaved rounds")
    p.add_argument("--compile", action="store_true", help="throughput: also torch.compile")
    p.add_argument("--seconds", type=float, default=20.0,
                   help="throughput: simulated s per closed-loop drive")  # fmt: skip
    p.add_argument("--no-closed-loop", action="store_true", help="throughput: training only")
    p.add_argument("--out", default="runs/learning_curve", help="learning: output folder")
    p.add_argument("--checkpoints", default="19200,57600,115200,230400",
                   help="learning: training samples at each checkpoint (comma-separated)")  # fmt: skip
    p.add_argument("--chunk", type=int, default=3200, help="learning: samples per fit epoch")
    p.add_argument(
        "--short-routes", default=None, help="learning: ids (default: all 32; none: skip)"
    )
    p.add_argument(
        "--long-routes", default=None, help="learning: ids (default: all 10; none: skip)"
    )
    p.add_argument("--workers", type=int, default=2, help="learning: evaluation workers")
    p.add_argument("--plot", default=None,
                   help="learning: plot (default: <out>/learning_curve.png)")  # fmt: skip
    p.add_argument("--image-init", default=None,
                   help="learning: the pre-trained image encoder every checkpoint starts from "
                        "(runs/<profile>/aux/image_encoder/image_encoder.pt; default: from scratch)")  # fmt: skip
    p.add_argument("--train-overrides", default="{}",
                   help='learning: TrainingConfig fields as JSON, e.g. \'{"batch_size": 32}\'')  # fmt: skip


def run_learning_bench(args: argparse.Namespace) -> int:
    if args.what == "throughput":
        from cogtf_bench.benchmarks import throughput_bench as tb

        print(f"cogtf-bench bench throughput --data {args.data} --profile {args.profile} "
              f"--samples {args.samples} --rounds {args.rounds} --threads {args.threads}")  # fmt: skip
        rows, cache_s = tb.run_train_throughput(args.data, profile=args.profile,
                                                samples=args.samples, rounds=args.rounds,
                                                threads=args.threads or 2,
                                                with_compile=args.compile)  # fmt: skip
        lines = [f"training samples/s (one-off decode into memory: {cache_s:.1f} s)"]
        lines += tb.report_lines(rows)
        if not args.no_closed_loop:
            loop = tb.run_closed_loop_throughput(args.profile, args.seconds, args.rounds,
                                                 args.threads or 2)  # fmt: skip
            lines += ["closed loop, TransFuser on a Town05 Long route"] + tb.closed_loop_lines(loop)
        print("\n".join(lines))
        return 0
    if args.what == "gpu":
        from cogtf_bench.benchmarks.gpu_bench import run_gpu_bench

        print("cogtf-bench bench gpu")
        print("\n".join(run_gpu_bench().lines()))
        return 0
    from cogtf_bench.benchmarks.learning_curve import run_learning_curve

    def ids(text):
        if text is None:
            return None
        return [] if text == "none" else [s.strip() for s in text.split(",") if s.strip()]

    rows = run_learning_curve(
        args.data, args.out, [int(s) for s in args.checkpoints.split(",")], args.chunk,
        profile=args.profile, workers=args.workers,
        routes={"town05_short": ids(args.short_routes), "town05_long": ids(args.long_routes)},
        overrides=json.loads(args.train_overrides), plot=args.plot or f"{args.out}/learning_curve.png", image_init=args.image_init,
    )  # fmt: skip
    for row in rows:
        print(", ".join(f"{k} {v:.2f}" if isinstance(v, float) else f"{k} {v}"
                        for k, v in row.items() if k != "checkpoint"))  # fmt: skip
    return 0
