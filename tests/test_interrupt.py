"""Ctrl-C on a real `cogtf-bench collect --workers 2` / `evaluate --workers 2`: every process of
the run ends within 10 s, one line says what was kept, the exit status is 130, nothing is
half-written, and the next run resumes to a complete, clean result."""

import json
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from cogtf_bench.data.collection import collect, load_collection_profile
from cogtf_bench.data.format import read_manifest, verify_dataset
from cogtf_bench.leaderboard import scoring

REPO = Path(__file__).resolve().parents[1]
PROFILES = """
tiny:
  route_sets:
    - {town: Town01, route_set: town01_tiny, routes: 6}
  weathers: [ClearNoon]
  traffic: {vehicles: 5, pedestrians: 0}
"""


def _start(args: list[str]) -> tuple[subprocess.Popen, queue.Queue]:
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    # A session of its own: killpg then does what a terminal's Ctrl-C does (the whole group).
    process = subprocess.Popen(
        [sys.executable, "-m", "cogtf_bench.cli", *args], cwd=REPO, env=env, text=True,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True,
    )  # fmt: skip
    lines: queue.Queue = queue.Queue()

    def pump() -> None:
        for line in process.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=pump, daemon=True).start()
    return process, lines


def _wait_for(lines: queue.Queue, marker: str, seen: list[str], timeout: float = 240.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            line = lines.get(timeout=1.0)
        except queue.Empty:
            continue
        if line is None:
            break
        seen.append(line)
        if marker in line:
            return
    pytest.fail(f"{marker!r} never appeared; output:\n{''.join(seen)}")


def _interrupt(
    process: subprocess.Popen, lines: queue.Queue, seen: list[str], signum: int = signal.SIGINT
) -> float:
    """Ctrl-C to the whole process group (SIGTERM: to the parent alone, as `kill PID` does);
    returns the seconds until the parent exited."""
    start = time.monotonic()
    if signum == signal.SIGINT:
        os.killpg(process.pid, signum)
    else:
        process.send_signal(signum)
    try:
        process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        pytest.fail("the run did not exit within 10 s of SIGINT")
    elapsed = time.monotonic() - start
    while (line := lines.get(timeout=5)) is not None:
        seen.append(line)
    time.sleep(1.0)  # the workers: terminated before the parent exits; give the kernel a moment
    assert _alive_in_group(process.pid) == [], "a worker of the run is still running"
    return elapsed


def _alive_in_group(pgid: int) -> list[str]:
    """Processes of the group that still run (zombies, already dead, are left to their reaper)."""
    listing = subprocess.run(
        ["ps", "-e", "-o", "pgid=,stat=,args="], capture_output=True, text=True
    )
    rows = [line.split(None, 2) for line in listing.stdout.splitlines()]
    return [
        row[2]
        for row in rows
        if len(row) == 3 and row[0] == str(pgid) and not row[1].startswith("Z")
    ]


def _check_interrupted_output(seen: list[str], name: str = "SIGINT") -> None:
    text = "".join(seen)
    assert "Traceback" not in text, text
    said = [line for line in seen if line.startswith(f"interrupted by {name}: kept ")]
    assert len(said) == 1, text
    assert said[0].rstrip().endswith("rerun the same command to resume")


@pytest.mark.slow
def test_sigint_stops_collect_with_two_workers_and_the_rerun_resumes(tmp_path):
    profiles = tmp_path / "profiles.yaml"
    profiles.write_text(PROFILES)
    root = tmp_path / "data"
    process, lines = _start(["collect", "--profiles", str(profiles), "--profile", "tiny",
                             "--out", str(root), "--workers", "2"])  # fmt: skip
    seen: list[str] = []
    _wait_for(lines, "[1/6]", seen)
    assert any(line.startswith("collect tiny: 6 route runs") for line in seen), seen  # its name
    elapsed = _interrupt(process, lines, seen)
    assert process.returncode == 130
    assert elapsed < 10.0
    _check_interrupted_output(seen)
    assert not list(root.glob("*/*.tmp-*")), "a half-written run folder was left"
    kept = read_manifest(root)["runs"]
    assert 1 <= len(kept) < 6
    assert verify_dataset(root) == []
    logged: list[str] = []
    manifest = collect(
        load_collection_profile("tiny", profiles), root, workers=2, log=logged.append
    )
    assert f"{len(kept)} already complete" in logged[0]
    assert len(manifest["runs"]) == 6
    assert verify_dataset(root) == []


@pytest.mark.slow
@pytest.mark.parametrize(
    "signum, executor",
    [(signal.SIGINT, "local"), (signal.SIGTERM, "ray")],
    ids=["SIGINT-local", "SIGTERM-ray"],
)
def test_interrupt_stops_evaluate_with_two_workers_and_the_rerun_resumes(
    tmp_path, signum, executor
):
    if executor == "ray":
        pytest.importorskip("ray", reason="the cluster extra")
    out = tmp_path / "expert.json"
    args = ["evaluate", "--agent", "expert", "--routes", "0,1,2,3", "--workers", "2",
            "--config", json.dumps({"traffic": {"vehicles": 10, "pedestrians": 5}}), "--out", str(out),
            "--executor", executor]  # fmt: skip
    process, lines = _start(args)
    seen: list[str] = []
    _wait_for(lines, "[1/4]", seen)
    elapsed = _interrupt(process, lines, seen, signum)
    assert process.returncode == 128 + signum, "".join(seen)
    assert elapsed < 10.0
    _check_interrupted_output(seen, signal.Signals(signum).name)
    assert [p.name for p in tmp_path.iterdir()] == ["expert.json"]  # no temporary file left
    records = scoring.load_results(out)["_checkpoint"]["records"]
    assert 1 <= len(records) < 4
    process, lines = _start(args)
    seen = []
    _wait_for(lines, f"{len(records)} already in", seen)
    assert process.wait(timeout=300) == 0, "".join(seen)
    results = scoring.load_results(out)
    assert sorted(r["route_id"] for r in results["_checkpoint"]["records"]) == ["0", "1", "2", "3"]
    assert results["_checkpoint"]["global_record"]
