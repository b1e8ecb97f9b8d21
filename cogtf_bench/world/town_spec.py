"""Town specs: the YAML file (envs/<Town>/town.yaml) a town's road network and layout come from.

A spec describes a road network in the world frame (metres, x east, y north; docs/design.md §3) by
up to three generators whose nodes and edges are merged:

- ``grid``: a rectangular grid of junctions (ids ``g<column>_<row>``, column 0 at the west, row 0
  at the south), with nodes or edges removable to make T-junctions;
- ``rings``: a circular or elliptical ring road (a roundabout, or a highway ring around a town),
  with straight arms to existing nodes;
- explicit ``nodes`` and ``edges`` (edges may be curved by a ``bulge`` or by shape points).

plus ``layout`` (roadside density: buildings, trees, poles, parked cars) and ``traffic``
(background vehicles and pedestrians). Speeds are in m/s, lengths in metres, times in seconds.
Loading goes through :func:`cogtf_bench.configuration.load_dataclass`, so a typo or a bad value
raises :class:`~cogtf_bench.configuration.ConfigError` naming the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from cogtf_bench.configuration import ConfigError, load_dataclass

JunctionType = Literal["traffic_light", "priority", "right_before_left", "allway_stop"]
"""SUMO node types used here: signalised, priority (major road / yield), right-before-left
(uncontrolled, equal roads) and all-way stop."""

TlsLayout = Literal["opposites", "incoming"]
"""Signal phase plan of a traffic_light junction. ``opposites``: opposite approaches share a green,
left turns are permitted (SUMO 'g': yield to oncoming traffic), with a short protected left phase
where SUMO finds one useful. ``incoming``: every approach gets its own green phase, so every
movement, left turns included, is protected ('G')."""

Point = tuple[float, float]


def _positive(value: float, key: str) -> None:
    if not value > 0:
        raise ConfigError(f"{key} must be > 0, got {value!r}")


def _range(values: tuple[float, float], key: str, minimum: float = 0.0) -> None:
    low, high = values
    if low < minimum or high < low:
        raise ConfigError(
            f"{key} must be [low, high] with {minimum} <= low <= high, got {list(values)}"
        )


@dataclass
class GridSpec:
    """A rectangular grid of junctions joined by two-way straight roads.

    Node ids are ``g<i>_<j>`` with column ``i`` (0 = west) and row ``j`` (0 = south); node
    ``g<i>_<j>`` sits at ``(origin[0] + i * spacing_x, origin[1] + j * spacing_y)``. Edge ids are
    ``<from>_<to>`` (e.g. ``g0_0_g1_0``), one per direction. Nodes left with two roads (corners)
    become plain ``priority`` bends, whatever ``junction_type`` says.
    """

    columns: int
    """Number of junction columns (west to east), >= 2."""
    rows: int
    """Number of junction rows (south to north), >= 1."""
    spacing_x: float = 100.0
    """Distance between neighbouring columns (junction centre to centre), metres."""
    spacing_y: float = 100.0
    """Distance between neighbouring rows, metres."""
    origin: Point = (0.0, 0.0)
    """World position of node g0_0, metres."""
    lanes_x: int = 1
    """Lanes per direction on east-west roads."""
    lanes_y: int = 1
    """Lanes per direction on north-south roads."""
    speed: float = 13.0
    """Speed limit, m/s (13 m/s = 47 km/h)."""
    junction_type: JunctionType = "traffic_light"
    """Default type of junctions with three or more roads."""
    tls_layout: TlsLayout = "opposites"
    """Default phase plan of signalised grid junctions."""
    junction_types: dict[str, JunctionType] = field(default_factory=dict)
    """Per-node overrides of ``junction_type``, e.g. ``{g1_2: priority}``."""
    tls_layouts: dict[str, TlsLayout] = field(default_factory=dict)
    """Per-node overrides of ``tls_layout``, e.g. ``{g2_2: incoming}``."""
    remove_nodes: list[str] = field(default_factory=list)
    """Grid nodes left out together with their roads (makes T-junctions around them)."""
    remove_edges: list[tuple[str, str]] = field(default_factory=list)
    """Roads left out, as ``[node_a, node_b]`` pairs of neighbouring nodes (both directions)."""
    sidewalks: bool = True
    """Whether grid roads have sidewalks (pedestrians, crossings, urban layout)."""

    def validate(self) -> None:
        if self.columns < 2 or self.rows < 1:
            raise ConfigError(
                f"grid needs columns >= 2 and rows >= 1, got {self.columns}x{self.rows}"
            )
        _positive(self.spacing_x, "spacing_x")
        _positive(self.spacing_y, "spacing_y")
        _positive(self.speed, "speed")
        for key in ("lanes_x", "lanes_y"):
            if not 1 <= getattr(self, key) <= 5:
                raise ConfigError(f"{key} must be 1..5, got {getattr(self, key)}")
        names = set(self.node_ids())
        for key in ("junction_types", "tls_layouts", "remove_nodes"):
            for node in getattr(self, key):
                if node not in names:
                    raise ConfigError(f"{key}: {node!r} is not a grid node (g0_0 .. {max(names)})")
        for a, b in self.remove_edges:
            if a not in names or b not in names:
                raise ConfigError(f"remove_edges: [{a}, {b}] are not both grid nodes")

    def node_ids(self) -> list[str]:
        return [f"g{i}_{j}" for i in range(self.columns) for j in range(self.rows)]


@dataclass
class RingSpec:
    """A ring road (roundabout or ring highway) with straight arms to existing nodes.

    The ring is a circle (or an ellipse with ``radius_y``) around ``center``. One ring junction is
    placed on the ring in the direction of every arm target, and ``extra_nodes`` more are spread
    evenly so that long arcs still have a junction now and then. Ring junctions are named
    ``<id>_<k>`` counter-clockwise from the east; ring edges ``<id>_<k>_<id>_<k+1>``.
    """

    id: str
    """Prefix of the ring's node and edge ids."""
    center: Point
    """Ring centre in the world frame, metres."""
    radius: float
    """Radius (x semi-axis for an ellipse), metres."""
    radius_y: float | None = None
    """y semi-axis of an elliptical ring, metres; ``null`` for a circle."""
    lanes: int = 1
    """Lanes per direction on the ring."""
    speed: float = 8.0
    """Ring speed limit, m/s."""
    roundabout: bool = True
    """A one-way counter-clockwise roundabout with priority to circulating traffic; otherwise a
    two-way ring road (both directions)."""
    arms: list[str] = field(default_factory=list)
    """Node ids (of the grid or the explicit nodes) joined to the ring by a straight two-way arm."""
    arm_lanes: int = 1
    """Lanes per direction on the arms."""
    arm_speed: float = 13.0
    """Arm speed limit, m/s."""
    extra_nodes: int = 0
    """Additional ring nodes without arms (geometry only: they split long arcs)."""
    junction_type: JunctionType = "priority"
    """Type of the ring junctions where the arms join."""
    sidewalks: bool = True
    """Whether ring and arms have sidewalks (false for highways)."""

    def validate(self) -> None:
        _positive(self.radius, "radius")
        if self.radius_y is not None:
            _positive(self.radius_y, "radius_y")
        _positive(self.speed, "speed")
        _positive(self.arm_speed, "arm_speed")
        if len(self.arms) + self.extra_nodes < 3:
            raise ConfigError("a ring needs at least 3 nodes: arms + extra_nodes >= 3")
        if not 1 <= self.lanes <= 5 or not 1 <= self.arm_lanes <= 5:
            raise ConfigError("lanes and arm_lanes must be 1..5")


@dataclass
class NodeSpec:
    """An explicit junction (or road end / bend) of the network."""

    id: str
    """Node id (unique in the town)."""
    x: float
    """East coordinate, metres (world frame = SUMO network frame)."""
    y: float
    """North coordinate, metres."""
    type: JunctionType = "priority"
    """Junction control; two-road nodes are always plain priority bends."""
    tls_layout: TlsLayout = "opposites"
    """Phase plan if ``type`` is traffic_light."""


@dataclass
class EdgeSpec:
    """An explicit road between two nodes (of any generator)."""

    start: str
    """Id of the node the road starts at."""
    end: str
    """Id of the node the road ends at."""
    id: str | None = None
    """Edge id; default ``<start>_<end>`` (and ``<end>_<start>`` for the opposite direction).
    Give one where two roads join the same pair of nodes; the opposite direction is ``-<id>``."""
    lanes: int = 1
    """Lanes per direction."""
    speed: float = 13.0
    """Speed limit, m/s."""
    both_directions: bool = True
    """Two-way road (an opposite edge with the reversed shape is added)."""
    bulge: float = 0.0
    """Makes the road a circular arc whose midpoint lies ``bulge`` metres left of the straight
    chord (negative: right), seen from ``start`` towards ``end``. Ignored if ``shape`` is given."""
    shape: list[Point] = field(default_factory=list)
    """Intermediate shape points (metres, world frame) between the two nodes, for curves."""
    sidewalks: bool = True
    """Whether the road has sidewalks."""

    def validate(self) -> None:
        if self.start == self.end:
            raise ConfigError(f"edge {self.start}->{self.end} starts and ends at the same node")
        _positive(self.speed, "speed")
        if not 1 <= self.lanes <= 5:
            raise ConfigError(f"lanes must be 1..5, got {self.lanes}")


@dataclass
class TlsSpec:
    """Signal timing shared by every traffic-light junction of the town, seconds."""

    cycle: int = 90
    """Cycle length (SUMO distributes the green time over the phases)."""
    yellow: int = 3
    """Yellow after every green."""
    all_red: int = 2
    """All-red clearance after every yellow."""
    left_green: int = 6
    """Protected left-turn phase at 'opposites' junctions (0 disables it)."""

    def validate(self) -> None:
        if not 20 <= self.cycle <= 240:
            raise ConfigError(f"cycle must be 20..240 s, got {self.cycle}")
        if not 2 <= self.yellow <= 6:
            raise ConfigError(f"yellow must be 2..6 s, got {self.yellow}")
        if not 1 <= self.all_red <= 4:
            raise ConfigError(f"all_red must be 1..4 s, got {self.all_red}")
        if not 0 <= self.left_green <= 30:
            raise ConfigError(f"left_green must be 0..30 s, got {self.left_green}")


@dataclass
class LayoutSpec:
    """Density of the static roadside layout (see :mod:`cogtf_bench.world.layout`).

    Distances are measured outwards from the outer border of the road (the sidewalk's outer edge
    where there is one). Probabilities are per candidate slot.
    """

    building_probability: float = 0.9
    """Chance that a building slot along a road gets a building (0 for open country)."""
    building_setback: tuple[float, float] = (4.0, 8.0)
    """Distance from the road border to a building's front, metres."""
    building_frontage: tuple[float, float] = (12.0, 30.0)
    """Building length along the road, metres."""
    building_depth: tuple[float, float] = (10.0, 25.0)
    """Building depth away from the road, metres."""
    building_height: tuple[float, float] = (6.0, 40.0)
    """Building height, metres."""
    building_gap: tuple[float, float] = (2.0, 8.0)
    """Gap between neighbouring buildings along the road, metres."""
    tree_spacing: float = 18.0
    """Mean distance between trees along a road, metres (0: no trees)."""
    pole_spacing: float = 35.0
    """Distance between street-light poles along a road, metres (0: none)."""
    sign_spacing: float = 90.0
    """Mean distance between traffic signs along a road, metres (0: none)."""
    parked_car_probability: float = 0.3
    """Chance that a parking slot (one car length) along a road holds a parked car."""
    wall_probability: float = 0.1
    """Chance that a gap between buildings is closed by a low wall or fence."""

    def validate(self) -> None:
        for key in ("building_probability", "parked_car_probability", "wall_probability"):
            value = getattr(self, key)
            if not 0.0 <= value <= 1.0:
                raise ConfigError(f"{key} must be in [0, 1], got {value}")
        _range(self.building_setback, "building_setback")
        _range(self.building_frontage, "building_frontage", 4.0)
        _range(self.building_depth, "building_depth", 4.0)
        _range(self.building_height, "building_height", 2.0)
        _range(self.building_gap, "building_gap")
        for key in ("tree_spacing", "pole_spacing", "sign_spacing"):
            value = getattr(self, key)
            if value != 0 and value < 5.0:
                raise ConfigError(f"{key} must be 0 (none) or >= 5 m, got {value}")


@dataclass
class TrafficSpec:
    """Background traffic the simulation spawns in this town (seeded by the town seed)."""

    vehicles: int = 60
    """Number of background vehicles kept in the town."""
    pedestrians: int = 40
    """Number of pedestrians kept walking on sidewalks and crossings."""

    def validate(self) -> None:
        if self.vehicles < 0 or self.pedestrians < 0:
            raise ConfigError("vehicles and pedestrians must be >= 0")


@dataclass
class TownSpec:
    """A whole town: network generators, signal timing, layout density, traffic and seed."""

    name: str
    """Town name, equal to its folder name (e.g. ``Town05``)."""
    description: str = ""
    """One line on what the town looks like."""
    role: Literal["evaluation", "training"] = "training"
    """Town05 is for evaluation only; training never sees it (as in the paper)."""
    seed: int = 0
    """Seed of the layout generator (and the default traffic seed)."""
    lane_width: float = 3.5
    """Width of driving lanes, metres."""
    sidewalk_width: float = 2.5
    """Width of sidewalks, metres."""
    grid: GridSpec | None = None
    """Optional grid generator."""
    rings: list[RingSpec] = field(default_factory=list)
    """Ring roads and roundabouts."""
    nodes: list[NodeSpec] = field(default_factory=list)
    """Explicit nodes."""
    edges: list[EdgeSpec] = field(default_factory=list)
    """Explicit roads."""
    tls: TlsSpec = field(default_factory=TlsSpec)
    """Signal timing."""
    layout: LayoutSpec = field(default_factory=LayoutSpec)
    """Roadside layout density."""
    traffic: TrafficSpec = field(default_factory=TrafficSpec)
    """Background traffic."""

    def validate(self) -> None:
        if not self.name or not self.name.replace("_", "").isalnum():
            raise ConfigError(f"name must be alphanumeric, got {self.name!r}")
        if not 2.5 <= self.lane_width <= 5.0:
            raise ConfigError(f"lane_width must be 2.5..5 m, got {self.lane_width}")
        if not 1.0 <= self.sidewalk_width <= 6.0:
            raise ConfigError(f"sidewalk_width must be 1..6 m, got {self.sidewalk_width}")
        if self.grid is None and not self.nodes and not self.rings:
            raise ConfigError("a town needs a grid, rings or nodes")
        known = set(self.grid.node_ids()) - set(self.grid.remove_nodes) if self.grid else set()
        for i, node in enumerate(self.nodes):
            if node.id in known:
                raise ConfigError(f"nodes[{i}].id: duplicate node id {node.id!r}")
            known.add(node.id)
        for i, ring in enumerate(self.rings):
            for arm in ring.arms:
                if arm not in known:
                    raise ConfigError(f"rings[{i}].arms: unknown node {arm!r}")
            known.update(f"{ring.id}_{k}" for k in range(len(ring.arms) + ring.extra_nodes))
        for i, edge in enumerate(self.edges):
            for key in ("start", "end"):
                if getattr(edge, key) not in known:
                    raise ConfigError(f"edges[{i}].{key}: unknown node {getattr(edge, key)!r}")


def load_town_spec(path: str | Path) -> TownSpec:
    """Read and validate a town spec YAML file; errors name the file and the bad key."""
    spec = load_dataclass(TownSpec, path)
    folder = Path(path).resolve().parent.name
    if Path(path).name == "town.yaml" and folder.startswith("Town") and folder != spec.name:
        raise ConfigError(f"{path}: name {spec.name!r} differs from its folder {folder!r}")
    return spec


def arc_points(start: Point, end: Point, bulge: float, spacing: float = 5.0) -> list[Point]:
    """Intermediate points of a circular arc from ``start`` to ``end`` (both excluded).

    ``bulge`` is the sagitta in metres: the arc's midpoint lies that far left of the chord
    (negative: right). Points are about ``spacing`` metres apart along the arc.
    """
    (x0, y0), (x1, y1) = start, end
    chord = math.hypot(x1 - x0, y1 - y0)
    if abs(bulge) < 1e-6 or chord < 1e-6:
        return []
    # Circle through both ends with sagitta |bulge|: r = (c²/4 + b²) / (2b).
    half = chord / 2.0
    radius = (half * half + bulge * bulge) / (2.0 * abs(bulge))
    ux, uy = (x1 - x0) / chord, (y1 - y0) / chord
    left_x, left_y = -uy, ux
    side = 1.0 if bulge > 0 else -1.0
    mx, my = (x0 + x1) / 2.0, (y0 + y1) / 2.0
    # Centre lies on the opposite side of the chord from the bulge, at distance r - |b|.
    cx = mx - side * left_x * (radius - abs(bulge))
    cy = my - side * left_y * (radius - abs(bulge))
    a0 = math.atan2(y0 - cy, x0 - cx)
    a1 = math.atan2(y1 - cy, x1 - cx)
    sweep = a1 - a0
    # Left bulge = clockwise travel around the centre; right bulge = counter-clockwise.
    if side > 0:
        while sweep > 0:
            sweep -= 2 * math.pi
    else:
        while sweep < 0:
            sweep += 2 * math.pi
    count = max(int(abs(sweep) * radius / spacing), 2)
    return [
        (
            cx + radius * math.cos(a0 + sweep * k / count),
            cy + radius * math.sin(a0 + sweep * k / count),
        )
        for k in range(1, count)
    ]
