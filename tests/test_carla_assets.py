"""The CARLA data folder checked against its provenance manifest (carla_assets, check-assets).

The synthetic folder (tests/carla_fixtures.py) runs everywhere; the real data only where
``COGTF_CARLA_DATA`` names it (it is not in the repository).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from carla_fixtures import NET, REAL_DATA, ROUTES, needs_real_data

from cogtf_bench import cli
from cogtf_bench.world.carla_assets import (
    DATA_ENV,
    MANIFEST,
    AssetError,
    carla_data_dir,
    carla_net_path,
    git_blob_id,
    load_manifest,
    verify_assets,
)
from cogtf_bench.world.road_network import RoadNetwork

TOWNS = ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06", "Town07", "Town10HD")


def _copy(fixture, tmp_path: Path) -> Path:
    """A copy of the synthetic data folder (to damage)."""
    return Path(shutil.copytree(fixture.data, tmp_path / "data"))


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_git_blob_id_is_gits() -> None:
    # `printf 'hello\n' | git hash-object --stdin`
    assert git_blob_id(b"hello\n") == "ce013625030ba8dba906f756967f9e9ca394464a"


def test_the_committed_manifest_names_every_source_and_file() -> None:
    sources, assets = load_manifest()
    assert all(
        len(s["commit"]) == 40 and s["repository"] and s["licence"] for s in sources.values()
    )
    paths = {asset.path for asset in assets}
    assert {f"scenic/assets/maps/CARLA/{town}.net.xml" for town in TOWNS} <= paths
    assert "transfuser_cvpr2021/leaderboard/data/evaluation_routes/routes_town05_long.xml" in paths
    assert len(assets) == 42 and all(
        len(a.sha256) == 64 and len(a.upstream_blob) == 40 for a in assets
    )
    # The size budget for networks and layouts: under 30 MB.
    assert sum(asset.bytes for asset in assets) < 30e6


def test_a_matching_folder_passes(synthetic_carla, capsys) -> None:
    assert cli.main(["check-assets", "--carla-data", str(synthetic_carla.data)]) == 0
    assert capsys.readouterr().out.strip() == (
        f"3 CARLA data files in {synthetic_carla.data} match {MANIFEST}"
    )
    assert carla_net_path("Town05", synthetic_carla.data) == synthetic_carla.data / NET


def test_the_environment_variable_names_the_folder(synthetic_carla, monkeypatch, capsys) -> None:
    with pytest.raises(
        AssetError, match=f"no CARLA data folder: set {DATA_ENV}=DIR \\(check-assets"
    ):
        carla_data_dir()
    assert cli.main(["check-assets"]) == 2
    assert "no CARLA data folder" in _one_error_line(capsys)
    monkeypatch.setenv(DATA_ENV, str(synthetic_carla.data))
    assert carla_data_dir() == synthetic_carla.data
    assert cli.main(["check-assets"]) == 0


def test_a_changed_file_fails_its_checksum(synthetic_carla, tmp_path, capsys) -> None:
    root = _copy(synthetic_carla, tmp_path)
    data = bytearray((root / ROUTES).read_bytes())
    data[-10] ^= 0x01
    (root / ROUTES).write_bytes(bytes(data))
    assert cli.main(["check-assets", "--carla-data", str(root)]) == 2
    line = _one_error_line(capsys)
    assert f"{root / ROUTES} fails its checksum" in line
    assert "git clone https://example.invalid/transfuser_cvpr2021 transfuser_cvpr2021" in line
    assert f"checkout {'0' * 40}" in line


def test_a_missing_file_folder_and_town(synthetic_carla, tmp_path, capsys) -> None:
    root = _copy(synthetic_carla, tmp_path)
    (root / NET).unlink()
    assert cli.main(["check-assets", "--carla-data", str(root)]) == 2
    line = _one_error_line(capsys)
    assert f"{root / NET} is missing; get it with `git clone https://example.invalid/scenic" in line
    with pytest.raises(AssetError, match="is missing"):
        carla_net_path("Town05", root)
    assert cli.main(["check-assets", "--carla-data", str(tmp_path / "nowhere")]) == 2
    assert "nowhere does not exist" in _one_error_line(capsys)
    with pytest.raises(AssetError, match=r"no net of town Town99 .* \(CARLA towns: Town05\)"):
        carla_net_path("Town99", synthetic_carla.data)


# ------------------------------------------------------------------- the real data (optional)
@needs_real_data
def test_the_real_data_matches_the_committed_manifest(capsys) -> None:
    assert len(verify_assets(REAL_DATA)) == 42
    assert cli.main(["check-assets", "--carla-data", REAL_DATA]) == 0
    assert capsys.readouterr().out.startswith("42 CARLA data files in ")


@needs_real_data
@pytest.mark.parametrize("town", TOWNS)
def test_every_carla_net_loads_as_a_road_network(town) -> None:
    network = RoadNetwork.load(carla_net_path(town, REAL_DATA))
    assert network.drivable_edges and network.stop_lines
    assert any(junction.tls_id for junction in network.junctions)
    # netconvert kept only OpenDRIVE driving lanes: sidewalks are still to be generated.
    assert not network.sidewalk_lanes
    # A point on a lane maps back to that lane through the raster.
    lane = network.lane(network.stop_lines[0].lane_id)
    k = (len(lane.shape) - 1) // 2
    x, y = (lane.shape[k] + lane.shape[k + 1]) / 2  # the middle of a middle segment
    assert network.lane_at(float(x), float(y)) >= 0
