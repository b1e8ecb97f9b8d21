"""Fixtures shared by several test files.

``tiny_data``: one real collection (SUMO, the expert, every sensor) at a tiny size, made once per
session: the collection tests read it, the training tests train on it. Tests that modify data copy
it first.

``carla_fixture`` / ``synthetic_carla``: a small synthetic CARLA data folder
(tests/carla_fixtures.py).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cogtf_bench.data.collection import CollectionProfile, RouteSetSelection, collect

TINY_PROFILE = CollectionProfile(
    route_sets=[
        RouteSetSelection(town="Town01", route_set="town01_tiny", routes=2),
        RouteSetSelection(town="Town05", route_set="town05_short", routes=1, split="val"),
    ],
    weathers=["ClearNoon", "WetSunset"],
    traffic={"vehicles": 10, "pedestrians": 5},
)


@pytest.fixture(scope="session")
def tiny_profile() -> CollectionProfile:
    """Two Town01 tiny routes (train) and one Town05 Short route (val), two weathers."""
    return TINY_PROFILE


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory: pytest.TempPathFactory, tiny_profile: CollectionProfile) -> Path:
    """The root of the collected ``tiny_profile`` data (read only: copy it to modify it)."""
    root = tmp_path_factory.mktemp("tiny_data")
    collect(tiny_profile, root, workers=1, log=lambda *_: None)
    return root


@pytest.fixture(scope="module")
def carla_fixture(tmp_path_factory: pytest.TempPathFactory):
    """A synthetic CARLA data folder (tests/carla_fixtures.py), built once per test module."""
    from carla_fixtures import build_carla_data

    return build_carla_data(tmp_path_factory.mktemp("carla_data"))


@pytest.fixture
def synthetic_carla(carla_fixture, monkeypatch: pytest.MonkeyPatch):
    """``carla_fixture`` as the CLI sees it: its manifest in place of the committed one, and
    ``COGTF_CARLA_DATA`` unset (each test names the folder with ``--carla-data``)."""
    from cogtf_bench.world import carla_assets

    monkeypatch.setattr(carla_assets, "default_manifest", lambda: carla_fixture.manifest)
    monkeypatch.delenv(carla_assets.DATA_ENV, raising=False)
    return carla_fixture
