"""cogtf-bench on a second simulator: highway-env's intersection and roundabout.

``CogTF-HighwayIntersection-v0`` and ``CogTF-HighwayRoundabout-v0`` (see docs/highway.md) take
their road network and their background traffic (IDM/MOBIL vehicles) from highway-env and
everything else from cogtf-bench: the ego's kinematic bicycle, the camera and LiDAR, the dense
route and target-point rule, the leaderboard criteria and route records. Agents trained on the SUMO
towns drive them unchanged, which measures how a policy transfers to an independent simulator.

Importing this package is cheap: highway-env is imported only when an environment is built
(:mod:`cogtf_bench.highway.env`), and nothing here needs SUMO's binaries or libsumo.
"""

from cogtf_bench.highway.presets import HIGHWAY_PRESETS, default_route_set, is_highway_env_id

__all__ = ["HIGHWAY_PRESETS", "default_route_set", "is_highway_env_id"]
