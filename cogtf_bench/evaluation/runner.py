"""`cogtf-bench evaluate`: an agent over a route set × repetitions, as the CARLA leaderboard 1.0.

Each (route, repetition) is an independent job dispatched by an executor (a local process pool by
default; one SUMO per worker). Repetition r uses traffic seed ``seed + r``. After every finished
route the results file (the leaderboard 1.0 checkpoint JSON, cogtf_bench/leaderboard/scoring.py) is
rewritten atomically, so a rerun resumes from it, skipping what is recorded; a file of another
agent or route selection is refused, never overwritten. A route whose simulation crashes is
recorded as "Failed - Simulation crashed" (an exception of the environment: it could not be
built or reset, or its step raised), one whose agent raises as "Failed - Agent crashed" (both keep
the route completion reached, as the leaderboard), one whose agent cannot be built as
"Failed - Agent couldn't be set up" (R = 0), and the run goes on. As the leaderboard's
``RouteIndexer`` (whose progress does not pass a route whose simulation crashed), a rerun runs
the simulation-crashed routes again and replaces their records; until then the finished entry is
"Finished with missing data". The results file's ``sensors`` is the agent's sensor list in the
leaderboard's icons (:func:`cogtf_bench.driving.agent.sensor_icons`), written by the first route run
that built the agent. Bad input (a learned agent
without a usable checkpoint of its own row, a results file that cannot be resumed) fails before
any route runs, with a :class:`~cogtf_bench.configuration.ConfigError` or
:class:`~cogtf_bench.leaderboard.scoring.ResultsError` naming the fix.

The record index is the leaderboard's ``RouteIndexer`` index: route position * repetitions +
repetition.

Records carry extra fields beside the leaderboard's: ``repetition``, ``seed``, ``weather``,
``agent``, ``inference_ms`` (mean wall time of the agent's ``run_step`` over the steps that ran
its network: ModelAgent runs it every ``inference_every``-th step and repeats its control in
between, so this is the time of one network step; cogtf_bench/episode.py), ``red_lights_per_km``,
and for a learned row ``creeps`` (how often the creep rule pushed the stuck car on).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cogtf_bench.configuration import ConfigError
from cogtf_bench.driving.agent import Agent, sensor_icons, sensors_section
from cogtf_bench.driving.config import AgentSpec, build_agent, load_agent_spec
from cogtf_bench.episode import run_episode
from cogtf_bench.execution.executor import make_executor, threads_per_worker
from cogtf_bench.execution.interrupts import keep_on_interrupt
from cogtf_bench.execution.progress import eta
from cogtf_bench.execution.workers import release_worker_resource, worker_resource
from cogtf_bench.leaderboard import scoring
from cogtf_bench.leaderboard.infractions import RED_LIGHT
from cogtf_bench.planning.route_files import load_route_set

# ModelAgent, this package's driver of the model rows (a user's row may name it as its class).
MODEL_AGENT_CLASS = f"{__package__}.model_agent:ModelAgent"
SENSORS_FIELD = "_sensors"  # a worker's record carries the agent's sensor icons under this key


@dataclass(frozen=True)
class EvaluationJob:
    """One route run of an evaluation."""

    agent: str  # agent config path
    checkpoint: str | None
    profile: str
    env_id: str
    route_set: str
    route_id: str
    index: int  # the record's leaderboard index: route position * repetitions + repetition
    repetition: int
    seed: int
    weather: str
    env_overrides: tuple[tuple[str, Any], ...] = ()
    threads: int = 1  # torch CPU threads of the agent (the machine's cores shared by the workers)
    device: str = "auto"  # a learned agent's network: CUDA when there is a GPU, else the CPU
    max_seconds: float | None = None  # end the route after this much simulated time (smoke runs)
    task: int = 0  # which EvaluationTask of an evaluate_many call it belongs to


def _worker_env_and_agent(job: EvaluationJob):
    """The worker's environment and agent, rebuilt only when the job needs different ones."""
    key = (job.agent, job.checkpoint, job.profile, job.env_id, job.route_set, job.env_overrides)
    return worker_resource(key, lambda: _build_env_and_agent(job), lambda held: held[0].close())


class EnvironmentBuildError(Exception):
    """The environment of a job could not be built (its ``__cause__``); the agent was."""


def _build_env_and_agent(job: EvaluationJob):
    import gymnasium

    import cogtf_bench  # noqa: F401  (registers the ids in a spawned worker)

    spec = load_agent_spec(job.agent)
    agent = build_row_agent(spec, checkpoint=job.checkpoint, profile=job.profile, threads=job.threads,
                        device=job.device)  # fmt: skip
    overrides = {
        "route_set": job.route_set,
        "sensors": sensors_section(agent),  # + the TL view for a row whose detector reads it
        **dict(job.env_overrides),
    }
    try:  # through the registry, so every backend (SUMO towns, highway-env) builds the same way
        env = gymnasium.make(job.env_id, config=overrides).unwrapped
    except Exception as error:
        raise EnvironmentBuildError() from error
    return env, agent, spec


def close_worker() -> None:
    """Release the worker's environment (its SUMO) and agent."""
    release_worker_resource()


def evaluate_route(job: EvaluationJob) -> dict[str, Any]:
    """Run one job; always returns a record (crashes are recorded, not raised)."""
    try:
        env, agent, spec = _worker_env_and_agent(job)
    except EnvironmentBuildError as error:  # the environment's failure, not the agent's
        cause = error.__cause__
        return _failed_record(
            job, scoring.STATUS_SIMULATION_CRASHED, f"{type(cause).__name__}: {cause}"
        )
    except Exception as error:  # the agent could not be built
        return _failed_record(job, scoring.STATUS_AGENT_SETUP, f"{type(error).__name__}: {error}")
    wall = time.perf_counter()
    try:
        result = run_episode(env, agent, job.route_id, job.seed, weather=job.weather,
                             max_seconds=job.max_seconds, catch_agent_errors=True)  # fmt: skip
    except Exception as error:  # the reset: the simulation could not start the route
        close_worker()
        return _failed_record(
            job, scoring.STATUS_SIMULATION_CRASHED, f"{type(error).__name__}: {error}"
        )
    if result.agent_crashed or result.simulation_crashed:
        close_worker()  # a crashed agent or world may have left the env mid-episode: start clean
    record = dict(result.record)
    record.update(_extras(job, spec.name if spec else job.agent))
    record["index"] = job.index
    record["inference_ms"] = result.inference_ms
    if hasattr(agent, "creeps"):  # ModelAgent's creep rule (cogtf_bench/control/creep.py)
        record["creeps"] = agent.creeps
    record["meta"]["duration_system"] = time.perf_counter() - wall
    km = scoring.record_distance_km(record)
    record["red_lights_per_km"] = len(record["infractions"][RED_LIGHT]) / km if km > 0 else 0.0
    if result.error:
        record["error"] = result.error
    record[SENSORS_FIELD] = sensor_icons(agent)  # taken out of the record by the main process
    return record


def _extras(job: EvaluationJob, agent_name: str) -> dict[str, Any]:
    return {"repetition": job.repetition, "seed": job.seed, "weather": job.weather, "agent": agent_name,
            "route_set": job.route_set}  # fmt: skip


def _failed_record(job: EvaluationJob, status: str, message: str) -> dict[str, Any]:
    route = next(r for r in load_route_set(job.route_set) if r.id == job.route_id)
    length = scoring.keypoint_route_length(route.keypoints)
    record = scoring.crashed_record(
        route_id=job.route_id, index=job.index, route_length=length, status=status
    )
    try:
        name = load_agent_spec(job.agent).name
    except ConfigError:
        name = job.agent
    record.update(_extras(job, name))  # the name a resumed run compares with
    record["inference_ms"] = 0.0
    record["red_lights_per_km"] = 0.0
    record["error"] = message
    return record


def lost_worker_record(job: EvaluationJob, message: str) -> dict[str, Any]:
    """The record of a job whose worker process died under it twice (executor on_lost)."""
    return _failed_record(job, scoring.STATUS_SIMULATION_CRASHED, message)


def plan_evaluation(
    spec: AgentSpec,
    env_id: str,
    route_set: str,
    repetitions: int,
    seed: int,
    weather: str,
    checkpoint: str | None,
    profile: str,
    routes: list[str] | None = None,
    env_overrides: dict[str, Any] | None = None,
) -> list[EvaluationJob]:
    """The jobs of an evaluation (routes in file order, then repetitions)."""
    all_ids = [route.id for route in load_route_set(route_set)]
    if routes is not None:
        unknown = [r for r in routes if r not in all_ids]
        if unknown:
            raise ValueError(
                f"routes {unknown} are not in {route_set}; valid ids: {', '.join(all_ids)}"
            )
    chosen = [r for r in all_ids if routes is None or r in routes]
    overrides = tuple(sorted((env_overrides or {}).items()))
    return [
        EvaluationJob(str(spec.path), checkpoint, profile, env_id, route_set, route_id,
                      position * repetitions + repetition, repetition, seed + repetition, weather, overrides)
        for repetition in range(repetitions)
        for position, route_id in enumerate(chosen)
    ]  # fmt: skip


def build_row_agent(spec: AgentSpec, **context: Any) -> Agent:
    """:func:`cogtf_bench.driving.config.build_agent`, with the model rows' driver registered
    first (torch is imported only for a model row)."""
    if not spec.class_path:
        import cogtf_bench.evaluation.model_agent  # noqa: F401  (registers ModelAgent)
    return build_agent(spec, **context)


def check_checkpoint(spec: AgentSpec, checkpoint: str | None) -> None:
    """A learned agent's checkpoint must exist, load, and be of the agent's own row (same
    architecture and Cognitive TransFuser knobs); raises :class:`ConfigError` naming the fix."""
    if not spec.is_model and spec.class_path != MODEL_AGENT_CLASS:
        return
    from cogtf_bench.evaluation.model_agent import checkpoint_row_problem, load_checkpoint

    train = f"train one with `cogtf-bench train {spec.key}`"
    if checkpoint is None:
        raise ConfigError(
            f"{spec.key} is a learned agent: pass --checkpoint runs/<profile>/{spec.key}/best.pt "
            f"({train})"
        )
    state = load_checkpoint(checkpoint)
    problem = checkpoint_row_problem(state, spec.path)
    if problem:
        raise ConfigError(
            f"checkpoint {checkpoint} is not a {spec.key} checkpoint ({problem}); pass the "
            f"checkpoint of {spec.key} or {train}"
        )


def _resumable_results(
    out: Path, spec: AgentSpec, route_set: str, jobs: list[EvaluationJob]
) -> dict:
    """The results to resume from ``out`` (fresh ones when it does not exist), their records
    re-indexed to this plan; a file that is unreadable, or holds another agent's runs or runs
    outside this plan, raises :class:`scoring.ResultsError` (it is never overwritten)."""
    if not out.exists():
        return scoring.empty_results(len(jobs))
    fix = "pass another --out, or delete the file to start over"
    try:
        results = scoring.load_results(out)
    except scoring.ResultsError as error:
        raise scoring.ResultsError(f"{error}; {fix}") from None
    index = {(job.route_id, job.repetition): job.index for job in jobs}
    for record in results["_checkpoint"]["records"]:
        agent, where = record.get("agent"), record.get("route_set")
        if agent != spec.name or where != route_set:
            raise scoring.ResultsError(
                f"{out} holds runs of {agent!r} on {where!r}, not of {spec.name!r} on "
                f"{route_set!r}; {fix}"
            )
        key = (record["route_id"], record.get("repetition", 0))
        if key not in index:
            raise scoring.ResultsError(
                f"{out} holds route {key[0]} repetition {key[1]}, which this evaluation does "
                f"not plan (other --routes or --repetitions); {fix}"
            )
        record["index"] = index[key]
    results["_checkpoint"]["progress"][1] = len(jobs)
    return results  # fmt: skip


@dataclass(frozen=True)
class EvaluationTask:
    """One results file to produce: an agent on a route set (see :func:`evaluate`)."""

    agent: str | Path
    out: Path
    env_id: str = "CogTF-Town05Short-v0"
    route_set: str | None = None
    repetitions: int = 1
    seed: int = 0
    weather: str = "ClearNoon"
    checkpoint: str | None = None
    routes: list[str] | None = None
    env_overrides: dict[str, Any] | None = None
    max_seconds: float | None = None  # truncate every route at this simulated time (None: whole)


def evaluate(
    agent: str | Path,
    out: Path,
    env_id: str = "CogTF-Town05Short-v0",
    route_set: str | None = None,
    repetitions: int = 1,
    seed: int = 0,
    weather: str = "ClearNoon",
    checkpoint: str | None = None,
    profile: str = "quick",
    workers: int = 1,
    routes: list[str] | None = None,
    env_overrides: dict[str, Any] | None = None,
    log=print,
    executor: str = "local",
    address: str | None = None,
) -> dict[str, Any]:
    """Evaluate ``agent`` and write/resume the results file ``out``; returns the results."""
    task = EvaluationTask(agent, Path(out), env_id, route_set, repetitions, seed, weather, checkpoint, routes,
                          env_overrides)  # fmt: skip
    return evaluate_many([task], profile, workers, log, executor, address)[0]


def evaluate_many(
    tasks: list[EvaluationTask],
    profile: str = "quick",
    workers: int = 1,
    log=print,
    executor: str = "local",
    address: str | None = None,
) -> list[dict[str, Any]]:
    """Evaluate several (agent, route set) pairs with one pool of workers, so that every worker
    stays busy across agents; each task's results file is written and resumed on its own.
    ``executor``, ``address``: where the route runs go (cogtf_bench/execution/executor.py)."""
    from cogtf_bench.environments.carla_towns import carla_preset_route_set, is_carla_env_id
    from cogtf_bench.environments.config import make_env_config
    from cogtf_bench.highway import default_route_set, is_highway_env_id

    states = []
    pending: list[EvaluationJob] = []
    for number, task in enumerate(tasks):
        spec = load_agent_spec(task.agent)
        route_set = task.route_set
        if route_set is None:
            preset = task.env_id.removeprefix("CogTF-").removesuffix("-v0")
            if is_carla_env_id(task.env_id):  # the converted set in the CARLA data folder
                route_set = carla_preset_route_set(task.env_id)
            else:
                route_set = (
                    default_route_set(task.env_id)
                    if is_highway_env_id(task.env_id)
                    else make_env_config(preset).route_set
                )
        jobs = plan_evaluation(spec, task.env_id, route_set, task.repetitions, task.seed, task.weather,
                               task.checkpoint, profile, task.routes, task.env_overrides)  # fmt: skip
        check_checkpoint(spec, task.checkpoint)
        out = Path(task.out)
        results = _resumable_results(out, spec, route_set, jobs)
        done = {
            (r["route_id"], r.get("repetition", 0))
            for r in results["_checkpoint"]["records"]
            if r["status"] != scoring.STATUS_SIMULATION_CRASHED  # run again, as the leaderboard
        }
        todo = [job for job in jobs if (job.route_id, job.repetition) not in done]
        log(
            f"evaluate {spec.name} on {route_set}: {len(jobs)} route runs, {len(jobs) - len(todo)} already in {out}"
        )
        pending.extend(dataclasses.replace(job, task=number, max_seconds=task.max_seconds)
                       for job in todo)  # fmt: skip
        states.append((spec, out, results, len(jobs)))
    # Jobs of one agent stay together, so a worker mostly reuses its environment and model.
    workers = min(workers, max(len(pending), 1))
    # A Ray actor holds one CPU of its node: one thread each (the local pool shares this machine).
    threads = threads_per_worker(workers) if executor == "local" else 1
    pending = [dataclasses.replace(job, threads=threads) for job in pending]
    pool = make_executor(workers, executor, address)
    start = time.perf_counter()
    runs = pool.map_unordered(evaluate_route, pending, on_lost=lost_worker_record)
    with keep_on_interrupt(lambda: _kept(states)):
        try:
            for done, (job, record) in enumerate(runs, start=1):
                spec, out, results, _ = states[job.task]
                sensors = record.pop(SENSORS_FIELD, None)
                if sensors is not None and not results.get("sensors"):
                    results["sensors"] = sensors  # save_sensors: the first agent built sets it
                scoring.merge_record(results, record)
                scoring.save_results(out, results)
                s = record["scores"]
                log(f"  [{done}/{len(pending)}] {spec.key} route {job.route_id} rep {job.repetition}: "
                    f"{record['status']:40s} DS {s['score_composed']:6.2f} RC {s['score_route']:6.2f} "
                    f"IP {s['score_penalty']:.3f} ({eta(done, len(pending), time.perf_counter() - start)})")  # fmt: skip
        finally:
            pool.close()  # after an interrupt: terminates the workers first
            close_worker()
    finished = []
    for _, out, results, total in states:
        if len(results["_checkpoint"]["records"]) >= total:
            results = scoring.build_results(
                results["_checkpoint"]["records"], total, results.get("sensors", [])
            )
            scoring.save_results(out, results)
        finished.append(results)
    return finished


def _kept(states) -> str:
    kept = sum(len(results["_checkpoint"]["records"]) for _, _, results, _ in states)
    total = sum(total for *_, total in states)
    files = ", ".join(str(out) for _, out, _, _ in states[:3]) + (" ..." if len(states) > 3 else "")
    return f"kept {kept} of {total} route runs in {files}"
