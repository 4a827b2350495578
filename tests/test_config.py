"""`mach3_sumo.config`: reading TOML files (every table, misspelt names and wrong types refused in one line
naming the file and the key, relative network paths, overrides), validation of impossible values, and
`with_defaults` for configurations saved by an earlier version."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from mach3_sumo.config import (
    Config,
    ConfigError,
    LearnerConfig,
    PlannerConfig,
    RewardConfig,
    SimConfig,
    TrackerConfig,
    VehicleConfig,
    load_config,
    with_defaults,
)

EVERY_TABLE = """
[sim]
net = "intersection"
agents = 6
horizon = 120
drain = false
step_length = 0.2
demand = [600, 450.5]
sumo_outputs = ["fcd", "queue"]
max_episode_steps = 300

[sim.vehicle]
length = 5.0
wheelbase = 3

[planner]
horizon_steps = 20
lane_width = 3.2

[tracker]
position_weight = 5.0
iterations = 2

[reward]
success = 20.0
collision = -5

[learner]
method = "hrl-itd3"
hidden = 64
guide = "yield"
guide_filter = true
"""


def write(tmp_path, text: str, name: str = "run.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def refused(path, **overrides) -> str:
    """The message of the ConfigError that loading `path` raises; it is one line."""
    with pytest.raises(ConfigError) as error:
        load_config(path, **overrides)
    message = str(error.value)
    assert "\n" not in message, message
    return message


def test_every_table_fills_its_dataclass_and_the_rest_keeps_the_defaults(tmp_path):
    config = load_config(write(tmp_path, EVERY_TABLE))
    sim = config.sim
    assert (sim.net, sim.agents, sim.horizon, sim.drain, sim.step_length) == ("intersection", 6, 120, False, 0.2)
    assert sim.demand == (600.0, 450.5) and all(type(rate) is float for rate in sim.demand)  # TOML 600 is an int
    assert sim.sumo_outputs == ("fcd", "queue") and sim.max_episode_steps == 300
    assert sim.episode_cap == 300
    assert sim.decision_interval == SimConfig().decision_interval  # not in the file: the default
    assert sim.vehicle == VehicleConfig(length=5.0, wheelbase=3)
    assert sim.vehicle.rear_overhang == 1.0 and sim.vehicle.rear_to_front == 4.0  # 0.5 (5 - 3); 5 - 1
    assert config.planner == PlannerConfig(horizon_steps=20, lane_width=3.2)
    assert config.tracker == TrackerConfig(position_weight=5.0, iterations=2)
    assert config.reward == RewardConfig(success=20.0, collision=-5)
    assert config.learner == LearnerConfig(method="hrl-itd3", hidden=64, guide="yield", guide_filter=True)
    assert config.learner.omega_g == 0.0 and config.learner.global_critic == "none"


def test_an_empty_file_is_the_default_configuration(tmp_path):
    assert load_config(write(tmp_path, "")) == Config()


@pytest.mark.parametrize(
    "text, names",
    [
        ("[simm]\nagents = 4", ["[simm]", "unknown table"]),
        ("horizon = 80", ["[horizon]", "unknown table"]),
        ("sim = 3", ["sim must be a table"]),
        ("[sim]\nagnets = 4", ["[sim]", "'agnets'", "unknown key"]),
        ("[sim.vehicle]\nlenght = 4.0", ["[sim].vehicle", "'lenght'"]),
        ("[sim]\nvehicle = 4.5", ["'vehicle' must be a table"]),
        ("[planner]\nhorizon_steps = 12.5", ["[planner]", "horizon_steps = 12.5", "int"]),
        ("[planner]\nlane_width = '3.5'", ["[planner]", "lane_width = '3.5'"]),
        ("[tracker]\niterations = '3'", ["[tracker]", "iterations"]),
        ("[reward]\nsuccess = true", ["[reward]", "success = True"]),
        ("[learner]\nhidden = 64.0", ["[learner]", "hidden = 64.0"]),
        ("[learner]\nguide_filter = 1", ["[learner]", "guide_filter = 1", "bool"]),
        ("[sim]\nhorizon = true", ["[sim]", "horizon = True"]),  # a bool is no int here
        ("[sim]\nagents = 4.5", ["[sim]", "agents = 4.5"]),
        ("[sim]\ndemand = [600, 'many']", ["[sim]", "demand"]),
        ("[sim]\nsumo_outputs = 'fcd'", ["[sim]", "sumo_outputs = 'fcd'"]),
        ("[sim.vehicle]\nwidth = 'wide'", ["[sim].vehicle", "width = 'wide'"]),
    ],
)
def test_a_misspelt_name_or_a_value_of_the_wrong_type_is_one_line_naming_file_and_key(tmp_path, text, names):
    path = write(tmp_path, text)
    message = refused(path)
    assert message.startswith(str(path)), message
    for name in names:
        assert name in message, (name, message)


@pytest.mark.parametrize(
    "text, names",
    [
        ("[sim]\nagents = 0", ["agents = 0"]),
        ("[sim]\nhorizon = 100\nmax_episode_steps = 99", ["max_episode_steps = 99", "horizon (100)"]),
        ("[sim.vehicle]\nwheelbase = 4.5", ["vehicle.wheelbase = 4.5"]),
        ("[planner]\nt_min = 3.5", ["t_min <= t_max"]),
        ("[tracker]\niterations = 0", ["tracker.iterations = 0"]),
        ("[reward]\noffroad = nan", ["reward.offroad = nan"]),
        ("[learner]\nmethod = 'ppo'", ["learner.method", "'ppo'"]),
    ],
)
def test_an_impossible_value_in_a_file_is_one_line_naming_file_and_key(tmp_path, text, names):
    path = write(tmp_path, text)
    message = refused(path)
    assert message.startswith(f"{path}: "), message
    for name in names:
        assert name in message, (name, message)


def test_an_unreadable_file_is_one_line_naming_it(tmp_path):
    assert refused(tmp_path / "missing.toml") == f"{tmp_path / 'missing.toml'}: no such file"
    assert refused(tmp_path) == f"{tmp_path}: is a folder, not a TOML file"
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"\xff\xfe\x00\x81")
    assert refused(binary) == f"{binary}: not a text file (TOML expected)"
    message = refused(write(tmp_path, "[sim\nagents = 4"))
    assert message.startswith(f"{tmp_path / 'run.toml'}: not valid TOML (") and "line 1" in message


def test_a_relative_net_path_is_taken_from_the_files_folder(tmp_path, monkeypatch):
    folder = tmp_path / "experiments"
    folder.mkdir()
    path = write(folder, '[sim]\nnet = "nets/grid.net.xml"')
    monkeypatch.chdir(tmp_path)  # the working folder plays no part
    assert load_config(path).sim.net == str(folder / "nets" / "grid.net.xml")
    # a relative path to the file gives a net path relative to the same working folder
    assert Path(load_config("experiments/run.toml").sim.net).resolve() == (folder / "nets" / "grid.net.xml").resolve()
    absolute = tmp_path / "elsewhere" / "my.net.xml"
    assert load_config(write(folder, f'[sim]\nnet = "{absolute}"', "abs.toml")).sim.net == str(absolute)
    assert load_config(write(folder, '[sim]\nnet = "roundabout"', "named.toml")).sim.net == "roundabout"


def test_overrides_win_over_the_file_and_none_leaves_it(tmp_path):
    path = write(tmp_path, '[sim]\nnet = "intersection"\nagents = 4\nhorizon = 80')
    config = load_config(path, agents=7, horizon=None, net="roundabout")
    assert (config.sim.agents, config.sim.horizon, config.sim.net) == (7, 80, "roundabout")
    assert load_config(path).sim.agents == 4  # the file itself is unchanged
    message = refused(path, agents=0)  # an override is validated too
    assert "agents = 0" in message


def test_the_defaults_are_valid():
    config = Config()
    assert config.validate() is config
    vehicle = VehicleConfig()
    assert vehicle.rear_overhang == 1.0  # 0.5 (4.5 - 2.5)
    assert vehicle.rear_to_centre == 1.25  # 2.25 - 1.0
    assert vehicle.rear_to_front == 3.5  # 4.5 - 1.0
    assert vehicle.max_steer == pytest.approx(40 * math.pi / 180)
    assert SimConfig().episode_cap == 5000  # 5 x horizon 1000


@pytest.mark.parametrize(
    "config, fragment",
    [
        (VehicleConfig(length=0.0, wheelbase=-1.0), "vehicle.length = 0.0 m must be positive"),
        (VehicleConfig(width=-1.0), "vehicle.width"),
        (VehicleConfig(wheelbase=4.5), "vehicle.wheelbase = 4.5 m must lie between 0 and the length (4.5 m)"),
        (VehicleConfig(max_speed=0.0), "vehicle.max_speed"),
        (VehicleConfig(max_decel=-3.0), "vehicle.max_decel"),
        (VehicleConfig(max_steer_deg=90.0), "vehicle.max_steer_deg = 90.0"),
        (VehicleConfig(length=math.inf), "vehicle: every value must be a finite number"),
        (PlannerConfig(horizon_steps=0), "planner.horizon_steps = 0"),
        (PlannerConfig(t_min=3.5), "need 0 < t_min <= t_max, not 3.5 and 3.0 s"),
        (PlannerConfig(t_min=0.0), "t_min <= t_max"),
        (PlannerConfig(lane_width=0.0), "planner.lane_width"),
        (PlannerConfig(footprint_clearance=0.1), "planner.footprint_clearance = 0.1"),
        (PlannerConfig(max_lateral_accel=-1.0), "planner.max_lateral_accel"),
        (PlannerConfig(curve_decel=0.0), "planner.curve_decel"),
        (TrackerConfig(position_weight=-1.0), "Q weights must be >= 0"),
        (TrackerConfig(steer_weight=0.0), "(R > 0)"),
        (TrackerConfig(tolerance=math.nan), "tracker: weights and tolerance must be finite"),
        (TrackerConfig(horizon_steps=0), "tracker.horizon_steps = 0"),
        (SimConfig(agents=0), "agents = 0 must be at least 1"),
        (SimConfig(step_length=0.0), "step_length = 0.0"),
        (SimConfig(av_share=0.5), "av_share needs a demand"),
        (SimConfig(av_share=1.5, demand=(100.0,)), "av_share = 1.5 must lie in [0, 1]"),
        (SimConfig(demand=(100.0, -1.0)), "demand = [100.0, -1.0]"),
        (SimConfig(demand=(100.0,), background=50.0), "background and demand"),
        (SimConfig(background_count=3, background=50.0), "background_count = 3"),
        (SimConfig(av_type="av"), "av_type needs a scenario"),
        (SimConfig(sumocfg="a.sumocfg", demand=(100.0,)), "the scenario's demand is its own"),
        (SimConfig(sumo_outputs=("fcd", "trips")), "sumo_outputs = ['fcd', 'trips']"),
        (SimConfig(horizon=100, max_episode_steps=99), "max_episode_steps = 99 must be at least the horizon (100)"),
        (SimConfig(decision_interval=0), "decision_interval = 0"),
        (SimConfig(backend="socket"), "backend must be libsumo or traci, not 'socket'"),
        (SimConfig(spawn_start=4.0), "spawn_start = 4.0 m must be at least the vehicle length (4.5 m)"),
        (SimConfig(spawn_gap=4.5), "spawn_gap = 4.5 m must exceed the vehicle length (4.5 m)"),
        (SimConfig(vehicle=VehicleConfig(width=0.0)), "vehicle.width"),
        (RewardConfig(success=math.inf), "reward.success = inf must be finite"),
        (LearnerConfig(method="ppo"), "learner.method must be one of mach3, hrl-itd3"),
        (LearnerConfig(gamma=0.0), "gamma and tau"),
        (LearnerConfig(tau=1.5), "gamma and tau"),
        (LearnerConfig(buffer_intervals=4, batch_intervals=8), "buffer_intervals >= batch_intervals"),
        (LearnerConfig(guide="stop"), "learner.guide must be one of none, yield, cruise, not 'stop'"),
        (LearnerConfig(guide_weight=1.0), "learner.guide_weight > 0 needs a learner.guide"),
        (LearnerConfig(clone_steps=10), "learner.clone_steps"),
        (LearnerConfig(policy_noise=-0.1), "noises must be >= 0"),
        (Config(tracker=TrackerConfig(iterations=0)), "tracker.iterations = 0"),
    ],
)
def test_validate_refuses_an_impossible_value_naming_it(config, fragment):
    with pytest.raises(ConfigError) as error:
        config.validate()
    assert fragment in str(error.value) and "\n" not in str(error.value)


@pytest.mark.parametrize(
    "config",
    [
        VehicleConfig(wheelbase=4.49),
        PlannerConfig(t_min=3.0),  # t_min = t_max
        PlannerConfig(footprint_clearance=-0.2, lateral_t_min=0.0),
        SimConfig(spawn_start=4.5),  # the vehicle length
        SimConfig(horizon=100, max_episode_steps=100),
        SimConfig(demand=(100.0, 0.0), av_share=0.0),
        SimConfig(sumocfg="a.sumocfg", av_type="av", max_episode_steps=10),  # its own clock
        LearnerConfig(buffer_intervals=8, batch_intervals=8, guide="cruise", guide_weight=1.0, clone_steps=5),
    ],
)
def test_validate_accepts_the_values_at_the_limits(config):
    assert config.validate() is config


def test_with_defaults_fills_what_an_earlier_version_did_not_save():
    saved = dataclasses.asdict(Config(sim=SimConfig(agents=4, vehicle=VehicleConfig(length=5.0))))
    del saved["sim"]["background_count"], saved["sim"]["vehicle"]["max_steer_deg"]
    del saved["learner"]["clone_steps"], saved["reward"]
    before = repr(saved)
    merged = with_defaults(saved)
    assert merged == dataclasses.asdict(Config(sim=SimConfig(agents=4, vehicle=VehicleConfig(length=5.0))))
    assert repr(saved) == before  # the saved dict is left as it was
    assert with_defaults(dataclasses.asdict(Config())) == dataclasses.asdict(Config())


def test_with_defaults_keeps_the_saved_values_over_given_defaults():
    defaults = {"a": {"b": 0, "c": 2, "d": {"e": 5}}, "f": 3}
    assert with_defaults({"a": {"b": 1, "d": {}}}, defaults) == {"a": {"b": 1, "c": 2, "d": {"e": 5}}, "f": 3}
    assert with_defaults({"a": {"b": None}, "g": 7}, defaults) == {
        "a": {"b": None, "c": 2, "d": {"e": 5}},
        "f": 3,
        "g": 7,
    }
    assert with_defaults({}, defaults) == defaults


def test_a_configuration_saved_before_the_planner_saw_the_others_reads_as_the_papers_mll():
    saved = dataclasses.asdict(Config())
    del saved["planner"]["interaction"]
    assert Config().planner.interaction == "predicted"
    assert with_defaults(saved)["planner"]["interaction"] == "off"  # as it ran
    assert with_defaults(dataclasses.asdict(Config()))["planner"]["interaction"] == "predicted"


def test_an_unknown_interaction_is_one_line():
    with pytest.raises(ConfigError, match=r"^planner.interaction = 'yes' must be one of predicted, off$"):
        PlannerConfig(interaction="yes").validate()
