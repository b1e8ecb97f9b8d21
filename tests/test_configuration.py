"""One configuration mechanism: one deep-merge, one profile rule, shared base files, the town
that follows the route set, and the moved training settings."""

from __future__ import annotations

from pathlib import Path

import pytest

from cogtf_bench.benchmarks.study import load_study_profile
from cogtf_bench.configuration import (
    ConfigError,
    deep_merge,
    from_mapping,
    load_config_file,
    profile_section,
)
from cogtf_bench.driving.config import load_agent_spec
from cogtf_bench.environments.config import EnvConfig, make_env_config
from cogtf_bench.highway.config import make_highway_config
from cogtf_bench.models.registry import list_model_configs, load_model_config
from cogtf_bench.resources import agents_dir
from cogtf_bench.training.config import load_training_config
from cogtf_bench.world.traffic import TrafficConfig


def test_deep_merge_merges_mappings_and_replaces_the_rest() -> None:
    base = {"a": {"x": 1, "y": [1, 2]}, "b": 2}
    merged = deep_merge(base, {"a": {"y": [3]}, "c": {"z": 0}})
    assert merged == {"a": {"x": 1, "y": [3]}, "b": 2, "c": {"z": 0}}
    assert base == {"a": {"x": 1, "y": [1, 2]}, "b": 2}  # inputs untouched
    merged["a"]["x"] = 5
    assert base["a"]["x"] == 1  # no shared nested objects
    # A dataclass value is read as its mapping, then merged like one.
    with_traffic = deep_merge({"traffic": {"vehicles": 3}}, {"traffic": TrafficConfig(vehicles=7)})
    assert with_traffic["traffic"]["vehicles"] == 7 and "pedestrians" in with_traffic["traffic"]


def test_profile_rule_names_what_exists() -> None:
    profiles = {"quick": {"n": 1}, "paper": None}
    assert profile_section(profiles, "quick", "f.yaml") == {"n": 1}
    assert profile_section(profiles, "paper", "f.yaml") == {}
    with pytest.raises(ConfigError, match="f.yaml: no profile 'huge'; available: paper, quick"):
        profile_section(profiles, "huge", "f.yaml")
    with pytest.raises(ConfigError, match="unknown profile 'huge'; choose one of quick, paper"):
        profile_section(profiles, "huge", "f.yaml", choices=("quick", "paper"))
    with pytest.raises(ConfigError, match="unknown profile.*'tiny'"):
        profile_section({"tiny": {}}, "quick", "f.yaml", choices=("quick", "paper"))
    # Every profile file goes through the same rule.
    with pytest.raises(
        ConfigError, match="no benchmark profile 'huge'; available: paper, paper-smoke, quick"
    ):
        load_study_profile("huge")
    with pytest.raises(ConfigError, match="no environment preset 'Town99'; available: .*Town05"):
        make_env_config("Town99")
    with pytest.raises(ConfigError, match="unknown profile 'huge'; choose one of quick, paper"):
        load_model_config("transfuser", "huge")
    with pytest.raises(ConfigError, match="unknown profile 'huge'; choose one of quick, paper"):
        load_training_config("huge")
    with pytest.raises(ConfigError, match="no highway-env preset 'Nowhere'; available: Highway"):
        make_highway_config("Nowhere", None)


def test_base_files_are_merged_under_the_row(tmp_path: Path) -> None:
    (tmp_path / "shared").mkdir()
    (tmp_path / "shared" / "base.yaml").write_text("model: {a: 1, b: {c: 2}}\nname: base\n")
    (tmp_path / "row.yaml").write_text("base: shared/base.yaml\nname: row\nmodel: {b: {d: 3}}\n")
    assert load_config_file(tmp_path / "row.yaml") == {
        "name": "row",
        "model": {"a": 1, "b": {"c": 2, "d": 3}},
    }
    (tmp_path / "loop.yaml").write_text("base: loop.yaml\n")
    with pytest.raises(ConfigError, match="includes itself"):
        load_config_file(tmp_path / "loop.yaml")
    (tmp_path / "missing.yaml").write_text("base: shared/nothing.yaml\n")
    with pytest.raises(ConfigError, match="nothing.yaml does not exist"):
        load_config_file(tmp_path / "missing.yaml")


def test_model_rows_share_their_base() -> None:
    rows = list_model_configs()
    assert {"transfuser", "cogtf", "aim", "cilrs", "aux_head_tl"} <= set(rows)
    assert "training" not in rows
    for row in rows:
        text = (agents_dir() / f"{row}.yaml").read_text()
        assert "base: shared/" in text and "n_layer" not in text and "image_size" not in text, row
    quick = load_model_config("cogtf", "quick")
    assert (quick.ss_fusion, quick.aux_heads, quick.image_size, quick.n_layer) == (
        "early", "tl", 128, 2,
    )  # fmt: skip
    assert load_model_config("cogtf", "paper").image_size == 256
    assert load_model_config("aim", "quick").image_size == 128
    assert load_agent_spec("cogtf").is_model


def test_training_settings_moved_out_of_the_agent_rows() -> None:
    assert not (agents_dir() / "training.yaml").exists()
    assert load_training_config("quick", "ss").image_size == 128
    with pytest.raises(ConfigError, match="moved to agents/shared/training.yaml"):
        load_training_config("quick", path=agents_dir() / "training.yaml")


def test_the_town_follows_the_route_set() -> None:
    assert make_env_config("Town05Short").town == "Town05"
    assert make_env_config("Town05Short", {"route_set": "town01_tiny"}).town == "Town01"
    assert make_env_config("Town01").route_set == "town01_short"
    with pytest.raises(ConfigError, match="drives in Town01, not in town 'Town05'"):
        make_env_config(None, {"town": "Town05", "route_set": "town01_tiny"})
    with pytest.warns(FutureWarning, match="'Town01_tiny' is deprecated"):
        old = make_env_config(None, {"route_set": "Town01_tiny"})
    assert (old.town, old.route_set) == ("Town01", "town01_tiny")
    assert EnvConfig().town == "Town05"


def test_one_reader_checks_every_agent_file_alike(tmp_path: Path) -> None:
    # agent_config, the model registry and the expert read agents/ through agent_files.py: the
    # same typo is the same one-line error for each (the expert's reader ignored it before).
    from cogtf_bench.expert.agent import load_expert_config

    row = tmp_path / "row.yaml"
    row.write_text("name: r\nmodle: {architecture: aim}\n")
    expected = r"row.yaml: unknown key\(s\) \['modle'\]; valid: name, class, params, model"
    for read in (load_agent_spec, load_model_config, load_expert_config):
        with pytest.raises(ConfigError, match=expected):
            read(row)


def test_model_rows_are_driven_by_the_registered_class() -> None:
    # No module named by string from a higher layer: a model row without `class` has none, and
    # the evaluation layer registers its driver when model_agent.py is imported.
    from cogtf_bench.driving.config import model_agent_class
    from cogtf_bench.evaluation.model_agent import ModelAgent
    from cogtf_bench.evaluation.runner import MODEL_AGENT_CLASS

    spec = load_agent_spec("transfuser")
    assert spec.is_model and spec.class_path == ""
    assert model_agent_class() is ModelAgent
    assert MODEL_AGENT_CLASS == "cogtf_bench.evaluation.model_agent:ModelAgent"
    assert load_agent_spec("expert").class_path == "cogtf_bench.expert.agent:ExpertAgent"


def test_sensor_names_come_from_the_suite() -> None:
    from cogtf_bench.driving import agent as agent_api
    from cogtf_bench.environments.core import observation_space
    from cogtf_bench.models.registry import ARCHITECTURES
    from cogtf_bench.sensors import suite
    from cogtf_bench.sensors.suite import SensorsConfig

    assert agent_api.OBSERVATION_KEYS == ("rgb", "lidar", "tl_view", "speed", "target_point",
                                          "command")  # fmt: skip
    assert agent_api.OBSERVATION_KEYS is suite.OBSERVATION_KEYS
    assert suite.SENSOR_OUTPUTS == ("rgb", "lidar", "semantic", "depth", "traffic_light_boxes",
                                    "lidar_points", "tl_view", "tl_view_boxes")  # fmt: skip
    space = observation_space(SensorsConfig())  # the TL view only where asked for
    assert set(space.spaces) == set(suite.OBSERVATION_KEYS) - {"tl_view"}
    view = from_mapping(SensorsConfig, {"observations": ["rgb", "tl_view"], "tl_view": {}},
                        where="sensors")  # fmt: skip
    assert suite.sensor_spaces(view)["tl_view"].shape == (160, 400, 3)
    with pytest.raises(ConfigError, match="sensors.tl_view is not set"):
        from_mapping(SensorsConfig, {"observations": ["tl_view"]}, where="sensors")
    only_lidar = from_mapping(SensorsConfig, {"observations": ["lidar"]}, where="sensors")
    assert list(suite.sensor_spaces(only_lidar)) == ["lidar"]
    with pytest.raises(ConfigError, match="sonar"):
        from_mapping(SensorsConfig, {"observations": ["sonar"]}, where="sensors")
    # The agents' sensors as before the architecture entries carried them.
    assert {name: a.sensors for name, a in ARCHITECTURES.items()} == {
        "transfuser": ("rgb", "lidar", "speed", "target_point", "command"),
        "aim": ("rgb", "speed", "target_point", "command"),
        "cilrs": ("rgb", "speed", "target_point", "command"),
    }
