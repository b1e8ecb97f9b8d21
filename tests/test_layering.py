"""The import contract: lower layers never import higher ones (docs/design.md §2).

Every ``import cogtf_bench...`` and ``from cogtf_bench... import`` in the package, at module
level or inside a function, is read with :mod:`ast`; a module may import its own package and
any group of a lower layer, nothing else.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "cogtf_bench"

# Lowest first. A group is a top-level module or subpackage of cogtf_bench, or a module of a
# subpackage whose modules keep their own layers (SPLIT: environments.core, ...; their
# __init__ imports nothing, so importing the package itself sits with the foundations). Groups
# in one layer do not import each other.
SPLIT = ("environments", "driving", "execution", "leaderboard")
LAYERS: list[tuple[str, ...]] = [
    (
        "resources",
        "atomic_files",
        "geometry",
        "labels",
        "execution.interrupts",
        "execution.progress",
        "leaderboard.infractions",
        "moved",
        *SPLIT,
    ),  # fmt: skip
    ("configuration", "execution.workers"),
    ("world", "driving.agent_files"),
    ("planning",),
    ("sensors", "leaderboard.scoring"),
    ("leaderboard.criteria",),
    ("execution.ray_executor",),
    ("environments.config", "driving.agent", "models", "execution.executor"),
    ("environments.core",),
    ("environments.sumo", "highway"),
    (
        "environments.registration",
        "control",
        "driving.config",
        "driving.sb3",
        "environments.carla_towns",
    ),  # fmt: skip
    ("episode", "environments.vector"),
    ("expert",),
    ("data",),
    ("training",),
    ("evaluation", "report"),
    ("video", "benchmarks"),
    ("cli",),
    ("__init__",),
]
RANK = {group: rank for rank, layer in enumerate(LAYERS) for group in layer}


def _group(module: str) -> str:
    """``cogtf_bench.world.ego`` -> ``world``, ``cogtf_bench.environments.core.X`` ->
    ``environments.core``. The package itself (``import cogtf_bench``, or a name of its
    ``__init__`` such as ``ENV_IDS``) is its registration of the environments."""
    parts = module.split(".")
    if len(parts) > 2 and parts[1] in SPLIT and (PACKAGE / parts[1] / f"{parts[2]}.py").is_file():
        return f"{parts[1]}.{parts[2]}"
    if len(parts) > 1 and ((PACKAGE / parts[1]).is_dir() or (PACKAGE / f"{parts[1]}.py").is_file()):
        return parts[1]
    return "environments.registration"


_SPLIT_MODULES = {f"cogtf_bench.{package}" for package in SPLIT}


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, imported cogtf_bench module) of every import statement in ``path``."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names if a.name.startswith("cogtf_bench")]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "cogtf_bench" or node.module in _SPLIT_MODULES:
                # from cogtf_bench import cli; from cogtf_bench.leaderboard import criteria
                found += [(node.lineno, f"{node.module}.{a.name}") for a in node.names]
            elif node.module.startswith("cogtf_bench."):
                found.append((node.lineno, node.module))
    return found


def _source_files() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def _own_group(path: Path) -> str:
    relative = path.relative_to(PACKAGE)
    if len(relative.parts) == 1:
        return relative.stem
    if relative.parts[0] in SPLIT and relative.stem != "__init__":
        return f"{relative.parts[0]}.{relative.stem}"
    return relative.parts[0]


def test_every_group_has_a_layer() -> None:
    groups = {_own_group(path) for path in _source_files()}
    missing = sorted(groups - set(RANK))
    assert not missing, f"add {missing} to LAYERS in tests/test_layering.py"


@pytest.mark.parametrize("path", _source_files(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_upward_import(path: Path) -> None:
    own = _own_group(path)
    upward = [
        f"{path.relative_to(PACKAGE.parent)}:{line} imports {module} "
        f"(layer {RANK[_group(module)]} > {RANK[own]})"
        for line, module in _imports(path)
        if _group(module) != own and RANK.get(_group(module), -1) >= RANK[own]
    ]
    assert not upward, "\n".join(upward)


def test_the_contract_sees_an_upward_import(tmp_path: Path) -> None:
    # The parser finds both import forms, also inside functions, so the check above can fail.
    source = tmp_path / "module.py"
    source.write_text(
        "from cogtf_bench import cli\n"
        "def f():\n"
        "    import cogtf_bench.environments.sumo\n"
        "    from cogtf_bench.leaderboard import criteria\n"
        "    from cogtf_bench.models.transfuser import TransFuser\n"
    )
    modules = [module for _, module in _imports(source)]
    assert modules == ["cogtf_bench.cli", "cogtf_bench.environments.sumo",
                       "cogtf_bench.leaderboard.criteria", "cogtf_bench.models.transfuser"]  # fmt: skip
    assert [_group(m) for m in modules] == [
        "cli",
        "environments.sumo",
        "leaderboard.criteria",
        "models",
    ]
    assert _group("cogtf_bench") == _group("cogtf_bench.ENV_IDS") == "environments.registration"
    assert _group("cogtf_bench.environments.core.RouteDrivingEnv") == "environments.core"
    assert RANK["world"] < RANK["planning"] < RANK["environments.sumo"] < RANK["cli"]
    assert RANK["environments.core"] < RANK["highway"] < RANK["environments.registration"]


def test_the_design_names_every_group_in_its_layer_list() -> None:
    # docs/design.md §2's layer list is this test's LAYERS in words: each group in backticks.
    design = (PACKAGE.parent / "docs" / "design.md").read_text(encoding="utf-8")
    layers = design[design.index("**Layers**") : design.index("**The environments.**")]
    named = set(re.findall(r"`([\w.]+)`", layers))
    missing = sorted(set(RANK) - named)
    assert not missing, f"name {missing} in docs/design.md §2's layer list"


SIMULATOR_MODULES = ("sumolib", "traci", "libsumo", "highway_env")


def _all_imports(path: Path) -> set[str]:
    """Every module ``path`` imports (absolute imports), at any level."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module)
    return found


@pytest.mark.parametrize(
    "module", ["leaderboard/criteria.py", "world/route_map.py", "leaderboard/infractions.py"]
)
def test_the_leaderboard_rules_read_no_simulator_and_no_road_network(module) -> None:
    # The rules take the map's answers through world/route_map.py's RouteMap (implemented for
    # SUMO in world/sumo_route_map.py), so they run on a fake map without SUMO.
    imports = _all_imports(PACKAGE / module)
    assert not [m for m in imports if m.split(".")[0] in SIMULATOR_MODULES], imports
    world = {m for m in imports if m.startswith("cogtf_bench.world")}
    assert world <= {"cogtf_bench.world.route_map"}, world


SUMO_ADAPTER = "cogtf_bench.world.simulation"


@pytest.mark.parametrize("package", ["sensors", "highway"])
def test_sensors_and_the_highway_backend_do_not_import_the_sumo_adapter(package) -> None:
    # The types they share with it (ActorSnapshot, SimulationError, the actor kinds and vehicle
    # types) live in world/actors.py; world/simulation.py is SUMO's boundary only.
    for path in sorted((PACKAGE / package).rglob("*.py")):
        assert SUMO_ADAPTER not in _all_imports(path), path
    for name in ("contact", "ego", "actors"):  # the world modules the highway backend uses
        assert SUMO_ADAPTER not in _all_imports(PACKAGE / "world" / f"{name}.py"), name


def test_the_shared_types_keep_their_old_import_path() -> None:
    from cogtf_bench.world import actors, simulation

    for name in ("ActorSnapshot", "SimulationError", "KIND_VEHICLE", "KIND_PEDESTRIAN",
                 "KIND_BICYCLE", "KIND_STATIC", "VEHICLE_TYPES", "VEHICLE_TYPE_BY_NAME",
                 "VehicleTypeSpec", "PEDESTRIAN_LENGTH", "PEDESTRIAN_WIDTH", "PEDESTRIAN_HEIGHT"):  # fmt: skip
        assert getattr(simulation, name) is getattr(actors, name), name


ARCHITECTURE_BRANCH = re.compile(r"\barch(itecture)?\s*(==|!=|in\b|not in\b)")


def test_only_the_registry_branches_on_an_architecture_name() -> None:
    # A new architecture is one entry in models/registry.py's ARCHITECTURES (docs/design.md §2):
    # elsewhere code asks the entry (sensors, inputs, output, select, knobs), never the name.
    found = [
        f"{path.relative_to(PACKAGE)}:{number}: {line.strip()}"
        for path in _source_files()
        if path.relative_to(PACKAGE).as_posix() != "models/registry.py"
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if ARCHITECTURE_BRANCH.search(line.split("#")[0])
    ]
    assert not found, "\n".join(found)
    assert ARCHITECTURE_BRANCH.search('if config.architecture == "cilrs":')
    assert ARCHITECTURE_BRANCH.search('select="wp" if arch in ("transfuser", "aim") else "loss"')
