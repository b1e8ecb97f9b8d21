"""The Gymnasium environments: the backend-independent core, its config and the SUMO backends.

``config`` (``EnvConfig``, presets in envs/presets.yaml) < ``core`` (``RouteDrivingEnv``:
reset/step, spaces, criteria, reward) < ``sumo`` (``CogTFEnv``, the towns of envs/) <
``carla_towns`` (CARLA's own towns), ``registration`` (the Gymnasium ids) < ``vector``
(``gymnasium.make_vec``). highway-env's backend is :mod:`cogtf_bench.highway`. Each module keeps
its own layer (docs/design.md §2), so this file imports nothing.
"""
