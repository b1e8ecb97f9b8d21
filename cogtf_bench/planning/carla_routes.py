"""The leaderboard's own route files (CARLA coordinates) converted onto CARLA's SUMO networks.

Frames: a leaderboard route file gives keypoints in CARLA's left-handed world frame (x east,
y south, metres; yaw degrees clockwise from +x). CARLA's SUMO networks (the user's CARLA data
folder, :mod:`cogtf_bench.world.carla_assets`) are netconvert conversions of CARLA's OpenDRIVE,
whose y axis points north, shifted by the net's ``<location netOffset="ox,oy">``, so

    x_sumo = x_carla + ox,   y_sumo = -y_carla + oy,   yaw_sumo = -yaw_carla

(radians CCW from +x after conversion). The sign convention is checked against the net by the
keypoints themselves: Town05 Long's 330 keypoints land within 0.2 m of a lane centre line, 329
of them on a lane heading within 5° of the keypoint's yaw (docs/carla_towns.md).

Matching (:func:`match_keypoint`): each keypoint goes to the nearest driving lane (normal or
junction-internal, passenger traffic allowed) whose heading at the nearest point is within
``max_yaw`` of the keypoint's yaw; with ``use_yaw=False`` the heading is ignored, which is
leaderboard 1.0's own rule (its route parser reads only x, y, z and its planner projects each
location onto the nearest driving lane). A keypoint farther than ``max_offset`` from its lane is
bad input: :class:`CarlaRouteError` names the file, route, keypoint and distances, and nothing is
written. A matched keypoint is replaced by its projection on the lane centre line, with the
lane's heading, and the routes are densified by :func:`~cogtf_bench.planning.dense_route.plan_route`
(the project's A*) to record each route's length.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from cogtf_bench.atomic_files import write_json_atomic, write_text_atomic
from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.route_files import RouteDefinition, read_routes, routes_to_xml
from cogtf_bench.world.road_network import RoadNetwork

MAX_OFFSET = 1.0  # metres: a keypoint must lie this close to its lane's centre line
MAX_YAW = 10.0  # degrees between a keypoint's yaw and its lane's heading
TOWN_PREFIX = "Carla"  # converted sets drive in "CarlaTown05", never in the stand-in "Town05"
REPORT_FORMAT = "cogtf-carla-routes/1"


class CarlaRouteError(ValueError):
    """A leaderboard route file cannot be converted (a keypoint off every lane, no route)."""


@dataclass(frozen=True)
class KeypointMatch:
    """Where a converted keypoint lies: its lane, the projection on the lane's centre line (SUMO
    metres), the lane heading there (radians CCW), the offset (m) and yaw error (degrees)."""

    lane_id: str
    x: float
    y: float
    lane_yaw: float
    offset: float
    yaw_error: float


def net_offset(net_path: str | os.PathLike) -> tuple[float, float]:
    """The net's ``<location netOffset="ox,oy">`` (metres added to OpenDRIVE x, y)."""
    for _, element in ET.iterparse(str(net_path), events=("start",)):
        if element.tag == "location":
            ox, oy = (float(v) for v in element.get("netOffset", "0,0").split(","))
            return ox, oy
    raise CarlaRouteError(f"{net_path}: no <location netOffset=...> element")


def carla_to_sumo(
    x: float, y: float, yaw_deg: float, offset: tuple[float, float]
) -> tuple[float, float, float]:
    """CARLA (x, y metres, yaw degrees clockwise) → SUMO net (x, y metres, yaw radians CCW)."""
    yaw = math.radians(-yaw_deg)
    return x + offset[0], -y + offset[1], math.atan2(math.sin(yaw), math.cos(yaw))


def _segments(network: RoadNetwork) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(lane id per segment, start points (S, 2), deltas (S, 2)) of every driving lane."""
    cached = network.cache.get("carla_route_segments")
    if cached is None:
        ids, starts, deltas = [], [], []
        for lane in network.lanes:
            if not lane.allows_passenger or lane.function not in ("", "internal"):
                continue
            shape = lane.shape
            for k in range(len(shape) - 1):
                ids.append(lane.id)
                starts.append(shape[k])
                deltas.append(shape[k + 1] - shape[k])
        cached = (ids, np.asarray(starts), np.asarray(deltas))
        network.cache["carla_route_segments"] = cached
    return cached


def match_keypoint(
    network: RoadNetwork,
    x: float,
    y: float,
    yaw: float,
    max_yaw: float = MAX_YAW,
    use_yaw: bool = True,
) -> tuple[KeypointMatch | None, KeypointMatch]:
    """(best match heading within ``max_yaw`` degrees, or None; nearest lane of any heading).

    With ``use_yaw=False`` both are the nearest lane of any heading (the leaderboard's rule).
    """
    ids, starts, deltas = _segments(network)
    length2 = np.maximum((deltas**2).sum(axis=1), 1e-12)
    t = np.clip(
        ((x - starts[:, 0]) * deltas[:, 0] + (y - starts[:, 1]) * deltas[:, 1]) / length2, 0, 1
    )
    px, py = starts[:, 0] + t * deltas[:, 0], starts[:, 1] + t * deltas[:, 1]
    dist = np.hypot(px - x, py - y)
    heading = np.arctan2(deltas[:, 1], deltas[:, 0])
    error = np.degrees(np.abs((heading - yaw + math.pi) % (2 * math.pi) - math.pi))

    def at(k: int) -> KeypointMatch:
        return KeypointMatch(
            ids[k], float(px[k]), float(py[k]), float(heading[k]), float(dist[k]), float(error[k])
        )

    # Zero-length segments have no heading; they never win a yaw-matched search.
    valid = length2 > 1e-10
    nearest = at(int(np.argmin(np.where(valid, dist, np.inf))))
    if not use_yaw:
        return nearest, nearest
    gated = np.where(valid & (error <= max_yaw), dist, np.inf)
    k = int(np.argmin(gated))
    return (at(k) if np.isfinite(gated[k]) else None), nearest


@dataclass(frozen=True)
class ConvertedRoute:
    """One converted route: its definition (SUMO frame, with length), its keypoints' matches, and
    the length (m) of CARLA's keypoint polyline (a lower bound of CARLA's route length)."""

    route: RouteDefinition
    matches: list[KeypointMatch]
    polyline_length: float


def convert_routes(
    source: str | os.PathLike,
    network: RoadNetwork,
    max_offset: float = MAX_OFFSET,
    max_yaw: float = MAX_YAW,
    use_yaw: bool = True,
) -> list[ConvertedRoute]:
    """Convert a leaderboard route file onto ``network`` (a CARLA net); CarlaRouteError on a
    keypoint farther than ``max_offset`` m from every lane heading within ``max_yaw`` degrees of
    its yaw (any heading with ``use_yaw=False``), or on keypoints no route joins."""
    source = Path(source)
    offset = net_offset(network.path)
    converted = []
    for route in read_routes(source):
        matches, keypoints = [], []
        for number, (cx, cy, cyaw) in enumerate(route.keypoints):
            x, y, yaw = carla_to_sumo(cx, cy, math.degrees(cyaw), offset)
            match, nearest = match_keypoint(network, x, y, yaw, max_yaw, use_yaw)
            if match is None or match.offset > max_offset:
                within = f"heading within {max_yaw:g}° of its yaw" if use_yaw else "of any heading"
                found = f"({match.lane_id}) is {match.offset:.2f} m away" if match else "is nowhere"
                other = f"; of any heading: {nearest.lane_id} at {nearest.offset:.2f} m"
                raise CarlaRouteError(
                    f"{source.name}: route {route.id} keypoint {number} (CARLA x={cx:.2f} "
                    f"y={cy:.2f} yaw={math.degrees(cyaw):.1f}°) is off every lane: the nearest "
                    f"driving lane {within} {found} (limit {max_offset:g} m)"
                    + (other if use_yaw else "")
                )
            matches.append(match)
            keypoints.append((match.x, match.y, match.lane_yaw))
        try:
            length = plan_route(network, keypoints).length
        except ValueError as error:
            raise CarlaRouteError(f"{source.name}: route {route.id}: {error}") from None
        carla = np.asarray([(kx, ky) for kx, ky, _ in route.keypoints])
        polyline = float(np.hypot(*np.diff(carla, axis=0).T).sum())
        town = f"{TOWN_PREFIX}{route.town}"
        definition = RouteDefinition(route.id, town, keypoints, round(length, 1))
        converted.append(ConvertedRoute(definition, matches, polyline))
    return converted


def conversion_report(source: str | os.PathLike, converted: list[ConvertedRoute], **rule) -> dict:
    """The JSON sidecar of a converted set: the rule used and, per route, A* length, CARLA
    polyline length and every keypoint's lane, offset (m) and yaw error (degrees)."""
    return {
        "format": REPORT_FORMAT,
        "source": Path(source).name,
        "rule": rule,
        "routes": {
            c.route.id: {
                "length_m": c.route.length,
                "carla_polyline_m": round(c.polyline_length, 1),
                "keypoints": [
                    {k: (round(v, 3) if isinstance(v, float) else v) for k, v in asdict(m).items()}
                    for m in c.matches
                ],
            }
            for c in converted
        },
    }


def write_converted(
    out_dir: str | os.PathLike,
    name: str,
    source: str | os.PathLike,
    converted: list[ConvertedRoute],
    **rule,
) -> list[Path]:
    """Write ``<name>.xml`` (project route format, with lengths) and ``<name>.json`` (report)."""
    out_dir = Path(out_dir)
    routes = [c.route for c in converted]
    return [
        write_text_atomic(out_dir / f"{name}.xml", routes_to_xml(routes)),
        write_json_atomic(out_dir / f"{name}.json", conversion_report(source, converted, **rule)),
    ]
