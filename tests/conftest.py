"""Fixtures shared by several test files.

``tiny_data``: one real collection (SUMO, the expert, every sensor) at a tiny size, made once per
session: the collection tests read it, the training tests train on it. Tests that modify data copy
it first.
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
