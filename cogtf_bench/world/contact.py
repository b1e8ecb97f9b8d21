"""Rigid contact for the ego: what it hits stops it, and what it hits stops too.

The ego is a kinematic bicycle (:mod:`cogtf_bench.world.ego`) for free driving. After each of its
steps :class:`EgoContact` checks the new pose against everything solid — the town's static layout
(buildings, walls, poles, signs, tree trunks, parked cars) and vehicles (cars, trucks, bicycles,
scenario props) — and, as a rigid body would:

- a move *into* something is cut at the contact: the pose goes back along the step to the last
  point where the ego's solid core (its box less ``skin``) is clear, and its speed drops to 0;
- something that moved into the ego (a vehicle driving into it) pushes it out of the overlap
  along the shortest way (at most ``max_push`` m per step), and its speed drops to 0;
- a move that leaves an existing overlap (backing off is impossible, but steering away is not)
  is kept.

The ego's full box then still touches what it hit by up to ``skin``, so the leaderboard's
collision criterion (which tests the full box) sees the contact, and sees it as *one* collision
while the ego stays there (its de-duplication by place). Pedestrians do not block the car (a
2-tonne car is not stopped by a person); they, and the vehicles hit, are reported so that the
world stops them (:class:`ContactHolds`).

Boxes are ``(cx, cy, yaw, half_length, half_width)``, world frame, metres and radians.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from cogtf_bench.geometry import Box, boxes_overlap_many
from cogtf_bench.world.actors import KIND_PEDESTRIAN, ActorSnapshot
from cogtf_bench.world.ego import EgoState

SKIN = 0.05  # m: how far the ego's box may rest inside what it touches
MAX_PUSH = 0.5  # m per step: a push-out never teleports the ego
CONTACT_RANGE = 12.0  # m: actors farther than this cannot touch the ego (longest bus + ego)
_LONGEST_HALF_DIAGONAL = 6.5  # m: a 12 m bus's, plus a margin
_NONE = np.zeros(0, dtype=np.int64)
_BISECTIONS = 8  # the contact point to 1/256 of a step (< 1 cm at 20 m/s)


def penetration(a: Box, b: Box) -> tuple[float, float, float]:
    """How deep boxes ``a`` and ``b`` overlap (m, 0 if they do not) and the unit direction
    (ux, uy) in which moving ``a`` by that depth separates them (separating-axis test)."""
    ax, ay, ayaw, ahl, ahw = a
    bx, by, byaw, bhl, bhw = b
    dx, dy = bx - ax, by - ay
    ac, as_ = math.cos(ayaw), math.sin(ayaw)
    bc, bs = math.cos(byaw), math.sin(byaw)
    best, best_axis = math.inf, (1.0, 0.0)
    for ux, uy in ((ac, as_), (-as_, ac), (bc, bs), (-bs, bc)):
        along = dx * ux + dy * uy
        ra = ahl * abs(ac * ux + as_ * uy) + ahw * abs(-as_ * ux + ac * uy)
        rb = bhl * abs(bc * ux + bs * uy) + bhw * abs(-bs * ux + bc * uy)
        depth = ra + rb - abs(along)
        if depth <= 0.0:
            return 0.0, 0.0, 0.0
        if depth < best:
            # Move a away from b along this axis.
            best, best_axis = depth, ((-ux, -uy) if along > 0 else (ux, uy))
    return best, best_axis[0], best_axis[1]


def _within_reach(actors: ActorSnapshot, x: float, y: float, radius: float) -> np.ndarray:
    """Indices of actors whose bounding circle reaches the circle of ``radius`` m round (x, y):
    the only ones whose boxes can touch the ego's (the box test is the costly part)."""
    if not len(actors):
        return _NONE
    boxes = actors.boxes
    d2 = (boxes[:, 0] - x) ** 2 + (boxes[:, 1] - y) ** 2
    if d2.min() > (radius + _LONGEST_HALF_DIAGONAL) ** 2:
        return _NONE  # the usual case, in three array operations
    reach = radius + np.hypot(boxes[:, 3], boxes[:, 4])
    return np.flatnonzero(d2 <= reach * reach)


class EgoContact:
    """Cuts the ego's moves at what it hits (see the module docstring).

    Args:
        half_length, half_width: the ego's box, m.
        static_overlapping: the static obstacles' query — indices of those whose footprint
            intersects a box (``StaticLayout.overlapping``, ``RoadsideObjects.overlapping``).
        static_boxes: (N, 5) the static obstacles' footprints, indexed as that query answers.
        skin, max_push: m (module constants by default).
    """

    def __init__(
        self,
        half_length: float,
        half_width: float,
        static_overlapping: Callable[[Box], Sequence[int]],
        static_boxes: np.ndarray,
        skin: float = SKIN,
        max_push: float = MAX_PUSH,
    ) -> None:
        self._core = (half_length - skin, half_width - skin)
        self._full = (half_length, half_width)
        self._radius = math.hypot(half_length, half_width)
        self._static_overlapping = static_overlapping
        self._static_boxes = np.asarray(static_boxes, dtype=np.float64).reshape(-1, 5)
        self.max_push = max_push
        self.blocked = False  # whether the last resolve() cut or pushed the ego

    def _solid(
        self, actors: ActorSnapshot, state: EgoState, before: tuple[float, float, float]
    ) -> np.ndarray:
        """(M, 5) boxes of the solid obstacles (static ones and vehicles) that the ego's core
        can meet on its way from ``before`` to ``state``."""
        bx, by, _ = before
        hl, hw = self._core
        step = math.hypot(state.x - bx, state.y - by)
        # A box round both poses (the step turns the ego by a few degrees at most).
        swept = (0.5 * (state.x + bx), 0.5 * (state.y + by), state.yaw,
                 hl + 0.5 * step + 0.5, hw + 0.5)  # fmt: skip
        rows = [self._static_boxes[list(self._static_overlapping(swept))]]
        near = _within_reach(actors, swept[0], swept[1], math.hypot(swept[3], swept[4]))
        near = near[actors.kinds[near] != KIND_PEDESTRIAN]
        if len(near):
            boxes = actors.boxes[near]
            rows.append(boxes[boxes_overlap_many(swept, boxes)])
        return np.concatenate(rows) if len(rows) > 1 else rows[0]

    def _core_touches(self, state: EgoState, actors: ActorSnapshot) -> bool:
        core = (state.x, state.y, state.yaw, *self._core)
        if len(self._static_overlapping(core)):
            return True
        near = _within_reach(actors, state.x, state.y, self._radius)
        near = near[actors.kinds[near] != KIND_PEDESTRIAN]
        return bool(len(near)) and bool(boxes_overlap_many(core, actors.boxes[near]).any())

    def _depth(self, solid: np.ndarray, x: float, y: float, yaw: float) -> float:
        """The deepest overlap (m) of the ego's core at (x, y, yaw) with ``solid``."""
        core = (x, y, yaw, *self._core)
        # Few boxes (the usual one or two): the scalar test is cheaper than numpy's.
        return max((penetration(core, tuple(box))[0] for box in solid.tolist()), default=0.0)

    def resolve(
        self, state: EgoState, before: tuple[float, float, float], actors: ActorSnapshot,
        dt: float,
    ) -> bool:  # fmt: skip
        """Correct ``state`` (the pose after a free step from ``before`` = (x, y, yaw)) for
        contact with the static obstacles and ``actors``; True if the ego was stopped."""
        self.blocked = False
        if not self._core_touches(state, actors):
            return False  # the hot path: nothing solid under the ego
        solid = self._solid(actors, state, before)
        depth = self._depth(solid, state.x, state.y, state.yaw)
        if depth <= 0.0:
            return False
        bx, by, byaw = before
        depth_before = self._depth(solid, bx, by, byaw)
        if depth <= depth_before + 1e-9 and depth_before > 0.0:
            return False  # leaving (or not deepening) an overlap that was already there
        # Back along the step to the last pose no deeper than before (clear if it was clear).
        dyaw = math.remainder(state.yaw - byaw, 2.0 * math.pi)
        lo, hi = 0.0, 1.0
        for _ in range(_BISECTIONS):
            mid = 0.5 * (lo + hi)
            probe = self._depth(
                solid, bx + mid * (state.x - bx), by + mid * (state.y - by), byaw + mid * dyaw
            )
            if probe <= depth_before + 1e-9:
                lo = mid
            else:
                hi = mid
        state.x, state.y = bx + lo * (state.x - bx), by + lo * (state.y - by)
        state.yaw = math.remainder(byaw + lo * dyaw, 2.0 * math.pi)
        if depth_before > 0.0:
            self._push_out(state, solid)
        state.acceleration = -state.speed / dt
        state.speed = 0.0
        self.blocked = True
        return True

    def _push_out(self, state: EgoState, solid: np.ndarray) -> None:
        """Move the ego out of what overlaps its core, along each overlap's shortest way."""
        core = (state.x, state.y, state.yaw, *self._core)
        push_x = push_y = 0.0
        for box in solid.tolist():
            depth, ux, uy = penetration(core, tuple(box))
            push_x += depth * ux
            push_y += depth * uy
        norm = math.hypot(push_x, push_y)
        if norm > self.max_push:
            push_x, push_y = push_x * self.max_push / norm, push_y * self.max_push / norm
        state.x += push_x
        state.y += push_y

    def touching(self, state: EgoState, actors: ActorSnapshot) -> list[int]:
        """Indices of ``actors`` (vehicles and pedestrians) that the ego's full box touches."""
        near = _within_reach(actors, state.x, state.y, self._radius)
        if not len(near):
            return []
        box = (state.x, state.y, state.yaw, *self._full)
        return [int(i) for i in near[boxes_overlap_many(box, actors.boxes[near])]]


class ContactHolds:
    """Stops the actors the ego hit for ``hold_s`` seconds from the first contact.

    A hit vehicle stops rather than driving on through the ego; it is not held for as long as
    it touches, since a vehicle that cannot move and an ego that cannot pass through it would
    stand locked together for ever. Once let go it is not stopped again until it has been clear
    of the ego for a step. ``stop(actor_id, kind)`` and ``release(actor_id, kind)`` are the
    world's (SUMO's) ways to do it.
    """

    def __init__(
        self,
        stop: Callable[[str, int], None],
        release: Callable[[str, int], None],
        hold_s: float = 2.0,
    ) -> None:
        self._stop, self._release = stop, release
        self.hold_s = hold_s
        self.held: dict[str, tuple[int, float]] = {}  # id -> (kind, release time)
        self._let_go: set[str] = set()  # released while still touching

    def update(self, ids: Sequence[str], kinds: Sequence[int], time: float) -> None:
        """Stop the newly touched ``ids`` (touching now) and release holds older than
        ``hold_s``."""
        touching = set(ids)
        self._let_go &= touching
        for actor_id, kind in zip(ids, kinds, strict=True):
            if actor_id not in self.held and actor_id not in self._let_go:
                self._stop(actor_id, int(kind))
                self.held[actor_id] = (int(kind), time + self.hold_s)
        for actor_id, (kind, until) in list(self.held.items()):
            if until <= time:
                del self.held[actor_id]
                self._release(actor_id, kind)
                if actor_id in touching:
                    self._let_go.add(actor_id)
