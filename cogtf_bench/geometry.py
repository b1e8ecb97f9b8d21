"""Planar geometry in the world and ego frames (docs/design.md §3).

World frame: SUMO's network x/y in metres (x east, y north); headings (yaw) in radians,
counter-clockwise from +x. Ego frame: origin at the centre of the ego's bounding box, x forward,
y left. Oriented boxes are ``(cx, cy, yaw, half_length, half_width)`` with the length along yaw.
"""

from __future__ import annotations

import math

import numpy as np

Box = tuple[float, float, float, float, float]


def wrap_angle(angle: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def world_to_ego(points: np.ndarray, ego_x: float, ego_y: float, ego_yaw: float) -> np.ndarray:
    """World points (..., 2) in metres to the ego frame (x forward, y left)."""
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    dx = np.asarray(points, dtype=np.float64)[..., 0] - ego_x
    dy = np.asarray(points, dtype=np.float64)[..., 1] - ego_y
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


def ego_to_world(points: np.ndarray, ego_x: float, ego_y: float, ego_yaw: float) -> np.ndarray:
    """Ego-frame points (..., 2) back to world coordinates."""
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    px = np.asarray(points, dtype=np.float64)[..., 0]
    py = np.asarray(points, dtype=np.float64)[..., 1]
    return np.stack([ego_x + c * px - s * py, ego_y + s * px + c * py], axis=-1)


def point_to_ego(
    x: float, y: float, ego_x: float, ego_y: float, ego_yaw: float
) -> tuple[float, float]:
    """One world point to the ego frame, with plain floats (hot path: one call per step)."""
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    dx, dy = x - ego_x, y - ego_y
    return c * dx + s * dy, -s * dx + c * dy


def box_corners(box: Box) -> np.ndarray:
    """The four corners (4, 2) of an oriented box, counter-clockwise from front-left."""
    cx, cy, yaw, hl, hw = box
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    return np.stack(
        [cx + c * local[:, 0] - s * local[:, 1], cy + s * local[:, 0] + c * local[:, 1]], 1
    )


def boxes_overlap(a: Box, b: Box) -> bool:
    """Whether two oriented boxes intersect (separating-axis test, touching counts as overlap)."""
    ax, ay, ayaw, ahl, ahw = a
    bx, by, byaw, bhl, bhw = b
    dx, dy = bx - ax, by - ay
    ac, as_ = math.cos(ayaw), math.sin(ayaw)
    bc, bs = math.cos(byaw), math.sin(byaw)
    # Axes: a's forward/left, b's forward/left. Projection radius of a box on unit axis (ux, uy)
    # is hl*|f.u| + hw*|l.u| with f=(c, s), l=(-s, c).
    for ux, uy in ((ac, as_), (-as_, ac), (bc, bs), (-bs, bc)):
        distance = abs(dx * ux + dy * uy)
        ra = ahl * abs(ac * ux + as_ * uy) + ahw * abs(-as_ * ux + ac * uy)
        rb = bhl * abs(bc * ux + bs * uy) + bhw * abs(-bs * ux + bc * uy)
        if distance > ra + rb:
            return False
    return True


def boxes_overlap_many(box: Box, others: np.ndarray) -> np.ndarray:
    """Vectorised :func:`boxes_overlap` of one box against ``others`` (N, 5); returns (N,) bool."""
    others = np.asarray(others, dtype=np.float64).reshape(-1, 5)
    ax, ay, ayaw, ahl, ahw = box
    dx = others[:, 0] - ax
    dy = others[:, 1] - ay
    bc, bs = np.cos(others[:, 2]), np.sin(others[:, 2])
    bhl, bhw = others[:, 3], others[:, 4]
    ac, as_ = math.cos(ayaw), math.sin(ayaw)
    separated = np.zeros(len(others), dtype=bool)
    axes = ((ac, as_), (-as_, ac), (bc, bs), (-bs, bc))
    for ux, uy in axes:
        distance = np.abs(dx * ux + dy * uy)
        ra = ahl * np.abs(ac * ux + as_ * uy) + ahw * np.abs(-as_ * ux + ac * uy)
        rb = bhl * np.abs(bc * ux + bs * uy) + bhw * np.abs(-bs * ux + bc * uy)
        separated |= distance > ra + rb
    return ~separated


def segments_intersect(
    p: tuple[float, float], q: tuple[float, float], a: tuple[float, float], b: tuple[float, float]
) -> bool:
    """Whether segment p-q crosses segment a-b (proper or touching intersection)."""

    def orient(o, u, v) -> float:
        return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0])

    d1, d2 = orient(a, b, p), orient(a, b, q)
    d3, d4 = orient(p, q, a), orient(p, q, b)
    if ((d1 > 0) != (d2 > 0) or d1 == 0 or d2 == 0) and (
        (d3 > 0) != (d4 > 0) or d3 == 0 or d4 == 0
    ):
        # Collinear touching is rare for stop lines; treat exact zeros as crossing only if within span.
        if d1 == 0 and d2 == 0:
            return _collinear_overlap(p, q, a, b)
        return True
    return False


def _collinear_overlap(p, q, a, b) -> bool:
    return (
        min(p[0], q[0]) <= max(a[0], b[0])
        and min(a[0], b[0]) <= max(p[0], q[0])
        and min(p[1], q[1]) <= max(a[1], b[1])
        and min(a[1], b[1]) <= max(p[1], q[1])
    )


def polyline_resample(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points every ``spacing`` metres along a polyline (M, 2), first and last kept."""
    points = np.asarray(points, dtype=np.float64)
    if len(points) < 2:
        return points.copy()
    steps = np.hypot(*np.diff(points, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(steps)])
    total = cumulative[-1]
    if total <= 0:
        return points[:1].copy()
    count = max(int(math.floor(total / spacing)), 1)
    stations = np.append(np.arange(count + 1) * spacing, total)
    stations = stations[stations <= total + 1e-9]
    if total - stations[-2] < 1e-6:
        stations = stations[:-1]
    x = np.interp(stations, cumulative, points[:, 0])
    y = np.interp(stations, cumulative, points[:, 1])
    return np.stack([x, y], axis=1)


def polyline_normals(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The polyline without repeated points (M, 2) and its mitred left normals per vertex (M, 2).

    Interior normals have length 1/cos(half the turn angle), capped at 2, so offsetting by ``d``
    keeps both segments ``d`` away without hairpins spiking across the map.
    """
    points = np.asarray(points, dtype=np.float64)
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.hypot(*np.diff(points, axis=0).T) > 1e-6
    points = points[keep]
    if len(points) < 2:
        return points, np.zeros_like(points)
    d = np.diff(points, axis=0)
    d /= np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
    segment_normals = np.stack([-d[:, 1], d[:, 0]], axis=1)
    normals = np.empty_like(points)
    normals[0], normals[-1] = segment_normals[0], segment_normals[-1]
    if len(points) > 2:
        mean = segment_normals[:-1] + segment_normals[1:]
        mean /= np.maximum(np.hypot(mean[:, 0], mean[:, 1]), 1e-9)[:, None]
        cos_half = np.clip(np.sum(mean * segment_normals[1:], axis=1), 0.5, 1.0)
        normals[1:-1] = mean / cos_half[:, None]
    return points, normals


def offset_polyline(points: np.ndarray, distance: float) -> np.ndarray:
    """The polyline shifted ``distance`` metres to its left (negative: to its right)."""
    points, normals = polyline_normals(points)
    return points + normals * distance


def buffer_polyline(points: np.ndarray, half_width: float) -> np.ndarray:
    """The polygon (K, 2) covering ``half_width`` metres either side of a polyline (a lane's
    area from its centre line), or an empty (0, 2) array for a degenerate line."""
    points, normals = polyline_normals(points)
    if len(points) < 2:
        return np.zeros((0, 2))
    return np.concatenate([points + normals * half_width, (points - normals * half_width)[::-1]])
