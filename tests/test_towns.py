"""Towns: spec validation, deterministic builds, network sanity and the static layout."""

from __future__ import annotations

import math
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import cv2
import numpy as np
import pytest

from cogtf_bench.configuration import ConfigError
from cogtf_bench.geometry import box_corners, segments_intersect
from cogtf_bench.resources import envs_dir
from cogtf_bench.world.layout import KINDS, StaticLayout
from cogtf_bench.world.network_builder import (
    build_town,
    passenger_connectivity_problems,
    read_net,
    tls_program_problems,
    town_names,
)
from cogtf_bench.world.town_spec import load_town_spec

TOWNS = ["Town01", "Town02", "Town03", "Town04", "Town05", "Town06", "Town07", "Town10"]
ENVS = envs_dir()

_nets: dict[str, object] = {}


def net_of(town: str):
    if town not in _nets:
        _nets[town] = read_net(ENVS / town / f"{town}.net.xml")
    return _nets[town]


def generated_files(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.name != "town.yaml"
    }


def test_all_towns_are_committed():
    assert town_names() == TOWNS
    for town in TOWNS:
        for name in (f"{town}.net.xml", "layout.json", "town.json", f"plain/{town}.nod.xml"):
            assert (ENVS / town / name).is_file(), f"{town}/{name} missing"
        assert (ENVS / town / f"{town}.net.xml").stat().st_size < 3_000_000


@pytest.mark.parametrize("town", ["Town05", "Town02"])
def test_build_is_byte_identical_and_matches_committed(town, tmp_path):
    spec = ENVS / town / "town.yaml"
    first = generated_files(Path(build_town(spec, tmp_path / "a")["net"]).parent)
    second = generated_files(Path(build_town(spec, tmp_path / "b")["net"]).parent)
    assert first.keys() == second.keys()
    assert {"layout.json", "town.json", f"{town}.net.xml"} <= set(first)
    for name in first:
        assert first[name] == second[name], f"{name} differs between two builds"
    committed = generated_files(ENVS / town)
    assert committed.keys() == first.keys()
    for name in first:
        assert committed[name] == first[name], f"committed {town}/{name} is stale: rebuild towns"


def test_spec_errors_name_the_key(tmp_path):
    bad_key = tmp_path / "bad_key.yaml"
    bad_key.write_text("name: TownX\ngrid: {columns: 3, rows: 3, colums: 4}\n")
    with pytest.raises(ConfigError, match="colums"):
        load_town_spec(bad_key)
    bad_value = tmp_path / "bad_value.yaml"
    bad_value.write_text("name: TownX\ngrid: {columns: 3, rows: 3, lanes_x: 9}\n")
    with pytest.raises(ConfigError, match="lanes_x"):
        load_town_spec(bad_value)
    bad_type = tmp_path / "bad_type.yaml"
    bad_type.write_text("name: TownX\ngrid: {columns: 3, rows: 3, junction_type: stop}\n")
    with pytest.raises(ConfigError, match="junction_type"):
        load_town_spec(bad_type)
    bad_ref = tmp_path / "bad_ref.yaml"
    bad_ref.write_text(
        "name: TownX\ngrid: {columns: 3, rows: 3}\nedges: [{start: g0_0, end: nowhere}]\n"
    )
    with pytest.raises(ConfigError, match=r"edges\[0\]\.end"):
        load_town_spec(bad_ref)


@pytest.mark.parametrize("town", TOWNS)
def test_town_network_is_sane(town):
    net = net_of(town)
    assert passenger_connectivity_problems(net) == []
    assert tls_program_problems(ENVS / town / f"{town}.net.xml") == []
    assert tuple(net.getLocationOffset()) == (0.0, 0.0)  # net frame = spec frame = world frame
    crossings = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "crossing"]
    sidewalks = [e for e in net.getEdges() if e.getLanes()[0].allows("pedestrian")]
    assert crossings and sidewalks, "urban parts need sidewalks and crossings"


def test_town05_junctions():
    net = net_of("Town05")
    types = [n.getType() for n in net.getNodes()]
    assert types.count("traffic_light") >= 8
    assert types.count("priority") >= 2
    assert len(net.getTrafficLights()) >= 8
    two_lane = [e for e in net.getEdges() if e.getID().startswith("g")]
    assert all(sum(lane.allows("passenger") for lane in e.getLanes()) == 2 for e in two_lane)


def _vehicle_links(tls) -> dict[int, tuple[str, str]]:
    """Link index → (incoming edge id, direction 's'/'l'/'r'/...) of a signal's vehicle links."""
    links = {}
    for in_lane, _out, _index in tls.getConnections():
        if not in_lane.allows("passenger"):
            continue
        for connection in in_lane.getOutgoing():
            if connection.getTLSID() == tls.getID():
                links[connection.getTLLinkIndex()] = (
                    in_lane.getEdge().getID(),
                    connection.getDirection().lower(),
                )
    return links


def test_signal_layouts_protected_and_permitted():
    """'incoming' junctions give one approach green at a time; 'opposites' permit left turns."""
    net = net_of("Town05")
    spec = load_town_spec(ENVS / "Town05" / "town.yaml")
    incoming = {k for k, v in spec.grid.tls_layouts.items() if v == "incoming"}
    programs = {
        logic.get("id"): [phase.get("state") for phase in logic.iter("phase")]
        for logic in ET.parse(ENVS / "Town05" / "Town05.net.xml").getroot().iter("tlLogic")
    }
    saw_permitted = False
    for tls in net.getTrafficLights():
        links = _vehicle_links(tls)
        for state in programs[tls.getID()]:
            green = {links[i][0] for i, c in enumerate(state) if c in "Gg" and i in links}
            if tls.getID() in incoming:
                assert len(green) <= 1, f"{tls.getID()} phase {state} is not protected"
            elif len(green) >= 2 and any(state[i] == "g" and links[i][1] == "l" for i in links):
                saw_permitted = True  # a left turn yielding to oncoming traffic
    assert incoming and saw_permitted


# --- layout -------------------------------------------------------------------------------------


def _paved_geometry(net):
    """Sampled lane centre points with half-widths, and paved polygons (junctions, walk areas)."""
    points, half_widths, polygons = [], [], []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=np.float64)
            if edge.getFunction() == "walkingarea" and len(shape) >= 3:
                polygons.append(shape)
            for a, b in zip(shape[:-1], shape[1:], strict=True):
                count = max(int(math.ceil(np.hypot(*(b - a)) / 0.4)), 1)
                t = np.linspace(0.0, 1.0, count + 1)[:, None]
                points.append(a + t * (b - a))
                half_widths.append(np.full(count + 1, lane.getWidth() / 2))
    for node in net.getNodes():
        if len(node.getShape()) >= 3:
            polygons.append(np.asarray(node.getShape(), dtype=np.float64))
    return np.concatenate(points), np.concatenate(half_widths), polygons


def _box_polygon_overlap(box, polygon: np.ndarray) -> bool:
    corners = box_corners(box)
    contour = polygon.astype(np.float32).reshape(-1, 1, 2)
    if any(cv2.pointPolygonTest(contour, (float(x), float(y)), False) >= 0 for x, y in corners):
        return True
    box_contour = corners.astype(np.float32).reshape(-1, 1, 2)
    if any(cv2.pointPolygonTest(box_contour, (float(x), float(y)), False) >= 0 for x, y in polygon):
        return True
    ring = np.vstack([polygon, polygon[:1]])
    for k in range(4):
        p, q = tuple(corners[k]), tuple(corners[(k + 1) % 4])
        for a, b in zip(ring[:-1], ring[1:], strict=True):
            if segments_intersect(p, q, tuple(a), tuple(b)):
                return True
    return False


@pytest.mark.parametrize("town", TOWNS)
def test_layout_stays_off_the_paved_area(town):
    net = net_of(town)
    layout = StaticLayout.load(ENVS / town / "layout.json")
    assert len(layout) > 50 and set(layout.kinds) <= set(KINDS)
    points, half_widths, polygons = _paved_geometry(net)
    order = np.argsort(points[:, 0])
    xs, points, half_widths = points[order, 0], points[order], half_widths[order]
    reach = half_widths.max()
    poly_boxes = np.array([[*p.min(axis=0), *p.max(axis=0)] for p in polygons])
    for index, (cx, cy, yaw, hl, hw) in enumerate(layout.boxes):
        r = math.hypot(hl, hw)
        lo, hi = np.searchsorted(xs, [cx - r - reach, cx + r + reach])
        near = points[lo:hi]
        dx, dy = near[:, 0] - cx, near[:, 1] - cy
        c, s = math.cos(yaw), math.sin(yaw)
        ex = np.maximum(np.abs(c * dx + s * dy) - hl, 0.0)
        ey = np.maximum(np.abs(-s * dx + c * dy) - hw, 0.0)
        clearance = np.hypot(ex, ey) - half_widths[lo:hi]
        assert clearance.size == 0 or clearance.min() > -0.05, (
            f"{layout.ids[index]} overlaps a lane by {-clearance.min():.2f} m"
        )
        box = (cx, cy, yaw, hl, hw)
        candidates = np.flatnonzero(
            (poly_boxes[:, 0] <= cx + r)
            & (poly_boxes[:, 2] >= cx - r)
            & (poly_boxes[:, 1] <= cy + r)
            & (poly_boxes[:, 3] >= cy - r)
        )
        for k in candidates:
            assert not _box_polygon_overlap(box, polygons[k]), (
                f"{layout.ids[index]} overlaps a junction or walking area"
            )
        # No object overlaps another (buildings included): each box only finds itself.
        assert layout.overlapping(box) == [index], f"{layout.ids[index]} overlaps another object"


@pytest.mark.parametrize("town", ["Town05", "Town03", "Town07"])
def test_traffic_light_heads_match_the_network(town):
    net = net_of(town)
    layout = StaticLayout.load(ENVS / town / "layout.json")
    lights = [o for o in layout.objects if o["kind"] == "traffic_light"]
    tls_by_id = {t.getID(): t for t in net.getTrafficLights()}
    covered = set()
    for light in lights:
        tls = tls_by_id[light["tls_id"]]
        links = {}
        for in_lane, _out, index in tls.getConnections():
            links.setdefault(in_lane.getID(), set()).add(int(index))
        assert light["lanes"] and set(light["lanes"]) <= set(links)
        assert set(light["link_indices"]) == set().union(*(links[lane] for lane in light["lanes"]))
        assert {net.getLane(lane).getEdge().getID() for lane in light["lanes"]} == {light["edge"]}
        edge = net.getEdge(light["edge"])
        # The head faces the approaching traffic: opposite to the lane direction at its end.
        (x0, y0), (x1, y1) = edge.getLanes()[-1].getShape()[-2:]
        travel = math.atan2(y1 - y0, x1 - x0)
        assert abs(math.remainder(light["yaw"] - travel - math.pi, 2 * math.pi)) < 0.3
        assert light["head_height"] > 3.0 and light["semantic"] == "traffic light"
        covered.add(light["edge"])
    # Every signal-controlled incoming road has a head.
    controlled = {
        in_lane.getEdge().getID()
        for t in tls_by_id.values()
        for in_lane, _out, _i in t.getConnections()
        if in_lane.allows("passenger") and in_lane.getEdge().getFunction() == ""
    }
    assert controlled == covered


def test_static_layout_queries():
    layout = StaticLayout.load(ENVS / "Town05" / "layout.json")
    building = next(i for i, kind in enumerate(layout.kinds) if kind == "building")
    cx, cy = layout.boxes[building, :2]
    assert building in layout.overlapping((cx, cy, 0.3, 2.4, 1.0))
    assert building in layout.within(cx, cy, 1.0)
    net = net_of("Town05")
    lane = net.getLane("g1_1_g2_1_1")
    (x0, y0), (x1, y1) = lane.getShape()[0], lane.getShape()[-1]
    on_lane = ((x0 + x1) / 2, (y0 + y1) / 2, math.atan2(y1 - y0, x1 - x0), 2.4, 1.0)
    assert layout.overlapping(on_lane) == []
    # Hot path: one query per simulation step.
    start = time.perf_counter()
    for _ in range(2000):
        layout.overlapping(on_lane)
    per_query = (time.perf_counter() - start) / 2000
    assert per_query < 100e-6, f"overlapping() took {per_query * 1e6:.1f} us"
