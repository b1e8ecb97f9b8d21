"""Leaderboard 1.0 criteria on hand-made straight routes (expectations computed by hand).

The routes run along +x from (0, 0) with 1 m spacing, so route point i is (i, 0) and its
cumulative length is i metres. An ego at x = i + 0.5 has passed point i (dot product 0.5 > 0)
but not point i + 1, so its route completion is i / L * 100.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cogtf_bench.configuration import ConfigError
from cogtf_bench.leaderboard import criteria as C


def straight(length: int, **config) -> C.RouteCriteria:
    xs = np.arange(length + 1, dtype=float)
    points = np.stack([xs, np.zeros_like(xs)], axis=1)
    return C.RouteCriteria(points, xs.copy(), config=C.CriteriaConfig(**config))


def drive_to(
    crit: C.RouteCriteria,
    x_end: float,
    t: float,
    y: float = 0.0,
    speed: float = 10.0,
    dt: float = 0.05,
    dx: float = 0.5,
    **step,
) -> tuple[float, list[C.CriteriaEvent]]:
    """Drive along the route at dx metres per step from the criteria's last x to x_end."""
    events = []
    x = crit._x
    while x < x_end - 1e-9:
        x = min(x + dx, x_end)
        t += dt
        events += crit.step(t, x, y, speed, distance=dx, **step)
    return t, events


# -- route completion ------------------------------------------------------------------------


def test_route_completion_percentage_follows_passed_points():
    crit = straight(100)
    t, events = drive_to(crit, 50.5, 0.0)
    assert events == []
    assert crit.route_index == 50
    assert crit.route_completion == pytest.approx(50.0)
    assert not crit.done and crit.status == "Failed"


def test_completion_needs_more_than_99_percent():
    # 100 m route: at x = 99.5 the ego has passed point 99 -> exactly 99.0 %, not > 99.
    crit = straight(100)
    t, _ = drive_to(crit, 99.5, 0.0)
    assert crit.route_completion == pytest.approx(99.0)
    assert not crit.done
    # Passing the last point: 100 % and 0.2 m from the end -> completed.
    events = crit.step(t + 0.05, 100.2, 0.0, 10.0)
    assert [e.kind for e in events] == ["route_completed"]
    assert events[0].message == "Destination was successfully reached"
    assert crit.done and not crit.ended_early and crit.status == "Completed"
    assert crit.route_completion == 100.0
    assert crit.step(t + 0.1, 101.0, 0.0, 10.0) == []  # a finished route ignores further steps


def test_completion_needs_to_be_within_10_m_of_the_end():
    # 1000 m route driven 9 m to the left of it: at x = 991.5 RC = 99.1 % but the end is
    # sqrt(8.5^2 + 9^2) = 12.4 m away; at x = 995.5 still sqrt(4.5^2 + 81) = 10.06 m;
    # at x = 996.5 sqrt(3.5^2 + 81) = 9.66 m < 10 -> completed.
    crit = straight(1000)
    t, _ = drive_to(crit, 995.5, 0.0, y=9.0)
    assert crit.route_completion == pytest.approx(99.5)
    assert not crit.done
    t, events = drive_to(crit, 996.5, t, y=9.0)
    assert crit.done and crit.status == "Completed"
    assert events[-1].kind == "route_completed"


def test_route_shorter_window_loses_track_of_a_teleporting_ego():
    # The completion window (2 points, as the leaderboard) cannot jump 10 m in one step.
    crit = straight(100)
    crit.step(0.05, 10.5, 0.0, 10.0)
    assert crit.route_index == 2


# -- early ends -------------------------------------------------------------------------------


def test_deviation_30_m_ends_the_route():
    crit = straight(100)
    t, _ = drive_to(crit, 20.5, 0.0)
    # 29.9 m to the side: nearest point 20 or 21 is sqrt(0.5^2 + 29.9^2) = 29.904 m < 30 away.
    assert crit.step(t + 0.05, 20.5, 29.9, 5.0) == []
    events = crit.step(t + 0.1, 20.5, 30.0, 5.0)
    assert [e.kind for e in events] == ["route_dev"]
    assert events[0].message == "Agent deviated from the route at (x=20.5, y=30.0, z=0.0)"
    assert crit.done and crit.ended_early and crit.reason == "route_dev"
    assert crit.status == "Failed - Agent deviated from the route"
    record = crit.record("RouteScenario_0", 0, 10.0, 1.0)
    assert record["status"] == "Failed - Agent deviated from the route"
    assert record["scores"]["score_route"] == pytest.approx(20.0)
    assert record["infractions"]["route_dev"] == [events[0].message]


def test_deviation_by_30_percent_of_route_driven_15_m_away():
    # Driving 20 m beside a 100 m route: each 1 m of progress counts as "out of the safe route"
    # (>= 15 m away); once it exceeds 30 % (31 m, at x = 31) the route ends. The completion
    # index at x = 31.0 is 30 (the dot product with point 31 is 0, not > 0).
    crit = straight(100)
    t = 0.0
    for x in range(0, 31):
        t += 0.05
        assert crit.step(t, float(x), 20.0, 20.0) == [], x
    events = crit.step(t + 0.05, 31.0, 20.0, 20.0)
    assert [e.kind for e in events] == ["route_dev"]
    assert crit.route_completion == pytest.approx(30.0)


def test_blocked_after_180_s_below_0_1_mps():
    crit = straight(1000)  # timeout 805 s, out of the way
    assert crit.step(0.05, 0.5, 0.0, 0.0) == []  # first step: the reference time, 0.05 s
    assert crit.step(100.0, 0.5, 0.0, 0.09) == []
    assert crit.step(180.05, 0.5, 0.0, 0.0) == []  # exactly 180 s below: not yet
    events = crit.step(180.06, 0.5, 0.0, 0.0)
    assert [e.kind for e in events] == ["vehicle_blocked"]
    assert events[0].message == "Agent got blocked at (x=0.5, y=0.0, z=0.0)"
    assert crit.status == "Failed - Agent got blocked"


def test_moving_resets_the_blocked_clock():
    crit = straight(1000)
    crit.step(0.05, 0.5, 0.0, 0.0)
    crit.step(100.0, 0.5, 0.0, 0.1)  # 0.1 m/s is not below the threshold
    assert crit.step(280.0, 0.5, 0.0, 0.0) == []
    assert [e.kind for e in crit.step(280.01, 0.5, 0.0, 0.0)] == ["vehicle_blocked"]


def test_timeout_is_0_8_s_per_metre_plus_5_s():
    crit = straight(100)
    assert crit.timeout_s == 85  # int(0.8 * 100 + 5)
    t, _ = drive_to(crit, 10.5, 0.0)  # first step at t = 0.05: elapsed 0 there
    assert crit.step(85.05, 10.5, 0.0, 1.0) == []  # elapsed 85.0, not > 85
    events = crit.step(85.1, 10.5, 0.0, 1.0)
    assert [e.kind for e in events] == ["route_timeout"]
    assert events[0].message == "Route timeout."
    record = crit.record("r", 3, 85.1, 2.0)
    assert record["status"] == "Failed - Agent timed out"
    assert record["scores"]["score_route"] == pytest.approx(10.0)
    assert record["infractions"]["route_timeout"] == ["Route timeout."]


def test_timeout_truncates_like_estimate_route_timeout():
    # A 100.99 m dense route: int(0.8 * 100.99 + 5) = int(85.792) = 85 s, counted from the
    # first step (the leaderboard's TimeOut takes its start time on the tree's first tick).
    xs = np.arange(101, dtype=float)
    xs[-1] = 100.99
    points = np.stack([xs, np.zeros_like(xs)], axis=1)
    crit = C.RouteCriteria(points, xs.copy())
    assert crit.progress.total == pytest.approx(100.99)
    assert crit.timeout_s == 85
    assert crit.step(1.0, 0.5, 0.0, 1.0) == []  # the first step: elapsed 0
    assert crit.step(85.95, 0.5, 0.0, 1.0) == []  # elapsed 84.95
    assert [e.kind for e in crit.step(86.05, 0.5, 0.0, 1.0)] == ["route_timeout"]  # 85.05


def test_route_ending_criteria_on_the_same_step_are_all_recorded():
    # Timeout and deviation fire on one step: both recorded, the status is the deviation
    # (compute_route_statistics sets "timed out" first, the criteria's events then override).
    crit = straight(100, seconds_per_metre=0.1, timeout_offset_s=0.0)  # 10 s
    crit.step(0.05, 0.5, 0.0, 5.0)
    events = crit.step(10.1, 0.5, 40.0, 5.0)
    assert [e.kind for e in events] == ["route_timeout", "route_dev"]
    record = crit.record("r", 0, 10.1, 1.0)
    assert record["status"] == "Failed - Agent deviated from the route"
    assert record["infractions"]["route_timeout"] == ["Route timeout."]
    assert len(record["infractions"]["route_dev"]) == 1
    # Completion and timeout on one step: completed, and the timeout is in the record too.
    crit = straight(20, seconds_per_metre=0.1, timeout_offset_s=0.0)  # 2 s
    drive_to(crit, 18.5, 0.0)  # 37 steps: t = 1.85
    assert [e.kind for e in crit.step(2.1, 20.2, 0.0, 5.0)] == ["route_completed", "route_timeout"]
    record = crit.record("r", 0, 2.1, 1.0)
    assert record["status"] == "Completed" and record["scores"]["score_route"] == 100.0
    assert record["infractions"]["route_timeout"] == ["Route timeout."]


def test_custom_timeout_config():
    crit = straight(200, seconds_per_metre=0.4, timeout_offset_s=8.0)
    assert crit.timeout_s == pytest.approx(88.0)


def test_invalid_config_names_the_key():
    with pytest.raises(ConfigError, match="completion_window"):
        straight(10, completion_window=0)


# -- collisions -------------------------------------------------------------------------------


def test_collision_message_and_kinds():
    mon = C.CollisionMonitor()
    events = mon.step(1.0, 1.0, 2.0, [("veh12", "vehicle", 1.5, 2.0)])
    assert events[0].kind == "collisions_vehicle"
    assert events[0].message == (
        "Agent collided against object with type=vehicle and id=veh12 at (x=1.0, y=2.0, z=0.0)"
    )
    assert (events[0].other_x, events[0].other_y) == (1.5, 2.0)
    ped = mon.step(2.0, 20.0, 0.0, [("p1", "pedestrian", 20, 0)])
    assert ped[0].kind == "collisions_pedestrian"
    assert mon.step(3.0, 40.0, 0.0, [("pole", "layout", 40, 0)])[0].kind == "collisions_layout"
    with pytest.raises(ValueError, match="unknown collision kind"):
        mon.step(4.0, 60.0, 0.0, [("x", "building", 60, 0)])


def test_same_actor_in_continuous_contact_counts_once_within_5_s():
    mon = C.CollisionMonitor()
    n = sum(
        len(mon.step(0.05 * k, 0.0, 0.0, [("veh1", "vehicle", 0.0, 0.0)])) for k in range(1, 81)
    )  # 4 s of contact
    assert n == 1


def test_same_actor_counts_again_after_5_s_if_more_than_3_m_away():
    mon = C.CollisionMonitor()
    assert len(mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0)])) == 1
    assert mon.step(3.0, 4.0, 0.0, [("veh1", "vehicle", 4, 0)]) == []  # same id, 2 s later
    assert mon.step(6.0, 4.0, 0.0, [("veh1", "vehicle", 4, 0)]) == []  # 5.0 s: not > 5 s
    # 5.05 s after registration, 4 m from the registered spot (> 3 m, still remembered <= 5 m).
    assert len(mon.step(6.05, 4.0, 0.0, [("veh1", "vehicle", 4, 0)])) == 1
    assert mon.step(6.1, 4.0, 0.0, [("veh1", "vehicle", 4, 0)]) == []
    assert mon.count == 2


def test_same_actor_after_5_s_within_3_m_is_ignored():
    mon = C.CollisionMonitor()
    mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0)])
    assert mon.step(6.5, 2.0, 0.0, [("veh1", "vehicle", 2, 0)]) == []
    assert mon.count == 1


def test_different_actor_within_3_m_of_a_registered_collision_is_ignored():
    mon = C.CollisionMonitor()
    mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0)])
    assert mon.step(1.5, 2.5, 0.0, [("ped7", "pedestrian", 2.5, 0)]) == []
    assert len(mon.step(1.6, 3.5, 0.0, [("ped7", "pedestrian", 3.5, 0)])) == 1


def test_two_contacts_in_one_step_count_once():
    # CARLA registers the ego location, so the second contact is 0 m from the first.
    mon = C.CollisionMonitor()
    events = mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0), ("ped1", "pedestrian", 0, 0)])
    assert [e.other_id for e in events] == ["veh1"]


def test_collision_area_is_forgotten_beyond_5_m():
    mon = C.CollisionMonitor()
    mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0)])
    mon.step(2.0, 4.9, 0.0, [])  # still within 5 m: remembered
    assert mon.step(3.0, 1.0, 0.0, [("veh2", "vehicle", 1, 0)]) == []
    mon.step(4.0, 5.5, 0.0, [])  # farther than 5 m: forgotten
    assert len(mon.step(5.0, 1.0, 0.0, [("veh2", "vehicle", 1, 0)])) == 1


def test_layout_hits_are_deduplicated_by_distance_only():
    # Scraping a wall for 4 s at 5 m/s (0.25 m per step, contact every step): the wall is one
    # map object (id 0 in CARLA, never remembered), so a new collision counts each time the ego
    # is more than 3 m from every registered spot: at x = 0, 3.25, 6.5, ..., 19.5 -> 7.
    mon = C.CollisionMonitor()
    times = [e.time for k in range(80) for e in mon.step(
        0.05 * (k + 1), 0.25 * k, 0.0, [("wall_3", "layout", 0.25 * k, 1.0)])]  # fmt: skip
    assert len(times) == 7
    assert times[1] == pytest.approx(0.05 * 14)  # x = 3.25 m


def test_a_pole_does_not_make_the_vehicle_met_before_count_again():
    mon = C.CollisionMonitor()
    assert len(mon.step(1.0, 0.0, 0.0, [("veh1", "vehicle", 0, 0)])) == 1
    assert len(mon.step(2.0, 4.0, 0.0, [("pole_9", "layout", 4, 1)])) == 1
    # veh1 again 4 m on (> 3 m from both spots), 1 s after the pole: still the last id.
    assert mon.step(3.0, 8.0, 0.0, [("veh1", "vehicle", 8, 0)]) == []
    # The pole hit restarted the 5 s clock: at t = 6.5 (5.5 s after veh1, 4.5 s after the
    # pole) veh1 is still remembered; at t = 7.05 it is forgotten and counts.
    assert mon.step(6.5, 12.0, 0.0, [("veh1", "vehicle", 12, 0)]) == []
    assert len(mon.step(7.05, 12.0, 0.0, [("veh1", "vehicle", 12, 0)])) == 1
    assert mon.count == 3


def test_collisions_do_not_end_the_route():
    crit = straight(100)
    events = crit.step(0.05, 5.5, 0.0, 5.0, contacts=[("veh1", "vehicle", 6.0, 0.0)])
    assert [e.kind for e in events] == ["collisions_vehicle"]
    assert not crit.done


# -- red lights and stop signs ----------------------------------------------------------------


def test_red_light_counts_red_only_and_skips_the_last_light_run():
    crit = straight(200)
    t, ev = drive_to(crit, 10.5, 0.0, red_light_crossings=())
    assert (
        crit.step(t, 11.0, 0, 5, red_light_crossings=[("tls_1:e1", "e1_0", "y", 12.0, 3.5)]) == []
    )
    assert (
        crit.step(t, 11.5, 0, 5, red_light_crossings=[("tls_1:e1", "e1_0", "G", 12.0, 3.5)]) == []
    )
    assert (
        crit.step(t, 12.0, 0, 5, red_light_crossings=[("tls_1:e1", "e1_0", "s", 12.0, 3.5)]) == []
    )
    events = crit.step(t, 12.5, 0, 5, red_light_crossings=[("tls_3:e3", "e3_0", "r", 12.0, 3.5)])
    assert [e.message for e in events] == [
        "Agent ran a red light tls_3:e3 at (x=12.0, y=3.5, z=0.0)"
    ]
    # The same light while the tail is still on its line, or on its next lane: not again.
    assert crit.step(t, 13.0, 0, 5, red_light_crossings=[("tls_3:e3", "e3_1", "r", 12, 3.5)]) == []
    # Red-yellow ('u', red in CARLA's cycle) of another light counts.
    assert len(crit.step(t, 13.5, 0, 5, red_light_crossings=[("tls_4:e4", "e4_0", "u", 1, 1)])) == 1
    # tls_3 again once another light was run last: counts again (only the last id is skipped).
    t, _ = drive_to(crit, 70.5, t)
    assert (
        len(crit.step(t, 71.0, 0, 5, red_light_crossings=[("tls_3:e3", "e3_0", "r", 12, 3)])) == 1
    )
    assert (
        len(crit.step(t, 90.0, 0, 5, red_light_crossings=[("tls_3:e3", "e3_0", "r", 12, 3)])) == 0
    )
    assert crit.red_lights.count == 3


def test_stop_violations_are_counted_as_given():
    crit = straight(100)
    events = crit.step(0.05, 1.0, 0.0, 5.0, stop_violations=[("stop_2", 3.0, 4.0)])
    assert events[0].kind == "stop_infraction"
    assert events[0].message == "Agent ran a stop with id=stop_2 at (x=3.0, y=4.0, z=0.0)"


# -- outside route lanes and the record ----------------------------------------------------------


def test_outside_lanes_percentage_of_the_completed_route_with_infractions():
    # Drive x = 0.5, 1.5, ..., 50.5 on a 100 m route (1 m of progress per step after the first),
    # outside the route lanes for the 10 steps reaching x = 11.5 .. 20.5 -> 10 m outside of the
    # 50 m completed: 20 % (the leaderboard's denominator is the completed route, not 100 m).
    crit = straight(100)
    t = 0.0
    for k in range(0, 51):
        t += 0.05
        contacts = [("veh5", "vehicle", k + 1.0, 0.0)] if k == 30 else ()
        crossings = [("tls_0", "e_0", "r", 40.0, 2.0)] if k == 40 else ()
        events = crit.step(
            t,
            k + 0.5,
            0.0,
            20.0,
            distance=1.0,
            outside_lanes=11 <= k <= 20,
            contacts=contacts,
            red_light_crossings=crossings,
        )
        assert all(e.kind != "outside_route_lanes" for e in events)
    assert crit.route_completion == pytest.approx(50.0)
    final = crit.finish()  # the env stops the episode; the outside-lanes event comes now
    assert [e.kind for e in final] == ["outside_route_lanes"]
    assert final[0].message == (
        "Agent went outside its route lanes for about 10.0 meters (20.0% of the completed route)"
    )
    assert final[0].value == pytest.approx(20.0)
    assert crit.finish() == []  # once
    record = crit.record("RouteScenario_1", 1, t, 0.5)
    # P = 0.6 (vehicle) * 0.7 (red light) * (1 - 20/100) = 0.336; DS = 50 * 0.336 = 16.8
    assert record["scores"]["score_penalty"] == pytest.approx(0.336)
    assert record["scores"]["score_composed"] == pytest.approx(16.8)
    assert record["status"] == "Failed"
    assert record["meta"]["distance_driven_m"] == pytest.approx(51.0)
    assert len(record["infractions"]["outside_route_lanes"]) == 1


def lane(lane_id, yaw_deg, outside=False, junction=False):
    return C.LanePosition(lane_id, junction, math.radians(yaw_deg), outside)


def test_outside_lanes_wrong_lane_toggles_like_the_leaderboard():
    # 1 m of progress per step along +x. Steps 0-4 on e1_0 (east, the ego heads east), 5-9 on
    # the opposite lane -e1_0 (west: a 180 deg jump toggles "wrong" on), 10-14 back on e1_0
    # (toggles off), 15-19 on the same-direction lane e1_1 of an edge off the route (a lane
    # change, not wrong), 20-24 a junction, 25-29 a westbound lane entered from the junction
    # while heading east (more than 120 deg: wrong), 30-34 off the road (outside).
    crit = straight(100)
    plan = (
        [lane("e1_0", 0)] * 5 + [lane("-e1_0", 180)] * 5 + [lane("e1_0", 0)] * 5
        + [lane("e1_1", 2)] * 5 + [lane("", 0, junction=True)] * 5 + [lane("e2_0", 175)] * 5
        + [lane("e3_0", 0, outside=True)] * 5 + [lane("e3_0", 0)] * 6
    )  # fmt: skip
    t = 0.0
    wrong = []
    for k, position in enumerate(plan):
        t += 0.05
        crit.step(t, k + 0.5, 0.0, 10.0, distance=1.0, outside_lanes=position, yaw=0.0)
        wrong.append(crit.outside_lanes.wrong_lane_active or crit.outside_lanes.outside_active)
    assert [k for k, w in enumerate(wrong) if w] == [*range(5, 10), *range(25, 35)]
    # 15 steps of 1 m outside over 40 m of route completed (points 0..40): 37.5 %.
    assert crit.outside_lanes.percentage == pytest.approx(15 / 40 * 100)


def test_outside_lanes_index_follows_its_own_window_of_3_points():
    crit = straight(100)
    crit.step(0.05, 0.5, 0.0, 1.0, outside_lanes=lane("e_0", 0, outside=True))
    crit.step(0.10, 10.5, 0.0, 1.0, outside_lanes=lane("e_0", 0, outside=True))
    # From index 0 the window reaches points 1..3 only: 3 m counted (RouteCompletionTest's
    # window of 2 moved its own index to 2).
    assert crit.outside_lanes.outside_m == pytest.approx(3.0)
    assert crit.route_index == 2


def test_record_with_several_infractions_on_a_completed_route():
    # 2 vehicle + 1 pedestrian collision + 1 red light, completed: P = 0.6^2 * 0.5 * 0.7 = 0.126
    crit = straight(100)
    feed = {
        10: {"contacts": [("veh1", "vehicle", 10, 0)]},
        30: {"contacts": [("veh2", "vehicle", 30, 0)]},
        50: {"contacts": [("ped1", "pedestrian", 50, 0)]},
        70: {"red_light_crossings": [("tls_9", "e_0", "r", 70.0, 0.0)]},
    }
    t = 0.0
    kinds = []
    for k in range(0, 101):
        t += 0.05
        kinds += [e.kind for e in crit.step(t, k + 0.2, 0.0, 20.0, distance=1.0, **feed.get(k, {}))]
    assert kinds == [
        "collisions_vehicle",
        "collisions_vehicle",
        "collisions_pedestrian",
        "red_light",
        "route_completed",
    ]
    record = crit.record("RouteScenario_2", 2, t, 1.5)
    assert record["status"] == "Completed"
    assert record["scores"] == pytest.approx(
        {"score_route": 100.0, "score_penalty": 0.126, "score_composed": 12.6}
    )
    assert record["num_infractions"] == 4
    assert record["meta"]["route_length"] == pytest.approx(100.0)
    assert set(record["infractions"]) == {
        "collisions_layout",
        "collisions_pedestrian",
        "collisions_vehicle",
        "outside_route_lanes",
        "red_light",
        "route_dev",
        "route_timeout",
        "stop_infraction",
        "vehicle_blocked",
    }


def test_a_crashed_route_keeps_the_completion_it_reached():
    # Crash at RC 60 % after one vehicle collision: R 60, IP 0.6, DS 36 (the leaderboard's
    # compute_route_statistics reads the criteria as they stood when the agent crashed).
    crit = straight(100)
    drive_to(crit, 20.5, 0.0)
    crit.step(1.0, 21.0, 0.0, 5.0, contacts=[("veh7", "vehicle", 22.0, 0.0)])
    drive_to(crit, 60.5, 1.0)
    for status in ("Failed - Agent crashed", "Failed - Simulation crashed"):
        record = crit.record("r", 0, 3.0, 3.0, status_override=status)
        assert record["status"] == status
        assert record["scores"] == pytest.approx(
            {"score_route": 60.0, "score_penalty": 0.6, "score_composed": 36.0}
        )


def test_repeated_route_points_and_curves_are_handled():
    # An L-shaped route with a duplicated corner point.
    pts = (
        [(float(i), 0.0) for i in range(11)]
        + [(10.0, 0.0)]
        + [(10.0, float(j)) for j in range(1, 11)]
    )
    pts = np.array(pts)
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    crit = C.RouteCriteria(pts, cum)
    assert crit.route_length == pytest.approx(20.0)
    t = 0.0
    for x in np.arange(0.25, 10.0, 0.5):
        t += 0.05
        crit.step(t, float(x), 0.0, 10.0)
    for y in np.arange(0.25, 10.5, 0.5):
        t += 0.05
        crit.step(t, 10.0, float(y), 10.0)
    assert crit.done and crit.status == "Completed"
    assert math.isclose(crit.route_completion, 100.0)


def test_record_mid_route_is_a_snapshot():
    crit = straight(100)
    t = 0.0
    for k in range(0, 21):
        t += 0.05
        crit.step(t, k + 0.5, 0.0, 20.0, distance=1.0, outside_lanes=k >= 16)
    snap = crit.record("r", 0, t, 0.1)  # 5 m outside of 20 m completed: 25 %
    assert snap["scores"]["score_penalty"] == pytest.approx(0.75)
    for k in range(21, 41):
        t += 0.05
        crit.step(t, k + 0.5, 0.0, 20.0, distance=1.0, outside_lanes=False)
    final = crit.finish()  # 5 m of 40 m: 12.5 %, issued once at the end
    assert [e.value for e in final] == [pytest.approx(12.5)]
    assert crit.record("r", 0, t, 0.2)["infractions"]["outside_route_lanes"] == [final[0].message]


# -- red-light encounters (not a leaderboard criterion) ---------------------------------------


def test_an_encounter_is_counted_once_per_approach_within_the_distance_on_red_or_yellow():
    monitor = C.RedLightEncounterMonitor(distance_m=10.0)
    assert not monitor.step("tls_1:e1_0", 10.5, "r")  # red, but still beyond 10 m
    assert not monitor.step("tls_1:e1_0", 9.0, "G")  # near, but green
    assert monitor.step("tls_1:e1_0", 8.0, "y")  # yellow near the line: an encounter
    assert not monitor.step("tls_1:e1_0", 3.0, "r")  # the same approach: once
    assert not monitor.step("", math.inf, "")  # passed: no light ahead
    assert not monitor.step("tls_2:e2_0", 5.0, "s")  # green-with-stop is not red
    assert monitor.step("tls_2:e2_0", 4.0, "u")  # red-yellow counts
    assert monitor.step("tls_1:e1_0", 2.0, "r")  # a new passage of the first approach counts again
    assert monitor.count == 3


def test_the_route_record_carries_the_encounters_in_meta():
    crit = straight(100)
    t, _ = drive_to(crit, 5.5, 0.0)
    crit.light_ahead("tls_1:e1_0", 4.5, "r")
    crit.light_ahead("tls_1:e1_0", 4.0, "r")
    record = crit.record("r", 0, t, 0.0)
    assert record["meta"]["red_light_encounters"] == 1
    assert record["infractions"]["red_light"] == []  # an encounter is no infraction
    assert (
        C.RouteCriteria(*_straight_points(10)).record("r", 0, 0.0, 0.0)["meta"][
            "red_light_encounters"
        ]
        == 0
    )


def test_a_static_prop_is_a_layout_collision_remembered_by_its_id():
    # CARLA's S3 blocker is a static.prop.* actor: a layout collision (0.65), with an id of its
    # own, so staying in contact with it does not count again once the ego has moved 3 m on.
    mon = C.CollisionMonitor()
    first = mon.step(1.0, 0.0, 0.0, [("scenario_parked1", "static", 1.0, 0.0)])
    assert [e.kind for e in first] == ["collisions_layout"]
    assert "type=static and id=scenario_parked1" in first[0].message
    assert mon.step(2.0, 3.5, 0.0, [("scenario_parked1", "static", 4.0, 0.0)]) == []
    # A map object (id 0 in CARLA) is not remembered: the same pole 3.5 m on counts again.
    mon = C.CollisionMonitor()
    mon.step(1.0, 0.0, 0.0, [("pole", "layout", 1.0, 0.0)])
    assert len(mon.step(2.0, 3.5, 0.0, [("pole", "layout", 4.0, 0.0)])) == 1


def run_lanes(plan, continues=None):
    """Wrong-lane flags of an ego heading east at 1 m per step through ``plan``."""
    mon = C.OutsideLanesMonitor(straight(100).progress, continues=continues)
    wrong = []
    for k, position in enumerate(plan):
        mon.step(k + 0.5, 0.0, 0.0, position, 1.0)
        wrong.append(mon.wrong_lane_active)
    return wrong


def test_a_node_joining_two_roads_is_a_plain_road_change_for_the_wrong_lane_rule():
    # Wrong-way on the opposite lane -a_0 (toggled on), through a node that only joins road a to
    # road b, out on -b_0, which carries -a_0's direction on: CARLA resets at a road change
    # (the waypoints' directions are continuous), where a junction would keep it wrong (the
    # ego heads 180 deg against -b_0).
    join = C.LanePosition("", True, 0.0, False, joins_roads=True)
    continues = {("-a_0", "-b_0"), ("a_0", "b_0")}.__contains__
    plan = [lane("a_0", 0)] * 2 + [lane("-a_0", 180)] * 2 + [join] * 2 + [lane("-b_0", 180)] * 2
    assert run_lanes(plan, lambda p, q: continues((p, q))) == [False] * 2 + [True] * 4 + [False] * 2
    real_junction = [lane("", 0, junction=True)] * 2
    plan = [lane("a_0", 0)] * 2 + [lane("-a_0", 180)] * 2 + real_junction + [lane("-b_0", 180)] * 2
    assert (
        run_lanes(plan, lambda p, q: continues((p, q)))
        == [False] * 2 + [True] * 2 + [False] * 2 + [True] * 2
    )
    # Coming out of the node on the other direction's lanes toggles, as a 180 deg jump does.
    plan = [lane("a_0", 0)] * 2 + [join] * 2 + [lane("-b_0", 180)] * 2
    assert run_lanes(plan, lambda p, q: continues((p, q))) == [False] * 4 + [True] * 2


# -- the rules on a fake map (no SUMO, no road network): cogtf_bench/world/route_map.py ------


class FakeMap:
    """A :class:`RouteMap` of two straight two-way roads along +x joined by a node at
    x = 40..50: eastbound lanes ``a_0`` / ``b_0`` at y in [-1.75, 1.75], westbound ``-a_0`` /
    ``-b_0`` at y in [1.75, 5.25]; a stop line across ``b_0`` at x = 60 (light ``tls:b``)."""

    def lane_position(self, x, y, allowed_m=1.3):
        if 40.0 <= x < 50.0 and -1.75 <= y <= 5.25:
            return C.LanePosition("", True, 0.0, False, joins_roads=True)
        road = "a" if x < 40.0 else "b"
        if y > 1.75:
            return C.LanePosition(f"-{road}_0", False, math.pi, y > 5.25 + allowed_m)
        return C.LanePosition(f"{road}_0", False, 0.0, y < -1.75 - allowed_m)

    def lanes_continue(self, lane_a, lane_b):
        return {lane_a, lane_b} in ({"a_0", "b_0"}, {"-a_0", "-b_0"})

    def stop_line_crossings(self, x, y, yaw, half_length, signals, route_links):
        close, far = x - 0.8 * half_length, x - (half_length + 1.0)
        if far <= 60.0 <= close and -1.75 <= y <= 1.75 and math.cos(yaw) > 0:
            return [("tls:b", "b_0", signals("tls")[route_links.get("b_0", 0)], 60.0, 0.0)]
        return []


def drive_on_map(fake, ys, signal="G"):
    """The ego heading east at 1 m per step, at y = ys(x); the criteria fed the map's facts."""
    crit = C.RouteCriteria(*_straight_points(100), route_map=fake)
    t = 0.0
    for k in range(90):
        x = k + 0.5
        t += 0.05
        crossings = fake.stop_line_crossings(x, ys(x), 0.0, 2.45, lambda _: signal, {"b_0": 0})
        crit.step(t, x, ys(x), 10.0, distance=1.0, outside_lanes=fake.lane_position(x, ys(x)),
                  red_light_crossings=crossings, yaw=0.0)  # fmt: skip
    return crit


def _straight_points(length):
    xs = np.arange(length + 1, dtype=float)
    return np.stack([xs, np.zeros_like(xs)], axis=1), xs.copy()


def test_encounter_distance_must_not_be_negative():
    with pytest.raises(ConfigError, match="encounter_distance_m"):
        C.CriteriaConfig(encounter_distance_m=-1.0).validate()


def test_outside_lanes_on_a_fake_map_wrong_way_until_the_road_change():
    # On the westbound lane from x = 10 (a 180 deg jump: wrong) through the node that only joins
    # the roads, on along -b_0 (which carries -a_0's direction on: CARLA's road change resets).
    crit = drive_on_map(FakeMap(), lambda x: 3.5 if x >= 10 else 0.0)
    # Wrong from 10 to the node's end at 50: 40 m of the 89 m completed.
    assert crit.outside_lanes.percentage == pytest.approx(40 / 89 * 100)
    assert len(crit.infractions()["outside_route_lanes"]) == 1


def test_red_light_on_a_fake_map_counts_the_tail_crossing_on_red_only():
    assert len(drive_on_map(FakeMap(), lambda x: 0.0, "r").infractions()["red_light"]) == 1
    assert drive_on_map(FakeMap(), lambda x: 0.0, "y").infractions()["red_light"] == []
