"""`cogtf-bench train --nproc N`: the same command again under ``torchrun`` (DDP).

The loop (cogtf_bench/training/loop.py) joins the process group when ``WORLD_SIZE`` > 1: gloo on
the CPU, nccl on GPUs; each process trains on its DistributedSampler shard at the configured batch
size, so the global batch is N × ``batch_size``, and only rank 0 validates and writes files.
``--nproc N`` runs ``python -m torch.distributed.run --standalone --nproc-per-node N -m
cogtf_bench.cli <the same arguments>``; on several machines run that ``torchrun`` line yourself
with ``--nnodes`` and a rendezvous endpoint instead of ``--standalone`` (docs/cluster.md).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
from collections.abc import Callable
from pathlib import Path

from cogtf_bench.configuration import ConfigError
from cogtf_bench.execution.interrupts import keep_on_interrupt
from cogtf_bench.training.loop import training_kept


def torchrun_command(nproc: int, argv: list[str]) -> list[str]:
    """The torchrun line that runs ``cogtf-bench <argv>`` (less ``--nproc``) in ``nproc`` local
    processes."""
    args, skip = [], False
    for arg in argv:  # torchrun's own parser would take --nproc for its --nproc-per-node
        if skip or arg.startswith("--nproc="):
            skip = False
            continue
        if arg == "--nproc":
            skip = True
            continue
        args.append(arg)
    return [sys.executable, "-m", "torch.distributed.run", "--standalone",
            f"--nproc-per-node={nproc}", "-m", "cogtf_bench.cli", *args]  # fmt: skip


def rank_zero_log(log: Callable[..., None] = print) -> Callable[..., None]:
    """``log`` in the process of rank 0 (or without torchrun), a no-op in the other ranks."""
    return log if int(os.environ.get("RANK", "0")) == 0 else (lambda *_, **__: None)


def launch_if_asked(nproc: int, argv: list[str], out_dir: Path) -> int | None:
    """Run the command under torchrun when ``nproc`` > 1 and this is not already a torchrun
    worker; returns torchrun's exit status, or None when this process should train itself."""
    if nproc < 1:
        raise ConfigError(f"--nproc must be >= 1, got {nproc}; use 1 for one process")
    if nproc == 1 or int(os.environ.get("WORLD_SIZE", "1")) > 1:
        return None
    env = dict(os.environ, PYTHONUNBUFFERED="1")  # progress lines arrive as they are printed
    # Each process gets its share of the cores (gloo's all-reduce waits on the slowest).
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    env.setdefault("OMP_NUM_THREADS", str(max(1, (cores or 1) // nproc)))
    # A session of its own: a terminal's Ctrl-C reaches this process only, which stops torchrun
    # with one SIGTERM (a second signal while torchrun stops its ranks aborts that wait).
    process = subprocess.Popen(torchrun_command(nproc, argv), env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, start_new_session=True)  # fmt: skip
    relay = _Relay(process.stdout)
    with keep_on_interrupt(lambda: training_kept(out_dir)):
        try:
            code = process.wait()
            relay.join()
            return code
        except KeyboardInterrupt:
            relay.quiet = True  # torchrun's and the ranks' own reports of the signal
            process.send_signal(signal.SIGTERM)  # torchrun passes it on to every rank
            try:
                process.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
            raise


class _Relay(threading.Thread):
    """Copies torchrun's output (its ranks' included) to this process's stdout until quiet."""

    def __init__(self, stream) -> None:
        super().__init__(daemon=True)
        self.stream, self.quiet = stream, False
        self.start()

    def run(self) -> None:
        for line in self.stream:
            if not self.quiet:
                sys.stdout.write(line)
                sys.stdout.flush()
