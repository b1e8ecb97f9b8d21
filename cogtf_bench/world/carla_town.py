"""A CARLA town as a town folder: CARLA's net from the user's data folder, with what the net lacks
generated around its real roads, written to a cache folder outside the repository.

:func:`build_carla_town` makes ``<cache>/<Town>-<key>/Carla<Town>/`` holding what a town folder of
docs/town_format.md holds for the environment:

- ``Carla<Town>.net.xml``: the verified CARLA net (:func:`~cogtf_bench.world.carla_assets.carla_net_path`)
  re-run through netconvert with sidewalks, crossings and walking areas guessed
  (:data:`NETCONVERT_OPTIONS`; the Scenic nets hold driving lanes only) and every traffic-light
  program replaced by CARLA's default cycle (:func:`carla_tls_program`);
- ``layout.json``: buildings, walls, poles, signs, trees, parked cars and light heads from
  :func:`cogtf_bench.world.layout.generate_layout` on the real edges, seeded by ``seed``;
- ``town.json``: the source net's SHA-256, the seed, and each junction's controllers (approaches).

The folder is a pure function of (source net, seed, :data:`BUILD_VERSION`): ``key`` hashes them,
an existing complete folder is reused, and a new one is built under a temporary name and renamed
into place (nothing half-written is ever read). The cache root is ``--carla-data``'s folder
``cogtf_towns/`` unless named. Nothing here is committed: it is derived from fetched data.

World frame: the SUMO net's (x east, y north, metres); netconvert keeps the net's coordinates
(``--offset.disable-normalization``), so the leaderboard routes converted with the net's
``netOffset`` (cogtf_bench/planning/carla_routes.py) stay valid.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from cogtf_bench.atomic_files import write_json_atomic
from cogtf_bench.world.carla_assets import carla_data_dir, carla_net_path
from cogtf_bench.world.carla_lights import (
    JunctionCycle,
    carla_tls_program,
    junction_cycles,
    order_approaches,
)
from cogtf_bench.world.layout import build_layout
from cogtf_bench.world.light_phases import program_phase_at
from cogtf_bench.world.sumo_install import sumo_binary, sumo_subprocess_env
from cogtf_bench.world.town_spec import LayoutSpec, TownSpec, TrafficSpec

TOWN_PREFIX = "Carla"  # the folder of Town05 is CarlaTown05 (the converted routes' town)
BUILD_VERSION = 1  # bump when the generated files change for the same inputs
CACHE_FOLDER = "cogtf_towns"
TOWN_FORMAT = "cogtf-carla-town/1"
# CARLA's defaults for Town05 in the leaderboard runs TransFuser used (120 vehicles); pedestrians
# as the speed target.
CARLA_TRAFFIC = TrafficSpec(vehicles=120, pedestrians=60)
NETCONVERT_OPTIONS = (
    "--offset.disable-normalization",
    "--no-turnarounds.except-deadend",  # as the source nets were made
    "--sidewalks.guess",
    "--sidewalks.guess.min-speed", "0",  # every road of a town gets one (CARLA's towns have them)
    "--sidewalks.guess.max-speed", "30",
    "--crossings.guess",
    "--walkingareas",
    "--no-warnings",
)  # fmt: skip


def carla_town_spec(town: str, seed: int) -> TownSpec:
    """The spec the layout generator reads for a CARLA town (name, seed, default densities)."""
    return TownSpec(name=town, description=f"CARLA {town} (real net)", role="evaluation",
                    seed=seed, layout=LayoutSpec(), traffic=CARLA_TRAFFIC)  # fmt: skip


def _approaches(tl: ET.Element, connections: list[ET.Element], junction_xy) -> list[list[int]]:
    """Link indices of each vehicle approach (incoming edge) of one tlLogic, in
    :func:`~cogtf_bench.world.carla_lights.order_approaches`'s fixed order."""
    by_edge: dict[str, set[int]] = {}
    for conn in connections:
        if conn.get("tl") != tl.get("id") or conn.get("from", "").startswith(":"):
            continue
        by_edge.setdefault(conn.get("from"), set()).add(int(conn.get("linkIndex")))
    return order_approaches(by_edge, junction_xy)


def _edge_approach_vectors(root: ET.Element) -> dict[str, tuple[float, float]]:
    """Per normal edge: the vector from its end (the junction) back along its last lane segment."""
    vectors = {}
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        lane = edge.find("lane")
        points = [tuple(map(float, p.split(","))) for p in lane.get("shape").split()]
        (x0, y0), (x1, y1) = points[-2][:2], points[-1][:2]
        vectors[edge.get("id")] = (x0 - x1, y0 - y1)
    return vectors


def rewrite_tls_programs(net_path: Path) -> dict[str, int]:
    """Replace every tlLogic's phases in ``net_path`` by CARLA's cycle (in place); returns each
    traffic light's number of controllers (approaches)."""
    tree = ET.parse(net_path)
    root = tree.getroot()
    connections = list(root.iter("connection"))
    vectors = _edge_approach_vectors(root)
    controllers = {}
    for tl in root.iter("tlLogic"):
        links = len(tl.find("phase").get("state"))
        approaches = _approaches(tl, connections, vectors)
        for phase in list(tl.findall("phase")):
            tl.remove(phase)
        for duration, state in carla_tls_program(approaches, links):
            ET.SubElement(tl, "phase", {"duration": f"{duration:g}", "state": state})
        tl.set("offset", "0")
        tl.set("type", "static")
        controllers[tl.get("id")] = len(approaches)
    ET.indent(tree, space="    ")
    tree.write(net_path, encoding="UTF-8", xml_declaration=True)
    return controllers


def town_key(source_sha256: str, seed: int) -> str:
    """The cache key of a built town (hex, 16 characters)."""
    text = f"{source_sha256}:{seed}:{BUILD_VERSION}:{' '.join(NETCONVERT_OPTIONS)}"
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _build_into(folder: Path, town: str, source: Path, seed: int, sha: str) -> None:
    folder.mkdir(parents=True)
    net = folder / f"{folder.name}.net.xml"
    command = [sumo_binary("netconvert"), "-s", str(source), *NETCONVERT_OPTIONS, "-o", str(net)]
    done = subprocess.run(command, capture_output=True, text=True, env=sumo_subprocess_env())
    if done.returncode != 0:
        raise RuntimeError(f"netconvert failed on {source}: {done.stderr.strip()[-400:]}")
    # netconvert writes its date and paths into a header comment: drop it for stable bytes.
    text = net.read_text(encoding="utf-8")
    start, end = text.find("<!--"), text.find("-->")
    if 0 <= start < end:
        net.write_text(text[:start] + text[end + 3 :].lstrip("\n"), encoding="utf-8")
    controllers = rewrite_tls_programs(net)
    spec = carla_town_spec(folder.name, seed)
    build_layout(spec, net, folder / "layout.json")
    write_json_atomic(folder / "town.json", {
        "format": TOWN_FORMAT, "town": town, "seed": seed, "source_sha256": sha,
        "build_version": BUILD_VERSION, "netconvert": list(NETCONVERT_OPTIONS),
        "controllers": controllers,
        "traffic": {"vehicles": spec.traffic.vehicles, "pedestrians": spec.traffic.pedestrians},
    })  # fmt: skip


def build_carla_town(
    town: str,
    data: str | os.PathLike | None = None,
    seed: int = 5,
    cache: str | os.PathLike | None = None,
    manifest: str | os.PathLike | None = None,
) -> Path:
    """The town root holding ``Carla<Town>/`` for CARLA town ``town`` (built if absent).

    ``data``: the CARLA data folder (else ``$COGTF_CARLA_DATA``; AssetError, one line, when
    neither is there or the net fails its checksum). ``seed``: the layout's seed. ``cache``: where
    built towns go (default ``<data>/cogtf_towns``).
    """
    source = carla_net_path(town, data, manifest)
    sha = hashlib.sha256(source.read_bytes()).hexdigest()
    root = Path(cache) if cache is not None else carla_data_dir(data) / CACHE_FOLDER
    final = root / f"{town}-{town_key(sha, seed)}"
    name = TOWN_PREFIX + town
    if (final / name / "town.json").is_file():
        return final
    root.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{town}-", dir=root))
    try:
        _build_into(staging / name, town, source, seed, sha)
        try:
            os.replace(staging, final)
        except OSError:  # another process finished the same build first: keep its folder
            if not (final / name / "town.json").is_file():
                raise
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return final


def load_controllers(town_dir: Path) -> dict[str, int]:
    """Each traffic light's number of controllers, from a built town's town.json."""
    return json.loads((town_dir / "town.json").read_text(encoding="utf-8"))["controllers"]


def phase_at(cycle: JunctionCycle, time: float) -> tuple[int, float]:
    """(SUMO phase index, seconds left in it) of :func:`carla_tls_program`'s phases at ``time``."""
    durations = (cycle.green, cycle.yellow, cycle.red) * cycle.controllers
    return program_phase_at(durations, time + cycle.offset)


def apply_seeded_offsets(api, controllers: dict[str, int], seed: int, time: float) -> None:
    """Put every traffic light of a running SUMO (``api``: libsumo or a TraCI connection) at the
    phase its seeded CARLA cycle has at sim ``time`` (s)."""
    for tls_id, cycle in junction_cycles(seed, controllers).items():
        index, left = phase_at(cycle, time)
        api.trafficlight.setPhase(tls_id, index)
        api.trafficlight.setPhaseDuration(tls_id, left)
