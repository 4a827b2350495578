"""Suite files of `evaluate --suite`: what they name, and a one-line error for each kind of bad file."""

from __future__ import annotations

import pytest

from mach3_sumo.config import ConfigError
from mach3_sumo.runs.suite import load_suite


def test_a_suite_names_networks_policies_seeds_and_checkpoints(tmp_path):
    path = tmp_path / "suite.toml"
    path.write_text(
        'nets = ["roundabout", "layouts/t.net.xml"]\npolicies = ["yield", "mach3"]\nepisodes = 3\nseed = 7\n'
        'config = "c.toml"\n[checkpoints]\nmach3 = "ckpt/actor.pt"\n'
    )
    suite = load_suite(path)
    assert suite.nets == ("roundabout", str(tmp_path / "layouts" / "t.net.xml"))  # files: beside the suite
    assert suite.policies == ("yield", "mach3")
    assert (suite.episodes, suite.seed) == (3, 7)
    assert suite.config == tmp_path / "c.toml"
    assert suite.checkpoints == {"mach3": (tmp_path / "ckpt" / "actor.pt",)} and suite.reference is None


def test_a_suite_names_several_runs_of_a_policy_and_a_reference(tmp_path):
    path = tmp_path / "suite.toml"
    path.write_text(
        'nets = ["roundabout"]\npolicies = ["yield", "mach3"]\nreference = "yield"\n'
        '[checkpoints]\nmach3 = ["r1/actor.pt", "r2/actor.pt", "r3/actor.pt"]\n'
    )
    suite = load_suite(path)
    assert suite.checkpoints == {"mach3": tuple(tmp_path / f"r{k}" / "actor.pt" for k in (1, 2, 3))}
    assert suite.reference == "yield"


@pytest.mark.parametrize(
    "text,fragment",
    [
        ('nets = ["roundabout"]\n', "policies must be a non-empty list"),
        ('nets = []\npolicies = ["yield"]\n', "nets must be a non-empty list"),
        ('nets = ["roundabout"]\npolicies = ["yield", "yield"]\n', "names one entry twice"),
        ('nets = ["roundabout"]\npolicies = ["yield"]\nepisodes = 0\n', "episodes must be an integer >= 1"),
        ('nets = ["roundabout"]\npolicies = ["yield"]\nseed = "one"\n', "seed must be an integer"),
        ('nets = ["roundabout"]\npolicies = ["yield"]\nagents = 4\n', "unknown key 'agents'"),
        ('nets = ["roundabout"]\npolicies = ["yield"]\n[checkpoints]\nmach3 = "a.pt"\n', "not among the policies"),
        ("nets = [roundabout\n", "not valid TOML"),
        ('nets = ["roundabout"]\npolicies = ["yield"]\nreference = "cruise"\n', "reference = 'cruise' is not among"),
        ('nets = ["roundabout"]\npolicies = ["mach3"]\n[checkpoints]\nmach3 = []\n', "a checkpoint file or a list"),
        ('nets = ["roundabout"]\npolicies = ["mach3"]\n[checkpoints]\nmach3 = ["a.pt", 3]\n', "or a list of them"),
        ('nets = ["roundabout"]\npolicies = ["mach3"]\n[checkpoints]\nmach3 = ["a", "a"]\n', "checkpoint twice"),
        ('nets = ["roundabout"]\npolicies = ["mach3"]\ncheckpoints = 3\n', "must map policy names"),
    ],
)
def test_a_bad_suite_file_is_named_with_what_is_wrong(tmp_path, text, fragment):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ConfigError) as error:
        load_suite(path)
    assert str(error.value).startswith(f"--suite {path}:") and fragment in str(error.value)


def test_a_missing_suite_file(tmp_path):
    with pytest.raises(ConfigError, match="no such file"):
        load_suite(tmp_path / "nope.toml")
