"""The portable actor: the trained actor's function in float64, on a grid, the same bits on any x86-64 CPU;
a shipped checkpoint's tables the same bytes under other CPU kernels."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from mach3_sumo.policy.actor import ACTION_GRID, Actor, PortableActor
from mach3_sumo.policy.registry import shipped_checkpoint
from mach3_sumo.sim.network import resolve_net

OTHER_KERNELS = {
    "torch's default kernels": {"ATEN_CPU_CAPABILITY": "default"},
    "torch's avx2 kernels": {"ATEN_CPU_CAPABILITY": "avx2"},
    "numpy without its AVX-512 SIMD": {"NPY_DISABLE_CPU_FEATURES": "AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL"},
}
"""Environments that make torch or numpy take other kernels than this machine's best (numpy refuses to
disable what the machine lacks, so only features it has are named; see the check below)."""

OUTPUT_BITS = """
import hashlib, sys, numpy as np, torch
from mach3_sumo.policy.actor import Actor, PortableActor, load
data = load(sys.argv[1])
actor = Actor(data["config"]["learner"]["hidden"])
actor.load_state_dict(data["learner"]["actor"])
observation = np.random.default_rng(0).uniform(-1, 1, (40, 93))
sizes = (1, 7, 40)
with torch.no_grad():
    torch_bits = b"".join(actor(torch.as_tensor(observation[:m], dtype=torch.float32)).numpy().tobytes() for m in sizes)
portable_bits = b"".join(PortableActor(actor)(observation[:m]).tobytes() for m in sizes)
print(hashlib.sha256(torch_bits).hexdigest(), hashlib.sha256(portable_bits).hexdigest())
"""
"""Prints the SHA-256 of a checkpoint's actor's float32 torch outputs and of the portable actor's."""


def usable(environment: dict[str, str]) -> bool:
    """Whether this machine has what the environment switches off (an AVX-512 CPU for the numpy case)."""
    features = environment.get("NPY_DISABLE_CPU_FEATURES")
    if features is None:
        return True
    from numpy._core._multiarray_umath import __cpu_features__

    return all(__cpu_features__.get(name, False) for name in features.split())


def output_bits(environment: dict[str, str]) -> tuple[str, str]:
    checkpoint, _ = shipped_checkpoint("mach3", resolve_net("intersection"))
    result = subprocess.run(
        [sys.executable, "-c", OUTPUT_BITS, str(checkpoint)],
        capture_output=True,
        text=True,
        env={**os.environ, **environment},
    )
    assert result.returncode == 0, result.stderr
    torch_hash, portable_hash = result.stdout.split()
    return torch_hash, portable_hash


def test_the_portable_actor_is_the_actor_on_a_grid():
    torch.manual_seed(0)
    actor = Actor(64).eval()
    observation = np.random.default_rng(1).uniform(-1, 1, (32, 93))
    with torch.no_grad():
        exact = actor.double()(torch.as_tensor(observation)).numpy()
    u = PortableActor(actor)(observation)
    assert np.abs(u - exact).max() <= ACTION_GRID / 2 + 1e-12
    assert np.allclose(u / ACTION_GRID, np.round(u / ACTION_GRID), rtol=0, atol=1e-6)


def test_a_hand_set_actor_gives_the_sigmoid_of_its_last_bias():
    """Zero weights: u = sigmoid(b3) = (1/2, 1/(1 + e^-ln 3)) = (0.5, 0.75), on the grid exactly."""
    actor = Actor(8)
    with torch.no_grad():
        for parameter in actor.parameters():
            parameter.zero_()
        actor.net[-2].bias.copy_(torch.tensor([0.0, float(np.log(3.0))]))
    u = PortableActor(actor)(np.ones((3, 93)))
    np.testing.assert_allclose(u, [[0.5, 0.75]] * 3, rtol=0, atol=1e-12)


@pytest.mark.parametrize("kernels", list(OTHER_KERNELS))
def test_other_cpu_kernels_leave_the_portable_actors_bits_as_they_are(kernels):
    """Why the portable actor exists: on an AVX-512 machine torch's float32 outputs of the shipped actor
    differed under each ATEN_CPU_CAPABILITY (default, avx2, avx512; measured, not asserted: it depends on
    the CPU and the torch build)."""
    environment = OTHER_KERNELS[kernels]
    if not usable(environment):
        pytest.skip(f"this CPU lacks what {environment} switches off")
    assert output_bits({})[1] == output_bits(environment)[1]


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_a_shipped_checkpoint_gives_the_same_table_bytes_under_other_kernels(tmp_path, net):
    checkpoint, _ = shipped_checkpoint("mach3", resolve_net(net))
    run = ("evaluate", "--net", net, "--policy", "mach3", "--checkpoint", str(checkpoint), "--agents", "10")
    run = (*run, "--horizon", "300", "--episodes", "1", "--quiet")
    tables = []
    for name, environment in {"here": {}, **OTHER_KERNELS}.items():
        if not usable(environment):
            continue
        out = tmp_path / name.replace(" ", "-")
        result = subprocess.run(
            [sys.executable, "-m", "mach3_sumo.cli", *run, "--out", str(out)],
            capture_output=True,
            text=True,
            env={**os.environ, **environment},
        )
        assert result.returncode == 0, result.stderr
        tables.append({table: (out / table).read_bytes() for table in ("vehicles.csv", "episodes.csv")})
    assert len(tables) >= 3 and all(t == tables[0] for t in tables[1:])
    assert Path(checkpoint).stat().st_size < 4_000_000
