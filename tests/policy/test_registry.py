"""The policy registry: the names `--policy` takes, what `make_policy` builds for each, its one-line refusals,
`is_hierarchical`, and the lookup of the trained checkpoints that ship in `training/checkpoints/`."""

from __future__ import annotations

import shutil
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from mach3_sumo.config import METHODS, ConfigError, VehicleConfig
from mach3_sumo.env.observation import OBSERVATION_SIZE
from mach3_sumo.policy import registry
from mach3_sumo.policy.learned import LearnedHLL
from mach3_sumo.policy.registry import (
    REGISTRY,
    SHIPPED_CHECKPOINTS_ENV,
    PolicyEntry,
    is_hierarchical,
    make_policy,
    names,
    register,
    shipped_checkpoint,
    shipped_checkpoint_dir,
)
from mach3_sumo.policy.scripted import CruiseHLL, SumoPolicy, TrackPolicy, YieldHLL
from mach3_sumo.sim.network import resolve_net

REPOSITORY = Path(__file__).resolve().parents[2]
SHIPPED = REPOSITORY / "training" / "checkpoints"
SCRIPTED = {"yield": YieldHLL, "cruise": CruiseHLL, "sumo": SumoPolicy, "track": TrackPolicy}


def one_line(error: pytest.ExceptionInfo) -> str:
    message = str(error.value)
    assert message and "\n" not in message, message
    return message


def test_the_names_are_the_scripted_policies_then_the_learned_methods_in_order():
    assert names() == ["yield", "cruise", "sumo", "track", *METHODS]
    assert METHODS == ("mach3", "hrl-itd3", "mach3-nogat", "omega0", "omega1")
    for name in names():
        entry = REGISTRY[name]
        assert entry.name == name and entry.description
        assert entry.needs_checkpoint == (name in METHODS)


@pytest.mark.parametrize("name", ["yield", "cruise", "sumo", "track"])
def test_make_policy_builds_each_scripted_policy_afresh(name):
    policy = make_policy(name)
    assert type(policy) is SCRIPTED[name]
    assert policy.name == name
    assert make_policy(name) is not policy  # no state shared between runs
    assert is_hierarchical(policy) == REGISTRY[name].hierarchical == (name in ("yield", "cruise"))


def test_the_built_cruise_policy_asks_for_three_more_metres_per_second_then_the_present_speed():
    """speeds 0, 7 and 8.3 m/s, v_max 8.3 m/s: first choice 3, 10 and 11.3 m/s (capped at 1), then
    0, 7 and 8.3 m/s; u_lambda 0.5 keeps the lane."""
    world = SimpleNamespace(speed=np.array([9.9, 0.0, 7.0, 8.3]), slots=np.array([1, 2, 3]), vehicle=VehicleConfig())
    u = make_policy("cruise").macro_actions(np.zeros((3, OBSERVATION_SIZE)), np.zeros((3, 2)), world)
    np.testing.assert_allclose(
        u,
        [
            [[0.5, 3.0 / 8.3], [0.5, 0.0]],
            [[0.5, 1.0], [0.5, 7.0 / 8.3]],
            [[0.5, 1.0], [0.5, 1.0]],
        ],
    )


def test_an_unknown_policy_is_refused_in_one_line_listing_the_names():
    with pytest.raises(ConfigError) as error:
        make_policy("yeild")
    message = one_line(error)
    assert message.startswith("--policy: unknown policy 'yeild'")
    assert "yield, cruise, sumo, track, mach3, hrl-itd3" in message


@pytest.mark.parametrize("name", ["yield", "sumo"])
def test_a_scripted_policy_refuses_a_checkpoint_even_one_that_exists(name):
    checkpoint = SHIPPED / "mach3-intersection" / "checkpoint.pt"
    assert checkpoint.is_file()
    with pytest.raises(ConfigError) as error:
        make_policy(name, checkpoint)
    assert one_line(error) == f"--checkpoint: policy {name!r} takes no checkpoint (it is not learned)"


def test_a_learned_policy_needs_a_checkpoint_file_of_its_own_method(tmp_path):
    with pytest.raises(ConfigError) as error:
        make_policy("mach3")
    message = one_line(error)
    assert message.startswith("--policy mach3: give --checkpoint FILE") and str(shipped_checkpoint_dir()) in message
    with pytest.raises(ConfigError) as error:
        make_policy("mach3", tmp_path / "none.pt")
    assert one_line(error) == f"--checkpoint: {tmp_path / 'none.pt'}: no such file"
    with pytest.raises(ConfigError) as error:
        make_policy("omega0", SHIPPED / "mach3-intersection" / "checkpoint.pt")
    assert "holds a mach3 policy, not omega0" in one_line(error)
    (tmp_path / "text.pt").write_text("not a checkpoint")
    with pytest.raises(ConfigError) as error:
        make_policy("mach3", tmp_path / "text.pt")
    assert "not a mach3-sumo checkpoint" in one_line(error)


def test_a_shipped_checkpoint_makes_a_learned_hll():
    policy = make_policy("mach3", str(SHIPPED / "mach3-roundabout" / "checkpoint.pt"))
    assert isinstance(policy, LearnedHLL) and policy.name == "mach3" and is_hierarchical(policy)
    world = SimpleNamespace(speed=np.array([2.0, 6.0]), slots=np.array([0, 1]), vehicle=VehicleConfig())
    u = policy.macro_actions(np.random.default_rng(0).uniform(0, 1, (2, OBSERVATION_SIZE)), np.zeros((2, 2)), world)
    assert u.shape == (2, 4, 2) and np.all((u >= 0) & (u <= 1))
    np.testing.assert_allclose(u[:, 3], [[0.5, 2.0 / 8.3], [0.5, 6.0 / 8.3]], rtol=1e-6)  # hold lane and speed


def test_is_hierarchical_asks_for_macro_actions():
    assert is_hierarchical(SimpleNamespace(macro_actions=None))
    assert not is_hierarchical(SimpleNamespace(act=None))


def test_register_adds_a_name_and_a_later_entry_replaces_it(monkeypatch):
    monkeypatch.setattr(registry, "REGISTRY", dict(REGISTRY))
    first = register(PolicyEntry("stop", "stand still", lambda _: "first", hierarchical=False))
    assert names()[-1] == "stop" and make_policy("stop") == "first"
    register(PolicyEntry("stop", "stand still, again", lambda _: "second"))
    assert names().count("stop") == 1 and make_policy("stop") == "second" and first.build(None) == "first"
    assert "stop" not in REGISTRY  # the module's own registry was not touched


def test_the_shipped_checkpoints_are_found_for_the_bundled_networks():
    assert shipped_checkpoint_dir() == SHIPPED
    for net in ("roundabout", "intersection"):
        for method in ("mach3", "hrl-itd3"):
            assert shipped_checkpoint(method, resolve_net(net)) == (SHIPPED / f"{method}-{net}" / "checkpoint.pt", None)
    assert (
        shipped_checkpoint("omega0", resolve_net("intersection"))[0]
        == SHIPPED / "omega0-intersection" / "checkpoint.pt"
    )
    assert shipped_checkpoint("omega0", resolve_net("roundabout")) == (None, None)  # none trained there
    assert shipped_checkpoint("yield", resolve_net("roundabout")) == (None, None)


def test_a_users_network_gets_the_checkpoint_of_the_most_similar_bundled_network(tmp_path):
    ring = Path(shutil.copy(resolve_net("roundabout"), tmp_path / "ring.net.xml"))
    cross = Path(shutil.copy(resolve_net("intersection"), tmp_path / "cross.net.xml"))
    assert shipped_checkpoint("mach3", ring) == (
        SHIPPED / "mach3-roundabout" / "checkpoint.pt",
        "mach3 on ring: the shipped checkpoint of the roundabout (the most similar bundled network)",
    )
    assert shipped_checkpoint("hrl-itd3", cross) == (
        SHIPPED / "hrl-itd3-intersection" / "checkpoint.pt",
        "hrl-itd3 on cross: the shipped checkpoint of the intersection (the most similar bundled network)",
    )
    assert shipped_checkpoint("omega1", ring) == (None, None)


def test_another_folder_of_checkpoints_is_named_by_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(SHIPPED_CHECKPOINTS_ENV, str(tmp_path))
    assert shipped_checkpoint_dir() == tmp_path
    assert shipped_checkpoint("mach3", resolve_net("intersection")) == (None, None)
    (tmp_path / "omega1-roundabout").mkdir()
    (tmp_path / "omega1-roundabout" / "checkpoint.pt").write_bytes(b"")
    assert shipped_checkpoint("omega1", resolve_net("roundabout")) == (
        tmp_path / "omega1-roundabout" / "checkpoint.pt",
        None,
    )
