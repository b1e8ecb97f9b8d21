"""The expert in the real world (SUMO, the real env): it completes a route in traffic, stops for
a red light before the stop line and goes on green, and stops for a car and a pedestrian."""

import math

import numpy as np
import pytest

from cogtf_bench.configuration import ConfigError
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import run_episode
from cogtf_bench.expert import ExpertAgent, ExpertConfig
from cogtf_bench.expert.agent import load_expert_config
from cogtf_bench.planning.route_files import RouteDefinition, write_routes
from cogtf_bench.resources import agents_dir
from cogtf_bench.world.light_phases import active_logic

# A straight eastbound route across Town05's signalised junction g2_2 (as test_world_criteria):
# the inner lane of g1_2_g2_2 at y = 214.75, stop line at x = 229.
LANE_Y = 214.75
STOP_LINE_X = 229.0
NO_TRAFFIC = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False, "warmup": 0.0}


@pytest.fixture
def straight_env(tmp_path):
    route_file = tmp_path / "straight.xml"
    write_routes(
        route_file,
        [RouteDefinition("east", "Town05", [(150.0, LANE_Y, 0.0), (300.0, LANE_Y, 0.0)])],
    )
    env = CogTFEnv("Town05Short", config={**NO_TRAFFIC, "route_set": str(route_file)})
    yield env
    env.close()


def start(env):
    observation, info = env.reset(seed=0)
    agent = ExpertAgent(ego=env.config.ego)
    agent.setup(env.route)
    return agent, observation, info


def drive(env, agent, observation, info, steps, before_step=None):
    """Step the expert; returns the last (observation, info) and whether the episode ended."""
    for _ in range(steps):
        if before_step is not None:
            before_step()
        action = agent.run_step(observation, info["privileged"])
        observation, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return observation, info, True
    return observation, info, False


def front_x(env):
    return env.ego.x + 0.5 * env.config.ego.length * math.cos(env.ego.yaw)


def test_config_loads_from_the_agent_file_and_rejects_typos():
    config = load_expert_config(agents_dir() / "expert.yaml")
    assert config.target_speed == 7.0 and config.turn_speed == 4.0
    with pytest.raises(ConfigError, match="target_sped"):
        ExpertAgent(target_sped=3.0)
    assert ExpertAgent(ExpertConfig(target_speed=5.0)).config.target_speed == 5.0


def test_completes_a_town05_short_route_in_traffic():
    env = CogTFEnv("Town05Short")  # background traffic and scenarios on (the defaults)
    try:
        result = run_episode(env, ExpertAgent(ego=env.config.ego), "0", seed=0)
    finally:
        env.close()
    record = result.record
    assert record["scores"]["score_composed"] >= 90.0, record["infractions"]
    assert record["scores"]["score_route"] == 100.0


def test_stops_before_a_red_light_and_goes_on_green(straight_env):
    env = straight_env
    agent, observation, info = start(env)
    api = env.sim.api
    n = len(api.trafficlight.getRedYellowGreenState("g2_2"))
    api.trafficlight.setRedYellowGreenState("g2_2", "r" * n)
    observation, info, ended = drive(env, agent, observation, info, 400)  # 20 s
    assert not ended
    assert env.ego.speed < 0.05
    assert STOP_LINE_X - 4.0 < front_x(env) < STOP_LINE_X, front_x(env)
    assert agent.last_decision["is_red_light_present"]
    assert agent.last_decision["target_speed"] == 0.0
    api.trafficlight.setRedYellowGreenState("g2_2", "G" * n)
    observation, info, ended = drive(env, agent, observation, info, 600)
    record = info["route_record"] if ended else env.current_record()
    assert ended and record["scores"]["score_route"] == 100.0
    assert record["infractions"]["red_light"] == []


def test_passes_a_yellow_only_if_its_tail_clears_the_line_before_red(straight_env):
    """The light turns yellow with 0.5 s left as the front is 4.5 m from the line at 7 m/s:
    stopping needs 5.4 m/s² (over yellow_max_deceleration), but the tail would cross the line
    1.5 s later, in the red. The expert stops instead of running the red (tail rule)."""
    env = straight_env
    agent, observation, info = start(env)
    api = env.sim.api
    _, tls_id, link, _ = env.route.stop_lines[0]
    phases = active_logic(api, tls_id).phases  # the preset's CARLA cycle, not the net's
    green = next(k for k, p in enumerate(phases) if p.state[link] in "gG")
    yellow = next(k for k in range(green, len(phases)) if phases[k].state[link] in "yY")
    api.trafficlight.setPhase(tls_id, green)
    api.trafficlight.setPhaseDuration(tls_id, 60.0)
    triggered = []

    def turn_yellow():
        if not triggered and front_x(env) >= STOP_LINE_X - 4.5:
            triggered.append(env.ego.speed)
            api.trafficlight.setPhase(tls_id, yellow)
            api.trafficlight.setPhaseDuration(tls_id, 0.5)

    observation, info, ended = drive(env, agent, observation, info, 400, turn_yellow)  # 20 s
    assert triggered and triggered[0] > 6.5, triggered
    assert not ended and env.ego.speed < 0.05
    assert front_x(env) < STOP_LINE_X + 1.0, front_x(env)
    assert agent.last_decision["is_red_light_present"]
    observation, info, ended = drive(env, agent, observation, info, 1600)  # the red, then go
    record = info["route_record"] if ended else env.current_record()
    assert ended and record["scores"]["score_route"] == 100.0
    assert record["infractions"]["red_light"] == []


def test_holds_on_red_while_its_tail_is_behind_the_line(tmp_path):
    """Town05 Long 9: the ego stood with its front 1.5 m over the line (held on green by a
    pedestrian), the light turned red, and it drove on: under the tail rule that is a red.
    Here it starts with its front 1.5 m over g2_2's line on red; it waits for the green."""
    route_file = tmp_path / "over_the_line.xml"
    start_x = STOP_LINE_X + 1.5 - 0.5 * 4.9  # ego centre; the ego is 4.9 m long
    write_routes(
        route_file,
        [RouteDefinition("east", "Town05", [(start_x, LANE_Y, 0.0), (300.0, LANE_Y, 0.0)])],
    )
    env = CogTFEnv("Town05Short", config={**NO_TRAFFIC, "route_set": str(route_file)})
    try:
        agent, observation, info = start(env)
        assert env.config.ego.length == pytest.approx(4.9)
        assert STOP_LINE_X + 1.0 < front_x(env) < STOP_LINE_X + 2.0, front_x(env)
        api = env.sim.api
        n = len(api.trafficlight.getRedYellowGreenState("g2_2"))
        api.trafficlight.setRedYellowGreenState("g2_2", "r" * n)
        observation, info, ended = drive(env, agent, observation, info, 200)  # 10 s of red
        assert not ended and env.ego.speed < 0.05
        assert front_x(env) < STOP_LINE_X + 2.5, front_x(env)
        assert agent.last_decision["is_red_light_present"]
        api.trafficlight.setRedYellowGreenState("g2_2", "G" * n)
        observation, info, ended = drive(env, agent, observation, info, 600)
        record = info["route_record"] if ended else env.current_record()
        assert ended and record["scores"]["score_route"] == 100.0
        assert record["infractions"]["red_light"] == []
    finally:
        env.close()


def test_stops_behind_a_stationary_vehicle(straight_env):
    env = straight_env
    agent, observation, info = start(env)
    api = env.sim.api
    api.route.add("blocker_route", ["g1_2_g2_2"])
    # Centre 40 m ahead of the ego's start (x = 150); the edge starts at x = 131.
    api.vehicle.add("blocker", "blocker_route", typeID="car_sedan", departLane="1",
                    departPos=str(190.0 + 2.35 - 131.0), departSpeed="0")  # fmt: skip
    api.vehicle.setSpeed("blocker", 0.0)
    observation, info, _ = drive(env, agent, observation, info, 300)  # 15 s
    assert env.ego.speed < 0.05
    assert agent.last_decision["is_vehicle_present"]
    gap = (190.0 - 2.35) - front_x(env)
    assert 0.5 < gap < 6.0, gap
    assert env.current_record()["infractions"]["collisions_vehicle"] == []


def test_stops_for_a_pedestrian_on_its_lane(straight_env):
    env = straight_env
    agent, observation, info = start(env)
    api = env.sim.api
    api.person.add("walker", "g1_2_g2_2", 20.0)
    api.person.appendWaitingStage("walker", 1000.0)

    def hold_walker():  # stands on the ego's lane 40 m ahead, held like a scenario actor
        env.sim.place_person("walker", 190.0, LANE_Y, math.pi / 2)

    observation, info, _ = drive(env, agent, observation, info, 300, hold_walker)
    assert env.ego.speed < 0.05
    assert agent.last_decision["is_pedestrian_present"]
    assert 0.5 < 190.0 - front_x(env) < 8.0
    assert env.current_record()["infractions"]["collisions_pedestrian"] == []
    actions = agent.last_decision
    assert actions["brake"] > 0 and actions["throttle"] == 0
    assert np.isfinite(actions["hazard_distance"])


def _standing_lanes(lane_change_margin):
    """Town05 Short route 5 changes lanes right at 19–34 m; a car stands in the target lane just
    past the change. The lanes under the ego's four corners whenever it stands still."""
    env = CogTFEnv("Town05Short", config={**NO_TRAFFIC, "sensors": {"observations": []}})
    try:
        observation, info = env.reset(seed=0, options={"route": "5"})
        route, network = env.route, env.network
        changing = np.flatnonzero(np.isin(route.road_options, (4, 5)))
        assert len(changing) and changing[0] > 10, "route 5 no longer changes lanes early"
        k = int(changing[-1]) + 2  # just past the change's end
        lane_index, position, _ = network.nearest_lane(*route.points[k], route.yaw[k])
        lane = network.lanes[lane_index]
        api = env.sim.api
        api.route.add("blocker_route", [lane.edge_id])
        api.vehicle.add("blocker", "blocker_route", typeID="car_sedan",
                        departLane=str(lane.lane_index), departPos=str(position + 4.7),
                        departSpeed="0")  # fmt: skip
        api.vehicle.setStop("blocker", lane.edge_id, position + 4.7, lane.lane_index, 1.0e6)
        agent = ExpertAgent(ego=env.config.ego, lane_change_margin=lane_change_margin)
        agent.setup(route)
        hl, hw = 0.5 * env.config.ego.length, 0.5 * env.config.ego.width
        standing = set()
        for step in range(300):  # 15 s
            observation, _, _, _, info = env.step(agent.run_step(observation, info["privileged"]))
            ego = env.ego
            if step > 20 and ego.speed < 0.05:
                c, s = math.cos(ego.yaw), math.sin(ego.yaw)
                standing |= {
                    network.lane_at(ego.x + c * fx - s * fy, ego.y + s * fx + c * fy)
                    for fx in (hl, -hl) for fy in (hw, -hw)
                }  # fmt: skip
        return standing
    finally:
        env.close()


def test_waits_before_a_lane_change_rather_than_standing_across_two_lanes():
    assert len(_standing_lanes(2.0)) == 1  # it stood, wholly on one lane
    # The control: with the guard reaching nowhere it stops mid-change, across both lanes.
    assert len(_standing_lanes(-100.0)) == 2


def test_hazard_range_covers_an_unsignalised_junction_and_crossings_are_marked():
    from cogtf_bench.expert.agent import _crossing_zones, _unsignalised_junctions

    env = CogTFEnv("Town05Long", config={**NO_TRAFFIC, "sensors": {"observations": []}})
    route = env.dense_route("1")  # planned on the network; no simulation needed
    junctions = _unsignalised_junctions(route)
    start, end = next((a, b) for a, b in junctions if route.lane_ids[a].startswith(":r_6_"))
    agent = ExpertAgent(ego=env.config.ego)
    agent.setup(route)
    agent._index = max(0, start - 5)
    station = float(route.cumulative[agent._index])
    reach = agent._junction_reach(10.0, station)
    assert reach == pytest.approx(route.cumulative[end] - station + 5.0)
    assert agent._junction_reach(10.0, float(route.cumulative[end]) + 1.0) == 10.0  # past it
    zone = _crossing_zones(route, 5.0)
    assert zone[start] and zone[end] and not zone[start - 1] and not zone[end + 1]


def test_never_plans_a_stop_just_past_a_signalised_stop_line():
    """Town05 Long 9: a crossing car braking in the junction held the ego with its front 1.5 m
    over the line (on the crossing; a red under the tail rule once the light turned). A stop
    point up to crossing_depth past the line moves back behind it while that is still possible."""
    agent = ExpertAgent()
    margin = agent.config.stop_line_margin
    assert agent._behind_stop_line(5.0, 3.5, 3.0) == pytest.approx(3.5 - margin)
    assert agent._behind_stop_line(12.0, 3.5, 3.0) == 12.0  # beyond the crossing: unchanged
    assert agent._behind_stop_line(1.0, 3.5, 3.0) == 1.0  # already short of the line
    assert agent._behind_stop_line(5.0, 3.5, 7.0) == 5.0  # too fast to stop before the line
    assert agent._behind_stop_line(5.0, -1.0, 1.0) == 5.0  # the front is already over it
    assert agent._behind_stop_line(5.0, math.inf, 3.0) == 5.0  # no light ahead


def test_leaves_a_vehicle_closing_from_behind_to_brake_for_it(straight_env):
    """Town05 Long 9, seed 1: veh303, closing from behind at 2.3 m/s and accelerating, was
    extrapolated through the ego into its path and braked it on its yellow passage (a red by
    the tail). A follower is SUMO's to brake; the same car ahead, or oncoming, still stops it."""
    from cogtf_bench.world.actors import KIND_VEHICLE, ActorSnapshot

    env = straight_env
    agent, _, _ = start(env)
    x, y = env.ego.x, env.ego.y

    def hazard(dx, yaw, speed, accel):
        box = np.array([[x + dx, y, yaw, 2.35, 0.9]])
        actors = ActorSnapshot(["car"], ["car_sedan"], np.array([KIND_VEHICLE], np.int8), box,
                               np.array([speed]), np.array([1.5]))  # fmt: skip
        motion = {"car": (speed * math.cos(yaw), speed * math.sin(yaw), accel)}
        return agent._actor_hazard(actors, motion, (x, y, 0.0), 20.0, pedestrians=False)

    assert hazard(-8.8, 0.0, 2.3, 3.0) is None  # following the ego, closing
    # Behind in the next lane (Long 6, seed 1: veh8 overtaking as the ego changed lanes) it
    # still counts: a car 3.5 m to the side is no follower.
    from cogtf_bench.expert.agent import _followers

    boxes = np.array([[x - 11.0, y, 0.0, 2.35, 0.9], [x - 11.0, y - 3.5, 0.0, 2.35, 0.9]])
    half = (0.5 * env.config.ego.length, 0.5 * env.config.ego.width)
    assert _followers(boxes, x, y, 0.0, half).tolist() == [True, False]
    assert hazard(12.0, 0.0, 0.0, 0.0) is not None  # standing ahead in its lane
    assert hazard(14.0, math.pi, 2.3, 3.0) is not None  # oncoming in its lane


def test_no_background_vehicle_starts_on_the_ego():
    """Town05 Short 25, seed 1: the ego's start edge (98 m, straight) has its two vertices 38 and
    59 m away, so the spawn clearance passed it and a truck was inserted overlapping the ego's
    tail (a vehicle collision at t = 0.05 s, DS 60)."""
    from cogtf_bench.geometry import boxes_overlap

    env = CogTFEnv("Town05Short", config={"sensors": {"observations": []}})
    try:
        _, info = env.reset(seed=1, options={"route": "25"})
        ego = env.ego
        ego_box = (ego.x, ego.y, ego.yaw, 0.5 * env.config.ego.length, 0.5 * env.config.ego.width)
        actors = info["privileged"]["actors"]
        near = np.hypot(actors.boxes[:, 0] - ego.x, actors.boxes[:, 1] - ego.y)
        assert near.min() > 10.0, (actors.ids[int(near.argmin())], near.min())
        assert not any(boxes_overlap(ego_box, tuple(b)) for b in actors.boxes)
    finally:
        env.close()


def test_a_red_light_runner_turning_into_the_ego_exit_does_not_wait_for_it():
    """Town05 Short 24, seed 1: the S7 runner turns left across the junction into the ego's exit
    lane; stopped behind it inside the junction, the ego was the runner's foe there and each
    waited for the other until the route timed out. Now the runner drives off and so does the
    ego, past the junction (its exit starts at y ≈ 338) well within the 85 s timeout."""
    env = CogTFEnv("Town05Short", config={"sensors": {"observations": []}})
    try:
        observation, info = env.reset(seed=1, options={"route": "24"})
        agent = ExpertAgent(ego=env.config.ego)
        agent.setup(env.route)
        drive(env, agent, observation, info, 800, None)  # 40 s
        assert env.ego.y > 345.0, (env.ego.x, env.ego.y)
        assert env.current_record()["infractions"]["collisions_vehicle"] == []
    finally:
        env.close()


def test_a_pedestrian_seen_while_deadlocked_does_not_restart_the_deadlock_count(straight_env):
    """Town05 Long 7: stopped in a junction before a car that waited for it, the ego saw people
    squeezing past it every few seconds; each sighting reset the deadlock count, so it never
    crept and the route ended blocked. Here a walker steps onto the lane beyond a stationary
    car for 0.5 s every 3 s: the ego still starts to creep after deadlock_time (20 s)."""
    env = straight_env
    agent, observation, info = start(env)
    api = env.sim.api
    api.route.add("blocker_route", ["g1_2_g2_2"])
    api.vehicle.add("blocker", "blocker_route", typeID="car_sedan", departLane="1",
                    departPos=str(190.0 + 2.35 - 131.0), departSpeed="0")  # fmt: skip
    api.vehicle.setSpeed("blocker", 0.0)
    api.person.add("walker", "g1_2_g2_2", 20.0)
    api.person.appendWaitingStage("walker", 1000.0)
    clock, seen, creeping = [0], [], []

    def blink_walker():  # beyond the car (in range) for 10 of every 60 steps, else far ahead
        on = clock[0] % 60 < 10
        env.sim.place_person("walker", 194.0 if on else 280.0, LANE_Y, math.pi / 2)
        clock[0] += 1
        seen.append(agent.last_decision.get("is_pedestrian_present", False))
        creeping.append(agent.last_decision.get("creeping", False))

    drive(env, agent, observation, info, 700, blink_walker)  # 35 s
    assert any(seen[300:]), "the walker was never a hazard: the test does not test anything"
    assert any(creeping), "the deadlock count never reached deadlock_time"
    assert env.current_record()["infractions"]["collisions_vehicle"] == []
