"""Route sets in the CARLA leaderboard route-XML schema, and their scenario files (docs/design.md §4).

File format (see docs/routes_format.md)::

    <routes>
      <route id="0" town="Town05">
        <waypoint x="12.500" y="-3.200" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
        ...

Yaw convention: the leaderboard stores yaw in degrees, and CARLA's yaw is measured clockwise in
its left-handed frame (x forward/east, y south). cogtf-bench stores ``yaw`` in **degrees
counter-clockwise from +x in SUMO's world frame** (x east, y north), i.e. the same numbers a CARLA
route would carry after mirroring y. In memory, :class:`RouteDefinition` keypoints carry radians.
Writing is deterministic (fixed attribute order, 3 decimals, LF line endings), so regenerating a
route set gives byte-identical files.
"""

from __future__ import annotations

import json
import math
import os
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cogtf_bench.atomic_files import write_text_atomic
from cogtf_bench.resources import routes_dir

SCENARIO_FORMAT = "cogtf-scenarios/1"
SCENARIO_TYPES = ("S1", "S3", "S4", "S7", "S8", "S9", "S10")


@dataclass(frozen=True)
class RouteDefinition:
    """A route as stored: its id, town and keypoints (x, y in world metres, yaw radians CCW).

    ``length`` (metres of the densified route) is optional: converted CARLA sets record it as the
    route's ``length`` attribute; generated sets leave it out.
    """

    id: str
    town: str
    keypoints: list[tuple[float, float, float]]
    length: float | None = None


def _fmt(value: float) -> str:
    text = f"{value:.3f}"
    return "0.000" if text == "-0.000" else text


def _yaw_degrees(yaw_rad: float) -> float:
    """Radians → degrees wrapped to [-180, 180), rounded like the file so round trips are exact."""
    degrees = math.degrees(yaw_rad)
    degrees = (degrees + 180.0) % 360.0 - 180.0
    return round(degrees, 3) if round(degrees, 3) < 180.0 else -180.0


def routes_to_xml(routes: list[RouteDefinition]) -> str:
    """The XML text of a route set (deterministic)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    for route in routes:
        length = "" if route.length is None else f' length="{route.length:.1f}"'
        lines.append(f'  <route id="{route.id}" town="{route.town}"{length}>')
        for x, y, yaw in route.keypoints:
            lines.append(
                f'    <waypoint x="{_fmt(x)}" y="{_fmt(y)}" z="0.000" pitch="0.000" roll="0.000" '
                f'yaw="{_fmt(_yaw_degrees(yaw))}"/>'
            )
        lines.append("  </route>")
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def write_routes(path: str | os.PathLike, routes: list[RouteDefinition]) -> Path:
    """Write a route set atomically."""
    return write_text_atomic(path, routes_to_xml(routes))


def read_routes(path: str | os.PathLike) -> list[RouteDefinition]:
    """Read a route-XML file; errors name the file and the problem."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        raise ValueError(f"{path}: not valid XML ({error})") from None
    except OSError as error:
        raise FileNotFoundError(f"{path}: cannot read route file ({error})") from None
    if root.tag != "routes":
        raise ValueError(f"{path}: root element is <{root.tag}>, expected <routes>")
    routes = []
    seen = set()
    for number, element in enumerate(root.findall("route")):
        route_id = element.get("id")
        town = element.get("town")
        if route_id is None or town is None:
            raise ValueError(f"{path}: route #{number} lacks its id or town attribute")
        if route_id in seen:
            raise ValueError(f"{path}: route id {route_id!r} occurs twice")
        seen.add(route_id)
        keypoints = []
        for w, waypoint in enumerate(element.findall("waypoint")):
            try:
                x = float(waypoint.get("x"))
                y = float(waypoint.get("y"))
                yaw = math.radians(float(waypoint.get("yaw", "0")))
            except (TypeError, ValueError):
                raise ValueError(
                    f"{path}: route {route_id!r} waypoint #{w} needs numeric x, y and yaw"
                ) from None
            keypoints.append((x, y, yaw))
        if len(keypoints) < 2:
            raise ValueError(
                f"{path}: route {route_id!r} has {len(keypoints)} waypoints, needs >= 2"
            )
        length = element.get("length")
        try:
            length = None if length is None else float(length)
        except ValueError:
            raise ValueError(f"{path}: route {route_id!r} has a non-numeric length") from None
        routes.append(RouteDefinition(route_id, town, keypoints, length))
    if not routes:
        raise ValueError(f"{path}: no <route> elements")
    return routes


def available_route_sets(root: str | os.PathLike | None = None) -> list[str]:
    """Names of the route sets in routes/ (file stems of its .xml files)."""
    folder = Path(root) if root is not None else routes_dir()
    return sorted(p.stem for p in folder.glob("*.xml"))


def route_set_name(town: str, kind: str) -> str:
    """The one naming scheme of route sets: ``<town>_<kind>`` in lower case (``town05_short``,
    ``town05_long``, ``town01_tiny``); highway-env's sets are ``highway_<scenario>``."""
    return f"{town.lower()}_{kind}"


def canonical_route_set(name_or_path: str | os.PathLike) -> str | os.PathLike:
    """A route-set name in the naming scheme of :func:`route_set_name`.

    An old spelling (``Town01_tiny``) still resolves, with a FutureWarning naming the new one;
    paths and unknown names are returned unchanged.
    """
    if not isinstance(name_or_path, str) or Path(name_or_path).suffix or "/" in name_or_path:
        return name_or_path
    lowered = name_or_path.lower()
    folder = routes_dir()
    if (
        lowered != name_or_path
        and not (folder / f"{name_or_path}.xml").is_file()
        and (folder / f"{lowered}.xml").is_file()
    ):
        warnings.warn(
            f"route set name {name_or_path!r} is deprecated; use {lowered!r}",
            FutureWarning,
            stacklevel=3,
        )
        return lowered
    return name_or_path


def route_set_town(name_or_path: str | os.PathLike) -> str:
    """The town a route set drives in: its routes' ``town`` attribute (ValueError if they
    disagree or the set is empty)."""
    towns = {route.town for route in load_route_set(name_or_path)}
    if len(towns) != 1:
        raise ValueError(f"route set {name_or_path}: routes name towns {sorted(towns)}")
    return towns.pop()


def route_set_path(name_or_path: str | os.PathLike) -> Path:
    """Resolve a route-set name (``town05_short``) or a path to its XML file."""
    name_or_path = canonical_route_set(name_or_path)
    candidate = Path(name_or_path)
    if candidate.suffix == ".xml" or candidate.exists():
        if not candidate.is_file():
            raise FileNotFoundError(f"route file {candidate} does not exist")
        return candidate
    path = routes_dir() / f"{name_or_path}.xml"
    if not path.is_file():
        names = ", ".join(available_route_sets()) or "(none)"
        raise FileNotFoundError(f"unknown route set {str(name_or_path)!r}; available: {names}")
    return path


def load_route_set(name_or_path: str | os.PathLike) -> list[RouteDefinition]:
    """The routes of a named set in routes/ or of an XML file."""
    return read_routes(route_set_path(name_or_path))


# ------------------------------------------------------------------------------ scenarios
def scenarios_to_json(route_set: str, scenarios: dict[str, list[dict[str, Any]]]) -> str:
    """The JSON text of a scenario file (deterministic: fixed key order, 2-space indent)."""
    payload = {"format": SCENARIO_FORMAT, "route_set": route_set, "routes": scenarios}
    return json.dumps(payload, indent=2) + "\n"


def write_scenarios(
    path: str | os.PathLike, route_set: str, scenarios: dict[str, list[dict]]
) -> Path:
    return write_text_atomic(path, scenarios_to_json(route_set, scenarios))


def load_scenarios(name_or_path: str | os.PathLike) -> dict[str, list[dict[str, Any]]]:
    """Scenario definitions per route id, from ``<set>_scenarios.json`` or a path.

    A route set without a scenario file has no scenarios (an empty dict).
    """
    name_or_path = canonical_route_set(name_or_path)
    candidate = Path(name_or_path)
    if candidate.suffix == ".json":
        path = candidate
    else:
        stem = (
            route_set_path(name_or_path).stem if candidate.suffix == ".xml" else str(name_or_path)
        )
        folder = candidate.parent if candidate.suffix == ".xml" else routes_dir()
        path = folder / f"{Path(stem).name}_scenarios.json"
        if not path.is_file():
            return {}
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as error:
        raise ValueError(f"{path}: cannot read scenario file ({error})") from None
    if payload.get("format") != SCENARIO_FORMAT:
        raise ValueError(
            f"{path}: format is {payload.get('format')!r}, expected {SCENARIO_FORMAT!r}"
        )
    routes = payload.get("routes")
    if not isinstance(routes, dict):
        raise ValueError(f"{path}: 'routes' must map route ids to scenario lists")
    for route_id, items in routes.items():
        for item in items:
            if item.get("type") not in SCENARIO_TYPES:
                raise ValueError(
                    f"{path}: route {route_id!r} has unknown scenario {item.get('type')!r}"
                )
    return routes
