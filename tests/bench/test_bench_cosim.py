"""`bench --part cosim`: the bare replay makes the co-simulation's SUMO calls, the rules' reads included,
with real SUMO."""

from __future__ import annotations

from mach3_sumo.bench.cosim import RULE_READS, RecordingBridge, _run_cosim, replay_bare
from mach3_sumo.config import SimConfig
from mach3_sumo.policy.scripted import TrackPolicy
from mach3_sumo.sim.cosim import CoSimulation


def test_the_bare_replay_makes_the_lane_reads_of_keeping_the_junction_clear():
    """12 AVs on the intersection for 300 steps: the recording holds, besides the moves and the step's own
    reads, the reads of the lanes past the junction that AVs approach (`KeepClear`), and the bare replay
    makes them too (each of its calls through the bridge answers as in the run)."""
    sim = CoSimulation(SimConfig(net="intersection", agents=12, horizon=301), bridge=RecordingBridge())
    try:
        _run_cosim(sim, TrackPolicy(), 0, 300, record=True)
        log = sim.bridge.log
        kinds = {kind for calls in log for kind, _ in calls}
        assert {"move", "poses", "collisions", "lane_vehicles"} <= kinds
        assert kinds - {"move", "poses", "collisions", "pose", "subscribe", "add", "remove"} <= set(RULE_READS)
        assert replay_bare(sim, log, 0) > 0.0
    finally:
        sim.close()
