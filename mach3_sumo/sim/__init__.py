"""The simulation: SUMO through the one bridge (`bridge`), networks and their routes (`network`, read by
`netfile`, with the road grid of `road`), traffic, the co-simulation of our AVs among SUMO's vehicles
(`cosim`: its slot table `slots`, entry queue `entry`, traffic lights `signals`, priority rule `priority`,
checks `checks` and compiled passes `kernels`, an HLL's read-only `view`), the take-over of a user's
scenario (`takeover`), the vehicle model, and `simulation()`, the one factory the layers above call."""

from __future__ import annotations

from ..config import SimConfig
from .bridge import SumoBridge
from .cosim import CoSimulation
from .network import Network
from .scenario import read_scenario
from .takeover import TakeOver


def simulation(
    config: SimConfig, sumo_driven: bool = False, network: Network | None = None, bridge: SumoBridge | None = None
) -> CoSimulation:
    """The co-simulation a configuration asks for: a user's scenario with AVs taken over (`sumocfg`), or
    our own protocol on a network."""
    if config.sumocfg is None:
        return CoSimulation(config, sumo_driven=sumo_driven, network=network, bridge=bridge)
    share = None if config.av_type is not None else config.av_share
    return TakeOver(config, read_scenario(config.sumocfg), config.av_type, share, sumo_driven, network, bridge)
